"""Appendix B: constants, the register convention, forward and backward solutions."""

import math

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from labbench import kinematics as k
from labbench.kinematics import DEG, ArmGeometry, ReachError

LISTING_GEOMETRY = ArmGeometry(shoulder_height=7.625)   # the listing's H


def test_constants_follow_tables_b1_b2_and_the_listing():
    g = ArmGeometry()
    assert g.shoulder_height == 7.68          # Table B-2
    assert (g.upper_arm, g.forearm, g.hand_length) == (7.0, 7.0, 3.8)
    assert g.steps_per_radian == (1125.0, -1125.0, -661.2, -244.4, -244.4)
    assert g.hand_steps_per_inch == 371.0
    assert g.home_offsets == (0, -508, 1162, 384, 384)
    # Table B-1: steps per revolution / 2 pi = steps per radian (to its rounding).
    for per_rev, per_rad in ((7072, 1125), (4158, 661.2), (1536, 244.4)):
        assert per_rev / (2 * math.pi) == pytest.approx(per_rad, rel=2e-3)


def test_home_pose_angles_give_the_listings_offsets():
    angles = k.backward(*k.CALIBRATION_POSE, geometry=LISTING_GEOMETRY)
    raw = [math.floor(s * a + 0.5) for s, a in zip(LISTING_GEOMETRY.steps_per_radian, angles)]
    assert raw == [0, -508, 1162, 384, 384]
    assert k.cartesian_to_registers(*k.CALIBRATION_POSE, geometry=LISTING_GEOMETRY) == (0, 0, 0, 0, 0)


def test_table_b2_height_moves_the_home_fingertip_just_above_the_table():
    # The offsets were computed with H = 7.625; with Table B-2's 7.68 the
    # calibration pose (registers zero) has the fingertip 0.055 in up.
    frame = k.forward(k.home_angles())
    assert frame.tip[0] == pytest.approx(5.0, abs=0.005)
    assert frame.tip[1] == 0.0
    assert frame.tip[2] == pytest.approx(7.68 - 7.625, abs=0.005)
    assert frame.pitch == pytest.approx(-90 * DEG, abs=0.001)
    angles = k.backward(*k.CALIBRATION_POSE)
    assert [math.floor(s * a + 0.5) for s, a in zip(ArmGeometry().steps_per_radian, angles)][1:3] == [-497, 1165]


def test_forward_matches_equations_3_to_6():
    t = (0.3, 0.9, -0.4, -0.8, -0.2)
    g = ArmGeometry()
    p = 0.5 * (t[4] + t[3])
    z = g.upper_arm * math.sin(t[1]) + g.forearm * math.sin(t[2]) + g.hand_length * math.sin(p) + g.shoulder_height
    rr = g.upper_arm * math.cos(t[1]) + g.forearm * math.cos(t[2]) + g.hand_length * math.cos(p)
    frame = k.forward(t)
    assert frame.tip == pytest.approx((rr * math.cos(t[0]), rr * math.sin(t[0]), z))
    assert frame.pitch == pytest.approx(p)
    assert frame.roll == pytest.approx(0.5 * (t[4] - t[3]))


def test_orientation_vectors():
    frame = k.forward((0.2, 0.8, -0.3, -0.5, 0.1))
    assert math.dist(frame.wrist, frame.tip) == pytest.approx(3.8)
    unit = [(frame.tip[i] - frame.wrist[i]) / 3.8 for i in range(3)]
    assert frame.axis == pytest.approx(tuple(unit))
    assert sum(a * b for a, b in zip(frame.axis, frame.up)) == pytest.approx(0.0, abs=1e-12)
    assert math.hypot(*frame.up) == pytest.approx(1.0)
    # Roll turns "up" about the axis and moves nothing else.
    level = k.forward((0.0, 0.8, -0.3, 0.0, 0.0))
    rolled = k.forward((0.0, 0.8, -0.3, -math.pi / 2, math.pi / 2))
    assert level.up == pytest.approx((0.0, 0.0, 1.0))
    assert rolled.tip == pytest.approx(level.tip) and rolled.axis == pytest.approx(level.axis)
    assert abs(rolled.up[2]) < 1e-12


def test_registers_and_angles_round_trip():
    regs = (120, -340, 560, -77, 310)
    assert k.angles_to_registers(k.registers_to_angles(regs)) == regs
    assert k.forward_from_registers(regs) == k.forward(k.registers_to_angles(regs))


@settings(max_examples=150, deadline=None)
@given(x=st.floats(2.0, 17.0), y=st.floats(-12.0, 12.0), z=st.floats(0.5, 16.0),
       pitch=st.floats(-90.0, 60.0), roll=st.floats(-150.0, 150.0), r1=st.booleans())
def test_backward_then_forward_reaches_the_target(x, y, z, pitch, roll, r1):
    try:
        angles = k.backward(x, y, z, pitch * DEG, roll * DEG, r1)
    except ReachError:
        assume(False)
    frame = k.forward(angles)
    assert frame.tip == pytest.approx((x, y, z), abs=1e-9)
    assert frame.pitch == pytest.approx(pitch * DEG, abs=1e-9)
    cart_roll = frame.roll - (angles[0] if r1 else 0.0)
    assert cart_roll == pytest.approx(roll * DEG, abs=1e-9)


@settings(max_examples=150, deadline=None)
@given(t1=st.floats(-80.0, 80.0), t2=st.floats(-30.0, 140.0), bend=st.floats(5.0, 145.0),
       rel_pitch=st.floats(-85.0, 85.0), roll=st.floats(-170.0, 170.0))
def test_forward_then_backward_recovers_the_angles(t1, t2, bend, rel_pitch, roll):
    t3 = t2 - bend
    p = t3 + rel_pitch
    angles = (t1 * DEG, t2 * DEG, t3 * DEG, (p - roll) * DEG, (p + roll) * DEG)
    frame = k.forward(angles)
    x, y, z = frame.tip
    try:
        back = k.backward(x, y, z, frame.pitch, frame.roll, cartesian_roll=False)
    except ReachError:
        assume(False)
    assert back == pytest.approx(angles, abs=1e-7)


@pytest.mark.parametrize("target, message", [
    ((18.0, 0.0, 5.0, 0.0, 0.0), "Reach out of range"),
    ((3.0, 0.0, 5.0, -90.0, 0.0), "Hand too close to body"),
    ((-6.0, 1.0, 5.0, 0.0, 0.0), "Base out of range"),
    ((4.5, 0.0, 0.5, 45.0, 0.0), "Shoulder out of range"),
    ((4.5, 0.0, 3.0, -45.0, 0.0), "Elbow out of range"),
    ((4.5, 0.0, 20.0, -90.0, 0.0), "Reach out of range for shoulder and elbow"),
    ((10.0, 0.0, 5.0, 80.0, 0.0), "Pitch out of range"),
    # The listing's first pitch check rejects nearly every roll beyond +180,
    # so a roll failure shows only on the negative side.
    ((10.0, 0.0, 5.0, 0.0, 250.0), "Pitch out of range"),
    ((10.0, 0.0, 5.0, 0.0, -250.0), "Roll out of range"),
])
def test_listing_range_checks(target, message):
    x, y, z, p, r = target
    problem = k.reach_problem(x, y, z, p * DEG, r * DEG)
    assert problem is not None and problem.startswith(message)
    with pytest.raises(ReachError):
        k.backward(x, y, z, p * DEG, r * DEG)


def test_hand_opening_check():
    k.check_hand_steps(3 * 371)
    with pytest.raises(ReachError, match="Hand cannot open that wide"):
        k.check_hand_steps(3 * 371 + 1)


def test_reachable_targets_pass():
    assert k.reach_problem(12.0, 3.0, 6.0, -30 * DEG, 0.0) is None


def test_unequal_links_still_solve():
    g = ArmGeometry(upper_arm=7.2, forearm=6.9)
    angles = k.backward(11.0, -2.0, 7.0, -20 * DEG, 10 * DEG, geometry=g)
    frame = k.forward(angles, g)
    assert frame.tip == pytest.approx((11.0, -2.0, 7.0), abs=1e-9)
    with pytest.raises(ReachError, match="shoulder and elbow"):
        k.backward(4.5, 0.0, 20.0, -90 * DEG, 0.0, geometry=g)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(-900.0, 900.0), min_size=5, max_size=5),
       st.lists(st.floats(-900.0, 900.0), min_size=5, max_size=5),
       st.floats(0.0, 1.0))
def test_pointing_between_is_pointing_of_the_interpolated_registers(a, b, f):
    """The optics' fast path within a move must give ``forward``'s tip and
    axis for the registers ``a + f (b - a)``, to the last bit."""
    registers = [x + f * (y - x) for x, y in zip(a, b)]
    frame = k.forward(k.registers_to_angles(registers))
    assert k.pointing_between(a, b, f) == (frame.tip, frame.axis)
