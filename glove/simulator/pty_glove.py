"""A simulated glove on a pseudo-terminal: the wire protocol, at real time, through a real serial port.

The program under test opens the pty's slave side through ``serial://PATH`` exactly as it opens a glove. The
glove answers request-hello messages, can damage bytes or drop frames on the wire, and can be "unplugged"
(the pty closed, its link removed) and "plugged in" again on a new pty, the way a USB glove re-enumerates
under a new ``/dev/ttyACM*`` name. A stable symlink (``link_path``) that moves to each new pty plays the part
of udev's ``/dev/serial/by-id/...`` link.

Like the reference firmware on a USB port, the glove samples all the time but sends only while a host has
the port open (the master reports POLLHUP while no one has the slave open), and greets each new host with a
hello. So a host that connects late gets the current frames, not a backlog.

The hello names the side the recording's glove is made for (wire protocol 1.1); a recording whose glove's
side is ``unknown`` is sent as a 1.0 glove sends it, without the side, in every packet
(:func:`glove.protocol.messages.hello_minor`).

Linux (``os.openpty`` and the pty's POLLHUP).
"""

from __future__ import annotations

import fcntl
import os
import select
import struct
import termios
import threading
import time
import tty

import numpy as np

from glove.files.recording import Recording
from glove.protocol import DataFrame, Hello, RequestHello, StreamDecoder, encode_data, encode_hello, frame
from glove.protocol.messages import hello_minor

BACKLOG_S = 0.5  # bytes the reader has not taken, in seconds of stream, beyond which frames are dropped


class PtyGlove:
    """Stream a recording's frames over a pseudo-terminal in the wire format.

    Parameters
    ----------
    recording : the frames to send (e.g. :func:`glove.simulator.scenario.run_scenario`).
    link_path : when given, a symlink kept pointing at the current pty; :meth:`open` returns it.
    speed : wall-clock speed relative to the device clock (1 = real time).
    corrupt_rate : fraction of frames sent with one bit flipped somewhere in their bytes (delimiters too).
    drop_rate : fraction of frames not sent at all.
    seed : seeds the damage, so a run can be repeated.
    loop : start again after the last frame (timestamps and sequence numbers go on), until stopped.
    unplug_at_s : device-clock seconds since the first frame at which to unplug for ``unplug_s`` seconds.

    Attributes
    ----------
    sent, dropped, corrupted, unsent : frame counts: written intact, dropped on purpose, written damaged,
        not written because unplugged, stalled or the reader fell :data:`BACKLOG_S` behind.
    sent_index : (frames written intact,) index of each in the played sequence (recording index plus
        ``n_frames`` per loop), for tests to compare with what arrived.
    hellos : hellos written.
    """

    def __init__(
        self,
        recording: Recording,
        *,
        link_path: str | None = None,
        speed: float = 1.0,
        corrupt_rate: float = 0.0,
        drop_rate: float = 0.0,
        seed: int = 0,
        loop: bool = False,
        unplug_at_s: tuple[float, ...] = (),
        unplug_s: float = 1.0,
    ):
        for name, p in (("corrupt_rate", corrupt_rate), ("drop_rate", drop_rate)):
            if not 0.0 <= p <= 1.0:
                raise ValueError(f"{name} must be between 0 and 1, got {p}")
        if not speed > 0:
            raise ValueError(f"speed must be positive, got {speed}")
        if recording.n_frames == 0:
            raise ValueError("the recording has no frames to send")
        self.recording = recording
        self.link_path = link_path
        self.speed = speed
        self.corrupt_rate, self.drop_rate = corrupt_rate, drop_rate
        self.loop = loop
        self.unplug_s = unplug_s
        self._unplug_at_us = sorted(round(s * 1e6) for s in unplug_at_s)
        self._rng = np.random.default_rng(seed)
        self._lock = threading.RLock()
        self._master: int | None = None
        self._host_open = False  # a host has the slave side open
        self._pty_path: str | None = None
        self._pending = bytearray()
        self._hello_due = False
        self._replug_at: float | None = None
        self._stall_until = 0.0
        self._requests = StreamDecoder()
        bytes_per_s = len(frame(encode_data(self._frame(0, 0, 0)))) * recording.glove.rate_hz
        self._backlog_limit = int(BACKLOG_S * bytes_per_s)
        self.sent = self.dropped = self.corrupted = self.unsent = self.hellos = 0
        self.sent_index: list[int] = []
        self.plug_ins = 0

    # --- the port ---

    @property
    def path(self) -> str | None:
        """What a client opens: the link when there is one, else the current pty (None while unplugged)."""
        return self.link_path or self._pty_path

    @property
    def pty_path(self) -> str | None:
        return self._pty_path

    @property
    def plugged_in(self) -> bool:
        return self._master is not None

    def open(self) -> str:
        """Create the first pty; returns :attr:`path`."""
        self.plug_in()
        return self.path

    def plug_in(self) -> None:
        """A new pty (and link to it); a hello goes out before the next frame, as after a glove boots."""
        with self._lock:
            if self._master is not None:
                return
            master, slave = os.openpty()
            # Raw mode before any client opens it: no echo, no CR/LF translation, no line buffering.
            tty.setraw(slave, termios.TCSANOW)
            self._pty_path = os.ttyname(slave)
            # Closed at once: from now on POLLHUP on the master tells whether a host has the port open.
            os.close(slave)
            os.set_blocking(master, False)
            self._master = master
            self._host_open = False
            if self.link_path:
                tmp = f"{self.link_path}.{os.getpid()}.tmp"
                os.symlink(self._pty_path, tmp)
                os.replace(tmp, self.link_path)  # atomic: a client sees the old link or the new one
            self._requests.resync()
            self._replug_at = None
            self.plug_ins += 1

    def unplug(self, outage_s: float | None = None) -> None:
        """Close both ends of the pty and remove the link; plug in again after ``outage_s`` (None: never)."""
        with self._lock:
            if self._master is not None:
                os.close(self._master)
                self._master = None
                self._host_open = False
                self._pending.clear()  # bytes in flight are lost with the cable
                if self.link_path and os.path.islink(self.link_path):
                    os.unlink(self.link_path)
            self._replug_at = None if outage_s is None else time.monotonic() + outage_s

    def stall(self, seconds: float) -> None:
        """Stop sending for ``seconds`` with the port left open (a firmware hang or a stuck cable)."""
        self._stall_until = time.monotonic() + seconds

    def close(self) -> None:
        self.unplug(None)

    # --- streaming ---

    def run(self, stop: threading.Event | None = None) -> None:
        """Send every frame at its time (all again and again with ``loop``) until the end or ``stop``."""
        stop = stop or threading.Event()
        if self._master is None:
            self.plug_in()
        rec = self.recording
        ts, seq = rec.device_timestamp_us, rec.seq
        period_us = round(1e6 / rec.glove.rate_hz)
        span_us = int(ts[-1] - ts[0]) + period_us  # one pass, for the next loop's timestamps
        span_seq = int(seq[-1]) - int(seq[0]) + 1
        start = time.monotonic()
        k = 0  # frames played, over all loops
        n = rec.n_frames
        while not stop.is_set():
            passes, i = divmod(k, n)
            if passes and not self.loop:
                break
            t_us = int(ts[i]) + passes * span_us
            elapsed_us = t_us - int(ts[0])
            self._service(start + elapsed_us * 1e-6 / self.speed, stop)
            if stop.is_set():
                break
            while self._unplug_at_us and elapsed_us >= self._unplug_at_us[0]:
                self._unplug_at_us.pop(0)
                self.unplug(self.unplug_s / self.speed)
            s = (int(seq[i]) + passes * span_seq) % 65536
            self._emit(k, self._frame(i, s, t_us))
            k += 1
        self._drain(stop)
        self.close()

    def _frame(self, i: int, seq: int, t_us: int) -> DataFrame:
        rec = self.recording
        return DataFrame(seq, t_us, rec.imu_status[i], rec.raw_gyr[i], rec.raw_acc[i], rec.raw_mag[i])

    def _emit(self, k: int, f: DataFrame) -> None:
        with self._lock:
            if not self._host_open or time.monotonic() < self._stall_until:
                self.unsent += 1
                return
            if self._hello_due:
                # The hello announces the sequence number of this frame, so its loss would be counted.
                self._write(frame(encode_hello(Hello(self.recording.glove, f.seq, f.device_timestamp_us))))
                self._hello_due = False
                self.hellos += 1
            if self.drop_rate and self._rng.random() < self.drop_rate:
                self.dropped += 1
                return
            wire = bytearray(frame(encode_data(f, hello_minor(self.recording.glove))))
            damaged = bool(self.corrupt_rate) and self._rng.random() < self.corrupt_rate
            if damaged:
                wire[self._rng.integers(len(wire))] ^= 1 << int(self._rng.integers(8))
            if len(self._pending) > self._backlog_limit:
                self.unsent += 1  # nobody reads: like a UART, the glove does not wait
                return
            self._write(bytes(wire))
            if damaged:
                self.corrupted += 1
            else:
                self.sent += 1
                self.sent_index.append(k)

    def _write(self, data: bytes) -> None:
        self._pending += data
        self._flush()

    def _flush(self) -> None:
        if self._master is None or not self._pending:
            return
        try:
            n = os.write(self._master, self._pending)
        except BlockingIOError:
            return
        del self._pending[:n]

    def _service(self, until: float, stop: threading.Event) -> None:
        """Until the wall-clock time ``until``: notice hosts, answer requests, flush output, plug in again."""
        while not stop.is_set():
            now = time.monotonic()
            with self._lock:
                if self._replug_at is not None and now >= self._replug_at:
                    self.plug_in()
                master = self._master
                want_write = bool(self._pending)
            if now >= until:
                return
            timeout = min(until - now, 0.05)
            if self._replug_at is not None:
                timeout = max(0.0, min(timeout, self._replug_at - now))
            if master is None:
                stop.wait(timeout)
                continue
            poller = select.poll()
            poller.register(master, select.POLLIN | (select.POLLOUT if want_write else 0))
            try:
                events = poller.poll(timeout * 1000.0)
            except OSError:
                continue  # unplugged by another thread while waiting
            revents = events[0][1] if events else 0
            with self._lock:
                if self._master != master:
                    continue
                if revents & select.POLLHUP:
                    if self._host_open:
                        self._host_open = False  # the host closed the port; what it did not read is gone
                        self._pending.clear()
                    # POLLHUP stays set until a host opens the slave: wait a little instead of spinning.
                    hup_wait = min(0.005, max(0.0, until - time.monotonic()))
                else:
                    hup_wait = 0.0
                    if not self._host_open:
                        self._host_open = True
                        self._hello_due = True  # a host opened the port: greet it
                    if revents & select.POLLIN:
                        self._read_requests()
                    if revents & select.POLLOUT:
                        self._flush()
            if hup_wait:
                stop.wait(hup_wait)

    def _read_requests(self) -> None:
        try:
            data = os.read(self._master, 4096)
        except OSError:
            return  # EAGAIN, or EIO as the host closes: nothing to answer
        for msg in self._requests.feed(data):
            if isinstance(msg, RequestHello):
                self._hello_due = True

    def _drain(self, stop: threading.Event, timeout_s: float = 2.0) -> None:
        """Before closing at the end, give a connected host up to ``timeout_s`` to read what was sent."""
        deadline = time.monotonic() + timeout_s
        empty_polls = 0
        while time.monotonic() < deadline and not stop.is_set() and empty_polls < 2:
            with self._lock:
                if self._master is None or not self._host_open:
                    return
                self._flush()
                waiting = len(self._pending) + _unread(self._pty_path)
            # Two empty polls in a row: the kernel may still be moving the last bytes into the slave's queue.
            empty_polls = empty_polls + 1 if waiting == 0 else 0
            stop.wait(0.02)


def _unread(pty_path: str) -> int:
    """Bytes queued for the reader of a pty's slave side (0 when it cannot be asked)."""
    try:
        fd = os.open(pty_path, os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
    except OSError:
        return 0
    try:
        return struct.unpack("i", fcntl.ioctl(fd, termios.FIONREAD, b"\0\0\0\0"))[0]
    finally:
        os.close(fd)
