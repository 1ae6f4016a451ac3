"""Property-based, beside the spec and script properties of ``test_hostile_input.py``: sweep files
and foreign JSBSim models, mutated, are refused as bad input should be, or accepted whole.

* a sweep file (its keys, values, ranges, formulas) either loads, and then its designs are made
  without an exception (each a task or an invalid design's record), or ``uavflight sweep`` refuses
  it: exit 2, every problem one line naming its field, no traceback, nothing written;
* a foreign model's aircraft file (its values, its ``file=`` names, its elements, its bytes)
  either reads, and then its wrapper is written inside the work directory only, or it is refused
  with a :class:`~uavflight.jsbsim_xml.foreign.ForeignModelError` (exit 2), never another
  exception. Nothing is flown.

The default run draws a few examples, derandomized so that CI sees the same ones every time;
``-m slow`` draws more, derandomized too. To search for new inputs, set ``derandomize=False`` in
``LONG`` and run ``-m slow`` on this file.
"""

from __future__ import annotations

import contextlib
import copy
import io
import itertools
import re
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cli_harness import paths as _paths
from uavflight.cli import main
from uavflight.errors import SpecError
from uavflight.jsbsim_xml.foreign import ForeignModelError, default_root, read_model, write_wrapper
from uavflight.sweep import load_sweep
from uavflight.sweep.run import iter_designs

ROOT = Path(__file__).resolve().parents[2]
ELECTRIC = ROOT / "aircraft" / "electric.yaml"
STOCK = default_root()

FAST = settings(max_examples=15, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
LONG = settings(max_examples=300, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

PROBLEM = re.compile(r"^  (\(file\)|\(top level\)|line \d+, column \d+|[^\s:][^\s]*( \([^)]*\))?): \S")

SWEEP = {
    "description": "span and drag of the electric UAV",
    "base": str(ELECTRIC),
    "vary": {"wing.span_m": {"start": 2.6, "stop": 3.0, "num": 2}, "drag.cd0": [0.026, 0.03]},
    "derived": {"wing.area_m2": "wing.span_m ** 2 / 10.484"},
    "design": "grid",
    "figures": ["stall_speed_mps", "max_level_speed_mps"],
    "legs": "flown",
    "checks": [{"figure": "stall_speed_mps", "within_percent_of_book": 1}],
    "cruise_altitude_m": 1000,
}

NUMBERS = st.one_of(st.integers(min_value=-(10**400), max_value=10**400), st.floats(allow_nan=True),
                    st.sampled_from([0, -1, 1e308, -1e308, 5e-324, 100_001, 10**6]))
FORMULAS = st.one_of(st.sampled_from(["10**10**10", "1/0", "max()", "abs((-4)**0.5)", "wing.span_m ** 0.5",
                                      "__import__('os')", "wing.nope * 2", "(" * 200 + "1" + ")" * 200,
                                      "sqrt(-1)", "log(0)", "exp(1000)", "2" * 500]),
                     st.text(max_size=30))
VALUES = st.one_of(NUMBERS, FORMULAS, st.booleans(), st.none(), st.lists(NUMBERS, max_size=4),
                   st.dictionaries(st.sampled_from(["start", "stop", "num", "x"]), NUMBERS, max_size=4))
KEYS = st.one_of(st.sampled_from(["wing.span_m", "wing.area_m2", "drag.cd0", "mass.payload_kg", "nope.x", "wing",
                                  "samples", "seed", "design", "a..b"]),
                 st.text(min_size=1, max_size=10))




@st.composite
def mutated_sweep(draw) -> dict:
    doc = copy.deepcopy(SWEEP)
    for _ in range(draw(st.integers(1, 3))):
        paths = [p for p in _paths(doc) if p != ("base",)]
        path = draw(st.sampled_from(paths))
        parent = doc
        for p in path[:-1]:
            parent = parent[p]
        action = draw(st.sampled_from(["replace", "replace", "remove", "add"]))
        if action == "replace":
            parent[path[-1]] = draw(VALUES)
        elif action == "remove":
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent[draw(KEYS)] = draw(VALUES)
        else:
            parent.append(draw(VALUES))
    if draw(st.booleans()):
        doc["design"] = draw(st.sampled_from(["zip", "latin_hypercube", "grid"]))
        if doc["design"] == "latin_hypercube":
            doc["samples"] = draw(st.one_of(st.integers(-2, 5), NUMBERS))
    return doc


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(list(argv))
    return status, out.getvalue(), err.getvalue()


def _check_sweep(tmp_path: Path, doc: dict) -> None:
    for old in tmp_path.iterdir():
        shutil.rmtree(old) if old.is_dir() else old.unlink()
    path = tmp_path / "sweep.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False, allow_unicode=True))
    try:
        sweep = load_sweep(path)
    except SpecError:
        out = tmp_path / "out"
        status, stdout, err = _cli("sweep", str(path), "-o", str(out), "-q")
        assert status == 2 and stdout == "" and "Traceback" not in err, err
        lines = err.splitlines()
        assert re.match(r"^uavflight: error: .+: \d+ problems?$", lines[0]), err
        assert len(lines) > 1 and all(PROBLEM.match(ln) for ln in lines[1:]), err
        assert not out.exists()
        return
    # a sweep that loads makes its designs without an exception: a task, or an invalid design's record
    for d in itertools.islice(iter_designs(sweep), 20):
        assert getattr(d, "status", "task") in ("task", "invalid"), d


@FAST
@given(doc=mutated_sweep())
def test_mutated_sweep_files_are_refused_as_bad_input_or_make_their_designs(tmp_path, doc):
    _check_sweep(tmp_path, doc)


@pytest.mark.slow
@LONG
@given(doc=mutated_sweep())
def test_many_mutated_sweep_files(tmp_path, doc):
    _check_sweep(tmp_path, doc)


# ----------------------------------------------------------------------------- foreign models


C172P = (STOCK / "aircraft" / "c172p" / "c172p.xml").read_text()
TEXT = st.one_of(st.sampled_from(["", " ", "nan", "inf", "-1", "0", "1e999", "lots", "12 ft", "\u00e9", "0x10"]),
                 NUMBERS.map(str), st.text(max_size=12))
FILE_NAMES = st.one_of(st.sampled_from(["../../../escape_eng", "/etc/passwd", "..", ".", "a/b", "a\\b", "",
                                        "eng_io320", "prop_75in2f", "missing", "x" * 300, "Engines/eng_io320"]),
                       st.text(max_size=12))


@st.composite
def mutated_model(draw) -> bytes:
    doc = ET.fromstring(C172P)
    elements = list(doc.iter())
    for _ in range(draw(st.integers(1, 3))):
        el = draw(st.sampled_from(elements))
        action = draw(st.sampled_from(["text", "text", "file", "unit", "remove"]))
        if action == "text":
            el.text = draw(TEXT)
        elif action == "file":
            target = draw(st.sampled_from([e for e in elements if e.tag in ("engine", "thruster", "aerodynamics",
                                                                             "system", "metrics")]
                                          or [doc]))
            target.set("file", draw(FILE_NAMES))
        elif action == "unit":
            el.set("unit", draw(st.sampled_from(["FT2", "M2", "KG", "furlong", "", "LBS"])))
        else:
            for parent in doc.iter():
                if el in list(parent):
                    parent.remove(el)
                    break
    text = ET.tostring(doc, encoding="unicode")
    encoding = draw(st.sampled_from(["utf-8", "latin-1", "utf-16", "declared-latin-1", "bytes"]))
    if encoding == "declared-latin-1":
        return ('<?xml version="1.0" encoding="ISO-8859-1"?>\n' + text).encode("latin-1", errors="replace")
    if encoding == "bytes":
        data = text.encode()
        at = draw(st.integers(0, len(data)))
        return data[:at] + draw(st.binary(min_size=1, max_size=8)) + data[at:]
    return text.encode(encoding, errors="replace")


def _check_model(tmp_path: Path, data: bytes) -> None:
    for old in tmp_path.iterdir():
        shutil.rmtree(old) if old.is_dir() else old.unlink()
    model = tmp_path / "models" / "c172p"
    (model / "Engines").mkdir(parents=True)
    for f in ("eng_io320", "prop_75in2f"):
        shutil.copyfile(STOCK / "engine" / f"{f}.xml", model / "Engines" / f"{f}.xml")
    (model / "c172p.xml").write_bytes(data)
    work = tmp_path / "work" / "deeper"
    try:
        fm = read_model(str(model))
        write_wrapper(fm, work, "<system/>")
    except ForeignModelError as exc:
        assert str(exc) and "\n" not in str(exc).strip(), exc  # one line
        return
    finally:
        outside = sorted(str(p.relative_to(tmp_path)) for p in tmp_path.rglob("*")
                         if not (p.is_relative_to(model) or p.is_relative_to(work)))
        assert outside == ["models", "work"] or outside == ["models"], outside  # nothing beside the work directory
    assert (work / "c172p" / "c172p.xml").is_file()


@FAST
@given(data=mutated_model())
def test_mutated_foreign_models_are_refused_or_wrapped_whole(tmp_path, data):
    _check_model(tmp_path, data)


@pytest.mark.slow
@LONG
@given(data=mutated_model())
def test_many_mutated_foreign_models(tmp_path, data):
    _check_model(tmp_path, data)
