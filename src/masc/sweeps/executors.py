"""Where a sweep's runs execute: a local process pool (the default) or a Dask cluster.

Both take the runs in the sweep's order and yield each worker's row as it completes. At most ``window`` runs
are in flight at once, so a sweep of a million runs does not queue a million futures, and an interrupted
sweep has few runs to cancel. A worker that dies (killed, out of memory) turns the runs it held into failed
rows and the sweep goes on; closing the executor (also on an interrupt) ends every process it started.
"""

from __future__ import annotations

import itertools
import multiprocessing
import os
import signal
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, Protocol

from masc.core.errors import MascError
from masc.sweeps.spec import RunTask
from masc.sweeps.worker import run_one

RunFn = Callable[[RunTask], dict[str, Any]]

CONNECT_TIMEOUT_S = 20.0
"""How long to wait for a Dask scheduler to answer, and then for it to have a worker."""


class SweepError(MascError):
    """A sweep cannot start: no scheduler at the address, no workers, dask not installed."""


class Executor(Protocol):
    name: str
    workers: int

    def run(self, tasks: Sequence[RunTask]) -> Iterator[dict[str, Any]]: ...

    def close(self) -> None: ...


def failed_row(task: RunTask, error: str) -> dict[str, Any]:
    """The row of a run that no worker finished (its worker died)."""
    return {
        "run": task.key,
        "seed": task.seed,
        "status": "failed",
        "error": error,
        "run_s": None,
        "worker": None,
        "parameters": dict(task.parameters),
        "metrics": {},
    }


def _ignore_interrupts() -> None:
    """A pool worker leaves Ctrl-C to the sweep (which records what finished, then ends the workers): the
    terminal sends SIGINT to the whole process group, and a worker's own KeyboardInterrupt would only print."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _warm() -> int:
    """A no-op a new worker runs first: it imports the toolboxes once, before the clock of any run starts."""
    from masc.sim.registry import discover

    return len(discover())


class LocalPool:
    """``workers`` processes on this machine (started from a fork server: no threads of ours are copied)."""

    name = "local"

    def __init__(self, workers: int | None = None, fn: RunFn = run_one, window: int | None = None) -> None:
        self.workers = max(1, int(workers or os.cpu_count() or 1))
        self.fn = fn
        self.window = window or 4 * self.workers
        self._pool: ProcessPoolExecutor | None = None

    def _new_pool(self) -> ProcessPoolExecutor:
        context = multiprocessing.get_context("forkserver")
        return ProcessPoolExecutor(max_workers=self.workers, mp_context=context, initializer=_ignore_interrupts)

    def warm_up(self) -> None:
        """Start every worker and import the toolboxes in each (a sweep's first runs then measure runs only)."""
        if self._pool is None:
            self._pool = self._new_pool()
        for f in [self._pool.submit(_warm) for _ in range(self.workers)]:
            f.result()

    def run(self, tasks: Sequence[RunTask]) -> Iterator[dict[str, Any]]:
        pending: dict[Future[dict[str, Any]], RunTask] = {}
        queue = iter(tasks)
        carry: RunTask | None = None  # a run the pool refused because it broke meanwhile: the next pool's first
        while True:
            broken = False
            while len(pending) < self.window:
                task = carry if carry is not None else next(queue, None)
                carry = None
                if task is None:
                    break
                if self._pool is None:
                    self._pool = self._new_pool()
                try:
                    pending[self._pool.submit(self.fn, task)] = task
                except BrokenProcessPool:  # a worker died since the last wait: this run did not start
                    carry, broken = task, True
                    break
            if not pending and carry is None:
                return
            if not broken:
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for fut in done:
                    task = pending.pop(fut)
                    try:
                        yield fut.result()
                    except BrokenProcessPool:
                        broken = True
                        yield failed_row(task, "the worker process died during this run (killed or out of memory)")
            if broken:  # every other run in the broken pool is lost too: record them, go on with a new pool
                for fut, task in list(pending.items()):
                    try:
                        yield fut.result()
                    except BrokenProcessPool:
                        yield failed_row(task, "the worker process died during this run or while it was queued")
                pending.clear()
                self._terminate()

    def _terminate(self) -> None:
        pool, self._pool = self._pool, None
        if pool is None:
            return
        # ProcessPoolExecutor (before Python 3.14) cannot stop a running task: terminate its processes, or a
        # long run would hold an interrupted sweep open until it finished
        for proc in list(getattr(pool, "_processes", {}).values()):
            if proc.is_alive():
                proc.terminate()
        pool.shutdown(wait=True, cancel_futures=True)

    def close(self) -> None:
        self._terminate()


class DaskCluster:
    """The workers of a running Dask scheduler at ``address`` (``tcp://HOST:8786``).

    Each worker must be able to import this version of masc (the same installation as here).
    """

    name = "dask"

    def __init__(
        self, address: str, fn: RunFn = run_one, window: int | None = None, timeout_s: float = CONNECT_TIMEOUT_S
    ) -> None:
        try:
            from distributed import Client
        except ImportError:
            raise SweepError(
                "--scheduler: needs dask.distributed; install the sweeps extra (pip install 'masc[sweeps]')"
            ) from None
        self.address = address
        try:
            self.client = Client(address, timeout=timeout_s, set_as_default=False)
        except (OSError, TimeoutError) as err:
            raise SweepError(f"--scheduler {address}: no Dask scheduler answered ({err})") from None
        try:
            self.client.wait_for_workers(1, timeout=timeout_s)
        except (OSError, TimeoutError):
            self.client.close()
            raise SweepError(
                f"--scheduler {address}: the scheduler has no workers (waited {timeout_s:.0f} s)"
            ) from None
        self.workers = max(1, len(self.client.scheduler_info(n_workers=-1).get("workers", {})))
        self.fn = fn
        self.window = window or 32 * self.workers
        self._live: dict[Any, Any] = {}

    def warm_up(self) -> None:
        self.client.run(_warm)

    def run(self, tasks: Sequence[RunTask]) -> Iterator[dict[str, Any]]:
        from distributed import as_completed

        queue = iter(tasks)
        by_key: dict[Any, RunTask] = {}

        def submit(batch: list[RunTask]) -> list[Any]:
            """Send a batch in one message (a submit per run costs a round trip each); pure=False: two runs
            with equal inputs are still two runs, and each key says which run it is."""
            if not batch:
                return []
            keys = [f"masc-run-{t.key}-{os.urandom(4).hex()}" for t in batch]
            futures = self.client.map(self.fn, batch, key=keys, pure=False)
            for fut, task in zip(futures, batch, strict=True):
                by_key[fut.key] = task
                self._live[fut.key] = fut
            return list(futures)

        first = submit(list(itertools.islice(queue, self.window)))
        if not first:
            return
        # each batch is what finished since the last one was taken: its results come in one gather. New runs are
        # sent when half the window is free, half a window at a time: the scheduler's cost is per graph it is
        # sent, so a run at a time would cost a graph each
        completed = as_completed(first, loop=self.client.loop)
        for batch in completed.batches():
            finished = [f for f in batch if f.status == "finished"]
            gathered = self.client.gather(finished, errors="skip")
            if len(gathered) == len(finished):
                results = {f.key: r for f, r in zip(finished, gathered, strict=True)}
            else:  # a result was lost on the way (its worker died after the run): fetch one by one to tell which
                results = {f.key: r for f in finished for r in self.client.gather([f], errors="skip")}
            for fut in batch:
                task = by_key.pop(fut.key)
                self._live.pop(fut.key, None)
                if isinstance(results.get(fut.key), dict):
                    yield results[fut.key]
                else:  # run_one never raises: this is a worker that died (KilledWorker) or a cancelled task
                    err = fut.exception() if fut.status == "error" else fut.status
                    yield failed_row(task, f"the Dask worker could not finish this run ({err!r})")
                fut.release()
            if len(self._live) <= self.window // 2:
                completed.update(submit(list(itertools.islice(queue, self.window - len(self._live)))))

    def close(self) -> None:
        try:
            if self._live:
                self.client.cancel(list(self._live.values()))
                self._live.clear()
        finally:
            self.client.close()
