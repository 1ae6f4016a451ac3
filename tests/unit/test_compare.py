"""Verdicts of the comparison: a missing figure is a failure unless physics explains its absence."""

import math

import pytest

from uavflight.compare import compare_ceilings, compare_climb_curve, make
from uavflight.predict import BookAircraft, predict
from uavflight.propulsion.piston import PistonBook
from uavflight.results import Ceilings, ClimbCurve
from uavflight.units import sfc_per_m_from_kg_per_kwh

G0 = 9.80665
BOOK = BookAircraft(
    name="sentinel", wing_area_m2=3.5, aspect_ratio=8.96, oswald_efficiency=0.8, cd0=0.03, cl_max=1.3,
    weight_takeoff_n=150 * G0, weight_final_n=125 * G0, propeller_efficiency=0.8, max_power_sl_w=15000.0,
    propulsion=PistonBook(sfc_per_m=sfc_per_m_from_kg_per_kwh(0.45)),
)


def test_relative_and_reference_tolerances():
    assert make("x", "c", "m/s", 1.019, None, 1.0, 0.02, "").passed
    assert not make("x", "c", "m/s", 1.021, None, 1.0, 0.02, "").passed
    # 2 % of a 3.0 m/s maximum is 0.06 m/s whatever the value compared
    assert make("x", "c", "m/s", 0.25, None, 0.30, 0.02, "", tolerance_reference=3.0).passed
    assert not make("x", "c", "m/s", 0.23, None, 0.30, 0.02, "", tolerance_reference=3.0).passed
    assert not make("x", "c", "m/s", math.nan, None, 0.30, 0.02, "").passed
    # the spec column is checked too when asked
    assert not make("x", "c", "m", 1.0, 1.2, 1.0, 0.01, "", spec_tolerance=0.05).passed


def test_a_climb_curve_with_no_climb_is_a_failed_row():
    curve = ClimbCurve("no_climb", "no steady climb at 0 m: trim failed", 0.0, (), 0.0, math.nan, None)
    rows = compare_climb_curve(None, BOOK, curve, predict(BOOK, 0.0))
    assert len(rows) == 1 and rows[0].passed is False
    assert "no steady climb was flown" in rows[0].note


@pytest.mark.parametrize(("above", "verdict"), [((), False), (("service", "absolute"), None)])
def test_a_missing_ceiling_fails_unless_it_is_above_the_modelled_atmosphere(above, verdict):
    c = Ceilings("ok", "maximum climb rate against altitude", (), (), None, None, above)
    rows = compare_ceilings(BOOK, c, [], predict(BOOK, 0.0))
    assert [r.quantity for r in rows] == ["service ceiling", "absolute ceiling"]
    assert all(r.passed is verdict for r in rows)
