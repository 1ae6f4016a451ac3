"""``uavflight validate -o DIR`` and ``uavflight test -o DIR`` as output sets, with nothing flown:
a bad ``-o`` refused before any flying, a run that fails or is stopped leaving the previous set as
it was, a second writer refused.

The flights are replaced by stand-ins that write into the set being written and then fail, or
that record that they were called; the real flights' sets are held by
``tests/integration/test_output_sets.py``."""

from __future__ import annotations

import errno
from pathlib import Path

import pytest

import uavflight.flighttest as flighttest
import uavflight.validate as validate
from cli_harness import cli as _cli
from cli_harness import refused as _refused
from uavflight.errors import TerminatedError, UavflightError
from uavflight.outputs import output_lock

ROOT = Path(__file__).resolve().parents[2]
C172 = ROOT / "aircraft" / "c172.yaml"
SCRIPT = """aircraft: {aircraft}
initial: {{altitude_m: 1000, tas_mps: 50}}
segments:
  - trim: {{hold_s: 1}}
checks:
  - {{quantity: altitude_m, segment: trim, between: [990, 1010]}}
"""






def _script(tmp_path: Path) -> Path:
    path = tmp_path / "tiny.yaml"
    path.write_text(SCRIPT.format(aircraft=C172))
    return path


@pytest.fixture
def flown(monkeypatch):
    """The flights, replaced: each call recorded, none made."""
    calls = []

    def never(*args, **kwargs):
        calls.append(args)
        raise AssertionError("flown")

    monkeypatch.setattr(validate, "validate", never)
    monkeypatch.setattr(flighttest, "run_scripts", never)
    return calls


def _command(kind: str, tmp_path: Path) -> list[str]:
    return ["validate", str(C172), "-q"] if kind == "validate" else ["test", str(_script(tmp_path))]


def _snapshot(directory: Path) -> dict[str, bytes]:
    return {str(p.relative_to(directory)): p.read_bytes() for p in sorted(directory.rglob("*")) if p.is_file()}


def _previous_set(tmp_path: Path, kind: str) -> Path:
    """An earlier run's set: what ``validate -o`` or ``test -o`` writes."""
    out = tmp_path / "out"
    files = ({"validation.json": "{}", "validation.md": "# old", "validation.html": "<p>old</p>",
              "aircraft/c172/c172.xml": "<old/>"} if kind == "validate" else
             {"tiny/results.json": "{}", "tiny/trim.csv": "t\n", "tiny/aircraft/c172/c172.xml": "<old/>"})
    for name, text in files.items():
        (out / name).parent.mkdir(parents=True, exist_ok=True)
        (out / name).write_text(text)
    return out


def _leftovers(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


# ----------------------------------------------------------------------------- a bad -o, refused before flying


@pytest.mark.parametrize("kind", ["validate", "test"])
@pytest.mark.parametrize(("where", "needle"), [
    ("a file", "is not a directory"), ("/dev/full", "/dev/full is not a directory"),
    ("under a file", "is not a directory"), ("empty", "must not be empty"),
])
def test_a_bad_output_is_refused_before_anything_is_flown(tmp_path, flown, kind, where, needle):
    """Issue: validate -o and test -o were checked, but neither was written as a set; an empty
    -o was taken for no -o."""
    (tmp_path / "file").write_text("mine")
    out = {"a file": tmp_path / "file", "/dev/full": Path("/dev/full"), "under a file": tmp_path / "file" / "x",
           "empty": ""}[where]
    _refused([*_command(kind, tmp_path), "-o", str(out)], "uavflight: error: -o/--output: ", needle)
    assert flown == [] and (tmp_path / "file").read_text() == "mine"


@pytest.mark.parametrize("kind", ["validate", "test"])
def test_a_directory_holding_files_no_run_wrote_is_refused_not_replaced(tmp_path, flown, kind):
    out = tmp_path / "out"
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    _refused([*_command(kind, tmp_path), "-o", str(out)], "holds 'notes.txt', which no uavflight output set has")
    assert flown == [] and (out / "notes.txt").read_text() == "mine"


def test_junit_xml_deeper_under_the_test_output_is_refused(tmp_path, flown):
    """DIR is replaced whole: a file in DIR/sub/ would be in no set, removed by the next run."""
    out = tmp_path / "out"
    _refused(["test", str(_script(tmp_path)), "-o", str(out), "--junit", str(out / "sub" / "j.xml")],
             "--junit: ", "is under -o/--output")
    assert flown == [] and not out.exists()


@pytest.mark.parametrize("kind", ["validate", "test"])
def test_a_second_writer_is_refused(tmp_path, flown, kind):
    out = _previous_set(tmp_path, kind)
    before = _snapshot(out)
    with output_lock(out, "-o/--output"):  # another uavflight writing the same set now
        _refused([*_command(kind, tmp_path), "-o", str(out)], f"another uavflight is writing {out} now")
    assert flown == [] and _snapshot(out) == before


# ----------------------------------------------------------------------------- a run that fails leaves the previous set


@pytest.mark.parametrize("kind", ["validate", "test"])
@pytest.mark.parametrize("failure", [  # made anew for each run: a raised exception gathers notes
    lambda: UavflightError("the trim failed"), lambda: OSError(errno.ENOSPC, "No space left"),
    lambda: TerminatedError("stopped by signal SIGTERM")], ids=["error", "full disk", "SIGTERM"])
def test_a_run_that_fails_part_way_leaves_the_previous_set_as_it_was(tmp_path, monkeypatch, kind, failure):
    """Issue: an interrupted run could leave some of its results beside the previous run's."""
    out = _previous_set(tmp_path, kind)
    before = _snapshot(out)
    seen = []

    def fly_part_then_fail(*args, **kwargs):
        into = Path(args[2])  # validate(spec, data, work, ...), run_scripts(paths, jobs, into, ...)
        seen.append(into)
        (into / "new").mkdir(parents=True)
        (into / "new" / "results.json").write_text("{}")
        raise failure()

    monkeypatch.setattr(validate if kind == "validate" else flighttest,
                        "validate" if kind == "validate" else "run_scripts", fly_part_then_fail)
    status, _, err = _cli(*_command(kind, tmp_path), "-o", str(out))
    assert status == 2 and "Traceback" not in err and len(err.splitlines()) == 1, err
    assert f"nothing written to {out} (the previous outputs there are as they were)" in err
    assert seen and seen[0].is_relative_to(tmp_path) and ".out.partial-" in str(seen[0])  # flown into the new set
    assert _snapshot(out) == before and _leftovers(tmp_path) == []


def test_a_test_run_no_script_of_which_could_run_leaves_the_previous_set(tmp_path):
    out = _previous_set(tmp_path, "test")
    before = _snapshot(out)
    bad = tmp_path / "bad.yaml"
    bad.write_text(SCRIPT.format(aircraft=tmp_path / "missing.yaml"))
    status, stdout, err = _cli("test", str(bad), "-o", str(out))
    assert status == 2 and "ERROR bad: " in stdout, stdout + err
    assert _snapshot(out) == before and _leftovers(tmp_path) == []
