"""``masc vision``: run (a scenario, or any image / folder / .avi / camera), synth, train, eval."""

from __future__ import annotations

import tempfile
from pathlib import Path
from typing import Any

import typer

from masc.cli.common import FORCE_HELP, check_seed, console, fail, interruptible, metrics_table, progress_bar
from masc.core.errors import MascError
from masc.core.io import atomic_write_json
from masc.sim.registry import RunOptions, execute

MAX_SYNTH_ITEMS = 100_000  # images, empty images or video frames of one synthetic test set


def _scenario(
    scenario: Path | None, source: str | None, classifier: str | None, config: Path | None, max_frames: int | None
) -> Any:
    from masc.scenario.detuav_config import read_config
    from masc.vision.toolbox import TOOLBOX

    s = TOOLBOX.load(scenario)
    update: dict[str, Any] = {}
    if source is not None:
        update["source"] = source
    if classifier is not None:
        update["classifier"] = classifier
    if config is not None:
        update["config"] = read_config(config)
    if max_frames is not None:
        update["max_frames"] = max_frames
    return s.model_copy(update=update)


def register(app: typer.Typer) -> None:
    @app.command("run")
    def run(
        scenario: Path | None = typer.Argument(None, help="Scenario YAML (default: the embedded default)"),
        source: str | None = typer.Option(None, "--source", help="Image, folder of images, .avi, or camera index"),
        classifier: str | None = typer.Option(None, "--classifier", help="Cascade XML, or outdoor|outdoor-small|sky"),
        config: Path | None = typer.Option(None, "--config", help="DetUAVConfig.text"),
        out: Path = typer.Option(Path("runs/vision"), "--out", "-o", help="Run folder to write"),
        seed: int | None = typer.Option(None, "--seed", help="Override the scenario's seed"),
        animate: bool = typer.Option(False, "--animate", help="Also write tracking.gif"),
        max_frames: int | None = typer.Option(None, "--max-frames", help="Stop after this many frames"),
        force: bool = typer.Option(False, "--force", help=FORCE_HELP),
    ) -> None:
        """Detect and track a quadrotor; write annotated frames, tracks.csv, metrics.json and plots."""
        from masc.vision.toolbox import TOOLBOX

        check_seed(seed)
        try:
            s = _scenario(scenario, source, classifier, config, max_frames)
            with interruptible(out), progress_bar("vision run") as progress:
                options = RunOptions(seed=seed, animate=animate, progress=progress, force=force)
                folder, metrics = execute(TOOLBOX, s, out, options)
        except MascError as err:
            fail(err)
        console.print(metrics_table(f"{TOOLBOX.title}: {folder}", metrics, TOOLBOX.summary_keys))

    @app.command("synth")
    def synth_cmd(
        out: Path = typer.Option(..., "--out", "-o", help="Folder to write the test set into"),
        seed: int = typer.Option(0, "--seed", help="Seed of the scenes"),
        images: int = typer.Option(20, "--images", help="Images with 1-2 drones"),
        empty: int = typer.Option(5, "--empty", help="Images without drones"),
        video_frames: int = typer.Option(100, "--video-frames", help="Frames of video.avi"),
        background: str = typer.Option("outdoor", "--background", help="Background family (outdoor, sky, ...)"),
        families: str | None = typer.Option(
            None,
            "--families",
            help="train, held-out or all: the families of the outdoor split (overrides --background)",
        ),
        conditions: str = typer.Option(
            "clear", "--conditions", help="clear, blur-noise, defocus, jpeg, ... or training"
        ),
    ) -> None:
        """Write a synthetic test set: images/*.png and video.avi, each with a .json ground-truth sidecar."""
        from masc.core.rng import make_rng
        from masc.vision import families as fam
        from masc.vision import imaging, synth
        from masc.vision.train import training_conditions

        check_seed(seed)
        # a test set needs at least one video frame (the video's drone track is drawn over its frames)
        for name, value, lo in (("--images", images, 0), ("--empty", empty, 0), ("--video-frames", video_frames, 1)):
            if not lo <= value <= MAX_SYNTH_ITEMS:
                fail(f"{name}: must be an integer in [{lo}, {MAX_SYNTH_ITEMS}], got {value}")
        if background not in synth.BACKGROUNDS:
            fail(f"--background: must be one of {', '.join(synth.BACKGROUNDS)}, got {background!r}")
        if families is not None and families not in fam.FAMILY_CHOICES:
            fail(f"--families: must be one of {', '.join(fam.FAMILY_CHOICES)}, got {families!r}")
        if conditions != "training" and conditions not in imaging.CONDITION_SETS:
            fail(f"--conditions: must be training or one of {', '.join(imaging.CONDITION_SETS)}, got {conditions!r}")
        kinds: str | tuple[str, ...] = background
        airframes = None
        if families is not None:
            kinds, airframes = fam.OUTDOOR.families(families)
        try:
            info = synth.write_test_set(
                out,
                make_rng(seed),
                images,
                empty,
                video_frames,
                kinds,
                640,
                480,
                airframes,
                training_conditions(conditions),
            )
        except MascError as err:
            fail(err)
        console.print(f"wrote {info['images']} images and a {info['video_frames']}-frame video to {out}")

    @app.command("train")
    def train_cmd(
        preset: str = typer.Option("outdoor", "--preset", help="outdoor, outdoor-small, sky or tiny"),
        output: Path = typer.Option(..., "-o", "--output", help="Cascade XML to write"),
        seed: int | None = typer.Option(None, "--seed", help="Override the preset's seed"),
    ) -> None:
        """Train a 16x16 Haar cascade (numpy Viola-Jones) and write OpenCV XML plus a JSON training report."""
        from dataclasses import asdict

        from masc.vision import haar, train

        if preset not in train.PRESETS:
            fail(f"--preset: unknown preset {preset!r} (one of {', '.join(train.PRESETS)})")
        p = train.preset(preset, **({"seed": seed} if seed is not None else {}))
        with progress_bar(f"train {preset}") as progress:
            cascade, report = train.train(p, progress)
        haar.write_cascade(
            cascade,
            output,
            {"minHitRate": p.min_hit_rate, "maxFalseAlarm": p.max_false_alarm, "maxWeakCount": p.max_weak},
        )
        atomic_write_json(output.with_suffix(".json"), asdict(report))
        console.print(
            f"wrote {output} ({len(cascade.stages)} stages, {cascade.n_weak} stumps, "
            f"{report.train_time_s:.0f} s) and {output.with_suffix('.json')}"
        )

    @app.command("eval")
    def eval_cmd(
        source: str = typer.Option(..., "--source", help="Images, folder or .avi with .json ground truth"),
        classifier: str = typer.Option("outdoor", "--classifier", help="Cascade XML, or a shipped name"),
        config: Path | None = typer.Option(None, "--config", help="DetUAVConfig.text"),
        out: Path | None = typer.Option(None, "--out", help="Write the metrics to this JSON file"),
    ) -> None:
        """Evaluate detection and tracking against the ground truth (precision, recall, AP50, success)."""
        from masc.scenario.detuav_config import DetUAVConfig, read_config
        from masc.vision import pipeline

        try:
            cfg = read_config(config) if config else DetUAVConfig()
            with tempfile.TemporaryDirectory() as tmp:
                rr, m = pipeline.run_source(source, pipeline.classifier_path(classifier), cfg, Path(tmp))
        except MascError as err:
            fail(err)
        if not rr.has_truth:
            fail(f"{source}: no ground truth (.json sidecar) found to evaluate against")
        for k in ("pr_recall", "pr_precision", "iou_per_frame", "centre_error_per_frame"):
            m.pop(k, None)
        if out is not None:
            atomic_write_json(out, m)
        console.print(metrics_table(f"VisDet evaluation: {source}", m))
