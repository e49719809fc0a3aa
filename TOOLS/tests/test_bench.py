"""The assembled bench: wiring, determinism, trace and verdict."""

import dataclasses
import json
import math
import typing

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from labbench import kinematics
from labbench.bench import Bench
from labbench.scenario import ScenarioError, load_profile, parameter_sections
from qbasic.host import SerialSettings

LINE = SerialSettings(baud=9600, parity="N", data_bits=8, stop_bits=1)
CHAR = LINE.char_time
POINT = (15.16, 0.0, 16.43)           # 30 degrees up, straight ahead, on the reach sphere

# An arm that does exactly what it is told: the verdict case must not depend on luck.
EXACT_ARM = {"mechanics": {"slip_rate": [0.0] * 6, "backlash": [0.0] * 6, "balk_jitter": 0.0}}


def bench_for(profile="nominal", **tables):
    overrides = {"target": {"placement": "explicit", "point": list(POINT)}}
    overrides.update(tables)
    return Bench(load_profile(profile, overrides))


def command(bench, text, t):
    """Send one command line at ``t``; return (acknowledgment, time it fully arrived)."""
    bench.robot.from_pc((text + "\r").encode("latin-1"), t, CHAR)
    reply = b""
    now = t
    while not reply.endswith(b"\r"):
        now = bench.robot.next_to_pc(now)
        assert now is not None, f"no answer to {text!r}"
        reply += bench.robot.to_pc(now)
    return reply.decode("latin-1").strip(), now


def registers_for(x, y, z, pitch_deg):
    return kinematics.cartesian_to_registers(x, y, z, math.radians(pitch_deg), 0.0,
                                             cartesian_roll=False)


def move_to(bench, xyz, pitch_deg, t, registers_now=(0, 0, 0, 0, 0), speed=230):
    """@STEP from the registers ``registers_now`` to a Cartesian pose, the hand
    keeping its opening (J6 follows the elbow, as the handout's listing does)."""
    target = registers_for(*xyz, pitch_deg)
    delta = [target[i] - registers_now[i] for i in range(5)]
    ack, t_ack = command(bench, "@STEP {},{},{},{},{},{},{}".format(speed, *delta, delta[2]), t)
    return ack, t_ack, target


def read_converter(card, t):
    """Appendix C: clearing read, wait while busy, 256 * INP(771) + INP(770)."""
    card.inp(770, t)
    t += 30e-6
    while card.inp(768, t) < 128:
        t += 5e-6
    return 256 * card.inp(771, t) + card.inp(770, t)


def leds(card, value, t):
    card.out(775, 147, t)
    card.out(774, value, t)


def test_bench_exposes_the_parts_the_host_needs():
    bench = bench_for()
    assert list(bench.card_ports) == list(range(768, 784))
    assert callable(bench.card.inp) and callable(bench.card.out)
    for name in ("open", "close", "from_pc", "to_pc", "next_to_pc", "modem_status"):
        assert callable(getattr(bench.robot, name))
    assert bench.target.point == POINT


def test_readings_rise_when_the_hand_faces_the_lit_leds():
    bench = bench_for()
    bench.robot.open(LINE, 0.0)
    # Retract along the point's radius to 12 in from the shoulder, pointing at it.
    elevation = math.radians(30.0)
    close = (12.0 * math.cos(elevation), 0.0, 7.68 + 12.0 * math.sin(elevation))
    ack, t, _ = move_to(bench, close, 30.0, 0.01)
    assert ack == "1"
    t += 1.0                                           # let the cell settle
    leds(bench.card, 0, t)
    dark = read_converter(bench.card, t + 1.0)
    leds(bench.card, 240, t + 1.0)
    lit = read_converter(bench.card, t + 1.5)
    assert lit > dark + 200


def test_led_switching_shows_up_through_the_lag():
    bench = bench_for()
    bench.robot.open(LINE, 0.0)
    elevation = math.radians(30.0)
    close = (10.0 * math.cos(elevation), 0.0, 7.68 + 10.0 * math.sin(elevation))
    _, t, _ = move_to(bench, close, 30.0, 0.01)
    t += 1.0
    leds(bench.card, 0, t)
    dark = read_converter(bench.card, t + 1.0)
    leds(bench.card, 240, t + 1.0)
    just_on = read_converter(bench.card, t + 1.005)
    settled = read_converter(bench.card, t + 1.5)
    leds(bench.card, 0, t + 1.5)
    just_off = read_converter(bench.card, t + 1.505)
    step = settled - dark
    assert step > 200 and just_on < settled          # still rising 5 ms after switching on
    rose = (just_on - dark) / step
    fell = (settled - just_off) / step
    assert 0.0 < fell < rose                          # falling is slower than rising


def run_script(bench):
    """A fixed session: a move, LEDs, and readings while the arm moves."""
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,-400,300,-200,100,100,-200\r", 0.01, CHAR)
    leds(bench.card, 128, 0.02)
    readings = [read_converter(bench.card, 0.05 + 0.01 * i) for i in range(200)]
    return readings, bench.trace.to_dict()


def test_same_seed_same_run():
    first = run_script(bench_for("worn"))
    second = run_script(bench_for("worn"))
    assert first == second
    assert len(set(first[0])) > 10                    # the readings do change while moving


def test_master_seed_moves_a_drawn_point():
    a = Bench(load_profile("nominal", {"seeds": {"master": 11}}))
    b = Bench(load_profile("nominal", {"seeds": {"master": 12}}))
    assert a.target.point != b.target.point
    assert abs(math.dist(a.target.point, (0.0, 0.0, 7.68)) - 17.5) < 1e-9


def test_trace_is_json_and_records_what_happened():
    bench = bench_for()
    _, trace = run_script(bench)
    text = json.dumps(trace)
    assert len(trace["conversions"]["code"]) == 200 + 200   # each reading: clearing read + final read
    assert trace["leds"][-1]["lit"] == [1]
    assert any(entry["kind"] == "move" for entry in trace["robot"])
    assert len(trace["poses"]["t"]) >= 3
    assert "tip_in" in text


def test_verdict_on_a_scripted_search():
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    ack, t, registers = move_to(bench, (10.0, 0.0, 10.0), 0.0, 0.01)  # somewhere to start from
    start = t + 0.5                                    # the student presses the start key
    ack, t_ack, _ = move_to(bench, POINT, 30.0, start, registers)
    assert ack == "1"
    arrival = bench.robot.last_arrival_time()
    verdict = bench.verdict(claimed_xyz=(15.1, 0.05, 16.4), claimed_seconds=arrival - start + 0.05,
                            search_start=start)
    assert verdict.success, verdict.text()
    assert verdict.target_in == list(POINT)
    assert verdict.hand_error_in < 0.05
    assert verdict.bench_seconds == pytest.approx(arrival - start)
    assert 0.0 < verdict.direct_move_s <= verdict.bench_seconds
    json.loads(verdict.to_json())
    assert "SUCCESS" in verdict.text()

    off = bench.verdict(claimed_xyz=(15.6, 0.0, 16.43), claimed_seconds=arrival - start + 0.2,
                        search_start=start)
    assert not off.success
    assert any("claimed point" in f for f in off.failures)
    assert any("claimed time" in f for f in off.failures)
    assert "NOT A SUCCESS" in off.text()


def test_verdict_counts_robot_violations():
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,500\r", 0.01, CHAR)
    bench.robot.from_pc(b"@STEP 230,-500\r", 0.03, CHAR)     # did not wait for the first ack
    bench.robot.from_pc(b"@FLY\r", 0.05, CHAR)               # answered 0
    verdict = bench.verdict(claimed_xyz=POINT, claimed_seconds=1.0, search_start=0.0)
    assert not verdict.success
    assert len(verdict.violations) >= 2
    assert all(v["source"] == "robot" for v in verdict.violations)


def test_verdict_lists_acknowledgments_the_program_never_read():
    # Appendix A: "Your computer program should read this acknowledgment for
    # every command given".  Commands spaced so that each waits out the
    # previous motion, but whose answers are never taken, are still a violation.
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,50\r", 0.0, CHAR)
    bench.robot.from_pc(b"@STEP 230,-50\r", 2.0, CHAR)
    unread = [v["text"] for v in bench.verdict(end_time=4.0).violations if "answer" in v["text"]]
    assert unread == ["answer '1' to '@STEP 230,50' reached the PC and was never read by the program",
                      "answer '1' to '@STEP 230,-50' reached the PC and was never read by the program"]
    assert bench.robot.to_pc(4.0) == b"1\r1\r"     # the PC takes them at last
    assert not [v for v in bench.verdict(end_time=4.0).violations if "answer" in v["text"]]


def test_a_run_that_ends_during_a_move_did_not_wait_for_its_answer():
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,500\r", 0.0, CHAR)         # about 2.4 s of motion
    unread = [v["text"] for v in bench.verdict(end_time=1.0).violations if "answer" in v["text"]]
    assert unread == ["answer '1' to '@STEP 230,500' was still to come when the port closed or "
                      "the run stopped"]


def test_a_read_report_left_on_the_line_is_unread():
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    assert command(bench, "@READ", 0.0)[0] == "1"   # INPUT #1, ST and no more
    unread = [v["text"] for v in bench.verdict().violations if "answer" in v["text"]]
    assert unread == ["answer '0,0,0,0,0,0,0' to '@READ' reached the PC and was never read by "
                      "the program"]


def test_answers_lost_at_close_are_unread_and_a_reopened_port_starts_clean():
    bench = bench_for(**EXACT_ARM)
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,50\r", 0.0, CHAR)
    bench.robot.close(0.05)                          # closed while the arm still moves
    bench.robot.open(LINE, 2.0)
    ack, _ = command(bench, "@STEP 230,-50", 2.0)
    assert ack == "1"
    unread = [v["text"] for v in bench.verdict().violations if "answer" in v["text"]]
    assert unread == ["answer '1' to '@STEP 230,50' was still to come when the port closed or "
                      "the run stopped"]


def test_hand_carrying_the_leds():
    bench = bench_for(target={"placement": "explicit", "point": list(POINT), "hand_carries": "leds"})
    bench.robot.open(LINE, 0.0)
    elevation = math.radians(30.0)
    close = (12.0 * math.cos(elevation), 0.0, 7.68 + 12.0 * math.sin(elevation))
    move_to(bench, close, 30.0, 0.01)
    leds(bench.card, 0, 5.0)
    dark = read_converter(bench.card, 6.0)
    leds(bench.card, 240, 6.0)
    lit = read_converter(bench.card, 6.5)
    assert lit > dark + 200


def test_scripted_events_reach_their_parts():
    scenario = load_profile("nominal", {"events": [
        {"t": 1.0, "kind": "pc_key", "keys": "y\r\0H"},
        {"t": 2.0, "kind": "dead_led", "led": 1},
        {"t": 3.0, "kind": "room_light", "lux": 50.0},
    ]})
    bench = Bench(scenario)
    assert bench.keyboard_script == [(1.0, "y"), (1.0, "\r"), (1.0, "\0H")]
    leds(bench.card, 128, 0.5)
    before = bench.optics.ambient(2.9, (1.0, 0.0, 0.0))
    after = bench.optics.ambient(3.1, (1.0, 0.0, 0.0))
    assert after > before + 40.0
    assert bench.optics.edges(0.0, 4.0) == [0.5, 2.0, 3.0]


# ---------------------------------------------------------------------------
# Hostile scenario values: a clear ScenarioError or a bench that works.
# ---------------------------------------------------------------------------

_NUMBERS = st.one_of(st.sampled_from([0, -1, 1e-9, 1e9, 255, 256, 0.5]),
                     st.floats(min_value=-1e6, max_value=1e6, allow_nan=False))


def _value_for(annotation):
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is typing.Literal:
        return st.sampled_from(list(args) + ["nonsense"])
    if origin is tuple:
        if len(args) == 2 and args[1] is Ellipsis:
            return st.lists(_value_for(args[0]), max_size=4)
        return st.tuples(*[_value_for(a) for a in args]).map(list)
    if annotation is bool:
        return st.booleans()
    if annotation is int:
        return st.integers(min_value=-10, max_value=100000)
    if annotation is float:
        return _NUMBERS
    return st.text(max_size=3)


# The arm's geometry is left out: kinematics.ArmGeometry has no validate() yet,
# and link lengths or step scales near zero overflow the forward solution.
_FUZZED_TABLES = sorted(set(parameter_sections()) - {"geometry"})


@st.composite
def _override(draw):
    table = draw(st.sampled_from(_FUZZED_TABLES))
    cls = parameter_sections()[table]
    hints = typing.get_type_hints(cls)
    name = draw(st.sampled_from([f.name for f in dataclasses.fields(cls)]))
    return {table: {name: draw(_value_for(hints[name]))}}


def _float_fields():
    for table in _FUZZED_TABLES:
        cls = parameter_sections()[table]
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            if hints[f.name] is float:
                yield table, f.name


@pytest.mark.parametrize("table, name", list(_float_fields()))
@pytest.mark.parametrize("value", [1e300, 1e-300])
def test_extreme_numbers_give_a_clear_error_or_moves_that_take_time(table, name, value):
    # Found this way: a 1e308 ramp time rounded every move to zero seconds, and
    # a 1e300 in LED or cell size overflowed the optics with a traceback.
    try:
        bench = Bench(load_profile("nominal", {table: {name: value}}))
    except ScenarioError as error:
        assert name in str(error)
        return
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 200,100,-100\r", 0.0, CHAR)
    assert bench.robot.next_to_pc(0.0) > 100 / 300.0     # 100 half-steps at sp 200: 144/s at most
    leds(bench.card, 240, 0.02)
    assert 0 <= read_converter(bench.card, 1.0) <= 4095
    bench.verdict().text()


_GEOMETRY_EXTREMES = (
    [{k: v} for k in ("shoulder_height", "upper_arm", "forearm", "hand_length", "hand_steps_per_inch")
     for v in (1e300, 1e-300)]
    + [{"steps_per_radian": [v] * 5} for v in (1e300, 1e-300, -1e300)]
    + [{"home_offsets": [v] * 5} for v in (1e300, -1e300)])


@pytest.mark.parametrize("geometry", _GEOMETRY_EXTREMES)
def test_extreme_geometry_gives_a_clear_error_or_a_working_bench(geometry):
    # Found this way: 1e300 half-steps per radian divided by zero in the verdict.
    try:
        bench = Bench(load_profile("nominal", {"geometry": geometry}))
    except ScenarioError as error:
        assert str(error)
        return
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 200,100,-100\r", 0.0, CHAR)
    assert bench.robot.next_to_pc(0.0) is not None
    read_converter(bench.card, 1.0)
    bench.verdict().text()


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(_override())
def test_hostile_values_give_a_clear_error_or_a_working_bench(override):
    try:
        bench = Bench(load_profile("nominal", override))
    except ScenarioError as error:
        assert str(error)
        return
    bench.robot.open(LINE, 0.0)
    bench.robot.from_pc(b"@STEP 230,100,-100,50,20,20,50\r", 0.01, CHAR)
    leds(bench.card, 240, 0.02)
    for i in range(5):
        read_converter(bench.card, 0.05 + 0.3 * i)
    bench.robot.to_pc(5.0)
    bench.verdict(claimed_xyz=bench.target.point, claimed_seconds=1.0, search_start=0.0).text()


def test_verdict_says_how_far_the_registers_are_from_the_true_hand():
    """On a healthy arm the registers know where the hand is; an arm started
    off its home pose does not, whatever a program does (open loop)."""
    healthy = bench_for("nominal")
    healthy.robot.open(SerialSettings(9600, "N", 8, 1), 0.0)
    ack, t = command(healthy, "@STEP 230,400,-300,-200", 0.01)
    assert ack == "1"
    v = healthy.verdict(search_start=0.0, end_time=t)
    # Only the nominal arm's few half-steps of backlash, taken up on the first move.
    assert v.register_error_in is not None and v.register_error_in < 0.1
    assert "Its registers said" in v.text()

    off_home = bench_for("nominal", mechanics={"start_offset": [20.0, -24.0, 16.0, 0.0, 0.0, 0.0]})
    off_home.robot.open(SerialSettings(9600, "N", 8, 1), 0.0)
    ack, t = command(off_home, "@STEP 230,400,-300,-200", 0.01)
    v = off_home.verdict(search_start=0.0, end_time=t)
    # 24 half-steps of shoulder alone are about 0.02 rad: a quarter inch at the hand.
    assert v.register_error_in > 0.25


@pytest.mark.parametrize("override", [
    # Found by the property test above: a subnormal resistance made the
    # converter's counts NaN, a subnormal ramp overflowed the acceleration.
    {"photocell": {"r10_ohm": 2.2250738585072014e-308}},
    {"mechanics": {"ramp_time": 2.2250738585072014e-308}},
])
def test_subnormal_values_are_refused_in_plain_words(override):
    with pytest.raises(ScenarioError, match="must"):
        Bench(load_profile("nominal", override))
