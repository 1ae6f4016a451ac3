"""The stall speed, by the definition the figure names.

stall_speed
    The idle deceleration to the stall (:func:`~uavflight.maneuvers.stall`), in the figure's
    airspeed type, by the definition its ``conditions.stall_definition`` names:
    ``minimum_speed`` (14 CFR 23.49 with the 23.201 procedure, what a handbook prints: the lowest
    speed reached slowing at no more than 1 kt/s; a faster deceleration fails the condition) or
    ``one_g`` (the 1-g speed at the C_L reached, the book's eq. 3.5 definition).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from types import MappingProxyType

from .. import book
from .. import units as u
from ..results import StallFigures
from .conditions import FlightCondition
from .data import PublishedFigure
from .flights import Flights, Handler, Outcome, speed_in
from .results import pct, relative_error

#: 14 CFR 23.201(b) (pre-2017 text): the speed is reduced "at a rate not exceeding one knot per second" [m/s^2].
CERTIFICATION_STALL_DECELERATION_MPS2 = 1.0 * u.KNOT


def stall_speed(fl: Flights, fig: PublishedFigure, cond: FlightCondition) -> Outcome:
    """The stall speed by the figure's ``stall_definition``, in its airspeed type [m/s]."""
    r = fl.stall_run(cond)
    f = r.figures_of(StallFigures)
    if not r.ok or f is None:
        return Outcome(math.nan, None, "run_failed", f"the stall run did not complete: {r.message}")
    one_g = speed_in(fig, cond, f.stall_speed_mps, f.density_kgm3)
    minimum = speed_in(fig, cond, f.minimum_tas_mps, f.density_at_minimum_kgm3)
    s = fl.spec.wing.area_m2
    book_vs = float(book.stall_speed(fl.weight_n, cond.density_kgm3, s, fl.book_ac.cl_max))
    book_vs = speed_in(fig, cond, book_vs, cond.density_kgm3)
    v_pub_tas = fig.value if fig.airspeed_type == "tas" else cond.tas_from_eas(fig.value)
    cl_pub = 2 * f.weight_n / (cond.density_kgm3 * s * v_pub_tas**2)
    k = fig.display_factor()
    decel, peak = f.deceleration_mps2, f.peak_deceleration_mps2
    status = "ok"
    if fig.conditions["stall_definition"] == "minimum_speed":
        sim = minimum
        how = (f"the minimum speed reached, as 14 CFR 23.49/23.201 define a published stall speed, slowing at "
               f"{decel / u.KNOT:.2f} kt/s from 1.1 times that speed and at most {peak / u.KNOT:.2f} kt/s over "
               f"any 1 s of the entry (the rule allows 1 kt/s); the 1-g speed at that C_L, the book's "
               f"definition, is {one_g / k:.1f} kt ({pct(relative_error(one_g, fig.value))} on the published)")
        if not max(decel, peak) <= CERTIFICATION_STALL_DECELERATION_MPS2:
            status = "condition_not_reached"
            how += "; CONDITION NOT REACHED: the entry slows faster than the rule's 1 kt/s"
    else:
        sim = one_g
        how = (f"the 1-g speed at that C_L (the book's eq. 3.5 definition); the minimum speed reached was "
               f"{minimum / k:.1f} kt at {decel / u.KNOT:.2f} kt/s")
    note = (f"idle deceleration, wings level: C_L peaked at {f.cl_max:.3f} (generated C_Lmax "
            f"{fl.ac.aero.cl_max:.3f} from the section c_l,max {fl.spec.wing.airfoil.cl_max:.2f}) at load "
            f"factor {f.load_factor_at_cl_max:.3f}. Compared: {how}. At 1 g the published speed needs "
            f"C_Lmax {cl_pub:.3f} ({pct(cl_pub / f.cl_max - 1)} on the C_L reached): a miss points at the "
            f"section c_l,max estimate and the 2-D to 3-D C_Lmax model (no washout, no flap gap or fuselage "
            f"effects)")
    return Outcome(sim, book_vs, status, note + ".")


HANDLERS: Mapping[str, Handler] = MappingProxyType({"stall_speed": stall_speed})

__all__ = ["CERTIFICATION_STALL_DECELERATION_MPS2", "HANDLERS", "stall_speed"]
