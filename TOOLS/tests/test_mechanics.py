"""The stepper drives: speed formula, no-slip rates, profiles, balking,
backlash, slip, stops, the hand, mid-move poses and the direct-move bound."""

import math
import random
from dataclasses import replace

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from labbench import kinematics
from labbench.mechanics import (Arm, MechanicsParams, Trapezoid, balk_loss, direct_move_time,
                                fastest_code_within, move_duration, no_slip_rate, speed_from_code)

# Every imperfection off: the arm does exactly what it is told.
IDEAL = MechanicsParams(backlash=(0.0,) * 6, slip_rate=(0.0,) * 6, balk_jitter=0.0)
SAFE = speed_from_code(200)          # 144 half-steps/s: below every joint's no-slip rate


def ideal_arm(**changes):
    return Arm(replace(IDEAL, **changes), rng=random.Random(1))


# -- Appendix A's speed figures ----------------------------------------------

@pytest.mark.parametrize("sp, about", [(238, 423.5), (221, 211.8), (183, 100.0)])
def test_speed_formula(sp, about):
    # The handout prints 400, 206 and 99 "steps/sec"; its formula gives these.
    assert speed_from_code(sp) == pytest.approx(1843200 / (256 * abs(sp - 255)))
    assert speed_from_code(sp) == pytest.approx(about, abs=0.05)


def test_speed_code_edges():
    assert speed_from_code(245) == pytest.approx(720.0)
    assert speed_from_code(0) == pytest.approx(28.235, abs=1e-3)
    with pytest.raises(ValueError):
        speed_from_code(255)
    assert fastest_code_within(423.6) == 238
    assert fastest_code_within(10.0) is None
    assert fastest_code_within(1e6) == 245


def test_no_slip_rate_follows_appendix_a_load_figures():
    p = MechanicsParams()
    for oz, sp in ((0.0, 238), (8.0, 221), (16.0, 183)):
        assert no_slip_rate(p, 1, oz) == pytest.approx(speed_from_code(sp), rel=2e-3)
    # The joint table's no-load speeds (rad/s x steps/rad) for base and elbow.
    assert no_slip_rate(p, 0, 0.0) == pytest.approx(0.42 * 1125, rel=1e-3)
    assert no_slip_rate(p, 2, 0.0) == pytest.approx(0.82 * 661.2, rel=1e-3)
    assert no_slip_rate(p, 2, 16.0) == pytest.approx(0.23 * 661.2, rel=1e-2)
    for j in range(6):
        rates = [no_slip_rate(p, j, oz) for oz in (0, 4, 8, 12, 16, 24)]
        assert rates == sorted(rates, reverse=True)


def test_balk_loss_is_zero_below_and_rises_smoothly_above():
    assert balk_loss(400.0, 423.5, 0.5) == 0.0
    losses = [balk_loss(r, 423.5, 0.5) for r in (430, 480, 600, 900)]
    assert losses == sorted(losses) and 0.0 < losses[0] < 0.05 and losses[-1] < 1.0


# -- motion profiles -----------------------------------------------------------

def test_trapezoid_long_move():
    prof = Trapezoid(1000, 400.0, 100.0, 0.1)
    ramp = 0.5 * (100 + 400) * 0.1
    assert prof.duration == pytest.approx(0.2 + (1000 - 2 * ramp) / 400.0)
    assert prof.position(prof.duration) == 1000
    assert prof.position(prof.duration / 2) == pytest.approx(500)
    samples = [prof.position(t * prof.duration / 50) for t in range(51)]
    assert samples == sorted(samples)


def test_trapezoid_short_move_is_a_triangle():
    prof = Trapezoid(10, 400.0, 100.0, 0.1)
    assert prof.peak < 400.0
    assert prof.position(prof.duration) == pytest.approx(10)
    assert prof.duration < 10 / 100.0


def test_no_ramp_runs_at_constant_rate():
    assert Trapezoid(300, 150.0, 100.0, 0.0).duration == pytest.approx(2.0)


# -- an ideal arm ----------------------------------------------------------------

def test_ideal_arm_goes_exactly_where_commanded():
    arm = ideal_arm()
    steps = (300, -200, -150, 80, -60, 150)
    out = arm.move(0.0, steps, SAFE)
    assert out.commanded == pytest.approx(steps)
    assert arm.true_steps(out.end) == pytest.approx(steps)
    assert not out.stopped and arm.violations == []


def test_together_coordination_finishes_all_axes_together():
    arm = ideal_arm()
    out = arm.move(0.0, (400, -100, 0, 0, 0, 0), SAFE)          # shoulder up: clear of the table
    mid = arm.true_steps((out.start + out.end) / 2)
    assert mid[0] == pytest.approx(200, abs=1) and mid[1] == pytest.approx(-50, abs=0.5)
    assert out.end == pytest.approx(move_duration((400, -100), SAFE, IDEAL))


def test_independent_coordination_lets_short_axes_finish_early():
    arm = ideal_arm(coordination="independent")
    out = arm.move(0.0, (400, -100, 0, 0, 0, 0), SAFE)
    short = Trapezoid(100, SAFE, IDEAL.ramp_start_rate, IDEAL.ramp_time).duration
    assert arm.true_steps(short + 0.01)[1] == pytest.approx(-100)
    assert arm.true_steps(short + 0.01)[0] < 400
    assert out.end == pytest.approx(Trapezoid(400, SAFE, 100.0, 0.1).duration)


def test_pose_mid_move_is_where_the_arm_really_is():
    arm = ideal_arm()
    out = arm.move(1.0, (600, 0, 0, 0, 0, 0), SAFE)
    angles = [arm.pose(t).joints[0] for t in (0.5, 1.0, 2.0, 3.0, out.end, out.end + 5)]
    assert angles == sorted(angles)
    assert angles[0] == angles[1] == 0.0
    assert arm.pose(out.end).joints[0] == pytest.approx(600 / 1125)
    prof = Trapezoid(600, SAFE, 100.0, 0.1)
    t = 1.0 + 0.7 * prof.duration
    assert arm.true_steps(t)[0] == pytest.approx(prof.position(0.7 * prof.duration), abs=0.5)


def test_pointing_and_hand_frame_give_the_poses_numbers_to_the_last_bit():
    """The optics ask ``pointing`` (the cell on the hand) or ``hand_frame``
    (the LEDs on the hand) at every reading instead of ``pose``: they must
    give exactly the same numbers, in a move, between moves and after them."""
    arm = Arm(MechanicsParams(), rng=random.Random(3))
    first = arm.move(0.5, (700, -300, 250, 120, -80, 0), SAFE)
    second = arm.move(first.end + 0.3, (-400, 150, -100, 0, 60, 0), speed_from_code(230))
    times = [0.0, 0.2, first.end, first.end + 0.1, second.end, second.end + 2.0]
    times += [0.5 + k * (second.end - 0.5) / 97 for k in range(98)]
    for t in sorted(times):
        pose = arm.pose(t)
        assert arm.pointing(t) == (pose.tip, pose.axis), t
        assert arm.hand_frame(t) == (pose.tip, pose.axis, pose.up), t


def test_stop_cuts_the_move_short():
    arm = ideal_arm()
    out = arm.move(0.0, (0, 0, 0, 500, 500, 0), SAFE, stop_at=1.0)
    assert out.stopped and out.end == pytest.approx(1.0)
    assert 0 < out.commanded[3] < 500
    assert arm.true_steps(5.0)[3] == pytest.approx(out.commanded[3])


# -- imperfections -----------------------------------------------------------------

def test_balking_loses_steps_above_the_no_slip_rate():
    slow = ideal_arm().move(0.0, (0, 800, 0, 0, 0, 0), speed_from_code(236))
    assert slow.commanded[1] == 800
    arm = ideal_arm()
    arm.move(0.0, (0, 800, 0, 0, 0, 0), speed_from_code(245))
    fast_true = arm.true_steps(100.0)[1]
    assert fast_true < 800 * 0.8
    loaded = ideal_arm(payload_oz=8.0)
    loaded.move(0.0, (0, 800, 0, 0, 0, 0), speed_from_code(236))
    assert loaded.true_steps(100.0)[1] < 800


def test_backlash_absorbs_steps_after_a_reversal():
    arm = ideal_arm(backlash=(5.0, 0, 0, 0, 0, 0))
    out = arm.move(0.0, (100, 0, 0, 0, 0, 0), SAFE)         # same direction as calibration
    assert arm.true_steps(out.end)[0] == pytest.approx(100)
    out = arm.move(out.end, (-100, 0, 0, 0, 0, 0), SAFE)    # reversal: 5 lost in the slack
    assert arm.true_steps(out.end)[0] == pytest.approx(5)
    out = arm.move(out.end, (-50, 0, 0, 0, 0, 0), SAFE)     # no reversal: nothing lost
    assert arm.true_steps(out.end)[0] == pytest.approx(-45)


def test_cable_slip_is_seeded():
    params = replace(IDEAL, slip_rate=(0.01,) * 6, slip_size=3.0)

    def run(seed):
        arm = Arm(params, rng=random.Random(seed))
        out = arm.move(0.0, (1000, 0, 0, 0, 0, 0), SAFE)
        return arm.true_steps(out.end)[0]

    assert run(5) == run(5)
    assert run(5) < 1000 and run(6) < 1000
    assert len({run(s) for s in range(6)}) > 1


def test_joints_stall_at_their_stops():
    arm = ideal_arm()
    out = arm.move(0.0, (3000, 0, 0, 0, 0, 0), speed_from_code(230))
    assert out.commanded[0] == 3000
    assert arm.pose(out.end).joints[0] == pytest.approx(90 * kinematics.DEG, abs=1e-6)
    assert any("base" in text for _, text in arm.violations)
    # The elbow limit is relative: theta2 - theta3 <= 149 deg.
    arm = ideal_arm()
    out = arm.move(0.0, (0, -300, 600, 0, 0, 0), SAFE)
    t = arm.pose(out.end).joints
    assert math.degrees(t[1] - t[2]) == pytest.approx(149.0, abs=1e-6)


def test_driving_into_the_table_is_a_violation():
    arm = ideal_arm()
    out = arm.move(0.0, (0, 100, 0, 0, 0, 0), SAFE)      # shoulder down from the calibration pose
    assert any("table" in text for _, text in arm.violations)
    # The table stops the arm: the fingertip rests on it (the calibration pose has
    # it 0.055 in up), the registers still count all 100 commanded half-steps.
    assert out.commanded[1] == pytest.approx(100)
    assert arm.pose(out.end).tip[2] == pytest.approx(0.0, abs=0.002)
    assert arm.true_steps(out.end)[1] < 100
    # Lifting off the table again works at once (no stop in that direction).
    lift = arm.move(out.end, (0, -100, 0, 0, 0, 0), SAFE)
    assert arm.pose(lift.end).tip[2] > 0.5


# -- the hand ----------------------------------------------------------------------

def test_hand_opens_and_closes_until_the_switch():
    arm = ideal_arm()
    out = arm.move(0.0, (0, 0, 0, 0, 0, 371), SAFE)
    assert arm.pose(out.end).grip == pytest.approx(1.0)
    assert not arm.switch_closed(out.end)
    out = arm.move(out.end, (0, 0, 0, 0, 0, -2000), SAFE, until_switch=True)
    assert out.switch_closed and arm.switch_closed(out.end)
    assert out.commanded[5] == pytest.approx(-372, abs=0.01)   # 371 to meet, 1 to trip the switch
    assert arm.pose(out.end).grip == 0.0


def test_object_between_the_fingers_stops_the_close():
    arm = ideal_arm(object_width_in=0.8)
    out = arm.move(0.0, (0, 0, 0, 0, 0, 500), SAFE)          # 1.35 in: wide enough to put it in
    out = arm.move(out.end, (0, 0, 0, 0, 0, -2000), SAFE, until_switch=True)
    assert arm.pose(out.end).grip == pytest.approx(0.8)
    assert 500 + out.commanded[5] == pytest.approx(0.8 * 371 - 1, abs=0.01)


def test_squeezing_as_the_handout_grips_hardest_is_a_note_not_a_violation():
    # Appendix A: after @CLOSE, "an @STEP command could follow to increase
    # gripping force ... about 14 Newtons, achieved with about 200 half-steps".
    arm = ideal_arm(object_width_in=0.8)
    out = arm.move(0.0, (0, 0, 0, 0, 0, 500), SAFE)
    out = arm.move(out.end, (0, 0, 0, 0, 0, -2000), SAFE, until_switch=True)
    out = arm.move(out.end, (0, 0, 0, 0, 0, -300), SAFE)     # past the motor's stall
    assert arm.pose(out.end).grip == pytest.approx(0.8)
    assert arm.violations == []
    assert [text for _, text in arm.notes] == [
        "hand motor stalled at full grip (about 14 N); the rest of its closing steps were lost"]


def test_hand_stalls_fully_open():
    arm = ideal_arm()
    out = arm.move(0.0, (0, 0, 0, 0, 0, 1500), SAFE)
    assert arm.pose(out.end).grip == pytest.approx(3.0)
    assert any("hand" in text for _, text in arm.violations)


def test_elbow_to_hand_coupling():
    arm = ideal_arm(start_grip_in=1.0)
    out = arm.move(0.0, (0, 0, 100, 0, 0, 0), SAFE)           # elbow alone: the grip changes
    assert arm.pose(out.end).grip == pytest.approx(1.0 - 100 / 371)
    out = arm.move(out.end, (0, 0, -100, 0, 0, -100), SAFE)   # J6 = E + 0: the grip stays
    assert arm.pose(out.end).grip == pytest.approx(1.0 - 100 / 371)
    assert arm.violations == []


def test_wrist_differential():
    arm = ideal_arm()
    home = arm.pose(0.0)
    out = arm.move(0.0, (0, 0, 0, -100, 100, 0), SAFE)        # J4 = -R, J5 = +R: roll only
    rolled = arm.pose(out.end)
    p0, _ = kinematics.pitch_roll(home.joints)
    p1, r1 = kinematics.pitch_roll(rolled.joints)
    assert p1 == pytest.approx(p0) and r1 == pytest.approx(-100 / 244.4)


# -- determinism and the direct-move bound ------------------------------------------

def test_same_seed_same_history():
    def history(seed):
        arm = Arm(MechanicsParams(slip_rate=(0.002,) * 6), rng=random.Random(seed))
        t = 0.0
        for steps in ((500, 300, -200, 100, 100, 0), (-400, -300, 250, -50, 60, 250)):
            t = arm.move(t, steps, speed_from_code(242)).end
        return [arm.true_steps(t * i / 20) for i in range(21)]
    assert history(3) == history(3)
    assert history(3) != history(4)


def test_direct_move_time_is_a_no_slip_lower_bound():
    p = MechanicsParams()
    start = kinematics.home_angles()
    end = kinematics.backward(12.0, 4.0, 6.0, -20 * kinematics.DEG, 0.0)
    assert direct_move_time(start, start, p) == 0.0
    bound = direct_move_time(start, end, p)
    steps = [abs(s * (b - a)) for s, a, b in zip(kinematics.ArmGeometry().steps_per_radian, start, end)]
    fastest = max(steps) / speed_from_code(245)
    assert fastest < bound < max(steps) / speed_from_code(200)
    assert direct_move_time(start, end, replace(p, payload_oz=16.0)) > bound


# -- Table A-1: the sign of each @STEP parameter ------------------------------------

def test_table_a1_directions():
    def after(steps):
        arm = ideal_arm(start_grip_in=1.0)
        out = arm.move(0.0, steps, SAFE)
        return arm.pose(0.0), arm.pose(out.end)

    before, pose = after((100, 0, 0, 0, 0, 0))           # J1 +: base counterclockwise (seen from above)
    assert pose.tip[1] > before.tip[1] and pose.joints[0] > 0
    before, pose = after((0, -100, 0, 0, 0, 0))          # J2 -: shoulder bends upward
    assert pose.joints[1] > before.joints[1]
    before, pose = after((0, 0, -100, 0, 0, 0))          # J3 -: elbow bends upward
    assert pose.joints[2] > before.joints[2]
    before, pose = after((0, 0, 0, -100, -100, 0))       # J4, J5 -: the wrist bends upward
    assert pose.axis[2] > before.axis[2]
    before, pose = after((0, 0, 0, 0, 0, 100))           # J6 +: the hand opens
    assert pose.grip > before.grip


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(*[st.integers(-150, 150)] * 6), min_size=1, max_size=4),
       st.integers(150, 236))
def test_registers_always_count_what_was_commanded(moves, sp):
    # Whatever the arm really does, the commanded totals are what the
    # controller counts; with no imperfections and no stop hit they are the truth.
    arm = Arm(replace(IDEAL, start_grip_in=1.5), rng=random.Random(0))
    t, total = 0.0, [0.0] * 6
    for steps in moves:
        out = arm.move(t, steps, speed_from_code(sp))
        t = out.end
        total = [a + b for a, b in zip(total, out.commanded)]
    assert total == pytest.approx([sum(m[j] for m in moves) for j in range(6)])
    if not any("stop" in text for _, text in arm.violations):
        assert arm.true_steps(t) == pytest.approx(total, abs=1e-6)
