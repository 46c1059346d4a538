"""Metrics of a formation run, from the recorded truth (never from what the agents believed).

* formation error of follower i: ``|p_i - p_L - TT(chi_L) (h_i - h_L)|`` (3-D, m), ``chi_L`` the leader's track;
* events: formation start ``Ts`` and every shape switch; the convergence time of an event is the first time
  after it from which the largest follower error stays <= 5 m until the next event (None if never);
* ``rms_error_m``: RMS of all followers' errors from convergence to the next event, per segment, and split
  into straight flight and the leader's turns (where the leader's yaw command has a rate);
* separation: smallest 3-D distance over all pairs; time inside Ra; limit violations by
  :func:`masc.vehicles.envelope.envelope_violations`; saturation fractions per command channel; the fraction
  of control steps at which the communication graph (links within Rc) is connected.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from masc.formation.control import SAT_CHANNELS
from masc.formation.schedules import ShapeSchedule
from masc.vehicles.envelope import envelope_violations
from masc.vehicles.limits import FixedWingLimits

CONVERGED_M = 5.0


@dataclass(frozen=True)
class Event:
    """A moment the formation must (re)converge: formation start or a shape switch."""

    name: str
    t_s: float
    end_s: float


def formation_errors(
    t: np.ndarray, pos: np.ndarray, vel: np.ndarray, leader: int, shapes: ShapeSchedule, fixed: bool
) -> np.ndarray:
    """(T, n) error of every UAV to its slot (the leader's column is 0)."""
    idx = np.maximum(np.searchsorted(shapes.starts, t, side="right") - 1, 0)
    offs = shapes.offsets[idx]  # (T, n, 3)
    rel = offs - offs[:, leader : leader + 1]
    if fixed:
        slot_rel = rel
    else:
        chi = np.arctan2(vel[:, leader, 0], vel[:, leader, 1])[:, None]
        c, s = np.cos(chi), np.sin(chi)
        # TT(chi) (right, forward, up) -> (East, North, up), as masc.core.geometry.rotation_en.
        slot_rel = np.stack(
            [c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1], rel[..., 2]], axis=-1
        )
    out = np.linalg.norm(pos - pos[:, leader : leader + 1] - slot_rel, axis=2)
    out[:, leader] = 0.0
    return out


def events_of(shapes: ShapeSchedule, start_s: float, duration_s: float) -> list[Event]:
    times = [("start", start_s)]
    for k, s in enumerate(shapes.starts):
        if s > start_s and s < duration_s:
            label = shapes.names[k] if k < len(shapes.names) and shapes.names[k] else f"shape{k}"
            times.append((f"switch_{int(round(s))}s_{label}", float(s)))
    out = []
    for j, (name, ts) in enumerate(times):
        end = times[j + 1][1] if j + 1 < len(times) else duration_s
        out.append(Event(name, ts, end))
    return out


def convergence(t: np.ndarray, worst: np.ndarray, ev: Event) -> float | None:
    """Seconds from ``ev`` until the largest error stays <= 5 m up to the segment end; None if it never does."""
    inside = (t >= ev.t_s) & ((t < ev.end_s) | ((t == t[-1]) & (ev.end_s >= t[-1])))
    tt, ww = t[inside], worst[inside]
    if len(tt) == 0:
        return None
    bad = np.flatnonzero(ww > CONVERGED_M)
    if len(bad) == 0:
        return 0.0
    if bad[-1] == len(tt) - 1:
        return None
    return float(tt[bad[-1] + 1] - ev.t_s)


def initial_error(t: np.ndarray, worst: np.ndarray, ev: Event, after_s: float = 2.0) -> float:
    """Largest follower error just after an event (m): e0 of the convergence bound."""
    k = int(np.searchsorted(t, ev.t_s + after_s))
    return float(worst[min(k, len(worst) - 1)])


def compute_metrics(
    t: np.ndarray,
    pos: np.ndarray,
    vel: np.ndarray,
    v_air: np.ndarray,
    psi: np.ndarray,
    phi: np.ndarray | None,
    gamma: np.ndarray | None,
    flags: np.ndarray,
    leader: int,
    shapes: ShapeSchedule,
    fixed: bool,
    turning: np.ndarray,
    start_s: float,
    duration_s: float,
    limits: FixedWingLimits,
    r_a_m: float,
    r_c_m: float,
) -> tuple[dict[str, Any], dict[str, np.ndarray]]:
    """Metrics dict and derived series (errors (T, n), min separation (T,), pair distances (T, P)).

    ``t`` (T,), ``pos``/``vel`` (T, n, 3), ``v_air``/``psi``/``phi``/``gamma`` (T, n), ``flags`` (T-1, n_f, 4)
    saturation flags of the followers' commands, ``turning`` (T,) bool.
    """
    n = pos.shape[1]
    err = formation_errors(t, pos, vel, leader, shapes, fixed)
    followers = [i for i in range(n) if i != leader]
    worst = err[:, followers].max(axis=1) if followers else np.zeros(len(t))
    events = events_of(shapes, start_s, duration_s)
    conv: dict[str, float | None] = {}
    rms: dict[str, float | None] = {}
    settled = np.zeros(len(t), dtype=bool)
    for k, ev in enumerate(events):
        c = convergence(t, worst, ev)
        conv[ev.name] = c
        key = f"segment{k + 1}_{ev.name}"
        if c is None:
            rms[key] = None
            continue
        m = (t >= ev.t_s + c) & (t < ev.end_s if k + 1 < len(events) else t <= ev.end_s)
        settled |= m
        rms[key] = _rms(err[m][:, followers]) if followers else 0.0
    rms["straight"] = _rms(err[settled & ~turning][:, followers]) if followers else 0.0
    rms["turn"] = _rms(err[settled & turning][:, followers]) if followers and turning.any() else None

    pairs = np.triu_indices(n, 1)
    full = np.linalg.norm(pos[:, :, None, :] - pos[:, None, :, :], axis=3)  # (T, n, n)
    dist = full[:, pairs[0], pairs[1]]
    min_sep = dist.min(axis=1) if n > 1 else np.full(len(t), np.inf)
    dt = np.diff(t)
    inside = (min_sep[1:] < r_a_m) | (min_sep[:-1] < r_a_m)
    viol = envelope_violations(t, v_air, psi, limits, phi=phi, gamma=gamma)
    connected = _connected(full <= r_c_m)
    sat = {ch: (float(flags[..., j].mean()) if flags.size else 0.0) for j, ch in enumerate(SAT_CHANNELS)}
    metrics: dict[str, Any] = {
        "rms_error_m": rms,
        "convergence_time_s": conv,
        "min_separation_m": float(min_sep.min()) if n > 1 else None,
        "time_inside_Ra_s": float(dt[inside].sum()),
        "limit_violations": int(sum(viol.values())),
        "saturation_fraction": sat,
        "connected_fraction": float(connected.mean()),
    }
    series = {"error_m": err, "min_separation_m": min_sep, "pair_distance_m": dist, "worst_error_m": worst}
    return metrics, series


def convergence_bounds(
    t: np.ndarray, worst: np.ndarray, shapes: ShapeSchedule, start_s: float, duration_s: float, kf: float
) -> list[dict[str, Any]]:
    """Per event: e0, the convergence time and the bound ``1.2 ln(e0 / 5 m) / Kf`` (for the benchmark)."""
    out = []
    for ev in events_of(shapes, start_s, duration_s):
        e0 = initial_error(t, worst, ev)
        bound = 1.2 * math.log(max(e0, CONVERGED_M) / CONVERGED_M) / kf
        out.append(
            {"event": ev.name, "t_s": ev.t_s, "e0_m": e0, "convergence_s": convergence(t, worst, ev), "bound_s": bound}
        )
    return out


def _connected(adj: np.ndarray) -> np.ndarray:
    """(T,) whether each (n, n) adjacency of the stack (T, n, n) is connected (transitive closure by squaring)."""
    n = adj.shape[1]
    if n <= 1:
        return np.ones(adj.shape[0], dtype=bool)
    reach = (adj | adj.transpose(0, 2, 1) | np.eye(n, dtype=bool)[None]).astype(np.int64)
    steps = 1
    while steps < n:
        reach = (np.matmul(reach, reach) > 0).astype(np.int64)
        steps *= 2
    return np.asarray(reach[:, 0, :].all(axis=1))


def _rms(x: np.ndarray) -> float | None:
    return float(np.sqrt(np.mean(np.square(x)))) if x.size else None
