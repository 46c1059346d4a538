"""VisDet: frames and their ground-truth sidecars chosen together are one source, scored as `masc vision eval`.

Eight unrelated images (one quadrotor each, sidecars marked independent) are uploaded in one selection: they
must land in one folder, the live view must see the ground truth of every frame, restart the tracker on
every image and report the detector's precision and recall exactly as the evaluation of the same files.
"""

from __future__ import annotations

import asyncio
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from ui_helpers import simulated_user

from masc.sim.registry import discover

pytestmark = pytest.mark.anyio
N_FRAMES = 8


@pytest.fixture
def anyio_backend() -> str:
    return "asyncio"


def _one(user: Any, marker: str) -> Any:
    (el,) = user.find(marker=marker).elements
    return el


def _frames(folder: Path) -> list[Path]:
    import cv2

    from masc.vision import synth

    rng = np.random.default_rng(100)
    folder.mkdir(parents=True)
    for i in range(N_FRAMES):
        img, boxes = synth.random_frame(rng, 640, 480, 1, background="outdoor")
        p = folder / f"frame_{i:04d}.png"
        cv2.imwrite(str(p), img)
        synth.write_sidecar(p, {"boxes": [list(b) for b in boxes], "independent": True})
    return sorted(folder.iterdir())


async def test_frames_with_sidecars_chosen_together_score_as_the_evaluation(tmp_path: Path) -> None:
    if "vision" not in discover():
        pytest.skip("the vision toolbox is not installed")
    from nicegui import ui
    from nicegui.elements.upload_files import SmallFileUpload

    from masc.scenario.detuav_config import DetUAVConfig
    from masc.vision import pipeline

    files = _frames(tmp_path / "frames")
    with tempfile.TemporaryDirectory() as out:  # what `masc vision eval --source frames/` computes
        _, expected = pipeline.run_source(
            str(tmp_path / "frames"), pipeline.classifier_path("outdoor"), DetUAVConfig(), Path(out)
        )
    runs = tmp_path / "runs"
    async with simulated_user(runs) as user:
        await user.open("/toolbox/vision")
        await user.should_see("Step 1: source")
        _one(user, "source-kind").value = "upload"
        up = user.find(kind=ui.upload, marker="upload-media").elements.pop()
        await up.handle_uploads([SmallFileUpload(p.name, "application/octet-stream", p.read_bytes()) for p in files])
        for _ in range(100):  # the upload handler runs as a task of the page
            if "sidecars" in _one(user, "source-chosen").text:
                break
            await asyncio.sleep(0.1)
        folders = [p for p in (runs / ".uploads").iterdir() if p.is_dir()]
        assert len(folders) == 1, folders  # one selection, one folder
        assert sorted(p.name for p in folders[0].iterdir()) == sorted(p.name for p in files)
        assert f"({N_FRAMES} media files, {N_FRAMES} ground-truth sidecars)" in _one(user, "source-chosen").text
        user.find(marker="run-live").click()
        for _ in range(600):
            if _one(user, "live-frames").text == str(N_FRAMES) and _one(user, "run-live").enabled:
                break
            await asyncio.sleep(0.1)
        assert _one(user, "live-frames").text == str(N_FRAMES)
        assert _one(user, "live-precision").text == f"{expected['precision']:.3f}"
        assert _one(user, "live-recall").text == f"{expected['recall']:.3f}"
        assert _one(user, "live-track").text == f"{expected['success_rate']:.3f}"
        assert _one(user, "live-detections").text == str(expected["frames_detected"])
        log_lines = [c.text for c in _one(user, "status-window").default_slot.children]
        assert any("with ground truth" in line for line in log_lines)
        assert any("starts afresh on every image" in line for line in log_lines)


async def test_a_failed_camera_clears_the_frame_and_says_why(tmp_path: Path) -> None:
    if "vision" not in discover():
        pytest.skip("the vision toolbox is not installed")

    async def run_live(user: Any) -> None:
        user.find(marker="run-live").click()
        for _ in range(600):
            await asyncio.sleep(0.1)
            if _one(user, "run-live").enabled:
                return
        raise AssertionError("the live run did not end")

    async with simulated_user(tmp_path / "runs") as user:
        await user.open("/toolbox/vision")
        await user.should_see("Step 1: source")
        _one(user, "field:video.n_frames").value = 4
        await run_live(user)
        assert _one(user, "live-frame").source.startswith("data:image/jpeg;base64,")
        await user.should_not_see(marker="live-frame-note")  # hidden while frames are shown
        _one(user, "source-kind").value = "camera"
        _one(user, "camera-index").value = 63  # no such camera here
        await run_live(user)
        assert _one(user, "live-frame").source == ""  # the synthetic video's last frame is gone
        assert _one(user, "live-frame-note").text.startswith("no frame: camera 63")
