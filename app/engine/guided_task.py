"""A guided session in the worker thread: an adapter of :class:`assessment.session.GuidedSession`.

The session service (Qt-free, the same one ``session --headless`` runs) owns everything: the source (the
simulated glove is, during a session, a patient who follows the runner's cues), the glove's calibration (a
simulated glove without one is calibrated first), the protocol runner, the gesture recogniser, the recorder,
the data-quality figures, the repetitions, metrics and results. This task only opens the task's own
database connection (SQLite connections stay in the thread that made them), calls the service from the
worker's hooks, and turns the service's updates into typed events (:mod:`app.engine.events`) for the window. However the
stream ends, the session is closed: ``complete`` when the protocol ran to its end, ``incomplete`` (with its
data and the reason) otherwise.
"""

from __future__ import annotations

import logging
from pathlib import Path

from app.engine.chunks import FrameChunk
from app.engine.events import EngineEvent, RecordingStopped, RepetitionDone, SessionEnded, SessionStarted
from app.engine.status import EngineStatus
from app.engine.tasks import EngineTask
from assessment.protocols import (
    Calibrated,
    CalibrationFailed,
    CalibrationRestarted,
    Cue,
    Paused,
    ProtocolFinished,
    RepetitionSegmented,
    Resumed,
    load_protocol,
)
from assessment.session import GuidedSession, Update
from assessment.session.sides import GloveSideUnknown
from assessment.storage import Database
from glove.hardware.device import GloveInfo
from glove.pipeline import Pipeline, PipelineOutput

log = logging.getLogger(__name__)


class GuidedSessionTask(EngineTask):
    """Runs protocol ``protocol`` (``reps`` repetitions, its own number when None) for a patient.

    Parameters
    ----------
    db_path : the session database.
    patient_id : whose session it is.
    protocol : a protocol name (:func:`assessment.protocols.protocol_names`).
    reps : repetitions (of each set).
    sets : sets of ``reps`` repetitions, with the protocol's rest between two (1: one run).
    source_url : stored with the session.
    hand : the hand the exercise is for (``left``, ``right``); None: the glove's own.
    worn_hand : the hand the user said wears a glove that cannot say which hand it is for (None: not asked).
    affected_hand : the patient's affected side as the window shows it (None: as recorded).
    """

    name = "session"

    def __init__(self, db_path: str | Path, patient_id: int, protocol: str, reps: int | None, source_url: str,
                 hand: str | None = None, worn_hand: str | None = None, affected_hand: str | None = None,
                 sets: int = 1):
        self.db_path = Path(db_path)
        self.patient_id = patient_id
        self.protocol = load_protocol(protocol, reps)
        if sets > 1:
            self.protocol = self.protocol.with_sets(sets, self.protocol.reps)
        self.source_url = source_url
        self.hand = hand
        self.worn_hand = worn_hand
        self.affected_hand = affected_hand
        self.needs_hand = False  # the glove cannot say which hand it is for: the window asks, then starts again
        self.db: Database | None = None
        self.session: GuidedSession | None = None
        self._status: EngineStatus | None = None
        # Set from the GUI thread (the patient pressed Space), read in the worker's: a plain flag, taken
        # with the next chunk of frames.
        self.pause_wanted = False
        self._pause_asked = False

    @property
    def session_id(self) -> int | None:
        return None if self.session is None else self.session.session_id

    # --- hooks -----------------------------------------------------------------------------------------

    def open_source(self, url: str):
        # The database is opened once the glove has said hello (calibration_for): the worker ends the task
        # (and this closes it) only from then on.
        self.session = GuidedSession(None, self.patient_id, self.protocol, url, log=log.info, hand=self.hand,
                                     worn_hand=self.worn_hand, ask="say which hand is wearing it",
                                     affected_hand=self.affected_hand)
        return self.session.open_source()

    def calibration_for(self, glove: GloveInfo):
        self.db = self.session.db = Database.open(self.db_path)
        try:
            return self.session.calibration(glove)
        except GloveSideUnknown:
            # Set before the worker reports the failure (a ValueError, with the message) to the window.
            self.needs_hand = True
            raise

    def begin(self, glove: GloveInfo, pipeline: Pipeline, status: EngineStatus) -> list[EngineEvent]:
        self._status = status
        self.session.begin(pipeline)
        status.update_progress(reps_total=self.protocol.reps, reps_done=0, session_id=self.session_id)
        return [SessionStarted(session_id=self.session_id, protocol=self.protocol.name, title=self.protocol.title,
                               reps=self.protocol.reps, calibrated_glove=self.session.calibration_id is not None)]

    def set_paused(self, paused: bool) -> None:
        """Pause the protocol (its clock stands still; the recording goes on) or go on; from any thread."""
        self.pause_wanted = bool(paused)

    def frames(self, chunk: FrameChunk, out: PipelineOutput, t0_us: int) -> list[EngineEvent]:
        want = self.pause_wanted
        if want != self._pause_asked and self.session.runner is not None:
            self.session.pause() if want else self.session.resume()
            self._pause_asked = want
        # The service keeps its own clock origin: the first frame it is given, which is the worker's t0 too.
        return self._events(self.session.feed(chunk.device_timestamp_us, chunk.seq, chunk.raw_gyr, chunk.raw_acc,
                                              chunk.raw_mag, chunk.imu_status, out))

    def idle(self) -> list[EngineEvent]:
        return self._events(self.session.tick()) if self.session is not None else []

    def end(self, reason: str) -> list[EngineEvent]:
        try:
            events = self._events(self.session.finish(reason)) if self.session is not None else []
            events.append(SessionEnded(self.session.window_summary(reason)))
        finally:
            if self.db is not None:
                self.db.close()
                self.db = None
        return events

    # --- the service's updates -------------------------------------------------------------------------

    def _events(self, updates: list[Update]) -> list[EngineEvent]:
        out: list[EngineEvent] = []
        for u in updates:
            match u.event:
                case None:  # the service's own update: the recording stopped
                    out.append(RecordingStopped(u.message))
                case RepetitionSegmented():
                    self._status.update_progress(reps_done=len(self.session.summaries))
                    out.append(RepetitionDone(u.summary))
                case ProtocolFinished():
                    pass  # the summary at the end says it all
                case Cue() | Calibrated() | CalibrationRestarted() | CalibrationFailed() | Paused() | Resumed() as ev:
                    out.append(ev)  # the runner's own events cross as they are
        self.done = self.session.done
        return out
