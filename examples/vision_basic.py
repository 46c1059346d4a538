"""VisDet in a few lines: render a synthetic video, detect and track the quadrotor, print the metrics.

PYTHONPATH=src python examples/vision_basic.py
"""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

from masc.core.rng import make_rng
from masc.scenario.detuav_config import DetUAVConfig
from masc.vision import pipeline, synth


def run(n_frames: int = 40, seed: int = 1, classifier: str = "outdoor", out: str | None = None) -> dict[str, Any]:
    """Detect and track a drone in a seeded synthetic video; returns the metrics."""
    folder = Path(out) if out else Path(tempfile.mkdtemp(prefix="visdet-"))
    folder.mkdir(parents=True, exist_ok=True)
    video = folder / "video.avi"
    synth.write_video(video, synth.VideoSpec(n_frames=n_frames, size_px=(24.0, 60.0)), make_rng(seed))
    _, metrics = pipeline.run_source(video, pipeline.classifier_path(classifier), DetUAVConfig(), folder)
    return {k: v for k, v in metrics.items() if not isinstance(v, list)}


if __name__ == "__main__":
    for key, value in run().items():
        print(f"{key:<28} {value}")
