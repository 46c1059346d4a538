"""Shared plotting helpers (the only place, with each toolbox's ``plots`` module, that imports matplotlib).

Figures are drawn with the Agg backend (no screen) and saved atomically; animations are GIFs written with
Pillow, so no external encoder is needed.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import matplotlib
import numpy as np

matplotlib.use("Agg")

from matplotlib.artist import Artist  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def __getattr__(name: str) -> Any:
    """``plt`` (pyplot) when a plots module asks for it: :func:`figure` makes figures without pyplot, whose
    import (its backend machinery) is a few tenths of a second of every run's start-up."""
    if name == "plt":
        import matplotlib.pyplot as plt

        return plt
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _close(fig: Figure) -> None:
    """Release a figure: pyplot's (``plt.subplots``) must be closed there; ours are simply dropped."""
    if fig.canvas.manager is not None:
        import matplotlib.pyplot as plt

        plt.close(fig)


UAV_COLOURS = (
    "tab:blue",
    "tab:orange",
    "tab:green",
    "tab:red",
    "tab:purple",
    "tab:brown",
    "tab:pink",
    "tab:olive",
    "tab:cyan",
    "tab:gray",
)


def colour(i: int) -> str:
    return UAV_COLOURS[i % len(UAV_COLOURS)]


def mark_separation_losses(ax: Any, losses: Any, radius_m: float | None = None, count: int | None = None) -> None:
    """Red rings where two UAVs came closer than the safety radius; ``losses`` rows are (t, x, y). The
    legend says how many pair-steps there were (or that there were none), so a clean run says so too;
    ``count`` is the run's total when the rows are only the first of them (the monitor keeps a few thousand)."""
    rows = np.asarray(losses, dtype=float).reshape(-1, 3)
    what = f"loss of separation (< {radius_m:g} m)" if radius_m is not None else "loss of separation"
    if len(rows):
        total = len(rows) if count is None else max(count, len(rows))
        shown = "" if total == len(rows) else f" (first {len(rows)} ringed)"
        ax.plot(rows[:, 1], rows[:, 2], "o", mfc="none", mec="red", ms=11, mew=1.8, label=f"{what}: {total}{shown}")
    else:
        ax.plot([], [], "o", mfc="none", mec="red", ms=11, mew=1.8, label=f"{what}: none")


def figure(width_in: float = 8.0, height_in: float = 6.0, **kwargs: Any) -> tuple[Figure, Any]:
    """A figure on an Agg canvas and its axes (``kwargs`` as :meth:`matplotlib.figure.Figure.subplots`)."""
    fig = Figure(figsize=(width_in, height_in))
    FigureCanvasAgg(fig)
    return fig, fig.subplots(**kwargs)


def save_figure(fig: Figure, path: str | Path, dpi: int = 110, tight: bool = True, compress_level: int = 6) -> Path:
    """Save as PNG (via a temporary name, then rename) and close the figure.

    ``tight`` crops to the drawn content, which costs a second layout pass; a figure laid out beforehand
    (``fig.subplots_adjust``) saves without it. ``compress_level`` is zlib's (1: fastest, 9: smallest)."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    fig.savefig(tmp, dpi=dpi, bbox_inches="tight" if tight else None, pil_kwargs={"compress_level": compress_level})
    _close(fig)
    tmp.replace(path)
    return path


def save_gif(
    fig: Figure,
    update: Callable[[int], Any],
    n_frames: int,
    path: str | Path,
    fps: int = 10,
    dpi: int = 80,
    progress: Callable[[float], None] | None = None,
    animated: Sequence[Artist] = (),
) -> Path:
    """Render ``update(frame)`` for each frame into a GIF and close the figure; ``progress(fraction)`` is
    called after each frame is drawn.

    With ``animated`` (the artists ``update`` changes; nothing else may change) the figure is drawn once and
    each frame redraws only those artists over it (blitting), then maps the frame onto the first frame's
    palette: ten or more times faster than a full draw and a palette search per frame."""
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    if animated:
        _save_gif_blitted(fig, update, n_frames, tmp, fps, dpi, progress, animated)
        _close(fig)
        tmp.replace(path)
        return path
    from matplotlib.animation import FuncAnimation, PillowWriter

    anim = FuncAnimation(fig, update, frames=n_frames, blit=False)
    done = None if progress is None else (lambda i, n: progress((i + 1) / max(1, n)))
    anim.save(tmp, writer=PillowWriter(fps=fps), dpi=dpi, progress_callback=done)
    _close(fig)
    tmp.replace(path)
    return path


def _save_gif_blitted(
    fig: Figure,
    update: Callable[[int], Any],
    n_frames: int,
    tmp: Path,
    fps: int,
    dpi: int,
    progress: Callable[[float], None] | None,
    animated: Sequence[Artist],
) -> None:
    from PIL import Image

    fig.set_dpi(dpi)
    canvas = FigureCanvasAgg(fig)
    for artist in animated:
        artist.set_animated(True)  # left out of the background draw
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    frames: list[Any] = []
    palette: Any = None
    for f in range(max(1, n_frames)):
        update(f)
        canvas.restore_region(background)
        for artist in animated:
            fig.draw_artist(artist)
        rgb = Image.fromarray(np.asarray(canvas.buffer_rgba())[..., :3])
        if palette is None:
            # the first frame's 255 most representative colours and pure white, one palette for every frame:
            # a median cut averages the white background with anti-aliased near-whites, and Pillow maps onto
            # a palette through 5-bit buckets, so near-whites sharing white's bucket become white
            colours = (rgb.quantize(colors=255, dither=Image.Dither.NONE).getpalette() or [])[: 3 * 255]
            colours += [255, 255, 255]
            for i in range(0, len(colours), 3):
                if min(colours[i : i + 3]) >= 248:
                    colours[i : i + 3] = [255, 255, 255]
            palette = Image.new("P", (1, 1))
            palette.putpalette(colours + [0] * (768 - len(colours)))
        frames.append(rgb.quantize(palette=palette, dither=Image.Dither.NONE))
        if progress is not None:
            progress((f + 1) / max(1, n_frames))
    frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=int(1000 / fps), loop=0)
