"""The worker object that runs a source through the pipeline in its own thread.

It lives in a :class:`QThread` (Qt's worker-object pattern): :meth:`EngineWorker.run` is a loop that reads
what the source holds, feeds the pipeline, writes joint angles into the ring buffer and counters into the
status snapshot, and hands the chunk to the task. It checks a stop flag between chunks (at most every 50 ms),
and whatever ends it (stop, end of source, error) it ends the task, closes the source and says so once.
Signals carry state changes only; samples go through the ring buffer.
"""

from __future__ import annotations

import logging
import threading
import time
from dataclasses import dataclass

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal, Slot

from app.engine.chunks import FrameChunk, read_chunk
from app.engine.events import EngineEvent
from app.engine.solver import make_solver
from app.engine.status import EngineStatus
from app.engine.tasks import EngineTask
from app.ring_buffer import RingBuffer
from glove.hand_model.hand import Hand, default_hand
from glove.pipeline import Pipeline, PipelineError
from glove.sources import LinkState, SourceError

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class EngineConfig:
    """How to run a stream.

    Attributes
    ----------
    url : the source (``sim://...``, ``serial://auto``, ``replay://...``).
    hand : the patient's hand model.
    use_solver : compute joint angles when a joint solver is installed.
    max_chunk : most frames fed to the pipeline at once.
    poll_s : longest wait for a frame before the stop flag is checked again.
    gather_s : how long frames are gathered into one chunk (see :func:`app.engine.chunks.read_chunk`).
    hello_timeout_s : how long a glove may take to say hello.
    """

    url: str
    hand: Hand | None = None
    use_solver: bool = True
    max_chunk: int = 50
    poll_s: float = 0.05
    gather_s: float = 0.04
    hello_timeout_s: float = 8.0


class EngineWorker(QObject):
    """Runs one stream; create it, move it to a thread, connect ``thread.started`` to :meth:`run`."""

    link_changed = Signal(object)  # a glove.sources.LinkState
    glove_ready = Signal(object)  # GloveInfo
    aligned = Signal(object)  # glove.alignment.AlignmentQuality of the reference pose
    task_event = Signal(object)  # EngineEvent
    failed = Signal(str)  # a message for the user
    finished = Signal(str)  # why it ended: done, ended, stopped, error

    def __init__(self, config: EngineConfig, task: EngineTask, angles: RingBuffer, status: EngineStatus):
        super().__init__()
        self.config = config
        self.task = task
        self.angles = angles
        self.status = status
        self._stop = threading.Event()

    def request_stop(self) -> None:
        """Ask the loop to end (any thread); it does within ``poll_s`` plus one chunk."""
        self._stop.set()

    def _on_link(self, state: LinkState) -> None:
        # Called in the source's reader thread: only record and forward (a queued signal).
        self.status.update(link=state.value)
        self.link_changed.emit(LinkState(state))

    def _emit(self, events: list[EngineEvent]) -> None:
        for event in events:
            self.task_event.emit(event)

    @Slot()
    def run(self) -> None:
        reason, source, began = "error", None, False
        try:
            self.status.update(link=LinkState.CONNECTING.value)
            self.link_changed.emit(LinkState.CONNECTING)
            source = self.task.open_source(self.config.url)
            source.add_state_listener(self._on_link)
            self._on_link(source.state)
            glove = self._hello(source)
            if glove is None:
                reason = "stopped"
                return
            self.glove_ready.emit(glove)
            began = True  # from here on the task is ended whatever happens
            hand = self.config.hand or default_hand()
            solver = make_solver(glove, hand) if self.config.use_solver else None
            pipeline = Pipeline(glove, hand, self.task.calibration_for(glove), solver=solver)
            self.status.update(has_angles=solver is not None, aligned=False, orientation_status=None,
                               sensor_segments=tuple(glove.sensor_segments))
            self._emit(self.task.begin(glove, pipeline, self.status))
            reason = self._loop(source, pipeline)
        except (SourceError, PipelineError, ValueError, OSError) as exc:
            self.failed.emit(str(exc))
        except Exception as exc:  # noqa: BLE001 - report anything rather than die silently in a thread
            log.exception("engine worker failed")
            # English, as logged; marked (context "engine") so that the window shows it translated (app.i18n.message)
            self.failed.emit(QT_TRANSLATE_NOOP("engine", "unexpected error: {kind}: {error}").format(
                kind=type(exc).__name__, error=exc))
        finally:
            if began:
                try:
                    self._emit(self.task.end(reason))
                except Exception as exc:  # noqa: BLE001
                    log.exception("ending the task failed")
                    self.failed.emit(QT_TRANSLATE_NOOP("engine", "could not finish: {error}").format(error=exc))
                    reason = "error"
            if source is not None:
                source.close()
            self.finished.emit(reason)

    def _hello(self, source):
        """The glove's hello, waiting in short steps so that a stop request is heard."""
        deadline = time.monotonic() + self.config.hello_timeout_s
        while not self._stop.is_set():
            try:
                return source.read_hello(timeout_s=0.25)
            except SourceError:
                if time.monotonic() >= deadline:
                    raise
        return None

    def _loop(self, source, pipeline: Pipeline) -> str:
        t0_us = None
        n_frames = 0
        while not self._stop.is_set():
            frames = read_chunk(source, self.config.max_chunk, self.config.poll_s, self.config.gather_s)
            if not frames:
                self._counters(source, n_frames)
                if source.finished:
                    return "ended"
                self._emit(self.task.idle())
                continue
            chunk = FrameChunk.stack(frames)
            if t0_us is None:
                t0_us = int(chunk.device_timestamp_us[0])
            was_aligned = pipeline.aligned
            out = pipeline.feed(chunk.raw_gyr, chunk.raw_acc, chunk.raw_mag, chunk.imu_status,
                                chunk.device_timestamp_us)
            if pipeline.aligned and not was_aligned:
                self.status.update(aligned=True)
                self.aligned.emit(pipeline.alignment.quality)
            if out.angles_rad is not None and out.frame_index.size:
                # The SDs travel with the angles (one write, one lock): the live view draws bands from them.
                self.angles.extend((out.device_timestamp_us - t0_us) * 1e-6, out.angles_rad, out.angles_sd_rad)
            n_frames += chunk.n
            if out.frame_index.size:  # the newest frame's heading sources, for the live view's status line
                self.status.update(orientation_status=out.orientation_status[-1].copy())
            self.status.update(stream_t_s=(int(chunk.device_timestamp_us[-1]) - t0_us) * 1e-6)
            self._counters(source, n_frames)
            self._emit(self.task.frames(chunk, out, t0_us))
            if self.task.done:
                return "done"
        return "stopped"

    def _counters(self, source, n_frames: int) -> None:
        c = source.counters()
        self.status.update(frames=n_frames, lost_frames=c.lost_frames, reconnects=c.reconnects, dropped=c.dropped)
