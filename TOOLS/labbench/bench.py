"""The lab bench assembled from a scenario: robot, card, optics, trace, verdict.

``Bench(scenario)`` builds every part from the scenario's parameter tables and
one seed tree (``scenario.seeds``: one seed per part, derived from the master
seed unless pinned), and wires them together:

* ``bench.robot``       -- the TeachMover on COM2 (a SerialDevice);
* ``bench.card``        -- the A/D-D/A-8255 card, with ``bench.card_ports``
  (768-783) for a PortBus;
* ``bench.keyboard_script`` -- the scenario's PC keys as ``(time, key)``
  pairs for a ScriptedKeyboard;
* ``bench.pc_cost``     -- the scenario's overrides of the PC's cost model;
* ``bench.target``      -- where the unknown point really is;
* ``bench.trace``       -- what happened (see :class:`Trace`);
* ``bench.verdict(...)`` -- the run judged (see :class:`Verdict`).

The card's channel 0 is the photocell; the photocell is lit by the optics; the
optics follow the robot's true pose and the LEDs the card drives.  All of it
runs lazily on the PC's virtual clock: nothing happens between device calls.
"""

from __future__ import annotations

import json
import math
import random
from dataclasses import asdict, dataclass, field
from typing import Any, Optional, Sequence

from . import kinematics, mechanics
from .adcard import AdCard, Conversion
from .optics import Optics
from .photocell import Photocell
from .scenario import Scenario, ScenarioError
from .target import Target, place_target
from .teachmover import KEY_STOP, PendantPress, TeachMover

# Issue 5's definition of a successful run.
SUCCESS_DISTANCE_IN = 0.3
SUCCESS_TIME_S = 0.11


class Trace:
    """The run's record, kept cheap.

    Every conversion is kept as a ``(t, channel, gain, code)`` tuple; the true
    pose (joint angles and fingertip) is sampled at conversions no more often
    than every ``pose_interval_s`` of virtual time, and at the start and end of
    every move.  Commands, moves and LED switching are not copied: the robot's
    and the optics' own logs are read when the trace is exported.
    """

    def __init__(self, bench: "Bench", pose_interval_s: float = 0.01) -> None:
        self._bench = bench
        self.pose_interval_s = pose_interval_s
        self.conversions: list[tuple[float, int, int, int]] = []
        self._pose_times: list[float] = []
        self._last_pose_t = -math.inf

    def conversion(self, c: Conversion) -> None:
        self.conversions.append((c.t, c.channel, c.gain, c.code))
        if c.t - self._last_pose_t >= self.pose_interval_s:
            self._pose_times.append(c.t)
            self._last_pose_t = c.t

    def pose_times(self) -> list[float]:
        move_bounds = [t for entry in self._bench.robot.trace if entry.kind == "move"
                       for t in (entry.t, entry.end) if t is not None]
        return sorted(set(self._pose_times) | set(move_bounds))

    def to_dict(self) -> dict[str, Any]:
        """JSON-able columns: conversions, poses, LED switching, commands."""
        robot, optics = self._bench.robot, self._bench.optics
        poses = [robot.pose(t) for t in self.pose_times()]
        return {
            "conversions": {
                "t": [c[0] for c in self.conversions],
                "channel": [c[1] for c in self.conversions],
                "gain": [c[2] for c in self.conversions],
                "code": [c[3] for c in self.conversions],
            },
            "poses": {
                "t": [p.t for p in poses],
                "joints_rad": [list(p.joints) for p in poses],
                "tip_in": [list(p.tip) for p in poses],
                "axis": [list(p.axis) for p in poses],
            },
            "leds": [{"t": t, "lit": [i + 1 for i, on in enumerate(lit) if on]}
                     for t, lit in optics.led_history],
            "robot": [{"t": e.t, "kind": e.kind, "text": e.text, "end": e.end, "ack": e.ack}
                      for e in robot.trace],
        }


@dataclass
class Verdict:
    """A run judged against the truth.  ``to_dict()`` is JSON-able; ``text()``
    says it in words."""
    scenario: str
    master_seed: int
    target_in: list[float]
    target_azimuth_deg: float
    target_elevation_deg: float
    hand_in: list[float]                  # true fingertip at the final arrival
    hand_error_in: float
    claimed_in: Optional[list[float]]
    claimed_error_in: Optional[float]
    search_start_s: Optional[float]
    arrival_s: Optional[float]            # end of the last motion
    bench_seconds: Optional[float]        # arrival - search start
    claimed_seconds: Optional[float]
    time_error_s: Optional[float]
    direct_move_s: Optional[float]        # lower bound: one direct move at the fastest no-slip speed
    violations: list[dict[str, Any]] = field(default_factory=list)
    warnings: list[dict[str, Any]] = field(default_factory=list)
    conversions: int = 0
    success: bool = False
    failures: list[str] = field(default_factory=list)
    # Where the controller's registers put the fingertip at the end, and how far
    # that is from where it really is: the best any program that trusts the
    # registers (an open-loop arm has nothing else) can claim.
    registers_in: Optional[list[float]] = None
    register_error_in: Optional[float] = None

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    def to_json(self, indent: Optional[int] = 2) -> str:
        return json.dumps(self.to_dict(), indent=indent)

    def text(self) -> str:
        def xyz(v: Sequence[float]) -> str:
            return "X={:.2f} Y={:.2f} Z={:.2f} in".format(*v)

        def secs(v: Optional[float]) -> str:
            return "-" if v is None else f"{v:.3f} s"

        lines = [f"Scenario {self.scenario} (seed {self.master_seed})",
                 f"  The point was at   {xyz(self.target_in)} "
                 f"(azimuth {self.target_azimuth_deg:.1f} deg, elevation "
                 f"{self.target_elevation_deg:.1f} deg)",
                 f"  The hand ended at  {xyz(self.hand_in)}: "
                 f"{self.hand_error_in:.3f} in from the point"]
        if self.registers_in is not None:
            lines.append(f"  Its registers said {xyz(self.registers_in)}: "
                         f"{self.register_error_in:.3f} in from where it really was")
        if self.claimed_in is None:
            lines.append("  The program claimed no coordinates.")
        else:
            lines.append(f"  The program said   {xyz(self.claimed_in)}: "
                         f"{self.claimed_error_in:.3f} in from the point")
        lines.append(f"  Time line: search start {secs(self.search_start_s)}, final arrival "
                     f"{secs(self.arrival_s)}, search took {secs(self.bench_seconds)}")
        if self.claimed_seconds is not None:
            lines.append(f"  The program said it took {secs(self.claimed_seconds)} "
                         f"(off by {secs(self.time_error_s)})")
        if self.direct_move_s is not None:
            ratio = ""
            if self.bench_seconds and self.direct_move_s > 0.0:
                ratio = f"; the search took {self.bench_seconds / self.direct_move_s:.1f} times that"
            lines.append(f"  A direct move from the start pose would take "
                         f"{self.direct_move_s:.3f} s{ratio}")
        lines.append(f"  Converter readings: {self.conversions}")
        if self.violations:
            lines.append(f"  Protocol violations ({len(self.violations)}):")
            lines += [f"    {v['t']:.3f} s  {v['source']}: {v['text']}" for v in self.violations]
        else:
            lines.append("  No protocol violations.")
        for w in self.warnings:
            lines.append(f"  Note at {w['t']:.3f} s  {w['source']}: {w['text']}")
        if self.success:
            lines.append("  SUCCESS")
        else:
            lines.append("  NOT A SUCCESS: " + "; ".join(self.failures))
        return "\n".join(lines)


class Bench:
    """Every part of the lab bench for one run of one scenario."""

    def __init__(self, scenario: Scenario) -> None:
        self.scenario = scenario
        s = scenario
        seeds = s.seeds
        self.geometry = s.section("geometry")
        target_params = s.section("target")
        try:
            self.target: Target = place_target(target_params, random.Random(seeds["target"]),
                                               self.geometry)
            pendant = [PendantPress(e.t, e.args["key"], e.args["hold"])
                       for e in s.events_of("pendant_key")]
            pendant += [PendantPress(e.t, KEY_STOP) for e in s.events_of("stop")]
            self.robot = TeachMover(s.section("firmware"), s.section("mechanics"),
                                    seed=seeds["robot"], pendant=pendant, geometry=self.geometry)
        except (ValueError, ArithmeticError) as error:
            # The robot's and the target's own checks of values the format cannot judge
            # (a coordination mode, a zero baud rate, an unreachable point).
            raise ScenarioError(f"{s.name}: {error or type(error).__name__}") from None
        self.optics = Optics(s.section("leds"), s.section("room"), s.section("receiver"),
                             self.target.fixed, target_params.hand_carries, self.robot.pose,
                             random.Random(seeds["optics"]), pointing_at=self.robot.arm.pointing,
                             hand_frame_at=self.robot.arm.hand_frame)
        for event in s.events_of("room_light"):
            self.optics.add_room_light(event.args["lux"], event.t)
        for event in s.events_of("dead_led"):
            self.optics.kill_led(event.args["led"], event.t)
        self.photocell = Photocell(s.section("photocell"), self.optics.illuminance,
                                   random.Random(seeds["photocell"]), self.optics.edges)
        self.trace = Trace(self)
        self.card = AdCard(s.section("adcard"), self._channel_voltage,
                           random.Random(seeds["adcard"]), on_leds=self.optics.set_leds,
                           on_conversion=self.trace.conversion)
        self.card_ports = AdCard.PORTS
        self.keyboard_script = _keys(s.events_of("pc_key"))
        self.pc_cost = dict(s.pc_cost)

    def _channel_voltage(self, channel: int, t: float) -> float:
        # The card asks only for channel 0; the others are its own floating inputs.
        return self.photocell.voltage(t)

    # -- the verdict ------------------------------------------------------------
    def direct_move_time(self, start: float) -> Optional[float]:
        """Seconds one direct coordinated move at the fastest no-slip speed takes
        from the arm's true pose at ``start`` to the point, the hand pointing
        along the radius; ``None`` if no such pose passes the range checks."""
        start_angles = self.robot.pose(start).joints
        _, roll = kinematics.pitch_roll(start_angles)
        x, y, z = self.target.point
        pitch = math.radians(self.target.elevation_deg)
        for keep_roll in (roll, 0.0):
            try:
                end_angles = kinematics.backward(x, y, z, pitch, keep_roll,
                                                 cartesian_roll=False, geometry=self.geometry)
            except kinematics.ReachError:
                continue
            return mechanics.direct_move_time(start_angles, end_angles,
                                              self.scenario.section("mechanics"), self.geometry,
                                              self.scenario.section("firmware").max_speed_code)
        return None

    def verdict(self, claimed_xyz: Optional[Sequence[float]] = None,
                claimed_seconds: Optional[float] = None,
                search_start: Optional[float] = None,
                end_time: Optional[float] = None) -> Verdict:
        """Judge the run.

        ``claimed_xyz``: the coordinates the program displayed (``None``: it
        claimed none); ``claimed_seconds``: the search time it displayed;
        ``search_start``: virtual time of the key press that started the
        search; ``end_time``: when the run ended (default: the final arrival).
        Success is issue 5's: claimed point and true hand both within 0.3 in of
        the point, claimed time within 0.11 s of the bench's, no violation.
        """
        arrival = self.robot.last_arrival_time()
        final = arrival if arrival is not None else (end_time or 0.0)
        hand = self.robot.pose(final).tip
        point = self.target.point
        hand_error = _distance(hand, point)
        claimed = None if claimed_xyz is None else [float(c) for c in claimed_xyz]
        claimed_error = None if claimed is None else _distance(claimed, point)
        try:
            believed = list(kinematics.forward_from_registers(self.robot.registers[:5],
                                                              self.geometry).tip)
        except (ValueError, ArithmeticError):        # registers no arm could hold
            believed = None
        believed_error = None if believed is None else _distance(believed, hand)
        bench_seconds = (arrival - search_start
                         if arrival is not None and search_start is not None else None)
        time_error = (abs(claimed_seconds - bench_seconds)
                      if claimed_seconds is not None and bench_seconds is not None else None)
        violations = [{"t": t, "source": "robot", "text": text}
                      for t, text in sorted(self.robot.violations + self.robot.unread_answers(end_time))]
        warnings = sorted([{"t": t, "source": "card", "text": text} for t, text in self.card.warnings]
                          + [{"t": t, "source": "robot", "text": text}
                             for t, text in self.robot.arm.notes], key=lambda w: w["t"])

        failures = []
        if claimed is None:
            failures.append("no coordinates claimed")
        elif claimed_error > SUCCESS_DISTANCE_IN:
            failures.append(f"claimed point {claimed_error:.3f} in off (limit {SUCCESS_DISTANCE_IN})")
        if hand_error > SUCCESS_DISTANCE_IN:
            failures.append(f"hand {hand_error:.3f} in off (limit {SUCCESS_DISTANCE_IN})")
        if search_start is None:
            failures.append("no search start known")
        elif arrival is None:
            failures.append("the arm never moved")
        if claimed_seconds is None:
            failures.append("no time claimed")
        elif time_error is not None and time_error > SUCCESS_TIME_S:
            failures.append(f"claimed time {time_error:.3f} s off (limit {SUCCESS_TIME_S})")
        if violations:
            failures.append(f"{len(violations)} protocol violation(s)")

        return Verdict(
            scenario=self.scenario.name, master_seed=self.scenario.master_seed,
            target_in=list(point), target_azimuth_deg=self.target.azimuth_deg,
            target_elevation_deg=self.target.elevation_deg,
            hand_in=list(hand), hand_error_in=hand_error,
            claimed_in=claimed, claimed_error_in=claimed_error,
            search_start_s=search_start, arrival_s=arrival, bench_seconds=bench_seconds,
            claimed_seconds=claimed_seconds, time_error_s=time_error,
            direct_move_s=self.direct_move_time(search_start if search_start is not None else 0.0),
            violations=violations, warnings=warnings,
            conversions=self.card.conversions, success=not failures, failures=failures,
            registers_in=believed, register_error_in=believed_error)


def _distance(a: Sequence[float], b: Sequence[float]) -> float:
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def _keys(events: Sequence[Any]) -> list[tuple[float, str]]:
    """PC keys as ``(time, key)``; CHR$(0) and the next character are one key."""
    script = []
    for event in events:
        text = event.args["keys"]
        i = 0
        while i < len(text):
            width = 2 if text[i] == "\0" and i + 1 < len(text) else 1
            script.append((event.t, text[i:i + width]))
            i += width
    return script
