"""The stream time the window shows on each frame: samples paced out at the wall clock's rate, free of Qt.

The engine writes joint angles into the ring buffer a chunk at a time (``EngineConfig.gather_s``, 40 ms: four
samples at 100 Hz), because fewer, vectorised pipeline calls hold the interpreter less against the GUI thread.
A window that drew "everything written so far" on its 60 Hz timer therefore had at most 25 new pictures a
second to show, each a 40 ms jump. The display clock decouples the two: it runs at the wall clock's rate,
a little behind the newest sample (``lag_s``, about one chunk), so that each of the timer's frames shows the
samples whose time has come, one or two at 100 Hz, and the picture moves on every frame whatever the chunk.

Only the display is paced: every sample is still written, recorded and stored as it was measured; the clock
only says up to which sample time the window draws. It never runs ahead of the newest sample (nothing is
shown that was not measured), it never runs backwards, and it never falls further behind than ``max_lag_s``
(a window that was blocked jumps to the present rather than replaying the past). A drift between the
glove's clock and the wall clock is taken up slowly (``follow_s``). When the stream has stopped the window
draws the newest sample (:meth:`DisplayClock.at`, ``streaming=False``).
"""

from __future__ import annotations

import time


class DisplayClock:
    """The sample time (s, on the stream's clock) up to which the window draws, advanced by the wall clock.

    Parameters
    ----------
    lag_s : how far behind the newest sample the clock runs in steady state (s); about one chunk, so that
        the next chunk arrives before the clock reaches the end of this one.
    max_lag_s : the clock never falls further behind the newest sample than this (s).
    follow_s : time constant (s) with which the clock's lag is pulled back to ``lag_s`` (clock drift, jitter).
    clock : the wall clock, seconds (``time.monotonic``; a test passes its own).
    """

    def __init__(self, lag_s: float = 0.05, max_lag_s: float = 0.25, follow_s: float = 1.0, clock=time.monotonic):
        if not 0.0 <= lag_s <= max_lag_s or follow_s <= 0.0:
            raise ValueError(f"need 0 <= lag_s <= max_lag_s and follow_s > 0, got {lag_s}, {max_lag_s}, {follow_s}")
        self.lag_s = float(lag_s)
        self.max_lag_s = float(max_lag_s)
        self.follow_s = float(follow_s)
        self._clock = clock
        self._shown: float | None = None  # the sample time shown last (s)
        self._wall: float | None = None  # the wall time it was asked for (s)

    def reset(self, lag_s: float | None = None) -> None:
        """Forget the stream (a new one begins); ``lag_s`` a new steady-state lag (s)."""
        if lag_s is not None:
            self.lag_s = min(float(lag_s), self.max_lag_s)
        self._shown = self._wall = None

    def at(self, newest_t_s: float | None, streaming: bool = True) -> float | None:
        """The sample time (s) to draw up to now, given the newest sample's time ``newest_t_s`` (None: no sample
        yet, and None is returned). Not ``streaming`` (the stream ended or stopped): the newest sample."""
        if newest_t_s is None:
            self._shown = None
            return None
        newest = float(newest_t_s)
        now = float(self._clock())
        if not streaming:
            self._shown, self._wall = newest, now
            return newest
        if self._shown is None or newest < self._shown - self.max_lag_s:  # the first sample, or a new stream
            shown = newest - self.lag_s
        else:
            dt = max(0.0, now - self._wall)
            # The wall clock's step, plus a pull towards the steady-state lag (so a drift never accumulates).
            pull = (newest - self.lag_s - self._shown) * min(1.0, dt / self.follow_s)
            shown = max(self._shown, self._shown + dt + pull)  # never backwards
        shown = min(max(shown, newest - self.max_lag_s), newest)  # never ahead of what was measured
        self._shown, self._wall = shown, now
        return shown
