"""Glide figures: the best-glide speed and the glide ratio, power off.

best_glide_speed, glide_ratio
    Power-off glides (propeller windmilling) at equivalent airspeeds from 0.75 to 1.25 times the
    book's (L/D)max speed and at the published speed, the best refined by a parabola through its
    neighbours (:meth:`~uavflight.validate.flights.Flights.glides`); the best ratio and its
    equivalent airspeed.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from types import MappingProxyType

import numpy as np

from .. import book
from .. import units as u
from ..atmosphere import RHO0
from ..results import FlightResult, GlideFigures
from .conditions import FlightCondition
from .data import PublishedFigure
from .flights import GLIDE_ALTITUDE_ALLOWANCE_M, Flights, GlidePoint, Handler, Outcome


def best_glide_speed(fl: Flights, fig: PublishedFigure, cond: FlightCondition) -> Outcome:
    """The airspeed of the best power-off glide ratio, in the figure's airspeed type [m/s]."""
    best, points = _glide_best(fl, cond)
    if best is None:
        return Outcome(math.nan, None, "run_failed", "no glide completed")
    sim = best.eas_mps if fig.airspeed_type in ("eas", "cas") else cond.tas_from_eas(best.eas_mps)
    w = fl.spec.wing
    v_ld = float(book.speed_for_max_lift_to_drag(fl.weight_n, RHO0, w.area_m2, w.aspect_ratio,
                                                 w.oswald_efficiency, fl.spec.drag.cd0))
    book_v = v_ld if fig.airspeed_type in ("eas", "cas") else cond.tas_from_eas(v_ld)
    note = f"best glide ratio {best.ratio:.2f}; " + _glide_note(fl, fig, cond, best, points)
    return Outcome(sim, book_v, "ok", note + ".")


def glide_ratio(fl: Flights, fig: PublishedFigure, cond: FlightCondition) -> Outcome:
    """The best power-off glide ratio over the glides flown [-]."""
    best, points = _glide_best(fl, cond)
    if best is None:
        return Outcome(math.nan, None, "run_failed", "no glide completed")
    w = fl.spec.wing
    book_ld = float(book.max_lift_to_drag(w.aspect_ratio, w.oswald_efficiency, fl.spec.drag.cd0))
    note = (f"best simulated glide ratio, at {best.eas_mps / u.KNOT:.1f} KEAS; the book's (L/D)max has no "
            f"propeller drag; " + _glide_note(fl, fig, cond, best, points))
    return Outcome(best.ratio, book_ld, "ok", note + ".")


def _glide_best(fl: Flights, cond: FlightCondition) -> tuple[GlidePoint | None, list[GlidePoint]]:
    """The glide with the best ratio (None when none completed), and every glide flown."""
    points = fl.glides(cond)
    ok = [p for p in points if math.isfinite(p.ratio)]
    return (max(ok, key=lambda p: p.ratio) if ok else None), points


def _glide_note(fl: Flights, fig: PublishedFigure, cond: FlightCondition, best: GlidePoint,
                points: list[GlidePoint]) -> str:
    """The glides as flown, the polar they fit with the windmilling propeller, and the polar the
    published speed and ratio imply."""
    f = best.flight.figures_of(GlideFigures)
    assert f is not None  # the best glide has a finite ratio, so it was measured
    prop_drag = -f.thrust_n
    sweep = ", ".join(f"{p.eas_mps / u.KNOT:.0f} kt {p.ratio:.2f}" for p in points if math.isfinite(p.ratio))
    parts = [f"power-off glides (engine stopped, propeller windmilling) from "
             f"{GLIDE_ALTITUDE_ALLOWANCE_M + cond.pressure_altitude_m:.0f} m, averaged over the last half, "
             f"EAS and glide ratio: {sweep}; at the best the windmilling propeller adds {prop_drag:.0f} N to "
             f"{f.drag_n:.0f} N of airframe drag "
             f"({100 * prop_drag / (f.drag_n + prop_drag):.0f} % of the total)"]
    pub_speed = [p for p in points if cond.airspeed_eas_mps is not None
                 and abs(p.eas_mps - cond.airspeed_eas_mps) < 0.01 * cond.airspeed_eas_mps]
    if pub_speed:
        parts.append(f"at the published {cond.airspeed_eas_mps / u.KNOT:.0f} KEAS the ratio is "
                     f"{pub_speed[0].ratio:.2f}")
    fit = _flown_polar([p.flight for p in points if math.isfinite(p.ratio)], fl.spec.wing.area_m2,
                       fl.spec.wing.aspect_ratio)
    if fit is not None:
        cd0_fl, e_fl = fit
        parts.append(f"the glides flown fit a parabolic polar C_D0 {cd0_fl:.4f}, e {e_fl:.2f} with the "
                     f"windmilling propeller in it (spec: C_D0 {fl.spec.drag.cd0:.4f}, e "
                     f"{fl.spec.wing.oswald_efficiency:.2f} without it)")
    pub_v = [x for x in fl.data.figures if x.quantity == "best_glide_speed" and x.airspeed_type in ("eas", "cas")]
    pub_r = [x for x in fl.data.figures if x.quantity == "glide_ratio"]
    if pub_v and pub_r:
        # The parabolic polar through the published (L/D)max and its speed: at (L/D)max the
        # induced drag equals the parasite drag, C_D* = 2 C_D0 = C_L* / (L/D)max, k = C_D0 / C_L*^2.
        cl_star = 2 * fl.weight_n / (RHO0 * fl.spec.wing.area_m2 * pub_v[0].value**2)
        cd0_pub = cl_star / pub_r[0].value / 2
        e_pub = 1 / (math.pi * fl.spec.wing.aspect_ratio * cd0_pub / cl_star**2)
        more = cd0_pub / fit[0] - 1 if fit is not None else math.nan
        same_e = fit is not None and abs(e_pub / fit[1] - 1) < 0.05
        cause = (f"the real aircraft glides with {100 * abs(more):.0f} % {'more' if more > 0 else 'less'} "
                 f"parasite drag than the generated one, "
                 f"{'at about the same e' if same_e else 'and a different e'}"
                 f" (the spec's C_D0 and e, and the generated propeller's windmilling drag, which the "
                 f"stopped engine's friction and pumping set)"
                 if fit is not None else "")
        parts.append(f"the published speed and ratio together imply C_D0 {cd0_pub:.4f}, e {e_pub:.2f}"
                     + (f": {cause}" if cause else "") + "; more parasite drag at the same k raises the "
                     "best-glide C_L = sqrt(C_D0 / k), which lowers both the best-glide speed and the ratio")
    return "; ".join(parts)


def _flown_polar(glides: Sequence[FlightResult], wing_area_m2: float, aspect_ratio: float
                 ) -> tuple[float, float] | None:
    """(C_D0, e) of a parabola C_D = C_D0 + C_L^2 / (pi A e) fitted to glides, with the propeller's
    windmilling drag (negative thrust) counted as drag; None with fewer than three glides."""
    cl, cd = [], []
    for f in (g.figures_of(GlideFigures) for g in glides):
        if f is None:  # not measured: the caller passes only glides with a ratio
            continue
        q = 0.5 * f.density_kgm3 * f.tas_mps ** 2
        cl.append(f.lift_n / (q * wing_area_m2))
        cd.append((f.drag_n - f.thrust_n) / (q * wing_area_m2))
    if len(cl) < 3:
        return None
    k, cd0 = np.polyfit(np.square(cl), cd, 1)
    return float(cd0), (float(1 / (math.pi * aspect_ratio * k)) if k > 0 else math.nan)


HANDLERS: Mapping[str, Handler] = MappingProxyType({
    "best_glide_speed": best_glide_speed,
    "glide_ratio": glide_ratio,
})

__all__ = ["HANDLERS", "best_glide_speed", "glide_ratio"]
