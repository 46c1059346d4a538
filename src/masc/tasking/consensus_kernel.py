"""One round of CBBA consensus compiled with numba: the decision table of :mod:`masc.tasking.consensus`, scalar.

The vectorised :func:`~masc.tasking.consensus.apply_message` handles one sender at a time over all its
receivers, so a round on a dense graph costs N^2 M element operations times the ~60 array passes of the
table; here the same rules run as one loop over (sender, receiver, task) with no temporaries. The order is
the same (senders in increasing index, each against the receiver's current entries, timestamps after
each sender), the comparisons are the same IEEE operations, so the result is identical bit for bit
(``tests/tasking`` runs both on random rounds).

An exact shortcut keeps a dense round from reading every row pair (see :mod:`masc.tasking._consensus_jit`):
a sender that knows nothing newer than the receiver about any third agent can change only the tasks it
claims or the receiver holds for it.

numba is optional (the ``fast`` extra). :func:`available` says whether it imports; the first call compiles
the kernel (about 2 s) and caches the machine code next to this module (``__pycache__``), so later
processes load it in milliseconds.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np


class LazyKernel:
    """A compiled kernel built on first use; ``available()`` is False when numba does not import (the numpy
    path gives the same results), and the build is tried once per process."""

    def __init__(self, build: Callable[[], Callable[..., Any]]) -> None:
        self._build = build
        self._tried = False
        self.kernel: Callable[..., Any] | None = None

    def available(self) -> bool:
        if not self._tried:
            self._tried = True
            try:
                self.kernel = self._build()
            except Exception:  # noqa: BLE001 -- not installed, or an import that fails: the numpy path is the same
                self.kernel = None
        return self.kernel is not None

    def warm(self) -> bool:
        """True when the kernel already ran in this process (machine code loaded: a further call costs no
        import, compile or cache load)."""
        return self.kernel is not None and bool(getattr(self.kernel, "signatures", None))


def _import_numba() -> Any:
    """numba, imported past a module that shadows coverage.py (:func:`masc.core.compiled.import_numba`)."""
    from masc.core.compiled import import_numba

    return import_numba()


def _build() -> Callable[..., None]:
    _import_numba()
    import masc.tasking._consensus_jit as _consensus_jit

    return _consensus_jit.consensus_round  # type: ignore[no-any-return]


def consensus_round(
    Z: np.ndarray,
    Y: np.ndarray,
    S: np.ndarray,
    receivers_of: Mapping[int, np.ndarray],
    round_t: float,
    eps: float,
) -> None:
    """Apply every sender's message (``Z``, ``Y``, ``S`` as they are now, i.e. as sent) in place.

    Call :func:`available` first; ``receivers_of`` maps a sender to its receivers.
    """
    kernel = _LAZY.kernel
    assert kernel is not None
    n, m = Z.shape
    senders = np.array(sorted(receivers_of), dtype=np.int64)
    counts = np.array([len(receivers_of[int(k)]) for k in senders], dtype=np.int64)
    recv = (
        np.concatenate([np.asarray(receivers_of[int(k)], dtype=np.int64) for k in senders])
        if senders.size
        else np.zeros(0, dtype=np.int64)
    )
    send = np.repeat(senders, counts)
    order = np.lexsort((send, recv))  # by receiver, then sender
    from_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(recv, minlength=n), out=from_ptr[1:])
    claim_rows, claims = np.nonzero(Z == np.arange(n)[:, None])
    own_ptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(claim_rows, minlength=n), out=own_ptr[1:])
    others = ~np.eye(n, dtype=bool)
    s_max = np.where(others, S, -np.inf).max(axis=1)
    s_min = np.where(others, S, np.inf).min(axis=1)
    kernel(
        Z,
        Y,
        S,
        Z.copy(),
        Y.copy(),
        S.copy(),
        from_ptr,
        send[order],
        own_ptr,
        claims.astype(np.int64),
        s_max,
        s_min,
        np.full((n, n), -1, dtype=np.int64),
        np.full((n, m), -1, dtype=np.int64),
        np.full((n, m), -1, dtype=np.int64),
        np.empty(2 * m + 1, dtype=np.int64),
        float(round_t),
        float(eps),
    )


_LAZY = LazyKernel(_build)


def available() -> bool:
    """True when numba imports (the kernel is compiled on first use)."""
    return _LAZY.available()


def warm() -> bool:
    """True when the kernel already ran in this process."""
    return _LAZY.warm()
