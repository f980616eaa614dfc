"""``serial://``: a glove on a serial port, read by a thread that survives unplugging.

The reader thread owns the port. It moves bytes into a :class:`~glove.protocol.StreamDecoder` and the frames
into a queue the consumer drains with :meth:`SerialSource.read`. When the port fails (``SerialException``,
``OSError``, ``termios.error``) or falls silent for :attr:`silence_s` (0.75 s: 75 frames at 100 Hz), the link
is LOST; the thread then keeps reopening it (RECONNECTING), at the same path or, when that path is gone,
wherever the glove's USB serial number shows up, asks for a hello, and goes on (CONNECTED). Frames already
read stay in the queue; the decoder keeps its sequence state, so the frames the outage cost are counted.
"""

from __future__ import annotations

import os
import threading
import time
from collections import deque

import serial

from glove.hardware.device import GloveInfo
from glove.messages import QT_TRANSLATE_NOOP
from glove.protocol import DataFrame, Hello, StreamDecoder, VersionError, encode_request_hello, frame
from glove.sources import discovery
from glove.sources.base import GloveChangedError, LinkCounters, LinkState, Source, SourceError

try:  # termios exists on POSIX only; pyserial raises its errors from tcsetattr on a vanished port.
    import termios

    LINK_ERRORS: tuple[type[BaseException], ...] = (serial.SerialException, OSError, termios.error)
except ImportError:  # pragma: no cover - Windows
    LINK_ERRORS = (serial.SerialException, OSError)

DEFAULT_BAUD = 921_600  # the reference firmware's rate, above the 498,000 baud the link budget requires
QUEUE_FRAMES = 60_000  # ten minutes at 100 Hz: a reader that falls further behind loses the oldest


class SerialSource(Source):
    """A glove on a serial port, with reconnection.

    Parameters
    ----------
    url : as given to :func:`glove.sources.open_source`.
    port : device path (``/dev/ttyACM0``, ``COM3``), or None to find the glove with
        :func:`glove.sources.discovery.find_glove_ports`.
    serial_number : the glove's USB serial number, to find it among the ports; otherwise learnt from the
        first hello, so the glove is found again if it comes back under another name.
    vid, pid : USB ids to look for when neither port nor serial number is known.
    baudrate : bits per second (USB CDC ports ignore it; UART bridges need it).
    silence_s : no valid message for this long after one arrived means the glove is gone.
    boot_grace_s : after (re)opening, how long the glove may take to send its first valid message (a board
        that resets on open needs its boot time); a port silent for longer is tried again.
    retry_s : pause between attempts to reopen.
    hello_retry_s : after (re)opening, a request-hello is sent this often until a hello arrives.
    queue_frames : frames held for a slow reader before the oldest are dropped (counted).
    """

    def __init__(
        self,
        url: str,
        port: str | None = None,
        *,
        serial_number: str | None = None,
        vid: int = discovery.REFERENCE_VID,
        pid: int = discovery.REFERENCE_PID,
        baudrate: int = DEFAULT_BAUD,
        silence_s: float = 0.75,
        boot_grace_s: float = 3.0,
        retry_s: float = 0.2,
        hello_retry_s: float = 0.5,
        queue_frames: int = QUEUE_FRAMES,
    ):
        super().__init__(url)
        self.port_path = port
        self.serial_number = serial_number
        self.vid, self.pid, self.baudrate = vid, pid, baudrate
        self.silence_s, self.boot_grace_s = silence_s, boot_grace_s
        self.retry_s, self.hello_retry_s = retry_s, hello_retry_s
        self.device: str | None = None  # the device path currently (or last) open
        self.last_error = ""  # why the link was last lost or could not be opened
        self.losses: deque[tuple[float, str]] = deque(maxlen=20)  # (monotonic time, why) of recent losses
        self._decoder = StreamDecoder()
        self._cond = threading.Condition()
        self._queue: deque = deque(maxlen=queue_frames)
        self._glove: GloveInfo | None = None
        self._extra = LinkCounters()  # disconnects, reconnects, dropped, mismatched frames
        self._lost_once = False
        self._candidate = 0  # which of several candidate ports to try next
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"glove-serial {port or 'auto'}", daemon=True)
        self._thread.start()

    # --- consumer side ---

    @property
    def glove(self) -> GloveInfo | None:
        return self._glove

    @property
    def finished(self) -> bool:
        return self._stop.is_set()

    def read_hello(self, timeout_s: float = 5.0) -> GloveInfo:
        deadline = time.monotonic() + timeout_s
        with self._cond:
            while self._glove is None:
                refusal = self._decoder.last_refusal
                if isinstance(refusal, VersionError):
                    raise SourceError(QT_TRANSLATE_NOOP("glove", "{port}: {message}").format(
                        port=self.device or self.url, message=refusal))
                remaining = deadline - time.monotonic()
                if remaining <= 0 or self._stop.is_set():
                    c = self._decoder.counters
                    details = QT_TRANSLATE_NOOP("glove", "state {state}; {bytes} bytes read, {crc} CRC errors, "
                                                         "{decode} decode errors, {refused} refused").format(
                        state=self.state.value, bytes=c.bytes, crc=c.crc_errors, decode=c.decode_errors,
                        refused=c.refused)
                    last = self.last_error or self._decoder.last_error
                    if last:
                        details = QT_TRANSLATE_NOOP("glove", "{message}; last error: {error}").format(message=details,
                                                                                                       error=last)
                    raise SourceError(
                        QT_TRANSLATE_NOOP("glove", "no hello from a glove on {port} within {seconds} s ({details}): "
                                                   "is the glove plugged in and running the glove-rehab "
                                                   "firmware?").format(
                            port=self.device or self.port_path or QT_TRANSLATE_NOOP("glove", "any matching port"),
                            seconds=f"{timeout_s:g}", details=details)
                    )
                self._cond.wait(remaining)
            return self._glove

    def read(self, timeout_s: float | None = None) -> DataFrame | None:
        deadline = None if timeout_s is None else time.monotonic() + timeout_s
        with self._cond:
            while True:
                if self._stop.is_set():
                    return None
                # Frames wait for the hello: without it nobody knows what their counts mean.
                if self._glove is not None and self._queue:
                    item = self._queue.popleft()
                    if isinstance(item, GloveChangedError):
                        raise item
                    if item.n_imus != self._glove.n_imus:
                        self._extra.decode_errors += 1  # sent before the hello, by a glove of another size
                        continue
                    return item
                remaining = None if deadline is None else deadline - time.monotonic()
                if remaining is not None and remaining <= 0:
                    return None
                self._cond.wait(remaining)

    def counters(self) -> LinkCounters:
        with self._cond:
            d = self._decoder.counters.as_dict()
            e = self._extra
            d["decode_errors"] += e.decode_errors
            return LinkCounters(**d, disconnects=e.disconnects, reconnects=e.reconnects, dropped=e.dropped)

    def close(self) -> None:
        self._stop.set()
        with self._cond:
            self._cond.notify_all()
        if self._thread.is_alive() and self._thread is not threading.current_thread():
            self._thread.join(timeout=5.0)
        self._set_state(LinkState.CLOSED)

    # --- reader thread ---

    def _run(self) -> None:
        port = None
        try:
            while not self._stop.is_set():
                if port is None:
                    port = self._open()
                    if port is None:
                        self._stop.wait(self.retry_s)
                        continue
                    opened_at, last_valid, hello_seen, asked_at = time.monotonic(), None, False, -1e9
                try:
                    now = time.monotonic()
                    if not hello_seen and now - asked_at >= self.hello_retry_s:
                        port.write(frame(encode_request_hello()))
                        asked_at = now
                    data = port.read(port.in_waiting or 1)
                except LINK_ERRORS as exc:
                    port = self._lose(port, f"{type(exc).__name__}: {exc}")
                    continue
                now = time.monotonic()
                if data:
                    n_valid, got_hello = self._take(data)
                    if n_valid:
                        last_valid = now
                        hello_seen = hello_seen or got_hello
                        if self.state != LinkState.CONNECTED:
                            if self._lost_once:
                                self._extra.reconnects += 1
                            self._set_state(LinkState.CONNECTED)
                quiet_since = opened_at if last_valid is None else last_valid
                limit = self.boot_grace_s if last_valid is None else self.silence_s
                if now - quiet_since > limit:
                    port = self._lose(port, QT_TRANSLATE_NOOP("glove", "no valid message for {seconds} s").format(
                        seconds=f"{now - quiet_since:.2f}"))
                    self._candidate += 1  # several candidate ports: try the next one
        finally:
            if port is not None:
                _close_quietly(port)

    def _take(self, data: bytes) -> tuple[int, bool]:
        """Decode bytes and queue their frames; returns (valid messages, whether one was a hello)."""
        with self._cond:
            msgs = self._decoder.feed(data)
            got_hello = False
            for m in msgs:
                if isinstance(m, Hello):
                    got_hello = True
                    if self._glove is None:
                        self._glove = m.glove
                        self.serial_number = self.serial_number or m.glove.serial_number
                    elif m.glove != self._glove:
                        self._queue.append(GloveChangedError(self._glove, m.glove))
                        self._glove = m.glove
                elif isinstance(m, DataFrame):
                    if len(self._queue) == self._queue.maxlen:
                        self._extra.dropped += 1  # the deque drops the oldest on append
                    self._queue.append(m)
            if msgs:
                self._cond.notify_all()
            return len(msgs), got_hello

    def _candidates(self) -> list[str]:
        if self.port_path is not None:
            # The named port first; if it vanished, wherever the glove's serial number now appears.
            if os.path.exists(self.port_path) or not self.serial_number or not self.port_path.startswith("/"):
                return [self.port_path]
            return discovery.find_glove_ports(self.serial_number) or [self.port_path]
        return discovery.find_glove_ports(self.serial_number, self.vid, self.pid)

    def _open(self):
        """Open the glove's port, or return None (with :attr:`last_error` saying why)."""
        try:
            candidates = self._candidates()
        except LINK_ERRORS as exc:
            self.last_error = QT_TRANSLATE_NOOP("glove", "cannot list serial ports: {error}").format(error=exc)
            return None
        if not candidates:
            self.last_error = (
                QT_TRANSLATE_NOOP("glove", "no serial port with USB serial number {serial}").format(
                    serial=self.serial_number) if self.serial_number
                else QT_TRANSLATE_NOOP("glove", "no serial port with USB id {usb_id}").format(
                    usb_id=f"{self.vid:04x}:{self.pid:04x}")
            )
            return None
        device = candidates[self._candidate % len(candidates)]
        try:
            port = serial.serial_for_url(device, baudrate=self.baudrate, timeout=0.05, write_timeout=0.5,
                                         exclusive=True)
        except LINK_ERRORS as exc:
            self.last_error = QT_TRANSLATE_NOOP("glove", "cannot open {port}: {error}").format(port=device, error=exc)
            self._candidate += 1
            return None
        self.device = device
        with self._cond:
            self._decoder.resync()  # bytes of a frame cut by the outage must not join the new stream
        if self.state != LinkState.CONNECTED:
            self._set_state(LinkState.RECONNECTING if self._lost_once else LinkState.CONNECTING)
        return port

    def _lose(self, port, reason: str) -> None:
        """Close the port after a failure; a link that had been CONNECTED is reported LOST. Returns None."""
        _close_quietly(port)
        self.last_error = reason
        with self._cond:
            self._decoder.resync()
        if self.state == LinkState.CONNECTED:
            with self._cond:
                self._extra.disconnects += 1
            self._lost_once = True
            self.losses.append((time.monotonic(), reason))
            self._set_state(LinkState.LOST)
            if not self._stop.is_set():
                self._set_state(LinkState.RECONNECTING)
        return None


def _close_quietly(port) -> None:
    try:
        port.close()
    except LINK_ERRORS:
        pass  # the port is already gone; closing it can only fail the same way
