"""The guided session, for the patient: one big cue, a countdown, the repetition count, the live hand.

The cues come from the protocol runner in the engine (signals); the countdown, the hand and the curve are
pulled from the ring buffer on the frame timer, on the stream's own clock.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import Qt, Signal
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QFrame,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app import settings as keys
from app.context import AppContext
from app.engine import EngineConfig, StatusSnapshot
from app.engine.events import RecordingStopped, RepetitionDone, SessionEnded, SessionStarted
from app.engine.guided_task import GuidedSessionTask
from app.views.cues import SOUNDED_STEPS, headline, summary_lines
from app.widgets.curve_labels import place_labels
from app.widgets.hand3d import Hand3DView
from app.widgets.which_hand import WhichHand
from assessment.protocols import CalibrationFailed, CalibrationRestarted, Cue, load_protocol, protocol_names
from assessment.session import session_hand
from assessment.session.sides import WrongGlove, session_side
from glove.joints import FINGERS, JOINT_INDEX, THUMB_JOINTS

CURVE_WINDOW_S = 12.0
FINGER_FLEX = [JOINT_INDEX[f"{f}_{j}_flex"] for f in FINGERS for j in ("mcp", "pip", "dip")]
THUMB_FLEX = [JOINT_INDEX[j] for j in THUMB_JOINTS if j.endswith("_flex")]


def closing_deg(angles_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(fingers, thumb) mean flexion per joint, degrees, of (N, 20) angles: the simple curves a patient sees."""
    a = np.degrees(angles_rad)
    return a[:, FINGER_FLEX].mean(axis=1), a[:, THUMB_FLEX].mean(axis=1)


class SessionView(QWidget):
    """Guided session. ``session_finished(summary)`` when one ends (the progress view reloads)."""

    session_finished = Signal(dict)
    title = "Exercise"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.ctx = ctx
        self.setObjectName("patient")
        self.protocol_combo = QComboBox()
        self.protocol_combo.setAccessibleName("exercise")
        for name in protocol_names():
            self.protocol_combo.addItem(load_protocol(name).title, name)
        i = self.protocol_combo.findData(keys.read(ctx.settings, keys.SESSION_PROTOCOL))
        self.protocol_combo.setCurrentIndex(max(i, 0))
        self.reps_spin = QSpinBox()
        self.reps_spin.setRange(1, 30)
        self.reps_spin.setValue(keys.read(ctx.settings, keys.SESSION_REPS))
        self.reps_spin.setAccessibleName("repetitions")
        self.start_button = QPushButton("Start  ▶")
        self.start_button.setObjectName("primary")
        self.start_button.clicked.connect(lambda _checked=False: self.start_session())
        self.stop_button = QPushButton("Stop  ■")
        self.stop_button.setObjectName("primary")
        self.stop_button.clicked.connect(self.stop_session)
        self.stop_button.setEnabled(False)
        QShortcut(QKeySequence(Qt.Key.Key_Escape), self, self.stop_session)
        top = QHBoxLayout()
        for w in (QLabel("Exercise:"), self.protocol_combo, QLabel("Repetitions:"), self.reps_spin):
            top.addWidget(w)
        top.addStretch(1)
        top.addWidget(self.start_button)
        top.addWidget(self.stop_button)

        # --- the cue ---
        self.shape_label = QLabel("")
        self.shape_label.setObjectName("cue")
        self.cue_label = QLabel("Press Start when you are ready")
        self.cue_label.setObjectName("cue")
        self.cue_label.setWordWrap(True)
        self.cue_label.setAccessibleName("cue")
        self.countdown_label = QLabel("")
        self.countdown_label.setObjectName("countdown")
        self.countdown_label.setAccessibleName("countdown")
        self.instruction_label = QLabel("Sit comfortably with your forearm on the table and the glove on.")
        self.instruction_label.setWordWrap(True)
        self.reps_label = QLabel("")
        self.reps_label.setAccessibleName("repetition counter")
        self.summary_label = QLabel("")
        self.summary_label.setWordWrap(True)
        self.summary_label.setAccessibleName("summary")
        self.summary_label.setTextFormat(Qt.TextFormat.RichText)
        self.summary_label.setVisible(False)
        cue_row = QHBoxLayout()
        cue_row.addWidget(self.shape_label)
        cue_row.addWidget(self.cue_label, 1)
        cue_box = QFrame()
        cue_box.setFrameShape(QFrame.Shape.StyledPanel)
        cl = QVBoxLayout(cue_box)
        cl.addLayout(cue_row)
        cl.addWidget(self.countdown_label)
        cl.addWidget(self.instruction_label)
        cl.addWidget(self.reps_label)
        cl.addWidget(self.summary_label)
        # A glove that cannot say which hand it is for: the patient says, and the session starts again.
        self.which_hand = WhichHand()
        self.which_hand.answered.connect(self._hand_answered)
        cl.addWidget(self.which_hand)
        cl.addStretch(1)

        # --- the hand and the curve ---
        self.hand_view = Hand3DView(ctx.hand())
        ctx.patient_changed.connect(lambda *_: self.hand_view.set_hand(ctx.hand()))  # the patient's own size
        ctx.hand_changed.connect(lambda *_: self.hand_view.set_hand(ctx.hand()))  # and the hand measured today
        self.plot = pg.PlotWidget()
        self.plot.setBackground("w")
        self.plot.setMinimumHeight(170)
        self.plot.setLabel("left", "bend", units="°")
        self.plot.setLabel("bottom", "time", units="s")
        self.plot.setMouseEnabled(x=False, y=False)
        self.plot.setYRange(-10, 100)
        self.plot.enableAutoRange(x=False, y=False)
        self.plot.addLegend(offset=(10, 5))
        self.plot.showGrid(y=True, alpha=0.2)
        # Solid pens (a dashed pen costs the GUI thread far more per frame); the curves are told apart by
        # their names written at their newest points and by their thickness, not by colour alone.
        self.fingers_curve = self.plot.plot(pen=pg.mkPen("#1f5fbf", width=4), name="fingers (thick)")
        self.thumb_curve = self.plot.plot(pen=pg.mkPen("#a15c00", width=2), name="thumb (thin)")
        self.curve_labels = []
        for c, text, colour in ((self.fingers_curve, "fingers", "#1f5fbf"), (self.thumb_curve, "thumb", "#a15c00")):
            c.setClipToView(True)
            label = pg.TextItem(text, color=colour, anchor=(1, 1))
            self.plot.addItem(label)
            self.curve_labels.append(label)
        right = QVBoxLayout()
        right.addWidget(self.hand_view, 3)
        right.addWidget(self.plot, 1)

        body = QHBoxLayout()
        body.addWidget(cue_box, 5)
        body.addLayout(right, 6)
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addLayout(body, 1)

        self.cue: Cue | None = None
        self.summary: dict | None = None
        self.reps_done = 0
        self.reps_total = 0
        self.session_id: int | None = None
        self._ours = False  # the engine is running our session
        self._task: GuidedSessionTask | None = None
        self._last_written = -1
        ctx.engine.task_event.connect(self._on_event)
        ctx.engine.stopped.connect(self._on_stopped)
        ctx.engine.failed.connect(self._on_failed)
        ctx.patient_changed.connect(lambda *_: self._update_buttons())
        self._update_buttons()

    # --- control ---------------------------------------------------------------------------------------

    @property
    def running(self) -> bool:
        return self._ours and self.ctx.engine.running

    def start_session(self, worn_hand: str | None = None) -> None:
        """Start a session of the chosen exercise on today's hand (``worn_hand``: the hand the patient said
        wears a glove that cannot say which hand it is for)."""
        if self.ctx.patient_id is None:
            self.cue_label.setText("Choose a patient first (Start page)")
            return
        if self.running:
            return
        protocol = str(self.protocol_combo.currentData())
        reps = int(self.reps_spin.value())
        keys.write(self.ctx.settings, keys.SESSION_PROTOCOL, protocol)
        keys.write(self.ctx.settings, keys.SESSION_REPS, reps)
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        url = self.ctx.session_url()
        side = self.ctx.exercise_hand
        task = GuidedSessionTask(self.ctx.db_path, self.ctx.patient_id, protocol, reps, url, hand=side,
                                 worn_hand=worn_hand, affected_hand=self.ctx.affected_hand)
        self._task = task
        self.which_hand.setVisible(False)
        self.summary, self.cue, self.session_id = None, None, None
        self.reps_done, self.reps_total = 0, reps
        self.summary_label.setVisible(False)
        self.shape_label.setText("◌")
        self.cue_label.setText("Connecting to the glove…")
        # Which hand, in words: the glove must be on it (a glove for the other hand is refused).
        self.instruction_label.setText(f"Lay your {side} hand flat on the table and keep it still.")
        self._show_reps()
        self._ours = True
        # The hand model of the session, chosen as the headless session chooses it (a simulated patient
        # without a measured length is measured with its own hand).
        hand, _ = session_hand(self.ctx.hand_length_mm, url, side=side)
        self.hand_view.set_hand(hand)
        engine.start(EngineConfig(url, hand=hand), task)
        self._update_buttons()

    def stop_session(self) -> None:
        if self.running:
            self.ctx.engine.stop()

    def _update_buttons(self) -> None:
        running = self.running
        self.start_button.setEnabled(not running and self.ctx.patient_id is not None)
        self.stop_button.setEnabled(running)
        self.protocol_combo.setEnabled(not running)
        self.reps_spin.setEnabled(not running)

    # --- engine events ---------------------------------------------------------------------------------

    def _on_event(self, event: object) -> None:
        if not self._ours:
            return
        match event:
            case SessionStarted():
                self.session_id = event.session_id
                self.reps_total = event.reps
                if not event.calibrated_glove:
                    self.instruction_label.setText(f"Lay your {self.ctx.exercise_hand} hand flat on the table and "
                                                   "keep it still. "
                                                   "(This glove has no stored calibration yet.)")
            case Cue():
                self.cue = event
                shape, text = headline(event.step, event.gesture)
                self.shape_label.setText(shape)
                self.cue_label.setText(text)
                self.instruction_label.setText(event.text)
                if event.step in SOUNDED_STEPS:
                    QApplication.beep()
                self._show_reps()
            case RepetitionDone():
                self.reps_done += 1
                self._show_reps()
            case CalibrationRestarted():
                self.instruction_label.setText("The hand moved. Let's try again: flat and still.")
            case CalibrationFailed():
                self.cue_label.setText("The hand did not stay still")
                self.instruction_label.setText("Rest your forearm on the table, relax, and press Start again.")
            case RecordingStopped():
                self.instruction_label.setText(event.message)
            case SessionEnded():
                if event.summary.get("session_id") is None:
                    return  # it never began (the glove was refused): the failure's message stays
                self._show_summary(event.summary)

    def _on_failed(self, message: str) -> None:
        if not self._ours:
            return
        if self._task is not None and self._task.needs_hand:
            self.shape_label.setText("?")
            self.cue_label.setText("Which hand?")
            self.instruction_label.setText("")
            self.which_hand.ask()
            return
        self.shape_label.setText("✖")
        self.cue_label.setText("This glove cannot be used" if "This glove is for" in message
                               else "Something went wrong")
        self.instruction_label.setText(message)

    def _hand_answered(self, side: str) -> None:
        """The patient said which hand wears the glove: start again if it is today's hand, else say why not."""
        try:
            session_side("unknown", self.ctx.exercise_hand, worn_hand=side)
        except WrongGlove as exc:
            self.shape_label.setText("✖")
            self.cue_label.setText("This glove cannot be used")
            self.instruction_label.setText(str(exc))
            return
        if self.ctx.engine.running:
            self.ctx.engine.stop()  # the refused stream may still be closing: let it end first
        self.start_session(worn_hand=side)

    def _on_stopped(self, _reason: str) -> None:
        if not self._ours:
            return
        self._ours = False
        self.countdown_label.setText("")
        self._update_buttons()

    def _show_reps(self) -> None:
        total = self.reps_total
        if not total:
            self.reps_label.setText("")
            return
        current = min(self.reps_done + (1 if self.cue and self.cue.step in ("go", "hold", "release") else 0), total)
        pips = " ".join("●" if i < self.reps_done else "○" for i in range(total))
        self.reps_label.setText(f"Repetition {max(current, self.reps_done)} of {total}   {pips}")

    def _show_summary(self, summary: dict) -> None:
        self.summary = summary
        self.shape_label.setText("✔" if summary.get("complete") else "■")
        self.cue_label.setText("Finished" if summary.get("complete") else "Stopped")
        self.instruction_label.setText("")
        self.countdown_label.setText("")
        self.summary_label.setText("<br>".join(f"• {line}" for line in summary_lines(summary)))
        self.summary_label.setVisible(True)
        self.session_finished.emit(summary)
        self.ctx.data_changed.emit()

    # --- the frame timer -------------------------------------------------------------------------------

    def refresh(self, snap: StatusSnapshot) -> None:
        buf = self.ctx.engine.angles
        if self._ours and not snap.has_angles and snap.link == "connected":
            self.hand_view.set_caption("Joint angles are not available from this glove.")
        elif self._ours and not snap.aligned and snap.frames:
            self.hand_view.set_caption("Keep the hand flat and still: finding the reference pose…")
        else:
            self.hand_view.set_caption("")
        if buf.written == self._last_written:
            return
        self._last_written = buf.written
        t, a = buf.latest(int(CURVE_WINDOW_S * 100))
        if t.size == 0:
            return
        self.hand_view.set_angles(a[-1])
        fingers, thumb = closing_deg(a)
        finite = bool(np.isfinite(fingers).all() and np.isfinite(thumb).all())
        for curve, y in ((self.fingers_curve, fingers), (self.thumb_curve, thumb)):
            curve.setData(t, y, skipFiniteCheck=finite)
        self.plot.setXRange(max(0.0, t[-1] - CURVE_WINDOW_S), max(CURVE_WINDOW_S, t[-1]), padding=0)
        # The two names at the curves' ends, apart where the curves end close together.
        place_labels(self.plot.getPlotItem().getViewBox(), self.curve_labels, float(t[-1]), [fingers[-1], thumb[-1]])
        if self.cue is not None and self.running:
            left = float(self.cue.until_s) - float(t[-1])
            self.countdown_label.setText(f"{int(np.ceil(left))}" if left > 0 else "")
