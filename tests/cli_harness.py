"""The command line run in this process, as the hostile-input tests drive it: its status and what
it printed, and the check that a refusal is one line with exit 2 and no traceback."""

from __future__ import annotations

import contextlib
import io
from typing import Any

from uavflight.cli import main


def cli(*argv: str) -> tuple[int, str, str]:
    """``uavflight ARGV`` in this process: (exit status, stdout, stderr)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        status = main(list(argv))
    return status, out.getvalue(), err.getvalue()


def refused(argv: list[str], *needles: str) -> str:
    """Run ``argv``; assert exit 2, nothing on stdout, one line on stderr naming every needle."""
    status, out, err = cli(*argv)
    assert status == 2, (status, out, err)
    assert "Traceback" not in err and out == "" and len(err.splitlines()) == 1, err
    for n in needles:
        assert n in err, err
    return err


def paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every path into a nested document (dict keys and list indices), the root excluded."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.append((*prefix, k))
            out += paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.append((*prefix, i))
            out += paths(v, (*prefix, i))
    return out
