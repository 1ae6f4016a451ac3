"""Fly a spec through every figure of its data file: each quantity's handler, then the verdict."""

from __future__ import annotations

import contextlib
import math
import tempfile
import time
from collections.abc import Mapping
from pathlib import Path
from types import MappingProxyType

from ..errors import SpecError
from ..model import Aircraft
from ..results import Progress
from ..spec import AircraftSpec, load_spec
from . import climb, endurance, glide, level, stall
from .conditions import FlightCondition, flight_condition
from .data import PublishedFigure, ValidationData, find_data_file, load_validation_data
from .flights import Flights, Handler, Outcome
from .results import FigureResult, ValidationResult, pct, relative_error

#: How each quantity a data file may name is flown and compared, by quantity name.
HANDLERS: Mapping[str, Handler] = MappingProxyType({
    **climb.HANDLERS, **level.HANDLERS, **stall.HANDLERS, **glide.HANDLERS, **endurance.HANDLERS,
})


def fly_figure(fl: Flights, fig: PublishedFigure) -> FigureResult:
    """One figure flown by its quantity's handler (:data:`HANDLERS`) and judged against its target.

    A figure whose weights are not the spec's, or whose quantity has no handler, is not flown
    (status ``not_flown``, the reason in the note).
    """
    t0 = time.perf_counter()
    cond = flight_condition(fig, fl.data)
    why_not = fl.check_weight(cond)
    handler = HANDLERS.get(fig.quantity)
    if why_not is None and handler is None:
        why_not = f"no flight is defined for the quantity {fig.quantity!r}"
    if why_not is not None:
        return verdict(fig, cond, Outcome(math.nan, None, "not_flown", f"not flown: {why_not}"), t0)
    return verdict(fig, cond, handler(fl, fig, cond), t0)


def verdict(fig: PublishedFigure, cond: FlightCondition, outcome: Outcome, t0: float) -> FigureResult:
    """The figure's result: the outcome against its target (:data:`~uavflight.validate.TARGETS`),
    the note led by the size of a miss; ``t0`` is when the figure's flying began
    (:func:`time.perf_counter`) [s]."""
    tol = fig.target
    sim, book_value, status, note = outcome.simulated, outcome.book, outcome.status, outcome.note
    err = relative_error(sim, fig.value)
    passed = None if tol is None else (status == "ok" and err is not None and abs(err) <= tol)
    if fig.verification == "recalled":
        note += (" The published figure is marked 'recalled' in the data file (from the document as "
                 "remembered, not read in a copy); treat its verdict accordingly.")
    if tol is not None and passed is False and status == "ok":
        note = f"MISSED by {pct(err)} (target {100 * tol:.0f} %). " + note
    return FigureResult(
        quantity=fig.quantity, key=fig.key, published_text=fig.published, condition=cond.text,
        unit=fig.unit, airspeed_type=fig.airspeed_type, published=fig.value, simulated=float(sim),
        book=None if book_value is None or not math.isfinite(book_value) else float(book_value),
        tolerance=tol, passed=passed, status=status, note=note, source=fig.source,
        verification=fig.verification, display_unit=fig.display_unit, display_factor=fig.display_factor(),
        elapsed_s=time.perf_counter() - t0)


def validate(spec: AircraftSpec | str | Path, data: ValidationData | str | Path | None = None,
             out_dir: str | Path | None = None, progress: Progress | None = None) -> ValidationResult:
    """Fly ``spec`` through every figure of its validation data file.

    Parameters
    ----------
    spec
        The aircraft spec (or its path).
    data
        The data file (or its loaded contents); None: found by its ``aircraft:`` key
        (:func:`~uavflight.validate.find_data_file`).
    out_dir
        Where the aircraft is generated (``out_dir/<name>/``); None: a temporary directory.
    progress
        Called as ``progress(what, done, of)`` while flying.

    Returns
    -------
    ValidationResult
        Per figure: published, simulated, book, errors, target, verdict and note.

    Raises
    ------
    SpecError
        The spec or the data file is invalid, or the data file does not name this spec.
    """
    t0 = time.perf_counter()
    if not isinstance(spec, AircraftSpec):
        spec = load_spec(spec)
    if data is None:
        data = find_data_file(spec)
    if not isinstance(data, ValidationData):
        data = load_validation_data(data)
    stem = Path(spec.source_path).stem if spec.source_path else spec.name
    if data.aircraft not in (stem, spec.name):
        raise SpecError(str(data.path), [f"aircraft: names {data.aircraft!r}, but the spec is {stem!r}"])
    with contextlib.ExitStack() as stack:
        if out_dir is None:
            out_dir = stack.enter_context(tempfile.TemporaryDirectory(prefix="uavflight-validate-"))
        ac = Aircraft.generate(spec, Path(out_dir))
        flights = Flights(ac, data, progress)
        results = tuple(fly_figure(flights, f) for f in data.figures)
    return ValidationResult(aircraft=spec.name, spec_path=spec.source_path, data_path=data.path, title=data.title,
                            figures=results, elapsed_s=time.perf_counter() - t0)


__all__ = ["HANDLERS", "fly_figure", "validate", "verdict"]
