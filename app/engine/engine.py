"""The engine as the GUI sees it: start a stream with a task, read the ring buffer, stop it within a limit.

One :class:`Engine` owns at most one worker thread at a time. :meth:`Engine.stop` sets the worker's stop flag,
quits the thread and waits for it with a time limit; the window calls it on close, so no thread outlives the
GUI. The worker's signals are forwarded unchanged, so views connect once to the engine, not to each worker.
"""

from __future__ import annotations

import sys
from dataclasses import replace

from PySide6.QtCore import QObject, QThread, Signal

from app.engine.display_clock import DisplayClock
from app.engine.status import EngineStatus
from app.engine.tasks import EngineTask
from app.engine.worker import EngineConfig, EngineWorker
from app.ring_buffer import RingBuffer

ANGLE_HISTORY_S = 60.0
# The interpreter's switch interval while a stream runs. The worker's pipeline holds the interpreter between
# its numpy calls; when the GUI thread's frame timer fires it waits until the worker lets go, at the latest
# after one switch interval (Python's default: 5 ms), and again at each hand-over within its frame. A frame
# of 4-6 ms then took 10-20 ms of wall time on a busy machine. At 1 ms the GUI waits at most 1 ms a time;
# the worker, which has 40 ms per chunk, barely notices (bench gui, docs/gui-performance.md).
STREAM_SWITCH_INTERVAL_S = 0.001


class Engine(QObject):
    """Starts and stops streams; holds the ring buffer of joint angles and the status snapshot."""

    started = Signal()
    link_changed = Signal(object)  # a glove.sources.LinkState
    glove_ready = Signal(object)
    aligned = Signal(object)
    task_event = Signal(object)
    failed = Signal(str)
    stopped = Signal(str)  # the worker thread has ended; the reason

    def __init__(self, parent: QObject | None = None, rate_hz: float = 100.0):
        super().__init__(parent)
        self.rate_hz = float(rate_hz)
        self.angles = RingBuffer(int(ANGLE_HISTORY_S * rate_hz), 20)
        # The sample time the window draws up to, paced at the wall clock's rate (one chunk behind the newest
        # sample), so that the window has a new picture on every frame whatever the chunk (display only).
        self.display = DisplayClock()
        self.status = EngineStatus()
        self._thread: QThread | None = None
        self._worker: EngineWorker | None = None
        self._switch_interval_s: float | None = None  # the interpreter's own, while a stream runs
        self._reason = ""
        self.task: EngineTask | None = None
        # Seconds of frames gathered per chunk for every stream started from now on (None: each config's
        # own, EngineConfig.gather_s). The GUI sees at most one new picture per chunk; ``bench gui
        # --gather-ms`` sets it to weigh repaints against GUI-thread time (docs/gui-performance.md).
        self.gather_s: float | None = None

    @property
    def running(self) -> bool:
        return self._thread is not None

    def start(self, config: EngineConfig, task: EngineTask | None = None) -> None:
        """Run ``config.url`` with ``task`` (live display only when None) in a new worker thread."""
        if self._thread is not None:
            raise RuntimeError("the engine is already running; stop it first")
        self.angles.clear()
        self.status.reset()
        self._reason = ""
        self.task = task or EngineTask()
        if self.gather_s is not None:
            config = replace(config, gather_s=self.gather_s)
        # A chunk and one sample behind: the next chunk is due before the clock reaches this one's end.
        self.display.reset(lag_s=config.gather_s + 1.0 / self.rate_hz)
        if self._switch_interval_s is None:
            self._switch_interval_s = sys.getswitchinterval()
            sys.setswitchinterval(min(self._switch_interval_s, STREAM_SWITCH_INTERVAL_S))
        thread = QThread()
        thread.setObjectName(f"engine-{self.task.name}")
        worker = EngineWorker(config, self.task, self.angles, self.status)
        worker.moveToThread(thread)
        thread.started.connect(worker.run)
        worker.finished.connect(lambda reason, t=thread: self._on_worker_finished(t, reason))
        worker.finished.connect(thread.quit)
        worker.link_changed.connect(self.link_changed)
        worker.glove_ready.connect(self.glove_ready)
        worker.aligned.connect(self.aligned)
        worker.task_event.connect(self.task_event)
        worker.failed.connect(self.failed)
        # Bound to this thread: a late ``finished`` of an earlier stream must not touch the current one.
        thread.finished.connect(lambda t=thread: self._on_thread_finished(t))
        self._thread, self._worker = thread, worker
        thread.start()
        self.started.emit()

    def shown_rows(self) -> int:
        """The count of rows of :attr:`angles` the window draws on this frame (``end`` of
        :meth:`RingBuffer.latest`): those the display clock has reached while streaming, all once stopped.
        Call it once per frame; it never changes what the buffer holds."""
        last = self.angles.last()
        t = self.display.at(None if last is None else last[0], streaming=self.running)
        return 0 if t is None else self.angles.rows_until(t)

    def _on_worker_finished(self, thread: QThread, reason: str) -> None:
        if thread is self._thread:
            self._reason = reason

    def _on_thread_finished(self, thread: QThread) -> None:
        if thread is not self._thread:
            return  # already released by stop()
        self._release()

    def _release(self) -> None:
        thread, worker = self._thread, self._worker
        if thread is not None:
            # ``finished`` is emitted from the thread just before it ends: let it end before letting it go.
            thread.wait()
        self._thread = self._worker = None
        if self._switch_interval_s is not None:
            sys.setswitchinterval(self._switch_interval_s)
            self._switch_interval_s = None
        if worker is not None:
            worker.deleteLater()
        if thread is not None:
            thread.deleteLater()
        self.status.update(link="closed")
        self.stopped.emit(self._reason or "stopped")

    def stop(self, timeout_s: float = 5.0) -> bool:
        """Stop the stream and wait for its thread at most ``timeout_s``; True when it has ended."""
        if self._thread is None:
            return True
        self._worker.request_stop()
        self._thread.quit()
        ended = self._thread.wait(int(timeout_s * 1000))
        if ended:
            if not self._reason:
                self._reason = "stopped"
            self._release()
        return ended
