"""The fuel tanks: the store of the burning kinds (piston, turbojet, turbofan).

The spec's usable fuel (``mass.fuel_kg``) in the generated aircraft's one tank (tank 0, the fuel
writers' only tank), drained by the generated fuel system while JSBSim steps and never while it
trims (JSBSim's trim steps with dt 0), the leg ending at the empty tank or the reserve.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..units import POUND_MASS
from .parts import (
    FUEL_FLOW_KGPS,
    TANK_CONTENTS_LBS,
    TOTAL_FUEL_LBS,
    EndCondition,
    History,
    LegDraw,
    RecordedChannel,
    Sets,
)


@dataclass(frozen=True)
class FuelFigures:
    """What a cruise leg drew from the tanks, with the consumption its plant realised."""

    #: fuel burnt [kg]
    fuel_used_kg: float
    #: as-flown c = fuel weight / int(P_shaft), eq. 4.7 integrated (a shaft engine's; None otherwise) [1/m]
    sfc_per_m: float | None = None
    #: as-flown c_t = fuel weight / int(T dt), eq. 4.8 integrated (a turbine's; None otherwise) [1/s]
    tsfc_per_s: float | None = None


@dataclass(frozen=True)
class FuelTanks:
    """The fuel tanks of a burning kind (:class:`uavflight.propulsion.parts.EnergyStore`)."""

    usable: float  # usable fuel [kg]
    energy_word: str = "fuel"
    stored_energy_word: str = "fuel"
    energy_out_message: str = "the fuel ran out"
    counter_prop: str | None = None  # the fuel is JSBSim's tank: a trim neither burns nor resets it
    more_counter_props: tuple[str, ...] = ()
    reset_counters_prop: str | None = None
    fuel_flow_property: str | None = FUEL_FLOW_KGPS

    @property
    def channels(self) -> tuple[RecordedChannel, ...]:
        """Recorded beside the standard channels (which hold the fuel left, ``fuel_kg``)."""
        return (RecordedChannel("fuel_flow_kgps", FUEL_FLOW_KGPS),)

    def hold_counters(self, hold: bool) -> Sets:
        """Nothing: JSBSim drains no tank while it trims (the step is 0), so no counter needs holding."""
        return ()

    def energy_out(self) -> EndCondition:
        """The tank is empty [lb]."""
        return (TOTAL_FUEL_LBS, "le", 0.0)

    def reserve_reached(self, fraction: float) -> EndCondition:
        """``fraction`` of the usable fuel is left [lb]."""
        return (TOTAL_FUEL_LBS, "le", self.usable * fraction / POUND_MASS)

    def leg_draw(self) -> LegDraw:
        """The fuel in the tank, drawn at the fuel system's flow."""
        return LegDraw(usable=self.usable, rate="fuel_flow_kgps",
                       sets=lambda left_kg: ((TANK_CONTENTS_LBS.format(0), left_kg / POUND_MASS),),
                       used=None, weight_changes=True)

    def energy_figures(self, history: History) -> dict[str, float]:
        """The fuel burnt over a flown segment [kg]."""
        return {"fuel_used_kg": float(history["fuel_kg"][0] - history["fuel_kg"][-1])}

    def climb_limit_figures(self, history: History) -> dict[str, float]:
        """Nothing: the fuel system has no limits to hold."""
        return {}

    def cruise_figures(self, history: History, time_s: np.ndarray, lift_to_drag: np.ndarray
                       ) -> tuple[FuelFigures, float]:
        """The fuel burnt [kg], and L/D weighted by d(ln W), under which the Breguet forms (eq. 4.12,
        the jet's endurance) with a constant L/D reproduce the integral [-]."""
        fuel_used = float(history["fuel_kg"][0] - history["fuel_kg"][-1])
        d_ln_w = -np.diff(np.log(history["weight_n"]))
        mid = 0.5 * (lift_to_drag[1:] + lift_to_drag[:-1])
        ld = float(np.sum(mid * d_ln_w) / np.sum(d_ln_w)) if np.sum(d_ln_w) > 0 else float(np.mean(lift_to_drag))
        return FuelFigures(fuel_used_kg=fuel_used), ld

