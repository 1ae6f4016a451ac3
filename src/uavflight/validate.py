"""Validation against real aircraft: fly a spec through the conditions of published figures.

A data file in ``tests/validation/data`` (schema: ``tests/validation/README.md``) lists what a real
aircraft does - a handbook's rate of climb, ceiling, speeds, fuel flow, a UAV's endurance - with
the conditions each figure holds for. :func:`validate` generates the spec's aircraft, flies each
figure's conditions in JSBSim with the existing maneuvers and sets three numbers side by side:

* **published**: the figure as the data file stores it (SI, in the airspeed type it names);
* **simulated**: what the generated aircraft flew in those conditions;
* **book**: the book's closed form with the spec's own constants (:mod:`uavflight.predict`).

Each figure that issue 6 sets a target for is checked against it (:data:`TARGETS`); the others are
shown for information. A miss is data: the result says by how much, and its note names the model
that is the likely cause with numbers from the flight itself (the as-flown propeller efficiency,
shaft power and rpm against the spec's, the drag coefficient or C_Lmax the published figure would
need, ...). Targets are never loosened and spec values are never changed to meet a figure.

How each quantity is flown
--------------------------
rate_of_climb
    Steady full-throttle climb (:func:`~uavflight.maneuvers.steady_climb`) at the figure's airspeed
    (an indicated airspeed converted with the calibration the data file itself records), in the
    figure's atmosphere (a temperature offset is set on JSBSim's atmosphere); without an airspeed,
    the maximum of a climb curve.
best_rate_of_climb_speed
    The best-climb speed of the climb curve at the figure's altitude, compared in its airspeed type.
service_ceiling
    Climb curves at sea level, half the published ceiling, the published ceiling and upwards in
    1,000 m steps until the maximum climb rate is below 100 ft/min; the ceiling is interpolated
    (:func:`~uavflight.figures.ceilings_from_rates`).
max_level_speed
    The highest level-trim speed at full throttle (:func:`~uavflight.maneuvers.max_level_speed`).
cruise_true_airspeed, cruise_fuel_flow
    Level trims at the figure's altitude, searched in airspeed until the shaft power is the
    figure's fraction of the rated power; TAS, and the fuel flow of the generated fuel system
    (``systems/fuel/flow-kgps``). When full throttle cannot give that power the nearest flyable
    point (full-throttle level flight) is reported and the figure counts as missed.
stall_speed
    The idle deceleration to the stall (:func:`~uavflight.maneuvers.stall`), in the figure's
    airspeed type, by the definition its ``conditions.stall_definition`` names:
    ``minimum_speed`` (14 CFR 23.49 with the 23.201 procedure, what a handbook prints: the lowest
    speed reached slowing at no more than 1 kt/s; a faster deceleration fails the condition) or
    ``one_g`` (the 1-g speed at the C_L reached, the book's eq. 3.5 definition).
best_glide_speed, glide_ratio
    Power-off glides (propeller windmilling) at equivalent airspeeds from 0.75 to 1.25 times the
    book's (L/D)max speed and at the published speed, the best refined by a parabola through its
    neighbours; the best ratio and its equivalent airspeed.
endurance, range, mean_ground_speed, cruise_altitude
    One cruise at the figure's altitude, constant (L/D)max lift coefficient (capped at 0.9 C_Lmax)
    until the usable fuel is gone (:func:`~uavflight.maneuvers.cruise`).
"""

from __future__ import annotations

import contextlib
import logging
import math
import re
import tempfile
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np
import yaml
from scipy.optimize import brentq

from . import book
from . import units as u
from .atmosphere import R_AIR, RHO0, equivalent_airspeed, isa
from .errors import SpecError, UavflightError
from .fdm import JSBSIM_VERSION, Session
from .figures import ceilings_from_rates
from .maneuvers import (
    climb_curve,
    cruise,
    glide,
    max_level_speed,
    open_session,
    stall,
    steady_climb,
    trimmed_session,
)
from .model import Aircraft
from .predict import SERVICE_CEILING_CLIMB_MPS, BookAircraft, book_aircraft_from_spec, predict
from .propulsion import operating_point
from .results import ClimbCurve, FlightResult, LevelSpeed, Progress, TrimResult
from .spec import AircraftSpec, load_spec

log = logging.getLogger(__name__)

SCHEMA_VERSION = 1

#: Issue 6's targets on |simulated / published - 1|, by quantity. Figures of other quantities are
#: shown for information (no target). Why each is physically reasonable:
TARGETS: Mapping[str, float] = MappingProxyType({
    # A handbook's climb rate is a new aircraft at a test pilot's hands, rounded to 5 ft/min; the
    # KIAS -> KCAS step of the data is good to about 1 kt, which costs well under 1 % on a flat
    # ROC curve. 5 % is about 35 ft/min on a 172.
    "rate_of_climb": 0.05,
    # The ceiling is where the climb rate is 100 ft/min; a 5 % ceiling error is a ~25 ft/min
    # climb-rate error there, the same absolute accuracy as at sea level.
    "service_ceiling": 0.05,
    # V_max goes as the cube root of power over drag: 5 % in speed is 15 % in P/D, far wider
    # than the handbook's digits (1 kt), so it checks C_D0 and the propeller at high J.
    "max_level_speed": 0.05,
    # Fuel flow is c P: 5 % covers the handbook's 0.1 GPH digits (1.2 %) and mixture practice.
    "cruise_fuel_flow": 0.05,
    # V_s goes as C_Lmax^-1/2: 3 % is 6 % in C_Lmax; the handbook prints whole knots (2 %).
    "stall_speed": 0.03,
    # Best-glide speed goes as (k / C_D0)^1/4: 3 % is 12 % in the polar's shape.
    "best_glide_speed": 0.03,
    # A real flight in real weather with an unpublished speed schedule and fuel quantity:
    # 10 % is the allowance for the flight's unknowns.
    "endurance": 0.10,
})

FIGURE_UNITS = frozenset({"m", "m/s", "m^2", "kg", "kg/s", "s", "W", "J", "1"})
AIRSPEED_TYPES = frozenset({"tas", "eas", "cas", "ground"})
STALL_DEFINITIONS = frozenset({"minimum_speed", "one_g"})
#: 14 CFR 23.201(b) (pre-2017 text): the speed is reduced "at a rate not exceeding one knot per second" [m/s^2].
CERTIFICATION_STALL_DECELERATION_MPS2 = 1.0 * u.KNOT

GLIDE_ALTITUDE_ALLOWANCE_M = 1000.0  # glides start this far above the figure's altitude [m]
GLIDE_SPEED_FRACTIONS = tuple(np.round(np.linspace(0.75, 1.25, 11), 3))  # x book (L/D)max EAS [-]
CEILING_STEP_M = 1000.0  # climb curves above the published ceiling, until bracketed [m]
CEILING_MAX_EXTRA = 4  # at most this many curves above the published ceiling [-]
POWER_MATCH_TOLERANCE = 0.005  # a power setting is reached when within 0.5 % of rated [-]
#: The spec's c "matches" a published fuel flow when within this of the c it implies: the handbook
#: prints flows to 0.1 US gal/h (1.2 % at 8.4 GPH), so a smaller difference is no evidence on c [-].
FUEL_SFC_MATCH = 0.012
TEMPERATURE_MATCH_K = 0.01  # JSBSim's atmosphere matched to the figure's OAT [K]
PRESSURE_ALTITUDE_MATCH_M = 0.05  # ... and pressure altitude [m]

# SI size of a unit a document prints (for display in the printed unit), from uavflight.units.
_PRINTED_UNITS: Mapping[str, float] = MappingProxyType({
    "m": 1.0, "m/s": 1.0, "kg": 1.0, "kg/s": 1.0, "s": 1.0, "W": 1.0, "1": 1.0, "km": 1000.0,
    "ft": u.FOOT, "ft/min": u.FOOT_PER_MINUTE, "kt": u.KNOT, "mph": u.STATUTE_MILE / u.HOUR,
    "h": u.HOUR, "min": u.MINUTE, "lb": u.POUND_MASS, "hp": u.HORSEPOWER,
})
_SPEED_TEXT = re.compile(r"(\d+(?:\.\d+)?)\s*(KIAS|KCAS|KEAS|KTAS)\b", re.IGNORECASE)
_POWER_TEXT = re.compile(r"(\d+(?:\.\d+)?)\s*%\s*(?:BHP|power)", re.IGNORECASE)
_RPM_TEXT = re.compile(r"(\d{3,5})\s*rpm", re.IGNORECASE)


# ============================================================================ the data file


@dataclass(frozen=True)
class PublishedFigure:
    """One published performance figure of a real aircraft, as the data file gives it (SI)."""

    index: int  # position in the data file's ``figures`` list [-]
    quantity: str  # snake_case name, e.g. "rate_of_climb"
    value: float  # the figure [SI unit of ``unit``]
    unit: str  # its SI unit ("m/s", "m", "kg/s", "s", "1", ...)
    airspeed_type: str | None  # for speeds: "tas", "eas", "cas" or "ground"
    published: str  # the figure with its label, as printed
    printed_value: float  # as printed [printed_unit]
    printed_unit: str  # "ft/min", "kt", "US gal/h", "h", ...
    conversion: str  # "direct", "fuel_density", "calibration" or "derived"
    conversion_note: str
    fuel_density_kgm3: float | None  # for fuel_density conversions [kg/m^3]
    conditions: Mapping[str, object] = field(compare=False)
    source: str = ""
    verification: str = ""  # "read", "secondary" or "recalled"
    notes: str = ""

    @property
    def key(self) -> str:
        """``quantity[index]``: unique within a data file."""
        return f"{self.quantity}[{self.index}]"

    @property
    def target(self) -> float | None:
        """The issue's tolerance on this figure, or None when it is shown for information."""
        return TARGETS.get(self.quantity)

    def display_factor(self) -> float:
        """SI size of the printed unit, for showing values as the document prints them [SI/unit]."""
        if self.printed_unit in _PRINTED_UNITS:
            return _PRINTED_UNITS[self.printed_unit]
        if self.printed_unit == "US gal/h" and self.fuel_density_kgm3 is not None:
            return self.fuel_density_kgm3 * u.US_GALLON / u.HOUR
        return 1.0

    @property
    def display_unit(self) -> str:
        unit = self.printed_unit if (self.printed_unit in _PRINTED_UNITS or self.display_factor() != 1.0) \
            else self.unit
        if self.airspeed_type in ("eas", "cas", "tas") and unit == "kt":
            return f"kt {self.airspeed_type.upper()}"
        return unit


@dataclass(frozen=True)
class ValidationData:
    """A validation data file: what a real aircraft does, and where each figure came from."""

    path: Path
    aircraft: str  # the spec file stem in aircraft/
    title: str
    source: str
    figures: tuple[PublishedFigure, ...]


def _fuel_density_kgm3(conv: Mapping, where: str, problems: list[str]) -> float | None:
    if "fuel_density_lb_per_us_gal" in conv:
        return float(conv["fuel_density_lb_per_us_gal"]) * u.POUND_MASS / u.US_GALLON
    if "fuel_density_kg_per_l" in conv:
        return float(conv["fuel_density_kg_per_l"]) * 1000.0  # kg/L -> kg/m^3 (SI prefix)
    problems.append(f"{where}.conversion: method fuel_density needs fuel_density_lb_per_us_gal or "
                    "fuel_density_kg_per_l")
    return None


def load_validation_data(path: str | Path) -> ValidationData:
    """Read and check a validation data file (``yaml.safe_load``).

    Raises
    ------
    SpecError
        Every problem at once, each with its path in the file.
    """
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise SpecError(str(path), [f"cannot be read as YAML: {exc}"]) from exc
    problems: list[str] = []
    if not isinstance(doc, dict):
        raise SpecError(str(path), ["the file must hold a mapping"])
    if doc.get("schema_version") != SCHEMA_VERSION:
        problems.append(f"schema_version: must be {SCHEMA_VERSION}, got {doc.get('schema_version')!r}")
    aircraft = doc.get("aircraft")
    if not isinstance(aircraft, str) or not aircraft:
        problems.append(f"aircraft: must name a spec file stem, got {aircraft!r}")
    raw = doc.get("figures")
    if not isinstance(raw, list) or not raw:
        problems.append("figures: must be a non-empty list")
        raw = []
    figures = []
    for i, f in enumerate(raw):
        where = f"figures[{i}]"
        if not isinstance(f, dict):
            problems.append(f"{where}: must be a mapping")
            continue
        n_before = len(problems)
        for key in ("quantity", "value", "unit", "conditions", "as_printed", "conversion", "source",
                    "verification", "published"):
            if key not in f:
                problems.append(f"{where}.{key}: missing")
        if len(problems) > n_before:
            continue
        if f["unit"] not in FIGURE_UNITS:
            problems.append(f"{where}.unit: must be one of {sorted(FIGURE_UNITS)}, got {f['unit']!r}")
        if not isinstance(f["value"], (int, float)) or isinstance(f["value"], bool) or \
                not math.isfinite(float(f["value"])):
            problems.append(f"{where}.value: must be a finite number, got {f['value']!r}")
            continue
        ast = f.get("airspeed_type")
        if ast is not None and ast not in AIRSPEED_TYPES:
            problems.append(f"{where}.airspeed_type: must be one of {sorted(AIRSPEED_TYPES)}, got {ast!r}")
        cond = f["conditions"]
        if not isinstance(cond, dict):
            problems.append(f"{where}.conditions: must be a mapping")
            continue
        for key in ("altitude_m", "isa", "mass_kg"):
            if key not in cond:
                problems.append(f"{where}.conditions.{key}: missing")
        if f["quantity"] == "stall_speed" and cond.get("stall_definition") not in STALL_DEFINITIONS:
            problems.append(f"{where}.conditions.stall_definition: must be one of {sorted(STALL_DEFINITIONS)} "
                            f"(minimum_speed: the certification minimum speed at <= 1 kt/s; one_g: the 1-g speed "
                            f"at C_Lmax), got {cond.get('stall_definition')!r}")
        burned = cond.get("fuel_burned_kg")
        if burned is not None:
            fuel = cond.get("fuel_kg")
            if not isinstance(burned, (int, float)) or isinstance(burned, bool) or burned <= 0 or \
                    not isinstance(fuel, (int, float)) or burned > fuel:
                problems.append(f"{where}.conditions.fuel_burned_kg: must be a number > 0 and at most "
                                f"conditions.fuel_kg ({fuel!r}), got {burned!r}")
        if cond.get("isa") is False and "temperature_offset_k" in cond and \
                not isinstance(cond["temperature_offset_k"], (int, float)):
            problems.append(f"{where}.conditions.temperature_offset_k: must be a number")
        printed = f["as_printed"] if isinstance(f["as_printed"], dict) else {}
        conv = f["conversion"] if isinstance(f["conversion"], dict) else {}
        method = conv.get("method", "")
        density = _fuel_density_kgm3(conv, where, problems) if method == "fuel_density" else None
        figures.append(PublishedFigure(
            index=i, quantity=str(f["quantity"]), value=float(f["value"]), unit=str(f["unit"]),
            airspeed_type=ast, published=str(f["published"]),
            printed_value=float(printed.get("value", math.nan)), printed_unit=str(printed.get("unit", "")),
            conversion=str(method), conversion_note=str(conv.get("note", "")), fuel_density_kgm3=density,
            conditions=MappingProxyType(dict(cond)), source=str(f["source"]),
            verification=str(f["verification"]), notes=str(f.get("notes", ""))))
    if problems:
        raise SpecError(str(path), problems)
    return ValidationData(path=path, aircraft=aircraft, title=str(doc.get("title", "")),
                          source=str(doc.get("source", "")), figures=tuple(figures))


def default_data_dirs() -> tuple[Path, ...]:
    """Where validation data is looked for: ``tests/validation/data`` under the working directory
    and under the source tree this package was installed from (editable install)."""
    here = Path(__file__).resolve().parents[2] / "tests" / "validation" / "data"
    cwd = Path.cwd() / "tests" / "validation" / "data"
    return tuple(dict.fromkeys(p for p in (cwd, here) if p.is_dir()))


def _data_aircraft(path: Path) -> str | None:
    with contextlib.suppress(OSError, yaml.YAMLError, AttributeError):
        doc = yaml.safe_load(path.read_text(encoding="utf-8"))
        value = doc.get("aircraft")
        return value if isinstance(value, str) else None
    return None


def find_data_file(spec: AircraftSpec, data_dirs: Sequence[Path] | None = None) -> Path:
    """The data file whose ``aircraft:`` key names this spec (its file stem, else its name).

    Looked for next to the spec (``<spec dir>/../tests/validation/data``) first, then in
    :func:`default_data_dirs`. Raises :class:`UavflightError` when there is none.
    """
    dirs: list[Path] = list(data_dirs) if data_dirs is not None else []
    stem = Path(spec.source_path).stem if spec.source_path else spec.name
    if data_dirs is None:
        if spec.source_path:
            near = Path(spec.source_path).resolve().parent.parent / "tests" / "validation" / "data"
            if near.is_dir():
                dirs.append(near)
        dirs.extend(default_data_dirs())
    for d in dict.fromkeys(Path(x).resolve() for x in dirs):
        for path in sorted(d.glob("*.yaml")):
            if _data_aircraft(path) in (stem, spec.name):
                return path
    looked = ", ".join(str(d) for d in dirs) or "nowhere (no tests/validation/data found)"
    raise UavflightError(f"{spec.source_path or spec.name}: no validation data file with 'aircraft: {stem}' "
                         f"in {looked}")


def bundled_validations(data_dirs: Sequence[Path] | None = None) -> list[tuple[Path, Path]]:
    """(spec path, data path) for every data file whose spec exists in ``aircraft/`` beside it."""
    pairs = []
    for d in data_dirs if data_dirs is not None else default_data_dirs():
        root = Path(d).resolve().parents[2]
        for path in sorted(Path(d).glob("*.yaml")):
            stem = _data_aircraft(path)
            spec = root / "aircraft" / f"{stem}.yaml"
            if stem and spec.is_file():
                pairs.append((spec, path))
    return list(dict.fromkeys(pairs))


# ============================================================================ the conditions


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
        parts.append(f"ISA {offset:+.0f} K (OAT {t - 273.15:.1f} degC)")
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


# ============================================================================ results


@dataclass(frozen=True)
class FigureResult:
    """One published figure beside what JSBSim flew and what the book predicts."""

    quantity: str
    key: str  # quantity[index] in the data file
    published_text: str
    condition: str  # how it was flown
    unit: str  # SI unit of published, simulated and book
    airspeed_type: str | None
    published: float
    simulated: float  # NaN when it could not be flown
    book: float | None  # the book with the spec's constants
    tolerance: float | None  # None: shown for information
    passed: bool | None  # None: no target
    status: str  # "ok", "condition_not_reached", "not_flown", "run_failed"
    note: str
    source: str
    verification: str
    display_unit: str
    display_factor: float  # SI per display unit
    elapsed_s: float = 0.0  # wall time to fly it (flights shared with earlier figures are not counted) [s]

    @property
    def error(self) -> float | None:
        """simulated / published - 1 [-]."""
        return _rel(self.simulated, self.published)

    @property
    def book_error(self) -> float | None:
        """book / published - 1 [-]."""
        return _rel(self.book, self.published)

    def to_json(self) -> dict:
        d = {k: getattr(self, k) for k in self.__dataclass_fields__}
        d["error"] = self.error
        d["book_error"] = self.book_error
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}


@dataclass(frozen=True)
class ValidationResult:
    """A spec flown through every figure of its data file."""

    aircraft: str
    spec_path: str | None
    data_path: Path
    title: str
    figures: tuple[FigureResult, ...]
    elapsed_s: float  # wall time of the whole validation [s]
    jsbsim_version: str = JSBSIM_VERSION

    @property
    def checked(self) -> tuple[FigureResult, ...]:
        return tuple(f for f in self.figures if f.tolerance is not None)

    @property
    def missed(self) -> tuple[FigureResult, ...]:
        return tuple(f for f in self.figures if f.passed is False)

    @property
    def passed(self) -> bool:
        """True when every figure with a target is within it."""
        return not self.missed

    def to_json(self) -> dict:
        return {
            "aircraft": self.aircraft, "spec": self.spec_path, "data": str(self.data_path), "title": self.title,
            "jsbsim_version": self.jsbsim_version, "passed": self.passed, "elapsed_s": self.elapsed_s,
            "checked": len(self.checked), "missed": len(self.missed),
            "figures": [f.to_json() for f in self.figures],
        }


def _rel(x: float | None, ref: float | None) -> float | None:
    if x is None or ref is None or not math.isfinite(x) or not math.isfinite(ref) or ref == 0:
        return None
    return x / ref - 1.0


def _pct(x: float | None) -> str:
    return "n/a" if x is None else f"{100 * x:+.1f} %"


# ============================================================================ flying


@dataclass(frozen=True)
class _PowerPoint:
    """Level flight at a power setting: the trim, the fuel flow, and whether the power was reached."""

    trim: TrimResult
    fuel_flow_kgps: float
    reached: bool
    target_w: float


@dataclass(frozen=True)
class _GlidePoint:
    eas_mps: float
    flight: FlightResult

    @property
    def ratio(self) -> float:
        return self.flight.figures.get("glide_ratio", math.nan) if self.flight.ok else math.nan


class _Validator:
    """Flies one aircraft through its figures; flights shared by several figures are cached."""

    def __init__(self, ac: Aircraft, data: ValidationData, progress: Progress | None):
        self.ac, self.spec, self.data, self.progress = ac, ac.spec, data, progress
        self.book_ac: BookAircraft = book_aircraft_from_spec(ac.spec)
        self.weight_n = ac.spec.mass.gross_kg * u.G0
        self._curves: dict[float, ClimbCurve] = {}
        self._power: dict[tuple, _PowerPoint] = {}
        self._vmax: dict[tuple, LevelSpeed | TrimResult] = {}
        self._glides: dict[float, list[_GlidePoint]] = {}
        self._cruise: dict[tuple[float, float], FlightResult] = {}  # by altitude and reserve
        self._stall: dict[float, FlightResult] = {}

    def _step(self, label: str) -> None:
        if self.progress is not None:
            self.progress(label, 0.0, 0.0)

    # ---------------------------------------------------------------- atmosphere

    def _session(self, cond: FlightCondition) -> tuple[Session, float]:
        """A session whose atmosphere is the condition's, and the geometric altitude to fly [m].

        ISA: the pressure altitude is the geometric one. Otherwise JSBSim's temperature bias and
        the geometric altitude are iterated until its pressure altitude and temperature are the
        condition's (a warm atmosphere puts a pressure level higher).
        """
        sess = open_session(self.ac, 1.0 / 120.0)
        h = cond.pressure_altitude_m
        if cond.isa:
            return sess, h
        bias = cond.temperature_offset_k
        for _ in range(20):
            sess["atmosphere/delta-T"] = bias / u.RANKINE
            sess.set_initial_conditions(h, 30.0)
            sess.run_ic()
            hp = sess["atmosphere/pressure-altitude"] * u.FOOT
            t = sess["atmosphere/T-R"] * u.RANKINE
            if abs(hp - cond.pressure_altitude_m) < PRESSURE_ALTITUDE_MATCH_M and \
                    abs(t - cond.temperature_k) < TEMPERATURE_MATCH_K:
                return sess, h
            h += (cond.pressure_altitude_m - hp) * t / float(isa(cond.pressure_altitude_m).temperature_k)
            bias += cond.temperature_k - t
        raise UavflightError(f"JSBSim's atmosphere could not be matched to {cond.text}")

    def _check_weight(self, cond: FlightCondition) -> str | None:
        """Why the condition cannot be flown with this spec's weights, or None."""
        m = self.spec.mass
        if not math.isclose(cond.mass_kg, m.gross_kg, rel_tol=1e-6):
            return (f"the figure is for {cond.mass_kg:.2f} kg but the spec's take-off mass is {m.gross_kg:.2f} kg; "
                    "the generated aircraft flies at its take-off mass")
        if cond.fuel_kg is not None and not math.isclose(cond.fuel_kg, m.fuel_kg, rel_tol=1e-6):
            return f"the figure is for {cond.fuel_kg:.3f} kg of fuel but the spec carries {m.fuel_kg:.3f} kg"
        return None

    # ---------------------------------------------------------------- shared flights

    def curve(self, altitude_m: float) -> ClimbCurve:
        if altitude_m not in self._curves:
            self._step(f"climb curve at {altitude_m:.0f} m")
            self._curves[altitude_m] = climb_curve(self.ac, altitude_m)
        return self._curves[altitude_m]

    def full_throttle_level(self, cond: FlightCondition) -> TrimResult:
        """Level trim at full throttle, highest speed, in the condition's atmosphere."""
        key = (cond.pressure_altitude_m, cond.temperature_offset_k, cond.isa)
        if key not in self._vmax:
            self._step(f"maximum level speed at {cond.pressure_altitude_m:.0f} m")
            sess, h = self._session(cond)  # ISA: a new session at the pressure altitude
            r = max_level_speed(self.ac, h, session=sess)
            self._vmax[key] = r.trim if r.status == "ok" else TrimResult(False, r.status, r.message, h, math.nan, 0.0)
        return self._vmax[key]

    def _stall_tas(self, cond: FlightCondition) -> float:
        return self.ac.speed_for_cl_mps(self.ac.aero.cl_max, cond.pressure_altitude_m, self.weight_n,
                                        cond.density_kgm3)

    def level_at_power(self, cond: FlightCondition) -> _PowerPoint:
        """Level trim where the shaft power is the condition's fraction of rated power."""
        key = (cond.pressure_altitude_m, cond.temperature_offset_k, cond.isa, cond.power_fraction)
        if key in self._power:
            return self._power[key]
        self._step(f"level flight at {100 * cond.power_fraction:.0f} % power")
        target = cond.power_fraction * self.spec.propulsion.max_power_w
        sess, h = self._session(cond)

        def at(v: float) -> tuple[TrimResult, float]:
            t = trimmed_session(self.ac, h, v, session=sess)[1]
            return t, (t.fuel_flow_kgps if t.success else math.nan)

        top = self.full_throttle_level(cond)
        if not top.success:
            raise UavflightError(f"{self.spec.name}: no level flight at full throttle in {cond.text}: {top.message}")
        if top.shaft_power_w < target * (1.0 - POWER_MATCH_TOLERANCE):
            t, ff = at(top.tas_mps)
            point = _PowerPoint(t, ff, False, target)
        else:
            lo = 1.3 * self._stall_tas(cond)
            t_lo, _ = at(lo)
            if not t_lo.success or t_lo.shaft_power_w > target:
                raise UavflightError(f"{self.spec.name}: {100 * cond.power_fraction:.0f} % power is below what "
                                     f"level flight needs at {lo:.1f} m/s in {cond.text}")
            v = brentq(lambda x: at(x)[0].shaft_power_w - target, lo, top.tas_mps, xtol=1e-3)
            t, ff = at(v)
            point = _PowerPoint(t, ff, True, target)
        self._power[key] = point
        return point

    def glides(self, cond: FlightCondition) -> list[_GlidePoint]:
        """Glides over a range of EAS (and at the condition's own airspeed), best refined."""
        h0 = cond.pressure_altitude_m + GLIDE_ALTITUDE_ALLOWANCE_M
        if h0 in self._glides:
            return self._glides[h0]
        self._step("glides")
        v_ld = float(book.speed_for_max_lift_to_drag(self.weight_n, RHO0, self.spec.wing.area_m2,
                                                     self.spec.wing.aspect_ratio,
                                                     self.spec.wing.oswald_efficiency, self.spec.drag.cd0))
        h_mid = h0 - 0.3 * GLIDE_ALTITUDE_ALLOWANCE_M  # about the middle of the averaged half
        sigma_mid = float(isa(h_mid).density_kgm3) / RHO0
        targets = [v_ld * f for f in GLIDE_SPEED_FRACTIONS]
        if cond.airspeed_eas_mps is not None:
            targets.append(cond.airspeed_eas_mps)

        def fly(eas: float) -> _GlidePoint:
            r = glide(self.ac, h0, eas / math.sqrt(sigma_mid))
            f = r.figures
            flown = equivalent_airspeed(f["tas_mps"], f["density_kgm3"]) if r.ok and "tas_mps" in f else eas
            return _GlidePoint(flown, r)

        points = sorted((fly(v) for v in sorted(set(targets))), key=lambda p: p.eas_mps)
        ok = [p for p in points if math.isfinite(p.ratio)]
        if len(ok) >= 3:
            i = int(np.argmax([p.ratio for p in ok]))
            i = min(max(i, 1), len(ok) - 2)
            x = np.array([p.eas_mps for p in ok[i - 1:i + 2]])
            y = np.array([p.ratio for p in ok[i - 1:i + 2]])
            a, b, _ = np.polyfit(x, y, 2)
            if a < 0:
                vertex = float(np.clip(-b / (2 * a), x[0], x[-1]))
                points.append(fly(vertex))
        self._glides[h0] = sorted(points, key=lambda p: p.eas_mps)
        return self._glides[h0]

    def cruise_leg(self, cond: FlightCondition) -> FlightResult:
        """The book's economical cruise at the condition's altitude until its fuel has burned: all
        of the spec's, or the figure's ``fuel_burned_kg`` (a flight that landed with fuel left)."""
        h = cond.pressure_altitude_m
        reserve = self._reserve_fraction(cond)
        if (h, reserve) not in self._cruise:
            self._step(f"cruise at {h:.0f} m until {self._burn_kg(cond):.2f} kg of fuel have burned")
            self._cruise[h, reserve] = cruise(self.ac, h, reserve_fraction=reserve, progress=self.progress)
        return self._cruise[h, reserve]

    def _burn_kg(self, cond: FlightCondition) -> float:
        return self.spec.mass.fuel_kg if cond.fuel_burned_kg is None else cond.fuel_burned_kg

    def _reserve_fraction(self, cond: FlightCondition) -> float:
        return 1.0 - self._burn_kg(cond) / self.spec.mass.fuel_kg

    def stall_run(self, cond: FlightCondition) -> FlightResult:
        h = cond.pressure_altitude_m
        if h not in self._stall:
            self._step("stall")
            self._stall[h] = stall(self.ac, h)
        return self._stall[h]

    # ---------------------------------------------------------------- per figure

    def figure(self, fig: PublishedFigure) -> FigureResult:
        t0 = time.perf_counter()
        cond = flight_condition(fig, self.data)
        why_not = self._check_weight(cond)
        handler = _HANDLERS.get(fig.quantity)
        if why_not is None and handler is None:
            why_not = f"no flight is defined for the quantity {fig.quantity!r}"
        if why_not is not None:
            return self._result(fig, cond, math.nan, None, "not_flown", f"not flown: {why_not}", t0)
        sim, book_value, status, note = handler(self, fig, cond)
        return self._result(fig, cond, sim, book_value, status, note, t0)

    def _result(self, fig: PublishedFigure, cond: FlightCondition, sim: float, book_value: float | None,
                status: str, note: str, t0: float) -> FigureResult:
        tol = fig.target
        err = _rel(sim, fig.value)
        passed = None if tol is None else (status == "ok" and err is not None and abs(err) <= tol)
        if fig.verification == "recalled":
            note += (" The published figure is marked 'recalled' in the data file (from the document as "
                     "remembered, not read in a copy); treat its verdict accordingly.")
        if tol is not None and passed is False and status == "ok":
            note = f"MISSED by {_pct(err)} (target {100 * tol:.0f} %). " + note
        return FigureResult(
            quantity=fig.quantity, key=fig.key, published_text=fig.published, condition=cond.text,
            unit=fig.unit, airspeed_type=fig.airspeed_type, published=fig.value, simulated=float(sim),
            book=None if book_value is None or not math.isfinite(book_value) else float(book_value),
            tolerance=tol, passed=passed, status=status, note=note, source=fig.source,
            verification=fig.verification, display_unit=fig.display_unit, display_factor=fig.display_factor(),
            elapsed_s=time.perf_counter() - t0)

    # ---------------------------------------------------------------- book helpers

    def _book_excess_power(self, rho: float, v: float) -> float:
        """eta P_A - D V with the spec's constants at density rho [W] (eqs. 4.5, 4.6)."""
        b = self.book_ac
        p_a = book.power_available(b.propeller_efficiency, b.max_power_sl_w * float(b.power_lapse(rho / RHO0)))
        d = book.level_flight_drag(b.weight_takeoff_n, rho, v, b.wing_area_m2, b.cd0, b.aspect_ratio,
                                   b.oswald_efficiency)
        return float(p_a - book.power_required(d, v))

    def _book_speed_at_power(self, rho: float, shaft_power_w: float) -> float:
        """Highest level speed where D V = eta P [m/s], spec constants."""
        b = self.book_ac

        def f(v: float) -> float:
            d = book.level_flight_drag(b.weight_takeoff_n, rho, v, b.wing_area_m2, b.cd0, b.aspect_ratio,
                                       b.oswald_efficiency)
            return b.propeller_efficiency * shaft_power_w - float(d) * v

        v_mp = float(book.speed_for_min_power(b.weight_takeoff_n, rho, b.wing_area_m2, b.aspect_ratio,
                                              b.oswald_efficiency, b.cd0))
        if f(v_mp) <= 0:
            return math.nan
        hi = 2 * v_mp
        while f(hi) > 0:
            hi *= 1.5
        return float(brentq(f, v_mp, hi, xtol=1e-6))

    def _k(self) -> float:
        w = self.spec.wing
        return 1.0 / (math.pi * w.aspect_ratio * w.oswald_efficiency)

    def _speed_in(self, fig: PublishedFigure, cond: FlightCondition, tas_mps: float, rho_flown: float) -> float:
        """A flown true airspeed in the figure's airspeed type (EAS, or TAS at the figure's density)."""
        eas = equivalent_airspeed(tas_mps, rho_flown)
        if fig.airspeed_type in ("eas", "cas"):
            return eas
        return cond.tas_from_eas(eas)

    def _flown_propulsion(self, t: TrimResult, h: float) -> str:
        b = self.book_ac
        return (f"as flown eta {t.propeller_efficiency:.3f} at J {t.advance_ratio:.3f}, {t.propeller_rpm:.0f} rpm, "
                f"shaft power {t.shaft_power_w / 1000:.1f} kW (spec: eta {b.propeller_efficiency:.2f}, "
                f"{b.shaft_power_w(h) / 1000:.1f} kW at the rated {self.spec.propulsion.rated_rpm or 0:.0f} rpm "
                f"with Gagg-Ferrar lapse)")

    def _excess_power_note(self, sim_roc: float, pub_roc: float, t: TrimResult) -> str:
        """The climb-rate difference as power: what the propeller or the drag would have to give up."""
        dp = (sim_roc - pub_roc) * t.mass_kg * t.gravity_mps2
        tv = t.thrust_n * t.tas_mps
        dv = t.drag_n * t.tas_mps
        word = "more" if dp > 0 else "less"
        return (f"the simulated aircraft has {abs(dp) / 1000:.2f} kW {word} excess power than the published climb "
                f"implies: {100 * abs(dp) / tv:.1f} % of its thrust power T V ({tv / 1000:.1f} kW: propeller "
                f"efficiency or engine power) or {100 * abs(dp) / dv:.1f} % of its drag power D V "
                f"({dv / 1000:.1f} kW: C_D0, e)")

    # ---------------------------------------------------------------- quantities

    def rate_of_climb(self, fig: PublishedFigure, cond: FlightCondition):
        if cond.tas_mps is not None:
            self._step(f"steady climb at {cond.airspeed_text}")
            sess, h = self._session(cond)
            point = steady_climb(self.ac, h, cond.tas_mps, session=sess)
            how = f"steady full-throttle climb at {cond.tas_mps:.2f} m/s TAS"
        else:
            if not cond.isa:
                return math.nan, None, "not_flown", "not flown: a climb curve needs ISA (no airspeed given)"
            curve = self.curve(cond.pressure_altitude_m)
            point = curve.best_point
            how = "maximum of the full-throttle climb curve"
            if point is None:
                return math.nan, None, "run_failed", f"the climb curve failed: {curve.message}"
        if point.status != "ok" or point.trim is None:
            return math.nan, None, "run_failed", f"{how} failed: {point.message}"
        t = point.trim
        book_roc = self._book_excess_power(cond.density_kgm3, t.tas_mps) / self.book_ac.weight_takeoff_n
        note = (f"{how}: {point.rate_of_climb_mps / u.FOOT_PER_MINUTE:.0f} ft/min against the published "
                f"{fig.value / u.FOOT_PER_MINUTE:.0f}; {self._flown_propulsion(t, cond.pressure_altitude_m)}. "
                f"The book with the spec's constants ({book_roc / u.FOOT_PER_MINUTE:.0f} ft/min) assumes the "
                f"spec's eta and rated power at climb speed, where the fixed-pitch propeller turns slowly; ")
        note += self._excess_power_note(point.rate_of_climb_mps, fig.value, t)
        rated, gear = self.spec.propulsion.rated_rpm, self.spec.propulsion.gear_ratio
        if rated and not self.spec.propulsion.is_electric:
            static = operating_point(self.spec, 0.0, 0.0, 1.0).propeller_rpm * gear
            note += (f". The fixed-pitch propeller holds the engine at {100 * t.propeller_rpm * gear / rated:.0f} % "
                     f"of its rated rpm in this climb (the generated propeller's full-throttle static rpm at sea "
                     f"level is {static:.0f}); the thrust power is that shaft power times the propeller's eta at "
                     f"this advance ratio, whose curve passes through the spec's eta at the design point")
        return point.rate_of_climb_mps, book_roc, "ok", note + "."

    def best_rate_of_climb_speed(self, fig: PublishedFigure, cond: FlightCondition):
        if not cond.isa:
            return math.nan, None, "not_flown", "not flown: climb curves are flown in ISA only"
        curve = self.curve(cond.pressure_altitude_m)
        if curve.best_point is None or curve.best_point.trim is None:
            return math.nan, None, "run_failed", f"the climb curve failed: {curve.message}"
        t = curve.best_point.trim
        sim = self._speed_in(fig, cond, curve.best_climb_tas_mps, t.density_kgm3)
        pred = predict(self.book_ac, cond.pressure_altitude_m)
        book_v = pred.speed_max_rate_of_climb_mps
        book_v = None if book_v is None else self._speed_in(fig, cond, book_v, cond.density_kgm3)
        at_pub = ""
        if cond.tas_mps is None and fig.airspeed_type in ("eas", "cas"):
            tas_pub = cond.tas_from_eas(fig.value)
            rocs = [(p.tas_mps, p.rate_of_climb_mps) for p in curve.points if p.status == "ok"]
            if rocs:
                xs, ys = zip(*sorted(rocs), strict=True)
                roc_pub = float(np.interp(tas_pub, xs, ys))
                at_pub = (f"; at the published speed the simulated curve gives {roc_pub / u.FOOT_PER_MINUTE:.0f} "
                          f"ft/min, {100 * (1 - roc_pub / curve.max_rate_of_climb_mps):.1f} % below its maximum")
        note = (f"best-climb speed of the simulated climb curve ({len(curve.points)} speeds, refined), maximum "
                f"{curve.max_rate_of_climb_mps / u.FOOT_PER_MINUTE:.0f} ft/min{at_pub}. The curve is flat at its top, "
                f"so its speed is ill-conditioned (shown, not checked); the book's constant-eta P_A puts it at the "
                f"minimum-power speed")
        return sim, book_v, "ok", note

    def service_ceiling(self, fig: PublishedFigure, cond: FlightCondition):
        if not cond.isa:
            return math.nan, None, "not_flown", "not flown: climb curves are flown in ISA only"
        h_pub = fig.value
        altitudes = [0.0, round(0.5 * h_pub, 1), round(h_pub, 1)]
        for h in altitudes:
            self.curve(h)
        h = altitudes[-1]
        for _ in range(CEILING_MAX_EXTRA):
            if self.curve(h).max_rate_of_climb_mps < SERVICE_CEILING_CLIMB_MPS:
                break
            h = round(h + CEILING_STEP_M, 1)
            altitudes.append(h)
            self.curve(h)
        curves = [self.curve(h) for h in altitudes if self.curve(h).status == "ok"]
        hs = [c.altitude_m for c in curves]
        rocs = [c.max_rate_of_climb_mps for c in curves]
        ceil = ceilings_from_rates(hs, rocs)
        pred = predict(self.book_ac, 0.0)
        if ceil.service_ceiling_m is None:
            return math.nan, pred.service_ceiling_m, "run_failed", f"no service ceiling: {ceil.message}"
        sim = ceil.service_ceiling_m
        roc_at_pub = float(np.interp(h_pub, hs, rocs))
        slope = (rocs[0] - roc_at_pub) / h_pub
        parts = [f"climb curves at {', '.join(f'{x:.0f}' for x in hs)} m, maximum climb rates "
                 f"{', '.join(f'{r / u.FOOT_PER_MINUTE:.0f}' for r in rocs)} ft/min; {ceil.message}. At the published "
                 f"ceiling the simulated aircraft still climbs {roc_at_pub / u.FOOT_PER_MINUTE:.0f} ft/min"]
        sl = [f for f in self.data.figures if f.quantity == "rate_of_climb" and f.conditions.get("isa")
              and float(f.conditions.get("altitude_m", -1)) == 0.0]
        if sl:
            pub_slope = (sl[0].value - SERVICE_CEILING_CLIMB_MPS) / h_pub
            parts.append(f"its climb rate falls {slope / u.FOOT_PER_MINUTE * 1000 * u.FOOT:.0f} ft/min per 1,000 ft "
                         f"from sea level, the published sea-level climb ({sl[0].value / u.FOOT_PER_MINUTE:.0f} "
                         f"ft/min) and ceiling imply {pub_slope / u.FOOT_PER_MINUTE * 1000 * u.FOOT:.0f}")
        lapse = []
        t0 = curves[0].best_point.trim if curves[0].best_point else None
        for c in curves[1:]:
            t = c.best_point.trim if c.best_point else None
            if t is None or t0 is None:
                continue
            sigma = t.density_kgm3 / RHO0
            lapse.append(f"{c.altitude_m:.0f} m: P {t.shaft_power_w / t0.shaft_power_w:.3f} x sea level "
                         f"(Gagg-Ferrar {float(book.piston_power_lapse(sigma)):.3f}), eta {t.propeller_efficiency:.3f}"
                         f", {t.propeller_rpm:.0f} rpm")
        if lapse:
            parts.append("as flown at best climb, against sea level (eta "
                         f"{t0.propeller_efficiency:.3f}, {t0.propeller_rpm:.0f} rpm): " + "; ".join(lapse))
        near = min(curves, key=lambda c: abs(c.altitude_m - h_pub))
        if near.best_point is not None and near.best_point.trim is not None and abs(near.altitude_m - h_pub) < 1 \
                and t0 is not None:
            tc = near.best_point.trim
            dp = (near.max_rate_of_climb_mps - SERVICE_CEILING_CLIMB_MPS) * tc.mass_kg * tc.gravity_mps2
            p_needed = tc.shaft_power_w - dp / tc.propeller_efficiency
            parts.append("at the published ceiling " + self._excess_power_note(
                near.max_rate_of_climb_mps, SERVICE_CEILING_CLIMB_MPS, tc)
                + f"; at the eta flown the shaft power there would have to be {p_needed / 1000:.1f} kW, "
                  f"{p_needed / t0.shaft_power_w:.3f} x the sea-level climb power instead of the flown "
                  f"{tc.shaft_power_w / t0.shaft_power_w:.3f}")
        if sl and abs(sim / fig.value - 1.0) > TARGETS["service_ceiling"]:
            sl_err = rocs[0] / sl[0].value - 1.0
            if abs(sl_err) <= TARGETS["rate_of_climb"]:
                parts.append(
                    f"the sea-level maximum climb matches ({_pct(sl_err)}), so the excess power falls off with "
                    f"altitude at the wrong rate: either the engine's lapse (Gagg-Ferrar here, which the flight "
                    f"reproduces) or a sea-level balance of drag power and thrust power that are both off in the "
                    f"same direction (at a given EAS the drag power grows as 1/sqrt(sigma) while the thrust power "
                    f"falls with the lapse, so the smaller both are, the more slowly the climb rate falls)")
            else:
                parts.append(f"the sea-level maximum climb is already {_pct(sl_err)} off the published "
                             f"{sl[0].value / u.FOOT_PER_MINUTE:.0f} ft/min, and the ceiling inherits it")
        parts.append(f"the book with the spec's constants (eta {self.book_ac.propeller_efficiency:.2f} at every "
                     "speed, Gagg-Ferrar lapse at rated rpm) is far higher")
        return sim, pred.service_ceiling_m, "ok", "; ".join(parts) + "."

    def max_level_speed(self, fig: PublishedFigure, cond: FlightCondition):
        t = self.full_throttle_level(cond)
        if not t.success:
            return math.nan, None, "run_failed", f"no full-throttle level flight: {t.message}"
        sim = self._speed_in(fig, cond, t.tas_mps, t.density_kgm3)
        b = self.book_ac
        book_v = self._book_speed_at_power(cond.density_kgm3, b.max_power_sl_w * float(
            b.power_lapse(cond.density_ratio)))
        book_v = self._speed_in(fig, cond, book_v, cond.density_kgm3) if math.isfinite(book_v) else None
        note = f"level trim at full throttle: {self._flown_propulsion(t, cond.pressure_altitude_m)}; "
        note += self._high_speed_note(fig, cond, t)
        extra = "; ".join(str(fig.conditions[k]) for k in ("configuration",) if k in fig.conditions)
        if extra:
            note += f". Published configuration: {extra}"
        return sim, book_v, "ok", note + "."

    def _high_speed_note(self, fig: PublishedFigure, cond: FlightCondition, t: TrimResult) -> str:
        """What a speed miss at given power needs: C_D0 with the as-flown thrust power, or eta with
        the spec's polar."""
        s = self.spec.wing.area_m2
        v_pub = fig.value if fig.airspeed_type == "tas" else cond.tas_from_eas(fig.value)
        q_pub = 0.5 * cond.density_kgm3 * v_pub**2
        w = t.mass_kg * t.gravity_mps2
        cl_pub = w / (q_pub * s)
        thrust_power = t.thrust_n * t.tas_mps
        cd_flown = t.drag_n / (t.qbar_pa * s)
        cd_needed = thrust_power / v_pub / (q_pub * s)
        cd0_needed = cd_needed - self._k() * cl_pub**2
        drag_book_pub = q_pub * s * (self.spec.drag.cd0 + self._k() * cl_pub**2)
        eta_needed = drag_book_pub * v_pub / t.shaft_power_w
        return (f"the generated drag there is C_D {cd_flown:.4f} at C_L {t.cl_aero:.3f} (book polar "
                f"{self.spec.drag.cd0 + self._k() * t.cl_aero**2:.4f}: the rest is elevator trim drag). To fly the "
                f"published {v_pub / u.KNOT:.0f} KTAS with the thrust power flown ({thrust_power / 1000:.1f} kW) "
                f"C_D0 would have to be {cd0_needed:.4f} (spec {self.spec.drag.cd0:.4f}, "
                f"{_pct(cd0_needed / self.spec.drag.cd0 - 1)}), or with the spec's polar the propeller efficiency "
                f"{eta_needed:.3f} at the shaft power flown (flown {t.propeller_efficiency:.3f})")

    def _cruise_common(self, cond: FlightCondition) -> tuple[_PowerPoint | None, str]:
        if cond.power_fraction is None:
            return None, f"not flown: no power setting could be read from {cond.power_text!r}"
        p = self.level_at_power(cond)
        t = p.trim
        target_pct = 100 * cond.power_fraction
        flown_pct = 100 * t.shaft_power_w / self.spec.propulsion.max_power_w
        rpm_pub = f" (the published {cond.rpm:.0f} rpm)" if cond.rpm else ""
        if p.reached:
            head = (f"level trim at {flown_pct:.1f} % of rated power, {t.propeller_rpm:.0f} rpm{rpm_pub}, eta "
                    f"{t.propeller_efficiency:.3f}")
        else:
            head = (f"CONDITION NOT REACHED: full throttle in level flight gives only {flown_pct:.1f} % of rated "
                    f"power here ({t.shaft_power_w / 1000:.1f} kW at {t.propeller_rpm:.0f} rpm{rpm_pub}, against "
                    f"{target_pct:.0f} % = {p.target_w / 1000:.1f} kW), so the nearest flyable point, full-throttle "
                    f"level flight, is reported: the generated fixed-pitch propeller (designed to reach the rated "
                    f"{self.spec.propulsion.rated_rpm or 0:.0f} rpm at the sea-level maximum speed) holds the engine "
                    f"below rated rpm at this altitude, and the Gagg-Ferrar lapse at rated rpm would give "
                    f"{100 * self.book_ac.shaft_power_w(cond.pressure_altitude_m) / self.book_ac.max_power_sl_w:.1f} "
                    f"%")
        return p, head

    def cruise_true_airspeed(self, fig: PublishedFigure, cond: FlightCondition):
        p, head = self._cruise_common(cond)
        if p is None:
            return math.nan, None, "not_flown", head
        t = p.trim
        sim = self._speed_in(fig, cond, t.tas_mps, t.density_kgm3)
        book_v = self._book_speed_at_power(cond.density_kgm3, p.target_w)
        book_v = self._speed_in(fig, cond, book_v, cond.density_kgm3) if math.isfinite(book_v) else None
        note = head + "; " + self._high_speed_note(fig, cond, t)
        return sim, book_v, "ok" if p.reached else "condition_not_reached", note + "."

    def cruise_fuel_flow(self, fig: PublishedFigure, cond: FlightCondition):
        p, head = self._cruise_common(cond)
        if p is None:
            return math.nan, None, "not_flown", head
        t = p.trim
        c_spec = self.spec.propulsion.sfc_kg_per_kwh * u.KILOGRAM_PER_KILOWATT_HOUR
        book_ff = c_spec * p.target_w
        c_pub = fig.value / p.target_w
        c_flown = p.fuel_flow_kgps / t.shaft_power_w
        lb_hph = u.POUND_PER_HORSEPOWER_HOUR
        c_off = c_spec / c_pub - 1.0
        power_off = t.shaft_power_w / p.target_w - 1.0
        note = (f"{head}; fuel flow {p.fuel_flow_kgps * u.HOUR:.2f} kg/h drawn by the generated fuel system at "
                f"c = {c_flown / lb_hph:.3f} lb/(hp h) (the spec's {c_spec / lb_hph:.3f}, realised exactly) times the "
                f"shaft power. The published figure implies a brake SFC of {c_pub / lb_hph:.3f} lb/(hp h) at the "
                f"published power ({c_off:+.1%} in the spec's c)")
        if abs(c_off) > FUEL_SFC_MATCH:
            note += (": the spec's c is the likely cause"
                     + (f", with the shaft power {_pct(power_off)} off the published setting" if not p.reached else
                        ", not the flying"))
        elif not p.reached:
            note += (f": c matches, so the error is the power setting not reached ({_pct(power_off)} in shaft "
                     f"power)")
        else:
            note += ": c matches and the power is the published one, so this row checks c x P"
        return p.fuel_flow_kgps, book_ff, "ok" if p.reached else "condition_not_reached", note + "."

    def stall_speed(self, fig: PublishedFigure, cond: FlightCondition):
        r = self.stall_run(cond)
        if not r.ok or "stall_speed_mps" not in r.figures:
            return math.nan, None, "run_failed", f"the stall run did not complete: {r.message}"
        f = r.figures
        one_g = self._speed_in(fig, cond, f["stall_speed_mps"], f["density_kgm3"])
        minimum = self._speed_in(fig, cond, f["minimum_tas_mps"], f["density_at_minimum_kgm3"])
        s = self.spec.wing.area_m2
        book_vs = float(book.stall_speed(self.weight_n, cond.density_kgm3, s, self.book_ac.cl_max))
        book_vs = self._speed_in(fig, cond, book_vs, cond.density_kgm3)
        v_pub_tas = fig.value if fig.airspeed_type == "tas" else cond.tas_from_eas(fig.value)
        cl_pub = 2 * f["weight_n"] / (cond.density_kgm3 * s * v_pub_tas**2)
        k = fig.display_factor()
        decel, peak = f["deceleration_mps2"], f["peak_deceleration_mps2"]
        status = "ok"
        if fig.conditions["stall_definition"] == "minimum_speed":
            sim = minimum
            how = (f"the minimum speed reached, as 14 CFR 23.49/23.201 define a published stall speed, slowing at "
                   f"{decel / u.KNOT:.2f} kt/s from 1.1 times that speed and at most {peak / u.KNOT:.2f} kt/s over "
                   f"any 1 s of the entry (the rule allows 1 kt/s); the 1-g speed at that C_L, the book's "
                   f"definition, is {one_g / k:.1f} kt ({_pct(_rel(one_g, fig.value))} on the published)")
            if not max(decel, peak) <= CERTIFICATION_STALL_DECELERATION_MPS2:
                status = "condition_not_reached"
                how += "; CONDITION NOT REACHED: the entry slows faster than the rule's 1 kt/s"
        else:
            sim = one_g
            how = (f"the 1-g speed at that C_L (the book's eq. 3.5 definition); the minimum speed reached was "
                   f"{minimum / k:.1f} kt at {decel / u.KNOT:.2f} kt/s")
        note = (f"idle deceleration, wings level: C_L peaked at {f['cl_max']:.3f} (generated C_Lmax "
                f"{self.ac.aero.cl_max:.3f} from the section c_l,max {self.spec.wing.airfoil.cl_max:.2f}) at load "
                f"factor {f['load_factor_at_cl_max']:.3f}. Compared: {how}. At 1 g the published speed needs "
                f"C_Lmax {cl_pub:.3f} ({_pct(cl_pub / f['cl_max'] - 1)} on the C_L reached): a miss points at the "
                f"section c_l,max estimate and the 2-D to 3-D C_Lmax model (no washout, no flap gap or fuselage "
                f"effects)")
        return sim, book_vs, status, note + "."

    def _glide_best(self, cond: FlightCondition) -> tuple[_GlidePoint | None, list[_GlidePoint]]:
        points = self.glides(cond)
        ok = [p for p in points if math.isfinite(p.ratio)]
        return (max(ok, key=lambda p: p.ratio) if ok else None), points

    def _glide_note(self, fig: PublishedFigure, cond: FlightCondition, best: _GlidePoint,
                    points: list[_GlidePoint]) -> str:
        f = best.flight.figures
        prop_drag = -f["thrust_n"]
        sweep = ", ".join(f"{p.eas_mps / u.KNOT:.0f} kt {p.ratio:.2f}" for p in points if math.isfinite(p.ratio))
        parts = [f"power-off glides (engine stopped, propeller windmilling) from "
                 f"{GLIDE_ALTITUDE_ALLOWANCE_M + cond.pressure_altitude_m:.0f} m, averaged over the last half, "
                 f"EAS and glide ratio: {sweep}; at the best the windmilling propeller adds {prop_drag:.0f} N to "
                 f"{f['drag_n']:.0f} N of airframe drag "
                 f"({100 * prop_drag / (f['drag_n'] + prop_drag):.0f} % of the total)"]
        pub_speed = [p for p in points if cond.airspeed_eas_mps is not None
                     and abs(p.eas_mps - cond.airspeed_eas_mps) < 0.01 * cond.airspeed_eas_mps]
        if pub_speed:
            parts.append(f"at the published {cond.airspeed_eas_mps / u.KNOT:.0f} KEAS the ratio is "
                         f"{pub_speed[0].ratio:.2f}")
        fit = _flown_polar([p.flight for p in points if math.isfinite(p.ratio)], self.spec.wing.area_m2,
                           self.spec.wing.aspect_ratio)
        if fit is not None:
            cd0_fl, e_fl = fit
            parts.append(f"the glides flown fit a parabolic polar C_D0 {cd0_fl:.4f}, e {e_fl:.2f} with the "
                         f"windmilling propeller in it (spec: C_D0 {self.spec.drag.cd0:.4f}, e "
                         f"{self.spec.wing.oswald_efficiency:.2f} without it)")
        pub_v = [x for x in self.data.figures if x.quantity == "best_glide_speed" and x.airspeed_type in ("eas", "cas")]
        pub_r = [x for x in self.data.figures if x.quantity == "glide_ratio"]
        if pub_v and pub_r:
            # The parabolic polar through the published (L/D)max and its speed: at (L/D)max the
            # induced drag equals the parasite drag, C_D* = 2 C_D0 = C_L* / (L/D)max, k = C_D0 / C_L*^2.
            cl_star = 2 * self.weight_n / (RHO0 * self.spec.wing.area_m2 * pub_v[0].value**2)
            cd0_pub = cl_star / pub_r[0].value / 2
            e_pub = 1 / (math.pi * self.spec.wing.aspect_ratio * cd0_pub / cl_star**2)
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

    def best_glide_speed(self, fig: PublishedFigure, cond: FlightCondition):
        best, points = self._glide_best(cond)
        if best is None:
            return math.nan, None, "run_failed", "no glide completed"
        sim = best.eas_mps if fig.airspeed_type in ("eas", "cas") else cond.tas_from_eas(best.eas_mps)
        w = self.spec.wing
        v_ld = float(book.speed_for_max_lift_to_drag(self.weight_n, RHO0, w.area_m2, w.aspect_ratio,
                                                     w.oswald_efficiency, self.spec.drag.cd0))
        book_v = v_ld if fig.airspeed_type in ("eas", "cas") else cond.tas_from_eas(v_ld)
        note = f"best glide ratio {best.ratio:.2f}; " + self._glide_note(fig, cond, best, points)
        return sim, book_v, "ok", note + "."

    def glide_ratio(self, fig: PublishedFigure, cond: FlightCondition):
        best, points = self._glide_best(cond)
        if best is None:
            return math.nan, None, "run_failed", "no glide completed"
        w = self.spec.wing
        book_ld = float(book.max_lift_to_drag(w.aspect_ratio, w.oswald_efficiency, self.spec.drag.cd0))
        note = (f"best simulated glide ratio, at {best.eas_mps / u.KNOT:.1f} KEAS; the book's (L/D)max has no "
                f"propeller drag; " + self._glide_note(fig, cond, best, points))
        return best.ratio, book_ld, "ok", note + "."

    def _burned_text(self, cond: FlightCondition) -> str:
        fuel = self.spec.mass.fuel_kg
        if cond.fuel_burned_kg is None:
            return f"the {fuel:.2f} kg of usable fuel were gone"
        return f"{cond.fuel_burned_kg:.2f} kg of the {fuel:.2f} kg on board had burned, as the flight's had"

    def _cruise_leg_checked(self, cond: FlightCondition) -> tuple[FlightResult | None, str]:
        r = self.cruise_leg(cond)
        if not r.ok or "endurance_s" not in r.figures:
            return None, f"the cruise did not complete: {r.message}"
        f = r.figures
        capped = f.get("cl_cmd", 0.0) >= 0.9 * self.ac.aero.cl_max - 1e-6
        which = "0.9 C_Lmax, the (L/D)max C_L being beyond it" if capped else "the (L/D)max C_L"
        how = (f"cruise at {f['altitude_mean_m']:.0f} m, constant C_L {f['cl_mean']:.3f} ({which}), "
               f"{f['tas_start_mps']:.1f} to {f['tas_end_mps']:.1f} m/s TAS, until {self._burned_text(cond)}: "
               f"mean eta {f['propeller_efficiency']:.3f}, mean shaft power "
               f"{f['mean_shaft_power_w']:.0f} W, c {f['sfc_per_m'] / u.G0 / u.KILOGRAM_PER_KILOWATT_HOUR:.3f} kg/kWh")
        return r, how

    def _book_cruise(self, r: FlightResult, cond: FlightCondition) -> tuple[float, float]:
        """(endurance [s], range [m]) of the book at the C_L flown, spec constants (eqs. 4.12, 4.19)."""
        b = self.book_ac
        cl = r.figures.get("cl_cmd", r.figures["cl_mean"])
        cd = float(book.drag_coefficient(cl, b.cd0, b.aspect_ratio, b.oswald_efficiency))
        w_final = b.weight_takeoff_n - self._burn_kg(cond) * u.G0  # the fuel the flight burned
        e = float(book.endurance_propeller(b.propeller_efficiency, b.sfc_per_m, cl, cd, cond.density_kgm3,
                                           b.wing_area_m2, b.weight_takeoff_n, w_final))
        rng = float(book.breguet_range_propeller(b.propeller_efficiency, b.sfc_per_m, cl / cd, b.weight_takeoff_n,
                                                 w_final))
        return e, rng

    def endurance(self, fig: PublishedFigure, cond: FlightCondition):
        r, how = self._cruise_leg_checked(cond)
        if r is None:
            return math.nan, None, "run_failed", how
        f = r.figures
        book_e, _ = self._book_cruise(r, cond)
        flow_flown = f["fuel_used_kg"] / f["endurance_s"]
        flow_needed = self._burn_kg(cond) / fig.value
        c = self.spec.propulsion.sfc_kg_per_kwh * u.KILOGRAM_PER_KILOWATT_HOUR
        power_needed = flow_needed / c
        parts = [how, f"to burn that fuel in the published time the mean fuel flow would be "
                      f"{flow_needed * u.HOUR * 1000:.0f} g/h, {flow_needed / flow_flown:.2f} x the flown "
                      f"{flow_flown * u.HOUR * 1000:.0f} g/h: at the spec's c a mean shaft power of "
                      f"{power_needed:.0f} W, or at the flown power a c of "
                      f"{flow_needed / f['mean_shaft_power_w'] / u.KILOGRAM_PER_KILOWATT_HOUR:.2f} kg/kWh"]
        v_needed = self._speed_for_shaft_power(cond, power_needed)
        if v_needed is not None:
            parts.append(f"the generated aircraft draws {power_needed:.0f} W in level flight at about "
                         f"{v_needed:.1f} m/s TAS (take-off weight), {v_needed / f['tas_mean_mps']:.2f} x the "
                         f"mean airspeed flown")
        gs = [x for x in self.data.figures if x.quantity == "mean_ground_speed"]
        if gs:
            parts.append(f"the flight's published mean ground speed was {gs[0].value:.1f} m/s against "
                         f"{f['tas_mean_mps']:.1f} m/s mean airspeed here")
        parts.append("likely causes, in order: the speed schedule (unpublished; the book's schedule flown here is "
                     "the slowest, most economical one) and the spec's estimated c (no Aerosonde brake SFC was "
                     "found)" + ("" if cond.fuel_burned_kg is not None else
                                 ", and whether the published fuel was the load or the burn")
                     + "; block time also includes the climb and descent")
        return f["endurance_s"], book_e, "ok", "; ".join(parts) + "."

    def _speed_for_shaft_power(self, cond: FlightCondition, power_w: float) -> float | None:
        sess, h = self._session(cond)
        top = self.full_throttle_level(cond)
        lo = 1.1 * self._stall_tas(cond)
        if not top.success or top.shaft_power_w < power_w:
            return None
        t_lo = trimmed_session(self.ac, h, lo, session=sess)[1]
        if not t_lo.success or t_lo.shaft_power_w > power_w:
            return None
        return float(brentq(lambda v: trimmed_session(self.ac, h, v, session=sess)[1].shaft_power_w - power_w, lo,
                            top.tas_mps, xtol=1e-2))

    def range(self, fig: PublishedFigure, cond: FlightCondition):
        r, how = self._cruise_leg_checked(cond)
        if r is None:
            return math.nan, None, "run_failed", how
        _, book_r = self._book_cruise(r, cond)
        note = (f"still-air range of the same cruise ({how}); the published figure is a ground distance with "
                f"unknown winds, so it is shown, not checked")
        return r.figures["range_m"], book_r, "ok", note + "."

    def mean_ground_speed(self, fig: PublishedFigure, cond: FlightCondition):
        r, how = self._cruise_leg_checked(cond)
        if r is None:
            return math.nan, None, "run_failed", how
        book_e, book_r = self._book_cruise(r, cond)
        sim = r.figures["tas_mean_mps"]
        note = (f"mean airspeed of the same cruise in still air; the published mean ground speed implies a mean "
                f"tailwind component of {fig.value - sim:+.1f} m/s if the aircraft flew this schedule, shown, not "
                f"checked")
        return sim, book_r / book_e, "ok", note + "."

    def cruise_altitude(self, fig: PublishedFigure, cond: FlightCondition):
        r, _ = self._cruise_leg_checked(cond)
        if r is None:
            return math.nan, None, "run_failed", "the cruise did not complete"
        note = (f"a condition of the flight, flown as given (largest deviation "
                f"{r.figures['altitude_max_dev_m']:.1f} m)")
        return r.figures["altitude_mean_m"], fig.value, "ok", note + "."


def _flown_polar(glides: Sequence[FlightResult], wing_area_m2: float, aspect_ratio: float
                 ) -> tuple[float, float] | None:
    """(C_D0, e) of a parabola C_D = C_D0 + C_L^2 / (pi A e) fitted to glides, with the propeller's
    windmilling drag (negative thrust) counted as drag; None with fewer than three glides."""
    cl, cd = [], []
    for g in glides:
        f = g.figures
        q = 0.5 * f["density_kgm3"] * f["tas_mps"] ** 2
        cl.append(f["lift_n"] / (q * wing_area_m2))
        cd.append((f["drag_n"] - f["thrust_n"]) / (q * wing_area_m2))
    if len(cl) < 3:
        return None
    k, cd0 = np.polyfit(np.square(cl), cd, 1)
    return float(cd0), (float(1 / (math.pi * aspect_ratio * k)) if k > 0 else math.nan)


_HANDLERS: Mapping[str, Callable] = MappingProxyType({
    name: getattr(_Validator, name) for name in (
        "rate_of_climb", "best_rate_of_climb_speed", "service_ceiling", "max_level_speed", "cruise_true_airspeed",
        "cruise_fuel_flow", "stall_speed", "best_glide_speed", "glide_ratio", "endurance", "range",
        "mean_ground_speed", "cruise_altitude")
})


# ============================================================================ entry points


def validate(spec: AircraftSpec | str | Path, data: ValidationData | str | Path | None = None,
             out_dir: str | Path | None = None, progress: Progress | None = None) -> ValidationResult:
    """Fly ``spec`` through every figure of its validation data file.

    Parameters
    ----------
    spec
        The aircraft spec (or its path).
    data
        The data file (or its loaded contents); None: found by its ``aircraft:`` key
        (:func:`find_data_file`).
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
        v = _Validator(ac, data, progress)
        results = tuple(v.figure(f) for f in data.figures)
    return ValidationResult(aircraft=spec.name, spec_path=spec.source_path, data_path=data.path, title=data.title,
                            figures=results, elapsed_s=time.perf_counter() - t0)


def _shown(x: float | None, factor: float) -> str:
    if x is None or not math.isfinite(x):
        return "n/a"
    y = x / factor
    return f"{y:,.0f}" if abs(y) >= 1000 else f"{y:.4g}"


def format_results(results: Sequence[ValidationResult]) -> str:
    """Terminal text: per aircraft a table (values in the units the document prints) and the notes."""
    lines: list[str] = []
    for r in results:
        verdict = "all within target" if r.passed else f"{len(r.missed)} of {len(r.checked)} checked figures MISSED"
        lines += [f"{r.aircraft}: {r.title}", f"  data {r.data_path}; JSBSim {r.jsbsim_version}; "
                  f"{r.elapsed_s:.1f} s; {verdict}", ""]
        head = (f"  {'#':>2} {'figure':<26} {'unit':<9} {'published':>10} {'simulated':>10} {'book':>10} "
                f"{'error':>8} {'book err':>9} {'target':>7}  verdict")
        lines += [head, "  " + "-" * (len(head) - 2)]
        for i, f in enumerate(r.figures, 1):
            verdict = "--" if f.passed is None else ("pass" if f.passed else "FAIL")
            target = "--" if f.tolerance is None else f"{100 * f.tolerance:.0f} %"
            lines.append(f"  {i:>2} {f.key:<26} {f.display_unit:<9} {_shown(f.published, f.display_factor):>10} "
                         f"{_shown(f.simulated, f.display_factor):>10} {_shown(f.book, f.display_factor):>10} "
                         f"{_pct(f.error):>8} {_pct(f.book_error):>9} {target:>7}  {verdict}")
        lines.append("")
        for i, f in enumerate(r.figures, 1):
            lines.append(f"  [{i}] {f.key} ({f.verification}; {f.source}): {f.published_text}. Flown: {f.condition}. "
                         f"{f.note}")
        lines.append("")
    return "\n".join(lines)


__all__ = [
    "TARGETS",
    "FigureResult",
    "FlightCondition",
    "PublishedFigure",
    "ValidationData",
    "ValidationResult",
    "bundled_validations",
    "default_data_dirs",
    "find_data_file",
    "flight_condition",
    "format_results",
    "indicated_to_equivalent_mps",
    "load_validation_data",
    "nonstandard_atmosphere",
    "validate",
]
