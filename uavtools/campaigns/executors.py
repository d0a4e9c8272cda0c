"""Where the chunks run: in this process, in local worker processes (``concurrent.futures``), or on
a Dask distributed cluster. uavtools schedules nothing itself: each executor gets the chunks as
independent tasks and hands back their records as they finish.

A Dask cluster on several hosts::

    dask scheduler                          # on one host: prints tcp://HOST:8786
    dask worker tcp://HOST:8786 --nworkers 4 --nthreads 1     # on every host, with uavtools installed
    uavtools campaign SPEC.toml --dask tcp://HOST:8786 --out /shared/results

Workers write each record into the results folder when they can reach it (a shared filesystem);
the client writes every record it receives too, so a folder only the client sees works as well.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import sys
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Callable, Optional, Sequence

from ..errors import InputError
from .cases import run_chunk
from .spec import CampaignSpec, Case

__all__ = ["run_serial", "run_processes", "run_dask", "ExecutorReport"]


class ExecutorReport:
    """What an executor could not run (chunks lost with a dead worker), and why; and, for a cluster,
    how many workers it had (``workers``: None where the caller chose the number)."""

    def __init__(self):
        self.lost: list[Case] = []
        self.reasons: list[str] = []
        self.workers: Optional[int] = None

    def lose(self, cases: Sequence[Case], reason: str) -> None:
        self.lost.extend(cases)
        if reason not in self.reasons:
            self.reasons.append(reason)


def run_serial(spec: CampaignSpec, chunks: Sequence[tuple], folder: Optional[str],
               on_records: Callable[[list], None]) -> ExecutorReport:
    """Every chunk in this process, in order (the plain loop the others are measured against)."""
    for cases, recorded in chunks:
        on_records(run_chunk(spec, cases, folder, recorded))
    return ExecutorReport()


def _context():
    # fork starts a worker in milliseconds with uavtools already imported; where it is not
    # available (macOS, Windows), spawn
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("fork" if "fork" in methods and sys.platform == "linux" else "spawn")


#: how often a worker looks whether the process that started it is still there, s
PARENT_POLL_S = 0.5


def _exit_with_parent(parent_pid: int) -> None:
    """A daemon thread that ends this worker when the campaign's process is gone (killed with
    SIGKILL, it cannot tell its workers): they would otherwise wait for work for ever. What the
    worker was flying is lost; ``--resume`` runs it again."""
    import time

    def watch():
        while True:
            time.sleep(PARENT_POLL_S)
            if os.getppid() != parent_pid:
                os._exit(70)
    threading.Thread(target=watch, name="uavtools-parent-watch", daemon=True).start()


def _warm(parent_pid: Optional[int] = None) -> None:
    """Import what every case needs once in a new worker, before its first chunk, and watch the
    campaign's process (:func:`_exit_with_parent`). Ctrl-C is the client's to handle: a worker
    finishes its chunk (the client cancels the others)."""
    if parent_pid is not None:
        _exit_with_parent(parent_pid)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    import importlib
    for module in ("linearization", "simulation", "control.sil"):
        importlib.import_module(f"..{module}", __package__)


@contextlib.contextmanager
def _interrupt_flag():
    """SIGINT sets a flag instead of raising inside ``concurrent.futures.wait`` (a KeyboardInterrupt
    there can leave a future's lock held, and the pool's shutdown then waits forever)."""
    flag = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield flag
        return
    previous = signal.signal(signal.SIGINT, lambda signum, frame: flag.set())
    try:
        yield flag
    finally:
        signal.signal(signal.SIGINT, previous)


def run_processes(spec: CampaignSpec, chunks: Sequence[tuple], folder: Optional[str],
                  on_records: Callable[[list], None], workers: int) -> ExecutorReport:
    """The chunks on ``workers`` local processes (``concurrent.futures.ProcessPoolExecutor``).

    A worker that dies (killed, out of memory) loses the case it was running; the pool then stops,
    and the cases not run are reported for ``--resume``.
    """
    report = ExecutorReport()
    pending = {}
    with _interrupt_flag() as interrupted, \
            ProcessPoolExecutor(max_workers=workers, mp_context=_context(), initializer=_warm,
                                initargs=(os.getpid(),)) as pool:
        for cases, recorded in chunks:
            pending[pool.submit(run_chunk, spec, cases, folder, recorded)] = cases
        while pending:
            if interrupted.is_set():
                for future in pending:
                    future.cancel()      # the chunks not started; the running ones finish
            done, _ = wait(pending, timeout=0.2, return_when=FIRST_COMPLETED)
            for future in done:
                cases = pending.pop(future)
                if future.cancelled():
                    continue
                try:
                    on_records(future.result())
                except BrokenProcessPool:
                    report.lose(cases, "a worker process died")
                except Exception as exc:       # a chunk that failed as a whole (e.g. a full disk)
                    report.lose(cases, f"a chunk failed: {type(exc).__name__}: {exc}")
    if interrupted.is_set():
        raise KeyboardInterrupt
    return report


def run_dask(spec: CampaignSpec, chunks: Sequence[tuple], folder: Optional[str],
             on_records: Callable[[list], None], address) -> ExecutorReport:
    """The chunks on a Dask distributed cluster.

    Parameters
    ----------
    address : str or distributed.Client
        The scheduler's address (``tcp://host:8786``), or a client already connected.

    A lost worker's tasks are run again by Dask on another worker; a chunk that fails on every
    worker Dask tries is reported for ``--resume``.
    """
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise InputError("needs the 'distributed' package (pip install 'dask[distributed]')", field="--dask") from None
    report = ExecutorReport()
    own = not isinstance(address, Client)
    try:
        client = Client(address, timeout="20s") if own else address
    except (OSError, TimeoutError) as exc:
        raise InputError(f"cannot reach a Dask scheduler at {address!r} ({exc})", field="--dask") from None
    try:
        futures = {client.submit(run_chunk, spec, cases, folder, recorded, pure=False): cases
                   for cases, recorded in chunks}
        try:
            for future in as_completed(futures):
                try:
                    records = future.result()
                except Exception as exc:      # KilledWorker and the like: the chunk is lost
                    report.lose(futures[future], f"the Dask worker failed ({type(exc).__name__}: {exc})")
                    continue
                try:
                    on_records(records)
                except Exception as exc:      # here, e.g. a full disk
                    report.lose(futures[future], f"recording a chunk failed: {type(exc).__name__}: {exc}")
        except BaseException:
            client.cancel(list(futures))
            raise
        report.workers = len(client.scheduler_info().get("workers", {})) or None
    finally:
        if own:
            client.close()
    return report
