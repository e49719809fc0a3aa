"""The points far above and below the first row: SEARCH.BAS on the emulated
bench at the design log's "high" and "low" sets (section 10), which the
bench sets seldom sample, and its "mid" set (section 16).  Each set is
azimuth -70, -45, -20, 5, 30, 55 and 75 at elevation 50, 55 and 60
(high), -20, -14 and -8 (low) or 24, 30, 36 and 42 (mid), the n-th point
with master seed 300 + n (high), 400 + n (low) or 500 + n (mid).

Run:  PYTHONPATH=TOOLS python3 -m research.bands --profiles bright-flicker,worn \\
          --sets high,low [--json OUT.json]

For every profile and set it prints the successes, the total, median and
worst search time, how many searches needed more than the first row, and
the longest wall time of one search.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from labbench.scenario import ScenarioError, load_profile
from labrun.benchrun import MAX_VIRTUAL_S, operator_search, shell_point

AZIMUTHS = (-70, -45, -20, 5, 30, 55, 75)
SETS = {"high": ((50, 55, 60), 300), "low": ((-20, -14, -8), 400), "mid": ((24, 30, 36, 42), 500)}


def points(which: str) -> list[tuple[int, float, float]]:
    """(master seed, azimuth, elevation) of the set's 21 points, in order."""
    elevations, first_seed = SETS[which]
    grid = [(az, el) for el in elevations for az in AZIMUTHS]
    return [(first_seed + n, az, el) for n, (az, el) in enumerate(grid)]


def rows_used(transcript: str) -> int:
    """The last first-light row the search went to (0 if none)."""
    rows = [int(line.split("to row")[1].split()[0]) for line in transcript.splitlines()
            if "first light: to row" in line]
    return max(rows, default=0)


def one_search(job: tuple) -> dict[str, Any]:
    profile, which, seed, azimuth, elevation = job
    scenario = load_profile(profile).with_overrides(
        {"seeds": {"master": seed},
         "target": {"placement": "explicit", "point": list(shell_point(azimuth, elevation))}})
    wall = time.perf_counter()
    run = operator_search(scenario, max_time=MAX_VIRTUAL_S)
    v = run.verdict
    return {"profile": profile, "set": which, "master_seed": seed, "azimuth_deg": azimuth,
            "elevation_deg": elevation, "success": v.success, "search_s": v.bench_seconds,
            "rows": rows_used(run.transcript), "hand_error_in": v.hand_error_in,
            "claimed_error_in": v.claimed_error_in, "wall_s": time.perf_counter() - wall}


def summary_line(profile: str, which: str, rows: list[dict[str, Any]]) -> str:
    times = [r["search_s"] for r in rows if r["search_s"] is not None]
    ok = sum(r["success"] for r in rows)
    more = sum(r["rows"] > 1 for r in rows)
    return (f"{profile:15s} {which:4s}  {ok:2d}/{len(rows)}  total {sum(times):7.1f}  "
            f"median {statistics.median(times):5.1f}  worst {max(times):5.1f}  "
            f"more rows {more:2d}  wall max {max(r['wall_s'] for r in rows):4.1f} s")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m research.bands", description=__doc__.split("\n\n")[0])
    parser.add_argument("--profiles", default="nominal,dim,reflection,slip-balk,bright-flicker,worn")
    parser.add_argument("--sets", default="high,low")
    parser.add_argument("--json", help="write every search's row to this file")
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args(argv)
    profiles = [p for p in a.profiles.split(",") if p]
    sets = [s for s in a.sets.split(",") if s]
    unknown = [s for s in sets if s not in SETS]
    if unknown:
        parser.error(f"unknown set {unknown[0]!r}: the sets are {', '.join(SETS)}")
    try:
        for profile in profiles:
            load_profile(profile)
    except ScenarioError as exc:
        print(f"bands: {exc}", file=sys.stderr)
        return 2
    jobs = [(p, s, seed, az, el) for s in sets for p in profiles for seed, az, el in points(s)]
    with ProcessPoolExecutor(max(1, a.jobs)) as pool:
        results = list(pool.map(one_search, jobs))
    for s in sets:
        for p in profiles:
            print(summary_line(p, s, [r for r in results if r["profile"] == p and r["set"] == s]))
    if a.json:
        with open(a.json, "w") as out:
            json.dump(results, out, indent=1)
    return 0 if all(r["success"] for r in results) else 1


if __name__ == "__main__":
    sys.exit(main())
