"""Airspeed conversion on the ISA (hand computations; the ISA itself is checked against JSBSim in
tests/integration/test_atmosphere_jsbsim.py)."""

import numpy as np
import pytest

from uavflight.atmosphere import A0_TABLE, RHO0, RHO0_TABLE, density, equivalent_airspeed, isa


def test_equivalent_airspeed_scales_with_the_root_of_the_density_ratio():
    assert equivalent_airspeed(50.0, RHO0 / 4) == pytest.approx(25.0, rel=1e-15)
    assert equivalent_airspeed(40.0, RHO0) == pytest.approx(40.0, rel=1e-15)
    # ISA 5,000 m geometric: rho 0.73643 kg/m^3 (1976 US Standard Atmosphere table), so
    # sigma^0.5 = 0.77535; 1e-4 is the table's five digits
    assert equivalent_airspeed(100.0, density(5000.0)) == pytest.approx(77.535, rel=1e-4)
    arr = equivalent_airspeed(np.array([10.0, 20.0]), np.array([RHO0, RHO0 / 4]))
    assert np.allclose(arr, [10.0, 10.0], rtol=1e-15)
    assert isinstance(equivalent_airspeed(10.0, 1.0), float)


def test_printed_sea_level_values_are_the_isa_to_their_digits():
    # ISO 2533 prints rho0 = 1.225 kg/m^3 and a0 = 340.294 m/s; computed from P0, T0 and R they
    # agree to the last printed digit (half a unit of it: 4e-4 and 1.5e-6 relative)
    sl = isa(0.0)
    assert float(sl.density_kgm3) == pytest.approx(RHO0_TABLE, rel=0.0005 / 1.225)
    assert float(sl.speed_of_sound_mps) == pytest.approx(A0_TABLE, rel=0.0005 / 340.294)
