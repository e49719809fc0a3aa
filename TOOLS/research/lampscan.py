"""Does a lamp switched at any moment upset a search?  SEARCH.BAS is run on
the emulated bench at one point, once for every moment in a range at which
the room's extra lamp is switched (a step of room light: on from 0 lux, or
off from a lux level set at the start), and each search's verdict and time
is printed.

Run:  PYTHONPATH=TOOLS python3 -m research.lampscan --profile bright-flicker \\
          --azimuth 20 --elevation 18.8 --seed 3 --start 2.5 --stop 30 --every 0.5

Times are the bench's clock (the operator's start key comes about 2.4 s
in).  The profile's own lamp events are replaced by the one scanned.  On
the bench, a lamp switched on or off every 0.15-0.5 s (through the climbs
of a nominal and a bright-flicker search, and through whole bright-flicker
searches at three points) never made a search fail; see SEARCH-DESIGN.txt,
section 10.
"""

from __future__ import annotations

import argparse
import sys
from concurrent.futures import ProcessPoolExecutor

from labbench.scenario import ScenarioError, load_profile
from labrun.benchrun import operator_search
from research.signalmap import radial_pose

REACH_IN = 17.5


def one_search(args: tuple) -> tuple:
    profile, azimuth, elevation, seed, lux_before, lux_after, t = args
    base = load_profile(profile)
    events = [e for e in base.raw.get("events", []) if e.get("kind") != "room_light"]
    if lux_before > 0:
        events.append({"t": 0.0, "kind": "room_light", "lux": lux_before})
    events.append({"t": t, "kind": "room_light", "lux": lux_after})
    point = list(radial_pose(azimuth, elevation, REACH_IN).tip)
    scenario = base.with_overrides({"seeds": {"master": seed},
                                    "target": {"placement": "explicit", "point": point},
                                    "events": events})
    verdict = operator_search(scenario).verdict
    return t, verdict.success, verdict.bench_seconds, verdict.hand_error_in, verdict.failures[:1]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m research.lampscan", description=__doc__.split("\n\n")[0])
    parser.add_argument("--profile", default="bright-flicker")
    parser.add_argument("--azimuth", type=float, default=20.0)
    parser.add_argument("--elevation", type=float, default=18.8)
    parser.add_argument("--seed", type=int, default=3)
    parser.add_argument("--lux-before", type=float, default=0.0, help="lamp level from the start (0: off)")
    parser.add_argument("--lux-after", type=float, default=25.0, help="lamp level from the switching on")
    parser.add_argument("--start", type=float, default=2.5, help="first switching time, bench seconds")
    parser.add_argument("--stop", type=float, default=30.0, help="last switching time, bench seconds")
    parser.add_argument("--every", type=float, default=0.5, help="seconds between switching times")
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args(argv)
    if a.every <= 0 or a.stop < a.start:
        parser.error("--every must be positive and --stop not before --start")
    try:
        load_profile(a.profile)
    except ScenarioError as exc:
        print(f"lampscan: {exc}", file=sys.stderr)
        return 2
    times, t = [], a.start
    while t <= a.stop + 1e-9:
        times.append(round(t, 3))
        t += a.every
    jobs = [(a.profile, a.azimuth, a.elevation, a.seed, a.lux_before, a.lux_after, t) for t in times]
    print(f"{a.profile}, point at azimuth {a.azimuth}, elevation {a.elevation}, seed {a.seed}: "
          f"lamp {a.lux_before:g} -> {a.lux_after:g} lux at")
    ok = 0
    with ProcessPoolExecutor(max(1, a.jobs)) as pool:
        for t, success, seconds, hand, failures in pool.map(one_search, jobs):
            ok += bool(success)
            took = f"{seconds:6.1f} s" if seconds is not None else "     -  "
            print(f"  {t:6.2f} s: {'ok  ' if success else 'FAIL'} {took}  hand {hand:.3f} in  {'; '.join(failures)}")
    print(f"{ok} of {len(jobs)} succeeded")
    return 0 if ok == len(jobs) else 1


if __name__ == "__main__":
    sys.exit(main())
