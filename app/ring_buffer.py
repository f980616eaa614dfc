"""A fixed-size, thread-safe ring buffer of timestamped rows (numpy), written by the engine, read by the GUI.

The worker thread appends chunks as the pipeline finishes them; the GUI copies the latest window out on its
own timer. Neither waits on the other for longer than a copy: one lock guards the arrays, and readers get
copies, never views into memory the writer is about to overwrite.

A reader may ask for the rows up to a time (:meth:`RingBuffer.rows_until`, then ``end=`` of
:meth:`RingBuffer.latest`): the window's display clock (:mod:`app.engine.display_clock`) paces the samples
out at the wall clock's rate while the writer delivers them a chunk at a time. Reading never changes what
is held.

Each row may carry its standard deviations beside its values (joint angles and ``angles_sd_rad``), written
and read under the same lock, so a reader never pairs one chunk's values with another chunk's SDs; a row
written without them reads back NaN ("not known").
"""

from __future__ import annotations

import bisect
import threading

import numpy as np


class RingBuffer:
    """The last ``capacity`` rows of a stream of ``(t_s, values (width,))``.

    Parameters
    ----------
    capacity : rows kept; older rows are overwritten.
    width : values per row (20 for joint angles).
    """

    def __init__(self, capacity: int, width: int, dtype=np.float64):
        if capacity < 1 or width < 1:
            raise ValueError(f"capacity and width must be positive, got {capacity}, {width}")
        self.capacity = int(capacity)
        self.width = int(width)
        self._t = np.zeros(self.capacity)
        self._v = np.zeros((self.capacity, self.width), dtype=dtype)
        self._sd = np.full((self.capacity, self.width), np.nan, dtype=dtype)
        self._written = 0  # rows ever written
        self._lock = threading.Lock()

    @property
    def written(self) -> int:
        """Rows ever appended (readers compare it to know whether anything new came)."""
        return self._written

    def __len__(self) -> int:
        return min(self._written, self.capacity)

    def clear(self) -> None:
        with self._lock:
            self._written = 0

    def extend(self, t_s, values, sd=None) -> None:
        """Append ``t_s`` (k,), ``values`` (k, width) and their SDs ``sd`` (k, width; None: not known, NaN);
        a chunk longer than the buffer keeps its tail."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        v = np.asarray(values).reshape(t.size, self.width)
        d = np.full(v.shape, np.nan) if sd is None else np.asarray(sd).reshape(t.size, self.width)
        if t.size == 0:
            return
        if t.size > self.capacity:
            skipped = t.size - self.capacity
            t, v, d = t[skipped:], v[skipped:], d[skipped:]
        else:
            skipped = 0
        with self._lock:
            start = (self._written + skipped) % self.capacity
            first = min(t.size, self.capacity - start)
            self._t[start : start + first] = t[:first]
            self._v[start : start + first] = v[:first]
            self._sd[start : start + first] = d[:first]
            rest = t.size - first
            if rest:
                self._t[:rest] = t[first:]
                self._v[:rest] = v[first:]
                self._sd[:rest] = d[first:]
            self._written += skipped + t.size

    def rows_until(self, t_s: float) -> int:
        """The count of rows ever written up to the newest one at or before time ``t_s`` (s): the ``end`` to
        pass to :meth:`latest` for the rows a display clock has reached. Rows are in time order."""
        with self._lock:
            held = min(self._written, self.capacity)
            first = self._written - held
            # Rows already overwritten count as before ``t_s``; among the held ones, a bisection on time.
            k = bisect.bisect_right(range(held), float(t_s), key=lambda i: self._t[(first + i) % self.capacity])
            return first + k

    def _index(self, n: int | None, end: int | None) -> np.ndarray:
        """Buffer indices of the ``n`` rows (all held when None) before row ``end`` (the newest when None),
        oldest first; under the lock."""
        end = self._written if end is None else max(self._written - self.capacity, min(int(end), self._written))
        held = end - max(0, self._written - self.capacity)
        m = held if n is None else max(0, min(int(n), held))
        return np.arange(end - m, end) % self.capacity

    def latest(self, n: int | None = None, end: int | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Copies of the last ``n`` rows (all held when None) before row ``end`` (a count of rows ever written,
        :meth:`rows_until`; the newest when None), oldest first: ``(t (m,), values (m, width))``."""
        with self._lock:
            idx = self._index(n, end)
            return self._t[idx], self._v[idx]  # fancy indexing copies

    def latest_with_sd(self, n: int | None = None, end: int | None = None
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """As :meth:`latest`, with the rows' SDs: ``(t (m,), values (m, width), sd (m, width))``."""
        with self._lock:
            idx = self._index(n, end)
            return self._t[idx], self._v[idx], self._sd[idx]

    def last(self) -> tuple[float, np.ndarray] | None:
        """The newest row, or None when empty."""
        with self._lock:
            if self._written == 0:
                return None
            i = (self._written - 1) % self.capacity
            return float(self._t[i]), self._v[i].copy()
