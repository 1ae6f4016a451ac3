"""The coarse step of the long legs changes range and endurance by less than 0.1 % (issue 7)."""

from pathlib import Path

import pytest

from uavflight.maneuvers import CRUISE_DT_S, cruise
from uavflight.model import Aircraft
from uavflight.spec import load_spec

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", ["electric", "sentinel"])
def test_cruise_step_does_not_change_range_or_endurance(name, tmp_path):
    ac = Aircraft.generate(load_spec(ROOT / "aircraft" / f"{name}.yaml"), tmp_path)
    reserve = 0.7 if name == "electric" else 0.9  # a tenth of the fuel is enough to see a drift
    fine = cruise(ac, 1000.0, reserve_fraction=reserve, dt_s=1.0 / 120.0)
    coarse = cruise(ac, 1000.0, reserve_fraction=reserve, dt_s=CRUISE_DT_S)
    assert fine.ok and coarse.ok, (fine.message, coarse.message)
    # 0.1 %: the bound issue 7 sets; the legs end within one step of the same fuel or energy
    assert coarse.figures.range_m == pytest.approx(fine.figures.range_m, rel=1e-3)
    assert coarse.figures.endurance_s == pytest.approx(fine.figures.endurance_s, rel=1e-3)
