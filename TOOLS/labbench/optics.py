"""Light on the bench: the four LEDs, their beams and mirror images, room light.

Everything here answers one question: how many lux reach the photocell at
virtual time ``t``?  The answer follows the arm's true pose (the transducer on
the hand moves with it) and the LEDs' switching history.

Geometry (inches, the handout's Appendix B frame: origin on the table below
the base axis, X forward, Y left, Z up, shoulder at (0, 0, H))

* One transducer rides on the hand at the fingerpad centre, looking along the
  hand's axis; the other sits at the unknown point looking back toward the
  shoulder with a small random tilt (see ``target.py``).  Which is which is
  the scenario's ``target.hand_carries`` ("cell", the default, or "leds").
* The LED cluster: four 5 mm LEDs in a diamond of radius ``cluster_radius_in``
  around the cluster's centre, seen from the other transducer as LED 1 on
  top, LED 2 to the left, LED 3 below, LED 4 to the right.  Each is tilted
  ``splay_deg`` outward from the cluster's axis, so that lit one at a time
  they are brightest a little toward their own side: their differences tell
  direction.

The LED beam
    Radiant intensity ``I0 * cos^m(phi)`` with ``m = -ln 2 / ln cos(half
    angle)`` (the half angle is where the intensity halves; 20 degrees gives
    m = 11).  ``I0`` is 0.5 cd on axis (assumption: a 5 mm red LED at 20 mA with
    a 20 degree half angle; datasheets give 0.3-3 cd for such parts), each LED
    off by up to ``intensity_spread`` from it (seeded).

The receiver
    Acceptance ``cos^n(psi)`` around the cell's axis (n = 2: assumption, a
    bare cell in a short black sleeve), nothing from behind.

Propagation
    ``E = I0 cos^m(phi) cos^n(psi) / (d^2 + s^2)``, converted from cd/in^2 to
    lux.  ``s`` softens the inverse square at the transducers' own size (the
    LED lens and the cell's face, 0.2 in each), where a point-source law would
    blow up.

Reflections
    Each shiny surface is a plane mirror of given reflectance, and each LED
    has a mirror-image source behind each plane: the image sits at the LED's
    reflected position, aims along the reflected axis, and its light travels
    the true folded path length.  The image counts only while the LED and the
    cell are both in front of the plane.  Two planes are modelled: the table
    top (z = 0) and an optional vertical board beside the point, parallel to
    the line from the shoulder (``side_wall_*``), whose image is a false peak
    a few inches to the side of the true one.  Double reflections are ignored
    (their strength is the product of two reflectances).

Room light
    ``ambient_lux`` at a cell looking horizontally, more looking up toward the
    ceiling lamps and less looking down (``ceiling_fraction``), modulated by
    mains flicker at ``flicker_hz`` (120 Hz: lamps on 60 Hz mains flicker at
    twice the line frequency) of relative depth ``flicker_depth``, and by a
    slow drift of relative size ``drift_fraction`` and period
    ``drift_period_s`` (daylight, people moving).  Scripted events switch
    extra, steady lamps on at given times.
"""

from __future__ import annotations

import bisect
import math
import random
from dataclasses import dataclass
from typing import Callable, Optional, Sequence

from .pose import HandPose, Vec3

LED_COUNT = 4
# One candela at one inch, in lux (1 lux = 1 cd / m^2).
LUX_PER_CD_AT_ONE_INCH = 1.0 / 0.0254 ** 2


# ---------------------------------------------------------------------------
# Small vector helpers (tuples keep the inner loop cheap)
# ---------------------------------------------------------------------------

def add(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a: Vec3, b: Vec3) -> Vec3:
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def scale(a: Vec3, k: float) -> Vec3:
    return (a[0] * k, a[1] * k, a[2] * k)


def dot(a: Vec3, b: Vec3) -> float:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a: Vec3, b: Vec3) -> Vec3:
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a: Vec3) -> float:
    return math.sqrt(dot(a, a))


def unit(a: Vec3) -> Vec3:
    n = norm(a)
    if n == 0.0:
        raise ValueError("a zero vector has no direction")
    return scale(a, 1.0 / n)


def tilt(axis: Vec3, toward: Vec3, angle: float) -> Vec3:
    """``axis`` turned by ``angle`` radians toward the perpendicular ``toward``."""
    return unit(add(scale(axis, math.cos(angle)), scale(toward, math.sin(angle))))


def perpendicular_frame(axis: Vec3, up_hint: Vec3) -> tuple[Vec3, Vec3]:
    """(up, left) perpendicular to ``axis``: ``up`` as close to ``up_hint`` as
    possible and ``left`` to the left of a viewer looking along ``-axis``
    (that is, of the other transducer looking at this one)."""
    along = dot(up_hint, axis)
    rest = sub(up_hint, scale(axis, along))
    if norm(rest) < 1e-9:           # hint parallel to the axis: any perpendicular will do
        rest = cross(axis, (1.0, 0.0, 0.0) if abs(axis[0]) < 0.9 else (0.0, 1.0, 0.0))
    up = unit(rest)
    return up, cross(axis, up)


def cos_power_for_half_angle(half_angle_deg: float) -> float:
    """The exponent m of ``cos^m`` that halves at ``half_angle_deg``."""
    return -math.log(2.0) / math.log(math.cos(math.radians(half_angle_deg)))


# ---------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------

# The transducers' size softens the inverse square; anything larger than a
# couple of inches is no longer a lens or a cell face (and overflows the law).
MAX_TRANSDUCER_IN = 2.0


@dataclass
class LedParams:
    """The LED cluster.  Scenario table ``[leds]``."""
    intensity_cd: float = 0.5        # assumption: 5 mm red LED, 20 mA, 20 deg half angle (datasheets 0.3-3 cd)
    half_angle_deg: float = 20.0     # issue 3: real 5 mm LEDs have 15-30 deg; m = 11 here
    intensity_spread: float = 0.10   # assumption: part-to-part spread of I0, +-10 %
    cluster_radius_in: float = 0.2   # assumption: LEDs 0.4 in apart across the diamond
    splay_deg: float = 4.0           # assumption: each LED tilted outward, so they tell direction
    size_in: float = 0.2             # the 5 mm lens: near-field softening of the inverse square
    dead: tuple[int, ...] = ()       # LEDs (1-4) that never light (a broken lead)

    def validate(self) -> list[str]:
        problems = []
        if self.intensity_cd < 0.0:
            problems.append("leds.intensity_cd must not be negative")
        if not 1.0 <= self.half_angle_deg <= 80.0:
            problems.append("leds.half_angle_deg must lie between 1 and 80 degrees")
        if not 0.0 <= self.intensity_spread < 1.0:
            problems.append("leds.intensity_spread must lie in [0, 1)")
        if any(n not in (1, 2, 3, 4) for n in self.dead):
            problems.append("leds.dead lists LED numbers, 1 to 4")
        if not 0.0 < self.size_in <= MAX_TRANSDUCER_IN:
            problems.append(f"leds.size_in must lie in (0, {MAX_TRANSDUCER_IN}] in (a 5 mm LED is 0.2 in)")
        return problems


@dataclass
class RoomParams:
    """The room and its shiny surfaces.  Scenario table ``[room]``."""
    ambient_lux: float = 5.0            # assumption: a lit lab, cell facing sideways in its sleeve
    ceiling_fraction: float = 0.5       # assumption: looking straight up sees 1.5 x, straight down 0.5 x
    flicker_depth: float = 0.05         # assumption: modern ballasts flicker a few %; magnetic ones about 30 %
    flicker_hz: float = 120.0           # twice the 60 Hz mains frequency
    drift_fraction: float = 0.05        # assumption: slow room-light changes, relative amplitude
    drift_period_s: float = 60.0        # assumption: period of that drift
    table_reflectance: float = 0.05     # assumption: specular part of a matte laminate table top
    side_wall_reflectance: float = 0.0  # a shiny board beside the point (0: none)
    side_wall_offset_in: float = 3.0    # its distance from the point; positive: the point's left as seen from the arm

    def validate(self) -> list[str]:
        problems = []
        if self.ambient_lux < 0.0:
            problems.append("room.ambient_lux must not be negative")
        if not 0.0 <= self.flicker_depth <= 1.0:
            problems.append("room.flicker_depth must lie in [0, 1]")
        if not 0.0 <= self.drift_fraction < 1.0:
            problems.append("room.drift_fraction must lie in [0, 1)")
        if self.drift_period_s <= 0.0 or self.flicker_hz <= 0.0:
            problems.append("room.drift_period_s and room.flicker_hz must be positive")
        for name in ("table_reflectance", "side_wall_reflectance"):
            if not 0.0 <= getattr(self, name) < 1.0:
                problems.append(f"room.{name} must lie in [0, 1)")
        if self.side_wall_reflectance > 0.0 and abs(self.side_wall_offset_in) < 0.5:
            problems.append("room.side_wall_offset_in must be at least 0.5 in from the point")
        return problems


@dataclass
class ReceiverParams:
    """The photocell's optics.  Scenario table ``[receiver]``."""
    acceptance_n: float = 2.0    # assumption: a bare cell in a short black sleeve
    aperture_in: float = 0.2     # the cell's 5 mm face: near-field softening

    def validate(self) -> list[str]:
        if self.acceptance_n < 0.0 or not 0.0 < self.aperture_in <= MAX_TRANSDUCER_IN:
            return ["receiver.acceptance_n must not be negative and receiver.aperture_in must lie "
                    f"in (0, {MAX_TRANSDUCER_IN}] in (a 5 mm cell is 0.2 in)"]
        return []


@dataclass(frozen=True, eq=False)
class Mirror:
    """A reflecting plane: a point on it, its unit normal toward the bench, reflectance.

    Mirrors compare by identity: illuminance() asks at every reading
    whether a source's mirror is one the cell is behind, and a field-wise
    comparison there cost about 5 % of a worn search's wall time."""
    point: Vec3
    normal: Vec3
    reflectance: float

    def image(self, p: Vec3) -> Vec3:
        return sub(p, scale(self.normal, 2.0 * dot(sub(p, self.point), self.normal)))

    def image_direction(self, a: Vec3) -> Vec3:
        return sub(a, scale(self.normal, 2.0 * dot(a, self.normal)))

    def in_front(self, p: Vec3) -> bool:
        return dot(sub(p, self.point), self.normal) > 0.0


@dataclass(frozen=True)
class FixedTransducer:
    """Where the transducer at the unknown point sits and looks."""
    point: Vec3
    axis: Vec3      # unit, toward (about) the shoulder
    up: Vec3        # unit, perpendicular to axis: the cluster's "LED 1" side


def led_cluster(centre: Vec3, axis: Vec3, up_hint: Vec3, params: LedParams
                ) -> list[tuple[Vec3, Vec3]]:
    """(position, unit axis) of LEDs 1-4 of a cluster at ``centre`` aimed along ``axis``."""
    up, left = perpendicular_frame(axis, up_hint)
    splay = math.radians(params.splay_deg)
    leds = []
    for side in (up, left, scale(up, -1.0), scale(left, -1.0)):
        leds.append((add(centre, scale(side, params.cluster_radius_in)), tilt(axis, side, splay)))
    return leds


class Optics:
    """Illuminance at the photocell, from the LEDs, their images and the room.

    ``pose_at(t)`` gives the arm's true pose, and ``pointing_at(t)``, if
    given, its fingertip and axis alone, more cheaply (the cell on the hand
    needs no more, at every reading); ``hand_frame_at(t)``, if given, the
    fingertip, axis and up the same way (what the LEDs on the hand need);
    ``fixed`` is the transducer at the
    unknown point.  The A/D card reports LED changes with ``set_leds``.
    Scripted events add lamps (``add_room_light``) or kill LEDs
    (``kill_led``).
    """

    def __init__(self, leds: LedParams, room: RoomParams, receiver: ReceiverParams,
                 fixed: FixedTransducer, hand_carries: str,
                 pose_at: Callable[[float], HandPose], rng: random.Random,
                 pointing_at: Optional[Callable[[float], tuple[Vec3, Vec3]]] = None,
                 hand_frame_at: Optional[Callable[[float], tuple[Vec3, Vec3, Vec3]]] = None
                 ) -> None:
        if hand_carries not in ("cell", "leds"):
            raise ValueError("hand_carries must be 'cell' or 'leds'")
        self.leds = leds
        self.room = room
        self.receiver = receiver
        self.fixed = fixed
        self.hand_carries = hand_carries
        self._pose_at = pose_at
        self._pointing_at = pointing_at or self._pointing_from_pose
        self._hand_frame_at = hand_frame_at or self._hand_frame_from_pose
        self._m = cos_power_for_half_angle(leds.half_angle_deg)
        self._n = receiver.acceptance_n
        self._soft2 = leds.size_in ** 2 + receiver.aperture_in ** 2
        self.led_intensity = tuple(
            leds.intensity_cd * (1.0 + leds.intensity_spread * rng.uniform(-1.0, 1.0))
            for _ in range(LED_COUNT))
        self._flicker_phase = rng.uniform(0.0, 2.0 * math.pi)
        self._drift_phase = rng.uniform(0.0, 2.0 * math.pi)
        self.mirrors = self._mirrors()
        # Each mirror with its plane's point and normal as floats, for illuminance().
        self._mirror_planes = [(mirror, *mirror.point, *mirror.normal) for mirror in self.mirrors]
        # LED history: switch times and the lit tuple from each on.
        self._led_times: list[float] = [0.0]
        self._led_states: list[tuple[bool, ...]] = [(False,) * LED_COUNT]
        self._dead_since: list[float] = [0.0 if (i + 1) in leds.dead else math.inf
                                         for i in range(LED_COUNT)]
        self._lamps: list[tuple[float, float]] = []     # (switched on at, lux added)
        # When lamps switch on and LEDs die, in order (edges() reads them at every reading).
        self._jumps: list[float] = sorted(d for d in self._dead_since if d < math.inf)
        # With the LEDs at the point, their sources never move: build them once.
        self._fixed_sources = (self._sources(led_cluster(fixed.point, fixed.axis, fixed.up, leds))
                               if hand_carries == "cell" else None)

    def _mirrors(self) -> list[Mirror]:
        mirrors = []
        if self.room.table_reflectance > 0.0:
            mirrors.append(Mirror((0.0, 0.0, 0.0), (0.0, 0.0, 1.0), self.room.table_reflectance))
        if self.room.side_wall_reflectance > 0.0:
            # A vertical board parallel to the radius through the point.
            radial = self.fixed.axis
            horizontal_left = cross((0.0, 0.0, 1.0), scale(radial, -1.0))
            if norm(horizontal_left) < 1e-6:       # point straight above the shoulder
                horizontal_left = (0.0, 1.0, 0.0)
            side = unit(horizontal_left)
            offset = self.room.side_wall_offset_in
            wall_point = add(self.fixed.point, scale(side, offset))
            normal = scale(side, -1.0 if offset > 0.0 else 1.0)
            mirrors.append(Mirror(wall_point, normal, self.room.side_wall_reflectance))
        return mirrors

    def _sources(self, leds: Sequence[tuple[Vec3, Vec3]]) -> list[list[tuple]]:
        """Per LED, it and its images, each as the flat tuple illuminance()
        reads: position x, y, z; beam axis x, y, z; intensity times
        LUX_PER_CD_AT_ONE_INCH; the mirror, or None for the LED itself."""
        per_led = []
        for (pos, axis), intensity in zip(leds, self.led_intensity):
            sources = [(*pos, *axis, intensity * LUX_PER_CD_AT_ONE_INCH, None)]
            for mirror in self.mirrors:
                if mirror.in_front(pos):
                    sources.append((*mirror.image(pos), *mirror.image_direction(axis),
                                    intensity * mirror.reflectance * LUX_PER_CD_AT_ONE_INCH,
                                    mirror))
            per_led.append(sources)
        return per_led

    # -- what the card and the events tell us ---------------------------------
    def set_leds(self, lit: tuple[bool, ...], t: float) -> None:
        if t < self._led_times[-1]:
            t = self._led_times[-1]
        if t == self._led_times[-1]:
            self._led_states[-1] = lit
        else:
            self._led_times.append(t)
            self._led_states.append(lit)

    def kill_led(self, number: int, t: float) -> None:
        """LED ``number`` (1-4) gives no light from ``t`` on."""
        if t < self._dead_since[number - 1]:
            if self._dead_since[number - 1] < math.inf:
                self._jumps.remove(self._dead_since[number - 1])
            self._dead_since[number - 1] = t
            bisect.insort(self._jumps, t)

    def add_room_light(self, lux: float, t: float) -> None:
        """A steady lamp adding ``lux`` (at a horizontally facing cell) from ``t`` on."""
        self._lamps.append((t, lux))
        bisect.insort(self._jumps, t)

    def lit_at(self, t: float) -> tuple[bool, ...]:
        """Which LEDs the card drives at ``t`` (a dead LED may be driven and stay dark)."""
        return self._led_states[bisect.bisect_right(self._led_times, t) - 1]

    def edges(self, t0: float, t1: float) -> list[float]:
        """Instants in (t0, t1) where the light jumps: LED switches, lamps, LED deaths."""
        jumps = self._jumps
        extra = jumps[bisect.bisect_right(jumps, t0):bisect.bisect_left(jumps, t1)]
        if t0 >= self._led_times[-1]:
            return extra        # nearly every reading: no LED switched since the one before
        times = self._led_times[bisect.bisect_right(self._led_times, t0):
                                bisect.bisect_left(self._led_times, t1)]
        return sorted(times + extra) if extra else times

    def _moving_sources(self, centre: Vec3, axis: Vec3, up_hint: Vec3) -> list[list[tuple]]:
        """``_sources(led_cluster(centre, axis, up_hint, self.leds))``, the same
        numbers operation for operation, written out: with the LEDs on the
        hand the cluster moves, and this runs at every reading."""
        cx, cy, cz = centre
        ax, ay, az = axis
        hx, hy, hz = up_hint
        # perpendicular_frame(axis, up_hint)
        along = hx * ax + hy * ay + hz * az
        rx, ry, rz = hx - ax * along, hy - ay * along, hz - az * along
        n = math.sqrt(rx * rx + ry * ry + rz * rz)
        if n < 1e-9:
            return self._sources(led_cluster(centre, axis, up_hint, self.leds))
        k = 1.0 / n
        ux, uy, uz = rx * k, ry * k, rz * k
        lx, ly, lz = ay * uz - az * uy, az * ux - ax * uz, ax * uy - ay * ux
        # led_cluster's four LEDs: offset towards each side, tilted towards it
        splay = math.radians(self.leds.splay_deg)
        cs, sn = math.cos(splay), math.sin(splay)
        radius = self.leds.cluster_radius_in
        mirrors = self._mirror_planes
        per_led = []
        for (sx, sy, sz), intensity in zip(((ux, uy, uz), (lx, ly, lz),
                                            (ux * -1.0, uy * -1.0, uz * -1.0),
                                            (lx * -1.0, ly * -1.0, lz * -1.0)),
                                           self.led_intensity):
            px, py, pz = cx + sx * radius, cy + sy * radius, cz + sz * radius
            vx, vy, vz = ax * cs + sx * sn, ay * cs + sy * sn, az * cs + sz * sn
            k = 1.0 / math.sqrt(vx * vx + vy * vy + vz * vz)
            bx, by, bz = vx * k, vy * k, vz * k
            sources = [(px, py, pz, bx, by, bz, intensity * LUX_PER_CD_AT_ONE_INCH, None)]
            for mirror, mx, my, mz, nx, ny, nz in mirrors:
                # Mirror.in_front, image and image_direction
                depth = (px - mx) * nx + (py - my) * ny + (pz - mz) * nz
                if depth > 0.0:
                    twice = 2.0 * depth
                    beam = 2.0 * (bx * nx + by * ny + bz * nz)
                    sources.append((px - nx * twice, py - ny * twice, pz - nz * twice,
                                    bx - nx * beam, by - ny * beam, bz - nz * beam,
                                    intensity * mirror.reflectance * LUX_PER_CD_AT_ONE_INCH,
                                    mirror))
            per_led.append(sources)
        return per_led

    @property
    def led_history(self) -> list[tuple[float, tuple[bool, ...]]]:
        return list(zip(self._led_times, self._led_states))

    # -- the answer -----------------------------------------------------------
    def ambient(self, t: float, facing: Vec3) -> float:
        room = self.room
        level = room.ambient_lux
        for since, lux in self._lamps:
            if t >= since:
                level += lux
        direction = max(0.0, 1.0 + room.ceiling_fraction * facing[2])
        drift = 1.0 + room.drift_fraction * math.sin(
            2.0 * math.pi * t / room.drift_period_s + self._drift_phase)
        flicker = 1.0 + room.flicker_depth * math.cos(
            2.0 * math.pi * room.flicker_hz * t + self._flicker_phase)
        return level * direction * drift * flicker

    def _pointing_from_pose(self, t: float) -> tuple[Vec3, Vec3]:
        pose = self._pose_at(t)
        return pose.tip, pose.axis

    def _hand_frame_from_pose(self, t: float) -> tuple[Vec3, Vec3, Vec3]:
        pose = self._pose_at(t)
        return pose.tip, pose.axis, pose.up

    def receiver_at(self, t: float) -> tuple[Vec3, Vec3]:
        """(position, unit axis) of the photocell at ``t``."""
        if self.hand_carries == "cell":
            return self._pointing_at(t)
        return self.fixed.point, self.fixed.axis

    def illuminance(self, t: float) -> float:
        """Lux reaching the photocell's face at virtual time ``t``."""
        if self.hand_carries == "cell":
            where, facing = self._pointing_at(t)
            per_led = self._fixed_sources
        else:
            where, facing = self.fixed.point, self.fixed.axis
            per_led = self._moving_sources(*self._hand_frame_at(t))
        total = self.ambient(t, facing)
        lit = self.lit_at(t)
        if not any(lit):
            return total
        wx, wy, wz = where
        fx, fy, fz = facing
        # A mirror image counts only while the cell is in front of its mirror
        # (Mirror.in_front, written out: this runs at every reading).
        hidden = None
        for mirror, px, py, pz, nx, ny, nz in self._mirror_planes:
            if not (wx - px) * nx + (wy - py) * ny + (wz - pz) * nz > 0.0:
                hidden = [mirror] if hidden is None else [*hidden, mirror]
        m, n, soft2, sqrt, dead_since = self._m, self._n, self._soft2, math.sqrt, self._dead_since
        for i in range(LED_COUNT):
            if not lit[i] or t >= dead_since[i]:
                continue
            for sx, sy, sz, ax, ay, az, lux_at_one_inch, mirror in per_led[i]:
                if hidden and mirror in hidden:
                    continue
                vx, vy, vz = wx - sx, wy - sy, wz - sz
                d2 = vx * vx + vy * vy + vz * vz
                if d2 == 0.0:
                    continue
                d = sqrt(d2)
                cos_beam = (ax * vx + ay * vy + az * vz) / d
                if cos_beam <= 0.0:
                    continue
                cos_accept = -(fx * vx + fy * vy + fz * vz) / d
                if cos_accept <= 0.0:
                    continue
                total += lux_at_one_inch * cos_beam ** m * cos_accept ** n / (d2 + soft2)
        return total
