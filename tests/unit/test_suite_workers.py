"""The suite's own configuration: ``python -m pytest`` (the whole suite) on every core, a run of
named files or tests in one process (``tests/conftest.py``, ``pytest_cmdline_main``)."""

from types import SimpleNamespace

import pytest

import conftest

TESTPATHS, ARGS = pytest.Config.ArgsSource.TESTPATHS, pytest.Config.ArgsSource.ARGS


def _decided(source, numprocesses=None, dist="no", xdist=True, worker=False, **flags):
    option = SimpleNamespace(numprocesses=numprocesses, dist=dist, usepdb=False, trace=False, collectonly=False)
    vars(option).update(flags)
    config = SimpleNamespace(args_source=source, option=option,
                             pluginmanager=SimpleNamespace(hasplugin=lambda name: xdist and name == "xdist"))
    if worker:
        config.workerinput = {}
    conftest.pytest_cmdline_main(config)
    return option.numprocesses, option.dist


@pytest.mark.parametrize(("case", "expected"), [
    ({"source": TESTPATHS}, ("auto", "loadfile")),                 # python -m pytest: every core
    ({"source": ARGS}, (None, "no")),                              # python -m pytest tests/unit/x.py::test_y
    ({"source": ARGS, "numprocesses": 2}, (2, "loadfile")),        # -n 2 asked for: whole files per worker
    ({"source": TESTPATHS, "numprocesses": 0}, (0, "no")),         # -n 0 asked for
    ({"source": TESTPATHS, "dist": "load"}, ("auto", "load")),     # --dist given: kept
    ({"source": TESTPATHS, "usepdb": True}, (None, "no")),         # --pdb stops in this process
    ({"source": TESTPATHS, "trace": True}, (None, "no")),
    ({"source": TESTPATHS, "collectonly": True}, (None, "no")),
    ({"source": TESTPATHS, "xdist": False}, (None, "no")),         # -p no:xdist, or not installed
    ({"source": TESTPATHS, "worker": True}, (None, "no")),         # inside a worker
])
def test_workers_for_the_whole_suite_only(case, expected):
    assert _decided(**case) == expected
