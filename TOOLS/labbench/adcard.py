"""The lab's A/D, D/A and 8255 card at I/O ports 768-783 (handout Appendix C).

The card answers ``inp(port, now)`` and ``out(port, value, now)``, the
PortDevice protocol of ``qbasic/host.py`` (implemented structurally: this
package never imports the interpreter).  ``AdCard.PORTS`` is the range a
PortBus attaches it to.

Port map, as Appendix C's table has it:

====  ======================================  ==================================
port  read                                    write
====  ======================================  ==================================
768   bit 7 = NOT busy, bits 3-4 gain,        bits 0-2 channel, bits 3-4 gain
      bits 0-2 channel (bits 5-6 read 0)      (bits 5-7 ignored)
770   low byte of the PREVIOUS conversion,    ignored
      and starts a new conversion
771   high nibble of that conversion          ignored
      (bits 4-7 read 0)
772   8255 port A                             8255 port A
773   8255 port B                             8255 port B
774   8255 port C (LEDs on bits 7-4)          8255 port C
775   floating bus (255): the 8255's          8255 control: mode byte (bit 7 = 1)
      control register cannot be read         or port C bit set/reset (bit 7 = 0)
776+  transfers DACn's holding register to    DACn holding register, high nibble
 n    its output; reads the floating bus
780+  floating bus (255)                      DACn holding register, low byte
 n
769   floating bus (255): not on the card     ignored
====  ======================================  ==================================

The converter
    12 bits, offset binary: code = 2048 + V * gain * 409.6, clipped to
    0..4095, so gain 1 spans -5..+5 V and gains 2, 4, 8 a half, a quarter
    and an eighth of that.  The input is sampled at the instant a read of 770
    starts the conversion (sample-and-hold), and the result is ready
    ``conversion_time_s`` later: 25 us, the maximum conversion time of the
    AD574A, the standard 12-bit successive-approximation converter of such
    cards.  Until then 768 reads with bit 7 low.  Assumption, as for
    AD574-class converters (a conversion cannot be restarted once begun): a
    read of 770 while a conversion is still running returns the previous
    result's low byte and does not start another.

The 8255
    Mode 0 as Appendix C's table describes it: in a mode byte, bit 4 makes
    port A an input, bit 1 port B, bit 3 port C's high nibble and bit 0 its low
    nibble; all 16 combinations of the table are honoured.  Writing a mode byte
    clears every output latch (as the 8255 does); on power-up every port is an
    input.  Ports configured as inputs read ``pio_input_value`` (255: the
    card's unconnected lines float high) and ignore writes.  Modes 1 and 2
    (bits 2, 5, 6) are not modelled: their direction bits are honoured as in
    mode 0 and a warning is recorded.

The LEDs
    LEDs 1-4 hang on port C bits 7, 6, 5, 4 (LED 1 = bit 7, a logic 1 lights
    it) and light only while port C's high nibble is an output.  Every change
    of what is lit is reported to ``on_leds(lit, now)`` with ``lit`` a tuple of
    four booleans, LED 1 first.

The D/A converters
    Four 12-bit holding registers, loaded by the writes above and moved to the
    outputs only by a read of 776-779.  Nothing on the Lab 1 bench is wired to
    the outputs; their codes and voltages are kept for the trace and tests.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass
from typing import Callable, NamedTuple, Optional

BASE = 768
STATUS = 768          # mux/gain write, status read
AD_LOW = 770          # low byte read; a read starts a conversion
AD_HIGH = 771         # high nibble read
PIO_A, PIO_B, PIO_C, PIO_CONTROL = 772, 773, 774, 775
DAC_TRANSFER = 776    # 776-779: read transfers, write high nibble
DAC_LOW = 780         # 780-783: write low byte

FLOATING_BUS = 0xFF
COUNTS_PER_VOLT = 4096 / 10.0   # 12 bits over -5..+5 V at gain 1
ZERO_CODE = 2048
MAX_CODE = 4095
GAINS = (1, 2, 4, 8)
LED_COUNT = 4


@dataclass
class AdCardParams:
    """The card.  Every field can be set in a scenario's ``[adcard]`` table."""
    conversion_time_s: float = 25e-6   # AD574A datasheet: 25 us maximum conversion time
    noise_lsb: float = 0.5             # assumption: rms converter noise, counts (typical 12-bit SAR front end)
    floating_input_v: float = 0.0      # assumption: unused channels sit near 0 V (input bias into the source resistance)
    floating_noise_v: float = 0.001    # assumption: rms pick-up on an unconnected channel, volts
    pio_input_value: int = 255         # assumption: unconnected 8255 input lines float high

    def validate(self) -> list[str]:
        problems = []
        if not 0.0 < self.conversion_time_s <= 0.01:
            problems.append("adcard.conversion_time_s must lie in (0, 0.01] s "
                            "(12-bit converters of the era took 10-100 us)")
        if self.noise_lsb < 0.0 or self.floating_noise_v < 0.0:
            problems.append("adcard noise levels must not be negative")
        if not 0 <= self.pio_input_value <= 255:
            problems.append("adcard.pio_input_value must be a byte, 0-255")
        return problems


class Conversion(NamedTuple):
    """One A/D conversion, for the trace."""
    t: float          # sampling instant (the read of 770 that started it)
    channel: int
    gain: int         # 1, 2, 4 or 8
    volts: float      # input voltage sampled (before gain)
    code: int         # 0..4095


class AdCard:
    """The card at ports 768-783.

    ``channel_voltage(channel, t)`` gives the analog input of a channel at the
    sampling instant (the bench wires channel 0 to the photocell);
    ``on_leds(lit, t)`` hears every change of the lit LEDs;
    ``on_conversion(conversion)``, if given, hears every conversion started.
    """

    PORTS = range(768, 784)

    def __init__(self, params: AdCardParams,
                 channel_voltage: Callable[[int, float], float],
                 rng: random.Random,
                 on_leds: Optional[Callable[[tuple[bool, ...], float], None]] = None,
                 on_conversion: Optional[Callable[[Conversion], None]] = None) -> None:
        self.params = params
        self._channel_voltage = channel_voltage
        self._rng = rng
        self._on_leds = on_leds
        self._on_conversion = on_conversion
        # Converter
        self.channel = 0
        self.gain_bits = 0
        self._result = ZERO_CODE            # last completed conversion (power-up: mid-scale)
        self._pending: Optional[int] = None  # code of the conversion running, if any
        self._ready_at = 0.0
        # D/A
        self.dac_holding = [ZERO_CODE] * 4
        self.dac_output = [ZERO_CODE] * 4
        # 8255: power-up is all inputs, latches clear
        self.mode_byte = 0x9B               # 155: every port an input
        self._latch = {PIO_A: 0, PIO_B: 0, PIO_C: 0}
        self._lit: tuple[bool, ...] = (False,) * LED_COUNT
        # Card misuse that is harmless to the hardware (time, text); each kind once.
        self.warnings: list[tuple[float, str]] = []
        self._warned: set[str] = set()
        self.conversions = 0

    # -- the PortDevice protocol ---------------------------------------------
    def inp(self, port: int, now: float) -> int:
        if self._pending is not None and now >= self._ready_at:    # _finish_conversion
            self._result = self._pending
            self._pending = None
        if port == STATUS:
            not_busy = 0 if self._pending is not None else 0x80
            return not_busy | (self.gain_bits << 3) | self.channel
        if port == AD_LOW:
            low = self._result & 0xFF
            if self._pending is None:
                self._start_conversion(now)
            return low
        if port == AD_HIGH:
            return (self._result >> 8) & 0x0F
        if port in (PIO_A, PIO_B, PIO_C):
            return self._pio_read(port)
        if DAC_TRANSFER <= port < DAC_TRANSFER + 4:
            n = port - DAC_TRANSFER
            self.dac_output[n] = self.dac_holding[n]
        return FLOATING_BUS

    def out(self, port: int, value: int, now: float) -> None:
        value &= 0xFF
        if port == STATUS:
            self.channel = value & 0x07
            self.gain_bits = (value >> 3) & 0x03
        elif port in (PIO_A, PIO_B, PIO_C):
            self._pio_write(port, value, now)
        elif port == PIO_CONTROL:
            self._pio_control(value, now)
        elif DAC_TRANSFER <= port < DAC_TRANSFER + 4:
            n = port - DAC_TRANSFER
            self.dac_holding[n] = ((value & 0x0F) << 8) | (self.dac_holding[n] & 0xFF)
        elif DAC_LOW <= port < DAC_LOW + 4:
            n = port - DAC_LOW
            self.dac_holding[n] = (self.dac_holding[n] & 0xF00) | value
        # 769, 770, 771: nothing on the card listens to writes.

    # -- converter ------------------------------------------------------------
    @property
    def gain(self) -> int:
        return GAINS[self.gain_bits]

    def busy(self, now: float) -> bool:
        self._finish_conversion(now)
        return self._pending is not None

    def _finish_conversion(self, now: float) -> None:
        if self._pending is not None and now >= self._ready_at:
            self._result = self._pending
            self._pending = None

    def _start_conversion(self, now: float) -> None:
        p = self.params
        channel, gain = self.channel, GAINS[self.gain_bits]
        if channel == 0:
            volts = self._channel_voltage(0, now)
        else:
            volts = p.floating_input_v + p.floating_noise_v * self._rng.gauss(0.0, 1.0)
        counts = ZERO_CODE + volts * gain * COUNTS_PER_VOLT
        noise_lsb = p.noise_lsb
        if noise_lsb > 0.0:
            counts += noise_lsb * self._rng.gauss(0.0, 1.0)
        code = math.floor(counts + 0.5)
        if code > MAX_CODE:
            code = MAX_CODE
        elif code < 0:
            code = 0
        self._pending = code
        self._ready_at = now + p.conversion_time_s
        self.conversions += 1
        if self._on_conversion is not None:
            self._on_conversion(Conversion(now, channel, gain, volts, code))

    # -- D/A --------------------------------------------------------------------
    def dac_volts(self, n: int) -> float:
        """Output voltage of DAC ``n`` (0-3), as last transferred."""
        return (self.dac_output[n] - ZERO_CODE) / COUNTS_PER_VOLT

    # -- 8255 -------------------------------------------------------------------
    def _output_mask(self, port: int) -> int:
        """Which bits of ``port`` are outputs under the current mode byte."""
        mode = self.mode_byte
        if port == PIO_A:
            return 0x00 if mode & 0x10 else 0xFF
        if port == PIO_B:
            return 0x00 if mode & 0x02 else 0xFF
        high = 0x00 if mode & 0x08 else 0xF0
        low = 0x00 if mode & 0x01 else 0x0F
        return high | low

    def _pio_read(self, port: int) -> int:
        out_mask = self._output_mask(port)
        return (self._latch[port] & out_mask) | (self.params.pio_input_value & ~out_mask & 0xFF)

    def _pio_write(self, port: int, value: int, now: float) -> None:
        out_mask = self._output_mask(port)
        if out_mask != 0xFF and value & ~out_mask & 0xFF:
            self._warn(now, f"input-write-{port}",
                       f"OUT {port},{value}: bits {value & ~out_mask & 0xFF} go to lines "
                       f"configured as inputs and are lost (first time only)")
        self._latch[port] = (self._latch[port] & ~out_mask) | (value & out_mask)
        if port == PIO_C:
            self._update_leds(now)

    def _pio_control(self, value: int, now: float) -> None:
        if value & 0x80:
            if value & 0x64:
                self._warn(now, "mode-1-2", f"OUT 775,{value}: 8255 modes 1 and 2 are not "
                                            f"modelled; ports are set as in mode 0")
            self.mode_byte = value
            self._latch = {PIO_A: 0, PIO_B: 0, PIO_C: 0}
        else:
            # Bit set/reset of one port C line: bits 1-3 choose it, bit 0 is its level.
            bit = 1 << ((value >> 1) & 0x07)
            if value & 0x01:
                self._latch[PIO_C] |= bit
            else:
                self._latch[PIO_C] &= ~bit
        self._update_leds(now)

    def _warn(self, now: float, kind: str, text: str) -> None:
        if kind not in self._warned:
            self._warned.add(kind)
            self.warnings.append((now, text))

    @property
    def leds(self) -> tuple[bool, ...]:
        """LEDs 1-4, lit or not."""
        return self._lit

    def _update_leds(self, now: float) -> None:
        driven = self._latch[PIO_C] & self._output_mask(PIO_C)
        lit = tuple(bool(driven & (0x80 >> i)) for i in range(LED_COUNT))
        if lit != self._lit:
            self._lit = lit
            if self._on_leds is not None:
                self._on_leds(lit, now)
