"""The photoresistor circuit on analog channel 0: a CdS cell in a divider.

The part
    A GL5528-class CdS cell (5 mm, the commonest hobby/lab part): resistance
    ``R = R10 * (E / 10 lux) ** -gamma`` with R10 = 10-20 kOhm at 10 lux
    (we take 15 kOhm), gamma about 0.6, and a dark resistance of about
    1 MOhm (specified 10 s after the light goes off).  The dark limit is
    modelled as a parallel conductance, so that the cell never exceeds it:
    ``G = 1 / R_dark + (E / 10) ** gamma / R10``.

The circuit (assumption; the handout only says "no light gives zero volts,
more light a rising, non-linear voltage")
    The cell runs from the card's +5 V to the analog input, and a 10 kOhm
    load resistor runs from the input to ground::

        +5 V --[ CdS ]--+-- channel 0
                        |
                      [10k]
                        |
                       GND

    ``V = 5 V * R_load / (R_load + R_cell)``: about 0.05 V in the dark,
    2.5 V at 10 lux (cell about equal to the load), approaching 5 V in bright
    light.  The A/D card sees only non-negative voltages, codes 2048-4095 at
    gain 1.

The dynamics
    Photoconductors answer light faster than darkness: the free carriers are
    made at once but recombine slowly, through traps of several depths, so
    the answer has a fast part and a slow part.  We model the conductance as
    the sum of two first-order lags toward the steady value:

    * a fast share (``fast_fraction``, assumption 15 %) with a few ms time
      constant both ways: what lets a CdS cell show the 120 Hz ripple of
      fluorescent light;
    * the rest with a short time constant while rising (light increasing,
      tens of ms) and a long one while falling (hundreds of ms).  Datasheets
      quote 20-60 ms both ways at 10 lux; they disagree on which is which, and
      all agree a cell recovers slowly after bright light, so we take 15 ms up
      and 250 ms down.

Evaluation
    The cell is evaluated lazily.  Between two readings the lag is integrated
    over the illuminance history with substeps of at most ``max_substep_s``
    (2 ms: a quarter of the 8.3 ms period of 120 Hz room-light flicker, and
    one substep per reading for a search reading every millisecond): within a
    substep the illuminance is taken as constant at its midpoint value and the
    first-order step is exact.  Substeps break at the instants the light
    jumps (an LED switched), so a switch acts at its true time.  History older
    than eight slow time constants is forgotten (it changes the state by less
    than exp(-8), 0.03 %), so a long gap between readings costs no more than a
    few seconds of substeps.

Noise
    Each reading carries a small random relative fluctuation of the cell's
    conductance (generation-recombination and 1/f noise of the cell,
    assumption: 0.2 % rms), drawn from the bench's seeded generator.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Callable, Sequence

# Steady-state memory of the lag, in units of the slow time constant.
_MEMORY_TIME_CONSTANTS = 8.0


@dataclass
class PhotocellParams:
    """The cell and its divider.  Every field can be set in a scenario's
    ``[photocell]`` table."""
    r10_ohm: float = 15000.0       # GL5528 datasheet: 10-20 kOhm at 10 lux (midpoint)
    gamma: float = 0.6             # GL5528 datasheet: about 0.6 (log R / log E slope)
    dark_ohm: float = 1.0e6        # GL5528 datasheet: 1 MOhm, 10 s after light off
    supply_v: float = 5.0          # assumption: the card's +5 V rail feeds the cell
    load_ohm: float = 10000.0      # assumption: load resistor to ground, near R10 for the steepest slope
    rise_tau_s: float = 0.015      # assumption from datasheets (20-60 ms at 10 lux): slow part, more light
    decay_tau_s: float = 0.250     # assumption: slow part, less light (hundreds of ms)
    fast_fraction: float = 0.15    # assumption: share of the answer that follows within a few ms
    fast_tau_s: float = 0.002      # assumption: time constant of that fast share, both ways
    noise_fraction: float = 0.002  # assumption: rms relative conductance noise per reading
    max_substep_s: float = 0.002   # integration substep; a quarter of the 8.3 ms flicker period

    def validate(self) -> list[str]:
        """Plain-words problems with these values (empty when they make sense)."""
        problems = []
        # Resistances of real parts; a 1e-308 ohm cell overflows the divider.
        for name in ("r10_ohm", "dark_ohm", "load_ohm"):
            if not 1.0 <= getattr(self, name) <= 1e12:
                problems.append(f"photocell.{name} must lie between 1 ohm and 1e12 ohm")
        if not 0.0 < self.supply_v <= 1000.0:
            problems.append("photocell.supply_v must lie in (0, 1000] V")
        for name in ("rise_tau_s", "decay_tau_s", "fast_tau_s"):
            if not 1e-4 <= getattr(self, name) <= 60.0:
                problems.append(f"photocell.{name} must lie between 0.1 ms and 60 s")
        if not 1e-4 <= self.max_substep_s <= 0.01:
            problems.append("photocell.max_substep_s must lie between 0.1 ms and 10 ms")
        if not 0.0 < self.gamma < 2.0:
            problems.append("photocell.gamma must lie between 0 and 2")
        if not 0.0 <= self.fast_fraction <= 1.0:
            problems.append("photocell.fast_fraction must lie in [0, 1]")
        if self.noise_fraction < 0.0:
            problems.append("photocell.noise_fraction must not be negative")
        return problems


class Photocell:
    """A CdS cell in its divider, lit by ``illuminance(t)`` (lux at the cell).

    ``edges(t0, t1)`` lists, in order, the instants in (t0, t1) where the
    light jumps (LEDs switched, lamps switched on): integration breaks there.

    ``voltage(t)`` is what the A/D card's input sees at virtual time ``t``.
    Times must not go backwards between calls (the bench's clock never does);
    a call for an earlier time returns the cell's value at its latest time.
    """

    def __init__(self, params: PhotocellParams, illuminance: Callable[[float], float],
                 rng: random.Random,
                 edges: Callable[[float, float], Sequence[float]] = lambda t0, t1: ()) -> None:
        self.params = params
        self._illuminance = illuminance
        self._edges = edges
        self._rng = rng
        self._dark_g = 1.0 / params.dark_ohm
        self._lit_g_per_lux_power = 1.0 / params.r10_ohm / (10.0 ** params.gamma)
        self._memory_s = _MEMORY_TIME_CONSTANTS * max(params.rise_tau_s, params.decay_tau_s)
        self._t: float | None = None      # time of the state below; None before the first reading
        # Each share tracks the full steady conductance; the cell is their weighted sum.
        self._g_fast = self._dark_g
        self._g_slow = self._dark_g
        self.substeps = 0                 # integration work done so far (for the benchmark)

    # -- the cell's physics ---------------------------------------------------
    def steady_conductance(self, lux: float) -> float:
        """Conductance after a long time at illuminance ``lux``."""
        if lux <= 0.0:
            return self._dark_g
        return self._dark_g + self._lit_g_per_lux_power * lux ** self.params.gamma

    def divider_voltage(self, conductance: float) -> float:
        """Output of the divider for a given cell conductance."""
        p = self.params
        x = p.load_ohm * conductance
        return p.supply_v * x / (1.0 + x)

    def steady_voltage(self, lux: float) -> float:
        return self.divider_voltage(self.steady_conductance(lux))

    # -- lazy integration -----------------------------------------------------
    def _advance(self, t: float) -> None:
        if self._t is None or t - self._t > self._memory_s:
            # Nothing before this instant still matters: start from rest there.
            start = t - self._memory_s if self._t is not None else t
            self._g_fast = self._g_slow = self.steady_conductance(self._illuminance(start))
            self._t = start
        if t <= self._t:
            return
        # Integrate piece by piece between the instants where the light jumps,
        # so that a switched LED takes effect at its true time, not a substep later.
        edges = self._edges(self._t, t)
        if not edges:
            self._integrate(self._t, t)     # nearly every reading: no jump since the last
        else:
            bounds = [self._t, *edges, t]
            for begin, end in zip(bounds, bounds[1:]):
                if end > begin:
                    self._integrate(begin, end)
        self._t = t

    def _integrate(self, begin: float, end: float) -> None:
        p = self.params
        gap = end - begin
        steps = math.ceil(gap / p.max_substep_s - 1e-9)
        if steps < 1:
            steps = 1
        dt = gap / steps
        rise_keep = math.exp(-dt / p.rise_tau_s)
        decay_keep = math.exp(-dt / p.decay_tau_s)
        fast_keep = math.exp(-dt / p.fast_tau_s)
        fast, slow = self._g_fast, self._g_slow
        illuminance, dark_g, lit_g, gamma = (self._illuminance, self._dark_g,
                                             self._lit_g_per_lux_power, p.gamma)
        t_mid = begin + 0.5 * dt
        for _ in range(steps):
            lux = illuminance(t_mid)    # steady_conductance(lux), written out
            target = dark_g + lit_g * lux ** gamma if lux > 0.0 else dark_g
            fast = target + (fast - target) * fast_keep
            slow = target + (slow - target) * (rise_keep if target > slow else decay_keep)
            t_mid += dt
        self._g_fast, self._g_slow = fast, slow
        self.substeps += steps

    def conductance(self, t: float) -> float:
        """The cell's noiseless conductance at ``t``."""
        self._advance(t)
        share = self.params.fast_fraction
        return share * self._g_fast + (1.0 - share) * self._g_slow

    def voltage(self, t: float) -> float:
        """One noisy reading of the divider's output at ``t``, volts."""
        p = self.params
        self._advance(t)        # conductance(t) and divider_voltage(g), written out
        g = p.fast_fraction * self._g_fast + (1.0 - p.fast_fraction) * self._g_slow
        if p.noise_fraction > 0.0:
            g *= max(0.0, 1.0 + p.noise_fraction * self._rng.gauss(0.0, 1.0))
        x = p.load_ohm * g
        return p.supply_v * x / (1.0 + x)
