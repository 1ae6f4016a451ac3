"""The kinds' flying hooks (uavflight.propulsion) against the executor's interim copy of them
(uavflight.propulsion_kinds): every hook gives the same values, so the executor can import the
kinds directly. Delete this file with propulsion_kinds.py."""

from __future__ import annotations

from pathlib import Path

import pytest

from uavflight import propulsion, propulsion_kinds
from uavflight.spec import load_spec

AIRCRAFT = sorted(p.stem for p in (Path(__file__).parents[2] / "aircraft").glob("*.yaml"))


@pytest.mark.parametrize("name", AIRCRAFT)
def test_every_hook_gives_what_the_interim_kind_gives(name):
    spec = load_spec(Path(__file__).parents[2] / "aircraft" / f"{name}.yaml")
    mine, interim = propulsion.kind_of(spec), propulsion_kinds.kind_of(spec)
    for attr in ("kind", "energy_word", "spinup_s", "reset_counters_prop", "counter_prop", "fuel_flow_property"):
        assert getattr(mine, attr) == getattr(interim, attr), attr
    assert [(c.name, c.prop, c.to_si) for c in mine.channels] == [(c.name, c.prop, c.to_si) for c in interim.channels]
    assert mine.start(0.37) == interim.start(0.37)
    assert mine.restart() == interim.restart() and mine.stop() == interim.stop()
    assert all(mine.hold_counters(h) == interim.hold_counters(h) for h in (True, False))
    assert mine.energy_out(spec) == interim.energy_out(spec)
    assert all(mine.reserve_reached(spec, r) == interim.reserve_reached(spec, r) for r in (0.0, 0.15, 0.4))
    assert mine.endurance_estimate_s(spec, 1234.5) == interim.endurance_estimate_s(spec, 1234.5)
