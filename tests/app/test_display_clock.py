"""The display clock paces chunked samples out at the wall clock's rate: a new picture on (nearly) every frame
of a 60 Hz timer although samples come 40 ms at a time, never a sample that was not measured, the newest one
drawn once the stream stops or pauses, and the ring buffer's rows untouched by reading them."""

from __future__ import annotations

import numpy as np
import pytest

from app.engine.display_clock import DisplayClock
from app.ring_buffer import RingBuffer

RATE_HZ, CHUNK, TICK_S = 100.0, 4, 1.0 / 62.5  # the engine's 40 ms chunks, the window's 16 ms timer


class FakeClock:
    def __init__(self):
        self.t = 100.0

    def __call__(self) -> float:
        return self.t


def stream(seconds: float, jitter_s: float = 0.0, seed: int = 1, drift: float = 0.0):
    """Run the clock against chunks written every 40 ms (arrival jittered) and a 16 ms timer; per tick the
    rows shown, the rows written, and the rows' times. ``drift``: the glove's clock runs this much fast."""
    rng = np.random.default_rng(seed)
    wall = FakeClock()
    clock = DisplayClock(lag_s=CHUNK / RATE_HZ + 1.0 / RATE_HZ, clock=wall)
    buf = RingBuffer(6000, 2)
    start = wall.t
    n_chunks = int(seconds * RATE_HZ / CHUNK)
    arrivals = start + (np.arange(n_chunks) + 1) * CHUNK / RATE_HZ + rng.uniform(0, jitter_s, n_chunks)
    arrivals = np.maximum.accumulate(arrivals)
    ticks, k = [], 0
    for tick in start + np.arange(int(seconds / TICK_S)) * TICK_S:
        wall.t = tick
        while k < n_chunks and arrivals[k] <= tick:
            t = (k * CHUNK + np.arange(CHUNK)) / RATE_HZ * (1.0 + drift)
            buf.extend(t, np.c_[t, -t])
            k += 1
        last = buf.last()
        shown_t = clock.at(None if last is None else last[0])
        end = 0 if shown_t is None else buf.rows_until(shown_t)
        ticks.append((end, buf.written, shown_t, None if last is None else last[0]))
    return clock, buf, wall, ticks


@pytest.mark.parametrize("jitter_s, drift", [(0.0, 0.0), (0.012, 0.0), (0.012, 0.003), (0.012, -0.003)])
def test_a_new_picture_on_nearly_every_frame_and_never_a_sample_not_yet_measured(jitter_s, drift):
    _, buf, _, ticks = stream(20.0, jitter_s, drift=drift)
    steady = ticks[len(ticks) // 4:]  # after the first seconds (the lag settled)
    ends = np.array([e for e, *_ in steady])
    written = np.array([w for _, w, *_ in steady])
    assert np.all(ends <= written)  # only what was measured
    assert np.all(np.diff(ends) >= 0)  # never backwards
    # Chunks alone change the picture 25 times a second; paced, nearly every one of 62.5 frames shows a new
    # sample (at 100 Hz a frame holds 1.6 samples; a frame whose sample's time has not come repeats).
    new_per_s = np.count_nonzero(np.diff(ends)) / (len(steady) * TICK_S)
    assert new_per_s > 55.0, new_per_s
    # Behind the newest sample by about a chunk, never by more than the clock allows.
    behind_s = np.array([newest - shown for *_, shown, newest in steady])
    assert np.all(behind_s >= 0.0) and behind_s.max() <= 0.25 and np.median(behind_s) < 0.08, behind_s.max()
    # Reading changed nothing: the rows are those written.
    t, v = buf.latest()
    np.testing.assert_array_equal(v[:, 0], t)
    np.testing.assert_array_equal(v[:, 1], -t)


def test_the_newest_sample_is_drawn_once_the_samples_stop_or_the_stream_ends():
    clock, buf, wall, ticks = stream(3.0)
    assert ticks[-1][0] < buf.written  # streaming: a chunk behind
    newest = buf.last()[0]
    for _ in range(int(0.1 / TICK_S) + 1):  # no sample comes for 100 ms (a paused source)
        wall.t += TICK_S
        shown = clock.at(newest)
    assert shown == newest and buf.rows_until(shown) == buf.written
    # A stopped stream shows its newest sample at once.
    buf.extend([newest + 0.01, newest + 0.02], [[1.0, 1.0], [2.0, 2.0]])
    assert clock.at(buf.last()[0], streaming=False) == newest + 0.02


def test_a_blocked_window_jumps_to_the_present_and_a_new_stream_starts_over():
    clock, buf, wall, _ = stream(2.0)
    newest = buf.last()[0]
    shown = clock.at(newest)
    # The window was blocked for a second while the glove went on: it shows the present, not the past.
    wall.t += 1.0
    shown_after = clock.at(newest + 1.0)
    assert newest + 1.0 - 0.25 <= shown_after <= newest + 1.0 and shown_after > shown
    # A new stream (times from 0 again) is followed at once.
    assert clock.at(0.04) == pytest.approx(0.04 - clock.lag_s)
    assert clock.at(None) is None
    with pytest.raises(ValueError):
        DisplayClock(lag_s=0.5, max_lag_s=0.25)


def test_rows_until_and_end_select_the_rows_a_clock_reached_across_the_wrap():
    rb = RingBuffer(5, 1)
    rb.extend(np.arange(8) * 0.01, np.arange(8)[:, None])  # rows 3..7 held
    assert rb.rows_until(0.055) == 6 and rb.rows_until(1.0) == 8 and rb.rows_until(-1.0) == 3
    t, v = rb.latest(2, end=6)
    np.testing.assert_allclose(t, [0.04, 0.05])
    assert v[:, 0].tolist() == [4, 5]
    t, v, sd = rb.latest_with_sd(None, end=5)
    assert v[:, 0].tolist() == [3, 4] and np.isnan(sd).all()
    assert rb.latest(3, end=1)[0].size == 0  # rows no longer held: none
