"""Sources that play frames already in memory: ``replay://`` (a recording file) and ``sim://`` (a simulation).

Frames are paced by their device timestamps, at real time (``speed=1``), faster or slower (``speed=4``), or
as fast as the reader takes them (``speed=max``). Sequence gaps in the recording (frames the original link
lost) are counted exactly as a live link counts them.
"""

from __future__ import annotations

import math
import threading
import time

from glove.files.recording import Recording
from glove.hardware.device import GloveInfo
from glove.protocol import DataFrame, SequenceTracker
from glove.sources.base import LinkCounters, LinkState, Source


def recording_frame(rec: Recording, i: int) -> DataFrame:
    """Frame ``i`` of a recording as the wire would have delivered it."""
    return DataFrame(
        seq=int(rec.seq[i]),
        device_timestamp_us=int(rec.device_timestamp_us[i]),
        imu_status=rec.imu_status[i],
        raw_gyr=rec.raw_gyr[i],
        raw_acc=rec.raw_acc[i],
        raw_mag=rec.raw_mag[i],
    )


def count_frame(frame: DataFrame, sequence: SequenceTracker, counters: LinkCounters) -> DataFrame:
    """Account for a delivered frame in the link counters (sequence gaps, lost frames); returns it."""
    sequence.frame(frame.seq, frame.device_timestamp_us)
    counters.frames_ok += 1
    counters.seq_gaps, counters.lost_frames, counters.seq_restarts = (
        sequence.seq_gaps, sequence.lost_frames, sequence.restarts
    )
    return frame


def parse_speed(text: str) -> float:
    """``'max'`` (or ``'inf'``) -> inf; otherwise a positive factor of real time."""
    if text.strip().lower() in ("max", "inf", "fast"):
        return math.inf
    try:
        speed = float(text)
    except ValueError:
        raise ValueError(f"speed must be a positive number or 'max', got {text!r}") from None
    if not speed > 0:
        raise ValueError(f"speed must be positive, got {speed}")
    return speed


class RecordingSource(Source):
    """Frames of a :class:`Recording` as a source.

    Parameters
    ----------
    recording : the frames to play.
    url : how the source was opened (reported, never parsed here).
    speed : playback speed relative to the device clock; ``math.inf`` plays as fast as read.
    """

    def __init__(self, recording: Recording, url: str, speed: float = 1.0):
        super().__init__(url)
        if not speed > 0:
            raise ValueError(f"speed must be positive, got {speed}")
        self.recording = recording
        self.speed = speed
        self._index = 0
        self._start_wall: float | None = None
        self._closed = threading.Event()
        self._sequence = SequenceTracker(recording.glove.rate_hz)
        self._counters = LinkCounters(hellos=1)
        self._set_state(LinkState.CONNECTED)

    @property
    def glove(self) -> GloveInfo:
        return self.recording.glove

    @property
    def finished(self) -> bool:
        return self._closed.is_set() or self._index >= self.recording.n_frames

    def read_hello(self, timeout_s: float = 5.0) -> GloveInfo:
        return self.recording.glove

    def read(self, timeout_s: float | None = None) -> DataFrame | None:
        rec = self.recording
        if self.finished:
            if not self._closed.is_set():
                self._set_state(LinkState.ENDED)
            return None
        i = self._index
        if not self._wait_until_due(rec.device_timestamp_us, i, timeout_s):
            return None
        self._index = i + 1
        return count_frame(recording_frame(rec, i), self._sequence, self._counters)

    def _wait_until_due(self, ts_us, i: int, timeout_s: float | None) -> bool:
        """Wait until frame ``i`` (device times ``ts_us``) is due at ``self.speed``; False on timeout or close.

        The one pacing of frames held in memory (this source and the cue-following simulated glove): the
        first frame read starts the clock, each later one is due its device time after it, divided by speed.
        """
        if not math.isfinite(self.speed):
            return True
        now = time.monotonic()
        if self._start_wall is None:
            self._start_wall = now
        wait = self._start_wall + (ts_us[i] - ts_us[0]) * 1e-6 / self.speed - now
        if wait <= 0:
            return True
        if timeout_s is not None and wait > timeout_s:
            self._closed.wait(timeout_s)
            return False
        # An event wait, so close() interrupts the pacing at once.
        return not self._closed.wait(wait)

    def counters(self) -> LinkCounters:
        return LinkCounters(**vars(self._counters))

    def close(self) -> None:
        self._closed.set()
        self._set_state(LinkState.CLOSED)
