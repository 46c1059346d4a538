"""The bundle-add loop of :mod:`masc.tasking.bundle` compiled with numba, for the two built-in scores.

Long bundles (depth M) make the vectorised bundle phase pay ~100 small array operations per added task; here
the same greedy loop (CBBA_BundleAdd.m / CBBA_ComputeBids.m, steps 1-4 of :mod:`masc.tasking.bundle`) runs
as scalar code: every slot of the path for every compatible task not in it, with exactly the expressions
of :class:`~masc.tasking.scoring.MitScore` and :class:`~masc.tasking.scoring.PathFuelScore` in the same
order (``arrival = (t_prev + d_prev) + |q_prev - q_j| / v``, ``maxStart = min(e_j, (t_next - d_j) -
|q_j - q_next| / v)``, ``reward = c_j exp(-lambda_j (minStart - s_j))``), the same strict ``>`` scans and
tie-breaks, so the bundle, path, times, scores and bids are the same bits (``tests/tasking`` compares it
with the vectorised loop on random instances). After an insertion it re-scores only the two slots the
insertion created, and scans every slot only for a task whose best slot was the split one and got worse
(the argument of :mod:`masc.tasking.bundle`); the score (and its ``exp``) is computed only where the
window is feasible.

Other score functions always use the vectorised loop. numba is optional (see
:mod:`masc.tasking.consensus_kernel`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from masc.tasking.consensus_kernel import LazyKernel, _import_numba
from masc.tasking.problem import Problem


def _build() -> Callable[..., Any]:
    _import_numba()
    import masc.tasking._bundle_jit as _bundle_jit

    return _bundle_jit.bundle_add  # type: ignore[no-any-return]


def bundle_add(
    prob: Problem,
    path_fuel: bool,
    agent: int,
    row: int,
    plan: Any,
    winners: np.ndarray,
    winner_bids: np.ndarray,
    bid_warping: bool,
    eps: float,
) -> bool:
    """:func:`masc.tasking.bundle.bundle_add` for the built-in scores; call :func:`available` first."""
    kernel = _LAZY.kernel
    assert kernel is not None
    cap = min(prob.max_depth, prob.n_tasks) + 1
    n_path = len(plan.path)
    path = np.zeros(cap, dtype=np.int64)
    times = np.zeros(cap)
    scores = np.zeros(cap)
    bundle = np.zeros(cap, dtype=np.int64)
    bundle_bids = np.zeros(cap)
    path[:n_path] = plan.path
    times[:n_path] = plan.times
    scores[:n_path] = plan.scores
    bundle[:n_path] = plan.bundle
    bundle_bids[:n_path] = plan.bundle_bids
    # best slots of the plan's current path from the previous call, kept while the path is unchanged (a
    # release or any edit drops them, see AgentPlan)
    kept = plan._kernel_bids
    valid = kept is not None and kept[0].shape[0] == prob.n_tasks
    if kept is None or not valid:
        kept = (np.zeros(prob.n_tasks), np.full(prob.n_tasks, -1, dtype=np.int64), np.full(prob.n_tasks, -1.0))
    n_new, new_bid = kernel(
        int(agent),
        int(prob.max_depth),
        path,
        times,
        scores,
        bundle,
        bundle_bids,
        n_path,
        winners,
        winner_bids,
        prob.compat[row],
        prob.start,
        prob.end.astype(float),
        prob.duration,
        prob.value,
        prob.lam,
        prob.dist_at[row],
        prob.dist_tt,
        float(prob.nom_vel[row]),
        float(prob.avail[row]),
        float(prob.fuel[row]),
        bool(path_fuel),
        bool(bid_warping),
        float(eps),
        kept[0],
        kept[1],
        kept[2],
        bool(valid),
    )
    if n_new != n_path:
        plan.path = path[:n_new].tolist()
        plan.times = times[:n_new].tolist()
        plan.scores = scores[:n_new].tolist()
        plan.bundle = bundle[:n_new].tolist()
        plan.bundle_bids = bundle_bids[:n_new].tolist()
        plan.invalidate()
    plan._kernel_bids = kept if n_new < min(prob.max_depth, prob.n_tasks) else None
    return bool(new_bid)


_LAZY = LazyKernel(_build)


def available() -> bool:
    """True when numba imports (the kernel is compiled on first use and cached)."""
    return _LAZY.available()


def warm() -> bool:
    """True when the kernel already ran in this process."""
    return _LAZY.warm()
