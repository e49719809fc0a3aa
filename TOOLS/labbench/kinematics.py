"""Appendix B of the handout: the TeachMover's joint geometry, the joint-register
convention, and the forward and backward arm solutions.  The bench's truth.

Conventions (all from Appendix B and its Cartesian-control listing):

* Angles are radians.  theta1 is the base swivel; theta2 (shoulder), theta3
  (elbow), theta4 and theta5 (right and left wrist) are all measured from the
  horizontal plane, not from the previous link.  Pitch ``P = (theta5 + theta4)/2``
  and arm roll ``R = (theta5 - theta4)/2`` (equations 1 and 2).
* Position registers follow the listing: ``register = INT(S * theta + .5) - P0``
  with signed scale factors ``S = 1125, -1125, -661.2, -244.4, -244.4`` and home
  offsets ``P0 = 0, -508, 1162, 384, 384``: the registers are zero at the
  calibration pose X=5, Y=0, Z=0 in, pitch -90 deg, roll 0, hand closed.
* Coordinates are inches, origin on the table below the base axis, X forward,
  Y to the left, Z up (see ``labbench.pose``).

Shoulder height: Table B-2 gives H = 7.68 in (195.0 mm, the metric figure
agrees), while the listing uses 7.625 in.  We take Table B-2's value because
it is the table of measured dimensions.  Note that the listing's home offsets
-508 and 1162 were computed with H = 7.625: with 7.625 the backward solution of
the calibration pose rounds to exactly -508 and 1162, with 7.68 it would give
-497 and 1165.  We keep the listing's offsets (they *define* the calibration
pose, the one in which the lab zeroes the registers), so with H = 7.68 that
pose puts the fingertip about 0.055 in above the table, not on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Optional, Sequence

from .pose import Vec3

DEG = math.pi / 180.0

JointAngles = tuple[float, float, float, float, float]


@dataclass(frozen=True)
class ArmGeometry:
    """Link lengths and joint scale factors of the arm (Appendix B)."""
    shoulder_height: float = 7.68
    """H, table top to shoulder axis, in (Table B-2; the listing's 7.625 is not used, see module doc)."""
    upper_arm: float = 7.0
    """L, shoulder to elbow, in (Table B-2)."""
    forearm: float = 7.0
    """L, elbow to wrist, in (Table B-2)."""
    hand_length: float = 3.8
    """LL, wrist to the fingerpads' centre point, in (Table B-2, measured with fingers 1.5 in apart)."""
    steps_per_radian: tuple[float, float, float, float, float] = (1125.0, -1125.0, -661.2, -244.4, -244.4)
    """S1..S5, signed half-steps per radian (Table B-1 magnitudes, signs from the listing's S1..S5)."""
    hand_steps_per_inch: float = 371.0
    """S6, hand half-steps per inch of opening (the listing's S6; Appendix A's thickness example divides by 371)."""
    home_offsets: tuple[int, int, int, int, int] = (0, -508, 1162, 384, 384)
    """P1..P5, joint steps from all-angles-zero to the calibration pose (the listing)."""


DEFAULT_GEOMETRY = ArmGeometry()


def check_geometry(geometry: ArmGeometry) -> None:
    """Reject a geometry the solutions cannot use (a clear ValueError)."""
    g = geometry
    if min(g.shoulder_height, g.upper_arm, g.forearm, g.hand_length) <= 0.0:
        raise ValueError("geometry: shoulder_height, upper_arm, forearm and hand_length must be positive")
    # Table B-1's joints have 600-700 half-steps per radian; far outside a
    # generous band, one half-step rounds to nothing (or to whole turns).
    if len(g.steps_per_radian) != 5 or not all(1.0 <= abs(s) <= 1e5 for s in g.steps_per_radian):
        raise ValueError("geometry.steps_per_radian needs five values of magnitude 1..100000")
    if len(g.home_offsets) != 5:
        raise ValueError("geometry.home_offsets needs five values")
    if g.hand_steps_per_inch <= 0.0:
        raise ValueError("geometry.hand_steps_per_inch must be positive")


class ReachError(ValueError):
    """A Cartesian target the listing's range checks reject; the message says why."""


# ---------------------------------------------------------------------------
# Registers <-> joint angles
# ---------------------------------------------------------------------------

def registers_to_angles(registers: Sequence[float],
                        geometry: ArmGeometry = DEFAULT_GEOMETRY) -> JointAngles:
    """Joint angles for joint registers K1..K5 (counts from the calibration pose).

    Accepts fractional counts too, so the mechanics can express true motor
    positions in the same units.
    """
    s, p0 = geometry.steps_per_radian, geometry.home_offsets
    return tuple([(r + p) / k for r, p, k in zip(registers, p0, s)])  # type: ignore[return-value]


def angles_to_registers(angles: Sequence[float],
                        geometry: ArmGeometry = DEFAULT_GEOMETRY) -> tuple[int, int, int, int, int]:
    """The listing's ``W = INT(S * T + .5) - P`` for the five revolute joints."""
    s, p0 = geometry.steps_per_radian, geometry.home_offsets
    return tuple(math.floor(s[i] * angles[i] + 0.5) - p0[i] for i in range(5))  # type: ignore[return-value]


def pitch_roll(angles: Sequence[float]) -> tuple[float, float]:
    """Pitch and arm-frame roll from the wrist angles (equations 1 and 2)."""
    return 0.5 * (angles[4] + angles[3]), 0.5 * (angles[4] - angles[3])


# ---------------------------------------------------------------------------
# Forward solution
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class ArmFrame:
    """Where the arm's parts are for one set of joint angles."""
    elbow: Vec3
    wrist: Vec3
    tip: Vec3        # centre point of the fingerpads (the handout's end point)
    axis: Vec3       # unit vector wrist -> fingertips
    up: Vec3         # unit vector across the hand marking roll
    pitch: float     # radians from the horizontal
    roll: float      # radians, arm frame (Cartesian roll is roll - theta1)


def forward(angles: Sequence[float], geometry: ArmGeometry = DEFAULT_GEOMETRY) -> ArmFrame:
    """Forward solution (equations 3-6), extended to the elbow, wrist and the
    hand's orientation.

    ``up`` is the hand's "top" (the mark the handout suggests making at zero
    roll): at roll 0 it lies in the arm's vertical plane, perpendicular to the
    axis and on the upper side; positive roll turns it by ``R`` about the axis
    towards ``axis x up0``.
    """
    pitch, roll = pitch_roll(angles)
    c1, s1 = math.cos(angles[0]), math.sin(angles[0])
    cp, sp = math.cos(pitch), math.sin(pitch)
    r_elbow, z_elbow, r_wrist, z_wrist, r_tip, z_tip = _arm_plane(angles, cp, sp, geometry)

    axis = (cp * c1, cp * s1, sp)
    up0 = (-sp * c1, -sp * s1, cp)
    side = (axis[1] * up0[2] - axis[2] * up0[1],
            axis[2] * up0[0] - axis[0] * up0[2],
            axis[0] * up0[1] - axis[1] * up0[0])
    cr, sr = math.cos(roll), math.sin(roll)
    up = (cr * up0[0] + sr * side[0], cr * up0[1] + sr * side[1], cr * up0[2] + sr * side[2])

    return ArmFrame(
        elbow=(r_elbow * c1, r_elbow * s1, z_elbow),
        wrist=(r_wrist * c1, r_wrist * s1, z_wrist),
        tip=(r_tip * c1, r_tip * s1, z_tip),
        axis=axis, up=up, pitch=pitch, roll=roll)  # type: ignore[arg-type]


def pointing(angles: Sequence[float], geometry: ArmGeometry = DEFAULT_GEOMETRY
             ) -> tuple[Vec3, Vec3]:
    """``forward``'s tip and axis alone, the same numbers to the last bit: what
    the optics ask of the arm at every converter reading."""
    return _tip_and_axis(angles[0], angles[1], angles[2], angles[3], angles[4], geometry)


def pointing_between(a: Sequence[float], b: Sequence[float], f: float,
                     geometry: ArmGeometry = DEFAULT_GEOMETRY) -> tuple[Vec3, Vec3]:
    """``pointing`` for the registers ``a + f * (b - a)`` (a move's state at
    fraction ``f`` of a segment), converted to angles in the same pass: the
    same numbers as ``pointing(registers_to_angles(...))``, without the lists."""
    return _tip_and_axis(*_angles_between(a, b, f, geometry), geometry)


def hand_between(a: Sequence[float], b: Sequence[float], f: float,
                 geometry: ArmGeometry = DEFAULT_GEOMETRY) -> tuple[Vec3, Vec3, Vec3]:
    """``forward``'s tip, axis and up for the registers ``a + f * (b - a)``,
    the same numbers, without the frame's other parts: what the optics ask
    of the arm at every reading when the LEDs ride on the hand."""
    base, shoulder, elbow, right, left = _angles_between(a, b, f, geometry)
    tip, axis = _tip_and_axis(base, shoulder, elbow, right, left, geometry)
    return tip, axis, _up(base, right, left)


def _angles_between(a: Sequence[float], b: Sequence[float], f: float,
                    geometry: ArmGeometry) -> tuple[float, float, float, float, float]:
    """``registers_to_angles`` of the first five registers of ``a + f * (b - a)``."""
    s, p0 = geometry.steps_per_radian, geometry.home_offsets
    return ((a[0] + f * (b[0] - a[0]) + p0[0]) / s[0],
            (a[1] + f * (b[1] - a[1]) + p0[1]) / s[1],
            (a[2] + f * (b[2] - a[2]) + p0[2]) / s[2],
            (a[3] + f * (b[3] - a[3]) + p0[3]) / s[3],
            (a[4] + f * (b[4] - a[4]) + p0[4]) / s[4])


def _up(base: float, right: float, left: float) -> Vec3:
    """``forward``'s up, operation for operation: up0 in the arm's plane,
    turned by the roll about the axis towards axis x up0."""
    pitch, roll = 0.5 * (left + right), 0.5 * (left - right)
    c1, s1 = math.cos(base), math.sin(base)
    cp, sp = math.cos(pitch), math.sin(pitch)
    ax, ay, az = cp * c1, cp * s1, sp
    ux, uy, uz = -sp * c1, -sp * s1, cp
    cr, sr = math.cos(roll), math.sin(roll)
    return (cr * ux + sr * (ay * uz - az * uy),
            cr * uy + sr * (az * ux - ax * uz),
            cr * uz + sr * (ax * uy - ay * ux))


def _tip_and_axis(base: float, shoulder: float, elbow: float, right: float, left: float,
                  geometry: ArmGeometry) -> tuple[Vec3, Vec3]:
    """``pointing``'s arithmetic: ``pitch_roll`` and ``_arm_plane`` written out
    operation for operation (the optics call this at every reading)."""
    pitch = 0.5 * (left + right)
    c1, s1 = math.cos(base), math.sin(base)
    cp, sp = math.cos(pitch), math.sin(pitch)
    r_elbow = geometry.upper_arm * math.cos(shoulder)
    z_elbow = geometry.shoulder_height + geometry.upper_arm * math.sin(shoulder)
    r_tip = r_elbow + geometry.forearm * math.cos(elbow) + geometry.hand_length * cp
    z_tip = z_elbow + geometry.forearm * math.sin(elbow) + geometry.hand_length * sp
    return (r_tip * c1, r_tip * s1, z_tip), (cp * c1, cp * s1, sp)


def _arm_plane(angles: Sequence[float], cp: float, sp: float, geometry: ArmGeometry
               ) -> tuple[float, float, float, float, float, float]:
    """(r, z) of the elbow, the wrist and the fingertip in the arm's vertical
    plane (r from the base axis), for the hand's pitch cosine and sine."""
    h, l1, l2, ll = (geometry.shoulder_height, geometry.upper_arm,
                     geometry.forearm, geometry.hand_length)
    r_elbow = l1 * math.cos(angles[1])
    z_elbow = h + l1 * math.sin(angles[1])
    r_wrist = r_elbow + l2 * math.cos(angles[2])
    z_wrist = z_elbow + l2 * math.sin(angles[2])
    return r_elbow, z_elbow, r_wrist, z_wrist, r_wrist + ll * cp, z_wrist + ll * sp


def forward_from_registers(registers: Sequence[float],
                           geometry: ArmGeometry = DEFAULT_GEOMETRY) -> ArmFrame:
    """Forward solution for joint registers K1..K5 (as @READ reports them)."""
    return forward(registers_to_angles(registers, geometry), geometry)


# ---------------------------------------------------------------------------
# Backward solution with the listing's range checks
# ---------------------------------------------------------------------------

def reach_problem(x: float, y: float, z: float, pitch: float, roll: float,
                  cartesian_roll: bool = True,
                  geometry: ArmGeometry = DEFAULT_GEOMETRY) -> Optional[str]:
    """The first of the listing's range checks that the target fails, or ``None``.

    ``pitch`` and ``roll`` are radians; ``cartesian_roll`` is the listing's R1
    (roll measured from the X axis rather than from the arm).
    """
    try:
        backward(x, y, z, pitch, roll, cartesian_roll, geometry)
    except ReachError as problem:
        return str(problem)
    return None


def backward(x: float, y: float, z: float, pitch: float, roll: float,
             cartesian_roll: bool = True,
             geometry: ArmGeometry = DEFAULT_GEOMETRY) -> JointAngles:
    """Backward solution (Table B-3) with the listing's range checks.

    Raises :class:`ReachError` naming the check that failed.  Two deliberate
    departures from the listing: the base check compares degrees with degrees
    (the listing compares ``T1`` in radians with 90, so it can never fire),
    and a target behind the base (X < 0) is rejected instead of being silently
    mirrored by ``ATN(Y / X)``.
    """
    h, l, ll = geometry.shoulder_height, geometry.upper_arm, geometry.hand_length
    r1 = 1.0 if cartesian_roll else 0.0

    t1 = math.atan2(y, x) if (x != 0.0 or y != 0.0) else 0.0
    if abs(t1) > 90.0 * DEG + 1e-12:
        raise ReachError(f"Base out of range. T1 = {t1 / DEG:.2f} deg")
    rr = math.hypot(x, y)
    if rr < 4.0 and z < 15.0:
        raise ReachError(f"Hand too close to body. RR = {rr:.3f}")
    if rr > 17.8:
        raise ReachError(f"Reach out of range. RR = {rr:.3f}")
    ro = rr - ll * math.cos(pitch)
    if x < 2.25 and z < 1.25 and ro < 3.5 and pitch < -90.0 * DEG:
        raise ReachError("Hand interference with base.")
    zo = z - ll * math.sin(pitch) - h
    beta = math.copysign(math.pi / 2, zo) if ro == 0.0 else math.atan(zo / ro)
    d2 = ro * ro + zo * zo
    if geometry.upper_arm == geometry.forearm:
        # Equations 20-28: the isosceles shoulder-elbow-wrist triangle.
        a = 4.0 * l * l / d2 - 1.0 if d2 > 0.0 else -1.0
        if a < 0.0:
            raise ReachError("Reach out of range for shoulder and elbow.")
        alpha = math.atan(math.sqrt(a))
        t2 = alpha + beta
        t3 = beta - alpha
    else:
        # A scenario with unequal links: the same triangle by the law of cosines.
        l1, l2, d = geometry.upper_arm, geometry.forearm, math.sqrt(d2)
        if not abs(l1 - l2) < d <= l1 + l2:
            raise ReachError("Reach out of range for shoulder and elbow.")
        t2 = beta + math.acos((l1 * l1 + d2 - l2 * l2) / (2.0 * l1 * d))
        t3 = math.atan2(zo - l1 * math.sin(t2), ro - l1 * math.cos(t2))
    if t2 > 144.0 * DEG or t2 < -35.0 * DEG:
        raise ReachError(f"Shoulder out of range. T2 = {t2 / DEG:.2f} deg")
    if (t2 - t3) < 0.0 or (t2 - t3) > 149.0 * DEG:
        raise ReachError(f"Elbow out of range. T3 = {t3 / DEG:.2f} deg")
    # The listing's pitch checks, in its order (the first applies to rolls
    # beyond a half turn only).
    if roll > 180.0 * DEG or roll < -180.0 * DEG:
        if (pitch > (90.0 * DEG + t3) - (roll + 180.0 * DEG)
                or pitch < (-90.0 * DEG + t3) + (roll - 180.0 * DEG)):
            raise ReachError(f"Pitch out of range. Pitch = {pitch / DEG:.2f} deg")
    if pitch > 90.0 * DEG + t3 or pitch < -90.0 * DEG + t3:
        raise ReachError(f"Pitch out of range. Pitch = {pitch / DEG:.2f} deg")
    if roll > 270.0 * DEG - abs(pitch - t3) or roll < -270.0 * DEG + abs(pitch - t3):
        raise ReachError(f"Roll out of range. Roll = {roll / DEG:.2f} deg")
    t4 = pitch - roll - r1 * t1
    t5 = pitch + roll + r1 * t1
    return (t1, t2, t3, t4, t5)


def check_hand_steps(grip_steps: float, geometry: ArmGeometry = DEFAULT_GEOMETRY) -> None:
    """The listing's last check: hand steps GP beyond 3 in of opening are rejected."""
    if grip_steps > 3.0 * geometry.hand_steps_per_inch:
        raise ReachError("Hand cannot open that wide")


def cartesian_to_registers(x: float, y: float, z: float, pitch: float, roll: float,
                           cartesian_roll: bool = True,
                           geometry: ArmGeometry = DEFAULT_GEOMETRY) -> tuple[int, int, int, int, int]:
    """Registers K1..K5 of a Cartesian target, as the listing computes W1..W5."""
    return angles_to_registers(backward(x, y, z, pitch, roll, cartesian_roll, geometry), geometry)


# The calibration pose of the listing's DATA line: X=5, Y=0, Z=0, pitch -90 deg.
CALIBRATION_POSE = (5.0, 0.0, 0.0, -90.0 * DEG, 0.0)


def home_angles(geometry: ArmGeometry = DEFAULT_GEOMETRY) -> JointAngles:
    """True joint angles when every register reads zero."""
    return registers_to_angles((0, 0, 0, 0, 0), geometry)
