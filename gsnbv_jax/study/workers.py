"""Jobs in threads that the main thread can abandon: compiles that Ctrl-C need not wait for.

XLA's compile releases the GIL, so several compiles in threads overlap, and the main
thread can run trials meanwhile; but a main thread blocked inside a compile (or
joining its threads) sees Ctrl-C only when the compile returns, a minute later on a
CPU. A ``Pool`` runs each job in a daemon thread, and ``wait`` waits in short steps,
so a KeyboardInterrupt reaches the main thread at once; the threads still compiling
are then left behind (``abandoned()``), and the command exits through ``os._exit``
without joining them (``cli._interrupted``).
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Hashable, Iterable

TICK_S = 0.25  # how often a waiting main thread wakes: Ctrl-C acts within this
_abandoned: list[threading.Thread] = []


def abandoned() -> bool:
    """Whether a Ctrl-C or an error left jobs running (the process must not join them)."""
    return any(t.is_alive() for t in _abandoned)


class Pool:
    """``workers`` daemon threads taking jobs in the order submitted."""

    def __init__(self, workers: int):
        self._todo: queue.Queue = queue.Queue()
        self._finished: queue.Queue = queue.Queue()
        self._results: dict = {}
        self._threads = [threading.Thread(target=self._work, daemon=True) for _ in range(workers)]
        self._busy: set[threading.Thread] = set()
        self._started = False

    def submit(self, jobs: dict[Hashable, Callable[[], object]]) -> None:
        for key, job in jobs.items():
            self._todo.put((key, job))
        if not self._started:
            self._started = True
            for t in self._threads:
                t.start()

    def _work(self) -> None:
        while True:
            key, job = self._todo.get()
            if job is None:  # the pool is closed
                return
            self._busy.add(threading.current_thread())
            try:
                self._finished.put((key, True, job()))
            except BaseException as err:  # noqa: BLE001 - handed to the main thread
                self._finished.put((key, False, err))
            finally:
                self._busy.discard(threading.current_thread())

    def wait(
        self,
        keys: Iterable[Hashable],
        on_done: Callable[[Hashable], None] | None = None,
        on_tick: Callable[[], None] | None = None,
    ) -> dict:
        """{key: result} once every job of ``keys`` is done; ``on_done(key)`` as each
        (of these or others) finishes, ``on_tick()`` every ``TICK_S`` s meanwhile. A job's
        exception is raised here; KeyboardInterrupt abandons the pool at once."""
        keys = list(keys)
        try:
            while any(k not in self._results for k in keys):
                try:
                    key, ok, value = self._finished.get(timeout=TICK_S)
                except queue.Empty:
                    if on_tick is not None:
                        on_tick()
                    continue
                if not ok:
                    self.close()
                    raise value
                self._results[key] = value
                if on_done is not None:
                    on_done(key)
        except KeyboardInterrupt:
            self.abandon()
            raise
        return {k: self._results[k] for k in keys}

    def done(self, keys: Iterable[Hashable]) -> int:
        """How many of ``keys`` a ``wait`` has already seen finish."""
        return sum(k in self._results for k in keys)

    def close(self) -> None:
        """Start nothing more; the threads end after their current job."""
        while True:
            try:
                self._todo.get_nowait()
            except queue.Empty:
                break
        for _ in self._threads:
            self._todo.put((None, None))

    def abandon(self) -> None:
        """Close, and leave the jobs still running behind (``abandoned()``)."""
        self.close()
        _abandoned.extend(set(self._busy))
