"""The turbojet and turbofan kinds' spec sections: ``propulsion: {type: turbojet, static_thrust_n,
tsfc_kg_per_n_h, engines?, idle_thrust_fraction?, thrust_lapse_exponent?}`` and
``mass.fuel_kg`` (the usable fuel). No propeller: a jet's thrust is its own. What these numbers
mean to the engine, the flight and the book is :mod:`uavflight.propulsion.turbine`'s.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

from ..fields import Checker

#: Thrust lapse T/T_SL = sigma^n with n = 1 unless the spec says otherwise: Anderson,
#: *Aircraft Performance and Design* (McGraw-Hill, 1999), ch. 3, takes a turbojet's thrust
#: available proportional to the air density at constant Mach number in the subsonic range.
DEFAULT_THRUST_LAPSE_EXPONENT = 1.0
#: Idle thrust / full thrust at the same condition when the spec gives none: a gas turbine at
#: ground idle gives a few percent of its rated thrust [-].
DEFAULT_IDLE_THRUST_FRACTION = 0.05


@dataclass(frozen=True, kw_only=True)
class TurbojetSection:
    """The spec's ``propulsion:`` section of a turbojet aircraft."""

    static_thrust_n: float  # sea-level static thrust of one engine at full throttle [N]
    tsfc_kg_per_n_h: float  # thrust specific fuel consumption, the book's c_t / g0 (eq. 4.8) [kg/(N h)]
    engines: int = 1  # number of identical engines [-]
    idle_thrust_fraction: float = DEFAULT_IDLE_THRUST_FRACTION  # idle / full thrust [-]
    thrust_lapse_exponent: float = DEFAULT_THRUST_LAPSE_EXPONENT  # n in T/T_SL = sigma^n [-]
    type: ClassVar[str] = "turbojet"

    @property
    def total_static_thrust_n(self) -> float:
        """Sea-level static thrust of all the engines together [N]."""
        return self.engines * self.static_thrust_n


class TurbojetRules:
    """How the spec reads a turbojet section: its keys, its values, and that it carries fuel."""

    kind = "turbojet"
    required_keys = ("static_thrust_n", "tsfc_kg_per_n_h")
    optional_keys = ("engines", "idle_thrust_fraction", "thrust_lapse_exponent")
    fuel_refused = None  # it burns fuel: mass.fuel_kg is required

    def check(self, c: Checker, m: Mapping[str, Any], path: str) -> TurbojetSection | None:
        """The section's values (its keys already checked), every problem in ``c``."""
        thrust = c.number(m, path, "static_thrust_n", lambda x: 10 <= x <= 5e5, "between 10 N and 500 kN")
        tsfc = c.number(m, path, "tsfc_kg_per_n_h", lambda x: 0.02 <= x <= 0.3,
                        "between 0.02 and 0.3 kg/(N h) (turbofans burn 0.03-0.08, turbojets 0.08-0.2)")
        engines = c.number(m, path, "engines", lambda x: x == int(x) and 1 <= x <= 8, "a whole number 1-8",
                           default=1, required=False)
        idle = c.number(m, path, "idle_thrust_fraction", lambda x: 0 <= x <= 0.3, "between 0 and 0.3",
                        default=DEFAULT_IDLE_THRUST_FRACTION, required=False)
        lapse = c.number(m, path, "thrust_lapse_exponent", lambda x: 0.5 <= x <= 1.5, "between 0.5 and 1.5",
                         default=DEFAULT_THRUST_LAPSE_EXPONENT, required=False)
        if None in (thrust, tsfc, engines, idle, lapse):
            return None
        return TurbojetSection(static_thrust_n=thrust, tsfc_kg_per_n_h=tsfc, engines=int(engines),
                               idle_thrust_fraction=idle, thrust_lapse_exponent=lapse)


RULES = TurbojetRules()


# =============================================================================================
# The turbofan: the same engine and fuel system with a high-bypass lapse and TSFC
# =============================================================================================

@dataclass(frozen=True, kw_only=True)
class TurbofanSection:
    """The spec's ``propulsion:`` section of a high-bypass turbofan aircraft."""

    static_thrust_n: float  # sea-level static thrust of one engine at full throttle [N]
    tsfc_kg_per_n_h: float  # TSFC at sea-level static, the c_t the lapse model scales [kg/(N h)]
    bypass_ratio: float  # bypass / core mass flow [-]; the model is for high-bypass engines
    engines: int = 1  # number of identical engines [-]
    idle_thrust_fraction: float = DEFAULT_IDLE_THRUST_FRACTION  # idle / full thrust [-]
    type: ClassVar[str] = "turbofan"

    @property
    def total_static_thrust_n(self) -> float:
        """Sea-level static thrust of all the engines together [N]."""
        return self.engines * self.static_thrust_n


class TurbofanRules:
    """How the spec reads a turbofan section."""

    kind = "turbofan"
    required_keys = ("static_thrust_n", "tsfc_kg_per_n_h", "bypass_ratio")
    optional_keys = ("engines", "idle_thrust_fraction")
    fuel_refused = None

    def check(self, c: Checker, m: Mapping[str, Any], path: str) -> TurbofanSection | None:
        """The section's values (its keys already checked), every problem in ``c``."""
        thrust = c.number(m, path, "static_thrust_n", lambda x: 10 <= x <= 5e5, "between 10 N and 500 kN")
        tsfc = c.number(m, path, "tsfc_kg_per_n_h", lambda x: 0.02 <= x <= 0.1,
                        "between 0.02 and 0.1 kg/(N h) at sea-level static (high-bypass turbofans burn 0.03-0.06)")
        bpr = c.number(m, path, "bypass_ratio", lambda x: 2.0 <= x <= 15.0,
                       "between 2 and 15 (the high-bypass lapse and TSFC model; a lower bypass is a turbojet here)")
        engines = c.number(m, path, "engines", lambda x: x == int(x) and 1 <= x <= 8, "a whole number 1-8",
                           default=1, required=False)
        idle = c.number(m, path, "idle_thrust_fraction", lambda x: 0 <= x <= 0.3, "between 0 and 0.3",
                        default=DEFAULT_IDLE_THRUST_FRACTION, required=False)
        if None in (thrust, tsfc, bpr, engines, idle):
            return None
        return TurbofanSection(static_thrust_n=thrust, tsfc_kg_per_n_h=tsfc, bypass_ratio=bpr, engines=int(engines),
                               idle_thrust_fraction=idle)


TURBOFAN_RULES = TurbofanRules()
