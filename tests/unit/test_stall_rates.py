"""The stall entry's rate measures (no JSBSim): hand-computed speed records."""

import math

import numpy as np
import pytest

from uavflight.figures import STALL_ENTRY_SPEED_RATIO, _entry_rate_mps2, _peak_rate_mps2


def test_entry_rate_of_a_steady_deceleration_is_that_rate():
    t = np.arange(0.0, 20.0001, 0.05)
    v = 30.0 - 0.5 * t  # 30 -> 20 m/s at 0.5 m/s^2
    # from 1.1 x 20 = 22 m/s (t = 16 s) down to 20 m/s (t = 20 s): 2 m/s in 4 s
    assert _entry_rate_mps2(t, v) == pytest.approx(0.5, rel=1e-9)
    assert _peak_rate_mps2(t, v) == pytest.approx(0.5, rel=1e-9)
    assert STALL_ENTRY_SPEED_RATIO == 1.1


def test_peak_rate_finds_a_fast_second_the_entry_rate_averages_away():
    t = np.arange(0.0, 20.0001, 0.05)
    rate = np.where((t >= 2.0) & (t < 4.0), 1.5, 0.5)  # 1.5 m/s^2 for 2 s early in the entry
    v = 32.0 - np.concatenate([[0.0], np.cumsum(0.5 * (rate[1:] + rate[:-1]) * np.diff(t))])
    assert _peak_rate_mps2(t, v) == pytest.approx(1.5, rel=1e-6)
    # the entry rate only sees the last 1.1 V_S -> V_S stretch, which is at 0.5 m/s^2
    assert _entry_rate_mps2(t, v) == pytest.approx(0.5, rel=1e-6)


def test_rates_are_nan_when_the_record_cannot_give_them():
    t = np.array([0.0, 0.5])
    v = np.array([21.0, 20.0])  # starts below 1.1 x its last speed, and shorter than 1 s
    assert math.isnan(_entry_rate_mps2(t, v))
    assert math.isnan(_peak_rate_mps2(t, v))
