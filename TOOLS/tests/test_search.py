"""SEARCH.BAS end to end on the emulated bench (issue 5).

The program is run exactly as the lab PC would run it, with the operator's
keys (Y: the arm is calibrated at home; any key starts; Q quits), and judged
by the bench's verdict: TARGET FOUND with coordinates within 0.3 in, the
real hand within 0.3 in, the displayed time within 0.11 s, no protocol
violation.  A search takes some seconds of wall time, so only a few run.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from labbench.bench import Bench
from labbench.scenario import load_profile
from labrun.benchrun import operator_search
from labrun.session import make_host, run_on_bench
from qbasic.host import NullSerialDevice
from qbasic.program import Limits, load
from qbasic.screen import TextScreen

ROOT = Path(__file__).resolve().parents[2]
SEARCH = ROOT / "SEARCH.BAS"
OPERATOR_KEYS = [{"t": 0.0, "kind": "pc_key", "keys": "Y Q"}]
SHOULDER_HEIGHT = 7.68


@pytest.fixture(scope="module")
def program():
    return load(SEARCH)


def shell_point(azimuth_deg: float, elevation_deg: float, radius: float = 17.5):
    az, el = math.radians(azimuth_deg), math.radians(elevation_deg)
    return [radius * math.cos(el) * math.cos(az), radius * math.cos(el) * math.sin(az),
            SHOULDER_HEIGHT + radius * math.sin(el)]


def scenario(overrides: dict):
    base = load_profile("nominal")
    merged = {"events": list(base.raw.get("events", [])) + OPERATOR_KEYS}
    merged.update(overrides)
    return base.with_overrides(merged)


def search_at(program, profile: str, seed: int, point, **sections):
    """SEARCH.BAS run as the lab runs it on ``profile`` with master seed
    ``seed``, the point placed at ``point``, and any other scenario tables
    overridden (``leds={...}``)."""
    overrides = {"seeds": {"master": seed}, "target": {"placement": "explicit", "point": list(point)}}
    overrides.update(sections)
    return operator_search(load_profile(profile).with_overrides(overrides), program=program)


@pytest.mark.parametrize("azimuth, elevation", [(-30.0, 15.0), (55.0, 40.0)])
def test_finds_points_on_the_nominal_bench(program, azimuth, elevation):
    run = run_on_bench(program, scenario({"target": {"placement": "explicit",
                                                     "point": shell_point(azimuth, elevation)}}))
    assert run.result.status == "ended", run.result.message
    assert "TARGET FOUND" in run.transcript
    assert "Cannot" not in run.transcript        # no stale note from the look's tilt probes
    assert run.verdict.success, run.verdict.text()


def test_the_time_shown_is_right_across_midnight(program):
    """The search starts seconds before midnight: TIMER wraps to 0 during it,
    and the time shown must still be within 0.11 s of the bench's."""
    run = run_on_bench(program, scenario({"target": {"placement": "explicit",
                                                     "point": shell_point(-30.0, 15.0)}}),
                       time_of_day=86400.0 - 12.0)
    assert run.verdict.search_start_s is not None
    assert run.verdict.time_error_s is not None and run.verdict.time_error_s < 0.11, \
        run.verdict.text()
    assert run.verdict.success, run.verdict.text()


def test_no_signal_ends_cleanly_with_the_arm_parked(program):
    """Every LED dead: a complete search, a plain message, the arm parked
    off the table, the program ended by the operator's Q."""
    run = run_on_bench(program, scenario({"leds": {"dead": [1, 2, 3, 4]}}))
    assert run.result.status == "ended", run.result.message
    text = run.transcript
    assert "TARGET FOUND" not in text
    assert "no light found" in text
    assert "LEDs on and off" in text           # the last look saw nothing either
    assert run.verdict.violations == []
    assert run.verdict.hand_in[2] > 5.0        # parked well above the table


def test_a_corner_point_hidden_in_bright_room_light_is_found_with_the_leds_switched(program):
    """Worn bench, a point at a corner of the region searched (azimuth
    78.9, elevation 58.6: the third bench set's random point), 9 degrees
    above the third row and near its end.  There the worn LEDs add 12 lux
    to about 95 of room light that grows towards the row's end as well,
    and in a bright room no row takes such a rise for light: the search
    parked after its three rows (72 s).  Before parking, a synchronous
    read (the LEDs on, then off) where the last row ended now gives the
    LEDs' light alone, an elevation sweep from the top there finds
    the bump, and the climb, asking its first shell for half of MINSIGNAL
    since the light is known to be the LEDs', ends on the point (80 s)."""
    run = search_at(program, "worn", 23, [1.749739144890729, 8.940074516934718, 22.622003900297024])
    assert "LEDs on and off" in run.transcript
    assert run.verdict.success, run.verdict.text()


def test_a_rise_the_bright_rooms_drift_test_did_not_keep_is_asked_again_with_the_leds(program):
    """Worn bench, a point at azimuth 45, elevation -20 (master seed 432).
    In the bright room a row's rise below SWDRIFTRISE * MINSIGNAL is left
    to the detrended second look, and the room light's own humps along a
    row look the same, so the rise the low row saw near the point is not
    kept and the rows end without the point.  The last look with the LEDs
    switched off and on, taken where the third row ended, finds nothing
    there; it is taken again at the highest rise a row did not keep, the
    LEDs' light stands out there, and the elevation sweep and the climb
    follow.  (The searches this test used before, master seed 405 at
    azimuth 55 and then at 45, no longer need that look since the readings
    last a whole flicker period and the lamp test spans 10 of them: their
    rows find the point.)"""
    run = search_at(program, "worn", 432, shell_point(45.0, -20.0))
    assert run.verdict.success, run.verdict.text()
    shown = phases(run)
    look = shown.index("first light: LEDs on and off")
    assert shown[look + 1:look + 3] == ["first light: LEDs at row's rise", "first light: elevation sweep"]


def test_no_signal_in_a_bright_room_ends_parked_after_the_last_looks(program):
    """Every LED dead in the bright room: the rows' rises are the room
    light's, the last looks with the LEDs switched (where the last row
    ended, at the highest rise a row did not keep, then at five azimuths
    along the high row) see nothing, and the search parks without claiming
    a point."""
    run = run_on_bench(program, scenario({"leds": {"dead": [1, 2, 3, 4]},
                                          "room": load_profile("bright-flicker").raw["room"]}))
    assert run.result.status == "ended", run.result.message
    assert "TARGET FOUND" not in run.transcript
    assert "no light found" in run.transcript
    assert phases(run)[-3:] == ["first light: LEDs on and off", "first light: LEDs at row's rise",
                                "first light: LEDs along row 3"]
    assert run.verdict.violations == []
    assert run.verdict.hand_in[2] > 5.0


def test_a_point_above_the_high_row_that_no_row_kept_is_found_by_the_leds_along_it(program):
    """Worn bench, a point at azimuth -70, elevation 60 (the high set's,
    master seed 314).  Along the high row (elevation 50) the worn LEDs
    add 9-14 lux to 60-135 of flickering room light, and the row took a
    room light hump at azimuth -43 for the peak; the elevation sweep there
    found nothing, nor did the synchronous reads where it ended and at a
    rise of the second row, and the search parked (90.6 s).  Now five
    synchronous reads along the high row follow, the best at azimuth -64,
    and the elevation sweep and the climb from there end on the point
    (117 s)."""
    run = search_at(program, "worn", 314, shell_point(-70.0, 60.0))
    assert run.verdict.success, run.verdict.text()
    shown = phases(run)
    look = shown.index("first light: LEDs along row 3")
    assert shown[look + 1] == "first light: elevation sweep"
    assert shown[look - 2:look] == ["first light: LEDs on and off", "first light: LEDs at row's rise"]


def test_leds_that_die_during_the_climb_are_not_claimed_found(program):
    """All four LEDs die 22.5 s into the run, just after the climb's first
    shell has confirmed the light (nominal bench, azimuth 20, elevation
    18.8).  The last shell then sees only the room, and so does the first
    shell's elevation swept again; the search used to go on walking on
    room light and showed TARGET FOUND 12.8 in from the point.  Now the
    light counts as lost, the other rows find nothing, and the arm parks."""
    events = [{"t": 22.5, "kind": "dead_led", "led": n} for n in (1, 2, 3, 4)]
    run = search_at(program, "nominal", 1, shell_point(20.0, 18.8), events=events)
    assert run.result.status == "ended", run.result.message
    text = run.transcript
    assert "climb 1 of 2: elevation" in text
    assert "TARGET FOUND" not in text
    assert "no light found" in text
    assert run.verdict.hand_in[2] > 5.0        # parked well above the table


def test_robot_switched_off_gives_a_clear_message(program):
    """Nothing answers on COM2: the program says so and ends within seconds."""
    bench = Bench(scenario({}))
    screen = TextScreen()
    host, _ = make_host(bench, screen, ROOT)
    host.serial[2] = NullSerialDevice()
    result = program.run(host, screen, Limits(max_time=60.0))
    text = screen.transcript()
    assert result.status == "ended", result.message
    assert "NO ANSWER" in text
    assert "Switch the robot on" in text
    assert result.virtual_time < 10.0


def test_on_a_slack_arm_every_joint_ends_its_positive_way(program):
    """The slip-balk arm has 12 half-steps of gear slack in shoulder and
    elbow, and calibration leaves every drive loaded its positive way.  The
    sweeps that locate the point and the last move turn every joint that
    way too, so the registers, and the coordinates shown, keep the slack
    out: only the start offset and cable slip are left (README section 3,
    "Backlash").  Run as the lab runs it, with SEARCH.CFG's LOADOZ = 8."""
    run = search_at(program, "slip-balk", 4, shell_point(-20.0, 18.8))
    assert run.verdict.success, run.verdict.text()
    arm = run.bench.robot.arm
    assert arm._direction[:5] == [1, 1, 1, 1, 1]
    # Backlash would add up to 0.3 in here; offset and slip alone stay well under.
    assert run.verdict.register_error_in < 0.25


def test_finds_the_point_with_the_leds_on_the_hand(program):
    """The handout lets either transducer ride on the hand; SEARCH.BAS needs
    no setting for it, because the light path is the same both ways."""
    run = run_on_bench(program, scenario({"target": {"placement": "explicit", "hand_carries": "leds",
                                                     "point": shell_point(-20.0, 18.8)}}))
    assert run.verdict.success, run.verdict.text()


def _largest_downward_tilt(run) -> float:
    """Degrees the hand pointed below its own radius at most during the
    search, from the moment it first pointed along it (at home it points
    down at the table)."""
    from labbench import kinematics
    bench, worst, along = run.bench, 0.0, False
    for t in bench.trace.pose_times():
        if t < (run.search_start or 0.0):
            continue
        pose = bench.robot.pose(t)
        x, y, z = pose.tip
        elevation = math.atan2(z - SHOULDER_HEIGHT, math.hypot(x, y))
        pitch, _ = kinematics.pitch_roll(pose.joints)
        tilt = math.degrees(elevation - pitch)
        along = along or abs(tilt) < 2.0
        if along:
            worst = max(worst, tilt)
    return worst


def test_first_light_looks_down_with_the_wrist_in_the_lit_lab(program):
    """A point below the row: the wrist tilts the hand down to find how far
    below (README section 3), and the search still ends on the point."""
    run = run_on_bench(program, scenario({"target": {"placement": "explicit",
                                                     "point": shell_point(20.0, -8.7)}}))
    assert run.verdict.success, run.verdict.text()
    assert "look up and down" in run.transcript
    assert _largest_downward_tilt(run) > 30.0


def test_light_above_the_look_gets_an_elevation_sweep_up_from_the_row(program):
    """Lit lab, a point 10 degrees above the first row (azimuth 30,
    elevation 30).  The look is brightest at its top, so the point lies
    higher than the look sees.  The elevation sweep used to start above
    ELMAX (65 degrees) and come down; it now goes up from just below the
    row and stops once past the peak, so the hand never rises that far."""
    run = search_at(program, "nominal", 1, shell_point(30.0, 30.0))
    assert run.verdict.success, run.verdict.text()
    assert "look up and down" in run.transcript
    assert highest_elevation(run) < 55.0


def test_no_look_in_a_bright_room(program):
    """In 40 lux of room light tilting the cell changes the room light more
    than the LEDs' light, so the search keeps the hand along the radius."""
    base = load_profile("bright-flicker")
    run = run_on_bench(program, base.with_overrides({
        "events": list(base.raw.get("events", [])) + OPERATOR_KEYS,
        "target": {"placement": "explicit", "point": shell_point(20.0, -8.7)}}))
    assert run.verdict.success, run.verdict.text()
    assert "look up and down" not in run.transcript
    assert _largest_downward_tilt(run) < 5.0


def move_end_tips(run):
    """Where the fingertip (x, y, z) was at the end of each move."""
    for entry in run.bench.robot.trace:
        if entry.kind == "move" and entry.end is not None:
            yield run.bench.robot.pose(entry.end).tip


def highest_elevation(run) -> float:
    """The highest elevation (degrees about the shoulder) the fingertip
    reached at the end of any move."""
    return max(math.degrees(math.atan2(z - SHOULDER_HEIGHT, math.hypot(x, y)))
               for x, y, z in move_end_tips(run))


def test_a_clear_bright_row_sweeps_elevation_from_near_the_row(program):
    """Bright lab, a point on the first row (azimuth -20, elevation 18.8).
    There is no look, and the elevation sweep used to start above ELMAX
    (65 degrees) although a rise of half of MINSIGNAL on the row comes
    only from a point within about 22 degrees of it.  It now starts 30
    degrees above the row."""
    run = search_at(program, "bright-flicker", 1, shell_point(-20.0, 18.8))
    assert run.verdict.success, run.verdict.text()
    assert "look up and down" not in run.transcript
    assert highest_elevation(run) < 55.0


def test_light_above_the_short_bright_sweep_gets_the_whole_sweep(program):
    """LEDs five times as bright as the bench's make a clear rise on the
    first row from a point 36 degrees above it, above where the short
    elevation sweep starts.  That sweep then begins at its brightest and
    only falls, and the whole sweep from above ELMAX follows (3.4 s more
    than the whole sweep alone); the first row's climb finds the point."""
    run = search_at(program, "bright-flicker", 1, shell_point(30.0, 56.0), leds={"intensity_cd": 2.5})
    assert run.verdict.success, run.verdict.text()
    assert highest_elevation(run) > 60.0
    assert "to row 2" not in run.transcript


@pytest.mark.parametrize("azimuth, elevation, candela", [(-50.0, 56.0, 3.0), (60.0, 50.0, 10.0)])
def test_leds_bright_enough_to_flatten_the_peak_still_bring_the_hand_onto_it(program, azimuth, elevation,
                                                                              candela):
    """In the bright lab, LEDs 6 and 20 times as bright as the bench's take
    the cell near the top of its curve on the last shell: readings of about
    4050, where the LEDs' whole bump across a climb sweep is some 9 counts.
    The climb asked a sweep's top to stand 10 counts above its ends, so it
    moved each sweep and repeated it, then took the peak for the sweep's
    first reading, and the hand ended 0.52 and 0.59 in from the point.  The
    climb's rises now shrink with the cell's slope (SEEKER.SkCellSlope!)."""
    run = search_at(program, "bright-flicker", 1, shell_point(azimuth, elevation),
                    leds={"intensity_cd": candela})
    assert run.verdict.success, run.verdict.text()
    assert run.verdict.hand_error_in < 0.1


def test_a_short_bright_sweep_that_only_falls_gets_the_whole_sweep(program):
    """LEDs 20 times as bright as the bench's make the first row's rise
    clear from a point 36 degrees above it, and the short elevation sweep
    starts 6 degrees below the point.  Its light only falls from there, so
    its top was no peak at all (nothing before it to rise from), and a
    lesser bump lower down was taken: the climb found nothing and two more
    rows followed (55.5 s).  Now the whole sweep follows at once."""
    run = search_at(program, "bright-flicker", 1, shell_point(-50.0, 56.0), leds={"intensity_cd": 10.0})
    assert run.verdict.success, run.verdict.text()
    assert "to row 2" not in run.transcript
    assert highest_elevation(run) > 60.0


def test_a_last_shell_that_sees_no_light_gets_the_elevation_swept_again(program):
    """Worn arm, LEDs 28 times as bright as its own, a point at azimuth
    -20, elevation 18.8.  The aged cell's lag put the peak seen on the way
    to the first row at azimuth -51; the elevation sweep there peaked 12
    degrees above the point, and the climb's first azimuth sweep found the
    light 35 degrees away.  The last sweeps, 12 degrees off in elevation,
    saw only the room, and the hand ended 7 in from the point.  Now a last
    azimuth sweep that sees no light has the first shell sweep its
    elevation again, where its azimuth sweep found the light."""
    run = search_at(program, "worn", 504, shell_point(-20.0, 18.8), leds={"intensity_cd": 10.0})
    assert run.verdict.success, run.verdict.text()
    assert "climb 1 of 2: elevation" in phases(run)


def test_the_last_sweeps_follow_light_beyond_their_ends(program):
    """Same arm and LEDs, a point at azimuth -20, elevation 46.3.  The
    climb's first shell put the light 10 degrees off in azimuth; the last
    azimuth sweep (+-3 degrees) found its peak at its start twice and
    could move no further, and the hand ended 0.86 in off.  Now the last
    sweeps may be moved, while they see light, as far as the first
    shell's could have been off, and a peak located within SWEDGEDEG of a
    sweep's end counts as at the end."""
    run = search_at(program, "worn", 505, shell_point(-20.0, 46.3), leds={"intensity_cd": 10.0})
    assert run.verdict.success, run.verdict.text()


def phases(run) -> list[str]:
    """The phases the status line showed, in order, each once per spell."""
    shown = []
    for match in re.finditer(r"Phase: (.*?)\s+Elapsed", run.transcript):
        phase = match.group(1).strip()
        if phase != "sweeping" and (not shown or shown[-1] != phase):
            shown.append(phase)
    return shown


def test_a_bright_row_whose_rise_is_only_drift_gets_no_elevation_sweep(program):
    """Bright lab, a point at azimuth -45, elevation 60, which only the
    third row sees.  The second row's light rose and fell with the room's
    drift; the second look found no bump in it, but the rise alone still
    counted, and an elevation sweep there cost 11.6 s.  Now the second
    look decides."""
    run = search_at(program, "bright-flicker", 305, shell_point(-45.0, 60.0))
    assert run.verdict.success, run.verdict.text()
    shown = phases(run)
    assert "first light: to row 3" in shown
    assert shown.count("first light: elevation sweep") == 1


def test_a_lamp_switched_on_during_the_first_row_is_not_taken_for_the_leds(program):
    """On the worn bench a desk lamp comes on 15 s into the run, as the
    first row passes azimuth -18; the point, at azimuth -61 and elevation 1,
    shows in that row only as a bump of some 25 counts.  The lamp's step,
    with the room light drifting down after it, stood out more than that,
    and the search spent all three rows elsewhere and gave up.  With the
    step taken out of the row (SEEKER.SkRemoveSteps) the bump is the peak
    and the first row's elevation sweep finds the point."""
    run = search_at(program, "worn", 23, [8.4273, -15.3338, 8.0025])
    assert run.verdict.success, run.verdict.text()
    assert "to row 2" not in run.transcript


def _led_patterns(run) -> list[int]:
    """The port C patterns the LEDs were switched to, in order, repeats dropped."""
    patterns: list[int] = []
    for _, lit in run.bench.optics.led_history:
        value = sum(bit for bit, on in zip((128, 64, 32, 16), lit) if on)
        if not patterns or patterns[-1] != value:
            patterns.append(value)
    return patterns


def test_uneven_leds_and_a_dead_one_do_not_pull_the_hand_off_the_point(program):
    """LEDs 30 % apart in brightness and LED 3 (the one below the point)
    dead: with all four lit the brightest spot on the last shell sits
    towards the bright ones, and the hand ended 0.19 in from the point.
    The last azimuth sweep lights LEDs 1 and 3, the last elevation sweep
    LEDs 2 and 4; each pair lies on a line through the point across its
    sweep, so the peak is on the point however the two differ (a pair with
    a dead LED is one LED on that line)."""
    run = search_at(program, "nominal", 2, shell_point(-40.0, 5.0),
                    leds={"intensity_spread": 0.3, "dead": [3]})
    assert run.verdict.success, run.verdict.text()
    assert run.verdict.hand_error_in < 0.1
    patterns = _led_patterns(run)
    assert patterns[patterns.index(160) + 1] == 80, patterns


def test_a_pair_that_shows_no_light_gets_its_sweep_again_with_all_leds(program):
    """With LEDs 1 and 3 both dead the last azimuth sweep sees only the
    room: it is repeated with all four lit, and the search still ends on
    the point."""
    run = search_at(program, "nominal", 1, shell_point(20.0, 18.8), leds={"dead": [1, 3]})
    assert run.verdict.success, run.verdict.text()
    patterns = _led_patterns(run)
    assert patterns[patterns.index(160):patterns.index(160) + 3] == [160, 240, 80], patterns


def test_a_pair_with_a_dead_led_is_asked_only_for_its_share_of_the_light(program):
    """Worn bench, the second bench set's point at azimuth -61.2, elevation
    1.1 (its seeds).  LED 3 dies 25 s into every worn run, so the last
    azimuth sweep's pair (LEDs 1 and 3) is LED 1 alone; here it also ran 2
    degrees below the point, and its rise of 15 counts fell short of the
    19 asked of all four LEDs.  The sweep went again with all four, whose
    uneven LEDs beside the point pulled its peak 0.4 degrees aside: the
    hand ended 0.29 in from the point (0.16-0.21 in since, the aged
    cell's lag the rest).  A pair is asked for its share of MINSIGNAL
    (two LEDs of four: half), and the elevation sweep's pair follows it
    directly."""
    run = operator_search(load_profile("worn").with_overrides({"seeds": {"master": 23, "target": 7001}}),
                          program=program)
    assert run.verdict.success, run.verdict.text()
    patterns = _led_patterns(run)
    assert patterns[patterns.index(160) + 1] == 80, patterns


def test_a_last_sweep_starting_where_the_cell_still_glows_is_not_moved(program):
    """Worn bench (its aged cell forgets light in 0.5 s), the README set's
    point at azimuth 60, elevation 46.3 (its seed).  The move to the last
    azimuth sweep's start crosses the light, so the cell still glows
    there: the sweep's readings fell for 0.1 s before the light rose to
    its top 0.9 degrees inside, and that top stood only 4 counts above
    the first reading.  The sweep was moved and swept again (1.1 s).  The
    top is now measured from the lowest reading before it, so the one
    azimuth sweep on the last shell is kept."""
    run = search_at(program, "worn", 12, shell_point(60.0, 46.3))
    assert run.verdict.success, run.verdict.text()
    fine = [steps for speed, steps in step_commands(run)
            if speed == 220 and steps[0] > 0 and not any(steps[1:])]
    assert len(fine) == 1, fine


def test_a_climb_sweep_that_starts_past_the_peak_is_moved(program):
    """Worn bench: first light put this point 20 degrees off, so the 13 in
    sweep started 8 degrees past the peak, on its far flank, and fell from
    its first reading.  Noise put its top 4 readings in, which counted as
    inside, and the search ended 1.3 in from the point.  A top must also
    stand 10 counts above the sweep's first and last readings; the sweep
    is then moved towards its start and finds the point."""
    run = search_at(program, "worn", 12, [10.260761739219264, -6.411635538081965, 20.32348441916936])
    assert run.verdict.success, run.verdict.text()


def test_a_lamp_switched_on_during_an_elevation_sweep_does_not_end_it(program):
    """Bright room: the desk lamp comes on just as first light's elevation
    sweep starts down from above the point.  The lamp is a rise, and the
    room light then falls as the hand tilts towards the darker table: a
    rise and a fall that stopped the sweep early, above the point, and the
    search gave up after three rows.  The early stop now looks at the
    readings with the lamp's step taken out, so the sweep goes on down to
    the point."""
    run = search_at(program, "bright-flicker", 22, [15.37920983620324, -8.318094210552411, 8.41431159489958])
    assert run.verdict.success, run.verdict.text()
    assert "to row 2" not in run.transcript


def test_a_lamp_switched_on_as_the_sweep_from_the_top_begins_gets_the_sweep_again(program):
    """Bright room, a point at azimuth -53.3, elevation -8.7 (the third
    bench set's, master seed 11).  The desk lamp comes on 18 readings into
    first light's elevation sweep from above ELMAX: the light jumps by
    about 115 counts within 12 readings, then falls slowly as the hand
    tilts from the ceiling.  A step so early cannot be taken out (that
    needs 36 readings before it), so its top, at elevation 60, was taken
    for the LEDs' peak; the climb found nothing there and the search went
    on to a second row (46.8 s).  Such a sweep is now swept again, in the
    lamp's light."""
    run = search_at(program, "bright-flicker", 11, [10.330035373911727, -13.875645549647636, 5.032958301371843])
    assert run.verdict.success, run.verdict.text()
    assert "to row 2" not in run.transcript


def test_a_row_that_stops_on_a_rise_it_does_not_keep_sweeps_on_to_its_end(program):
    """Bright room, a point at azimuth 55, elevation 60 (the high set's,
    master seed 319).  The first row stopped at azimuth 70 once a rise had
    fallen back, and its peak tests did not keep that rise (in a bright
    room a small one is left to the detrended second look); the search
    then went straight on to the second row, and the row's azimuths 70 to
    88 were never swept.  The row now goes on from where it stopped.  (The
    point lies 40 degrees above that row, and the third row finds it.)"""
    run = search_at(program, "bright-flicker", 319, shell_point(55.0, 60.0))
    assert run.verdict.success, run.verdict.text()
    first_row_ends = [math.degrees(math.atan2(y, x)) for x, y, z in move_end_tips(run)
                      if abs(math.degrees(math.atan2(z - SHOULDER_HEIGHT, math.hypot(x, y))) - 20.0) < 1.5]
    assert max(first_row_ends) > 85.0


def test_row_1_is_swept_after_all_when_the_move_from_home_that_stood_for_it_misled(program):
    """Dim bench, a point at azimuth -27.8, elevation 7.3 (master seed 2052).
    The move from home passed it while the hand was still rising from the
    table, and the light it read peaked 26 degrees further round (azimuth
    -54), where the look and both elevation sweeps saw nothing.  The move
    had stood for row 1, so the search went on to the low row, which found
    the point 47 s in.  Row 1 is now swept after all, and finds it."""
    run = search_at(program, "dim", 2052, shell_point(-27.8, 7.3))
    assert run.verdict.success, run.verdict.text()
    shown = phases(run)
    assert shown.count("first light: to row 1") == 2
    assert "first light: azimuth sweep 1" in shown
    assert "first light: to row 2" not in shown


def test_a_rise_near_the_end_of_a_bright_row_is_kept(program):
    """Worn bench, a point at azimuth -74, elevation 5.7: the first row's
    rise there lies within 25 degrees of the row's start, where the
    detrended second look has no window.  In a bright room the second
    look decides a row whose rise drift could have made, but it cannot
    judge a rise it cannot see; taking its peak elsewhere sent every
    elevation sweep to the wrong place and the search parked after
    three rows."""
    run = operator_search(load_profile("worn").with_overrides({
        "seeds": {"master": 20, "target": 11000}}), program=program)
    assert abs(run.verdict.target_azimuth_deg + 74.0) < 0.1
    assert run.verdict.success, run.verdict.text()


def test_a_point_near_the_top_corner_found_by_the_high_row(program):
    """Bright room, a point at azimuth 78.9, elevation 58.6: only the
    third, highest row sees it.  Its elevation sweep used to start 5
    degrees above ELMAX, within the bump's half width, so the light
    showed barely a rise (14 counts, under the 20 needed) before falling
    with the room light, and the search parked with "no light found".
    After the high row the sweep starts 10 degrees above ELMAX."""
    run = operator_search(load_profile("bright-flicker").with_overrides({
        "seeds": {"master": 23, "target": 11003}}), program=program)
    assert abs(run.verdict.target_elevation_deg - 58.6) < 0.1
    assert "to row 3" in run.transcript
    assert run.verdict.success, run.verdict.text()


def test_light_rising_to_the_far_end_of_a_row_is_taken_for_the_point(program):
    """Lit lab, a point at azimuth 78.9, elevation 58.6: 39 degrees above
    the first row, near its far end.  The row's light rose by about 35
    counts over its last 60 degrees and the row ended before it fell
    back, so no reading was prominent, and the search went on with two
    more rows (51 s).  In a room that is not bright, light rising steeply
    to a row's end is the point's bump cut off by the end: the elevation
    sweep goes there at once."""
    run = operator_search(load_profile("nominal").with_overrides({
        "seeds": {"master": 23, "target": 11003}}), program=program)
    assert abs(run.verdict.target_azimuth_deg - 78.9) < 0.1
    assert abs(run.verdict.target_elevation_deg - 58.6) < 0.1
    assert "to row 2" not in run.transcript
    assert run.verdict.success, run.verdict.text()


def test_light_falling_from_the_start_of_a_row_is_taken_for_the_point(program):
    """The same point mirrored to azimuth -78.9, at the first row's start:
    the row's light falls from its first readings and never rose before
    them, so nothing was prominent there either (58 s, three rows)."""
    run = search_at(program, "nominal", 23, [1.7553514807655186, -8.947101267903014, 22.61713895231823])
    assert "to row 2" not in run.transcript
    assert run.verdict.success, run.verdict.text()


def test_an_elevation_sweep_starting_just_above_the_point_keeps_its_rise(program):
    """Lit lab, a point at azimuth 65, elevation 58, near ELMAX.  The
    elevation sweep after the first row started 7 degrees above it, read
    flat while the arm got going, then climbed into the LEDs' bump so
    steeply (80 counts in a quarter of a second) that the rise passed for
    a lamp switched on and was taken out; nothing was left, and the search
    needed two more rows (62 s).  A rise that fell back is now kept when
    taking the steps out leaves nothing."""
    run = search_at(program, "nominal", 127, [3.9191872704800805, 8.4047242243175, 22.520841682737455])
    assert "to row 2" not in run.transcript
    assert run.verdict.success, run.verdict.text()


def farthest_azimuth(run) -> float:
    """The largest azimuth (degrees) the hand reached at the end of any move."""
    return max(math.degrees(math.atan2(y, x)) for x, y, _ in move_end_tips(run))


def test_a_row_whose_light_only_falls_after_the_move_passed_the_point_stops(program):
    """Dim room, a point at azimuth -72, elevation -5.  The move from home
    to the first row's start (azimuth -88) passed 8 degrees from it: the
    light rose by about 950 counts and had fallen by a third when the move
    ended, short of the 40 % that lets the move stand for the row.  The
    slow cell still glowed as the row began, so the row's light only fell
    from its start, nothing in it could rise and fall, and it ran on to
    azimuth 88 before the hand came all the way back (42 s).  Such a row
    now stops once its light has fallen by MINSIGNAL, and the move's peak
    is the row's."""
    run = search_at(program, "dim", 108, [5.387219099789965, -16.580155534579664, 6.154774501915982])
    assert run.verdict.success, run.verdict.text()
    assert farthest_azimuth(run) < 0.0


def test_a_faint_row_in_the_lit_lab_stops_once_its_rise_is_passed(program):
    """Lit lab, a point at azimuth -70, elevation 55, 35 degrees above the
    first row.  Its bump on the row is faint (a quarter of MINSIGNAL to
    MINSIGNAL), never the MINSIGNAL an early stop needed, so the row ran on
    to azimuth 88 and the hand came back 158 degrees (31 s).  In a room
    that is not bright the light along a row is steady, and a faint rise
    that has fallen back now stops the row (16 s)."""
    run = search_at(program, "nominal", 301, shell_point(-70.0, 55.0))
    assert run.verdict.success, run.verdict.text()
    assert farthest_azimuth(run) < 0.0
    assert "to row 2" not in run.transcript


def test_an_elevation_sweep_that_began_on_the_bump_is_swept_again_from_higher(program):
    """Lit lab with reflections, a point at azimuth 5, elevation 60 (ELMAX).
    The elevation sweep after a faint first row starts 5 degrees above
    ELMAX; there the bump on the 13 in shell (7 degrees wide at half
    height) shows no rise, only a fall of 150 counts over the first 12
    degrees.  With the faint row's stop (the test above) the search then
    went on to two more rows (57 s).  Such a sweep is now swept again
    from 10 degrees above ELMAX.  (Which seeds start the sweep on the
    bump depends on where the row stopped: seed 311 did until the rows'
    segments grew from 12 to 18 degrees, seed 301 does now.)"""
    run = search_at(program, "reflection", 301, shell_point(5.0, 60.0))
    assert run.verdict.success, run.verdict.text()
    assert highest_elevation(run) > 67.0
    assert "to row 2" not in run.transcript


def test_a_lamp_switched_on_after_the_rows_peak_does_not_keep_the_row_going(program):
    """Worn bench, a point at azimuth -20, elevation 18.8, on the first
    row.  The row's light rose 160 counts at the point and was falling
    when the room's lamp came on (the scenario switches it at 15 s, as the
    row passed azimuth 3).  Every reading after that stood above the
    LEDs' peak, so the light never fell back from its top, and the row ran
    on to azimuth 88 before the hand came back (41 s).  The row now sees
    that its top is a step's, measures the light under the step, and stops
    once that has fallen back."""
    run = search_at(program, "worn", 5, [15.56913295240033, -5.666700968006799, 13.31387959133606])
    assert run.verdict.success, run.verdict.text()
    assert farthest_azimuth(run) < 30.0


def test_a_bright_row_stops_once_its_faint_bump_is_passed(program):
    """Bright lab, a point at azimuth -60, elevation -8.7, 28 degrees below
    the first row.  There it adds a bump of about 20 counts to 50 lux of
    drifting room light, never the MINSIGNAL an early stop needs, so the
    row ran on to azimuth 88, and the hand came back 148 degrees (34 s).
    The second look now goes along with a bright row, which stops once a
    bump of MINSIGNAL / 4 has been passed."""
    run = search_at(program, "bright-flicker", 1, [8.649323242972885, -14.981067307915442, 5.032958301371843])
    assert run.verdict.success, run.verdict.text()
    assert farthest_azimuth(run) < 0.0
    assert "to row 2" not in run.transcript


def test_a_climb_sweep_that_falls_from_its_start_is_moved_back(program):
    """Worn bench, a point at azimuth 53.3, elevation -8.7: first light's
    estimate was 12 degrees too far, so the first climb sweep started on
    the peak and only fell.  Nothing stood out, and the sweep was moved
    to its largest rise, a blip of noise near its far end: further away.
    After two such moves the search took the point for a false light and
    went on with a second row (70 s).  A sweep whose readings never rise
    above its first is now moved back to its start, and the first shell
    confirms the light."""
    run = search_at(program, "worn", 17, [10.330035373911723, 13.875645549647638, 5.032958301371843])
    assert run.verdict.success, run.verdict.text()
    assert "to row 2" not in run.transcript


def step_commands(run):
    """The @STEP commands the robot received: (speed code, [J1 .. J6])."""
    out = []
    for entry in run.bench.robot.trace:
        if entry.kind == "command" and entry.text.startswith("@STEP"):
            numbers = [int(n) for n in entry.text[5:].split(",")]
            out.append((numbers[0], numbers[1:]))
    return out


def test_a_loaded_arm_lifts_with_the_base_then_turns_the_base_alone(program):
    """With 8 oz in the hand (slip-balk) the shoulder's no-slip rate is
    about half the base's.  One @STEP runs every motor at one rate, so the
    move from home to the first row's start (the base turning 88 degrees)
    goes as two: base and lift together until the lift is done, then the
    base alone at full speed.  Without a load it stays one @STEP."""
    loaded = step_commands(search_at(program, "slip-balk", 3, shell_point(20.0, 18.8)))
    (sp1, first), (sp2, second) = loaded[0], loaded[1]
    assert abs(first[0]) == max(abs(j) for j in first[1:])
    assert second[1:] == [0, 0, 0, 0, 0] and second[0] * first[0] > 0
    assert abs(first[0] + second[0]) == 1728
    assert sp2 > sp1
    unloaded = step_commands(search_at(program, "nominal", 3, shell_point(20.0, 18.8)))
    assert unloaded[0][1][0] == -1728 and unloaded[1][1][1:] == [0, 0, 0, 0, 0]
    assert unloaded[1][1][0] > 0


def test_a_reading_lasts_one_flicker_period_during_the_sweeps(program):
    """Each reading averages the conversions the self-test counted for one
    period of the room's 120 Hz flicker.  The self-test must time them with
    the loop the sweeps read with: timed with a TIMER call after every
    conversion, the count made a reading last only four fifths of a period,
    and a fifth of the flicker stayed in every reading."""
    run = operator_search(load_profile("bright-flicker").with_overrides(
        {"seeds": {"master": 3}, "target": {"placement": "explicit", "point": shell_point(30.0, 20.0)}}),
        program=program, max_time=12.0)
    per_block = int(re.search(r"(\d+) averaged per flicker period", run.transcript).group(1))
    times = [c[0] for c in run.bench.trace.conversions if c[0] > 6.0]
    gaps = sorted(b - a for a, b in zip(times, times[1:]))
    pause = 2.5 * gaps[3 * len(gaps) // 4]
    # Readings are the runs of conversions between the longer pauses of the
    # sweep's loop (the robot's acknowledgment is polled after every one).
    # Reading the result's low byte starts the next conversion, so a
    # reading of N conversions shows as 2 N.
    readings, run_of = [], [times[0]]
    for a, b in zip(times, times[1:]):
        if b - a > pause:
            readings.append(run_of)
            run_of = []
        run_of.append(b)
    full = [r for r in readings[1:] if len(r) == 2 * per_block]
    assert len(full) > 200
    lasts = sorted((r[-1] - r[0]) * len(r) / (len(r) - 1) for r in full)
    assert lasts[len(lasts) // 2] == pytest.approx(1.0 / 120.0, rel=0.03)
