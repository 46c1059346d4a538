"""Target-existence maps in log-odds (seed Part IV step 1; Hu, Xie, Lum & Xu, IEEE TCST 2013).

Each cell g holds the probability P_g that a target is in it, stored as the log-odds

    Q_g = ln(P_g / (1 - P_g)),      P_g = 1 / (1 + exp(-Q_g)).

A look at cell g returns z = 1 (target seen) or z = 0. With detection probability pd = P(z=1 | target) and
false-alarm probability pf = P(z=1 | no target), Bayes' rule

    P+ = P pd / (P pd + (1 - P) pf)                         (z = 1)
    P+ = P (1 - pd) / (P (1 - pd) + (1 - P)(1 - pf))         (z = 0)

becomes a sum in log-odds:

    Q+ = Q + ln(pd / pf)              (z = 1)
    Q+ = Q + ln((1 - pd) / (1 - pf))  (z = 0).

Looks are assumed independent given the cell's state, so the evidence of many looks (from any UAV) adds.
The prior Q0 = logit(p0) defaults to (expected targets) / (free cells): with pd = 0.9, pf = 0.1 a single look
moves Q by +-ln 9 = +-2.197, and a cell is declared (P >= 0.9) after about five net positive looks, which keeps
false declarations rare (the chance that an empty cell ever gets m net false alarms is (pf/pd)^m-ish).

Moving targets: between looks the map relaxes toward the prior and spreads to the 4 neighbours,

    P <- (1 - a) P + a mean_4(P),      a = min(0.25, v_t dt / cell)      (diffusion of a random walker)
    Q <- Q0 + (1 - b) (Q - Q0),        b = a / 40                        (evidence ages),

assumptions: one target at most per cell; looks independent; the map of each UAV starts at the common prior.

Symbols -> names: Q ``q``, P ``p``, pd ``pd``, pf ``pf``, Q0 ``q0``, a ``spread``, b ``decay``.
"""

from __future__ import annotations

import numpy as np
from scipy.special import expit

EPS_Q = 30.0  # |Q| is clipped here: P stays within [1e-13, 1 - 1e-13], never exactly 0 or 1


def logit(p: np.ndarray | float) -> np.ndarray | float:
    """Log-odds ln(p / (1 - p))."""
    p = np.asarray(p, dtype=float)
    out = np.log(p) - np.log1p(-p)
    return out if out.ndim else float(out)


def prob(q: np.ndarray | float) -> np.ndarray | float:
    """Probability 1 / (1 + exp(-q)), numerically safe."""
    out = expit(np.clip(np.asarray(q, dtype=float), -EPS_Q, EPS_Q))
    return out if out.ndim else float(out)


def look_increments(pd: float, pf: float) -> tuple[float, float]:
    """(ln(pd/pf), ln((1-pd)/(1-pf))): what a positive and a negative look add to Q."""
    return float(np.log(pd / pf)), float(np.log((1.0 - pd) / (1.0 - pf)))


def bayes_update(p: np.ndarray, z: np.ndarray, pd: float, pf: float) -> np.ndarray:
    """Bayes' rule in probability space (the reference the log-odds form must match)."""
    p = np.asarray(p, dtype=float)
    z = np.asarray(z, dtype=bool)
    like_t = np.where(z, pd, 1.0 - pd)
    like_n = np.where(z, pf, 1.0 - pf)
    return p * like_t / (p * like_t + (1.0 - p) * like_n)


def observation_delta(seen: np.ndarray, detected: np.ndarray, pd: float, pf: float) -> np.ndarray:
    """Increment of Q over a window: ln(pd/pf) where seen and detected, ln((1-pd)/(1-pf)) where seen only."""
    pos, neg = look_increments(pd, pf)
    return np.where(seen, np.where(detected, pos, neg), 0.0)


def clip_q(q: np.ndarray) -> np.ndarray:
    """Keep Q finite (in place); returns q."""
    np.clip(q, -EPS_Q, EPS_Q, out=q)
    return q


def entropy_bits(q: np.ndarray, mask: np.ndarray) -> float:
    """Mean binary entropy (bits per cell) of the free cells ``mask``."""
    p = np.clip(np.asarray(prob(q[mask])), 1e-15, 1 - 1e-15)
    h = -(p * np.log2(p) + (1 - p) * np.log2(1 - p))
    return float(h.mean()) if h.size else 0.0


def moving_target_rates(speed_m_s: float, dt_s: float, cell_m: float) -> tuple[float, float]:
    """(spread a, decay b) per control step for targets of speed ``speed_m_s``."""
    a = min(0.25, speed_m_s * dt_s / cell_m)
    return a, a / 40.0


def relax(q: np.ndarray, q0: float, free: np.ndarray, spread: float, decay: float) -> np.ndarray:
    """One step of the moving-target model on map ``q`` (ny, nx); non-free cells keep the prior."""
    if spread <= 0 and decay <= 0:
        return q
    p = np.asarray(prob(q))
    p = np.where(free, p, 0.0)
    cnt = np.zeros_like(p)
    acc = np.zeros_like(p)
    f = free.astype(float)
    acc[1:, :] += p[:-1, :]
    cnt[1:, :] += f[:-1, :]
    acc[:-1, :] += p[1:, :]
    cnt[:-1, :] += f[1:, :]
    acc[:, 1:] += p[:, :-1]
    cnt[:, 1:] += f[:, :-1]
    acc[:, :-1] += p[:, 1:]
    cnt[:, :-1] += f[:, 1:]
    mean = np.where(cnt > 0, acc / np.maximum(cnt, 1), p)
    p = (1.0 - spread) * p + spread * mean
    p = np.clip(p, 1e-14, 1 - 1e-14)
    out = np.asarray(logit(p))
    out = q0 + (1.0 - decay) * (out - q0)
    return np.where(free, out, q0)


def resolved(q: np.ndarray, q0: float, p_declare: float, p_clear: float, neg: float) -> tuple[np.ndarray, np.ndarray]:
    """Masks (declared, cleared) of a map.

    Declared: P >= p_declare. Cleared: P <= p_clear *and* the evidence Q - Q0 is at least one missed look
    (``neg`` = ln((1-pd)/(1-pf)) < 0) below the prior, so that a cell is not called clear from the prior alone.
    """
    declared = q >= logit(p_declare)
    cleared = (q <= logit(p_clear)) & (q - q0 <= neg * 0.999)
    return declared, cleared
