"""The local worker pool: outcomes in finishing order, a dead worker's task run once more, then lost."""

import os
import signal
from pathlib import Path

import pytest

from uavflight.errors import UavflightError
from uavflight.parallel import LocalPool, run_tasks


def square(x):
    return x * x


def die_the_first_time(marker: str) -> str:
    """Killed (SIGKILL, as by the kernel's OOM killer) unless ``marker`` exists; creates it first."""
    m = Path(marker)
    if not m.exists():
        m.write_text("tried")
        os.kill(os.getpid(), signal.SIGKILL)
    return "flown on the second worker"


def always_die() -> None:
    os.kill(os.getpid(), signal.SIGKILL)


def raise_value_error() -> None:
    raise ValueError("a bad design")


def pid() -> int:
    return os.getpid()


def imported(name: str) -> bool:
    import sys

    return name in sys.modules


def test_pool_runs_retries_and_reports(tmp_path):
    marker = tmp_path / "marker"
    tasks = [(i, square, (i,)) for i in range(6)] + [
        ("once", die_the_first_time, (str(marker),)), ("always", always_die, ()), ("raises", raise_value_error, ())]
    with LocalPool(2) as pool:
        got = {o.key: o for o in run_tasks(pool, tasks)}
    assert {k: got[k].value for k in range(6)} == {i: i * i for i in range(6)}
    assert got["once"].ok and got["once"].attempts == 2 and got["once"].value == "flown on the second worker"
    lost = got["always"]
    assert not lost.ok and lost.lost and lost.attempts == 2 and "SIGKILL" in lost.error
    raised = got["raises"]
    assert not raised.ok and not raised.lost and raised.attempts == 1  # an exception is not retried
    assert "ValueError: a bad design" in raised.error


def test_pool_uses_its_workers_and_stops_them():
    with LocalPool(2) as pool:
        pids = {o.value for o in run_tasks(pool, [(i, pid, ()) for i in range(8)])}
        workers = [w.process for w in pool._pool]
    assert pids <= {p.pid for p in workers} and os.getpid() not in pids
    assert all(not p.is_alive() for p in workers)  # close() stopped every worker


def test_pool_refuses_no_workers():
    with pytest.raises(UavflightError, match="at least 1"):
        LocalPool(0)


def test_a_pools_workers_import_its_preload_before_their_first_task(tmp_path):
    # colorsys: a standard module nothing here imports, so only the preload brings it in; a
    # replacement worker (after a death) preloads too
    with LocalPool(1) as bare:
        assert [o.value for o in run_tasks(bare, [(0, imported, ("colorsys",))])] == [False]
    marker = tmp_path / "marker"
    with LocalPool(1, preload=("colorsys", "no_such_module_here")) as pool:
        got = [o.value for o in run_tasks(pool, [(0, imported, ("colorsys",)), (1, die_the_first_time, (str(marker),)),
                                                  (2, imported, ("colorsys",))])]
    assert got == [True, "flown on the second worker", True]


def test_a_pool_starts_no_more_workers_than_tasks_wait():
    """Issue: -j N started N workers up front, so sweep -j 10000 forked until the machine stopped it."""
    with LocalPool(64, prestart=0) as pool:
        assert pool._pool == []
        results = sorted(o.value for o in run_tasks(pool, [(i, square, (i,)) for i in range(3)]))
        assert results == [0, 1, 4] and len(pool._pool) <= 3


def test_absurd_worker_counts_are_refused():
    from uavflight.parallel import check_workers, max_workers

    assert check_workers(None, "-j") is None and check_workers(2, "-j") == 2
    with pytest.raises(UavflightError, match=r"^-j/--jobs: at most \d+ local worker processes on this machine"):
        check_workers(10_000, "-j/--jobs")
    with pytest.raises(UavflightError, match="must be at least 1, got 0"):
        check_workers(0, "-j")
    assert max_workers() >= 16


@pytest.mark.parametrize(("address", "needle"), [
    ("", "the address is empty"), ("  ", "the address is empty"), ("garbage", "is not a Dask scheduler's address"),
    ("udp://host:8786", "is not a Dask scheduler's address"), ("tcp://host:99999", "is not a Dask"),
    ("tcp://host", "is not a Dask"), ("tcp://-x:1", "is not a Dask"),
])
def test_malformed_scheduler_addresses_are_refused_without_connecting(address, needle):
    from uavflight.parallel import dask_scheduler

    with pytest.raises(UavflightError, match=f"^--scheduler: .*{needle}"), dask_scheduler(address):
        pass


@pytest.fixture
def closed_port():
    """A loopback port bound to a socket that does not listen: a connection to it is refused, and no
    other process can take the port while the test runs."""
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        yield s.getsockname()[1]


def test_a_scheduler_address_nothing_listens_on_is_refused_at_once(closed_port):
    """Dask's client retried a refused loopback port for its whole 20 s timeout."""
    pytest.importorskip("dask.distributed")
    import time

    from uavflight.parallel import dask_scheduler

    address = f"tcp://127.0.0.1:{closed_port}"
    t0 = time.monotonic()
    with pytest.raises(UavflightError, match=f"^--scheduler: cannot reach the Dask scheduler at {address}: "
                                             "connection refused"), dask_scheduler(address):
        pass
    assert time.monotonic() - t0 < 5.0


def test_scheduler_addresses_dask_takes():
    from uavflight.parallel import check_scheduler_address

    for a in ("tcp://127.0.0.1:8786", "127.0.0.1:8786", "tls://sched.example.org:8786", "tcp://[::1]:8786",
              "ws://h:1"):
        assert check_scheduler_address(a) == a
