"""The small frozen types the companions return."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CruiseRow:
    """The numbers of one cruise comparison row; :func:`uavflight.compare.compare_cruise` adds
    the condition and the verdict."""

    quantity: str
    unit: str
    simulated: float
    book_spec: float | None
    book_as_flown: float | None
    tolerance: float  # on |simulated / book_as_flown - 1| [-]
    note: str
    spec_tolerance: float | None = None  # on |simulated / book_spec - 1|, where it is checked [-]
    checked: bool = True  # False: shown for information (a closed form the note explains, not a check)


@dataclass(frozen=True)
class RangeChart:
    """The report's range chart (book fig. 4.4) for a kind: the arguments of
    :func:`uavflight.plots.range_chart` and the caption, or ``args`` None and why it is not drawn."""

    caption: str
    args: tuple[float, ...] | None
    reason: str = ""
