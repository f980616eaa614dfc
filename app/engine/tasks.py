"""What the engine does with the stream besides filling the ring buffer: a task per mode, free of Qt.

The worker thread calls a task's hooks; the task returns events (:mod:`app.engine.events`: state changes such
as a cue, a repetition done, a calibration step begun, the end summary), which the worker emits as Qt signals.
Tasks never touch widgets, and this module, :mod:`.events`, :mod:`.chunks`, :mod:`.status` and the tasks
themselves import no Qt, so they can be tested without Qt and reused by headless tools.
"""

from __future__ import annotations

from app.engine.chunks import FrameChunk
from app.engine.events import EngineEvent
from app.engine.status import EngineStatus
from glove.hardware.device import GloveInfo
from glove.pipeline import Pipeline, PipelineOutput


class EngineTask:
    """The do-nothing task: live display only. Subclasses override the hooks they need.

    Hooks run in the worker thread, in this order: :meth:`open_source`, :meth:`calibration_for` (once the
    glove said hello),
    :meth:`begin`, then :meth:`frames` for every chunk (or :meth:`idle` when none came), then :meth:`end`
    exactly once, whatever happened.
    """

    name = "live"
    done = False  # set by a task that has finished its work (the worker then stops)

    def open_source(self, url: str):
        """The source the stream reads (:func:`glove.sources.open_source`; a session may want another)."""
        from glove.sources import open_source

        return open_source(url)

    def calibration_for(self, glove: GloveInfo):
        """The glove's stored calibration (a :class:`glove.calibration.GloveCalibration`) or None."""
        return None

    def begin(self, glove: GloveInfo, pipeline: Pipeline, status: EngineStatus) -> list[EngineEvent]:
        return []

    def frames(self, chunk: FrameChunk, out: PipelineOutput, t0_us: int) -> list[EngineEvent]:
        return []

    def idle(self) -> list[EngineEvent]:
        return []

    def end(self, reason: str) -> list[EngineEvent]:
        """``reason``: 'done' (the task finished), 'ended' (the source ran out), 'stopped' (asked to), 'error'."""
        return []
