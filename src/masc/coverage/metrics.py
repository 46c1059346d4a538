"""Figures of merit of a coverage run, from recorded time series (pure functions).

* ``t_X_s``: the first time the covered share of the area reaches ``X`` (the first touch);
* ``t_X_held_s``: the time from which the covered share stays ``>= X`` until the first failure (or the end
  of the run): :func:`held_from`; a dip after the first touch moves it on, so it is the figure a user of the
  air-net can rely on;
* ``connected_by_phase``: the connected share of the samples in each phase of the run: deployment (up to
  the first failure), between failures (first to last), after the last failure (:func:`phase_fractions`);
* ``mean_coverage(a, b)``: the mean covered share over ``a <= t <= b``;
* ``recovery_time``: after a failure at ``t_f``, the settling time: the earliest ``t_r >= t_f`` from which
  coverage stays ``>= level`` until the next failure (or the end of the run), minus ``t_f``; 0 when it never
  fell below, ``None`` when it was still below at the next failure (or at the end). A first return above the
  level followed by a new dip (the survivors leave their stations to re-station) is not a recovery.
"""

from __future__ import annotations

import numpy as np


def first_time_at_least(t: np.ndarray, values: np.ndarray, level: float, after: float = -np.inf) -> float | None:
    """First ``t >= after`` with ``values >= level``; None if never."""
    t = np.asarray(t, float)
    ok = (np.asarray(values, float) >= level - 1e-12) & (t >= after - 1e-9)
    return float(t[int(np.argmax(ok))]) if ok.any() else None


def held_from(
    t: np.ndarray, values: np.ndarray, level: float, start: float = 0.0, until: float | None = None
) -> float | None:
    """Earliest ``t_h >= start`` from which ``values >= level`` on ``[t_h, until]`` (``until`` None: the
    end); None when the last sample of that window is below ``level``."""
    t = np.asarray(t, float)
    v = np.asarray(values, float)
    stop = np.inf if until is None else until
    window = (t >= start - 1e-9) & (t <= stop + 1e-9)
    if not window.any():
        return None
    tw, vw = t[window], v[window]
    below = np.flatnonzero(vw < level - 1e-12)
    if len(below) == 0:
        return float(tw[0])
    if below[-1] == len(tw) - 1:
        return None
    return float(tw[below[-1] + 1])


def phase_fractions(t: np.ndarray, flags: np.ndarray, failures: list[float]) -> dict[str, float | None]:
    """Share of true ``flags`` in each phase: ``deployment`` ``[0, f_1)``, ``between_failures``
    ``[f_1, f_last)``, ``after_failures`` ``[f_last, end]`` (``f`` the sorted failure times); None for a
    phase without samples (e.g. no failure, or only one)."""
    t = np.asarray(t, float)
    f = np.asarray(flags, bool)
    times = sorted(failures)
    first = times[0] if times else np.inf
    last = times[-1] if times else np.inf
    masks = {
        "deployment": t < first - 1e-9,
        "between_failures": (t >= first - 1e-9) & (t < last - 1e-9),
        "after_failures": t >= last - 1e-9,
    }
    return {k: (float(f[m].mean()) if m.any() else None) for k, m in masks.items()}


def mean_over(t: np.ndarray, values: np.ndarray, start: float, stop: float) -> float | None:
    """Mean of ``values`` over ``start <= t <= stop``; None when no sample falls inside."""
    t = np.asarray(t, float)
    sel = (t >= start - 1e-9) & (t <= stop + 1e-9)
    return float(np.asarray(values, float)[sel].mean()) if sel.any() else None


def recovery_time(
    t: np.ndarray, coverage: np.ndarray, t_fail: float, level: float = 0.95, until: float | None = None
) -> float | None:
    """Settling time (s) after a failure at ``t_fail``: coverage ``>= level`` on ``(t_r, until]`` (module doc);
    :func:`held_from` on the samples after the failure, 0 when it never fell below."""
    t = np.asarray(t, float)
    after = t[t > t_fail + 1e-9]
    if len(after) == 0:
        return None
    held = held_from(t, coverage, level, start=float(after[0]), until=until)
    if held is None:
        return None
    return 0.0 if held == float(after[0]) else held - t_fail


def lowest_after(t: np.ndarray, coverage: np.ndarray, t_fail: float, until: float | None = None) -> float | None:
    """The lowest coverage on ``(t_fail, until]``; None when no sample falls inside."""
    t = np.asarray(t, float)
    stop = np.inf if until is None else until
    window = (t > t_fail + 1e-9) & (t <= stop + 1e-9)
    return float(np.asarray(coverage, float)[window].min()) if window.any() else None


def downsample(t: np.ndarray, values: np.ndarray, every_s: float) -> dict[str, list[float]]:
    """``{"t_s": [...], "coverage": [...]}`` sampled about every ``every_s`` seconds (last sample kept)."""
    t = np.asarray(t, float)
    if len(t) == 0:
        return {"t_s": [], "coverage": []}
    keep = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, every_s)).clip(0, len(t) - 1))
    keep = np.union1d(keep, [len(t) - 1])
    return {"t_s": [round(float(x), 6) for x in t[keep]], "coverage": [round(float(x), 6) for x in values[keep]]}
