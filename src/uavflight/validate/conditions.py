"""A published figure's conditions, ready to fly: atmosphere, weight, airspeed and power.

The data file states conditions as the document prints them ("Vy, 76 KIAS", "ISA + 20 degC",
"75 % BHP"); :func:`flight_condition` turns them into SI, and :func:`matched_session` sets up
JSBSim's atmosphere to match a non-standard day.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import TYPE_CHECKING

from .. import units as u
from ..atmosphere import R_AIR, RHO0, equivalent_airspeed, isa
from ..errors import SpecError, UavflightError
from ..maneuvers import open_session
from ..model import Aircraft
from ..properties import pressure_altitude_m, set_temperature_bias, temperature_k
from .data import PublishedFigure, ValidationData

if TYPE_CHECKING:
    from ..fdm import Session

TEMPERATURE_MATCH_K = 0.01  # JSBSim's atmosphere matched to the figure's OAT [K]
PRESSURE_ALTITUDE_MATCH_M = 0.05  # ... and pressure altitude [m]

_SPEED_TEXT = re.compile(r"(\d+(?:\.\d+)?)\s*(KIAS|KCAS|KEAS|KTAS)\b", re.IGNORECASE)
_POWER_TEXT = re.compile(r"(\d+(?:\.\d+)?)\s*%\s*(?:BHP|power)", re.IGNORECASE)
_RPM_TEXT = re.compile(r"(\d{3,5})\s*rpm", re.IGNORECASE)


@dataclass(frozen=True)
class FlightCondition:
    """A figure's flight condition, ready to fly: atmosphere, weight, airspeed and power (SI)."""

    pressure_altitude_m: float  # [m]
    temperature_offset_k: float  # OAT - ISA at the pressure altitude [K]
    temperature_k: float  # outside air temperature [K]
    pressure_pa: float  # [Pa]
    density_kgm3: float  # [kg/m^3]
    mass_kg: float  # [kg]
    fuel_kg: float | None  # fuel on board when the figure names it [kg]
    fuel_burned_kg: float | None  # fuel the figure's flight burned, when it landed with some left [kg]
    airspeed_eas_mps: float | None  # the figure's airspeed as EAS (CAS = EAS below Mach 0.2) [m/s]
    airspeed_tas_mps: float | None  # a true airspeed the figure names instead [m/s]
    airspeed_text: str  # how the airspeed was read and converted
    power_fraction: float | None  # shaft power / rated power [-], None for "full throttle" etc.
    power_text: str
    rpm: float | None  # an engine speed the figure names (information) [rpm]
    isa: bool
    text: str  # one-line description

    @property
    def density_ratio(self) -> float:
        return self.density_kgm3 / RHO0

    def tas_from_eas(self, eas_mps: float) -> float:
        """True airspeed at this density for an equivalent airspeed [m/s]."""
        return eas_mps / math.sqrt(self.density_ratio)

    def eas_from_tas(self, tas_mps: float) -> float:
        return equivalent_airspeed(tas_mps, self.density_kgm3)

    @property
    def tas_mps(self) -> float | None:
        """The figure's airspeed as TAS in this atmosphere, or None."""
        if self.airspeed_tas_mps is not None:
            return self.airspeed_tas_mps
        return None if self.airspeed_eas_mps is None else self.tas_from_eas(self.airspeed_eas_mps)


def nonstandard_atmosphere(pressure_altitude_m: float, temperature_offset_k: float) -> tuple[float, float, float]:
    """(temperature [K], pressure [Pa], density [kg/m^3]) at a pressure altitude [m] with the
    outside air temperature ``temperature_offset_k`` [K] from ISA (a handbook's "ISA + 20 degC")."""
    state = isa(pressure_altitude_m)
    t = float(state.temperature_k) + temperature_offset_k
    p = float(state.pressure_pa)
    return t, p, p / (R_AIR * t)


def indicated_to_equivalent_mps(kias: float, data: ValidationData) -> tuple[float, str]:
    """An indicated airspeed [kt] as EAS [m/s], by the calibration the data file records.

    The data file converts each KIAS it prints with an airspeed-calibration table (conversion
    ``calibration``, the table named in the note); the same printed speed is converted the same
    way here. Raises SpecError when the file records no calibration for that speed.
    """
    for f in data.figures:
        if (f.conversion == "calibration" and f.printed_unit == "kt" and f.airspeed_type in ("eas", "cas")
                and math.isclose(f.printed_value, kias, abs_tol=1e-9)):
            return f.value, f"{kias:g} KIAS = {f.value / u.KNOT:.4g} KCAS (the data file's calibration, {f.key})"
    raise SpecError(str(data.path), [f"no airspeed calibration for {kias:g} KIAS: add a figure converting it "
                                     "(conversion method 'calibration') or state the speed as KCAS"])


def flight_condition(figure: PublishedFigure, data: ValidationData) -> FlightCondition:
    """The data file's conditions of ``figure`` as a flyable :class:`FlightCondition`.

    ``altitude_m`` is the pressure altitude; ``isa: false`` with ``temperature_offset_k`` sets the
    outside air temperature (without an offset the ISA is flown and the text says so); an
    ``airspeed`` such as "Vy, 76 KIAS" is converted to EAS (KIAS by the file's own calibration,
    KCAS taken as KEAS); a ``power`` such as "75 % BHP" becomes a fraction of rated power.
    """
    c = figure.conditions
    h = float(c["altitude_m"])
    isa_flag = bool(c["isa"])
    offset = 0.0 if isa_flag else float(c.get("temperature_offset_k", 0.0) or 0.0)
    t, p, rho = nonstandard_atmosphere(h, offset)
    parts = [f"{h:.0f} m pressure altitude ({h / u.FOOT:,.0f} ft)"]
    if isa_flag:
        parts.append("ISA")
    elif "temperature_offset_k" in c:
        parts.append(f"ISA {offset:+.0f} K (OAT {t - u.ZERO_CELSIUS:.1f} degC)")
    else:
        parts.append("not ISA, temperature not published: flown in ISA")
    eas = tas = None
    speed_text = ""
    text = str(c.get("airspeed", ""))
    m = _SPEED_TEXT.search(text)
    if m:
        value, kind = float(m.group(1)), m.group(2).upper()
        if kind == "KIAS":
            eas, speed_text = indicated_to_equivalent_mps(value, data)
        elif kind in ("KCAS", "KEAS"):
            eas, speed_text = value * u.KNOT, f"{value:g} {kind} taken as EAS"
        else:
            tas, speed_text = value * u.KNOT, f"{value:g} KTAS"
        parts.append(speed_text)
    power_text = str(c.get("power", ""))
    pm = _POWER_TEXT.search(power_text)
    fraction = float(pm.group(1)) / 100.0 if pm else None
    rm = _RPM_TEXT.search(power_text)
    if power_text:
        parts.append(power_text)
    fuel = c.get("fuel_kg")
    burned = c.get("fuel_burned_kg")
    return FlightCondition(
        pressure_altitude_m=h, temperature_offset_k=offset, temperature_k=t, pressure_pa=p, density_kgm3=rho,
        mass_kg=float(c["mass_kg"]), fuel_kg=None if fuel is None else float(fuel),
        fuel_burned_kg=None if burned is None else float(burned), airspeed_eas_mps=eas,
        airspeed_tas_mps=tas, airspeed_text=speed_text, power_fraction=fraction, power_text=power_text,
        rpm=float(rm.group(1)) if rm else None, isa=isa_flag or "temperature_offset_k" not in c,
        text=", ".join(parts))



def matched_session(ac: Aircraft, cond: FlightCondition) -> tuple[Session, float]:
    """A session whose atmosphere is the condition's, and the geometric altitude to fly [m].

    ISA: the pressure altitude is the geometric one. Otherwise JSBSim's temperature bias and
    the geometric altitude are iterated until its pressure altitude and temperature are the
    condition's (a warm atmosphere puts a pressure level higher).

    Raises
    ------
    UavflightError
        The iteration did not match within 20 steps.
    """
    sess = open_session(ac)  # the maneuvers' own step: the trims flown in it are theirs
    h = cond.pressure_altitude_m
    if cond.isa:
        return sess, h
    bias = cond.temperature_offset_k
    for _ in range(20):
        set_temperature_bias(sess, bias)
        sess.set_initial_conditions(h, 30.0)  # any airspeed: only the atmosphere at h is read
        sess.run_ic()
        hp = pressure_altitude_m(sess)
        t = temperature_k(sess)
        if abs(hp - cond.pressure_altitude_m) < PRESSURE_ALTITUDE_MATCH_M and \
                abs(t - cond.temperature_k) < TEMPERATURE_MATCH_K:
            return sess, h
        h += (cond.pressure_altitude_m - hp) * t / float(isa(cond.pressure_altitude_m).temperature_k)
        bias += cond.temperature_k - t
    raise UavflightError(f"JSBSim's atmosphere could not be matched to {cond.text}")


__all__ = [
    "FlightCondition",
    "flight_condition",
    "indicated_to_equivalent_mps",
    "matched_session",
    "nonstandard_atmosphere",
]
