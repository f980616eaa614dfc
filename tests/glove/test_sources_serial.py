"""``serial://`` end to end: the simulated glove on a pseudo-terminal, unplugged, silent, renamed, refused.

Waits are on conditions (frames read, link states reported), never fixed sleeps; every glove thread,
subprocess and source is stopped in the test that started it.
"""

import os
import selectors
import subprocess
import sys
import threading
import time
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import serial

from glove.protocol import Hello, encode_data, encode_hello, frame
from glove.simulator.pty_glove import PtyGlove
from glove.simulator.scenario import Scenario, run_scenario
from glove.sources import LinkState, SourceError, discovery, open_source
from glove.sources import serial_source as serial_source_module
from glove.sources.serial_source import SerialSource
from tests.glove.test_protocol_messages import repack
from tests.glove.wire_helpers import glove_info, random_frames

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = Scenario(motion="fist_clench", reps=1, seed=3, reference_s=0.5)


@pytest.fixture(scope="module")
def recording():
    return run_scenario(SCENARIO)


class StateLog:
    """Link states with their times, and a condition wait on them."""

    def __init__(self, source):
        self.events: list[tuple[float, LinkState]] = []
        self._cond = threading.Condition()
        source.add_state_listener(self._on_state)

    def _on_state(self, state):
        with self._cond:
            self.events.append((time.monotonic(), state))
            self._cond.notify_all()

    def wait_for(self, state, after: int = 0, timeout_s: float = 5.0) -> int:
        """Index of the first ``state`` at or after event ``after``; fails after ``timeout_s``."""
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while True:
                for i in range(after, len(self.events)):
                    if self.events[i][1] == state:
                        return i
                remaining = deadline - time.monotonic()
                assert remaining > 0, f"no {state.value} within {timeout_s} s; states: {self.states()}"
                self._cond.wait(remaining)

    def states(self):
        return [s.value for _, s in self.events]


class RunningGlove:
    """A :class:`PtyGlove` streaming in a thread, stopped and joined on exit."""

    def __init__(self, rec, **kwargs):
        self.glove = PtyGlove(rec, **kwargs)
        self.path = self.glove.open()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self.glove.run, args=(self._stop,), name="pty-glove")

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc):
        self._stop.set()
        self._thread.join(timeout=5)
        assert not self._thread.is_alive()
        self.glove.close()


def read_until_quiet(src, quiet_s=1.0, limit=100_000):
    """Frames until none arrives for ``quiet_s``."""
    out = []
    while len(out) < limit:
        f = src.read(timeout_s=quiet_s)
        if f is None:
            return out
        out.append(f)
    return out


def assert_frames_are_recording_rows(frames, rec, played_index):
    """Each frame equals the recording row the glove sent it from."""
    idx = np.asarray(played_index)
    assert len(frames) == len(idx)
    assert np.array_equal([f.device_timestamp_us for f in frames], rec.device_timestamp_us[idx])
    assert np.array_equal([f.seq for f in frames], rec.seq[idx])
    for name in ("raw_gyr", "raw_acc", "raw_mag", "imu_status"):
        assert np.array_equal(np.stack([getattr(f, name) for f in frames]), getattr(rec, name)[idx]), name


def first_line(proc, timeout_s=30.0) -> str:
    sel = selectors.DefaultSelector()
    sel.register(proc.stdout, selectors.EVENT_READ)
    try:
        assert sel.select(timeout_s), f"simulate-glove printed nothing within {timeout_s} s"
    finally:
        sel.close()
    line = proc.stdout.readline().strip()
    assert line, f"simulate-glove exited early: {proc.stderr.read()}"
    return line


@pytest.fixture
def simulate_glove():
    """Start ``glove-rehab simulate-glove`` with extra arguments; returns (process, first line)."""
    procs = []

    def start(*args):
        cmd = [sys.executable, "-m", "app", "simulate-glove", "--motion", SCENARIO.motion, "--reps", str(SCENARIO.reps),
               "--seed", str(SCENARIO.seed), "--reference-s", str(SCENARIO.reference_s), *args]
        proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        procs.append(proc)
        return proc, first_line(proc)

    yield start
    for proc in procs:
        if proc.poll() is None:
            proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        proc.stderr.close()


def test_simulate_glove_on_a_pty_read_through_serial_gives_the_simulators_frames(simulate_glove, recording):
    proc, path = simulate_glove("--speed", "4")
    assert path.startswith("/dev/")
    src = open_source(f"serial://{path}")
    try:
        assert src.read_hello(timeout_s=10) == recording.glove
        frames = read_until_quiet(src)
        c = src.counters()
    finally:
        src.close()
    assert proc.wait(timeout=10) == 0
    # The glove streams from its start; the host joins a few frames in and then gets every one to the end.
    k0 = int(np.searchsorted(recording.device_timestamp_us, frames[0].device_timestamp_us))
    assert k0 < 100
    assert_frames_are_recording_rows(frames, recording, np.arange(k0, recording.n_frames))
    assert (c.crc_errors, c.decode_errors, c.lost_frames, c.overruns) == (0, 0, 0, 0)


def test_simulate_glove_unplugged_mid_stream_the_source_reports_the_loss_and_recovers(simulate_glove, recording,
                                                                                      tmp_path):
    link = tmp_path / "glove-by-id"
    proc, path = simulate_glove("--speed", "4", "--link", str(link), "--unplug-at", "3", "--unplug-s", "2")
    assert path == str(link)
    src = open_source(f"serial://{path}")
    log = StateLog(src)
    try:
        src.read_hello(timeout_s=10)
        frames = read_until_quiet(src, quiet_s=3.0)  # the outage is 0.5 s of wall time
        lost = log.wait_for(LinkState.LOST)
        back = log.wait_for(LinkState.CONNECTED, after=lost)
        assert log.wait_for(LinkState.RECONNECTING, after=lost) < back
        c = src.counters()
    finally:
        src.close()
    assert proc.wait(timeout=10) == 0
    ts = np.array([f.device_timestamp_us for f in frames])
    k = np.searchsorted(recording.device_timestamp_us, ts)
    assert_frames_are_recording_rows(frames, recording, k)
    jumps = np.flatnonzero(np.diff(k) > 1)
    assert len(jumps) == 1, "one outage, one gap"
    gap = int(k[jumps[0] + 1] - k[jumps[0]] - 1)
    # The 200 frames of the 2 s outage, plus those in flight when the cable went and those sampled before
    # the source reopened the port (its retry period is 0.2 s of wall time: 80 frames at speed 4).
    assert 200 <= gap <= 200 + 25 + 80
    assert c.lost_frames == gap and c.seq_gaps == 1 and c.crc_errors == 0
    assert c.disconnects >= 1 and c.reconnects == 1 and c.hellos >= 2
    assert k[-1] == recording.n_frames - 1


def test_unplug_is_noticed_at_once_and_the_glove_found_again_by_serial_number(recording, tmp_path, monkeypatch):
    """The port comes back under another name: found through its USB serial number."""
    with RunningGlove(recording, speed=2) as running:
        glove = running.glove
        alias = tmp_path / "ttyACM0"  # the name the glove had when the session started
        alias.symlink_to(glove.pty_path)
        # The fake port list shows the glove wherever it is now, with its serial number.
        def ports():
            return [SimpleNamespace(device=glove.pty_path, serial_number="SIM-0003", vid=1, pid=2, product="sim")]

        monkeypatch.setattr(discovery, "comports", lambda: ports() if glove.pty_path else [])
        src = open_source(f"serial://{alias}")
        log = StateLog(src)
        try:
            src.read_hello(timeout_s=5)
            before = [src.read(timeout_s=2) for _ in range(50)]
            t_unplug = time.monotonic()
            glove.unplug(outage_s=None)
            alias.unlink()  # the old name is gone for good
            i_lost = log.wait_for(LinkState.LOST)
            assert log.events[i_lost][0] - t_unplug < 1.0
            glove.plug_in()
            log.wait_for(LinkState.CONNECTED, after=i_lost)
            after = [src.read(timeout_s=2) for _ in range(50)]
            assert src.device == glove.pty_path
            c = src.counters()
        finally:
            src.close()
    assert None not in before + after
    frames = before + after
    k = np.searchsorted(recording.device_timestamp_us, [f.device_timestamp_us for f in frames])
    assert_frames_are_recording_rows(frames, recording, k)
    assert c.lost_frames == int(np.sum(np.diff(k) - 1)) > 0


def test_a_silent_glove_is_lost_within_one_second_and_resumes(recording):
    with RunningGlove(recording) as running:
        src = open_source(f"serial://{running.path}")
        log = StateLog(src)
        try:
            src.read_hello(timeout_s=5)
            before = [src.read(timeout_s=2) for _ in range(30)]
            assert None not in before
            t_stall = time.monotonic()
            running.glove.stall(1.5)
            i_lost = log.wait_for(LinkState.LOST)
            assert 0.5 < log.events[i_lost][0] - t_stall < 1.0
            log.wait_for(LinkState.CONNECTED, after=i_lost, timeout_s=5)
            after = [src.read(timeout_s=2) for _ in range(30)]
            assert None not in after
            c = src.counters()
        finally:
            src.close()
    frames = before + after
    k = np.searchsorted(recording.device_timestamp_us, [f.device_timestamp_us for f in frames])
    assert_frames_are_recording_rows(frames, recording, k)
    assert c.lost_frames == int(np.sum(np.diff(k) - 1)) >= 100  # 1.5 s without frames at 100 Hz


def test_damaged_bytes_on_the_wire_are_counted_and_never_delivered(recording):
    with RunningGlove(recording, speed=4, corrupt_rate=0.05, drop_rate=0.02, seed=9) as running:
        src = open_source(f"serial://{running.path}")
        try:
            src.read_hello(timeout_s=5)
            frames = read_until_quiet(src)
            c = src.counters()
        finally:
            src.close()
        glove = running.glove
    k = np.searchsorted(recording.device_timestamp_us, [f.device_timestamp_us for f in frames])
    assert_frames_are_recording_rows(frames, recording, k)
    assert glove.corrupted > 10 and glove.dropped > 5
    assert c.crc_errors + c.decode_errors >= glove.corrupted - 1  # the first damage may precede the host
    assert c.lost_frames == int(np.sum(np.diff(k) - 1))
    # Every frame sent intact after the host joined arrived.
    sent = np.asarray(glove.sent_index)
    assert np.array_equal(k, sent[sent >= k[0]])


def test_serial_auto_finds_the_glove_by_usb_ids(recording, monkeypatch):
    with RunningGlove(recording, speed=4) as running:
        other = SimpleNamespace(device="/dev/nonexistent-modem", serial_number="X", vid=0x1234, pid=0x5678,
                                product="modem")
        glove_port = SimpleNamespace(device=running.path, serial_number="SIM-0003", vid=discovery.REFERENCE_VID,
                                     pid=discovery.REFERENCE_PID, product="Glove Rehab IMU glove")
        monkeypatch.setattr(discovery, "comports", lambda: [other, glove_port])
        assert discovery.find_glove_ports() == [running.path]
        assert discovery.find_glove_ports("SIM-0003") == [running.path]
        src = open_source("serial://auto")
        try:
            assert src.read_hello(timeout_s=5).serial_number == "SIM-0003"
            assert src.read(timeout_s=2) is not None
        finally:
            src.close()


def test_a_glove_speaking_another_major_version_is_refused_clearly():
    master, slave = os.openpty()
    path = os.ttyname(slave)
    os.close(slave)
    try:
        src = SerialSource(f"serial://{path}", path, hello_retry_s=0.1)
        try:
            # Answer the host's request-hello with a hello of protocol 2.
            bad = frame(repack(encode_hello(Hello(glove_info())), major=2))
            request = read_from_host(master, timeout_s=5)
            assert request, "the source sent no request-hello"
            os.write(master, bad)
            with pytest.raises(SourceError, match=r"protocol 2\.0; this program reads 1\.x \(update glove-rehab\)"):
                src.read_hello(timeout_s=5)
        finally:
            src.close()
    finally:
        os.close(master)


def read_from_host(master: int, timeout_s: float) -> bytes:
    """Bytes the host wrote to a pty's slave side, waiting for the host to open it and write."""
    import select

    poller = select.poll()
    poller.register(master, select.POLLIN)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        events = poller.poll(100)
        if events and events[0][1] & select.POLLHUP:
            # Nobody has the slave open yet; the kernel offers no event for the open itself.
            time.sleep(0.01)
            continue
        if events:
            return os.read(master, 4096)
    return b""


class FakePort:
    """A serial port that plays bytes and fails with ``error`` once ``fail_after`` bytes were read."""

    def __init__(self, stream: bytearray, error: BaseException | None, fail_after: int, gate: threading.Event):
        self.stream, self.error, self.fail_after, self.gate = stream, error, fail_after, gate
        self.read_bytes = 0
        self.closed = False

    @property
    def in_waiting(self):
        return min(len(self.stream), 500)

    def read(self, n):
        if not self.gate.wait(timeout=0.05):
            return b""  # a read timeout, until the test is listening
        if self.error is not None and self.read_bytes >= self.fail_after:
            raise self.error
        chunk = bytes(self.stream[: min(n, 500)])
        del self.stream[: len(chunk)]
        self.read_bytes += len(chunk)
        return chunk

    def write(self, data):
        return len(data)

    def close(self):
        self.closed = True


@pytest.mark.parametrize("error", [
    serial.SerialException("device reports readiness to read but returned no data"),
    OSError(5, "Input/output error"),
    pytest.importorskip("termios").error(5, "Input/output error"),
])
def test_reader_survives_each_kind_of_port_error_and_loses_no_frame_that_arrived(monkeypatch, error):
    frames = random_frames(400, 6, 11)
    stream = bytearray(frame(encode_hello(Hello(glove_info("reduced"), 0, 0))))
    stream += b"".join(frame(encode_data(f)) for f in frames)
    ports = []
    gate = threading.Event()

    def open_port(device, **kwargs):
        # The first port fails after 20,000 bytes; the one opened after it plays the rest of the stream.
        port = FakePort(stream, error if not ports else None, fail_after=20_000, gate=gate)
        ports.append(port)
        return port

    monkeypatch.setattr(serial_source_module.serial, "serial_for_url", open_port)
    src = SerialSource("serial:///dev/fake", "/dev/fake", retry_s=0.01)
    log = StateLog(src)
    gate.set()
    try:
        src.read_hello(timeout_s=5)
        got = read_until_quiet(src, quiet_s=1.0)
        i_lost = log.wait_for(LinkState.LOST)
        log.wait_for(LinkState.CONNECTED, after=i_lost)
        c = src.counters()
    finally:
        src.close()
    assert ports[0].closed and len(ports) >= 2  # then reopened whenever the played-out port falls silent
    assert type(error).__name__ in src.losses[0][1]
    # The frame cut by the error is lost and counted; every other one arrives, in order.
    got_ts = [f.device_timestamp_us for f in got]
    sent_ts = [f.device_timestamp_us for f in frames]
    assert set(got_ts) <= set(sent_ts) and got_ts == sorted(got_ts)
    # Played out, the second port falls silent and is lost in turn: reopening goes on.
    assert c.lost_frames == 400 - c.frames_ok == 1 and c.decode_errors == 1  # the cut frame's tail
    assert c.disconnects >= 1 and c.reconnects >= 1


@pytest.mark.parametrize("hand", ["left", "unknown"])
def test_the_pty_glove_says_its_side_in_a_1_1_hello_or_speaks_1_0_when_it_cannot(hand):
    rec = run_scenario(replace(SCENARIO, hand=hand))
    with RunningGlove(rec) as running:
        src = open_source(f"serial://{running.path}")
        try:
            hello = src.read_hello(timeout_s=5)
            frames = [src.read(timeout_s=2) for _ in range(5)]
        finally:
            src.close()
    assert hello == rec.glove and hello.hand == hand
    assert None not in frames
