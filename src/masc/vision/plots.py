"""Figures of a VisDet run: contact sheet of annotated frames, per-frame IoU and centre error, PR curve,
geolocation errors, and the animation."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from masc.sim.plotting import figure, plt, save_figure, save_gif


def contact_sheet(thumbs: list[np.ndarray], names: list[str], path: Path, cols: int = 4) -> Path:
    rows = int(np.ceil(len(thumbs) / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 2.8 * rows), squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for ax, img, name in zip(axes.ravel(), thumbs, names, strict=False):
        ax.imshow(img[:, :, ::-1])
        ax.set_title(name, fontsize=8)
    fig.suptitle("Annotated frames (green: truth, red: detection, orange: prediction while coasting)", fontsize=10)
    return save_figure(fig, path)


def per_frame(metrics: dict[str, Any], stages: list[int], path: Path) -> Path:
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 5.5), sharex=True)
    iou = np.asarray(metrics.get("iou_per_frame", []), float)
    err = np.asarray(metrics.get("centre_error_per_frame", []), float)
    x = np.arange(len(iou))
    a1.plot(x, iou, lw=1.2, label="IoU")
    a1.axhline(0.5, color="grey", ls="--", lw=0.8, label="success threshold 0.5")
    a1.set_ylabel("IoU with truth")
    a1.set_ylim(-0.02, 1.02)
    a1.legend(loc="lower right", fontsize=8)
    a1.set_title(
        f"Tracking: success rate {metrics.get('success_rate', float('nan')):.3f}, "
        f"median centre error {metrics.get('median_centre_error_px', float('nan')):.2f} px"
    )
    a2.plot(x, err, lw=1.2, color="tab:red")
    a2.set_ylabel("centre error (px)")
    a2.set_xlabel("frame with a target")
    st = np.asarray(stages[: len(x)])
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
        if len(st) == len(x):
            ax.fill_between(
                x, 0, 1, where=st == 1, transform=ax.get_xaxis_transform(), color="orange", alpha=0.15, label="stage 1"
            )
    return save_figure(fig, path)


def pr_curve(metrics: dict[str, Any], path: Path) -> Path:
    fig, ax = figure(5.5, 4.5)
    r = np.asarray(metrics.get("pr_recall", []), float)
    p = np.asarray(metrics.get("pr_precision", []), float)
    ax.plot(r, p, marker=".", lw=1.5)
    ax.set_xlim(0, 1.02)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.set_title(f"Full-frame detection, ranked by neighbours: AP50 = {metrics.get('ap50', float('nan')):.3f}")
    ax.grid(alpha=0.3)
    return save_figure(fig, path)


def geolocation(errors: dict[str, np.ndarray], dt: float, path: Path) -> Path:
    fig, ax = figure(8, 4.5)
    for label, e in errors.items():
        t = np.arange(e.shape[1]) * dt
        ax.plot(t, np.sqrt(np.mean(e**2, axis=0)), lw=1.5, label=label)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("RMS position error (m)")
    ax.set_yscale("log")
    ax.set_title("Geolocation of the target (Monte Carlo RMS over runs)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    return save_figure(fig, path)


def animation(
    frames: list[np.ndarray], path: Path, fps: int = 10, progress: Callable[[float], None] | None = None
) -> Path:
    fig, ax = plt.subplots(figsize=(frames[0].shape[1] / 80, frames[0].shape[0] / 80))
    ax.axis("off")
    im = ax.imshow(frames[0][:, :, ::-1])
    fig.subplots_adjust(0, 0, 1, 1)

    def update(i: int) -> Any:
        im.set_data(frames[i][:, :, ::-1])
        return (im,)

    return save_gif(fig, update, len(frames), path, fps=fps, progress=progress)
