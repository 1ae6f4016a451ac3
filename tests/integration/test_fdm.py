"""The JSBSim boundary refuses what JSBSim would silently accept.

See docs/jsbsim-behaviour.md, "Properties and loading".
"""

from pathlib import Path

import pytest

from uavflight.errors import SimulationError
from uavflight.fdm import STANDARD_CHANNELS, Session
from uavflight.generate import generate_aircraft
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def session(tmp_path_factory) -> Session:
    out = tmp_path_factory.mktemp("ac")
    generate_aircraft(load_spec(ROOT / "aircraft" / "electric.yaml"), out)
    return Session(out, "electric")


def test_misspelt_property_is_refused_with_a_suggestion(session):
    # JSBSim itself would create ic/h-sl-fte and ignore it
    with pytest.raises(SimulationError, match="no JSBSim property 'ic/h-sl-fte'; did you mean ic/h-sl-ft"):
        session["ic/h-sl-fte"] = 100.0
    with pytest.raises(SimulationError):
        _ = session["velocities/vt-fpss"]


def test_missing_aircraft_is_a_clear_error(tmp_path):
    with pytest.raises(SimulationError, match="run 'uavflight generate' first"):
        Session(tmp_path, "nothing")


def test_standard_channels_exist_on_a_generated_aircraft(session):
    assert session.load_messages == ""  # a clean model: JSBSim printed nothing while loading
    for channel in STANDARD_CHANNELS:
        assert session.has(channel.prop), channel.prop


def test_reset_keeps_the_temperature_bias(session):
    """JSBSim's reset zeroes atmosphere/delta-T; a trim after a reset must still fly the
    caller's hot or cold day (a cold-day climb once came out at the ISA climb rate)."""
    session["atmosphere/delta-T"] = -27.0  # degR: ISA - 15 K
    session.set_initial_conditions(0.0, 30.0)
    session.run_ic()
    cold = session["atmosphere/T-R"]
    session.reset()
    session.run_ic()
    assert session["atmosphere/delta-T"] == -27.0
    assert session["atmosphere/T-R"] == pytest.approx(cold, abs=1e-9)
    assert cold == pytest.approx(518.67 - 27.0, abs=1e-6)  # ISA sea level 518.67 degR, minus the bias
    session["atmosphere/delta-T"] = 0.0


def test_reset_keeps_fuel_and_time(tmp_path):
    """A reset before a trim (after a failed one) must not refill the tanks or restart the clock:
    a flight that goes on from that trim would burn fuel it already burned."""
    generate_aircraft(load_spec(ROOT / "aircraft" / "sentinel.yaml"), tmp_path)
    s = Session(tmp_path, "sentinel")
    s.set_initial_conditions(500.0, 30.0)
    s.run_ic()
    full = s["propulsion/tank[0]/contents-lbs"]
    s["propulsion/tank[0]/contents-lbs"] = 0.5 * full
    s.run_steps(120)
    t = s.sim_time_s
    left = s["propulsion/tank[0]/contents-lbs"]
    s.reset()
    assert s["propulsion/tank[0]/contents-lbs"] == pytest.approx(left, abs=1e-9)
    assert s.sim_time_s == pytest.approx(t, abs=1e-12)
    assert left < 0.51 * full  # the half set above, not the full tank JSBSim's reset would give
