"""Output sets are complete and of one run, or absent; output paths are checked before any work."""

import hashlib
import json
import os

import pytest

from uavflight.errors import TerminatedError, UavflightError
from uavflight.outputs import (
    atomic_write_text,
    check_writable_dir,
    check_writable_file,
    output_set,
    run_identity,
)


def _write_set(path, text: str) -> None:
    atomic_write_text(path / "results.json", json.dumps({"run": text}))
    atomic_write_text(path / "report.md", text)
    (path / "aircraft" / "x").mkdir(parents=True)
    atomic_write_text(path / "aircraft" / "x" / "x.xml", text)


def _leftovers(directory) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.startswith("."))


def test_a_set_appears_whole_at_the_end(tmp_path):
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
        assert not final.exists()  # nothing in place while it is being written
        assert s.path.parent == tmp_path and s.final == final
    assert json.loads((final / "results.json").read_text()) == {"run": "first"}
    assert _leftovers(tmp_path) == []


def test_a_rerun_replaces_the_whole_set(tmp_path):
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
        atomic_write_text(s.path / "cruise.csv", "t\n")
    with output_set(final) as s:
        _write_set(s.path, "second")
    assert json.loads((final / "results.json").read_text()) == {"run": "second"}
    assert not (final / "cruise.csv").exists()  # nothing of the first run is left beside the second
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("failure", [OSError(28, "No space left on device"), UavflightError("trim failed"),
                                     TerminatedError("stopped by signal SIGTERM"), KeyboardInterrupt()])
def test_a_failed_rerun_leaves_the_previous_set_as_it_was(tmp_path, failure):
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
    with pytest.raises(type(failure) if not isinstance(failure, OSError) else UavflightError) as info, \
            output_set(final) as s:
        _write_set(s.path, "second")
        raise failure
    assert json.loads((final / "results.json").read_text()) == {"run": "first"}
    assert _leftovers(tmp_path) == []
    said = str(info.value) + "".join(getattr(info.value, "__notes__", []))
    assert f"nothing written to {final} (the previous outputs there are as they were)" in said
    if isinstance(failure, OSError):
        assert "no space left on the disk" in said


def test_a_failed_first_run_leaves_nothing(tmp_path):
    final = tmp_path / "out"
    with pytest.raises(TerminatedError), output_set(final) as s:
        _write_set(s.path, "first")
        raise TerminatedError("stopped by signal SIGTERM")
    assert list(tmp_path.iterdir()) == []


def test_a_directory_with_other_files_is_not_replaced(tmp_path):
    final = tmp_path / "out"
    final.mkdir()
    (final / "notes.txt").write_text("mine")
    with pytest.raises(UavflightError, match=r"holds 'notes.txt', which no uavflight output set has"), \
            output_set(final):
        pass
    assert (final / "notes.txt").read_text() == "mine"
    assert _leftovers(tmp_path) == []


def test_the_current_directory_is_never_replaced(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(UavflightError, match="is the current directory or holds it"), output_set("."):
        pass
    with pytest.raises(UavflightError, match="is the current directory or holds it"), output_set(tmp_path.parent):
        pass


def test_a_file_where_the_set_goes(tmp_path):
    (tmp_path / "out").write_text("x")
    with pytest.raises(UavflightError, match="out is not a directory"), output_set(tmp_path / "out"):
        pass


def test_writable_file_checks(tmp_path):
    junit = tmp_path / "new" / "deeper" / "j.xml"
    assert check_writable_file(junit, "--junit") == junit
    assert not (tmp_path / "new").exists()  # checked, nothing made
    with pytest.raises(UavflightError, match=r"^--junit: .* is a directory; give a file name"):
        check_writable_file(tmp_path, "--junit")
    (tmp_path / "file").write_text("x")
    with pytest.raises(UavflightError, match=r"^--junit: .*file is not a directory, so"):
        check_writable_file(tmp_path / "file" / "j.xml", "--junit")
    with pytest.raises(UavflightError, match=r"^-o: .*file is not a directory"):
        check_writable_dir(tmp_path / "file" / "sub", "-o")


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes in a read-only directory")
def test_a_read_only_directory_is_refused(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        with pytest.raises(UavflightError, match="--junit: cannot write in"):
            check_writable_file(ro / "j.xml", "--junit")
    finally:
        ro.chmod(0o700)


def test_run_identity(tmp_path):
    spec = tmp_path / "s.yaml"
    spec.write_bytes(b"name: x\n")
    ident = run_identity(spec, "9.9")
    assert ident["spec_sha256"] == hashlib.sha256(b"name: x\n").hexdigest()  # of the bytes as on disk
    assert ident["uavflight_version"] == "9.9" and ident["written_utc"].endswith("+00:00")


def test_an_export_directory_under_the_set_is_replaced_with_it(tmp_path):
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
    (final / "jsbsim").mkdir()  # written after the first set was in place (--export out/jsbsim)
    with output_set(final, also=(final / "jsbsim",)) as s:
        _write_set(s.path, "second")
    assert not (final / "jsbsim").exists()  # the caller exports anew
    (final / "jsbsim").mkdir()
    with pytest.raises(UavflightError, match="holds 'jsbsim'"), output_set(final):
        pass


def test_a_second_writer_of_the_same_set_is_refused(tmp_path):
    """Issue: two sweeps into one -o at once both printed success, one's results gone."""
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
        with pytest.raises(UavflightError, match=r"^-o/--output: another uavflight is writing .*out now"), \
                output_set(final):
            pass
    assert json.loads((final / "results.json").read_text()) == {"run": "first"}
    assert _leftovers(tmp_path) == []  # the lock file goes with the set's writer


def test_a_lock_is_free_again_once_its_holder_is_gone(tmp_path):
    from uavflight.outputs import output_lock

    with output_lock(tmp_path / "x", "-o"):
        assert (tmp_path / ".x.lock").exists()
    with output_lock(tmp_path / "x", "-o"):
        pass
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("given", ["", " "])
def test_an_empty_output_is_refused_not_taken_for_the_current_directory(tmp_path, given):
    with pytest.raises(UavflightError, match="must not be empty"), output_set(given):
        pass
    with pytest.raises(UavflightError, match="must not be empty"):
        check_writable_file(given, "-o")
    with pytest.raises(UavflightError, match="must not be empty"):
        check_writable_dir(given, "-o")


def test_a_special_file_is_never_taken_for_a_file_to_replace(tmp_path):
    os.mkfifo(tmp_path / "fifo")
    with pytest.raises(UavflightError, match=r"fifo is not a regular file \(a FIFO\)"):
        check_writable_file(tmp_path / "fifo", "-o")
    with pytest.raises(UavflightError, match=r"is not a regular file \(a character device\)"):
        check_writable_file("/dev/null", "-o")


def test_a_set_file_of_another_kind_in_the_sets_place_is_not_replaced(tmp_path):
    final = tmp_path / "out"
    final.mkdir()
    os.mkfifo(final / "results.json")
    with pytest.raises(UavflightError, match=r"holds 'results\.json', which is not a regular file"), output_set(final):
        pass
    assert (final / "results.json").exists()


class _SignalInDel:
    """Sends this process SIGTERM from its ``__del__``, where Python drops what a handler raises."""

    def __del__(self):
        import signal

        os.kill(os.getpid(), signal.SIGTERM)
        for _ in range(10_000):  # the handler runs between these bytecodes, inside __del__
            pass


def test_a_signal_whose_exception_python_dropped_still_stops_the_set(tmp_path, capsys):
    """Issue: a SIGTERM arriving in a __del__ or a weakref callback was printed as "Exception ignored"
    and dropped; the run then finished and wrote a new set."""
    from uavflight.parallel import terminate_as_interrupt

    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "first")
    went_on = False
    with pytest.raises(TerminatedError), terminate_as_interrupt(), output_set(final) as s:
        _write_set(s.path, "second")
        _SignalInDel()  # collected at once: the signal's exception is dropped ...
        went_on = True  # ... so the block goes on to its end
    assert went_on
    assert "Exception ignored" not in capsys.readouterr().err  # the stop is not reported as a stray error
    assert json.loads((final / "results.json").read_text()) == {"run": "first"}
    assert _leftovers(tmp_path) == []


def test_a_discarded_set_puts_nothing_in_place(tmp_path):
    """A run with nothing to write (every script invalid) leaves a previous set as it was, or none."""
    final = tmp_path / "out"
    with output_set(final) as s:
        _write_set(s.path, "never")
        s.discard()
    assert not final.exists() and _leftovers(tmp_path) == []
    with output_set(final) as s:
        _write_set(s.path, "first")
    with output_set(final) as s:
        _write_set(s.path, "second")
        s.discard()
    assert json.loads((final / "results.json").read_text()) == {"run": "first"}
    assert _leftovers(tmp_path) == []


def test_a_set_of_one_set_per_item_is_replaced_whole_but_not_a_file_none_holds(tmp_path):
    """``uavflight test -o DIR``: DIR/<script>/ per script, each what a set holds."""
    final = tmp_path / "out"
    with output_set(final, subsets=True) as s:
        for name in ("a", "b"):
            (s.path / name).mkdir()
            _write_set(s.path / name, name)
            atomic_write_text(s.path / name / "cruise.csv", "t\n")
    with pytest.raises(UavflightError, match=f"{final} holds 'a', which no uavflight output set has"), \
            output_set(final):
        pass  # a set of another command's kind holds no directories of its own
    with output_set(final, subsets=True) as s:
        (s.path / "c").mkdir()
        _write_set(s.path / "c", "c")
    assert sorted(p.name for p in final.iterdir()) == ["c"]  # a and b went with the set they were in
    (final / "c" / "notes.txt").write_text("mine")
    with pytest.raises(UavflightError, match=f"{final / 'c'} holds 'notes.txt', which no uavflight output set"), \
            output_set(final, subsets=True):
        pass
    assert (final / "c" / "notes.txt").read_text() == "mine" and _leftovers(tmp_path) == []
