"""Wiring of VisDet (seed Part II) to the run folders, the demo and the CLI.

A run generates a seeded synthetic video (unless the scenario names a ``source``), detects and tracks the
quadrotor with the chosen classifier and DetUAVConfig parameters, evaluates against the ground truth, runs
the Monte Carlo geolocation (one UAV: EKF with range from size; two UAVs: shared EKF) and writes the
annotated video, tracks.csv, timeseries.npz, plots and (with --animate) a GIF.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from masc.core.rng import streams
from masc.scenario.vision import RandomisationSettings, VideoSettings, VisionScenario
from masc.sim.registry import RunOptions, Toolbox
from masc.sim.runfolder import RunFolder
from masc.vision import fusion, pipeline, plots, synth
from masc.vision.imaging import Conditions


def conditions_of(r: RandomisationSettings | None) -> Conditions | None:
    """The scenario's randomisation block as the vision library's :class:`Conditions` (None: the defaults)."""
    return Conditions(**r.model_dump()) if r is not None else None


def camera_of(s: VisionScenario) -> fusion.Camera:
    c = s.config
    return fusion.Camera(
        c.camera_fx,
        c.camera_fy,
        c.camera_cx,
        c.camera_cy,
        (c.camera_k1, c.camera_k2, c.camera_p1, c.camera_p2, c.camera_k3),
        (c.mount_roll_deg, c.mount_pitch_deg, c.mount_yaw_deg),
        (c.mount_x_m, c.mount_y_m, c.mount_z_m),
    )


def geolocation_runs(
    s: VisionScenario, rng: Any, progress: Callable[[float], None] | None = None
) -> dict[str, np.ndarray]:
    g = s.geolocation
    cam = camera_of(s)
    out: dict[str, np.ndarray] = {}
    for k, (label, n, method) in enumerate(
        (
            ("one UAV (EKF, range from size)", 1, "ekf"),
            ("two UAVs (shared EKF)", 2, "ekf"),
            ("two UAVs (covariance intersection)", 2, "ci"),
        )
    ):
        errs = [
            fusion.simulate_geolocation(
                rng,
                cam,
                n,
                g.range_m,
                g.n_frames,
                g.dt_s,
                s.config.target_span_m,
                g.pixel_sigma_px,
                g.size_sigma,
                method,
            )["error"]
            for _ in range(g.n_runs)
        ]
        out[label] = np.array(errs)
        if progress is not None:
            progress((k + 1) / 3)
    return out


def video_spec(v: VideoSettings) -> synth.VideoSpec:
    """The synthetic video a scenario's ``video`` block asks for (the run and the UI's live view both use it)."""
    absent = None
    if v.absent_from_frame is not None and v.absent_to_frame is not None:
        absent = (v.absent_from_frame, v.absent_to_frame)
    return synth.VideoSpec(
        v.n_frames,
        v.width_px,
        v.height_px,
        v.fps,
        (v.size_min_px, v.size_max_px),
        v.background,
        absent,
        v.speed_px_s,
        tuple(v.airframes) if v.airframes else None,
        conditions_of(v.randomisation),
    )


def run(s: VisionScenario, folder: RunFolder, options: RunOptions) -> dict[str, Any]:
    rs = streams(s.seed, ["video", "geolocation"])
    source = s.source
    expected = s.max_frames or s.video.n_frames
    if source is None:
        spec = video_spec(s.video)
        source = str(folder.path("input/video.avi"))
        options.report("synthetic video", None)
        synth.write_video(source, spec, rs["video"])
    options.report("detect and track", 0.0)
    rr, m = pipeline.run_source(
        source,
        pipeline.classifier_path(s.classifier),
        s.config,
        folder.staging,
        s.max_frames,
        progress=options.stage("detect and track"),
        expected_frames=expected,
    )
    if options.plots:
        done = options.steps("plots", 2)
        done(0)
        plots.contact_sheet(rr.thumbs, rr.thumb_names, folder.path("contact_sheet.png"))
        done(1)
        if rr.has_truth:
            stages = [r.stage for r, t in zip(rr.results, rr.truth, strict=True) if t]
            plots.per_frame(m, stages, folder.path("tracking.png"))
            plots.pr_curve(m, folder.path("pr_curve.png"))
        done(2)
    options.report("geolocation", 0.0)  # the Monte Carlo runs, then their plot
    geo = geolocation_runs(s, rs["geolocation"], options.stage("geolocation"))
    if options.plots:
        plots.geolocation(geo, s.geolocation.dt_s, folder.path("geolocation.png"))
    skip = s.geolocation.n_frames // 5
    rmse = {k: float(np.sqrt(np.mean(e[:, skip:] ** 2))) for k, e in geo.items()}
    m["geolocation_rmse_one_uav_m"] = rmse["one UAV (EKF, range from size)"]
    m["geolocation_rmse_two_uavs_m"] = rmse["two UAVs (shared EKF)"]
    m["geolocation_rmse_two_uavs_ci_m"] = rmse["two UAVs (covariance intersection)"]
    boxes = np.array([r.box if r.box is not None else [np.nan] * 4 for r in rr.results], float)
    truth = np.array([t[0] if t else [np.nan] * 4 for t in rr.truth], float)
    folder.save_timeseries(
        {
            "frame": np.arange(len(rr.results)),
            "box": boxes,
            "truth": truth,
            "stage": np.array([r.stage for r in rr.results]),
            "detected": np.array([r.detected for r in rr.results]),
            "step_s": np.array(rr.step_s),
        }
    )
    if options.animate and rr.gif_frames:
        options.report("animation", 0.0)
        plots.animation(rr.gif_frames, folder.path("tracking.gif"), progress=options.stage("animation"))
    for k in ("pr_recall", "pr_precision", "iou_per_frame", "centre_error_per_frame"):
        m.pop(k, None)
    return m


def shorten(s: VisionScenario) -> VisionScenario:
    v = s.video.model_copy(update={"n_frames": 40, "absent_from_frame": 15, "absent_to_frame": 22})
    g = s.geolocation.model_copy(update={"n_runs": 3, "n_frames": 40})
    return s.model_copy(update={"video": v, "geolocation": g})


TOOLBOX = Toolbox(
    name="vision",
    title="VisDet: quadrotor detection, tracking and fusion",
    order=2,
    scenario_model=VisionScenario,
    run=run,  # type: ignore[arg-type]
    default_scenario="vision.yaml",
    summary_keys=(
        "precision",
        "recall",
        "ap50",
        "success_rate",
        "median_centre_error_px",
        "fps",
        "geolocation_rmse_one_uav_m",
        "geolocation_rmse_two_uavs_m",
    ),
    shorten=shorten,  # type: ignore[arg-type]
    cli_module="masc.cli.vision",
    standard_run_command=False,
)
