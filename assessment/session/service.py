"""One guided session, free of Qt: the service both the window and ``session --headless`` run.

:class:`GuidedSession` owns everything a session does with the stream besides reading it: the source (a
``sim://`` glove during a session is a patient who follows the cues), the glove's calibration (a simulated
glove without one is calibrated first), the protocol runner, the gesture recogniser, the recorder (raw
frames, joint angles with their SDs, events; batched durable commits), the data-quality figures (lost
frames, reconnections, time under magnetic disturbance), the repetitions (with their outcome and why a failed
one failed) and metrics (with their SD and whether they are estimates), and the results.
The adapters only move frames: the headless command reads the source itself
(:func:`run_headless`), the GUI's worker thread reads it and calls the hooks of
:class:`app.engine.guided_task.GuidedSessionTask`, which calls this service and turns its updates into
engine events.

The order of calls: :meth:`open_source`, ``source.read_hello()``, :meth:`calibration`, then (with a
:class:`~glove.pipeline.Pipeline` built on that calibration) :meth:`begin`, :meth:`feed` for every chunk
(:meth:`tick` when none came), and :meth:`finish` exactly once, whatever happened.

A session ends where its protocol does: frames and samples after the runner's last event (the simulated
patient's tail, the rest of a chunk) are not stored, so the stored rows do not depend on how the stream was
chunked (a test runs one seeded session through both adapters and finds the same rows).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from assessment.metrics.norms import NORMS_EVENT, PatientNorms
from assessment.protocols import (
    CalibrationFailed,
    Cue,
    Event,
    ProtocolFinished,
    ProtocolRunner,
    RepetitionSegmented,
)
from assessment.protocols.definitions import Protocol
from assessment.recognition import SessionRecogniser
from assessment.session.calibration import glove_calibration
from assessment.session.norms import patient_norms
from assessment.session.results import num, repetition_row, repetition_summary, store_session_metrics
from assessment.session.sides import hand_role, session_side
from assessment.simulated_patient_source import CuedSimulatedGlove, follows_cues, open_protocol_source
from assessment.storage import Database, RecordingStopped, SessionRecorder
from assessment.summaries import describe_hand
from assessment.translations import QT_TRANSLATE_NOOP
from glove.calibration import GloveCalibration
from glove.hardware.device import GloveInfo
from glove.pipeline import Pipeline, PipelineError, PipelineOutput

# Why a session ended (the adapters' words) -> the message stored with an incomplete session: stored in English,
# marked (context "sessions") and translated where shown (summaries.describe_status_message).
END_MESSAGES = {"done": "", "stopped": QT_TRANSLATE_NOOP("sessions", "stopped before the end"),
                "ended": QT_TRANSLATE_NOOP("sessions", "the glove stream ended before the protocol did"),
                "error": QT_TRANSLATE_NOOP("sessions", "stopped by an error"),
                "interrupted": QT_TRANSLATE_NOOP("sessions", "interrupted")}


class SessionError(RuntimeError):
    """The session could not start (no glove, bad source, no joint angles); the message says why."""


@dataclass(frozen=True)
class Update:
    """Something the session did that an adapter shows: one of the runner's events, or the recording's stop.

    The type says which (no kind string to compare): ``event`` is the runner's own dataclass
    (:class:`~assessment.protocols.Cue`, :class:`~assessment.protocols.RepetitionSegmented`, ...), or None when the
    recording stopped (a write failed; ``message`` says why) and the session with it.

    Attributes
    ----------
    event : the runner's event, or None: the recording stopped.
    recognition : for a segmented repetition, what the recogniser made of it.
    row, summary : for a segmented repetition, the repetition as the terminal (``--json``) and the window show it.
    message : why the recording stopped ("" for an event).
    """

    event: Event | None = None
    recognition: object | None = None
    row: dict = field(default_factory=dict)
    summary: dict = field(default_factory=dict)
    message: str = ""

    @property
    def recording_stopped(self) -> bool:
        """The recording stopped (and the session with it): the update carries no event, only ``message``."""
        return self.event is None


class GuidedSession:
    """One guided session of ``protocol`` for patient ``patient_id`` into ``db``, read from ``source_url``.

    Parameters
    ----------
    db : the open session database (used from one thread only); it may be set after :meth:`open_source`, before
        :meth:`calibration` (the GUI opens it in its worker thread once the glove has answered).
    patient_id : whose session it is.
    protocol : what is asked.
    source_url : the glove; stored with the session.
    log : where progress lines go (the terminal; the GUI's log).
    hand : the hand the exercise is for, ``left`` or ``right``; None: the glove's own.
    worn_hand : the hand the user says wears the glove (``left``, ``right``; None: not said), which stands
        in for a glove that cannot say (:func:`~assessment.session.sides.session_side`).
    ask : how the message for a glove that cannot say tells the user to say it.
    affected_hand : the patient's affected side as the user sees it (the window's choice, which it stores
        too); None: as recorded on the patient.
    """

    def __init__(self, db: Database | None, patient_id: int, protocol: Protocol, source_url: str,
                 log: Callable[[str], None] = lambda _text: None, hand: str | None = None,
                 worn_hand: str | None = None, ask: str = "say which hand wears it",
                 affected_hand: str | None = None):
        self.db = db
        self.patient_id = patient_id
        self.protocol = protocol
        self.source_url = source_url
        self.log = log
        self.exercise_hand = hand
        self.worn_hand = worn_hand
        self.ask = ask
        self.affected_hand = affected_hand
        self.side: str | None = None  # the hand measured, once the glove has said hello
        self.hand_role = "unknown"
        self.norms = PatientNorms()
        self.source = None
        self.cued = False
        self.glove: GloveInfo | None = None
        self.glove_id: int | None = None
        self.calibration_id: int | None = None
        self.session_id: int | None = None
        self.runner: ProtocolRunner | None = None
        self.recogniser: SessionRecogniser | None = None
        self.recorder: SessionRecorder | None = None
        self.rows: list[dict] = []  # the repetitions as the --json object has them
        self.summaries: list[dict] = []  # as the window shows them
        self.finished_event: ProtocolFinished | None = None
        self.status = "incomplete"
        self.message = ""
        self.done = False  # the protocol ended (or cannot go on): the adapter stops reading
        self._t0_us: int | None = None
        self._end_s: float | None = None  # the runner's last event: nothing after it is stored
        self._control: str | None = None  # a pause or resumption asked for, applied with the next samples

    # --- starting ------------------------------------------------------------------------------------

    def open_source(self):
        """The session's source: a cue-following simulated patient for ``sim://``, else the URL's glove."""
        self.source = open_protocol_source(self.source_url, self.protocol)
        self.cued = follows_cues(self.source)
        return self.source

    @property
    def simulated(self) -> bool:
        return isinstance(self.source, CuedSimulatedGlove)

    def calibration(self, glove: GloveInfo) -> GloveCalibration | None:
        """The calibration ``glove`` runs with (see :func:`~assessment.session.calibration.glove_calibration`).

        First the hand: the glove must be for the exercise's hand (:attr:`side` is then the hand measured,
        :attr:`hand_role` its role for this patient); raises
        :class:`~assessment.session.sides.WrongGlove` or :class:`~assessment.session.sides.GloveSideUnknown`
        (with the message for the user) before anything is stored.
        """
        self.side = session_side(glove.hand, self.exercise_hand, self.worn_hand, self.ask)
        self.hand_role = hand_role(self._affected(), self.side)
        self.glove = glove
        self.glove_id, self.calibration_id, calibration = glove_calibration(self.db, self.source, glove, self.log)
        return calibration

    def begin(self, pipeline: Pipeline) -> None:
        """Start the session's row, the recorder, the runner (attached to a cue-following source) and the
        recogniser; the pipeline must compute joint angles."""
        if pipeline.solver is None:
            raise PipelineError("joint angles are not available (no joint solver installed): "
                                "a guided session needs them")
        glove = self.glove if self.glove is not None else pipeline.glove
        self.glove = glove
        if self.side is None:  # calibration() was not asked: the hand is still checked
            self.side = session_side(glove.hand, self.exercise_hand, self.worn_hand, self.ask)
            self.hand_role = hand_role(self._affected(), self.side)
        # The affected hand is measured against the unaffected hand's last good session, where there is one.
        self.norms = patient_norms(self.db, self.patient_id, self.side, self.hand_role)
        self.runner = ProtocolRunner(self.protocol, tam_norms=self.norms.tam)
        self.recogniser = SessionRecogniser(self.protocol, glove.layout)
        if self.cued:
            self.source.attach(self.runner)
        self.session_id = self.db.start_session(self.patient_id, glove, self.protocol.name, source=self.source_url,
                                                glove_id=self.glove_id, calibration_id=self.calibration_id,
                                                hand=self.side, hand_role=self.hand_role)
        self.recorder = SessionRecorder(self.db, self.session_id)
        self.recorder.add_event(0.0, NORMS_EVENT, self.norms.to_event())  # which norm, said with the session
        sets = f" in {self.protocol.sets} sets" if self.protocol.sets > 1 else ""
        self.log(f"session {self.session_id}: {self.protocol.title}, {self.protocol.reps} repetitions{sets}, patient "
                 f"{self._patient_name()}, {describe_hand(self.side, self.hand_role)}, glove "
                 f"{glove.serial_number} ({glove.layout}, {glove.n_imus} IMUs), from {self.source_url}")
        self.log(f"norm: {self.norms.source}")

    # --- pausing -------------------------------------------------------------------------------------

    def pause(self) -> None:
        """Pause the protocol from the next samples on (:meth:`ProtocolRunner.pause`): its clock stands still,
        the recording goes on, and the pause is stored as two events (``paused``, ``resumed``)."""
        self._control = "pause"

    def resume(self) -> None:
        """Go on after a pause, from the next samples on."""
        self._control = "resume"

    @property
    def paused(self) -> bool:
        """Whether the protocol is paused (or a pause was asked for and not yet applied)."""
        if self._control is not None:
            return self._control == "pause"
        return self.runner is not None and self.runner.paused

    # --- running -------------------------------------------------------------------------------------

    def feed(self, device_timestamp_us, seq, raw_gyr, raw_acc, raw_mag, imu_status,
             out: PipelineOutput) -> list[Update]:
        """A chunk of raw frames and what the pipeline made of it; returns what to show.

        A failure to write (full disk) ends the session: it returns an update whose ``recording_stopped`` is
        true.
        """
        if self.done or self.recorder is None or self.recorder.stopped is not None:
            return []
        ts = np.asarray(device_timestamp_us, dtype=np.int64)
        if self._t0_us is None and ts.size:
            self._t0_us = int(ts[0])
        try:
            updates: list[Update] = []
            events: list[Event] = []
            if out.angles_rad is not None and out.frame_index.size:
                t = (out.device_timestamp_us - self._t0_us) * 1e-6
                if self._control is not None:
                    # At this chunk's first sample: the time is stored with the event, so a replay pausing at
                    # the stored times gives the same events whatever its chunks.
                    (self.runner.pause if self._control == "pause" else self.runner.resume)(float(t[0]))
                    self._control = None
                self.recogniser.feed(t, out.angles_rad)
                events = self.runner.feed(t, out.angles_rad, sd_rad=out.angles_sd_rad)
                if self.cued and events:
                    self.source.notify(events)  # the simulated patient hears the cue
                if any(isinstance(e, (ProtocolFinished, CalibrationFailed)) for e in events):
                    self._end_s = max(e.t_s for e in events)
            # What happened up to the protocol's end is stored, nothing after it.
            keep_frames = self._until_end((ts - self._t0_us) * 1e-6)
            self.recorder.add_frames(ts[keep_frames], np.asarray(seq)[keep_frames], np.asarray(raw_gyr)[keep_frames],
                                     np.asarray(raw_acc)[keep_frames], np.asarray(raw_mag)[keep_frames],
                                     np.asarray(imu_status)[keep_frames])
            self._note_reconnections()
            if out.angles_rad is not None and out.frame_index.size:
                keep = self._until_end(t)
                sd = None if out.angles_sd_rad is None else out.angles_sd_rad[keep]
                self.recorder.add_angles(t[keep], out.angles_rad[keep], sd)
                # Time under magnetic disturbance, a data-quality figure: frames the filter ran without the field.
                self.recorder.add_magnetic_disturbance(float(np.sum(out.magnetic_disturbance[keep]))
                                                       / self.glove.rate_hz)
            updates += self._handle(events)
            return updates
        except RecordingStopped as exc:
            return [self._stopped(exc)]

    def tick(self) -> list[Update]:
        """No data came for a while: commit what the recorder holds if it is old enough."""
        if self.recorder is None or self.recorder.stopped is not None:
            return []
        try:
            self.recorder.tick()
        except RecordingStopped as exc:
            return [self._stopped(exc)]
        return []

    def _until_end(self, t_s: np.ndarray) -> np.ndarray:
        return np.ones(t_s.shape, bool) if self._end_s is None else t_s <= self._end_s + 1e-9

    def _note_reconnections(self) -> None:
        counters = getattr(self.source, "counters", None)
        if counters is None:
            return
        for _ in range(int(counters().reconnects) - self.recorder.reconnections):
            self.recorder.note_reconnection()

    def _stopped(self, exc: RecordingStopped) -> Update:
        self.status, self.message, self.done = "failed", str(exc), True
        return Update(message=str(exc))

    def _handle(self, events: list[Event]) -> list[Update]:
        """Store the runner's events, repetitions and metrics; what to show of them."""
        recognised = {r.result.index: r for r in self.recogniser.events(events)}
        updates = []
        for e in events:
            self.recorder.add_event(e.t_s, e.kind, e.to_dict())
            if isinstance(e, RepetitionSegmented):
                self.recorder.flush()  # the repetition refers to samples: commit them first
                r = e.result
                rid = self.db.add_repetition(self.session_id, r)
                rec = recognised[r.index].recognition
                self.db.add_metric(self.session_id, "recognition_confidence", rec.confidence, "1", subject=rec.label,
                                   repetition_id=rid)
                self.recorder.add_event(e.t_s, "recognition",
                                        {"repetition": r.index, "cued": r.gesture, **rec.to_dict()})
                row, summary = repetition_row(r, rec), repetition_summary(r)
                self.rows.append(row)
                self.summaries.append(summary)
                self.log(f"{e.t_s:7.1f} s  repetition {r.index + 1}/{self.protocol.reps}: cued {r.gesture}, recognised "
                         f"{rec.label} ({100 * rec.confidence:.0f} %), {'success' if r.success else 'not successful'}")
                updates.append(Update(e, recognition=rec, row=row, summary=summary))
                continue
            if isinstance(e, Cue):
                label = f"[{e.repetition + 1}/{self.protocol.reps}] " if e.repetition >= 0 else ""
                self.log(f"{e.t_s:7.1f} s  {label}{e.step.upper():<8} {e.text}")
            elif isinstance(e, ProtocolFinished):
                self.finished_event = e
                self.recorder.flush()
                agreement = float(np.mean([r["agrees"] for r in self.rows])) if self.rows else None
                store_session_metrics(self.db, self.session_id, e, agreement)
                self.done = True
            else:  # calibrated, calibration restarted or failed
                self.log(f"{e.t_s:7.1f} s  {e.kind.replace('_', ' ')}")
                if isinstance(e, CalibrationFailed):
                    self.done = True
            updates.append(Update(e))
        return updates

    # --- ending --------------------------------------------------------------------------------------

    def finish(self, reason: str = "done", message: str | None = None) -> list[Update]:
        """End the session (``reason``: done, ended, stopped, error, interrupted; ``message`` overrides the
        stored reason, e.g. a pipeline error's text); returns the runner's last events. The session is
        ``complete`` when the protocol ran to its end, ``failed`` after a recording failure or an error
        with ``message``, else ``incomplete`` with the reason."""
        updates: list[Update] = []
        if self.recorder is None or self.recorder.stopped is not None:
            return updates
        try:
            if not self.runner.finished:
                events = self.runner.finish()
                if events:
                    self._end_s = max([e.t_s for e in events] + [self._end_s or -np.inf])
                updates += self._handle(events)
            complete = self.finished_event is not None and self.finished_event.complete
            if complete:
                self.status, self.message = "complete", ""
            elif message is not None:
                self.status, self.message = "failed", message
            else:
                self.status = "incomplete"
                self.message = END_MESSAGES.get(reason, reason)
                if self.runner.step == "failed":
                    self.message = QT_TRANSLATE_NOOP("sessions", "the hand never held still for the calibration")
                elif reason == "done" and self.finished_event is not None:
                    self.message = QT_TRANSLATE_NOOP("sessions", "the protocol stopped early")
            self.recorder.finish(self.status, self.message)
        except RecordingStopped as exc:
            updates.append(self._stopped(exc))
        return updates

    # --- results -------------------------------------------------------------------------------------

    def results(self) -> dict:
        """The session's results: the ``session --headless --json`` object (docs/headless.md)."""
        info = self.db.session(self.session_id)
        glove = self.glove
        out = {
            "session_id": self.session_id, "patient": self._patient_name(), "protocol": self.protocol.name,
            "title": self.protocol.title, "reps_planned": self.protocol.reps, "sets": self.protocol.sets,
            "status": self.status,
            "message": self.message, "source": self.source_url, "hand": self.side, "hand_role": self.hand_role,
            "norm": self.norms.source,
            "glove": {"serial_number": glove.serial_number, "layout": glove.layout, "n_imus": glove.n_imus},
            "calibration_id": self.calibration_id, "started_utc": info.started_utc, "ended_utc": info.ended_utc,
            "quality": {"lost_frames": info.lost_frames, "reconnections": info.reconnections,
                        "magnetic_disturbance_s": info.magnetic_disturbance_s,
                        "frames": self.db.frame_count(self.session_id)},
            "repetitions": list(self.rows),
        }
        summary: dict = {"repetitions": len(self.rows), "recognised_as_cued": sum(r["agrees"] for r in self.rows)}
        fin = self.finished_event
        if fin is not None:
            if fin.success is not None:
                summary["success"] = {"successes": fin.success.successes, "n": fin.success.n,
                                      "rate": num(fin.success.rate, 4)}
            summary["tam"] = {f: {"tam_deg": num(np.degrees(t.tam_rad), 1),
                                  "percent_of_normal": num(t.percent_of_normal, 1),
                                  "grade": t.grade, "sd_deg": num(np.degrees(t.sd_rad), 1),
                                  "estimated": bool(t.estimated),
                                  "graded": bool(t.graded), "norm_deg": num(np.degrees(t.norm_rad), 1),
                                  "norm_source": t.norm_source} for f, t in fin.tam.items()}
        out["summary"] = summary
        if self.simulated:
            out["simulated_patient"] = [
                {"repetition": p.repetition, "cued": p.cued, "performed": p.performed, "kind": p.kind}
                for p in self.source.patient.performed]
        return out

    def window_summary(self, reason: str) -> dict:
        """The session's end as the window shows it."""
        fin = self.finished_event
        return {
            "session_id": self.session_id, "reason": reason, "protocol": self.protocol.name,
            "title": self.protocol.title, "reps_planned": self.protocol.reps, "sets": self.protocol.sets,
            "hand": self.side, "hand_role": self.hand_role, "norm": self.norms.source,
            "complete": bool(fin is not None and fin.complete), "repetitions": list(self.summaries),
            "successes": 0 if fin is None or fin.success is None else fin.success.successes,
            "tam_percent": {} if fin is None else {f: float(t.percent_of_normal) for f, t in fin.tam.items()},
            # The glove cannot see the finger tips (DIPs): a TAM is then an estimate, and says by how much.
            "tam_percent_sd": {} if fin is None else {
                f: float(100.0 * t.sd_rad / t.norm_rad) for f, t in fin.tam.items() if np.isfinite(t.sd_rad)},
            "tam_estimated": bool(fin is not None and any(t.estimated for t in fin.tam.values())),
            "failure": self.message if self.status == "failed" else "",
        }

    def _affected(self) -> str:
        return self.affected_hand if self.affected_hand is not None else self.db.affected_hand(self.patient_id)

    def _patient_name(self) -> str:
        row = self.db.conn.execute("SELECT name FROM patients WHERE id = ?", (self.patient_id,)).fetchone()
        return "" if row is None else str(row[0])
