"""JSBSim's vocabulary, in one place: the property names uavflight reads and sets, the
autopilot's modes, and the unit of each (feet, pounds, slugs, Rankine) turned into SI here.

Beside :mod:`uavflight.fdm` (which owns the JSBSim instance) this is the boundary: no module
after it names a JSBSim property. The generated files' own properties (the autopilot's
``ap/*``, the power system's ``systems/*``) are named by their XML writers
(:mod:`uavflight.jsbsim_xml`) and by the propulsion kind that owns them.

Property names are JSBSim 1.3's (``src/FGFDMExec.cpp``, ``src/models/FGAtmosphere.cpp``,
``src/models/FGPropulsion.cpp``, ``src/initialization/FGInitialCondition.cpp``).
"""

from __future__ import annotations

from typing import Protocol

from . import units as u

# ------------------------------------------------------------------ state
SIM_TIME_S = "simulation/sim-time-sec"
ALTITUDE_FT = "position/h-sl-ft"
TERRAIN_FT = "position/terrain-elevation-asl-ft"
DISTANCE_M = "position/distance-from-start-mag-mt"
TAS_FPS = "velocities/vt-fps"
ALPHA_RAD = "aero/alpha-rad"
THETA_RAD = "attitude/theta-rad"
PSI_RAD = "attitude/psi-rad"
GAMMA_RAD = "flight-path/gamma-rad"
QBAR_PSF = "aero/qbar-psf"
WEIGHT_LBS = "inertia/weight-lbs"
MASS_SLUGS = "inertia/mass-slugs"
LIFT_LBS = "forces/fwz-aero-lbs"
DRAG_LBS = "forces/fwx-aero-lbs"
GRAVITY_FPS2 = "accelerations/gravity-ft_sec2"
THRUST_LBS = "propulsion/engine/thrust-lbs"
SHAFT_POWER_HP = "propulsion/engine/power-hp"
ADVANCE_RATIO = "propulsion/engine/advance-ratio"
PROPELLER_RPM = "propulsion/engine/propeller-rpm"
TOTAL_FUEL_LBS = "propulsion/total-fuel-lbs"

# ------------------------------------------------------------------ atmosphere
DENSITY_SLUGFT3 = "atmosphere/rho-slugs_ft3"
PRESSURE_ALTITUDE_FT = "atmosphere/pressure-altitude"
TEMPERATURE_R = "atmosphere/T-R"
TEMPERATURE_BIAS_R = "atmosphere/delta-T"
GRADED_TEMPERATURE_BIAS_R = "atmosphere/SL-graded-delta-T"

# ------------------------------------------------------------------ controls and engines
THROTTLE_CMD = "fcs/throttle-cmd-norm"
THROTTLE_POS = "fcs/throttle-pos-norm"
MIXTURE_CMD = "fcs/mixture-cmd-norm"
ELEVATOR_CMD = "fcs/elevator-cmd-norm"
ELEVATOR_POS_RAD = "fcs/elevator-pos-rad"
#: FGPropulsion's magnetos for every engine (0 off, 3 both); write-only in JSBSim 1.3
MAGNETO_CMD = "propulsion/magneto_cmd"
#: FGPropulsion::InitRunning: -1 starts every engine at once
SET_RUNNING = "propulsion/set-running"


class PropertyAccess(Protocol):
    """What the boundary needs of a session: read and set a property by name (JSBSim units)."""

    def __getitem__(self, prop: str) -> float: ...

    def __setitem__(self, prop: str, value: float) -> None: ...


def set_temperature_bias(sess: PropertyAccess, bias_k: float) -> None:
    """Offset JSBSim's standard atmosphere by ``bias_k`` [K] at every altitude (FGAtmosphere's
    ``delta-T``, in Rankine)."""
    sess[TEMPERATURE_BIAS_R] = bias_k / u.RANKINE


def pressure_altitude_m(sess: PropertyAccess) -> float:
    """JSBSim's pressure altitude at the aircraft [m]."""
    return sess[PRESSURE_ALTITUDE_FT] * u.FOOT


def temperature_k(sess: PropertyAccess) -> float:
    """The static air temperature at the aircraft [K]."""
    return sess[TEMPERATURE_R] * u.RANKINE


def density_kgm3(sess: PropertyAccess) -> float:
    """The air density at the aircraft [kg/m^3]."""
    return sess[DENSITY_SLUGFT3] * u.SLUG_PER_CUBIC_FOOT
