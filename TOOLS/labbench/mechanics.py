"""The TeachMover's six stepper drives and what they really do to the arm.

The controller counts the half-steps it *commands*; this module works out how
far each joint *really* turned.  Along the way half-steps are lost or absorbed
by the effects the handout warns about:

* balking: a motor commanded faster than its no-slip rate (which falls with
  the load carried) silently loses a share of its steps;
* backlash: after a direction reversal the first few half-steps only take up
  gear and cable slack;
* cable slip: now and then a cable jumps back a few half-steps;
* mechanical stops: a joint driven past its range of motion stalls there;
* the table top: a move that would push the elbow, wrist or fingertip below
  Z = 0 stops there, the shoulder, elbow and wrist motors losing the rest of
  their steps (the base swivels on and the hand cable still runs);
* the hand's cable runs over the elbow (J6 = E + G), so the true opening is
  ``(J6 - J3) / 371`` in; it stops at 3 in, or when the fingers meet each other
  or an object, after which further closing only squeezes.

True positions are kept in the registers' own units ("true half-steps from
the calibration pose"), so with every effect switched off they equal the
position registers.  Each move is integrated over short time slices of its
motion profile and recorded as samples; :meth:`Arm.pose` interpolates them,
so the arm can be observed anywhere mid-move.

Joint coordination and acceleration ramps are not documented for the real
firmware (see ANCHORS.md: "Nothing public says whether the firmware coordinates
joints to finish together or how it ramps acceleration").  Both are
parameters: ``coordination`` "together" (default: the axis with most steps runs
at the commanded rate and the others proportionally slower, so all finish
together, as a Bresenham-style step interpolator clocked by one timer would
do; we assume the 6502 firmware works that way) or "independent" (every axis at the commanded rate, each
finishing on its own), and a linear rate ramp of ``ramp_time`` seconds from
``ramp_start_rate`` at both ends of the move.
"""

from __future__ import annotations

import bisect
import math
import random
from dataclasses import dataclass
from typing import Optional, Sequence

from . import kinematics
from .kinematics import DEG, ArmGeometry
from .pose import HandPose, Vec3

JOINT_NAMES = ("base", "shoulder", "elbow", "right wrist", "left wrist", "hand")
HAND = 5
ELBOW = 2

# Bounds on the numerical integration, so that any parameters give a move in
# bounded time (a huge move is sliced more coarsely, not more often).
MAX_CRUISE_SLICES = 2000
MAX_SWITCH_SLICES = 2000
SWITCH_SLICE_STEPS = 4.0       # half-steps per slice while watching the grip switch

# The table top as a stop: the share of a slice's motion that keeps the arm
# above it is found by bisection to 2**-12 (a fraction of a half-step).
TABLE = "the table top"
TABLE_BISECTIONS = 12
# Closing on an object until the hand motor stalls is how the handout grips
# hardest (Appendix A: about 14 N with about 200 half-steps), so that stall is
# a note, not a violation.
FULL_GRIP = "hand at full grip"

SPEED_CLOCK = 1843200.0        # Appendix A: speed = 1843200 / (256 * |sp - 255|)
SPEED_DIVIDER = 256.0


def speed_from_code(sp: int) -> float:
    """Appendix A's motor speed in half-steps per second for speed code ``sp``."""
    if sp == 255:
        raise ValueError("speed code 255 divides by zero in Appendix A's formula")
    return SPEED_CLOCK / (SPEED_DIVIDER * abs(sp - 255))


def fastest_code_within(rate: float, max_code: int = 245) -> Optional[int]:
    """The largest speed code 0..max_code whose speed does not exceed ``rate``,
    or ``None`` when even code 0 is too fast."""
    best = None
    for sp in range(0, max_code + 1):       # speed rises monotonically with sp below 255
        if speed_from_code(sp) <= rate:
            best = sp
        else:
            break
    return best


Tuple6 = tuple[float, float, float, float, float, float]


@dataclass(frozen=True)
class MechanicsParams:
    """Everything about the drives that the handout or a datasheet fixes, or
    that we had to assume.  Per-joint tuples are ordered base, shoulder,
    elbow, right wrist, left wrist, hand."""
    coordination: str = "together"
    """"together" or "independent" (assumption: the firmware is undocumented; see module doc)."""
    ramp_time: float = 0.1
    """Seconds to ramp from ramp_start_rate to the commanded rate and back (assumption: handout p.2 says only "controlled acceleration")."""
    ramp_start_rate: float = 100.0
    """Half-steps/s at which a move starts and ends (assumption: a typical pull-in rate of small hybrid steppers)."""
    no_slip_rate: Tuple6 = (472.5, 423.5, 542.2, 493.7, 493.7, 423.5)
    """No-load no-slip half-steps/s (handout joint table, no-load rad/s x Table B-1 steps/rad; shoulder and hand: Appendix A's sp 238 maximum, since the handout's own programs drive the hand at sp 238)."""
    full_load_ratio: Tuple6 = (0.881, 0.236, 0.280, 0.649, 0.649, 1.0)
    """No-slip rate at full load / at no load (joint table full/no-load speeds; shoulder: Appendix A, 100 half-steps/s at sp 183 vs 423.5 at 238; hand: assumption, the payload does not load the hand motor)."""
    half_load_drop: float = 0.6546
    """Share of the full-load speed drop reached at half load (Appendix A: 8 oz gives sp 221, 211.8 half-steps/s, between 423.5 and 100)."""
    full_load_oz: float = 16.0
    """Rated load, oz (handout: 16 oz at full extension)."""
    payload_oz: float = 0.0
    """Load carried in the hand, oz (assumption: a photoresistor and its leads weigh well under an ounce)."""
    balk_softness: float = 0.5
    """Loss fraction is 1 - exp(-(rate/no_slip - 1)/softness) above the no-slip rate (assumption: 63 % lost at 1.5x the no-slip rate)."""
    balk_jitter: float = 0.1
    """Relative random spread of the loss fraction, drawn per move and joint (assumption)."""
    backlash: Tuple6 = (3.0, 4.0, 4.0, 2.0, 2.0, 3.0)
    """Half-steps of gear and cable slack taken up after a reversal (assumption: handout p.2 names gear backlash and slack cables; a few half-steps, so that repeatability is a few times the 0.011 in resolution)."""
    slip_rate: Tuple6 = (1e-5, 2e-5, 2e-5, 1e-5, 1e-5, 0.0)
    """Cable slips per half-step moved (assumption: rare on a tensioned arm; the handout: "Cable slip may mean that the arm is not where you think it is")."""
    slip_size: float = 3.0
    """Half-steps a joint falls back in one cable slip (assumption)."""
    base_limit_deg: float = 90.0
    """Base swivel +- range (joint table: +-90 deg)."""
    shoulder_limits_deg: tuple[float, float] = (-35.0, 144.0)
    """Shoulder theta2 range (joint table: +144, -35 deg)."""
    elbow_limits_deg: tuple[float, float] = (0.0, 149.0)
    """theta2 - theta3 range (joint table: elbow +0/-149 deg; the listing checks T2 - T3)."""
    pitch_limit_deg: float = 90.0
    """Pitch relative to the forearm, +- (joint table: +-90 deg; the listing checks P - T3)."""
    roll_limit_deg: float = 270.0
    """Each wrist cable relative to the forearm, +- (joint table roll +-270 deg; the listing's |R| <= 270 - |P - T3|)."""
    hand_max_in: float = 3.0
    """Widest opening, in (joint table: 0 - 3 inches)."""
    max_squeeze_steps: float = 200.0
    """Half-steps of closing past contact before the hand motor stalls (Appendix A: 14 N at about 200 half-steps)."""
    switch_threshold_steps: float = 1.0
    """Half-steps of squeeze that close the grip switch (assumption: the micro-switch senses the first cable tension)."""
    start_offset: Tuple6 = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    """True half-steps from the calibration pose at power-up (scenario: a slightly misplaced start)."""
    start_grip_in: float = 0.0
    """Finger opening at power-up, in (the listing's calibration pose has the hand at 0 in)."""
    object_width_in: float = 0.0
    """Width of an object the operator puts between the fingers, in; 0 = none (scenario)."""
    object_from: float = 0.0
    """Virtual time from which the operator offers the object; it goes in once the hand is open wider than it (scenario)."""
    object_clearance_in: float = 0.05
    """How much wider than the object the hand must open before it can be slipped in (assumption)."""
    ramp_segments: int = 6
    """Time slices per ramp when integrating a move (numerical, not physical)."""
    cruise_segment_steps: float = 24.0
    """Half-steps of the leading axis per integration slice at cruise (numerical, not physical)."""


def no_slip_rate(params: MechanicsParams, joint: int, payload_oz: Optional[float] = None) -> float:
    """No-slip half-steps per second of one joint carrying ``payload_oz``.

    Each joint falls from its no-load rate towards ``full_load_ratio`` of it as
    the load rises to the rated 16 oz, along the curve Appendix A's three
    figures trace (piecewise linear through half load; extrapolated beyond
    full load, never below 5 % of the no-load rate).
    """
    load = params.payload_oz if payload_oz is None else payload_oz
    w = max(0.0, load) / params.full_load_oz
    h = params.half_load_drop
    drop = 2.0 * h * w if w <= 0.5 else h + (1.0 - h) * (w - 0.5) / 0.5
    factor = 1.0 - (1.0 - params.full_load_ratio[joint]) * drop
    return params.no_slip_rate[joint] * max(0.05, factor)


def balk_loss(rate: float, no_slip: float, softness: float) -> float:
    """Share of commanded half-steps a motor loses at ``rate`` (0 up to the
    no-slip rate, then rising smoothly towards 1)."""
    if rate <= no_slip or no_slip <= 0.0:
        return 0.0
    return 1.0 - math.exp(-(rate / no_slip - 1.0) / max(softness, 1e-9))


# ---------------------------------------------------------------------------
# Motion profiles
# ---------------------------------------------------------------------------

class Trapezoid:
    """Position against time of one axis moving ``distance`` half-steps: a
    linear rate ramp from ``start_rate`` to ``rate`` over ``ramp_time``, a
    cruise, and the mirror-image ramp down (a triangle when too short to
    reach ``rate``)."""

    def __init__(self, distance: float, rate: float, start_rate: float, ramp_time: float) -> None:
        if rate <= 0.0:
            raise ValueError("rate must be positive")
        self.distance = abs(distance)
        v0 = min(max(start_rate, 0.0), rate)
        self.v0 = v0
        if ramp_time <= 0.0 or v0 >= rate:
            self.accel = math.inf
            self.peak = rate
            self.t_ramp = 0.0
            self.d_ramp = 0.0
        else:
            self.accel = (rate - v0) / ramp_time
            d_full = 0.5 * (v0 + rate) * ramp_time
            if 2.0 * d_full <= self.distance:
                self.peak, self.t_ramp, self.d_ramp = rate, ramp_time, d_full
            else:
                self.peak = math.sqrt(v0 * v0 + self.accel * self.distance)
                self.t_ramp = (self.peak - v0) / self.accel
                self.d_ramp = self.distance / 2.0
        cruise = self.distance - 2.0 * self.d_ramp
        self.t_cruise = cruise / self.peak if self.peak > 0.0 else 0.0
        self.duration = 2.0 * self.t_ramp + self.t_cruise

    def _ramp_position(self, tau: float) -> float:
        return self.v0 * tau + 0.5 * self.accel * tau * tau

    def position(self, t: float) -> float:
        if t <= 0.0:
            return 0.0
        if t >= self.duration:
            return self.distance
        if t < self.t_ramp:
            return self._ramp_position(t)
        if t <= self.t_ramp + self.t_cruise:
            return self.d_ramp + self.peak * (t - self.t_ramp)
        return self.distance - self._ramp_position(self.duration - t)

    def sample_times(self, ramp_segments: int, cruise_segment_steps: float) -> list[float]:
        """Slice boundaries for integrating this profile, 0 and the end included."""
        times = [0.0]
        if self.t_ramp > 0.0:
            n = max(1, ramp_segments)
            times += [self.t_ramp * (i + 1) / n for i in range(n)]
        cruise_steps = self.t_cruise * self.peak
        slice_steps = max(cruise_segment_steps, cruise_steps / MAX_CRUISE_SLICES)
        n = max(1, math.ceil(cruise_steps / slice_steps)) if self.t_cruise > 0 else 0
        start = self.t_ramp
        times += [start + self.t_cruise * (i + 1) / n for i in range(n)]
        if self.t_ramp > 0.0:
            n = max(1, ramp_segments)
            start = self.t_ramp + self.t_cruise
            times += [start + self.t_ramp * (i + 1) / n for i in range(n)]
        times[-1] = self.duration
        return times


def move_duration(steps: Sequence[float], rate: float, params: MechanicsParams) -> float:
    """Seconds a move of ``steps`` half-steps per axis takes at commanded ``rate``."""
    lengths = [abs(s) for s in steps]
    if max(lengths, default=0.0) == 0.0:
        return 0.0
    if params.coordination == "together":
        return Trapezoid(max(lengths), rate, params.ramp_start_rate, params.ramp_time).duration
    return max(Trapezoid(n, rate, params.ramp_start_rate, params.ramp_time).duration
               for n in lengths if n > 0)


def direct_move_time(start_angles: Sequence[float], end_angles: Sequence[float],
                     params: MechanicsParams, geometry: ArmGeometry = kinematics.DEFAULT_GEOMETRY,
                     max_code: int = 245) -> float:
    """Lower bound for reaching ``end_angles`` from ``start_angles``: one direct
    coordinated @STEP at the fastest speed code no joint balks at.

    The hand keeps its opening (J6 = E, as the listing sends it).  Serial and
    command-processing time are left out: this is the motion alone.
    """
    s = geometry.steps_per_radian
    steps = [abs(s[j] * (end_angles[j] - start_angles[j])) for j in range(5)]
    steps.append(steps[ELBOW])
    lead = max(steps)
    if lead < 0.5:
        return 0.0
    if params.coordination == "together":
        allowed = min(no_slip_rate(params, j) * lead / n for j, n in enumerate(steps) if n > 0)
    else:
        allowed = min(no_slip_rate(params, j) for j, n in enumerate(steps) if n > 0)
    code = fastest_code_within(allowed, max_code)
    rate = speed_from_code(0 if code is None else code)
    return move_duration(steps, rate, params)


# ---------------------------------------------------------------------------
# The arm
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class MoveOutcome:
    """What one move did."""
    start: float
    end: float
    commanded: tuple[float, ...]     # half-steps the controller issued per axis (fractional if stopped)
    stopped: bool                    # cut short by a STOP time
    switch_closed: bool              # the grip switch was closed at the end
    stalled: tuple[str, ...]         # joints that hit a stop during the move


@dataclass(frozen=True)
class _Limit:
    """A range on a linear combination of joint angles (radians)."""
    name: str
    coeffs: tuple[float, float, float, float, float]
    low: float
    high: float


def _limits(params: MechanicsParams) -> list[_Limit]:
    p, r = params.pitch_limit_deg * DEG, params.roll_limit_deg * DEG
    return [
        _Limit("base", (1, 0, 0, 0, 0), -params.base_limit_deg * DEG, params.base_limit_deg * DEG),
        _Limit("shoulder", (0, 1, 0, 0, 0), params.shoulder_limits_deg[0] * DEG,
               params.shoulder_limits_deg[1] * DEG),
        _Limit("elbow", (0, 1, -1, 0, 0), params.elbow_limits_deg[0] * DEG,
               params.elbow_limits_deg[1] * DEG),
        _Limit("wrist pitch", (0, 0, -1, 0.5, 0.5), -p, p),
        _Limit("right wrist", (0, 0, -1, 1, 0), -r, r),
        _Limit("left wrist", (0, 0, -1, 0, 1), -r, r),
    ]


def _check_mechanics(params: MechanicsParams) -> None:
    """Reject parameters the model cannot run with (a clear ValueError)."""
    p = params
    if p.coordination not in ("together", "independent"):
        raise ValueError('mechanics.coordination must be "together" or "independent"')
    for name in ("no_slip_rate", "full_load_ratio", "backlash", "slip_rate", "start_offset"):
        if len(getattr(p, name)) != 6:
            raise ValueError(f"mechanics.{name} needs six values: {', '.join(JOINT_NAMES)}")
    rules = [
        ("no_slip_rate", all(v > 0.0 for v in p.no_slip_rate), "must be positive"),
        ("full_load_ratio", all(0.0 < v <= 1.0 for v in p.full_load_ratio), "must lie in (0, 1]"),
        ("half_load_drop", 0.0 <= p.half_load_drop <= 1.0, "must lie in [0, 1]"),
        ("full_load_oz", p.full_load_oz > 0.0, "must be positive"),
        ("payload_oz", p.payload_oz >= 0.0, "must not be negative"),
        ("balk_softness", p.balk_softness > 0.0, "must be positive"),
        ("balk_jitter", p.balk_jitter >= 0.0, "must not be negative"),
        ("backlash", all(v >= 0.0 for v in p.backlash), "must not be negative"),
        ("slip_rate", all(0.0 <= v <= 1.0 for v in p.slip_rate), "must lie in [0, 1] per half-step"),
        ("slip_size", p.slip_size >= 0.0, "must not be negative"),
        # A ramp of hours would round a move's profile away to nothing, and one
        # of 1e-308 s overflows its acceleration; steppers ramp in ms.
        ("ramp_time", p.ramp_time == 0.0 or 1e-3 <= p.ramp_time <= 10.0,
         "must be 0 (no ramp) or lie in 1 ms..10 s"),
        ("ramp_start_rate", p.ramp_start_rate >= 0.0, "must not be negative"),
        ("base_limit_deg", p.base_limit_deg >= 0.0, "must not be negative"),
        ("shoulder_limits_deg", p.shoulder_limits_deg[0] <= p.shoulder_limits_deg[1], "must be (low, high)"),
        ("elbow_limits_deg", p.elbow_limits_deg[0] <= p.elbow_limits_deg[1], "must be (low, high)"),
        ("pitch_limit_deg", p.pitch_limit_deg >= 0.0, "must not be negative"),
        ("roll_limit_deg", p.roll_limit_deg >= 0.0, "must not be negative"),
        ("hand_max_in", p.hand_max_in > 0.0, "must be positive"),
        ("max_squeeze_steps", p.max_squeeze_steps >= 0.0, "must not be negative"),
        ("switch_threshold_steps", p.switch_threshold_steps >= 0.0, "must not be negative"),
        ("start_grip_in", 0.0 <= p.start_grip_in <= p.hand_max_in, "must lie in 0..hand_max_in"),
        ("object_width_in", 0.0 <= p.object_width_in < p.hand_max_in, "must lie in 0..hand_max_in"),
        ("object_clearance_in", p.object_clearance_in >= 0.0, "must not be negative"),
        ("ramp_segments", 1 <= p.ramp_segments <= 100, "must lie in 1..100"),
        ("cruise_segment_steps", p.cruise_segment_steps >= 1.0, "must be at least 1"),
    ]
    for name, ok, rule in rules:
        if not ok:
            raise ValueError(f"mechanics.{name} {rule}")


class Arm:
    """The arm's true state and its history of motion, in virtual time.

    ``violations`` (a list of ``(time, text)``, possibly shared with the
    controller) collects mechanical events a program should never cause:
    joints driven into their stops and parts of the arm driven below the table.
    ``notes`` collects harmless ones: the hand motor stalling at full grip.
    """

    def __init__(self, params: MechanicsParams = MechanicsParams(),
                 geometry: ArmGeometry = kinematics.DEFAULT_GEOMETRY,
                 rng: Optional[random.Random] = None,
                 violations: Optional[list[tuple[float, str]]] = None) -> None:
        _check_mechanics(params)
        kinematics.check_geometry(geometry)
        self.params = params
        self.geometry = geometry
        self.rng = rng if rng is not None else random.Random(0)
        self.violations = violations if violations is not None else []
        self.notes: list[tuple[float, str]] = []     # harmless events worth telling
        self._limits = _limits(params)
        self._no_slip = tuple(no_slip_rate(params, j) for j in range(6))
        self._q = [float(v) for v in params.start_offset]
        s6 = geometry.hand_steps_per_inch
        self._grip_base = params.start_grip_in - (self._q[HAND] - self._q[ELBOW]) / s6
        self._slack = [0.0] * 6          # slack still to take up after the last reversal
        # Assumption: calibration leaves every drive loaded "positive" (the
        # operator finishes each joint with a top-row pendant key, 1-5, as
        # SEARCH.BAS asks; Table A-1's positive directions).
        self._direction = [1] * 6
        self._object_in = False
        self._contact = 0.0
        self._times: list[float] = [0.0]
        self._states: list[tuple[float, ...]] = [self._snapshot()]
        self.busy_until = 0.0
        self._pointed_state: Optional[tuple[float, ...]] = None    # pointing()'s last answer
        self._pointed: tuple[Vec3, Vec3] = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        self._framed_state: Optional[tuple[float, ...]] = None     # hand_frame()'s last answer
        self._framed: tuple[Vec3, Vec3, Vec3] = ((0.0, 0.0, 0.0),) * 3

    # -- the hand --------------------------------------------------------------
    def _free_opening(self, q: Sequence[float]) -> float:
        return self._grip_base + (q[HAND] - q[ELBOW]) / self.geometry.hand_steps_per_inch

    def _squeeze(self, q: Sequence[float]) -> float:
        return (self._contact - self._free_opening(q)) * self.geometry.hand_steps_per_inch

    def _opening(self, q: Sequence[float]) -> float:
        return min(self.params.hand_max_in, max(self._free_opening(q), self._contact, 0.0))

    def _switch(self, q: Sequence[float]) -> bool:
        return self._squeeze(q) >= self.params.switch_threshold_steps - 1e-9

    def _maybe_insert_object(self, t: float) -> None:
        p = self.params
        if (p.object_width_in > 0.0 and not self._object_in and t >= p.object_from
                and self._opening(self._q) >= p.object_width_in + p.object_clearance_in):
            self._object_in = True
            self._contact = p.object_width_in

    def _snapshot(self) -> tuple[float, ...]:
        return (*self._q, self._opening(self._q), 1.0 if self._switch(self._q) else 0.0)

    # -- observation -----------------------------------------------------------
    def _state_at(self, t: float) -> tuple[float, ...]:
        i = bisect.bisect_right(self._times, t)
        if i == 0:
            return self._states[0]
        if i >= len(self._times):
            return self._states[-1]
        t0, t1 = self._times[i - 1], self._times[i]
        a, b = self._states[i - 1], self._states[i]
        if t1 <= t0:
            return b
        f = (t - t0) / (t1 - t0)
        return (*[a[k] + f * (b[k] - a[k]) for k in range(7)], a[7])

    def true_steps(self, t: float) -> tuple[float, ...]:
        """True joint positions at ``t`` in register units (half-steps from calibration)."""
        return self._state_at(t)[:6]

    def switch_closed(self, t: float) -> bool:
        return self._state_at(t)[7] > 0.5

    def pose(self, t: float) -> HandPose:
        state = self._state_at(t)
        angles = kinematics.registers_to_angles(state[:5], self.geometry)
        frame = kinematics.forward(angles, self.geometry)
        return HandPose(t=t, joints=angles, grip=state[6], tip=frame.tip, axis=frame.axis, up=frame.up)

    def pointing(self, t: float) -> tuple[Vec3, Vec3]:
        """(fingertip, hand axis) at ``t``: the same numbers as ``pose(t)``'s,
        cheaper, for the optics at every converter reading.  In a move, the
        interpolation of ``_state_at`` and the conversion of
        ``registers_to_angles`` in one pass; at rest, the answer given last."""
        segment = self._moving_segment(t)
        if segment is not None:
            return kinematics.pointing_between(*segment, self.geometry)
        state = self._state_at(t)
        if state is not self._pointed_state:
            angles = kinematics.registers_to_angles(state, self.geometry)
            self._pointed_state = state
            self._pointed = kinematics.pointing(angles, self.geometry)
        return self._pointed

    def hand_frame(self, t: float) -> tuple[Vec3, Vec3, Vec3]:
        """(fingertip, hand axis, hand up) at ``t``: ``pose(t)``'s numbers,
        cheaper, for the optics when the LEDs ride on the hand."""
        segment = self._moving_segment(t)
        if segment is not None:
            return kinematics.hand_between(*segment, self.geometry)
        state = self._state_at(t)
        if state is not self._framed_state:
            pose = self.pose(t)
            self._framed_state = state
            self._framed = (pose.tip, pose.axis, pose.up)
        return self._framed

    def _moving_segment(self, t: float) -> Optional[tuple[tuple[float, ...], tuple[float, ...], float]]:
        """(state before, state after, fraction of the way) when ``t`` falls
        inside a segment of a move, the way ``_state_at`` interpolates it;
        None at rest."""
        times = self._times
        i = bisect.bisect_right(times, t)
        if 0 < i < len(times) and times[i] > times[i - 1]:
            t0 = times[i - 1]
            return self._states[i - 1], self._states[i], (t - t0) / (times[i] - t0)
        return None

    # -- motion ----------------------------------------------------------------
    def move(self, t0: float, steps: Sequence[int], rate: float, *,
             stop_at: Optional[float] = None, until_switch: bool = False) -> MoveOutcome:
        """Drive the six motors ``steps`` half-steps from ``t0`` at commanded ``rate``.

        ``stop_at``: the STOP key's time, if it lands in the move.
        ``until_switch``: stop the moment the grip switch closes (@CLOSE).
        Moves must be issued in time order and not overlap.
        """
        p = self.params
        t0 = max(t0, self.busy_until, self._times[-1])
        self._maybe_insert_object(t0)
        if until_switch and self._switch(self._q):
            return self._finish(t0, t0, (0.0,) * 6, False, True, ())
        steps = [float(s) for s in steps]
        lengths = [abs(s) for s in steps]
        lead = max(lengths)
        if lead == 0.0:
            return self._finish(t0, t0, (0.0,) * 6, False, self._switch(self._q), ())
        self._record(t0)                 # the arm rested here since the last sample

        if p.coordination == "together":
            profile = Trapezoid(lead, rate, p.ramp_start_rate, p.ramp_time)
            times = profile.sample_times(p.ramp_segments, p.cruise_segment_steps)
            full_duration = profile.duration

            def commanded(t: float) -> list[float]:
                f = profile.position(t) / lead
                return [s * f for s in steps]
        else:
            profiles = [Trapezoid(n, rate, p.ramp_start_rate, p.ramp_time) if n > 0 else None
                        for n in lengths]
            times = sorted({round(t, 12) for prof in profiles if prof is not None
                            for t in prof.sample_times(p.ramp_segments, p.cruise_segment_steps)})
            full_duration = max(prof.duration for prof in profiles if prof is not None)

            def commanded(t: float) -> list[float]:
                return [0.0 if prof is None else math.copysign(prof.position(t), steps[j])
                        for j, prof in enumerate(profiles)]

        if until_switch:
            # Fine slices so the switch closing is located to a fraction of a step.
            fine = []
            slice_steps = max(SWITCH_SLICE_STEPS, lead / MAX_SWITCH_SLICES)
            for a, b in zip(times, times[1:]):
                n = max(1, math.ceil(lead * (b - a) / max(times[-1], 1e-12) / slice_steps))
                fine += [a + (b - a) * (i + 1) / n for i in range(n)]
            times = [0.0] + fine
        stopped = stop_at is not None and stop_at < t0 + full_duration
        if stopped:
            cut = max(0.0, stop_at - t0)
            times = [t for t in times if t < cut] + [cut]

        jitter = [max(0.0, 1.0 + p.balk_jitter * self.rng.gauss(0.0, 1.0)) for _ in range(6)]
        stalled: set[str] = set()
        below_table = False
        done = [0.0] * 6
        switch_hit = False
        for ta, tb in zip(times, times[1:]):
            target = commanded(tb)
            dc = [target[j] - done[j] for j in range(6)]
            dt = tb - ta
            fraction = self._integrate(dc, dt, jitter, stalled, probe=until_switch)
            done = [done[j] + fraction * dc[j] for j in range(6)]
            end = t0 + ta + fraction * dt
            self._maybe_insert_object(end)
            self._record(end)
            if not below_table and (TABLE in stalled or self._below_table()):
                below_table = True
                self.violations.append((end, "arm driven into the table (stopped at Z = 0, "
                                             "steps lost)"))
            if until_switch and self._switch(self._q):
                switch_hit = True
                break
        else:
            end = t0 + times[-1]
        stalled.discard(TABLE)
        for name in sorted(stalled):
            if name == FULL_GRIP:
                self.notes.append((end, "hand motor stalled at full grip (about 14 N); "
                                        "the rest of its closing steps were lost"))
            else:
                self.violations.append((end, f"mechanical stop hit: {name}"))
        stopped = stopped and not switch_hit
        return self._finish(t0, end, tuple(done), stopped, switch_hit or self._switch(self._q),
                            tuple(sorted(stalled)))

    def _finish(self, start: float, end: float, commanded: tuple[float, ...], stopped: bool,
                switch: bool, stalled: tuple[str, ...]) -> MoveOutcome:
        if end > self._times[-1]:
            self._record(end)
        self.busy_until = end
        return MoveOutcome(start, end, commanded, stopped, switch, stalled)

    def _record(self, t: float) -> None:
        if t < self._times[-1]:
            t = self._times[-1]
        self._times.append(t)
        self._states.append(self._snapshot())

    def _below_table(self) -> bool:
        return self._lowest(self._q) < 0.0

    def _lowest(self, q: Sequence[float]) -> float:
        """Height of the arm's lowest point (elbow, wrist or fingertip) at true positions ``q``."""
        frame = kinematics.forward(kinematics.registers_to_angles(q[:5], self.geometry),
                                   self.geometry)
        return min(frame.elbow[2], frame.wrist[2], frame.tip[2])

    def _stop_at_table(self, motion: list[float], stalled: set[str]) -> None:
        """Cut back the shoulder, elbow and wrist share of ``motion`` so that no
        part of the arm goes lower than Z = 0 (or than it already is, if a
        scenario started it below).  The table is a stop like the joints'."""
        if not any(motion[1:5]):
            return
        after = [q + m for q, m in zip(self._q, motion)]
        floor = min(0.0, self._lowest(self._q))
        if self._lowest(after) >= floor:
            return
        allowed, blocked = 0.0, 1.0          # share of the motion that stays above the floor
        for _ in range(TABLE_BISECTIONS):
            share = 0.5 * (allowed + blocked)
            trial = [self._q[j] + (share * motion[j] if 1 <= j <= 4 else motion[j])
                     for j in range(6)]
            if self._lowest(trial) >= floor:
                allowed = share
            else:
                blocked = share
        for j in range(1, 5):
            motion[j] *= allowed
        stalled.add(TABLE)

    def _integrate(self, dc: Sequence[float], dt: float, jitter: Sequence[float],
                   stalled: set[str], probe: bool) -> float:
        """Apply one time slice in which the controller issues ``dc`` half-steps.

        Returns the share of the slice actually used: 1, or less when ``probe``
        is set and the grip switch closes part-way through.
        """
        p = self.params
        motion = [0.0] * 6
        slack_used = [0.0] * 6
        turned = [0] * 6                 # direction each motor shaft really turned, 0 = not at all
        for j in range(6):
            if dc[j] == 0.0:
                continue
            rate = abs(dc[j]) / dt if dt > 0.0 else math.inf
            loss = min(1.0, balk_loss(rate, self._no_slip[j], p.balk_softness) * jitter[j])
            shaft = abs(dc[j]) * (1.0 - loss)
            if shaft == 0.0:
                continue
            direction = 1 if dc[j] > 0 else -1
            turned[j] = direction
            slack = self._slack[j] if direction == self._direction[j] else p.backlash[j]
            slack_used[j] = min(shaft, slack)
            moved = shaft - slack_used[j]
            if moved > 0.0 and p.slip_rate[j] > 0.0:
                moved = max(0.0, moved - p.slip_size * self._poisson(p.slip_rate[j] * moved))
            motion[j] = direction * moved
        self._apply_limits(motion, stalled)
        self._stop_at_table(motion, stalled)

        fraction = 1.0
        if probe and not self._switch(self._q):
            after = [self._q[j] + motion[j] for j in range(6)]
            s0, s1 = self._squeeze(self._q), self._squeeze(after)
            if s1 >= p.switch_threshold_steps and s1 > s0:
                fraction = min(1.0, max(0.0, (p.switch_threshold_steps - s0) / (s1 - s0)))

        for j in range(6):
            if turned[j] != 0:
                if turned[j] != self._direction[j]:          # a reversal: the full slack is in play
                    self._slack[j] = p.backlash[j]
                    self._direction[j] = turned[j]
                self._slack[j] = max(0.0, self._slack[j] - fraction * slack_used[j])
            self._q[j] += fraction * motion[j]
        return fraction

    def _apply_limits(self, motion: list[float], stalled: set[str]) -> None:
        """Cut back ``motion`` so that no joint passes its mechanical stop."""
        s, p0 = self.geometry.steps_per_radian, self.geometry.home_offsets
        q = self._q
        for limit in self._limits:
            g0 = sum(limit.coeffs[j] * (q[j] + p0[j]) / s[j] for j in range(5))
            dg = sum(limit.coeffs[j] * motion[j] / s[j] for j in range(5))
            g1 = g0 + dg
            if g1 > limit.high and dg > 0.0:
                bound = limit.high
            elif g1 < limit.low and dg < 0.0:
                bound = limit.low
            else:
                continue
            # Only the motors pushing towards the stop stall; the others go on.
            parts = [limit.coeffs[j] * motion[j] / s[j] for j in range(5)]
            outward = sum(x for x in parts if x * dg > 0.0)
            inward = dg - outward
            keep = min(1.0, max(0.0, (bound - g0 - inward) / outward))
            for j in range(5):
                if parts[j] * dg > 0.0:
                    motion[j] *= keep
            stalled.add(limit.name)
        self._limit_hand(motion, stalled)

    def _limit_hand(self, motion: list[float], stalled: set[str]) -> None:
        p, s6 = self.params, self.geometry.hand_steps_per_inch
        after = [self._q[j] + motion[j] for j in range(6)]
        opening = self._free_opening(after)
        widest = p.hand_max_in
        tightest = self._contact - p.max_squeeze_steps / s6
        if opening > widest and opening > self._free_opening(self._q):
            motion[HAND] -= (opening - widest) * s6
            stalled.add("hand fully open")
        elif opening < tightest and opening < self._free_opening(self._q):
            motion[HAND] += (tightest - opening) * s6
            stalled.add(FULL_GRIP)

    def _poisson(self, mean: float) -> int:
        """A Poisson draw for the small means cable slip has."""
        limit, k, product = math.exp(-mean), 0, self.rng.random()
        while product > limit:
            k += 1
            product *= self.rng.random()
        return k
