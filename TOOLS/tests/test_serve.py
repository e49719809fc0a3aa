"""The live stub (labbench.serve): sensor bridge protocol, stream handling,
real-time pacing, hostile clients, the serial-port path (on a pty) and the
command line.

Unit tests use two small fake devices so that they pin the stub's own
behaviour; one test at the end serves the real Bench.  Every socket wait has
a timeout and every server is stopped, so a failure cannot hang the suite.
"""

from __future__ import annotations

import os
import random
import re
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from labbench.bridge import LineAssembler, SensorBridge
from labbench.realtime import LineSettings, SerialLink
from labbench.serve import Stub, StubError, build_bench, main

TOOLS = Path(__file__).resolve().parents[1]
CHAR_TIME = LineSettings().char_time            # 10 bits at 9600 baud


# ---------------------------------------------------------------------------
# Fakes
# ---------------------------------------------------------------------------

class FakeRobot:
    """A SerialDevice that acknowledges each CR-ended line with "1" CR, the
    reply starting ``delay`` seconds after the CR arrived and sent at the line
    rate.  It records every from_pc call to check the arrival times."""

    def __init__(self, delay: float = 0.2) -> None:
        self.delay = delay
        self.calls: list[tuple[bytes, float, float]] = []
        self.opened: list[float] = []
        self.closed: list[float] = []
        self.lines: list[bytes] = []
        self.violations: list[tuple[float, str]] = []
        self._line = bytearray()
        self._outgoing: list[tuple[float, int]] = []

    def open(self, settings, now):
        self.settings = settings
        self.opened.append(now)

    def close(self, now):
        self.closed.append(now)

    def from_pc(self, data, first_arrival, char_time):
        self.calls.append((bytes(data), first_arrival, char_time))
        for i, byte in enumerate(data):
            if byte == 0x0D:
                self.lines.append(bytes(self._line))
                if self._line == b"@BAD":
                    self.violations.append((first_arrival, "command answered 0"))
                self._line.clear()
                start = first_arrival + i * char_time + self.delay
                for k, reply_byte in enumerate(b"1\r"):
                    self._outgoing.append((start + (k + 1) * char_time, reply_byte))
            else:
                self._line.append(byte)

    def to_pc(self, now):
        ready = bytes(b for t, b in self._outgoing if t <= now)
        self._outgoing = [(t, b) for t, b in self._outgoing if t > now]
        return ready

    def next_to_pc(self, now):
        return min((t for t, _ in self._outgoing), default=None)

    def modem_status(self, now):
        return None


class FakeCard:
    """A PortDevice with Appendix C's converter: reading 770 gives the last
    low byte and starts a conversion that is busy for ``conversion_time``."""

    def __init__(self, code: int = 0xABC, conversion_time: float = 25e-6,
                 never_ready: bool = False) -> None:
        self.code = code
        self.conversion_time = conversion_time
        self.never_ready = never_ready
        self.control = 0
        self.result = 2048
        self.ready_at = 0.0
        self.accesses: list[tuple[str, int, float]] = []
        self.written: dict[int, int] = {}

    def inp(self, port, now):
        self.accesses.append(("in", port, now))
        busy = self.never_ready or now < self.ready_at
        if port == 768:
            return (self.control & 0x1F) | (0 if busy else 0x80)
        if port == 770:
            low = self.result & 0xFF
            if not busy:
                self.ready_at = now + self.conversion_time
                self.result = self.code
            return low
        if port == 771:
            return (self.result >> 8) & 0x0F
        return 0x5A

    def out(self, port, value, now):
        self.accesses.append(("out", port, now))
        self.written[port] = value
        if port == 768:
            self.control = value


@pytest.fixture
def stub_factory():
    """Starts stubs on free loopback ports and stops every one at the end."""
    stubs: list[Stub] = []

    def make(robot=None, card=None, **options):
        log: list[str] = options.pop("log_lines", [])
        options.setdefault("robot_port", 0)
        options.setdefault("sensor_port", 0)
        stub = Stub(robot or FakeRobot(), card or FakeCard(), log=log.append, **options)
        stubs.append(stub)
        return stub.start()

    yield make
    for stub in stubs:
        stub.stop()


def connect(address, timeout: float = 3.0) -> socket.socket:
    sock = socket.create_connection(address, timeout=timeout)
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return sock


def read_lines(sock: socket.socket, count: int, timeout: float = 3.0) -> list[str]:
    """``count`` CR-ended lines from ``sock``, or fail after ``timeout``."""
    data = b""
    deadline = time.monotonic() + timeout
    while data.count(b"\r") < count:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            raise AssertionError(f"timed out with {data!r}")
        sock.settimeout(remaining)
        chunk = sock.recv(4096)
        if not chunk:
            raise AssertionError(f"connection closed after {data!r}")
        data += chunk
    return data.decode("latin-1").split("\r")[:count]


def wait_for(condition, timeout: float = 3.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("condition not met in time")
        time.sleep(0.01)


# ---------------------------------------------------------------------------
# Line assembly
# ---------------------------------------------------------------------------

def test_lines_are_rebuilt_from_any_split():
    text = b"O 768,8\rI 768\rA\r"
    for cut in range(1, len(text)):
        lines = LineAssembler()
        assert lines.push(text[:cut]) + lines.push(text[cut:]) == ["O 768,8", "I 768", "A"]


def test_lf_and_blank_lines_are_ignored():
    assert LineAssembler().push(b"A\r\n\r\nI 770\n\r\r") == ["A", "I 770"]


def test_overlong_line_is_one_none_and_memory_is_bounded():
    lines = LineAssembler(max_length=10)
    assert lines.push(b"x" * 100_000) == []
    assert len(lines._partial) <= 10
    assert lines.push(b"yyy\rA\r") == [None, "A"]


# ---------------------------------------------------------------------------
# The bridge protocol
# ---------------------------------------------------------------------------

def make_bridge(card=None):
    log: list[str] = []
    bridge = SensorBridge(card or FakeCard(), log.append)
    return bridge, log


def reply(bridge, line, now=0.0):
    text, done = bridge.answer(line, now)
    assert done >= now
    return text


def test_write_read_and_convert():
    card = FakeCard(code=3000)
    bridge, log = make_bridge(card)
    assert reply(bridge, "O 768,9", 1.0) == "1"
    assert card.written == {768: 9}
    assert reply(bridge, "I 768", 1.1) == str(0x80 | 9)
    assert reply(bridge, "A", 1.2) == "3000"
    assert reply(bridge, "I 773", 1.3) == str(0x5A)
    assert log == []


def test_convert_follows_appendix_c_sequence():
    card = FakeCard(code=1234, conversion_time=200e-6)
    bridge, _ = make_bridge(card)
    card.accesses.clear()
    assert reply(bridge, "A", 2.0) == "1234"
    ports = [(kind, port) for kind, port, _ in card.accesses]
    polls = ports[1:-2]
    # Stale read of 770, polls of 768 until not busy, then 771 and 770.
    assert ports[0] == ("in", 770) and ports[-2:] == [("in", 771), ("in", 770)]
    assert polls and set(polls) == {("in", 768)}
    # The busy wait lasted the conversion time in virtual time, in order.
    times = [t for _, _, t in card.accesses]
    assert times == sorted(times)
    assert times[-2] - times[0] >= 200e-6


def test_convert_of_a_converter_that_never_finishes_is_refused():
    bridge, log = make_bridge(FakeCard(never_ready=True))
    assert reply(bridge, "A", 0.0) == "?"
    assert len(log) == 1 and "busy" in log[0]


def test_print_style_spacing_is_accepted():
    card = FakeCard()
    bridge, log = make_bridge(card)
    # PRINT #1, "O"; 772; ","; 5 sends "O 772 , 5 " (numbers padded with blanks).
    assert reply(bridge, "O 772 , 5 ", 0.0) == "1"
    assert reply(bridge, "  I 772  ", 0.0) == str(0x5A)
    assert card.written == {772: 5} and log == []


@pytest.mark.parametrize("request_text", [
    "HELLO", "a", "A 1", "O 768", "O 768,", "O768,1,2", "I", "I -1", "I 0x300",
    "O 700,1", "I 784", "O 768,256", "O 768,99999", "I 99999999", "\x00\xff",
    "O 7 68,1",
])
def test_malformed_requests_get_a_question_mark_and_one_log_line(request_text):
    card = FakeCard()
    bridge, log = make_bridge(card)
    assert reply(bridge, request_text, 0.0) == "?"
    assert len(log) == 1 and "protocol error" in log[0]
    assert card.written == {}


def test_overlong_request_is_refused():
    bridge, log = make_bridge()
    assert reply(bridge, None, 0.0) == "?"
    assert "longer than" in log[0]


# ---------------------------------------------------------------------------
# Arrival times on the live line
# ---------------------------------------------------------------------------

def test_chunk_ends_now_and_bytes_keep_line_spacing():
    robot = FakeRobot()
    link = SerialLink(robot)
    link.attach(0.0)
    link.feed(b"@READ\r", 1.0)
    data, first, char_time = robot.calls[-1]
    assert char_time == pytest.approx(CHAR_TIME)
    assert first + (len(data) - 1) * char_time == pytest.approx(1.0)


def test_arrivals_never_go_back_in_time():
    robot = FakeRobot()
    link = SerialLink(robot)
    link.attach(0.0)
    link.feed(b"@STEP 200,50,0,0,0,0,0\r", 1.0)
    link.feed(b"@READ\r", 1.0005)            # came in before the first burst could end
    link.take(1.0006)
    link.feed(b"X", 1.0006)
    arrivals = []
    for data, first, char_time in robot.calls:
        arrivals += [first + i * char_time for i in range(len(data))]
    gaps = [b - a for a, b in zip(arrivals, arrivals[1:])]
    assert min(gaps) >= CHAR_TIME * 0.999
    assert robot.calls[-1][1] >= 1.0006


def test_bytes_sent_while_unplugged_are_lost():
    robot = FakeRobot(delay=0.0)
    link = SerialLink(robot)
    link.attach(0.0)
    link.feed(b"@READ\r", 0.0)
    link.detach(0.0001)
    assert link.take(1.0) == b""
    link.attach(1.0)
    link.feed(b"@READ\r", 1.0)
    assert link.take(2.0) == b"1\r"
    assert robot.opened == [0.0, 1.0] and robot.closed == [0.0001]


# ---------------------------------------------------------------------------
# Over TCP
# ---------------------------------------------------------------------------

def test_robot_split_into_single_bytes_is_one_command(stub_factory):
    robot = FakeRobot(delay=0.05)
    stub = stub_factory(robot)
    with connect(stub.robot_address) as sock:
        for byte in b"@STEP 200,50\r":
            sock.sendall(bytes([byte]))
            time.sleep(0.002)
        assert read_lines(sock, 1) == ["1"]
    assert robot.lines == [b"@STEP 200,50"]


def test_robot_replies_are_paced_to_their_virtual_arrival(stub_factory):
    robot = FakeRobot(delay=0.3)
    stub = stub_factory(robot)
    with connect(stub.robot_address) as sock:
        sent = time.monotonic()
        sock.sendall(b"@STEP 200,50\r")
        assert read_lines(sock, 1) == ["1"]
        elapsed = time.monotonic() - sent
    assert 0.3 <= elapsed < 2.0                   # upper bound loose for busy machines


def test_sensor_answers_each_line_of_a_stream(stub_factory):
    card = FakeCard(code=777)
    stub = stub_factory(card=card)
    with connect(stub.sensor_address) as sock:
        sock.sendall(b"O 768,")
        time.sleep(0.02)
        sock.sendall(b"3\rI 768\r\nA\rNONSENSE\r")
        assert read_lines(sock, 4) == ["1", str(0x83), "777", "?"]


def test_robot_violations_are_logged(stub_factory):
    log: list[str] = []
    stub = stub_factory(FakeRobot(delay=0.0), log_lines=log)
    with connect(stub.robot_address) as sock:
        sock.sendall(b"@BAD\r")
        read_lines(sock, 1)
    assert any("robot: protocol error" in line and "answered 0" in line for line in log)


def test_hostile_clients_never_stop_the_stub(stub_factory):
    log: list[str] = []
    robot, card = FakeRobot(delay=0.0), FakeCard(code=42)
    stub = stub_factory(robot, card, log_lines=log)
    rng = random.Random(1994)
    for address in (stub.robot_address, stub.sensor_address):
        # Random bytes, then vanish without reading.
        with connect(address) as sock:
            sock.sendall(bytes(rng.randrange(256) for _ in range(20_000)))
        # A megabyte without a line end, then an abrupt reset mid-line.
        sock = connect(address)
        sock.sendall(b"Z" * 1_000_000)
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, b"\x01\x00\x00\x00\x00\x00\x00\x00")
        sock.close()
    # Still serving both devices, for a fresh client, once the stub has seen
    # all four hostile clients go (the kernel takes a megabyte from sendall
    # before the stub has read any of it, so until then a flood may still be
    # booking the robot's line), the line has carried what was kept of the
    # floods and the fake robot has sent off the acknowledgments it owed the
    # random bytes' CRs.
    wait_for(lambda: sum("disconnected" in line for line in log) >= 4, timeout=20.0)
    link = stub.robot_service.link
    wait_for(lambda: link.busy_until < stub.clock.now() and robot.next_to_pc(0.0) is None)
    with connect(stub.sensor_address) as sock:
        sock.sendall(b"\rA\r")                   # the blank line gets no answer
        assert read_lines(sock, 1) == ["42"]
    with connect(stub.robot_address) as sock:
        sock.sendall(b"\r@READ\r")
        assert read_lines(sock, 2) == ["1", "1"]
    connections = [line for line in log if "connection from" in line]
    assert len(connections) == 6
    # Each flood at the robot is one protocol-error line, with its total.
    floods = [line for line in log if "faster than 9600 baud" in line]
    assert 1 <= len(floods) <= 4
    assert any(re.search(r"robot: \d+ bytes were dropped", line) for line in log)
    wait_for(lambda: sum("disconnected" in line for line in log) >= 6)


def test_a_new_client_replaces_the_old_one(stub_factory):
    log: list[str] = []
    card = FakeCard(code=5)
    stub = stub_factory(card=card, log_lines=log)
    first = connect(stub.sensor_address)
    first.sendall(b"A\r")
    assert read_lines(first, 1) == ["5"]
    with connect(stub.sensor_address) as second:
        second.sendall(b"A\r")
        assert read_lines(second, 1) == ["5"]
    first.settimeout(3.0)
    assert first.recv(100) == b""                # the old client was let go
    first.close()
    assert any("replaced by a new client" in line for line in log)


def test_a_bench_error_drops_the_client_not_the_stub(stub_factory):
    class BrokenCard(FakeCard):
        def out(self, port, value, now):
            raise ZeroDivisionError("simulated bench bug")

    log: list[str] = []
    stub = stub_factory(card=BrokenCard(code=9), log_lines=log)
    with connect(stub.sensor_address) as sock:
        sock.sendall(b"O 768,1\r")
        sock.settimeout(3.0)
        assert sock.recv(100) == b""
    assert any("internal error" in line and "ZeroDivisionError" in line for line in log)
    with connect(stub.sensor_address) as sock:
        sock.sendall(b"A\r")
        assert read_lines(sock, 1) == ["9"]


def test_stop_closes_the_ports():
    stub = Stub(FakeRobot(), FakeCard(), robot_port=0, sensor_port=0, log=[].append).start()
    address = stub.robot_address
    stub.stop()
    with pytest.raises(OSError):
        socket.create_connection(address, timeout=1.0).close()


def test_a_port_in_use_is_a_clear_error():
    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        with pytest.raises(StubError, match=f"cannot listen for the robot on 127.0.0.1:{port}"):
            Stub(FakeRobot(), FakeCard(), robot_port=port, sensor_port=0, log=[].append)


# ---------------------------------------------------------------------------
# A real serial port, played by a pseudo-terminal
# ---------------------------------------------------------------------------

def test_serial_port_path_on_a_pty(stub_factory):
    pytest.importorskip("serial", reason="pyserial is not installed")
    robot_master, robot_slave = os.openpty()
    sensor_master, sensor_slave = os.openpty()
    try:
        card = FakeCard(code=2049)
        robot = FakeRobot(delay=0.01)
        stub_factory(robot, card, robot_serial=os.ttyname(robot_slave),
                     sensor_serial=os.ttyname(sensor_slave))
        os.write(robot_master, b"@READ\r")
        os.write(sensor_master, b"A\r")
        assert read_fd_lines(robot_master, 1) == ["1"]
        assert read_fd_lines(sensor_master, 1) == ["2049"]
        assert robot.settings.baud == 9600
    finally:
        for fd in (robot_master, robot_slave, sensor_master, sensor_slave):
            os.close(fd)


def read_fd_lines(fd: int, count: int, timeout: float = 3.0) -> list[str]:
    import select
    data = b""
    deadline = time.monotonic() + timeout
    while data.count(b"\r") < count:
        remaining = deadline - time.monotonic()
        ready, _, _ = select.select([fd], [], [], max(0.0, remaining))
        if not ready:
            raise AssertionError(f"timed out with {data!r}")
        data += os.read(fd, 1024)
    return data.decode("latin-1").split("\r")[:count]


def test_missing_serial_device_is_a_clear_error():
    pytest.importorskip("serial", reason="pyserial is not installed")
    with pytest.raises(StubError, match="cannot open serial port /dev/no-such-tty"):
        Stub(FakeRobot(), FakeCard(), robot_serial="/dev/no-such-tty", sensor_port=0,
             log=[].append)


# ---------------------------------------------------------------------------
# The command line and the real bench
# ---------------------------------------------------------------------------

def test_command_line_reports_a_taken_port_without_traceback():
    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        result = subprocess.run(
            [sys.executable, "-m", "labbench.serve", "--robot-port", str(port),
             "--sensor-port", "0", "--duration", "1"],
            capture_output=True, text=True, timeout=30,
            env={**os.environ, "PYTHONPATH": str(TOOLS)})
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
    assert f"127.0.0.1:{port}" in result.stderr


def test_command_line_rejects_a_bad_port_number(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--robot-port", "70000"])
    assert exit_info.value.code == 2
    assert "outside 0-65535" in capsys.readouterr().err


@pytest.mark.parametrize("duration", ["-5", "0", "nan", "soon"])
def test_command_line_rejects_a_duration_that_is_not_positive(capsys, duration):
    with pytest.raises(SystemExit) as exit_info:
        main(["--duration", duration])
    assert exit_info.value.code == 2
    assert "--duration" in capsys.readouterr().err


def test_the_real_bench_served_over_tcp(stub_factory):
    bench = build_bench("nominal", None)
    stub = stub_factory(bench.robot, bench.card)
    with connect(stub.robot_address) as robot, connect(stub.sensor_address) as sensor:
        robot.sendall(b"@READ\r")
        assert read_lines(robot, 2) == ["1", "0,0,0,0,0,0,0"]
        started = time.monotonic()
        robot.sendall(b"@STEP 200,50\r")
        assert read_lines(robot, 1) == ["1"]
        # 50 half-steps at 1843200 / (256 * 55) = 131 per second: 0.38 s at
        # least, and the acknowledgment is only sent once the move is over.
        assert time.monotonic() - started >= 50 / (1843200 / (256 * 55)) * 0.9
        robot.sendall(b"@READ\r")
        assert read_lines(robot, 2)[1].startswith("50,0,0,0,0,0,")
        sensor.sendall(b"O 775,128\rO 768,0\rI 768\rA\r")
        write1, write2, status, code = read_lines(sensor, 4)
        assert (write1, write2) == ("1", "1")
        assert int(status) == 0x80                  # not busy, channel 0, gain 1
        assert 0 <= int(code) <= 4095
    assert bench.robot.registers == (50, 0, 0, 0, 0, 0)


# ---------------------------------------------------------------------------
# The bridge as a serial device on virtual time (for the interpreter)
# ---------------------------------------------------------------------------

def bridge_line(card):
    from labbench.bridge import BridgeLine
    line = BridgeLine(card)
    line.open(LineSettings(), 0.0)
    return line


def collect(line, start: float, count: int) -> tuple[bytes, list[float]]:
    """Drain ``count`` CR-ended replies, following next_to_pc like a blocked read."""
    data, times, now = b"", [], start
    while data.count(b"\r") < count:
        when = line.next_to_pc(now)
        assert when is not None and when > now - 1e-12
        now = when
        got = line.to_pc(now)
        assert got, "next_to_pc promised a byte that to_pc did not deliver"
        data += got
        times += [now] * len(got)
    return data, times


def test_bridge_line_replies_after_the_cr_at_the_line_rate():
    from labbench.bridge import REPLY_LATENCY
    card = FakeCard(code=4000)
    line = bridge_line(card)
    line.from_pc(b"A\r", 1.0, CHAR_TIME)
    cr_arrival = 1.0 + CHAR_TIME
    assert line.next_to_pc(1.0) == pytest.approx(cr_arrival + REPLY_LATENCY + CHAR_TIME)
    data, times = collect(line, 1.0, 1)
    assert data == b"4000\r"
    gaps = [b - a for a, b in zip(times, times[1:])]
    assert gaps == pytest.approx([CHAR_TIME] * 4)
    # The card was worked on only after the CR had arrived, in time order.
    access_times = [t for _, _, t in card.accesses]
    assert access_times == sorted(access_times) and access_times[0] >= cr_arrival


def test_bridge_line_queues_requests_like_one_transmitter():
    card = FakeCard(code=7)
    line = bridge_line(card)
    line.from_pc(b"O 768,1\rI 768\rA\rWHAT\r", 0.0, CHAR_TIME)
    data, times = collect(line, 0.0, 4)
    assert data == b"1\r" + str(0x81).encode() + b"\r7\r?\r"
    assert all(b - a >= CHAR_TIME * 0.999 for a, b in zip(times, times[1:]))
    assert len(line.errors) == 1 and "WHAT" in line.errors[0][1]
    assert line.next_to_pc(times[-1]) is None


def test_bridge_line_is_lazy_and_takes_nothing_early():
    card = FakeCard()
    line = bridge_line(card)
    line.from_pc(b"I 768\r", 5.0, CHAR_TIME)
    assert line.to_pc(5.0) == b""                     # the CR is still on the wire
    assert card.accesses == []


@settings(max_examples=60, deadline=None)
@given(st.lists(st.binary(max_size=40), max_size=12))
def test_any_byte_stream_gets_one_well_formed_reply_per_line(chunks):
    card = FakeCard(code=100)
    bridge, _ = make_bridge(card)
    lines = LineAssembler(max_length=16)
    for chunk in chunks:
        for request in lines.push(chunk):
            text = reply(bridge, request, 0.0)
            assert text == "?" or text == "1" or (text.isdigit() and 0 <= int(text) <= 4095)


BRIDGE_CLIENT = """\
OPEN "COM1:9600,N,8,1,CS0,DS0,CD0" FOR RANDOM AS #1
req$ = "O 768,3": GOSUB Ask
req$ = "I 768": GOSUB Ask
req$ = "A": GOSUB Ask
req$ = "BAD": GOSUB Ask
CLOSE #1
SYSTEM
Ask:
PRINT #1, req$; CHR$(13);
reply$ = ""
DO
    IF LOC(1) > 0 THEN
        c$ = INPUT$(1, #1)
        IF c$ = CHR$(13) THEN PRINT req$; "="; reply$: RETURN
        reply$ = reply$ + c$
    END IF
LOOP
"""


def test_bridge_line_serves_a_basic_program_in_the_interpreter(tmp_path):
    from labbench.bridge import BridgeLine
    from qbasic.host import Host, NullSerialDevice
    from qbasic.program import Limits, load
    from qbasic.screen import TextScreen

    source = tmp_path / "BRIDGE.BAS"
    source.write_text(BRIDGE_CLIENT.replace("\n", "\r\n"), encoding="latin-1")
    line = BridgeLine(FakeCard(code=1234))
    host = Host(serial={1: line, 2: NullSerialDevice()}, disk=tmp_path)
    screen = TextScreen()
    result = load(source).run(host, screen, Limits(max_time=10))
    assert result.status == "ended", screen.transcript()
    assert screen.transcript().split() == ["O", "768,3=1", "I", "768=131", "A=1234", "BAD=?"]
    assert line.answered == 4


def test_a_flood_faster_than_the_line_rate_is_cut_off():
    robot = FakeRobot()
    link = SerialLink(robot)
    link.attach(0.0)
    dropped = link.feed(b"Z" * 10_000, 1.0)
    kept = 10_000 - dropped
    # The kept bytes fill the line from the last call (0 s) to max_backlog
    # after now, and no further.
    assert kept == pytest.approx((1.0 + link.max_backlog) / CHAR_TIME, abs=2)
    data, first, char_time = robot.calls[-1]
    assert first + len(data) * char_time <= 1.0 + link.max_backlog + CHAR_TIME
    # Bytes at the line rate are never dropped.
    t = 2.0
    for _ in range(200):
        assert link.feed(b"@", t) == 0
        t += CHAR_TIME


def test_the_robot_line_follows_the_scenario_switches():
    from labbench.scenario import load_profile
    from labbench.bench import Bench
    from labbench.serve import robot_line
    scenario = load_profile("nominal", {"firmware": {"baud": 4800}})
    assert robot_line(Bench(scenario).robot).baud == 4800
    assert robot_line(FakeRobot()) == LineSettings()


def test_a_bench_error_on_a_serial_port_closes_it_once(stub_factory):
    pytest.importorskip("serial", reason="pyserial is not installed")

    class BrokenRobot(FakeRobot):
        def next_to_pc(self, now):
            raise RuntimeError("simulated bench bug")

    master, slave = os.openpty()
    try:
        log: list[str] = []
        stub_factory(BrokenRobot(), robot_serial=os.ttyname(slave), log_lines=log)
        wait_for(lambda: any("closed (after a bench error)" in line for line in log))
        time.sleep(0.3)                          # a few more turns of the loop
        assert sum("internal error" in line for line in log) == 1
    finally:
        os.close(master)
        os.close(slave)
