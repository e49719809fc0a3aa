"""Which LEDs to light for the last sweeps near the point: how far the peak
of the light on the 16.5 in shell sits from the point's direction when the
four LEDs differ in brightness or one has died, with all four lit and with
the crossed pairs SEARCH.BAS uses (LEDs 1 and 3 for the azimuth sweep,
LEDs 2 and 4 for the elevation sweep).

Run:  PYTHONPATH=TOOLS python3 -m research.ledpairs

For each case, 24 seeded fixtures (random brightness within the spread,
aim tilted up to 3 degrees) at one point; the peak is found the way the
climb finds it, an azimuth sweep then an elevation sweep, twice, each
+-3 degrees about the last estimate, and the error is the distance on the
reach shell between the point and the direction found.  Uses the bench's
own optics (labbench.optics), without room light or reflections and
without the cell's lag, so it measures the geometry alone.
"""

from __future__ import annotations

import math
import random

from labbench.optics import LedParams, Optics, ReceiverParams, RoomParams
from labbench.target import TargetParams, place_target
from research.signalmap import radial_pose

ALL = (True, True, True, True)
ABOVE_AND_BELOW = (True, False, True, False)    # LEDs 1 and 3: port C 160
BESIDE = (False, True, False, True)             # LEDs 2 and 4: port C 80
SHELL_IN = 16.5
REACH_IN = 17.5
POINT = radial_pose(20.0, 18.8, REACH_IN).tip    # azimuth 20, elevation 18.8, on the reach shell


def peak_along(light, lo: float, hi: float, steps: int = 120) -> float:
    """The brightest place on [lo, hi], refined by a parabola through the
    brightest sample and its neighbours."""
    xs = [lo + (hi - lo) * i / steps for i in range(steps + 1)]
    values = [light(x) for x in xs]
    i = max(range(len(xs)), key=values.__getitem__)
    if 0 < i < steps:
        a, b, c = values[i - 1], values[i], values[i + 1]
        bend = a - 2.0 * b + c
        if bend:
            return xs[i] + 0.5 * (a - c) / bend * (xs[1] - xs[0])
    return xs[i]


def shell_error(spread: float, dead: tuple[int, ...], seed: int,
                az_leds: tuple[bool, ...], el_leds: tuple[bool, ...]) -> float:
    """Inches between the point and where the climb's sweeps put it."""
    target = place_target(TargetParams(placement="explicit", point=POINT, aim_tilt_deg=3.0),
                          random.Random(seed))
    holder: dict = {}
    optics = Optics(LedParams(intensity_spread=spread, dead=dead),
                    RoomParams(ambient_lux=0.0, table_reflectance=0.0, side_wall_reflectance=0.0),
                    ReceiverParams(), target.fixed, "cell", lambda t: holder["pose"],
                    random.Random(seed))

    def light(az: float, el: float, lit: tuple[bool, ...]) -> float:
        holder["pose"] = radial_pose(az, el, SHELL_IN)
        optics.set_leds(lit, 0.0)
        return optics.illuminance(1.0)

    # Start off the point, as the first climb shell leaves it.
    az, el = target.azimuth_deg + 0.5, target.elevation_deg - 0.5
    for _ in range(2):
        az = peak_along(lambda a: light(a, el, az_leds), az - 3.0, az + 3.0)
        el = peak_along(lambda e: light(az, e, el_leds), el - 3.0, el + 3.0)
    found = radial_pose(az, el, REACH_IN).tip
    return math.dist(found, target.point)


def main() -> None:
    print(f"error on the reach shell (in) of the peak found on the {SHELL_IN} in shell, 24 fixtures each")
    print(f"{'LEDs':24s} {'lit':14s} {'median':>7s} {'p90':>6s} {'worst':>6s}")
    cases = [("even", 0.0, ()), ("+-10 %", 0.1, ()), ("+-30 %", 0.3, ()),
             ("+-30 %, LED 3 dead", 0.3, (3,)), ("+-30 %, LED 2 dead", 0.3, (2,))]
    for name, spread, dead in cases:
        for lit_name, az_leds, el_leds in (("all four", ALL, ALL),
                                           ("crossed pairs", ABOVE_AND_BELOW, BESIDE)):
            errors = sorted(shell_error(spread, dead, seed, az_leds, el_leds) for seed in range(24))
            print(f"{name:24s} {lit_name:14s} {errors[12]:7.3f} {errors[21]:6.3f} {errors[-1]:6.3f}")


if __name__ == "__main__":
    main()
