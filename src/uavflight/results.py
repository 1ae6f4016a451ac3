"""What a flight yields: frozen result types, apart from the flying.

Reports, plots and the comparison read these; this module imports neither jsbsim nor
matplotlib, so a result can be built, stored and read back anywhere (a report process, a
cluster worker) without a simulator.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .aero import AeroModel
from .predict import BookPrediction
from .spec import AircraftSpec

if TYPE_CHECKING:
    from .plan import Plan

#: Progress callback: (what, simulated seconds done, of how many).
Progress = Callable[[str, float, float], None]


@dataclass(frozen=True)
class TrimResult:
    """A trimmed steady flight condition (or why there is none)."""

    success: bool
    status: str  # "ok", or "beyond_stall", "thrust_short", "pitch_untrimmable", "not_converged"
    message: str
    altitude_m: float
    tas_mps: float
    gamma_rad: float
    alpha_rad: float = math.nan
    theta_rad: float = math.nan
    throttle: float = math.nan
    elevator_rad: float = math.nan
    weight_n: float = math.nan
    mass_kg: float = math.nan
    qbar_pa: float = math.nan
    density_kgm3: float = math.nan
    lift_n: float = math.nan
    drag_n: float = math.nan
    thrust_n: float = math.nan
    shaft_power_w: float = math.nan
    propeller_efficiency: float = math.nan
    advance_ratio: float = math.nan
    propeller_rpm: float = math.nan
    cl_aero: float = math.nan  # aerodynamic lift / (q S)
    cl_weight: float = math.nan  # W cos(gamma) / (q S): what the book takes as C_L
    cl_table: float = math.nan  # the generated lift curve at the trimmed alpha
    cd_aero: float = math.nan
    gravity_mps2: float = math.nan  # JSBSim's effective gravity at this point
    fuel_flow_kgps: float = math.nan  # the engine's fuel flow; NaN where the aircraft burns no fuel

    @property
    def rate_of_climb_mps(self) -> float:
        return self.tas_mps * math.sin(self.gamma_rad)


@dataclass(frozen=True)
class ClimbPoint:
    """Steady full-throttle climb at one altitude and airspeed: the largest trimmable path angle."""

    status: str
    message: str
    altitude_m: float
    tas_mps: float
    rate_of_climb_mps: float
    trim: TrimResult | None


@dataclass(frozen=True)
class ClimbCurve:
    """Rate of climb against airspeed at one altitude, its maximum and the best-climb speed."""

    status: str
    message: str
    altitude_m: float
    points: tuple[ClimbPoint, ...]
    max_rate_of_climb_mps: float
    best_climb_tas_mps: float
    best_point: ClimbPoint | None


@dataclass(frozen=True)
class Ceilings:
    """Service and absolute ceilings from the simulated maximum climb rate against altitude."""

    status: str
    message: str
    altitudes_m: tuple[float, ...]
    max_rates_of_climb_mps: tuple[float, ...]
    service_ceiling_m: float | None
    absolute_ceiling_m: float | None
    #: ceilings ("service", "absolute") that lie above the 20 km the atmosphere is modelled to
    above_model_top: tuple[str, ...] = ()


@dataclass(frozen=True)
class LevelSpeed:
    status: str
    message: str
    altitude_m: float
    max_level_speed_mps: float
    trim: TrimResult | None


@dataclass(frozen=True)
class TimeHistory:
    """Samples of a run: SI arrays keyed by channel name (``time_s``, ``altitude_m``, ...)."""

    channels: dict[str, np.ndarray] = field(compare=False)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.channels[name]

    def __contains__(self, name: str) -> bool:
        return name in self.channels

    def __len__(self) -> int:
        return len(self.channels.get("time_s", ()))


@dataclass(frozen=True)
class FlightResult:
    """A flown segment (climb, cruise, loiter, glide, stall): outcome, figures and history."""

    maneuver: str
    status: str  # "ok", "trim_failed", "departed", "ground", "diverged", "time_limit"
    message: str
    history: TimeHistory
    figures: dict[str, float] = field(compare=False)
    trim: TrimResult | None = None
    #: the plan that was flown (None for a result not flown from one), so it can be exported
    plan: Plan | None = field(default=None, compare=False, repr=False)

    @property
    def ok(self) -> bool:
        return self.status == "ok"


@dataclass(frozen=True)
class GlideSearch:
    """Power-off glides across airspeeds and the best glide ratio among them."""

    status: str
    message: str
    altitude_m: float
    glides: tuple[FlightResult, ...]
    best_glide_ratio: float
    best_glide_tas_mps: float


@dataclass(frozen=True)
class Comparison:
    """One simulated figure beside the book."""

    quantity: str
    condition: str
    unit: str
    simulated: float
    book_spec: float | None
    book_as_flown: float | None
    tolerance: float
    passed: bool | None  # None: shown for information, not checked (the note says why)
    note: str
    spec_tolerance: float | None = None  # checked against book_spec too when set
    #: when set, the as-flown check is |simulated - book_as_flown| <= tolerance x reference (the
    #: error column stays relative to the book); None: |simulated / book_as_flown - 1| <= tolerance
    tolerance_reference: float | None = None

    @property
    def error_spec(self) -> float | None:
        return _rel(self.simulated, self.book_spec)

    @property
    def error_as_flown(self) -> float | None:
        return _rel(self.simulated, self.book_as_flown)

    def to_json(self) -> dict:
        d = asdict(self)
        d["error_spec"] = self.error_spec
        d["error_as_flown"] = self.error_as_flown
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in d.items()}


def _rel(sim: float, ref: float | None) -> float | None:
    if ref is None or not math.isfinite(ref) or ref == 0 or not math.isfinite(sim):
        return None
    return sim / ref - 1.0


@dataclass(frozen=True)
class MissionResult:
    """Everything the main job flew and how it compares with the book."""

    spec: AircraftSpec
    aircraft_dir: Path
    prediction: BookPrediction
    trims: tuple[TrimResult, ...]
    climb_curves: tuple[ClimbCurve, ...]
    ceilings: Ceilings
    level_speed: LevelSpeed
    flights: dict[str, FlightResult] = field(compare=False)
    comparisons: tuple[Comparison, ...] = ()
    aero: AeroModel | None = None
    jsbsim_version: str = ""  # the JSBSim that flew it

    @property
    def passed(self) -> bool:
        """True when no checked comparison failed (informational rows have ``passed`` None)."""
        return all(c.passed is not False for c in self.comparisons)

    def to_json(self) -> dict:
        return {
            "aircraft": self.spec.name,
            "description": self.spec.description,
            "jsbsim_version": self.jsbsim_version,
            "aircraft_xml": str(self.aircraft_dir / self.spec.name / f"{self.spec.name}.xml"),
            "passed": self.passed,
            "comparisons": [c.to_json() for c in self.comparisons],
            "book": self.prediction.to_json(),
            "trims": [_trim_json(t) for t in self.trims],
            "flights": {k: {"status": f.status, "message": f.message, "figures": f.figures}
                        for k, f in self.flights.items()},
        }


def _trim_json(t: TrimResult) -> dict:
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in asdict(t).items()}
