"""Where the time of VisDet's full-frame detection goes (issue 8: the figures behind docs/vision.md,
section "Why full-frame detection takes about 45 ms").

Held-out frames as in ``benchmarks/vision.py`` (seed 9001, every background kind, 1-2 drones of 16-120 px),
640x480, the S1 settings (scale factor 1.05, windows 16..220, minNeighbors 15), the shipped outdoor cascade,
one thread. Per band of window sizes:

- ``windows``: windows OpenCV visits (per pyramid level of factor ``f``: the scaled image is
  ``round(W/f) x round(H/f)``, the step is 2 pixels of it below ``f = 2`` and 1 pixel above);
- ``plain_ms``: CPU ms of one ``detectMultiScale2`` over the frame for the band's sizes (median);
- ``scan_ms``: the same on a constant frame: the pyramid, the integral images and the per-window set-up with
  no stump evaluated (OpenCV stops windows of low grey-level spread before the first stump), i.e. the floor
  that no cascade can go below;
- ``stumps_ms = plain_ms - scan_ms``: the cascade's own work.

    PYTHONPATH=src python benchmarks/vision_cost.py [--frames 40]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import cv2
import numpy as np

from masc.core.io import atomic_write_json
from masc.core.rng import make_rng
from masc.vision import pipeline, synth

RESULTS = Path(__file__).resolve().parent / "results" / "vision_cost.json"
BANDS = ((16, 24), (25, 37), (39, 57), (60, 220))


def windows_visited(shape: tuple[int, int], window: int, factor: float, lo: int, hi: int) -> int:
    """Windows ``detectMultiScale`` visits for sizes ``lo..hi`` on an image of ``shape`` (h, w)."""
    h, w = shape
    n, f = 0, 1.0
    while round(window * f) <= min(hi, h, w):
        if round(window * f) >= lo:
            sw, sh = round(w / f), round(h / f)
            step = 2 if f <= 2.0 else 1
            n += ((sw - window) // step + 1) * ((sh - window) // step + 1)
        f *= factor
    return n


def cpu_ms(cc: cv2.CascadeClassifier, img: np.ndarray, lo: int, hi: int) -> float:
    c0 = time.process_time()
    cc.detectMultiScale2(img, 1.05, 15, 0, (lo, lo), (hi, hi))
    return (time.process_time() - c0) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--frames", type=int, default=40)
    a = ap.parse_args()
    cv2.setNumThreads(1)
    cc = cv2.CascadeClassifier(str(pipeline.classifier_path("outdoor")))
    window = int(cc.getOriginalWindowSize()[0])
    rng = make_rng(9001)
    frames = []
    for i in range(a.frames):
        img, _ = synth.random_frame(rng, 640, 480, (1, 2), (16.0, 120.0), synth.BACKGROUNDS[i % 4])
        frames.append(cv2.cvtColor(img, cv2.COLOR_BGR2GRAY))
    flat = np.full_like(frames[0], 128)
    rows = []
    for lo, hi in (*BANDS, (16, 220)):
        plain = float(np.median([cpu_ms(cc, g, lo, hi) for g in frames]))
        scan = float(np.median([cpu_ms(cc, flat, lo, hi) for _ in range(10)]))
        rows.append(
            {
                "band_px": f"{lo}-{hi}",
                "windows": windows_visited(flat.shape, window, 1.05, lo, hi),
                "plain_ms": plain,
                "scan_ms": scan,
                "stumps_ms": plain - scan,
            }
        )
    print(f"{'band (px)':<12}{'windows':>10}{'plain ms':>10}{'scan ms':>10}{'stumps ms':>11}")
    for r in rows:
        print(f"{r['band_px']:<12}{r['windows']:>10}{r['plain_ms']:>10.2f}{r['scan_ms']:>10.2f}{r['stumps_ms']:>11.2f}")
    atomic_write_json(RESULTS, {"frames": a.frames, "bands": rows, "target_ms": 25.0})
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
