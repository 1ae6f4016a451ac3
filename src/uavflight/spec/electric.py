"""The electric kind's spec section: ``propulsion: {type: electric, ..., motor_efficiency,
battery: {energy_wh, usable_fraction, voltage_v}}``, and no ``mass.fuel_kg`` (the battery's mass
is in ``mass.empty_kg``). What these numbers mean to the motor, the battery system, the flight and
the book is :mod:`uavflight.propulsion.electric`'s."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from ..fields import Checker
from .propeller import (
    PROPELLER_DRIVEN_OPTIONAL,
    PROPELLER_DRIVEN_REQUIRED,
    PropellerDrivenSection,
    check_propeller_driven,
)


@dataclass(frozen=True)
class Battery:
    """The spec's ``propulsion.battery``."""

    energy_wh: float  # nominal stored energy [Wh]
    usable_fraction: float  # fraction of energy_wh that may be drawn [-]
    voltage_v: float  # nominal pack voltage [V]

    @property
    def usable_energy_j(self) -> float:
        """Energy that may be drawn [J]."""
        return self.energy_wh * self.usable_fraction * 3600.0


@dataclass(frozen=True, kw_only=True)
class ElectricSection(PropellerDrivenSection):
    """The spec's ``propulsion:`` section of an electric aircraft."""

    motor_efficiency: float  # battery-to-shaft (motor and controller) efficiency [-]
    battery: Battery
    type: ClassVar[str] = "electric"
    #: Read by the validation's climb note (uavflight.validate.climb), which speaks of a piston engine's
    #: rated rpm; every other stage asks the kind (uavflight.propulsion.kind_of).
    is_electric: ClassVar[bool] = True


def _check_battery(c: Checker, raw: Any, path: str) -> Battery | None:
    m = c.mapping(raw, path)
    if m is None:
        return None
    c.keys(m, path, {"energy_wh", "usable_fraction", "voltage_v"}, set())
    e = c.number(m, path, "energy_wh", lambda x: x > 0, "> 0")
    f = c.number(m, path, "usable_fraction", lambda x: 0 < x <= 1, "in (0, 1]")
    v = c.number(m, path, "voltage_v", lambda x: x > 0, "> 0")
    if None in (e, f, v):
        return None
    return Battery(energy_wh=e, usable_fraction=f, voltage_v=v)


class ElectricRules:
    """How the spec reads an electric section: its keys, its values, and why it has no fuel."""

    kind = "electric"
    required_keys = (*PROPELLER_DRIVEN_REQUIRED, "motor_efficiency", "battery")
    optional_keys = PROPELLER_DRIVEN_OPTIONAL
    fuel_refused = "an electric aircraft carries a battery (its mass belongs in mass.empty_kg)"

    def check(self, c: Checker, m: Mapping[str, Any], path: str) -> ElectricSection | None:
        """The section's values (its keys already checked), every problem in ``c``."""
        common = check_propeller_driven(c, m, path)
        motor = c.number(m, path, "motor_efficiency", lambda x: 0.3 <= x <= 1.0, "between 0.3 and 1")
        battery = _check_battery(c, m["battery"], f"{path}.battery") if "battery" in m else None
        if motor is None or battery is None or common is None:
            return None
        return ElectricSection(**common.common_fields(), motor_efficiency=motor, battery=battery)


RULES = ElectricRules()
