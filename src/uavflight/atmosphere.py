"""The International Standard Atmosphere, for the book side of every comparison.

JSBSim has its own atmosphere (the 1976 U.S. Standard Atmosphere, identical to the ISA below
20 km); the two are checked against each other in the tests. Altitudes here are *geometric*
(what JSBSim's ``position/h-sl-meters`` reports); the ISA layers are defined in geopotential
altitude, so the conversion is made first, as JSBSim makes it.

References
----------
ISO 2533:1975, Standard Atmosphere. U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), eq. 18
(geopotential altitude), table 4 (layers).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from .units import G0

R_AIR = 287.05287  # specific gas constant of dry air [J/(kg K)] (ISO 2533)
GAMMA_AIR = 1.4  # ratio of specific heats [-]
T0 = 288.15  # sea-level temperature [K]
P0 = 101325.0  # sea-level pressure [Pa]
RHO0 = P0 / (R_AIR * T0)  # sea-level density [kg/m^3], 1.225
#: The sea-level density [kg/m^3] and speed of sound [m/s] as the ISA's tables print them (ISO 2533,
#: table of sea-level values). Computed from P0, T0 and R_AIR they are 1.2250000181 and
#: 340.29398803; the propeller's design point and the autopilot's design speed are made with the
#: printed values, so that their digits in the generated files do not move with the last bits.
RHO0_TABLE = 1.225
A0_TABLE = 340.294
EARTH_RADIUS_GEOPOTENTIAL = 6356766.0  # radius used for geopotential altitude [m] (USSA 1976)
LAPSE_TROPOSPHERE = -0.0065  # [K/m]
TROPOPAUSE_M = 11000.0  # geopotential [m]
STRATOSPHERE_TOP_M = 20000.0  # geopotential top of the isothermal layer [m]
SUTHERLAND_BETA = 1.458e-6  # [kg/(m s K^0.5)]
SUTHERLAND_S = 110.4  # [K]


@dataclass(frozen=True)
class AtmosphereState:
    """ISA state at one or more altitudes (arrays broadcast like the input)."""

    altitude_m: np.ndarray  # geometric altitude [m]
    temperature_k: np.ndarray  # [K]
    pressure_pa: np.ndarray  # [Pa]
    density_kgm3: np.ndarray  # [kg/m^3]
    speed_of_sound_mps: np.ndarray  # [m/s]
    dynamic_viscosity_pas: np.ndarray  # [Pa s]

    @property
    def density_ratio(self) -> np.ndarray:
        """sigma = rho / rho0 [-]."""
        return self.density_kgm3 / RHO0


def geopotential_altitude(h_geometric_m: ArrayLike) -> np.ndarray:
    """Geopotential altitude [m] from geometric altitude [m] (USSA 1976 eq. 18)."""
    h = np.asarray(h_geometric_m, dtype=float)
    return EARTH_RADIUS_GEOPOTENTIAL * h / (EARTH_RADIUS_GEOPOTENTIAL + h)


def isa(altitude_m: ArrayLike) -> AtmosphereState:
    """ISA temperature, pressure, density, speed of sound and viscosity.

    Parameters
    ----------
    altitude_m
        Geometric altitude above mean sea level [m], from -1 km to 20 km.

    Raises
    ------
    ValueError
        Outside -1 km to 20 km, where this two-layer model does not apply.
    """
    h_geo = np.asarray(altitude_m, dtype=float)
    if np.any(h_geo < -1000.0) or np.any(h_geo > STRATOSPHERE_TOP_M + 100.0):
        raise ValueError(f"ISA altitude must be between -1000 and 20000 m, got {altitude_m}")
    h = geopotential_altitude(h_geo)
    exponent = -G0 / (LAPSE_TROPOSPHERE * R_AIR)
    t11 = T0 + LAPSE_TROPOSPHERE * TROPOPAUSE_M
    p11 = P0 * (t11 / T0) ** exponent
    in_troposphere = h <= TROPOPAUSE_M
    t = np.where(in_troposphere, T0 + LAPSE_TROPOSPHERE * np.minimum(h, TROPOPAUSE_M), t11)
    p = np.where(
        in_troposphere,
        P0 * (t / T0) ** exponent,
        p11 * np.exp(-G0 * (h - TROPOPAUSE_M) / (R_AIR * t11)),
    )
    rho = p / (R_AIR * t)
    a = np.sqrt(GAMMA_AIR * R_AIR * t)
    mu = SUTHERLAND_BETA * t**1.5 / (t + SUTHERLAND_S)
    return AtmosphereState(h_geo, t, p, rho, a, mu)


def density(altitude_m: ArrayLike) -> np.ndarray | float:
    """ISA density [kg/m^3] at geometric altitude [m]; a float for a float input."""
    rho = isa(altitude_m).density_kgm3
    return float(rho) if np.ndim(rho) == 0 else rho


def equivalent_airspeed(tas_mps: ArrayLike, rho_kgm3: ArrayLike) -> np.ndarray | float:
    """EAS = TAS sqrt(rho / rho_0) [m/s]; a float for float inputs."""
    eas = np.asarray(tas_mps) * np.sqrt(np.asarray(rho_kgm3) / RHO0)
    return float(eas) if np.ndim(eas) == 0 else eas


def altitude_for_density(rho_kgm3: float) -> float:
    """Geometric altitude [m] where the ISA density is ``rho_kgm3`` (inverse of :func:`density`)."""
    from scipy.optimize import brentq

    lo, hi = -1000.0, STRATOSPHERE_TOP_M
    if not density(hi) <= rho_kgm3 <= density(lo):
        raise ValueError(f"density {rho_kgm3} kg/m^3 is outside the ISA range modelled (-1 to 20 km)")
    return float(brentq(lambda h: density(h) - rho_kgm3, lo, hi, xtol=1e-6))
