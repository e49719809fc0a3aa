"""The CdS cell in its divider: law, circuit and lag."""

import random

from labbench.photocell import Photocell, PhotocellParams


def quiet(**changes):
    return PhotocellParams(noise_fraction=0.0, **changes)


def test_resistance_law_at_10_lux_and_dark():
    cell = Photocell(quiet(), lambda t: 0.0, random.Random(0))
    params = cell.params
    assert abs(1.0 / cell.steady_conductance(10.0) - 1.0 / (1.0 / params.r10_ohm + 1.0 / params.dark_ohm)) < 1.0
    # gamma: ten times the light, resistance down by 10^gamma (dark path aside)
    r10 = 1.0 / (cell.steady_conductance(10.0) - 1.0 / params.dark_ohm)
    r100 = 1.0 / (cell.steady_conductance(100.0) - 1.0 / params.dark_ohm)
    assert abs(r10 / r100 - 10.0 ** params.gamma) < 1e-6


def test_divider_no_light_near_zero_and_rising_nonlinear():
    cell = Photocell(quiet(), lambda t: 0.0, random.Random(0))
    assert cell.steady_voltage(0.0) < 0.06
    volts = [cell.steady_voltage(lux) for lux in (1, 10, 100, 1000)]
    assert volts == sorted(volts) and volts[-1] < cell.params.supply_v
    # Non-linear: each decade of light adds less voltage near the top.
    assert volts[3] - volts[2] < volts[2] - volts[1]


def step_light(on_at, off_at, lux):
    return lambda t: lux if on_at <= t < off_at else 0.0


def time_to_cover(cell, start, target_fraction, v_from, v_to, dt=0.001):
    """Seconds after ``start`` until the voltage has covered the fraction of the step."""
    t = start
    while True:
        t += dt
        v = cell.voltage(t)
        if (v - v_from) / (v_to - v_from) >= target_fraction:
            return t - start


def test_rise_is_faster_than_decay():
    light = step_light(1.0, 3.0, 50.0)
    cell = Photocell(quiet(), light, random.Random(0))
    dark, lit = cell.steady_voltage(0.0), cell.steady_voltage(50.0)
    cell.voltage(0.5)                    # in the dark long enough
    cell.voltage(1.0)
    rise = time_to_cover(cell, 1.0, 0.63, dark, lit)
    cell.voltage(3.0)
    fall = time_to_cover(cell, 3.0, 0.63, lit, dark)
    assert rise < 0.06, rise            # tens of ms
    assert fall > 0.1, fall             # hundreds of ms
    assert fall > 4 * rise


def test_lazy_long_gap_matches_fine_reading():
    light = step_light(0.5, 2.0, 30.0)

    def edges(t0, t1):
        return [t for t in (0.5, 2.0) if t0 < t < t1]

    lazy = Photocell(quiet(), light, random.Random(0), edges)
    eager = Photocell(quiet(), light, random.Random(0), edges)
    lazy.voltage(0.0)
    eager.voltage(0.0)
    t = 0.0
    while t < 2.2:
        t += 0.0005
        eager.voltage(t)
    assert abs(lazy.voltage(t) - eager.voltage(t)) < 1e-4


def test_a_reading_is_the_divider_voltage_of_the_conductance_to_the_last_bit():
    """voltage() writes conductance() and divider_voltage() out for speed:
    without noise it must give their numbers exactly, across a switched
    light (the edges) and across a gap long enough to restart from rest."""
    light = step_light(0.5, 2.0, 30.0)

    def edges(t0, t1):
        return [t for t in (0.5, 2.0) if t0 < t < t1]

    read = Photocell(quiet(), light, random.Random(0), edges)
    reference = Photocell(quiet(), light, random.Random(0), edges)
    for t in (0.0, 0.3, 0.5, 0.5004, 0.61, 1.999, 2.0, 2.0071, 2.4, 9.0, 9.0001):
        assert read.voltage(t) == reference.divider_voltage(reference.conductance(t)), t


def test_very_long_gap_costs_bounded_work():
    cell = Photocell(quiet(), lambda t: 20.0, random.Random(0))
    cell.voltage(0.0)
    cell.voltage(3600.0)                 # an hour of nobody reading
    assert cell.substeps < 5000
    assert abs(cell.voltage(3600.0) - cell.steady_voltage(20.0)) < 1e-6


def test_noise_is_seeded():
    readings = []
    for _ in range(2):
        cell = Photocell(PhotocellParams(), lambda t: 10.0, random.Random(42))
        readings.append([cell.voltage(0.001 * i) for i in range(20)])
    assert readings[0] == readings[1]
    assert len(set(readings[0])) > 1
