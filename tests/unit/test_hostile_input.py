"""Property-based: the bundled specs and scripts, mutated (types, encodings, sizes, nesting, numbers,
keys), are refused as bad input should be, by the command itself (``main()`` in this process):
exit 2, every problem one line naming its field (or the file), no traceback, nothing written.
A mutation that happens to leave the file valid must be accepted (exit 0) instead.

The default run draws a bounded number of examples, derandomized so that CI sees the same ones
every time (a few seconds); ``-m slow`` draws 600, derandomized too, so that a CI run fails only on
what the code does, not on what it happened to draw (the first random 600 found the key a YAML
NEL folds into a space: ``test_a_key_with_a_line_break_character_stays_on_its_line``). To search
for new inputs, set ``derandomize=False`` in ``LONG`` and run ``-m slow`` on this file.
"""

from __future__ import annotations

import contextlib
import copy
import io
import re
from pathlib import Path
from typing import Any

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cli_harness import paths as _paths
from uavflight.cli import main
from uavflight.errors import SpecError
from uavflight.flighttest import load_script
from uavflight.yamlfile import MAX_BYTES

ROOT = Path(__file__).resolve().parents[2]
SPECS = sorted((ROOT / "aircraft").glob("*.yaml"))
SCRIPTS = sorted((ROOT / "scripts").glob("*.yaml"))
RAW_SPECS = {p.name: yaml.safe_load(p.read_text()) for p in SPECS}
RAW_SCRIPTS = {p.name: yaml.safe_load(p.read_text()) for p in SCRIPTS}

FAST = settings(max_examples=20, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
LONG = settings(max_examples=600, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])

# a problem line as SpecError prints it: "  path: what is wrong"; the path is a field (dotted, with
# [i] for list items), the file as a whole, the place of a YAML syntax error, or the top level
PROBLEM = re.compile(r"^  (\(file\)|\(top level\)|line \d+, column \d+|[^\s:][^\s]*( \(from the file name\))?): \S")


# ----------------------------------------------------------------------------- mutations




def _parent(doc: Any, path: tuple) -> Any:
    for p in path[:-1]:
        doc = doc[p]
    return doc


def _nested(depth: int, leaf: Any = 1) -> Any:
    value = leaf
    for i in range(depth):
        value = [value] if i % 2 else {"k": value}
    return value


NUMBERS = st.one_of(
    st.integers(min_value=-(10**400), max_value=10**400),  # PyYAML dumps up to 4,300 digits
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, -1e9, 1e9, 1e308, -0.0, 5e-324, 10**309, -(10**4000)]),
)
VALUES = st.one_of(
    NUMBERS,
    st.text(max_size=40),
    st.booleans(),
    st.none(),
    st.lists(st.integers(), max_size=3),
    st.dictionaries(st.text(alphabet="abcxyz_", min_size=1, max_size=6), st.integers(), max_size=3),
    st.integers(min_value=1, max_value=120).map(_nested),
)
KEYS = st.one_of(st.text(alphabet="abcdefghijklmnopqrstuvwxyz_", min_size=1, max_size=12),
                 st.text(min_size=1, max_size=8), st.integers(), st.booleans())


@st.composite
def mutated_document(draw, raw: dict) -> dict:
    """The document with one to three edits: a value replaced, a key removed, an unknown key added."""
    doc = copy.deepcopy(raw)
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(doc)
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent = _parent(doc, path)
        action = draw(st.sampled_from(["replace", "remove", "add"]))
        if action == "replace":
            parent[path[-1]] = draw(VALUES)
        elif action == "remove":
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent[draw(KEYS)] = draw(VALUES)
        else:
            parent.append(draw(VALUES))
    return doc


def _dump(doc: Any) -> str:
    return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)


@st.composite
def mutated_bytes(draw, text: str) -> bytes:
    """The file's text damaged as a file can be: another encoding, stray bytes, truncated, a key
    given twice, a value nested deep, a number no float holds, a size past the limit."""
    kind = draw(st.sampled_from(["encoding", "bytes", "truncate", "duplicate", "deep", "number", "size"]))
    lines = text.splitlines(keepends=True)
    if kind == "encoding":
        accented = text.replace("description: ", "description: Caf\u00e9 \u2013 ", 1)
        if accented == text:
            accented = "# r\u00e9sum\u00e9\n" + text
        encoding = draw(st.sampled_from(["latin-1", "cp1252", "utf-16", "utf-16-le", "utf-32"]))
        return accented.encode(encoding, errors="replace")
    data = text.encode("utf-8")
    if kind == "bytes":
        at = draw(st.integers(0, len(data)))
        return data[:at] + draw(st.binary(min_size=1, max_size=16)) + data[at:]
    if kind == "truncate":
        return data[: draw(st.integers(0, max(len(data) - 1, 0)))]
    top = [ln for ln in lines if re.match(r"^[a-z_]+:", ln)]
    if kind == "duplicate":
        return (text + draw(st.sampled_from(top))).encode("utf-8")
    if kind == "deep":
        depth = draw(st.integers(65, 5000))
        key = draw(st.sampled_from(top)).split(":")[0]
        return (text.replace(f"\n{key}:", "\n_old_:", 1) + f"{key}: " + "[" * depth + "]" * depth + "\n").encode()
    if kind == "number":
        numbers = [m for m in re.finditer(r"(?<=: )-?\d+(\.\d+)?(?=\s)", text)]
        m = draw(st.sampled_from(numbers))
        big = draw(st.sampled_from(["9" * 400, "-" + "9" * 5000, "1e999", "-1e999", ".nan", ".inf", "0x" + "f" * 300]))
        return (text[: m.start()] + big + text[m.end():]).encode("utf-8")
    return data + b"#" * (MAX_BYTES + 1 - len(data) + draw(st.integers(0, 1000)))


# ----------------------------------------------------------------------------- the command


def _cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(list(argv))
    return status, out.getvalue(), err.getvalue()


def _assert_refused_as_bad_input(status: int, out: str, err: str, what: str) -> None:
    assert status == 2, f"{what}: exit {status}\n{err}"
    assert "Traceback" not in err and out == "", err
    lines = err.splitlines()
    if re.match(r"^uavflight: error: .+: \d+ problems?$", lines[0]):  # bad input: every problem named
        assert len(lines) > 1 and all(PROBLEM.match(ln) for ln in lines[1:]), err
    else:  # a valid spec that cannot be made into an aircraft (GenerationError): one line, the field to change
        assert len(lines) == 1 and lines[0].startswith("uavflight: error: "), err
        assert re.search(r"[a-z_]+\.[a-z_0-9]+", lines[0]), err


def _fresh(tmp_path: Path, name: str) -> Path:
    for old in tmp_path.iterdir():
        if old.is_file():
            old.unlink()
    return tmp_path / name


def _check_spec_file(tmp_path: Path, data: bytes) -> None:
    spec = _fresh(tmp_path, "spec.yaml")
    spec.write_bytes(data)
    status, out, err = _cli("book", str(spec))
    if status == 0:
        return  # the mutation left a valid spec
    _assert_refused_as_bad_input(status, out, err, "book")
    target = tmp_path / "generated"
    status, out, err = _cli("generate", str(spec), "-o", str(target))
    _assert_refused_as_bad_input(status, out, err, "generate")
    assert not target.exists()  # nothing written


def _check_script_file(tmp_path: Path, data: bytes) -> None:
    script = _fresh(tmp_path, "script.yaml")
    script.write_bytes(data)
    try:
        load_script(script)
    except SpecError:
        pass
    else:
        return  # still a valid script: flying it is the flight-test suite's business
    junit, out_dir = tmp_path / "junit.xml", tmp_path / "out"
    status, out, err = _cli("test", str(script), "--junit", str(junit), "-o", str(out_dir))
    assert status == 2 and "Traceback" not in out + err, out + err
    assert out.startswith("ERROR script: "), out
    problems = [ln for ln in out.splitlines()[1:] if ln.startswith("  ")]
    assert problems and all(PROBLEM.match(ln) for ln in problems), out
    assert "<error " in junit.read_text()  # the bad script is an error case of its own
    assert not out_dir.exists()  # nothing flown, nothing written
    status, out, err = _cli("export-script", str(script), "-o", str(out_dir))
    _assert_refused_as_bad_input(status, out, err, "export-script")
    assert not out_dir.exists()


def _with_aircraft_found(raw: dict) -> dict:
    """The script as it would be read from a temporary directory: a spec path made absolute (a
    JSBSim model named as ``{jsbsim: c172p}`` is found by name wherever the script is)."""
    doc = copy.deepcopy(raw)
    if isinstance(doc["aircraft"], str):
        doc["aircraft"] = str(ROOT / "aircraft" / Path(doc["aircraft"]).name)
    return doc


# ----------------------------------------------------------------------------- the properties


@FAST
@given(data=st.data())
def test_mutated_specs_are_refused_as_bad_input(tmp_path, data):
    name = data.draw(st.sampled_from(sorted(RAW_SPECS)))
    doc = data.draw(mutated_document(RAW_SPECS[name]))
    _check_spec_file(tmp_path, _dump(doc).encode("utf-8"))


@FAST
@given(data=st.data())
def test_damaged_spec_files_are_refused_as_bad_input(tmp_path, data):
    path = data.draw(st.sampled_from(SPECS))
    _check_spec_file(tmp_path, data.draw(mutated_bytes(path.read_text())))


@FAST
@given(data=st.data())
def test_mutated_scripts_are_refused_as_bad_input(tmp_path, data):
    name = data.draw(st.sampled_from(sorted(RAW_SCRIPTS)))
    doc = data.draw(mutated_document(_with_aircraft_found(RAW_SCRIPTS[name])))
    _check_script_file(tmp_path, _dump(doc).encode("utf-8"))


@FAST
@given(data=st.data())
def test_damaged_script_files_are_refused_as_bad_input(tmp_path, data):
    name = data.draw(st.sampled_from(sorted(RAW_SCRIPTS)))
    _check_script_file(tmp_path, data.draw(mutated_bytes(_dump(_with_aircraft_found(RAW_SCRIPTS[name])))))


@pytest.mark.slow
@LONG
@given(data=st.data())
def test_many_mutated_specs_and_scripts(tmp_path, data):
    if data.draw(st.booleans()):
        if data.draw(st.booleans()):
            doc = data.draw(mutated_document(RAW_SPECS[data.draw(st.sampled_from(sorted(RAW_SPECS)))]))
            _check_spec_file(tmp_path, _dump(doc).encode("utf-8"))
        else:
            _check_spec_file(tmp_path, data.draw(mutated_bytes(data.draw(st.sampled_from(SPECS)).read_text())))
    else:
        raw = _with_aircraft_found(RAW_SCRIPTS[data.draw(st.sampled_from(sorted(RAW_SCRIPTS)))])
        if data.draw(st.booleans()):
            _check_script_file(tmp_path, _dump(data.draw(mutated_document(raw))).encode("utf-8"))
        else:
            _check_script_file(tmp_path, data.draw(mutated_bytes(_dump(raw))))


def test_a_key_with_a_line_break_character_stays_on_its_line(tmp_path):
    """Found by the long property run: a key U+0085 (NEL), which YAML folds into a space inside
    quotes, made a problem whose path was blank; a blank, spaced or unprintable key is shown quoted
    and escaped, one line with no space in its path."""
    doc = copy.deepcopy(RAW_SPECS["aerosonde.yaml"])
    doc["\x85"] = 0
    _check_spec_file(tmp_path, _dump(doc).encode("utf-8"))
    status, _, err = _cli("book", str(tmp_path / "spec.yaml"))
    assert status == 2 and "'\\x20': unknown key" in err
