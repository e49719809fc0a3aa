"""The executing machine: the statement loop, error trapping, events, and the
statements that talk to devices.

A compiled procedure is a :class:`Code`: a flat list of statement functions
``op(frame) -> None | int``.  ``None`` means "go on with the next statement",
an int is the index of the next statement, and :data:`LEAVE` (-1) leaves the
procedure.  :meth:`Machine.execute` runs one Code on one frame; a SUB call is
a nested ``execute``.  Frames are Python lists: slot 0 holds the frame's
GOSUB return stack, the others hold variables (module-level variables live
in the global list ``G``, which is also the module code's frame).

Error trapping works at statement granularity: a :class:`BasicError` raised
by a statement is caught by the innermost ``execute``, which (if ON ERROR is
active) runs the module-level handler as a nested ``execute``; the handler's
RESUME raises :class:`ResumeSignal`, which comes back to that same
``execute`` and sets its statement index (RESUME, RESUME NEXT) or unwinds to
the module level (RESUME label).

Virtual time: every executed statement adds one to ``count``; the clock is
brought up to date (``sync``) before any device is touched, and at
checkpoints, which also enforce the run's limits and deliver ON TIMER and
ON COM events.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any, Callable, Optional

from . import console, numeric, textfmt
from .errors import (BasicError, LimitReached, NotEmulated, ProgramEnd, RunStopped,
                     WaitsForever, ILLEGAL_FUNCTION_CALL, OUT_OF_MEMORY,
                     RESUME_WITHOUT_ERROR, RETURN_WITHOUT_GOSUB, SUBSCRIPT_OUT_OF_RANGE,
                     NO_RESUME, OUT_OF_DATA, DUPLICATE_DEFINITION)

INTERNAL_ERROR = 51
FIELD_OVERFLOW = 50
from .rnd import Rnd

LEAVE = -1
EVENT_RETURN = -1          # pushed on the GOSUB stack when an event handler starts
MAX_CALL_DEPTH = 3000      # BASIC procedure nesting before "Out of stack space"
MAX_GOSUB_DEPTH = 3000     # GOSUBs without RETURN in one frame before the same
CHECK_INTERVAL = 2000      # statements between checkpoints when nothing is due sooner


@dataclass
class Limits:
    """Optional limits of one run (None means no limit)."""
    max_time: Optional[float] = None          # virtual seconds
    max_statements: Optional[int] = None


class ResumeSignal(Exception):
    """Raised by RESUME; caught where the trapped error happened."""

    def __init__(self, kind: str, target: Optional[int] = None) -> None:
        super().__init__(kind)
        self.kind = kind
        self.target = target


class ResumeAtLabel(Exception):
    """RESUME label from a procedure: unwinds to the module level."""

    def __init__(self, target: int) -> None:
        super().__init__(target)
        self.target = target


class Code:
    """One compiled body: statement functions plus their source positions."""

    __slots__ = ("name", "ops", "positions", "line_numbers", "labels", "resume_next")

    def __init__(self, name: str) -> None:
        self.name = name
        self.ops: list[Callable] = []
        self.positions: list[tuple[int, int]] = []
        self.line_numbers: list[int] = []        # ERL: nearest line number at or before
        self.labels: dict[str, int] = {}
        self.resume_next: list[int] = []        # where RESUME NEXT goes after each statement


# ---------------------------------------------------------------- arrays

class BasicArray:
    """A BASIC array: bounds per dimension and a flat row-major list."""

    __slots__ = ("lower", "upper", "data", "sizes", "lo", "n", "make", "dynamic")

    def __init__(self, bounds: list[tuple[int, int]], make: Callable[[], Any],
                 dynamic: bool) -> None:
        self.make = make
        self.dynamic = dynamic
        self.allocate(bounds)

    def allocate(self, bounds: list[tuple[int, int]]) -> None:
        total = 1
        sizes = []
        for lo, hi in bounds:
            if hi < lo or lo < -32768 or hi > 32767:
                raise BasicError(SUBSCRIPT_OUT_OF_RANGE, f"bounds {lo} TO {hi}")
            sizes.append(hi - lo + 1)
            total *= hi - lo + 1
        if total > 4_000_000:
            raise BasicError(OUT_OF_MEMORY, "array too large")
        self.lower = [lo for lo, _ in bounds]
        self.upper = [hi for _, hi in bounds]
        self.sizes = sizes
        self.lo = self.lower[0] if bounds else 0
        self.n = total if bounds else 0
        make = self.make
        sample = make()
        if isinstance(sample, list):
            self.data = [sample] + [make() for _ in range(total - 1)] if total else []
        else:
            self.data = [sample] * total

    def free(self) -> None:
        self.lower, self.upper, self.sizes, self.data = [], [], [], []
        self.lo, self.n = 0, 0

    @property
    def allocated(self) -> bool:
        return bool(self.sizes)

    def index(self, subs: tuple) -> int:
        if len(subs) != len(self.sizes):
            raise BasicError(SUBSCRIPT_OUT_OF_RANGE, "wrong number of subscripts")
        k = 0
        for s, lo, size in zip(subs, self.lower, self.sizes):
            i = s - lo
            if not 0 <= i < size:
                raise BasicError(SUBSCRIPT_OUT_OF_RANGE, f"subscript {s}")
            k = k * size + i
        return k


def index1(a: BasicArray, i: int) -> int:
    """Flat index of ``a(i)`` for a one-dimensional array."""
    k = i - a.lo
    if 0 <= k < a.n and len(a.sizes) == 1:
        return k
    raise BasicError(SUBSCRIPT_OUT_OF_RANGE, f"subscript {i}")


def get1(a: BasicArray, i: int) -> Any:
    k = i - a.lo
    if 0 <= k < a.n and len(a.sizes) == 1:
        return a.data[k]
    raise BasicError(SUBSCRIPT_OUT_OF_RANGE, f"subscript {i}")


def set1(a: BasicArray, i: int, v: Any) -> None:
    k = i - a.lo
    if 0 <= k < a.n and len(a.sizes) == 1:
        a.data[k] = v
        return
    raise BasicError(SUBSCRIPT_OUT_OF_RANGE, f"subscript {i}")


def subscript(x: Any) -> int:
    """A subscript or integer argument from any numeric value (rounded, ties to even)."""
    if x.__class__ is int:
        return x
    return numeric.round_half_even(x)


def fixed(s: str, n: int) -> str:
    """A value stored in a STRING * n: cut or padded with blanks."""
    if len(s) == n:
        return s
    return s[:n] if len(s) > n else s + " " * (n - len(s))


def copy_record(r: list) -> list:
    return [copy_record(x) if x.__class__ is list else x for x in r]


# ---------------------------------------------------------------- the machine

class Machine:
    """State of one run of a compiled program."""

    def __init__(self) -> None:
        self.G: list = []
        self.count = 0
        self.check_at = 0

    # -- setting up a run ---------------------------------------------------
    def start(self, program, host, screen, limits: Limits) -> None:
        from .files import FileTable
        self.program = program
        self.host = host
        self.clock = host.clock
        self.cost = host.cost.statement
        self.screen = screen
        self.limits = limits
        self.files = FileTable(host, limits)
        self.rnd = Rnd()
        self.count = 0
        self.synced = 0
        self.depth = 0
        self.err = 0
        self.erl = 0
        self.error_target: Optional[int] = None
        self.resume_next = False
        self.in_handler = False
        self.current_error: Optional[BasicError] = None
        self.data_pos = 0
        self.timer_event = None        # [interval, target pc, state, next due]
        self.com_events: dict[int, list] = {}
        self.in_event = False
        self.environ = dict(host.environ)
        self.memory: dict[tuple[int, int], int] = {}     # POKEd bytes (DEF SEG, address)
        self.fields: dict[int, tuple] = {}              # file number -> FIELD layout
        self.segment = 0
        self.main_code: Code = program.main_code
        self.schedule()

    # -- time ------------------------------------------------------------------
    def sync(self) -> float:
        """Charge the statements executed since the last sync; return now."""
        n = self.count - self.synced
        if n:
            self.synced = self.count
            self.clock.advance(n * self.cost)
        return self.clock.now

    def charge(self, seconds: float) -> None:
        self.sync()
        self.clock.advance(seconds)

    def schedule(self) -> None:
        """Set the statement count of the next checkpoint."""
        nxt = self.count + CHECK_INTERVAL
        lim = self.limits
        if lim.max_statements is not None:
            nxt = min(nxt, lim.max_statements + 1)
        if lim.max_time is not None and self.cost > 0:
            left = (lim.max_time - self.clock.now) / self.cost
            nxt = min(nxt, self.count + max(1, int(left) + 1))
        if self.com_events and any(ev[1] == "ON" for ev in self.com_events.values()):
            nxt = self.count + 1
        if self.timer_event is not None and self.timer_event[2] == "ON" and self.cost > 0:
            left = (self.timer_event[3] - self.clock.now) / self.cost
            nxt = min(nxt, self.count + max(1, int(left) + 1))
        self.check_at = nxt

    def checkpoint(self) -> None:
        now = self.sync()
        lim = self.limits
        if lim.max_statements is not None and self.count > lim.max_statements:
            raise LimitReached(f"the limit of {lim.max_statements} statements was reached")
        if lim.max_time is not None and now > lim.max_time:
            raise LimitReached(f"the virtual-time limit of {lim.max_time:g} s was reached")
        if not self.in_event:
            self.deliver_events(now)
        self.schedule()

    def deliver_events(self, now: float) -> None:
        ev = self.timer_event
        if ev is not None and ev[2] == "ON" and now >= ev[3]:
            ev[3] = now + ev[0]
            self.run_event(ev[1])
        for port, cev in self.com_events.items():
            if cev[1] == "ON" and cev[0] is not None:
                channel = self.com_channel(port)
                if channel is not None and channel.loc() > 0:
                    self.run_event(cev[0])

    def com_channel(self, port: int):
        for number in range(1, 256):
            if self.files.is_open(number):
                ch = self.files.get(number)
                if getattr(ch, "port", None) == port:
                    return ch
        return None

    def run_event(self, target: int) -> None:
        """GOSUB to an event handler in module code; its RETURN comes back here."""
        self.in_event = True
        try:
            self.G[0].append(EVENT_RETURN)
            self.execute(self.main_code, self.G, target)
        finally:
            self.in_event = False

    # -- the statement loop ----------------------------------------------------
    def execute(self, code: Code, f: list, pc: int = 0) -> None:
        """Run ``code`` on frame ``f`` from statement ``pc`` until it leaves."""
        ops = code.ops
        m = self
        while True:
            try:
                while True:
                    m.count += 1
                    if m.count >= m.check_at:
                        m.checkpoint()
                    op = ops[pc]
                    pc += 1
                    r = op(f)
                    if r is not None:
                        if r < 0:
                            return
                        pc = r
            except BasicError as e:
                pc = self.trap(e, code, pc - 1)
            except ResumeAtLabel as r:
                if code is not self.main_code:
                    raise
                pc = r.target
            except (ProgramEnd, RunStopped, ResumeSignal):
                raise
            except RecursionError:
                raise BasicError(OUT_OF_MEMORY, "out of stack space") from None
            except Exception as exc:            # a bug of ours: report it, never a traceback
                pc = self.trap(BasicError(INTERNAL_ERROR, f"{type(exc).__name__}: {exc}"),
                               code, pc - 1)

    def trap(self, e: BasicError, code: Code, failed: int) -> int:
        """An error in statement ``failed`` of ``code``: the index to go on at,
        or re-raise if no handler takes it."""
        if getattr(e, "fatal", False):
            raise e
        if not hasattr(e, "where"):
            e.where = code.positions[failed]
            e.code_name = code.name
        erl = code.line_numbers[failed]
        if self.in_handler or (self.error_target is None and not self.resume_next):
            e.fatal = True
            raise e
        self.err = e.code
        self.erl = erl
        if self.resume_next:
            return code.resume_next[failed]
        self.in_handler = True
        self.current_error = e
        try:
            self.execute(self.main_code, self.G, self.error_target)
        except ResumeSignal as r:
            self.in_handler = False
            self.current_error = None
            self.err = 0
            if r.kind == "RETRY":
                return failed
            if r.kind == "NEXT":
                return code.resume_next[failed]
            if code is self.main_code:
                return r.target
            raise ResumeAtLabel(r.target) from None
        raise BasicError(NO_RESUME)

    # -- statements the compiler calls ----------------------------------------
    def on_error(self, target: Optional[int], resume_next: bool) -> None:
        if target is None and not resume_next and self.in_handler:
            e = self.current_error
            e.fatal = True
            raise e
        self.error_target = target
        self.resume_next = resume_next

    def resume(self, kind: str, target: Optional[int] = None) -> None:
        if not self.in_handler:
            raise BasicError(RESUME_WITHOUT_ERROR)
        raise ResumeSignal(kind, target)

    def end_of_module(self) -> None:
        if self.in_handler:
            raise BasicError(NO_RESUME)
        raise ProgramEnd(0, "END")

    def call(self, proc, frame: list) -> None:
        if self.depth >= MAX_CALL_DEPTH:
            raise BasicError(OUT_OF_MEMORY, "out of stack space")
        self.depth += 1
        try:
            self.execute(proc.code, frame, 0)
        finally:
            self.depth -= 1

    # -- PRINT -------------------------------------------------------------------
    def target(self, number):
        """The screen, or file ``#number`` with the clock brought up to date
        (a COM port stamps what it sends with the current time)."""
        if number is None:
            return self.screen
        channel = self.files.get(subscript(number))
        self.sync()
        return channel

    def charge_screen(self, chars: int) -> None:
        """Writing to the screen takes time too (CostModel.print_char)."""
        self.charge(chars * self.host.cost.print_char)

    def printer(self, number) -> "Printer":
        """PRINT [#n,] starts here; the items follow one by one."""
        return Printer(self, number)

    def do_print_using(self, number, fmt: str, items: list, newline: bool) -> None:
        out = self.target(number)
        text = textfmt.print_using(fmt, items)
        if number is None:
            self.charge_screen(len(text) + newline)
        out.write(text)
        if newline:
            out.newline()

    def do_write(self, number, items: tuple) -> None:
        out = self.target(number)
        parts = []
        for kind, value in items:
            if kind == "s":
                parts.append('"' + value + '"')
            else:
                parts.append(textfmt.write_number(value, kind))
        text = ",".join(parts)
        if number is None:
            self.charge_screen(len(text) + 1)
        out.write(text)
        out.newline()

    # -- INPUT -------------------------------------------------------------------
    def do_input(self, prompt: Optional[str], question: bool, keep: bool, types: list) -> list:
        from . import inputparse
        while True:
            self.sync()
            if prompt is not None:
                self.screen.write(prompt)
            if question:
                self.screen.write("? ")
            if keep:
                line = self.read_line_in_place("INPUT")
            else:
                line = console.read_line(self.host, self.screen, self.limits, what="INPUT")
            values = inputparse.parse_keyboard_input(line, types)
            if values is not None:
                self.after_wait()
                return values
            self.screen.write("?Redo from start")
            self.screen.newline()

    def do_line_input(self, prompt: Optional[str], keep: bool = False) -> str:
        self.sync()
        if prompt is not None:
            self.screen.write(prompt)
        if keep:
            return self.read_line_in_place("LINE INPUT")
        return console.read_line(self.host, self.screen, self.limits, what="LINE INPUT")

    def read_line_in_place(self, what: str) -> str:
        """``INPUT;`` and ``LINE INPUT;``: like console.read_line, but Enter
        leaves the cursor after the typed text (help INPUT: the semicolon
        keeps the cursor on the same line)."""
        typed: list[str] = []
        while True:
            key = console.next_key(self.host, self.limits, what)
            if key in (console.ENTER, console.LINE_FEED):
                return "".join(typed)
            if key == console.BACKSPACE:
                if typed:
                    typed.pop()
                    self.screen.erase_back()
            elif key.startswith(console.EXTENDED_KEY_PREFIX) or len(key) != 1 or ord(key) < 32:
                continue
            elif len(typed) < console.LINE_INPUT_MAX:
                typed.append(key)
                self.screen.write(key)

    def file_input(self, number, types: list) -> list:
        ch = self.files.get(subscript(number))
        self.sync()
        values = [ch.input_field(t) for t in types]
        self.after_wait()
        return values

    def file_line_input(self, number) -> str:
        ch = self.files.get(subscript(number))
        self.sync()
        line = ch.line_input()
        self.after_wait()
        return line

    # -- FIELD -------------------------------------------------------------------
    def field(self, number: int, frame: list, specs: list) -> None:
        """FIELD #n: string variables laid over the record buffer of file n."""
        ch = self.files.get(number)
        if ch.mode != "RANDOM":
            raise BasicError(54, "FIELD needs a file opened FOR RANDOM")
        if sum(width for width, _, _ in specs) > ch.reclen:
            raise BasicError(FIELD_OVERFLOW)
        for width, _, writer in specs:
            if not 0 <= width <= 32767:
                raise BasicError(ILLEGAL_FUNCTION_CALL)
            writer(frame, " " * width)
        self.fields[number] = (ch, frame, specs)

    def field_put(self, number: int, record: Optional[int]) -> None:
        """PUT #n without a variable: the buffer, made of the field variables."""
        ch = self.files.get(number)
        self.sync()
        entry = self.fields.get(number)
        data = ""
        if entry is not None and entry[0] is ch:
            _, frame, specs = entry
            data = "".join(fixed(reader(frame), width) for width, reader, _ in specs)
        ch.put_bytes(record, data)

    def field_get(self, number: int, record: Optional[int]) -> None:
        """GET #n without a variable: the record into the field variables."""
        ch = self.files.get(number)
        self.sync()
        data = ch.get_bytes(record, ch.reclen)
        entry = self.fields.get(number)
        if entry is not None and entry[0] is ch:
            _, frame, specs = entry
            pos = 0
            for width, _, writer in specs:
                writer(frame, data[pos:pos + width])
                pos += width

    # -- DATA --------------------------------------------------------------------
    def read_data(self, type_: str) -> Any:
        from . import inputparse
        data = self.program.data
        if self.data_pos >= len(data):
            raise BasicError(OUT_OF_DATA)
        text, quoted = data[self.data_pos]
        self.data_pos += 1
        if quoted:
            if type_ != numeric.STRING:
                raise BasicError(2, "a string read into a numeric variable")
            return text
        return inputparse.parse_data_item(text, type_)

    def restore(self, index: int) -> None:
        self.data_pos = index

    # -- keyboard and timing -------------------------------------------------------
    def inkey(self) -> str:
        now = self.sync()
        self.clock.advance(self.host.cost.poll)
        key = self.host.keyboard.read_key(now)
        return "" if key is None else key

    def timer(self) -> float:
        self.sync()
        return numeric.to_single(self.clock.time_of_day())

    def sleep(self, seconds: Optional[int]) -> None:
        """SLEEP [seconds&]: wait that long, or (0 or none) forever, until a key
        typed after SLEEP started or an enabled event (ON TIMER, ON COM).
        Keys typed before it stay in the buffer for INKEY$ (QB45 help SLEEP:
        they are ignored, not removed).  The keyboard protocol shows only the oldest unread key, so
        while an older key is waiting a later one cannot end the SLEEP."""
        now = self.sync()
        kb = self.host.keyboard
        until = None if seconds is None or seconds <= 0 else now + seconds
        nxt = kb.next_key_time(now)
        if nxt is not None and nxt <= now:
            nxt = None                          # typed before SLEEP: ignored
        if self.timer_event is not None and self.timer_event[2] == "ON":
            due = self.timer_event[3]
            until = due if until is None else min(until, due)
        for port, (target, state) in self.com_events.items():
            # A byte arriving on a port whose ON COM trap is ON is an enabled
            # event too (QB45 help SLEEP, KB Q33489).
            channel = self.com_channel(port) if state == "ON" and target is not None else None
            arrival = channel.next_arrival() if channel is not None else None
            if arrival is not None:
                arrival = max(arrival, now)
                until = arrival if until is None else min(until, arrival)
        if nxt is not None and (until is None or nxt < until):
            until = nxt
        if until is None:
            raise WaitsForever("SLEEP waits for a key that is never typed")
        console.wait_until(self.host, self.limits, until, "the end of SLEEP")
        self.after_wait()

    def after_wait(self) -> None:
        """A wait jumped the clock: an ON TIMER event due now must come at the
        next statement, not at the checkpoint planned before the jump."""
        self.schedule()
        if self.timer_event is not None and self.timer_event[2] == "ON" \
                and self.clock.now >= self.timer_event[3]:
            self.check_at = self.count + 1

    # -- ports -----------------------------------------------------------------------
    def inp(self, port: int) -> int:
        if not 0 <= port <= 65535:
            if -32768 <= port < 0:
                port += 65536
            else:
                raise BasicError(ILLEGAL_FUNCTION_CALL)
        clock = self.clock
        self.sync()
        clock.advance(self.host.cost.port_io)
        return self.host.ports.inp(port, clock.now)

    def out(self, port: int, value: int) -> None:
        if not 0 <= port <= 65535:
            if -32768 <= port < 0:
                port += 65536
            else:
                raise BasicError(ILLEGAL_FUNCTION_CALL)
        if not 0 <= value <= 255:
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        self.sync()
        self.clock.advance(self.host.cost.port_io)
        self.host.ports.out(port, value, self.clock.now)

    def wait(self, port: int, and_mask: int, xor_mask: int) -> None:
        """WAIT: poll the port until (value XOR xor) AND and is nonzero."""
        polls = 0
        limit = self.limits
        while True:
            value = self.inp(port)
            if (value ^ xor_mask) & and_mask:
                return
            polls += 1
            self.clock.advance(self.cost)
            if limit.max_time is not None and self.clock.now > limit.max_time:
                raise LimitReached(f"the virtual-time limit of {limit.max_time:g} s was "
                                   f"reached while WAIT polled port {port}")
            if polls > 2_000_000:
                raise WaitsForever(f"WAIT on port {port} waits for a bit that never changes")

    # -- events ------------------------------------------------------------------------
    def on_timer(self, interval, target: Optional[int]) -> None:
        n = numeric.round_half_even(interval) if not isinstance(interval, int) else interval
        if not 1 <= n <= 86400:
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        state = self.timer_event[2] if self.timer_event else "OFF"
        self.timer_event = [float(n), target, state, self.sync() + n]
        self.schedule()

    def timer_switch(self, state: str) -> None:
        if self.timer_event is None:
            self.timer_event = [1.0, None, "OFF", 0.0]
        ev = self.timer_event
        if state == "ON" and ev[2] == "OFF":
            ev[3] = self.sync() + ev[0]
        # From STOP the due time stands: an event that came while stopped is
        # delivered as soon as trapping is back ON (help TIMER statement).
        ev[2] = state
        self.schedule()

    def on_com(self, port, target: Optional[int]) -> None:
        n = subscript(port)
        if n not in (1, 2):
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        ev = self.com_events.setdefault(n, [None, "OFF"])
        ev[0] = target
        self.schedule()

    def com_switch(self, port, state: str) -> None:
        n = subscript(port)
        if n not in (1, 2):
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        ev = self.com_events.setdefault(n, [None, "OFF"])
        ev[1] = state
        self.schedule()

    # -- misc ---------------------------------------------------------------------------
    FILE_MODE_CODES = {"INPUT": 1, "OUTPUT": 2, "RANDOM": 4, "APPEND": 8, "BINARY": 32}

    def file_attr(self, number: int, attribute: int) -> int:
        """FILEATTR(n, 1): the mode code (help FILEATTR); FILEATTR(n, 2): the DOS
        handle, which we number from 5 (after DOS's five standard handles)."""
        ch = self.files.get(number)
        if attribute == 1:
            return self.FILE_MODE_CODES[ch.mode]
        if attribute == 2:
            return 4 + number
        raise BasicError(ILLEGAL_FUNCTION_CALL, f"FILEATTR attribute {attribute}")

    def clear(self) -> None:
        """CLEAR: close every file, set every variable and array to zero or
        "" (dynamic arrays are freed), forget pending GOSUBs; the stack size
        argument means nothing to the emulator (help page CLEAR)."""
        self.sync()
        self.files.close_all()
        self.fields.clear()
        fresh = self.program._reset_storage()
        for slot, old in enumerate(self.G):
            if isinstance(old, BasicArray):
                # As ERASE does: a static array keeps its bounds, zeroed; a
                # dynamic one is freed until the next DIM or REDIM.
                if old.dynamic:
                    old.free()
                elif old.allocated:
                    old.allocate(list(zip(old.lower, old.upper)))
                fresh[slot] = old
        self.G[:] = fresh

    def not_emulated(self, what: str) -> None:
        raise NotEmulated(f"{what} is not emulated (README.TXT, section 6, lists what the "
                          "emulator leaves out: graphics, sound, key traps and a few more)")

    def environ_value(self, key) -> str:
        if isinstance(key, str):
            return self.environ.get(key.upper(), "")
        n = subscript(key)
        if n < 1 or n > 255:
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        entries = list(self.environ.items())
        if n > len(entries):
            return ""
        k, v = entries[n - 1]
        return f"{k}={v}"

    def set_environ(self, text: str) -> None:
        sep = text.find("=")
        if sep < 0:
            sep = text.find(" ")
        if sep <= 0:
            raise BasicError(ILLEGAL_FUNCTION_CALL)
        name, value = text[:sep].strip().upper(), text[sep + 1:].strip()
        if value:
            self.environ[name] = value
        else:
            self.environ.pop(name, None)


class Printer:
    """One PRINT statement in progress.  QBasic evaluates and prints the items
    one at a time, so an error in a later item leaves the earlier ones on
    the screen; the compiler emits one call per item."""

    __slots__ = ("m", "out", "width", "to_screen", "written")

    def __init__(self, m: Machine, number) -> None:
        self.m = m
        self.to_screen = number is None
        self.out = m.target(number)
        self.width = self.out.width or 255
        self.written = 0

    def _write(self, text: str) -> None:
        self.written += len(text)
        self.out.write(text)

    def text(self, value: str) -> None:
        self._write(value)

    def number(self, value, type_: str) -> None:
        """A number never splits over two lines: it starts a new line if the
        rest of this one is too short (PRINT help: a line wider than the
        screen wraps; numbers are written whole)."""
        text = textfmt.print_number(value, type_)
        out = self.out
        if self.width != 255 and out.col > 1 and out.col + len(text) - 1 > self.width:
            out.newline()
        self._write(text)

    def comma(self) -> None:
        """The next 14-column zone; on the screen a zone that cannot hold a
        full 14 columns before the edge is skipped for the next line."""
        out = self.out
        col = out.col
        nxt = ((col - 1) // 14 + 1) * 14 + 1
        if self.to_screen and nxt + 13 > self.width:
            out.newline()
        elif not self.to_screen and self.width != 255 and nxt > self.width:
            out.newline()
        else:
            self._write(" " * (nxt - col))

    def tab(self, n: int) -> None:
        if n < -32768 or n > 32767:
            raise BasicError(ILLEGAL_FUNCTION_CALL, f"TAB({n})")
        if n < 1:
            n = 1
        if n > self.width:
            n = (n - 1) % self.width + 1
        out = self.out
        if out.col > n:
            out.newline()
        if n > out.col:
            self._write(" " * (n - out.col))

    def spc(self, n: int) -> None:
        if n < -32768 or n > 32767:
            raise BasicError(ILLEGAL_FUNCTION_CALL, f"SPC({n})")
        if n > 0:
            if self.width != 255:
                n %= self.width
            self._write(" " * n)

    def end(self, newline: bool) -> None:
        if newline:
            self.out.newline()
        if self.to_screen:
            self.m.charge_screen(self.written + newline)


def duplicate_definition() -> BasicError:
    return BasicError(DUPLICATE_DEFINITION, "array already dimensioned")


def gosub_stack_full() -> BasicError:
    """GOSUB after MAX_GOSUB_DEPTH others without RETURN: QBasic runs out of
    stack space there (a GOTO out of a subroutine, repeated), so must we
    rather than grow without end."""
    return BasicError(OUT_OF_MEMORY, "out of stack space (GOSUB without RETURN)")


def return_without_gosub() -> BasicError:
    return BasicError(RETURN_WITHOUT_GOSUB)


sys.setrecursionlimit(max(sys.getrecursionlimit(), 4 * MAX_CALL_DEPTH + 2000))
