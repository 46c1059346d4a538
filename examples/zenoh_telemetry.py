"""Listen to the telemetry of a run whose agents are OS processes over zenoh, as a ground station would.

Follow a run that is already going (its world listens on the endpoint of its ``runtime.zenoh.listen``)::

    masc coverage run my-coverage.yaml --transport zenoh          # runtime: {zenoh: {listen: tcp/127.0.0.1:7447}}
    PYTHONPATH=src python examples/zenoh_telemetry.py --connect tcp/127.0.0.1:7447 --seconds 30

or, with no ``--connect``, start a short coverage run over zenoh here and follow it (what ``run()`` does).
Every agent publishes a :class:`masc.transports.wire.Telemetry` (its typed report after each step) on
``masc/<run>/telemetry/<i>`` while someone subscribes; this script subscribes to ``masc/*/telemetry/*``.
"""

from __future__ import annotations

import argparse
import threading
import time
from collections import Counter
from typing import Any

import masc.transports  # noqa: F401  (registers the zenoh transport)
import masc.transports.keys as keys
import masc.transports.wire as wire
from masc.coverage.runner import simulate
from masc.scenario.coverage import CoverageScenario
from masc.sim.registry import load_packaged_scenario
from masc.transports.session import join_session, resolve_listen


class TelemetryLog:
    """What the listener heard: samples per agent and each agent's latest telemetry."""

    def __init__(self) -> None:
        self.samples: Counter[int] = Counter()
        self.latest: dict[int, wire.Telemetry] = {}
        self._lock = threading.Lock()

    def __call__(self, sample: Any) -> None:  # called on zenoh's thread
        tel = wire.decode(sample.payload.to_bytes())
        if isinstance(tel, wire.Telemetry):
            with self._lock:
                self.samples[tel.agent] += 1
                self.latest[tel.agent] = tel


def listen(endpoint: str, seconds: float, log: TelemetryLog, until: threading.Event | None = None) -> None:
    """Subscribe to every run's telemetry through the world at ``endpoint`` for ``seconds`` (or until set)."""
    session = join_session(endpoint)
    try:
        sub = session.declare_subscriber(keys.telemetry("*", "*"), log)
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline and not (until is not None and until.is_set()):
            time.sleep(0.05)
        sub.undeclare()
    finally:
        session.close()


def run(n_uavs: int = 3, horizon_s: float = 20.0, seconds: float = 120.0) -> dict[str, Any]:
    """Start a short coverage run (seed's Matlab excerpt) over zenoh in a thread, follow its telemetry, and
    return what was heard: ``{"samples": {agent: count}, "steps": n, "last_step": {agent: k}}``."""
    endpoint = resolve_listen("tcp/127.0.0.1:0")
    base = load_packaged_scenario("coverage-matlab.yaml", CoverageScenario)
    runtime = base.runtime.model_copy(
        update={"transport": "zenoh", "zenoh": base.runtime.zenoh.model_copy(update={"listen": endpoint})}
    )
    scenario = base.model_copy(update={"n_uavs": n_uavs, "horizon_s": horizon_s, "runtime": runtime, "seed": 100})
    log = TelemetryLog()
    finished = threading.Event()
    outcome: dict[str, Any] = {}

    def fly() -> None:
        try:
            outcome["result"] = simulate(scenario)
        finally:
            finished.set()

    world = threading.Thread(target=fly, name="coverage-world")
    world.start()
    listen(endpoint, seconds, log, until=finished)
    world.join(timeout=seconds)
    result = outcome.get("result")
    return {
        "samples": dict(log.samples),
        "steps": None if result is None else len(result.t) - 1,
        "last_step": {i: tel.k for i, tel in log.latest.items()},
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--connect", help="the world's endpoint, e.g. tcp/127.0.0.1:7447 (default: start a run)")
    parser.add_argument("--seconds", type=float, default=30.0, help="how long to listen, s")
    args = parser.parse_args()
    if args.connect is None:
        print(run())
        return
    log = TelemetryLog()
    listen(args.connect, args.seconds, log)
    for agent in sorted(log.samples):
        tel = log.latest[agent]
        print(f"agent {agent}: {log.samples[agent]} samples, last step {tel.k} (t = {tel.t:.1f} s): {tel.report}")


if __name__ == "__main__":
    main()
