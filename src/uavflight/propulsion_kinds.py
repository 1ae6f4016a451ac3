"""How each propulsion kind is flown: started, stopped, its energy counted and its end tested.

Interim home of the flying side of the propulsion kinds, until the kinds' own modules carry it
(uavflight.propulsion). Every value is a (property, value) pair in JSBSim's units, applied in
order; every end condition a (property, op, value) triple.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from . import properties as p
from . import units as u
from .jsbsim_xml.propulsion import ignition
from .properties import Channel
from .spec import AircraftSpec

Values = tuple[tuple[str, float], ...]
Condition = tuple[str, str, float]

BATTERY_ENERGY_USED_J = "systems/battery/energy-used-j"
BATTERY_HOLD = "systems/battery/hold"
BATTERY_RESET = "systems/battery/reset"
FUEL_FLOW_KGPS = "systems/fuel/flow-kgps"


class PropulsionKind(Protocol):
    kind: str
    energy_word: str  # "fuel" or "energy", as the messages name what runs out
    spinup_s: float  # run at the first initial condition before the trim: a motor that starts at rest [s]
    reset_counters_prop: str | None  # set 1 for a step after a trim, to zero the energy counter
    counter_prop: str | None  # the energy counter a mid-flight trim resets and the flight restores
    fuel_flow_property: str | None
    channels: tuple[Channel, ...]

    def start(self, throttle: float) -> Values: ...

    def restart(self) -> Values: ...

    def stop(self) -> Values: ...

    def hold_counters(self, hold: bool) -> Values: ...

    def energy_out(self, spec: AircraftSpec) -> Condition: ...

    def reserve_reached(self, spec: AircraftSpec, fraction: float) -> Condition: ...

    def endurance_estimate_s(self, spec: AircraftSpec, shaft_power_w: float) -> float: ...


@dataclass(frozen=True)
class PistonKind:
    kind: str = "piston"
    energy_word: str = "fuel"
    spinup_s: float = 0.0
    reset_counters_prop: str | None = None
    counter_prop: str | None = None
    fuel_flow_property: str | None = FUEL_FLOW_KGPS
    channels: tuple[Channel, ...] = (Channel("fuel_flow_kgps", FUEL_FLOW_KGPS),)

    def start(self, throttle: float) -> Values:
        return ((p.THROTTLE_CMD, throttle), (p.MIXTURE_CMD, 1.0), *ignition(True), (p.SET_RUNNING, -1.0))

    def restart(self) -> Values:
        return (*ignition(True), (p.SET_RUNNING, -1.0))

    def stop(self) -> Values:
        return ignition(False)

    def hold_counters(self, hold: bool) -> Values:
        return ()

    def energy_out(self, spec: AircraftSpec) -> Condition:
        return (p.TOTAL_FUEL_LBS, "le", 0.0)

    def reserve_reached(self, spec: AircraftSpec, fraction: float) -> Condition:
        return (p.TOTAL_FUEL_LBS, "le", spec.mass.fuel_kg * fraction / u.POUND_MASS)

    def endurance_estimate_s(self, spec: AircraftSpec, shaft_power_w: float) -> float:
        return spec.mass.fuel_kg / (spec.propulsion.sfc_kg_per_kwh * u.KILOGRAM_PER_KILOWATT_HOUR * shaft_power_w)


@dataclass(frozen=True)
class ElectricKind:
    kind: str = "electric"
    energy_word: str = "energy"
    spinup_s: float = 2.0
    reset_counters_prop: str | None = BATTERY_RESET
    counter_prop: str | None = BATTERY_ENERGY_USED_J
    fuel_flow_property: str | None = None
    channels: tuple[Channel, ...] = (
        Channel("battery_energy_used_j", BATTERY_ENERGY_USED_J),
        Channel("battery_state_of_charge", "systems/battery/state-of-charge"),
        Channel("battery_power_w", "systems/battery/power-drawn-w"),
        Channel("battery_current_a", "systems/battery/current-a"),
        Channel("battery_voltage_v", "systems/battery/voltage-v"),
    )

    def start(self, throttle: float) -> Values:
        return ((p.THROTTLE_CMD, throttle),)

    def restart(self) -> Values:
        return ()

    def stop(self) -> Values:
        return ()

    def hold_counters(self, hold: bool) -> Values:
        return ((BATTERY_HOLD, 1.0 if hold else 0.0),)

    def energy_out(self, spec: AircraftSpec) -> Condition:
        return (BATTERY_ENERGY_USED_J, "ge", spec.propulsion.battery.usable_energy_j)

    def reserve_reached(self, spec: AircraftSpec, fraction: float) -> Condition:
        return (BATTERY_ENERGY_USED_J, "ge", spec.propulsion.battery.usable_energy_j * (1.0 - fraction))

    def endurance_estimate_s(self, spec: AircraftSpec, shaft_power_w: float) -> float:
        return spec.propulsion.battery.usable_energy_j * spec.propulsion.motor_efficiency / shaft_power_w


_KINDS: dict[str, PropulsionKind] = {"piston": PistonKind(), "electric": ElectricKind()}


def kind_of(spec: AircraftSpec) -> PropulsionKind:
    return _KINDS[spec.propulsion.type]
