"""The guided session, for the patient: one big cue, a countdown, the repetition count, the live hand.

The cues come from the protocol runner in the engine (signals); the countdown, the hand and the curve are
pulled from the ring buffer on the frame timer, on the stream's own clock. Each cue is also said aloud
(:mod:`app.speech`, in the window's language) when the patient has spoken cues on.

One hand is enough: Space starts the session and pauses or resumes it, R says the cue again, Esc asks whether
to stop (Enter stops, Esc goes on); the keys are shown as large hints beside the controls. A pause stops the
protocol's clock (the recording goes on and marks it; :mod:`assessment.protocols.runner`).
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QApplication,
    QComboBox,
    QFrame,
    QHBoxLayout,
    QLabel,
    QMessageBox,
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
from app.i18n import message as translated
from app.plot_look import LIVE_WIDTH_MOST, PlotLook, style_plot, style_text
from app.speech import speech_language
from app.style import look_notifier
from app.views.cues import SOUNDED_STEPS, headline, summary_lines
from app.widgets.curve_labels import place_labels
from app.widgets.hand3d import Hand3DView
from app.widgets.which_hand import WhichHand
from assessment.programs.model import MAX_SESSION_REPS, SETS_RANGE
from assessment.protocols import (
    CalibrationFailed,
    CalibrationRestarted,
    Cue,
    Paused,
    Resumed,
    load_protocol,
    protocol_names,
)
from assessment.protocols.definitions import SET_REST_S, SET_REST_TEXT
from assessment.session import session_hand
from assessment.session.sides import WrongGlove, session_side
from glove.hand_model.joints import FINGERS, JOINT_INDEX, THUMB_JOINTS

CURVE_WINDOW_S = 12.0
# The 3D hand is posed on every HAND_EVERY-th frame that shows new samples (31 a second at the 62.5 Hz timer),
# the curves on every one. Under software OpenGL (llvmpipe on Xvfb, as bench gui measures) one picture of the
# hand costs 6-8 ms of rasterising in Mesa's threads and blocks the GUI thread 15-25 ms for the picture to
# reach the X server, whatever the pose (docs/gui-performance.md); sixty a second took most of a core.
HAND_EVERY = 2
FINGER_FLEX = [JOINT_INDEX[f"{f}_{j}_flex"] for f in FINGERS for j in ("mcp", "pip", "dip")]
THUMB_FLEX = [JOINT_INDEX[j] for j in THUMB_JOINTS if j.endswith("_flex")]


def closing_deg(angles_rad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(fingers, thumb) mean flexion per joint, degrees, of (N, 20) angles: the simple curves a patient sees."""
    a = np.degrees(angles_rad)
    return a[:, FINGER_FLEX].mean(axis=1), a[:, THUMB_FLEX].mean(axis=1)


LEGEND_HIDDEN_FROM = 1.5  # text scale from which the curve's legend is left out (app.plot_look)


def plot_stretch(look: PlotLook) -> int:
    """The curve's share of the column beside the hand's 3: 1 at 100 % text, up to 3 at 200 % (its larger
    text, legend and names need the height; the hand fits a smaller view)."""
    return int(round(1 + 2 * (look.scale - 1.0)))


class _FittingLayout(QVBoxLayout):
    """The view's layout, which does not report its wrapped labels' height-for-width: the window's scroll area
    would otherwise size the view by their preferred heights (a few words a line) and scroll it at 200 % text.
    Sized by its minimum it fits; the layout still gives each wrapped label the lines its text needs."""

    def hasHeightForWidth(self) -> bool:
        return False


class SessionView(QWidget):
    """Guided session. ``session_finished(summary)`` when one ends (the progress view reloads)."""

    session_finished = Signal(dict)
    title = "Exercise"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.ctx = ctx
        self.title = self.tr("Exercise")
        self.setObjectName("patient")
        self.protocol_combo = QComboBox()
        self.protocol_combo.setAccessibleName(self.tr("exercise"))
        # Not as wide as the longest title (at 200 % text it would leave no room for the rest); the list shows all.
        self.protocol_combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
        self.protocol_combo.setMinimumContentsLength(14)
        for name in protocol_names():
            # Protocol titles are marked in assessment.protocols.texts (context "protocols").
            self.protocol_combo.addItem(QCoreApplication.translate("protocols", load_protocol(name).title), name)
        i = self.protocol_combo.findData(keys.read(ctx.settings, keys.SESSION_PROTOCOL))
        self.protocol_combo.setCurrentIndex(max(i, 0))
        self.sets_spin = QSpinBox()
        self.sets_spin.setRange(*SETS_RANGE)
        self.sets_spin.setValue(keys.read(ctx.settings, keys.SESSION_SETS))
        self.sets_spin.setAccessibleName(self.tr("sets"))
        self.sets_spin.setToolTip(self.tr("Sets of repetitions, with {seconds} s of rest between two").format(
            seconds=f"{SET_REST_S:.0f}"))
        self.reps_spin = QSpinBox()
        self.reps_spin.setRange(1, MAX_SESSION_REPS)
        self.reps_spin.setValue(keys.read(ctx.settings, keys.SESSION_REPS))
        self.reps_spin.setAccessibleName(self.tr("repetitions"))
        self.start_button = QPushButton(self.tr("Start  ▶"))
        self.start_button.setObjectName("primary")
        self.start_button.clicked.connect(lambda _checked=False: self.start_session())
        self.stop_button = QPushButton(self.tr("Stop  ■"))
        self.stop_button.setObjectName("primary")
        self.stop_button.clicked.connect(self.ask_stop)
        self.stop_button.setEnabled(False)
        self.pause_button = QPushButton(self.tr("Pause  ❚❚"))
        self.pause_button.setObjectName("primary")
        self.pause_button.clicked.connect(self.toggle_pause)
        self.pause_button.setEnabled(False)
        # A few large keys for the hand that is free (the other wears the glove).
        QShortcut(QKeySequence(Qt.Key.Key_Space), self, self.space_pressed)
        QShortcut(QKeySequence(Qt.Key.Key_R), self, self.repeat_cue)
        QShortcut(QKeySequence(Qt.Key.Key_Escape), self, self.ask_stop)
        self.stop_box: QMessageBox | None = None
        # Three rows (what, the controls, their keys), so that at 200 % text each still fits the window.
        # The sets box is shown when today's plan asks for sets (prepare): a session of one set, the usual one,
        # keeps the row as short as it was, which 200 % text needs.
        self.sets_label = QLabel(self.tr("Sets:"))
        top = QHBoxLayout()
        for w in (QLabel(self.tr("Exercise:")), self.protocol_combo, self.sets_label, self.sets_spin,
                  QLabel(self.tr("Repetitions:")), self.reps_spin):
            top.addWidget(w)
        top.addStretch(1)
        self._show_sets()
        controls = QHBoxLayout()
        controls.addWidget(self.start_button)
        controls.addWidget(self.pause_button)
        controls.addWidget(self.stop_button)
        controls.addStretch(1)
        # The keys, said on screen in words: a frame around each, like a key cap.
        self.key_hints = {key: QLabel() for key in ("space", "r", "esc")}
        hints = QHBoxLayout()
        key_names = {"space": self.tr("key Space"), "r": self.tr("key R"), "esc": self.tr("key Esc")}
        for key, label in self.key_hints.items():
            label.setObjectName("keyhint")
            label.setAccessibleName(key_names[key])
            hints.addWidget(label)
        hints.addStretch(1)

        # --- the cue ---
        self.shape_label = QLabel("")
        self.shape_label.setObjectName("cue")
        self.cue_label = QLabel(self.tr("Press Start when you are ready"))
        self.cue_label.setObjectName("cue")
        self.cue_label.setWordWrap(True)
        self.cue_label.setAccessibleName(self.tr("cue"))
        self.countdown_label = QLabel("")
        self.countdown_label.setObjectName("countdown")
        self.countdown_label.setAccessibleName(self.tr("countdown"))
        self.instruction_label = QLabel(self.tr("Sit comfortably with your forearm on the table and the glove on."))
        self.instruction_label.setWordWrap(True)
        self.reps_label = QLabel("")
        self.reps_label.setAccessibleName(self.tr("repetition counter"))
        self.summary_label = QLabel("")
        self.summary_label.setWordWrap(True)
        self.summary_label.setAccessibleName(self.tr("summary"))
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
        self.look = PlotLook.from_settings(ctx.settings)  # the patient's text size and contrast (app.plot_look)
        self.hand_view = Hand3DView(ctx.hand(), high_contrast=self.look.high_contrast)
        ctx.patient_changed.connect(lambda *_: self.hand_view.set_hand(ctx.hand()))  # the patient's own size
        ctx.hand_changed.connect(lambda *_: self.hand_view.set_hand(ctx.hand()))  # and the hand measured today
        self.plot = pg.PlotWidget()
        self.plot.setMinimumHeight(170)
        self.plot.setLabel("left", self.tr("bend"), units="°")
        # A still axis, seconds before now: a scrolling one re-made its ticks and their texts on every frame.
        # (The live joints view's words, in their context: already translated.)
        self.plot.setLabel("bottom", QCoreApplication.translate("LiveJointsView", "time before now"), units="s")
        self.plot.setMouseEnabled(x=False, y=False)
        self.plot.setXRange(-CURVE_WINDOW_S, 0.0, padding=0)
        self.plot.setYRange(-10, 100)
        self.plot.enableAutoRange(x=False, y=False)
        self.plot.addLegend(offset=(10, 5))
        # Solid pens (a dashed pen costs the GUI thread far more per frame); the curves are told apart by
        # their names written at their newest points and by their thickness, not by colour alone.
        self.fingers_curve = self.plot.plot(name=self.tr("fingers (thick)"))
        self.thumb_curve = self.plot.plot(name=self.tr("thumb (thin)"))
        self.curve_labels = []
        for c, text in ((self.fingers_curve, self.tr("fingers")), (self.thumb_curve, self.tr("thumb"))):
            c.setClipToView(True)
            label = pg.TextItem(text, anchor=(1, 1.2))  # clear above its curve, however thick the line
            label.setVisible(False)  # shown once its curve has an end to sit at: both at 0 they would overlap
            self.plot.addItem(label)
            self.curve_labels.append(label)
        self._style_plot(self.look)
        look_notifier().changed.connect(self._look_changed)
        right = QVBoxLayout()
        right.addWidget(self.hand_view, 3)
        right.addWidget(self.plot, plot_stretch(self.look))
        self._hand_column = right

        body = QHBoxLayout()
        # Half and half: the cue's words need the room at 200 % text more than the hand does.
        body.addWidget(cue_box, 1)
        body.addLayout(right, 1)
        layout = _FittingLayout(self)
        layout.addLayout(top)
        layout.addLayout(controls)
        layout.addLayout(hints)
        layout.addLayout(body, 1)

        self.cue: Cue | None = None
        self.summary: dict | None = None
        self.reps_done = 0
        self.reps_total = 0
        self.session_id: int | None = None
        self._ours = False  # the engine is running our session
        self._task: GuidedSessionTask | None = None
        self._last_written = -1
        self._frames_shown = 0
        self.paused = False
        self._paused_for_question = False  # paused by the stop question, not by the patient
        ctx.engine.task_event.connect(self._on_event)
        ctx.engine.stopped.connect(self._on_stopped)
        ctx.engine.failed.connect(self._on_failed)
        ctx.patient_changed.connect(lambda *_: self._update_buttons())
        self._update_buttons()

    def _style_plot(self, look: PlotLook) -> None:
        """The curve's plot in ``look``: fonts, background, the two curves' pens and their names."""
        self.look = look
        style_plot(self.plot, look)
        # From 150 % text the legend would cover most of so small a plot: the names at the curves' ends (and
        # their thickness) tell them apart without it.
        self.plot.getPlotItem().legend.setVisible(look.scale < LEGEND_HIDDEN_FROM)
        if hasattr(self, "_hand_column"):
            self._hand_column.setStretchFactor(self.plot, plot_stretch(look))
        for curve, label, (colour, width) in zip((self.fingers_curve, self.thumb_curve), self.curve_labels,
                                                 (("#1f5fbf", 4), ("#a15c00", 2))):
            curve.setPen(look.pen(colour, width, most_px=LIVE_WIDTH_MOST * width))  # redrawn every frame
            style_text(label, look, colour)

    def _look_changed(self, text_scale: int, high_contrast: bool) -> None:
        self._style_plot(PlotLook(text_scale, high_contrast))
        self.hand_view.set_high_contrast(high_contrast)

    # --- control ---------------------------------------------------------------------------------------

    @property
    def running(self) -> bool:
        return self._ours and self.ctx.engine.running

    def start_session(self, worn_hand: str | None = None) -> None:
        """Start a session of the chosen exercise on today's hand (``worn_hand``: the hand the patient said
        wears a glove that cannot say which hand it is for)."""
        if self.ctx.patient_id is None:
            self.cue_label.setText(self.tr("Choose a patient first (Start page)"))
            return
        if self.running:
            return
        protocol = str(self.protocol_combo.currentData())
        reps, sets = int(self.reps_spin.value()), int(self.sets_spin.value())
        keys.write(self.ctx.settings, keys.SESSION_PROTOCOL, protocol)
        keys.write(self.ctx.settings, keys.SESSION_REPS, reps)
        keys.write(self.ctx.settings, keys.SESSION_SETS, sets)
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        url = self.ctx.session_url()
        side = self.ctx.exercise_hand
        task = GuidedSessionTask(self.ctx.db_path, self.ctx.patient_id, protocol, reps, url, hand=side,
                                 worn_hand=worn_hand, affected_hand=self.ctx.affected_hand, sets=sets)
        self._task = task
        self.paused = False
        self.which_hand.setVisible(False)
        self.summary, self.cue, self.session_id = None, None, None
        self.reps_done, self.reps_total = 0, task.protocol.reps
        self.summary_label.setVisible(False)
        self.countdown_label.setVisible(True)
        self.instruction_label.setVisible(True)
        self.shape_label.setText("◌")
        self.cue_label.setText(self.tr("Connecting to the glove…"))
        # Which hand, in words: the glove must be on it (a glove for the other hand is refused).
        self.instruction_label.setText(self._lay_flat(side))
        self._show_reps()
        self._ours = True
        # The hand model of the session, chosen as the headless session chooses it (a simulated patient
        # without a measured length is measured with its own hand).
        hand, _ = session_hand(self.ctx.hand_length_mm, url, side=side)
        self.hand_view.set_hand(hand)
        engine.start(EngineConfig(url, hand=hand), task)
        self._update_buttons()

    def prepare(self, protocol: str, reps: int, sets: int = 1) -> None:
        """Set the page to an exercise (today's plan's next one): ``sets`` sets of ``reps`` repetitions; not
        while a session runs."""
        if self.running:
            return
        i = self.protocol_combo.findData(protocol)
        if i >= 0:
            self.protocol_combo.setCurrentIndex(i)
        self.sets_spin.setValue(sets)
        self.reps_spin.setValue(reps)
        self._show_sets()

    def _show_sets(self) -> None:
        """The sets box only when there are sets to run (more than one)."""
        for w in (self.sets_label, self.sets_spin):
            w.setVisible(self.sets_spin.value() > 1)

    def _lay_flat(self, side: str) -> str:
        """The instruction to lay today's hand (``left`` or ``right``) flat, the hand in words."""
        if side == "left":
            return self.tr("Lay your left hand flat on the table and keep it still.")
        return self.tr("Lay your right hand flat on the table and keep it still.")

    def _instruction(self, cue: Cue) -> str:
        """A cue's sentence in the window's language: the protocol's (``assessment.protocols.texts``), or the
        rest between two sets with the set to come."""
        protocol = self._task.protocol if self._task is not None else None
        if cue.step == "rest" and protocol is not None and protocol.ends_a_set(cue.repetition):
            return QCoreApplication.translate("protocols", SET_REST_TEXT).format(
                next=(cue.repetition + 1) // protocol.set_size + 1, sets=protocol.sets)
        return QCoreApplication.translate("protocols", cue.text)

    def stop_session(self) -> None:
        if self.stop_box is not None:
            self.stop_box.done(QMessageBox.StandardButton.Cancel)
        if self.running:
            self.ctx.engine.stop()

    def shown(self) -> None:
        """The view came up: keyboard focus on a button, so Space and R reach the session, not a number field."""
        if not self.running:
            (self.start_button if self.start_button.isEnabled() else self.stop_button).setFocus()

    def space_pressed(self) -> None:
        """Space: start the session, or pause it, or go on after a pause."""
        if self.running:
            self.toggle_pause()
        elif self.start_button.isEnabled():
            self.start_session()

    def toggle_pause(self) -> None:
        """Pause the session (the protocol's clock stands still) or go on."""
        self.set_paused(not self.paused)

    def set_paused(self, paused: bool) -> None:
        if not self.running or self._task is None or paused == self.paused:
            return
        self.paused = paused
        self._task.set_paused(paused)
        if paused:
            self.countdown_label.setText("")  # the clock stands still
            self._show_cue("❚❚", self.tr("Paused"), self.tr("Press Space to go on."))
        else:
            self.shape_label.setText("▶")
            self.cue_label.setText(self.tr("Going on…"))
            self.instruction_label.setText("")
        self._update_buttons()

    def repeat_cue(self) -> None:
        """R: say the cue again."""
        text = self.cue_label.text()
        if text and self.ctx.speaker.enabled:
            self.ctx.speaker.say(text, speech_language(self.ctx.settings))

    def ask_stop(self) -> None:
        """Esc (or Stop): ask before stopping; the session is paused while the question is open.

        The question is answered with the keyboard too: Enter stops, Esc goes on."""
        if not self.running or self.stop_box is not None:
            return
        self._paused_for_question = not self.paused
        self.set_paused(True)
        box = QMessageBox(QMessageBox.Icon.Question, self.tr("Stop the exercise?"),
                          self.tr("Stop the exercise now? What you did so far is saved."), parent=self)
        stop = box.addButton(self.tr("Stop  ■"), QMessageBox.ButtonRole.AcceptRole)
        go_on = box.addButton(self.tr("Go on  ▶"), QMessageBox.ButtonRole.RejectRole)
        box.setDefaultButton(stop)
        box.setEscapeButton(go_on)
        box.setObjectName("patient")
        box.finished.connect(lambda _r, b=box, s=stop: self._stop_answered(b.clickedButton() is s))
        self.stop_box = box
        box.open()

    def _stop_answered(self, stop: bool) -> None:
        self.stop_box = None
        if stop:
            self.stop_session()
        elif self._paused_for_question:
            self.set_paused(False)
        self._paused_for_question = False

    def _update_buttons(self) -> None:
        running = self.running
        self.start_button.setEnabled(not running and self.ctx.patient_id is not None)
        self.stop_button.setEnabled(running)
        self.pause_button.setEnabled(running)
        self.pause_button.setText(self.tr("Go on  ▶") if self.paused else self.tr("Pause  ❚❚"))
        self.protocol_combo.setEnabled(not running)
        self.sets_spin.setEnabled(not running)
        self.reps_spin.setEnabled(not running)
        # Whole sentences, not "Space: " and a word: a language may put the key elsewhere.
        space = ((self.tr("Space: go on") if self.paused else self.tr("Space: pause")) if running
                 else self.tr("Space: start"))
        self.key_hints["space"].setText(space)
        self.key_hints["r"].setText(self.tr("R: repeat"))
        self.key_hints["esc"].setText(self.tr("Esc: stop"))
        self.key_hints["r"].setVisible(running)
        self.key_hints["esc"].setVisible(running)
        self.key_hints["space"].setVisible(running or self.start_button.isEnabled())

    def _show_cue(self, shape: str, text: str, instruction: str | None = None) -> None:
        """Show a cue's shape and headline (and instruction), and say the headline."""
        self.shape_label.setText(shape)
        self.cue_label.setText(text)
        if instruction is not None:
            self.instruction_label.setText(instruction)
        self.ctx.speaker.say(text, speech_language(self.ctx.settings))

    # --- engine events ---------------------------------------------------------------------------------

    def _on_event(self, event: object) -> None:
        if not self._ours:
            return
        match event:
            case SessionStarted():
                self.session_id = event.session_id
                self.reps_total = event.reps
                if not event.calibrated_glove:
                    self.instruction_label.setText(self._lay_flat(self.ctx.exercise_hand) + " "
                                                   + self.tr("(This glove has no stored calibration yet.)"))
            case Cue():
                self.cue = event
                shape, text = headline(event.step, event.gesture)
                self._show_cue(shape, text, self._instruction(event))
                if event.step in SOUNDED_STEPS:
                    QApplication.beep()
                self._show_reps()
            case Paused():
                self.cue = None  # no countdown while the clock stands still
                self._show_reps()
            case Resumed():
                pass  # the next step's cue comes with it
            case RepetitionDone():
                self.reps_done += 1
                self._show_reps()
            case CalibrationRestarted():
                self.instruction_label.setText(self.tr("The hand moved. Let's try again: flat and still."))
            case CalibrationFailed():
                self._show_cue("✖", self.tr("The hand did not stay still"))
                self.instruction_label.setText(self.tr("Rest your forearm on the table, relax, and press Start again."))
            case RecordingStopped():
                self.instruction_label.setText(translated(event.message))
            case SessionEnded():
                if event.summary.get("session_id") is None:
                    return  # it never began (the glove was refused): the failure's message stays
                self._show_summary(event.summary)

    def _on_failed(self, message: str) -> None:
        if not self._ours:
            return
        if self._task is not None and self._task.needs_hand:
            self.shape_label.setText("?")
            self.cue_label.setText(self.tr("Which hand?"))
            self.instruction_label.setText("")
            self.which_hand.ask()
            return
        self.shape_label.setText("✖")
        self.cue_label.setText(self.tr("This glove cannot be used") if "This glove is for" in message
                               else self.tr("Something went wrong"))
        self.instruction_label.setText(self._wrong_glove(message))

    def _wrong_glove(self, message: str) -> str:
        """The engine's message (the refusal of a glove for the other hand,
        :func:`glove.handedness.wrong_glove_message`, or any other) in the window's language
        (:func:`app.i18n.message`); a message made from no marked text as it came."""
        return translated(message)

    def _hand_answered(self, side: str) -> None:
        """The patient said which hand wears the glove: start again if it is today's hand, else say why not."""
        try:
            session_side("unknown", self.ctx.exercise_hand, worn_hand=side)
        except WrongGlove as exc:
            self.shape_label.setText("✖")
            self.cue_label.setText(self.tr("This glove cannot be used"))
            self.instruction_label.setText(self._wrong_glove(str(exc)))
            return
        if self.ctx.engine.running:
            self.ctx.engine.stop()  # the refused stream may still be closing: let it end first
        self.start_session(worn_hand=side)

    def _on_stopped(self, _reason: str) -> None:
        if not self._ours:
            return
        # The worker's last events (the summary of a stopped session) were posted before its thread ended:
        # they are taken first, then the view lets go of the engine (unless a new session has begun).
        task = self._task
        QTimer.singleShot(0, lambda: self._let_go(task))
        self.paused = self._paused_for_question = False
        if self.stop_box is not None:
            self.stop_box.done(QMessageBox.StandardButton.Cancel)
        self.countdown_label.setText("")
        self._update_buttons()

    def _let_go(self, task: GuidedSessionTask | None) -> None:
        if self._task is task:
            self._ours = False

    def _show_reps(self) -> None:
        total = self.reps_total
        if not total:
            self.reps_label.setText("")
            return
        current = min(self.reps_done + (1 if self.cue and self.cue.step in ("go", "hold", "release") else 0), total)
        pips = " ".join("●" if i < self.reps_done else "○" for i in range(total))
        self.reps_label.setText(self.tr("Repetition {n} of {total}").format(n=max(current, self.reps_done), total=total)
                                + f"   {pips}")

    def _show_summary(self, summary: dict) -> None:
        self.summary = summary
        complete = summary.get("complete")
        self._show_cue("✔" if complete else "■", self.tr("Finished") if complete else self.tr("Stopped"), "")
        self.countdown_label.setText("")
        # The summary's lines take the room of the countdown and of an empty instruction (at 1280 x 800 it
        # needs all of it); both come back when the next session starts.
        self.countdown_label.setVisible(False)
        self.instruction_label.setVisible(bool(self.instruction_label.text()))
        self.summary_label.setText("<br>".join(f"• {line}" for line in summary_lines(summary)))
        self.summary_label.setVisible(True)
        self.session_finished.emit(summary)
        self.ctx.data_changed.emit()

    # --- the frame timer -------------------------------------------------------------------------------

    def refresh(self, snap: StatusSnapshot) -> None:
        buf = self.ctx.engine.angles
        if self._ours and not snap.has_angles and snap.link == "connected":
            self.hand_view.set_caption(self.tr("Joint angles are not available from this glove."))
        elif self._ours and not snap.aligned and snap.frames:
            self.hand_view.set_caption(self.tr("Keep the hand flat and still: finding the reference pose…"))
        else:
            self.hand_view.set_caption("")
        end = self.ctx.engine.shown_rows()  # the samples the display clock has reached (display only)
        if end == self._last_written:
            return
        self._last_written = end
        t, a = buf.latest(int(CURVE_WINDOW_S * 100), end=end)
        if t.size == 0:
            return
        self._frames_shown += 1
        if self._frames_shown % HAND_EVERY == 0 or not self.ctx.engine.running:  # stopped: the newest pose
            self.hand_view.set_angles(a[-1])
        fingers, thumb = closing_deg(a)
        finite = bool(np.isfinite(fingers).all() and np.isfinite(thumb).all())
        before_now = t - t[-1]
        for curve, y in ((self.fingers_curve, fingers), (self.thumb_curve, thumb)):
            curve.setData(before_now, y, skipFiniteCheck=finite)
        # The two names at the curves' ends, apart where the curves end close together.
        place_labels(self.plot.getPlotItem().getViewBox(), self.curve_labels, 0.0, [fingers[-1], thumb[-1]])
        for label in self.curve_labels:
            label.setVisible(True)
        if self.cue is not None and self.running and not self.paused:
            left = float(self.cue.until_s) - float(t[-1])
            self.countdown_label.setText(f"{int(np.ceil(left))}" if left > 0 else "")
