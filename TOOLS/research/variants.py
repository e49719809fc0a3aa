"""Lab benches that no profile ships: SEARCH.BAS on the nominal bench with
one thing changed (dimmer or brighter LEDs, a narrower or wider beam, more
room light, 100 Hz flicker while SEARCH.CFG says 120, a slower cell), each
over the same seeded random points.  A real lab differs from the bench's
assumptions in ways nobody measured; this asks whether the search still
works when one of them is off.

Run:  PYTHONPATH=TOOLS python3 -m research.variants [--points 10]
          [--variants "LEDs 0.1 cd,beam 8 deg"] [--json OUT.json]

For every variant it prints the successes, the median and worst search
time and the worst distance of the hand from the point, then each failure.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from labbench.scenario import ScenarioError, load_profile
from labrun.benchrun import MAX_VIRTUAL_S, operator_search

# Each variant: the scenario tables it overrides on the nominal profile.
VARIANTS: dict[str, dict[str, dict[str, float]]] = {
    "LEDs 0.1 cd": {"leds": {"intensity_cd": 0.1}},
    "LEDs 0.2 cd": {"leds": {"intensity_cd": 0.2}},
    "LEDs 1.5 cd": {"leds": {"intensity_cd": 1.5}},
    "beam 8 deg": {"leds": {"half_angle_deg": 8.0}},
    "beam 12 deg": {"leds": {"half_angle_deg": 12.0}},
    "beam 30 deg": {"leds": {"half_angle_deg": 30.0}},
    "room 20 lux": {"room": {"ambient_lux": 20.0}},
    "room 30 lux": {"room": {"ambient_lux": 30.0}},
    "mains 100 Hz": {"room": {"flicker_hz": 100.0, "flicker_depth": 0.35}},
    "slow cell": {"photocell": {"rise_tau_s": 0.05, "decay_tau_s": 0.8}},
}
FIRST_SEED = 900


def scenario_for(variant: str, seed: int):
    """The nominal bench with ``variant``'s tables, master seed ``seed``
    (which also draws the point)."""
    overrides: dict[str, Any] = {name: dict(table) for name, table in VARIANTS[variant].items()}
    overrides["seeds"] = {"master": seed}
    return load_profile("nominal").with_overrides(overrides)


def one_search(job: tuple[str, int]) -> dict[str, Any]:
    variant, seed = job
    v = operator_search(scenario_for(variant, seed), max_time=MAX_VIRTUAL_S).verdict
    return {"variant": variant, "master_seed": seed, "azimuth_deg": v.target_azimuth_deg,
            "elevation_deg": v.target_elevation_deg, "success": v.success,
            "failures": v.failures, "search_s": v.bench_seconds, "hand_error_in": v.hand_error_in}


def summary_lines(variant: str, rows: list[dict[str, Any]]) -> list[str]:
    times = [r["search_s"] for r in rows if r["search_s"] is not None]
    hands = [r["hand_error_in"] for r in rows if r["hand_error_in"] is not None]
    ok = sum(r["success"] for r in rows)
    line = f"{variant:14s} {ok:3d}/{len(rows)}"
    if times:
        line += f"  median {statistics.median(times):5.1f}  worst {max(times):5.1f} s"
    if hands:
        line += f"  hand worst {max(hands):.2f} in"
    lines = [line]
    for r in rows:
        if not r["success"]:
            lines.append(f"    failed at azimuth {r['azimuth_deg']:.1f}, elevation "
                         f"{r['elevation_deg']:.1f} (seed {r['master_seed']}): {'; '.join(r['failures'])}")
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m research.variants", description=__doc__.split("\n\n")[0])
    parser.add_argument("--points", type=int, default=10, help="random points per variant")
    parser.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated variant names")
    parser.add_argument("--json", help="write every search's row to this file")
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args(argv)
    chosen = [v.strip() for v in a.variants.split(",") if v.strip()]
    unknown = [v for v in chosen if v not in VARIANTS]
    if unknown:
        parser.error(f"unknown variant {unknown[0]!r}: the variants are {', '.join(VARIANTS)}")
    if a.points < 1:
        parser.error("--points must be at least 1")
    try:
        for variant in chosen:
            scenario_for(variant, FIRST_SEED)
    except ScenarioError as exc:
        print(f"variants: {exc}", file=sys.stderr)
        return 2
    jobs = [(v, FIRST_SEED + k) for v in chosen for k in range(a.points)]
    with ProcessPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(one_search, jobs))
    for variant in chosen:
        print("\n".join(summary_lines(variant, [r for r in results if r["variant"] == variant])))
    if a.json:
        with open(a.json, "w") as out:
            json.dump(results, out, indent=1)
    return 0 if all(r["success"] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
