"""A snapshot of the engine's state that the worker writes and the GUI reads on its timer (no signals).

Counters change with every frame, so they are pulled, not pushed: the GUI's frame timer copies the snapshot,
the worker replaces fields under one lock.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, field, replace


@dataclass(frozen=True)
class StatusSnapshot:
    """What the engine shows at a glance.

    Attributes
    ----------
    link : the source's :class:`glove.sources.LinkState` value ('connecting', 'connected', 'lost', ...).
    frames : frames read from the source.
    lost_frames : frames the link lost (sequence gaps).
    reconnects : times the link came back.
    dropped : frames dropped because the reader fell behind.
    stream_t_s : device time of the newest frame since the first, s.
    aligned : the reference pose was found and the sensors aligned.
    has_angles : the pipeline computes joint angles (a joint solver is installed).
    progress : task-specific figures (calibration step progress, repetition count ...).
    orientation_status : (S,) uint16 :class:`glove.orientation.Status` bits of each IMU in the newest frame the
        pipeline finished (which heading source each used, ``glove.pipeline.heading_status``), or None.
    sensor_segments : the segment of each IMU (wire order), once the glove has said hello.
    """

    link: str = "closed"
    frames: int = 0
    lost_frames: int = 0
    reconnects: int = 0
    dropped: int = 0
    stream_t_s: float = 0.0
    aligned: bool = False
    has_angles: bool = False
    progress: dict = field(default_factory=dict)
    orientation_status: object = None
    sensor_segments: tuple[str, ...] = ()


class EngineStatus:
    """Thread-safe holder of the latest :class:`StatusSnapshot`."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._snap = StatusSnapshot()

    def snapshot(self) -> StatusSnapshot:
        with self._lock:
            return self._snap

    def update(self, **changes) -> None:
        with self._lock:
            self._snap = replace(self._snap, **changes)

    def update_progress(self, **items) -> None:
        with self._lock:
            self._snap = replace(self._snap, progress={**self._snap.progress, **items})

    def reset(self) -> None:
        with self._lock:
            self._snap = StatusSnapshot()
