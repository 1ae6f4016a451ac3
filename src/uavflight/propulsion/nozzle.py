"""The nozzle, the jets' thruster: JSBSim's direct thruster (``<thruster file="direct">``, the
plain FGThruster that ``FGEngine::LoadThruster`` makes for the type ``direct``), all of the gas
turbine's thrust along the body x axis.

It has no propeller to clear or to overspeed; the power available is T V (eq. 4.4) with the
turbine's thrust lapse; the book's range C_L at constant altitude is that of maximum
C_L^(1/2)/C_D (eq. 4.20) and its endurance C_L that of (L/D)max.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np


@dataclass(frozen=True)
class Nozzle:
    """A jet's thruster (:class:`uavflight.propulsion.parts.Thruster`); its plant is a
    :class:`uavflight.propulsion.turbine.Turbine`."""

    #: the climb curve's speeds / V_stall: with T constant the best climb, d[(T - D) V]/dV = 0, is
    #: at about 3 V_stall at sea level (lower where the thrust falls with Mach: the turbofan's)
    climb_speed_factors: tuple[float, float]
    radius_m: ClassVar[float] = 0.0  # no propeller: the nozzle is inside the fuselage's outline [m]
    power_off_thruster: ClassVar[str] = "cut-off jet engine (FGTurbine gives no thrust and no ram drag)"
    flies_cruise_climb: ClassVar[bool] = True  # eq. 4.17, flown as a cruise-climb by the main job
    overspeed_rpm: ClassVar[float | None] = None  # a jet's level-speed search has no propeller to overspeed
    spin_rate_per_s: ClassVar[float | None] = None  # no rotor of its own to spin down (FGTurbine's spools lag)

    def range_cl(self, cd0: float, k_induced: float) -> float:
        """The jet's range C_L at constant altitude, C_Di = C_D0 / 3 (eq. 4.20) [-]."""
        return math.sqrt(cd0 / (3.0 * k_induced))

    def endurance_cl(self, cd0: float, k_induced: float) -> float:
        """The jet's endurance C_L, (L/D)max, C_Di = C_D0 [-]."""
        return math.sqrt(cd0 / k_induced)

    def max_thrust_n(self, plant: Any, altitude_m: float, tas_mps: float) -> float:
        """The turbine's full-throttle thrust at the condition [N]."""
        return plant.full_thrust_n(altitude_m, tas_mps)

    def power_available_as_flown_w(self, plant: Any, thrust_n: float, trim_tas_mps: float, altitude_m: float,
                                   tas_mps):
        """The thrust flown at full throttle, carried to other speeds by the turbine's lapse with
        speed: T V (eq. 4.4) [W]."""
        v = np.asarray(tas_mps, dtype=float)
        ratio = plant.speed_lapse_ratio(altitude_m, v, trim_tas_mps)
        return thrust_n * v if ratio is None else thrust_n * ratio * v

    def output_for_drag(self, drag_n: float, tas_mps: float) -> float:
        """The thrust that holds ``drag_n``: the drag itself [N]."""
        return drag_n
