"""Executors: independent tasks flown side by side, on local worker processes or a Dask cluster.

Both executors have one small interface, used by the main job (``uavflight run -j N``, the
job's independent flights) and by design sweeps (``uavflight sweep``, one design per task):

* ``submit(key, fn, args)``: run ``fn(*args)`` somewhere; ``fn`` is a module-level function and
  ``args`` are picklable (a sweep's task carries the spec itself, not a path, so that a worker on
  another machine needs no shared disk);
* ``next_done()``: the next :class:`Outcome` to finish, in the order they finish;
* ``pending``: how many are submitted and not yet returned; ``close()`` (or ``with``).

A task whose worker process dies (killed, out of memory, a crash in native code) is run again
once on a fresh worker; if that worker dies too, its outcome is ``lost`` with the reason, and the
other tasks go on. An exception raised by the task itself is its outcome (``ok`` False), not
retried: it would raise again.

:class:`LocalPool` starts its worker processes with ``spawn`` (no state forked from the parent);
each worker asks the kernel (Linux ``prctl(PR_SET_PDEATHSIG)``) to be sent SIGTERM when its parent
dies, so no worker outlives the command, whichever way the command ends (even the parent's
SIGKILL), ignores SIGINT (the terminal interrupts the parent too, which decides) and takes
SIGTERM's default action. While a pool is open in the main thread, SIGTERM there raises
:class:`~uavflight.errors.TerminatedError` (a ``KeyboardInterrupt``: :func:`terminate_as_interrupt`),
so ``finally:`` blocks run and the pool stops its workers on the way out; the kernel sends the
parent-death signal when the *thread* that started a worker ends, so use a pool from the thread
that lives as long as the work (normally the main thread). :func:`run_all` is the common shape on
top: a function over a list of arguments, results in their order. :class:`DaskExecutor`
takes a ``dask.distributed.Client`` (``pip install uavflight[cluster]``);
:func:`local_cluster` starts and stops a ``LocalCluster`` whose scheduler allows one worker death
per task, the same retry rule.
"""

from __future__ import annotations

import contextlib
import importlib
import logging
import os
import re
import signal
import sys
import threading
import time
import traceback
from collections import deque
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from .errors import SimulationError, TerminatedError, UavflightError

T = TypeVar("T")
R = TypeVar("R")

#: A task's worker may die this many times and the task is run again on a new worker [-].
RETRIES = 1
#: How long stopped workers are given to exit before they are killed [s].
GRACE_S = 5.0
_PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


@dataclass(frozen=True)
class Outcome:
    """How one task ended."""

    key: Any
    ok: bool
    value: Any = None
    error: str = ""  # why not ok: the task's exception, or how its worker died
    exception: BaseException | None = None  # the task's own exception, where it could be sent back
    lost: bool = False  # its worker died on every try
    attempts: int = 1  # workers it was given
    wall_s: float = 0.0  # its own run time on the worker that finished it [s]

    def as_error(self, what: str) -> UavflightError:
        """The outcome as the error to raise where a task must not fail (``what`` names it)."""
        return SimulationError(f"{what} {'was lost' if self.lost else 'failed'}: {self.error}")


def default_workers() -> int:
    """One worker per core this process may run on."""
    try:
        return max(len(os.sched_getaffinity(0)), 1)
    except AttributeError:  # pragma: no cover - not Linux
        return max(os.cpu_count() or 1, 1)


#: Local worker processes allowed per core (``-j``, ``--local-cluster``): each is an interpreter
#: with JSBSim, numpy and scipy loaded (about 100 MB); more than a few per core only queue for the
#: cores, and thousands exhaust the machine's memory or process table. A cluster takes more.
JOBS_PER_CORE = 4
#: ... and at least this many on any machine [-].
MIN_JOBS_LIMIT = 16


def max_workers() -> int:
    """The most local worker processes a command starts: :data:`JOBS_PER_CORE` per core, at least
    :data:`MIN_JOBS_LIMIT`."""
    return max(JOBS_PER_CORE * default_workers(), MIN_JOBS_LIMIT)


def check_workers(n: int | None, option: str) -> int | None:
    """``n`` local worker processes (``option`` given on the command line), refused (exit 2) below 1
    or above :func:`max_workers`; None stays None (the default)."""
    if n is None:
        return None
    if n < 1:
        raise UavflightError(f"{option}: must be at least 1, got {n}")
    if n > max_workers():
        raise UavflightError(f"{option}: at most {max_workers()} local worker processes on this machine "
                             f"({JOBS_PER_CORE} per core), got {n}; a Dask cluster (--scheduler) takes more")
    return n


def _timed_call(fn: Callable[..., Any], args: tuple) -> tuple[Any, float]:
    t0 = time.perf_counter()
    value = fn(*args)
    return value, time.perf_counter() - t0


def _die_with_parent(parent_pid: int) -> None:
    """Linux: have the kernel send this process SIGTERM when its parent ends (prctl(2)); exit at
    once if the parent has already gone."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGTERM), 0, 0, 0)
    if os.getppid() != parent_pid:  # the parent died before the request above was made
        os._exit(1)


#: The signal that stopped the run, once one arrived (None before): kept, so that an exception the
#: handler raised and Python dropped (raised inside a ``__del__`` or a weakref callback, printed as
#: "Exception ignored") still stops the run at the next :func:`raise_if_stopped`.
_stopped_by: int | None = None


def _stop(signum: int, frame: Any) -> None:
    global _stopped_by
    _stopped_by = signum
    raise _stop_exception(signum)


def _stop_exception(signum: int) -> KeyboardInterrupt:
    if signum == signal.SIGINT:
        return KeyboardInterrupt()
    return TerminatedError(f"stopped by signal {signal.Signals(signum).name}")


def raise_if_stopped() -> None:
    """Raise again the SIGINT or SIGTERM that arrived while :func:`terminate_as_interrupt` was open
    (its first exception may have been dropped): the points where a run commits to a result (an
    output set renamed into place, a record written, the exit status) call it."""
    if _stopped_by is not None:
        raise _stop_exception(_stopped_by)


@contextlib.contextmanager
def terminate_as_interrupt() -> Iterator[None]:
    """While open, SIGTERM raises :class:`~uavflight.errors.TerminatedError` in the main thread, and
    SIGINT ``KeyboardInterrupt``, both remembered for :func:`raise_if_stopped` (the previous
    handlers are put back afterwards, and the memory cleared when the outermost block ends).
    Outside the main thread it does nothing."""
    global _stopped_by
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    outermost = signal.getsignal(signal.SIGTERM) is not _stop
    previous_hook = sys.unraisablehook
    if outermost:
        _stopped_by = None
        sys.unraisablehook = _quiet_stop_hook(previous_hook)
    previous = signal.signal(signal.SIGTERM, _stop)
    # SIGINT only where Python's own handler has it (not where it is ignored, in a worker)
    ours = signal.getsignal(signal.SIGINT) in (signal.default_int_handler, _stop)
    previous_int = signal.signal(signal.SIGINT, _stop) if ours else None
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
        if previous_int is not None:
            signal.signal(signal.SIGINT, previous_int)
        if outermost:
            _stopped_by = None
            sys.unraisablehook = previous_hook


def _quiet_stop_hook(previous: Callable[[Any], None]) -> Callable[[Any], None]:
    """``sys.unraisablehook`` that drops a stop (the handler's exception, raised where Python cannot
    raise it: a ``__del__``, a gc or weakref callback), which :func:`raise_if_stopped` raises again
    where it can; anything else goes to ``previous`` (Python's "Exception ignored" report)."""
    def hook(unraisable: Any) -> None:
        if not (isinstance(unraisable.exc_value, KeyboardInterrupt) and _stopped_by is not None):
            previous(unraisable)
    return hook


def _worker_main(conn: Any, parent_pid: int, preload: Sequence[str] = ()) -> None:
    """A LocalPool worker: import ``preload``, then run tasks from ``conn`` until told to stop (None)."""
    # Ctrl-C goes to the whole process group: the parent stops the workers itself
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _die_with_parent(parent_pid)
    for name in preload:  # while the parent still prepares the first task; a failure shows there
        with contextlib.suppress(Exception):
            importlib.import_module(name)
    while True:
        try:
            msg = conn.recv()
        except (EOFError, OSError):
            return
        if msg is None:
            return
        task_id, fn, args = msg
        t0 = time.perf_counter()
        try:
            value = fn(*args)
            reply = ("ok", task_id, value, time.perf_counter() - t0)
        except Exception as exc:
            reply = ("err", task_id, (_describe(exc), exc), time.perf_counter() - t0)
        try:
            conn.send(reply)
        except Exception as exc:  # an unpicklable result (or exception)
            why = reply[2][0] if reply[0] == "err" else f"its result could not be sent back: {_describe(exc)}"
            conn.send(("err", task_id, (why, None), reply[3]))


def _describe(exc: BaseException) -> str:
    if isinstance(exc, UavflightError):
        return str(exc)
    frame = traceback.extract_tb(exc.__traceback__)[-1:] if exc.__traceback__ else []
    where = f" (at {frame[0].filename.rsplit('/', 1)[-1]}:{frame[0].lineno})" if frame else ""
    return f"{type(exc).__name__}: {exc}{where}"


@dataclass
class _Task:
    task_id: int
    key: Any
    fn: Callable[..., Any]
    args: tuple
    attempts: int = 0


class _Worker:
    def __init__(self, ctx: Any, preload: Sequence[str] = ()):
        self.conn, child = ctx.Pipe()
        self.process = ctx.Process(target=_worker_main, args=(child, os.getpid(), tuple(preload)), daemon=True)
        self.process.start()
        child.close()
        self.task: _Task | None = None


class LocalPool:
    """Worker processes on this machine (default one per core), each running one task at a time.

    ``preload``: modules each worker imports as it starts, before its first task. A spawned worker
    starts from a bare interpreter; importing numpy, scipy and jsbsim takes it about 0.9 s, which
    a preload spends while the parent is still generating the aircraft.

    ``workers`` is a ceiling: ``prestart`` of them (default one per core, at most ``workers``) start
    at once, the others only when a task waits and every started one is busy, so that a pool never
    has more workers than it was given tasks at once.
    """

    def __init__(self, workers: int | None = None, retries: int = RETRIES, preload: Sequence[str] = (),
                 prestart: int | None = None):
        import multiprocessing

        if workers is not None and workers < 1:
            raise UavflightError(f"workers: must be at least 1, got {workers}")
        self.workers = workers or default_workers()
        self.retries = retries
        self._ctx = multiprocessing.get_context("spawn")
        self._preload = tuple(preload)
        first = min(self.workers, default_workers() if prestart is None else max(prestart, 0))
        self._pool = [_Worker(self._ctx, self._preload) for _ in range(first)]
        self._queue: deque[_Task] = deque()
        self._done: deque[Outcome] = deque()
        self._next_id = 0
        self._closed = False
        self._sigterm = terminate_as_interrupt()
        self._sigterm.__enter__()

    @property
    def pending(self) -> int:
        return len(self._queue) + sum(w.task is not None for w in self._pool) + len(self._done)

    def submit(self, key: Any, fn: Callable[..., Any], args: tuple = ()) -> None:
        if self._closed:
            raise UavflightError("the worker pool is closed")
        self._queue.append(_Task(self._next_id, key, fn, tuple(args)))
        self._next_id += 1
        self._dispatch()

    def _dispatch(self) -> None:
        idle = sum(w.task is None for w in self._pool)
        for _ in range(min(len(self._queue) - idle, self.workers - len(self._pool))):
            self._pool.append(_Worker(self._ctx, self._preload))
        for w in self._pool:
            if w.task is None and self._queue:
                task = self._queue.popleft()
                task.attempts += 1
                w.task = task
                try:
                    w.conn.send((task.task_id, task.fn, task.args))
                except Exception as exc:  # the task cannot be sent: its own outcome
                    w.task = None
                    self._done.append(Outcome(task.key, False, error=f"it could not be sent to a worker: "
                                              f"{_describe(exc)}", attempts=task.attempts))

    def _replace(self, w: _Worker) -> None:
        with contextlib.suppress(Exception):
            w.conn.close()
        w.process.join(timeout=1.0)
        i = self._pool.index(w)
        self._pool[i] = _Worker(self._ctx, self._preload)

    def next_done(self) -> Outcome:
        """Wait for the next task to finish (or be lost) and return how it ended."""
        from multiprocessing.connection import wait

        while not self._done:
            raise_if_stopped()
            busy = [w for w in self._pool if w.task is not None]
            if not busy:
                raise UavflightError("next_done: nothing is pending")
            ready = wait([w.conn for w in busy] + [w.process.sentinel for w in busy])
            for w in busy:
                task = w.task
                assert task is not None
                msg = None
                if w.conn.poll():  # also true at end of file: a worker that died
                    with contextlib.suppress(EOFError, OSError):
                        msg = w.conn.recv()
                if msg is not None:
                    kind, _, value, wall = msg
                    w.task = None
                    if kind == "ok":
                        self._done.append(Outcome(task.key, True, value, attempts=task.attempts, wall_s=wall))
                    else:
                        self._done.append(Outcome(task.key, False, error=value[0], exception=value[1],
                                                  attempts=task.attempts, wall_s=wall))
                elif w.process.sentinel in ready or not w.process.is_alive():
                    w.process.join(timeout=1.0)
                    code = w.process.exitcode
                    w.task = None
                    self._replace(w)
                    if task.attempts <= self.retries:
                        self._queue.appendleft(task)
                    else:
                        self._done.append(Outcome(task.key, False, error=_death(code, task.attempts), lost=True,
                                                  attempts=task.attempts))
            self._dispatch()
        return self._done.popleft()

    def close(self) -> None:
        """Stop every worker now (a task still running is abandoned)."""
        if self._closed:
            return
        self._closed = True
        for w in self._pool:
            if w.task is None:
                with contextlib.suppress(Exception):
                    w.conn.send(None)
        deadline = time.monotonic() + GRACE_S
        for w in self._pool:
            if w.task is not None:
                w.process.terminate()
            w.process.join(timeout=max(deadline - time.monotonic(), 0.05))
            if w.process.is_alive():
                w.process.kill()
                w.process.join(timeout=1.0)
            with contextlib.suppress(Exception):
                w.conn.close()
        self._sigterm.__exit__(None, None, None)

    def __enter__(self) -> LocalPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:  # pragma: no cover - a pool left open
        with contextlib.suppress(Exception):
            self.close()


def _death(code: int | None, attempts: int) -> str:
    how = (f"killed by signal {signal.Signals(-code).name}" if code is not None and code < 0
           else f"exited with status {code}")
    tries = "its worker process" if attempts == 1 else f"each of its {attempts} worker processes"
    return f"{tries} died ({how})"


class DaskExecutor:
    """Tasks on a Dask distributed cluster, through the caller's ``dask.distributed.Client``.

    The scheduler decides the retries of a task whose worker dies (its
    ``distributed.scheduler.allowed-failures``; :func:`local_cluster` sets it to :data:`RETRIES`);
    a task given up that way is ``lost``.
    """

    def __init__(self, client: Any):
        from dask.distributed import as_completed

        self.client = client
        self._as_completed = as_completed([], with_results=False)
        self._keys: dict[str, Any] = {}
        self.workers = max(len(client.scheduler_info().get("workers", {})), 1)

    @property
    def pending(self) -> int:
        return len(self._keys)

    def submit(self, key: Any, fn: Callable[..., Any], args: tuple = ()) -> None:
        future = self.client.submit(_timed_call, fn, tuple(args), pure=False)
        self._keys[future.key] = key
        self._as_completed.add(future)

    def next_done(self) -> Outcome:
        from distributed import KilledWorker

        if not self._keys:
            raise UavflightError("next_done: nothing is pending")
        future = next(self._as_completed)
        key = self._keys.pop(future.key)
        if future.status == "finished":
            value, wall = future.result()
            return Outcome(key, True, value, wall_s=wall)
        exc = future.exception()
        if isinstance(exc, KilledWorker):
            return Outcome(key, False, error=f"its Dask worker died on every try ({exc})", lost=True,
                           attempts=RETRIES + 1)
        return Outcome(key, False, error=_describe(exc) if isinstance(exc, BaseException) else str(exc))

    def close(self) -> None:
        """The client is the caller's: nothing to stop here."""

    def __enter__(self) -> DaskExecutor:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@contextlib.contextmanager
def _quiet_dask() -> Iterator[None]:
    """Dask's own INFO and WARNING lines (a cluster's start and shutdown: closed streams, workers
    stopped) off stderr while the block runs; its errors still show."""
    import logging

    loggers = [logging.getLogger(name) for name in ("distributed", "tornado", "asyncio")]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(logging.ERROR)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels, strict=True):
            lg.setLevel(level)


@contextlib.contextmanager
def local_cluster(workers: int) -> Iterator[DaskExecutor]:
    """A Dask ``LocalCluster`` of ``workers`` single-threaded worker processes, stopped on exit."""
    try:
        import dask
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise UavflightError("--local-cluster needs Dask: pip install 'uavflight[cluster]'") from None
    check_workers(workers, "--local-cluster")
    # the worker's statistical profiler samples every thread's stack each 10 ms (the
    # distributed.worker.profile settings of distributed's distributed.yaml) for the dashboard,
    # which these clusters do not serve: on a machine whose cores the flights fill, it is time
    # taken from them
    with _quiet_dask(), dask.config.set({"distributed.scheduler.allowed-failures": RETRIES,
                                         "distributed.worker.daemon": False,
                                         "distributed.worker.profile.enabled": False,
                                         "logging.distributed": "error"}), \
            LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None,
                         silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        yield DaskExecutor(client)


#: What a scheduler address may be: Dask's schemes over the network, a host (a name, IPv4, or
#: IPv6 in brackets) and a port (``distributed.comm.addressing.parse_address``)
SCHEDULER_ADDRESS = re.compile(r"^(?:(?:tcp|tls|ws|wss|ucx)://)?(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9](?:[A-Za-z0-9.-]*"
                               r"[A-Za-z0-9])?):(\d{1,5})$")
#: How long the scheduler is waited for [s]
SCHEDULER_TIMEOUT_S = 20.0


def check_scheduler_address(address: str) -> str:
    """``address`` if it is a Dask scheduler's address (``tcp://host:8786``); a one-line
    :class:`UavflightError` otherwise (an empty one: an unset ``$DASK_ADDRESS``)."""
    if not address.strip():
        raise UavflightError("--scheduler: the address is empty (an unset variable?); give the scheduler's "
                             "address, such as tcp://host:8786, or leave --scheduler out to fly on this machine")
    m = SCHEDULER_ADDRESS.match(address.strip())
    if m is None or not 1 <= int(m.group(1)) <= 65535:
        raise UavflightError(f"--scheduler: {address!r} is not a Dask scheduler's address; give "
                             "[tcp|tls|ws|wss|ucx://]HOST:PORT, such as tcp://host:8786")
    return address.strip()


def _reach(address: str) -> None:
    """A TCP connection to the scheduler's host and port, opened and closed, before Dask's client
    tries: a port nothing listens on answers at once (connection refused), where Dask retries it
    for :data:`SCHEDULER_TIMEOUT_S`; a host that does not answer is given as long as Dask gives it.
    Every scheme but ``ucx`` runs over TCP; a ``ucx`` address is left to Dask."""
    import socket

    scheme, _, rest = address.rpartition("://")
    if scheme == "ucx":
        return
    host, _, port = rest.rpartition(":")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=SCHEDULER_TIMEOUT_S).close()
    except TimeoutError:
        raise UavflightError(f"--scheduler: cannot reach the Dask scheduler at {address}: no answer within "
                             f"{SCHEDULER_TIMEOUT_S:g} s") from None
    except ConnectionRefusedError:
        raise UavflightError(f"--scheduler: cannot reach the Dask scheduler at {address}: connection refused "
                             f"(nothing listens on port {port} of {host})") from None
    except OSError as exc:  # no route to the host, a name that does not resolve, ...
        why = exc.strerror or " ".join(str(exc).split()) or type(exc).__name__
        raise UavflightError(f"--scheduler: cannot reach the Dask scheduler at {address}: {why}") from None


@contextlib.contextmanager
def dask_scheduler(address: str) -> Iterator[DaskExecutor]:
    """A client of the Dask scheduler at ``address`` (``tcp://host:8786``), closed on exit."""
    address = check_scheduler_address(address)
    try:
        from dask.distributed import Client
    except ImportError:
        raise UavflightError("--scheduler needs Dask: pip install 'uavflight[cluster]'") from None
    _reach(address)
    try:
        with _quiet_dask():
            client = Client(address, timeout=f"{SCHEDULER_TIMEOUT_S:g}s")
    except Exception as exc:  # Dask's own: OSError, TimeoutError, ValueError of a scheme, ...
        why = " ".join(str(exc).split()) or type(exc).__name__
        raise UavflightError(f"--scheduler: cannot reach the Dask scheduler at {address}: {why}") from None
    with client:
        yield DaskExecutor(client)


def run_tasks(executor: Any, tasks: Iterable[tuple[Any, Callable[..., Any], tuple] | None]) -> Iterator[Outcome]:
    """Submit ``(key, fn, args)`` from ``tasks`` and yield each outcome as it finishes.

    ``tasks`` may yield None: submit nothing more until the next outcome is yielded (a task list
    that grows as results come in, such as flights waiting for others). Where ``tasks`` is a plain
    iterable it is all submitted at once.
    """
    it = iter(tasks)
    exhausted = False
    while True:
        while not exhausted:
            try:
                item = next(it)
            except StopIteration:
                exhausted = True
                break
            if item is None:
                break
            key, fn, args = item
            executor.submit(key, fn, args)
        if executor.pending == 0:
            if exhausted:
                return
            continue
        raise_if_stopped()
        yield executor.next_done()


def run_all(fn: Callable[[T], R], args: Sequence[T], jobs: int | None = None,
            on_done: Callable[[T, R], None] | None = None) -> list[R]:
    """``[fn(a) for a in args]`` on ``jobs`` local worker processes (default one per core), in order.

    In this process when ``jobs`` is 1 or there is one argument. ``fn`` and the arguments must be
    picklable (a module-level function, or a ``functools.partial`` of one). ``on_done(arg, result)``
    is called here as each finishes. An exception raised by ``fn`` stops the others and is raised
    here (a function meant to carry on past one bad argument returns its error as data); a task
    whose worker died on every try raises :class:`~uavflight.errors.SimulationError`.
    """
    jobs = max(1, jobs or default_workers())
    results: dict[int, R] = {}
    if jobs == 1 or len(args) <= 1:
        with terminate_as_interrupt():
            for i, a in enumerate(args):
                results[i] = fn(a)
                if on_done is not None:
                    on_done(a, results[i])
    else:
        with LocalPool(min(jobs, len(args))) as pool:
            for outcome in run_tasks(pool, ((i, fn, (a,)) for i, a in enumerate(args))):
                if not outcome.ok:
                    if outcome.exception is not None:
                        raise outcome.exception
                    raise outcome.as_error(f"the task for {args[outcome.key]!r}")
                results[outcome.key] = outcome.value
                if on_done is not None:
                    on_done(args[outcome.key], outcome.value)
    return [results[i] for i in range(len(args))]


__all__ = ["GRACE_S", "JOBS_PER_CORE", "RETRIES", "DaskExecutor", "LocalPool", "Outcome", "check_scheduler_address",
           "check_workers", "dask_scheduler", "default_workers", "local_cluster", "max_workers", "raise_if_stopped",
           "run_all", "run_tasks", "terminate_as_interrupt"]
