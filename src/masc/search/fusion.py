"""Fusing neighbours' maps (seed Part IV steps 2-3).

Three modes:

* ``consensus`` (the seed's reference, Hu, Xie, Lum & Xu, IEEE TCST 2013): every step each UAV broadcasts its
  whole log-odds map and replaces its own by a Metropolis-weighted average of the maps it heard, then adds its
  own new look:

      Q_i <- w_ii Q_i + sum_{j in N_i} w_ij Q_j + dQ_i,
      w_ij = 1 / (1 + max(d_i, d_j)),   w_ii = 1 - sum_{j in N_i} w_ij

  (d = number of neighbours heard). The weights are doubly stochastic, so the maps agree in the limit, but the
  average of the evidence is kept, not its sum: a look by one UAV counts 1/n once the team agrees.

* ``increments`` (default, exact): a look is a *record* (origin UAV o, sequence number s, time, a window of
  cells with two bit masks: seen, detected). Its effect dQ on the map is computed by the receiver from the
  bit masks (``belief.observation_delta``). Every UAV keeps the set of (o, s) it has applied, so a record that
  arrives twice (relayed along two paths, resent after a loss) is applied once: Q_i = Q0 + sum of distinct
  records. Records reach UAVs out of range by relaying: each message carries the sender's *have vector*
  (per origin, the length of the prefix of sequence numbers it holds); a UAV resends a record that a
  neighbour lacks once the neighbour had the chance to hear it from the origin (anti-entropy gossip). Only
  what changed is sent: ~40 bytes per look instead of the whole map.

* ``full_map`` (the baseline of the benchmark): each UAV broadcasts its own evidence map L_i = sum of its own
  looks every step; receivers keep the latest L_j of each sender and use Q_i = Q0 + L_i + sum_j L_j. Exact for
  a connected one-hop team; costs 4 bytes per cell per step.

Symbols -> names: w_ij ``metropolis_weights``, d ``degree``, (o, s) ``Record.origin, Record.seq``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from masc.search.grid import Window


@dataclass(frozen=True)
class Record:
    """One look of one UAV: which cells it saw and where it saw a target."""

    origin: int
    seq: int
    t: float
    window: Window
    seen: np.ndarray  # (nr, nc) bool
    detected: np.ndarray  # (nr, nc) bool

    def size_bytes(self) -> int:
        """Wire size: header (origin u8, seq u32, t f32, r0 c0 u16, nr nc u8) and two bit masks."""
        cells = int(self.seen.size)
        return 15 + 2 * ((cells + 7) // 8)


def metropolis_weights(own_degree: int, nbr_degrees: list[int]) -> tuple[float, list[float]]:
    """(w_ii, [w_ij]) of the Metropolis rule for one agent."""
    w = [1.0 / (1.0 + max(own_degree, d)) for d in nbr_degrees]
    return 1.0 - sum(w), w


@dataclass
class RecordStore:
    """The records one UAV holds, and what it knows its neighbours hold.

    Parameters
    ----------
    n : team size
    me : this UAV's id
    wait_steps : steps to wait before relaying a record a neighbour lacks (it may hear it from the origin)
    resend_steps : steps before sending the same record again
    max_per_message : cap on records relayed in one message
    """

    n: int
    me: int
    wait_steps: int = 2
    resend_steps: int = 6
    max_per_message: int = 64
    records: dict[tuple[int, int], Record] = field(default_factory=dict)
    arrived: dict[tuple[int, int], int] = field(default_factory=dict)
    last_sent: dict[tuple[int, int], int] = field(default_factory=dict)
    prefix: np.ndarray = field(init=False)
    top: np.ndarray = field(init=False)
    nbr_have: dict[int, tuple[np.ndarray, int]] = field(default_factory=dict)
    next_seq: int = 0
    unsent: list[tuple[int, int]] = field(default_factory=list)

    def __post_init__(self) -> None:
        self.prefix = np.zeros(self.n, dtype=np.int64)
        self.top = np.zeros(self.n, dtype=np.int64)

    def new_own(self, t: float, window: Window, seen: np.ndarray, detected: np.ndarray, step: int) -> Record:
        rec = Record(self.me, self.next_seq, t, window, seen, detected)
        self.next_seq += 1
        self.add(rec, step)
        self.unsent.append((rec.origin, rec.seq))
        return rec

    def add(self, rec: Record, step: int) -> bool:
        """Store a record; False when it was already held (a duplicate, to be ignored)."""
        key = (rec.origin, rec.seq)
        if key in self.records:
            return False
        self.records[key] = rec
        self.arrived[key] = step
        o = rec.origin
        self.top[o] = max(self.top[o], rec.seq + 1)
        while (o, int(self.prefix[o])) in self.records:
            self.prefix[o] += 1
        return True

    def heard(self, sender: int, have: np.ndarray, step: int) -> None:
        self.nbr_have[sender] = (np.asarray(have, dtype=np.int64), step)

    def outgoing(self, step: int, recent_steps: int = 4) -> list[Record]:
        """Records to broadcast now: own new looks, and records a recent neighbour is known to lack.

        The records some recent neighbour lacks are, per origin o, the sequence numbers from the smallest
        prefix a neighbour reported, min_j have_j[o], to the top held here; they are taken origin by origin,
        in sequence order, once ``wait_steps`` old and not sent for ``resend_steps``, up to
        ``max_per_message`` relayed records.
        """
        keys: list[tuple[int, int]] = list(self.unsent)
        self.unsent.clear()
        recent = [have for have, when in self.nbr_have.values() if step - when <= recent_steps]
        if recent:
            lo = np.min(np.stack(recent), axis=0)
            chosen = set(keys)
            relayed = 0
            for o in np.flatnonzero(lo < self.top).tolist():
                for s in range(int(lo[o]), int(self.top[o])):
                    key = (o, s)
                    when = self.arrived.get(key)
                    if when is None or key in chosen or step - when < self.wait_steps:
                        continue
                    if step - self.last_sent.get(key, -(10**9)) < self.resend_steps:
                        continue
                    keys.append(key)
                    chosen.add(key)
                    relayed += 1
                    if relayed >= self.max_per_message:
                        break
                if relayed >= self.max_per_message:
                    break
        for key in keys:
            self.last_sent[key] = step
        return [self.records[key] for key in keys]
