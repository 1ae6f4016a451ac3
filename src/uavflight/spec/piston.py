"""The piston kind's spec section: ``propulsion: {type: piston, ..., sfc_kg_per_kwh}`` and
``mass.fuel_kg`` (the usable fuel). What these numbers mean to the engine, the flight and the
book is :mod:`uavflight.propulsion.piston`'s."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from ..fields import Checker, fmt
from .propeller import (
    PROPELLER_DRIVEN_OPTIONAL,
    PROPELLER_DRIVEN_REQUIRED,
    PropellerDrivenSection,
    check_propeller_driven,
)


@dataclass(frozen=True, kw_only=True)
class PistonSection(PropellerDrivenSection):
    """The spec's ``propulsion:`` section of a piston aircraft."""

    sfc_kg_per_kwh: float  # brake specific fuel consumption, the book's c (eq. 4.7) [kg/kWh]
    #: the full-throttle power lapse the book side takes (the simulated engine keeps its own):
    #: one of :data:`POWER_LAPSES`
    power_lapse: str = "gagg_ferrar"
    type: ClassVar[str] = "piston"


#: The book side's power lapse laws a piston spec may choose (``propulsion.power_lapse``):
#: Gagg and Ferrar's P/P_SL = 1.132 sigma - 0.132 (NACA TN 483, 1934), or P/P_SL = sigma, the
#: textbook worked examples' (Anderson's CP-1, *Introduction to Flight*, ch. 6).
POWER_LAPSES = ("gagg_ferrar", "density_ratio")


class PistonRules:
    """How the spec reads a piston section: its keys, its values, and that it carries fuel."""

    kind = "piston"
    required_keys = (*PROPELLER_DRIVEN_REQUIRED, "sfc_kg_per_kwh")
    optional_keys = (*PROPELLER_DRIVEN_OPTIONAL, "power_lapse")
    fuel_refused = None  # it burns fuel: mass.fuel_kg is required

    def check(self, c: Checker, m: Mapping[str, Any], path: str) -> PistonSection | None:
        """The section's values (its keys already checked), every problem in ``c``."""
        common = check_propeller_driven(c, m, path)
        sfc = c.number(m, path, "sfc_kg_per_kwh", lambda x: 0.15 <= x <= 1.5,
                       "between 0.15 and 1.5 kg/kWh (piston engines burn 0.22-0.45)")
        lapse = m.get("power_lapse", POWER_LAPSES[0])
        if not isinstance(lapse, str) or lapse not in POWER_LAPSES:
            c.add(f"{path}.power_lapse", f"must be {' or '.join(repr(x) for x in POWER_LAPSES)} (the book "
                  f"side's full-throttle power lapse), got {fmt(lapse)}")
            return None
        if sfc is None or common is None:
            return None
        return PistonSection(**common.common_fields(), sfc_kg_per_kwh=sfc, power_lapse=lapse)


RULES = PistonRules()
