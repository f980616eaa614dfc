"""The notes game, for the patient: notes come along a track and the patient closes the hand to catch each.

The game itself is Qt-free (:mod:`assessment.games`): it runs in the engine as a guided session
(:class:`app.engine.game_task.GameTask`), which judges every note from the measured angles and stores the
game as a session with its score. This view only shows it: the track (time runs right to left through the
"now" line; each note a box at the closing it asks for, from its cue to the "hold" cue; the hand's own
closing drawn as a thick curve and a large dot), the judged notes in shapes and words ("✔ caught",
"◐ late", "◔ almost", "✖ missed"; colour is only a third cue), the score, and what the targets were set
from ("Targets set from your last 5 sessions").

Keys for one hand: Space starts the game, then pauses it (the note on the track plays out; no new one
comes until Space again), Esc stops it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QPushButton, QSpinBox, QVBoxLayout, QWidget

from app.background import run_in_background
from app.context import AppContext
from app.engine import EngineConfig, StatusSnapshot
from app.engine.events import RecordingStopped, SessionEnded, SessionStarted
from app.engine.game_task import GameTask
from app.i18n import message as translated
from app.i18n import number
from app.plot_look import LIVE_WIDTH_MOST, PlotLook, style_plot, style_text
from app.speech import speech_language
from app.style import look_notifier
from assessment.games import Difficulty, TargetJudged, judged_joints
from assessment.games.notes import DEFAULT_TARGETS
from assessment.protocols import CalibrationFailed, CalibrationRestarted, Cue, Paused
from assessment.session import session_hand
from glove.hand_model.joints import JOINT_INDEX

SPOKEN_STEPS = ("go", "hold", "release")  # the cues a patient acts on; said aloud (app.speech)
PAST_S = 4.0  # of the hand's closing shown behind the "now" line, s
AHEAD_S = 8.0  # of the track shown ahead of it, s
NOTE_PT = 14  # the texts on the track ("now", "✔ caught"), pt at 100 % text (app.plot_look)
NOTE_HEIGHT_DEG = 18.0  # a note box from the closing it asks for upwards: room to close more
JUDGED_COLS = [JOINT_INDEX[j] for j in judged_joints()]
# A judged note: its mark, its word, and a colour as a third cue only (the words translated where shown).
GRADE_MARKS = {"hit": ("✔", QT_TRANSLATE_NOOP("GameView", "caught"), "#1b7f3b"),
               "late": ("◐", QT_TRANSLATE_NOOP("GameView", "late"), "#a15c00"),
               "close": ("◔", QT_TRANSLATE_NOOP("GameView", "almost"), "#555555"),
               "miss": ("✖", QT_TRANSLATE_NOOP("GameView", "missed"), "#b00020")}
# The same word said on its own, capitalised (a word of its own: capitals differ between languages).
GRADE_SAID = {"hit": QT_TRANSLATE_NOOP("GameView", "Caught"), "late": QT_TRANSLATE_NOOP("GameView", "Late"),
              "close": QT_TRANSLATE_NOOP("GameView", "Almost"), "miss": QT_TRANSLATE_NOOP("GameView", "Missed")}
WAITING_MARK = ("♪", "", "#1f5fbf")
# What the patient is asked to do now, a shape and a word, by cue step.
STEP_WORDS = {"calibrate": "◌ " + QT_TRANSLATE_NOOP("GameView", "Keep still"),
              "settle": "○ " + QT_TRANSLATE_NOOP("GameView", "Relax"),
              "hold": "■ " + QT_TRANSLATE_NOOP("GameView", "Hold"),
              "release": "○ " + QT_TRANSLATE_NOOP("GameView", "Open your hand"),
              "rest": "○ " + QT_TRANSLATE_NOOP("GameView", "Get ready")}


def _tr(text: str) -> str:
    return QCoreApplication.translate("GameView", text)


def _step_words(step: str) -> str | None:
    """The shape and word of a cue step in the window's language (None for a step without one)."""
    said = STEP_WORDS.get(step)
    if said is None:
        return None
    shape, word = said.split(" ", 1)
    return f"{shape} {_tr(word)}"


def load_difficulty(db_path: Path, patient_id: int, hand: str) -> Difficulty:
    """The next game's difficulty for the patient's ``hand`` (a background job: its own connection)."""
    from assessment.games import patient_difficulty
    from assessment.storage import Database

    with Database.open(db_path) as db:
        return patient_difficulty(db, patient_id, hand)


def describe_difficulty(d: Difficulty) -> str:
    """The difficulty in words: ``"Targets set from your last 5 sessions: close your hand by 35° ..."``."""
    return QCoreApplication.translate("GameView", "{basis}: close your hand by {degrees}° within {seconds} s of "
                                                  "each note.").format(
        basis=d.basis, degrees=f"{np.degrees(d.required_flexion_rad):.0f}", seconds=number(d.move_s, 1))


@dataclass
class _Note:
    """A note on the track: its window (s, stream clock), and once judged, its grade; its drawn items."""

    index: int
    cue_s: float
    due_s: float
    closes_s: float
    grade: str = ""
    box: object = None
    label: object = None


class GameView(QWidget):
    """The notes game. ``game_finished(summary)`` when one ends (the progress view reloads)."""

    game_finished = Signal(dict)
    title = "Game"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.ctx = ctx
        self.title = self.tr("Game")
        self.setObjectName("patient")
        heading = QLabel(self.tr("Catch the notes"))
        heading.setObjectName("heading")
        # On two lines rather than the page scrolling sideways when the buttons take the room (a game under way,
        # its "Pause (Space)" button, long words of another language).
        heading.setWordWrap(True)
        self.targets_spin = QSpinBox()
        self.targets_spin.setRange(3, 30)
        self.targets_spin.setValue(DEFAULT_TARGETS)
        self.targets_spin.setAccessibleName(self.tr("notes"))
        # Space is the game's key: the box takes it only when clicked into.
        self.targets_spin.setFocusPolicy(Qt.FocusPolicy.ClickFocus)
        self.start_button = QPushButton(self.tr("Start  ▶   (Space)"))
        self.start_button.setObjectName("primary")
        self.start_button.clicked.connect(lambda _checked=False: self.space())
        self.stop_button = QPushButton(self.tr("Stop  ■   (Esc)"))
        self.stop_button.setObjectName("primary")
        self.stop_button.clicked.connect(self.stop_game)
        QShortcut(QKeySequence(Qt.Key.Key_Space), self, self.space)
        QShortcut(QKeySequence(Qt.Key.Key_Escape), self, self.stop_game)
        top = QHBoxLayout()
        top.addWidget(heading)
        top.addSpacing(20)
        top.addWidget(QLabel(self.tr("Notes:")))
        top.addWidget(self.targets_spin)
        top.addStretch(1)
        top.addWidget(self.start_button)
        top.addWidget(self.stop_button)

        self.basis_label = QLabel("")
        self.basis_label.setWordWrap(True)
        self.basis_label.setAccessibleName(self.tr("difficulty"))
        self.feedback_label = QLabel(self.tr("Press Space to start"))
        self.feedback_label.setObjectName("cue")
        self.feedback_label.setAccessibleName(self.tr("feedback"))
        self.feedback_label.setWordWrap(True)  # never cut by the score beside it (long words, large text)
        self.cue_label = QLabel(self.tr("Sit comfortably with your forearm on the table and the glove on."))
        self.cue_label.setWordWrap(True)
        self.cue_label.setAccessibleName(self.tr("instruction"))
        self.score_label = QLabel("")
        self.score_label.setObjectName("countdown")
        self.score_label.setAccessibleName(self.tr("score"))
        self.caught_label = QLabel("")
        self.caught_label.setAccessibleName(self.tr("notes caught"))
        self.summary_label = QLabel("")
        self.summary_label.setWordWrap(True)
        self.summary_label.setAccessibleName(self.tr("summary"))
        self.summary_label.setVisible(False)
        # --- the track ---
        self.track = pg.PlotWidget()
        self.look = PlotLook.from_settings(ctx.settings)  # the patient's text size and contrast (app.plot_look)
        self.track.setMouseEnabled(x=False, y=False)
        self.track.enableAutoRange(x=False, y=False)
        self.track.setYRange(-10, 100, padding=0)
        self.track.setLabel("left", self.tr("closing of your fingers"), units="°")
        self.track.setMinimumHeight(260)
        self.track.setLabel("bottom", self.tr("time"), units="s")
        self.now_line = pg.InfiniteLine(angle=90)
        self.track.addItem(self.now_line)
        self.now_text = pg.TextItem(self.tr("now"), anchor=(-0.1, 0))  # beside the line, not across it
        self.track.addItem(self.now_text)
        self.required_line = pg.InfiniteLine(angle=0)
        self.track.addItem(self.required_line)
        self.required_text = pg.TextItem(self.tr("close to here"), anchor=(1, 1.15))  # clear above its line
        self.track.addItem(self.required_text)
        self.hand_curve = self.track.plot()
        self.hand_curve.setClipToView(True)
        self.hand_dot = self.track.plot(pen=None, symbol="o")
        self.next_box = self.track.plot()
        self.next_text = pg.TextItem("", anchor=(0, 1))  # "♪ next" once a game has a next note
        self.track.addItem(self.next_text)
        # Before a game the track as during one, "now" at 0 (its words were cut at the left edge of a 0-1 s axis).
        self.track.setXRange(-PAST_S, AHEAD_S, padding=0)
        self.now_text.setPos(0.0, 98.0)
        self._style_track()
        look_notifier().changed.connect(self._look_changed)

        # The track the width of the page, under what just happened and the score; the summary under it.
        status = QHBoxLayout()
        status.addWidget(self.feedback_label, 1)
        score = QVBoxLayout()
        score.addWidget(self.score_label, 0, Qt.AlignmentFlag.AlignRight)
        score.addWidget(self.caught_label, 0, Qt.AlignmentFlag.AlignRight)
        status.addLayout(score)
        box = QFrame()
        box.setFrameShape(QFrame.Shape.StyledPanel)
        bl = QVBoxLayout(box)
        bl.addLayout(status)
        bl.addWidget(self.cue_label)
        bl.addWidget(self.track, 1)
        bl.addWidget(self.summary_label)
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addWidget(self.basis_label)
        layout.addWidget(box, 1)

        self.difficulty: Difficulty | None = None
        self.notes: list[_Note] = []
        self.cue: Cue | None = None
        self.score = 0
        self.session_id: int | None = None
        self.summary: dict | None = None
        self.paused = False
        self._ours = False
        self._task: GameTask | None = None
        self._baseline_deg = 0.0
        self._baseline_for = -1  # the note whose rest the baseline was taken from
        self._last_written = -1
        ctx.engine.task_event.connect(self._on_event)
        ctx.engine.stopped.connect(self._on_stopped)
        ctx.engine.failed.connect(self._on_failed)
        ctx.patient_changed.connect(lambda *_: self.reload())
        ctx.hand_changed.connect(lambda *_: self.reload())
        ctx.data_changed.connect(self.reload)
        self._update_buttons()
        self.reload()

    # --- the difficulty --------------------------------------------------------------------------------

    def reload(self) -> None:
        """Read the next game's difficulty from the stored sessions (in the background)."""
        pid = self.ctx.patient_id
        if pid is None:
            self.difficulty = None
            self.basis_label.setText(self.tr("Choose a patient on the Start page first."))
            self._update_buttons()
            return
        if self.running:
            return  # the game under way keeps its own targets
        run_in_background(lambda: load_difficulty(self.ctx.db_path, pid, self.ctx.exercise_hand),
                          self._show_difficulty,
                          lambda m: self.basis_label.setText(
                              "✖ " + self.tr("Cannot read your sessions: {error}").format(error=m)), context=self)

    def _show_difficulty(self, d: Difficulty) -> None:
        if self.running:
            return
        self.difficulty = d
        self.basis_label.setText(describe_difficulty(d))
        self._show_required(d)
        self._update_buttons()

    def _show_required(self, d: Difficulty) -> None:
        y = float(np.degrees(d.required_flexion_rad))
        self.required_line.setPos(y)
        if not self.running:  # the track before a game: its name at the right end, as during one
            self.required_text.setPos(AHEAD_S, y)

    def shown(self) -> None:
        self.setFocus()
        self.reload()

    # --- control ---------------------------------------------------------------------------------------

    @property
    def running(self) -> bool:
        return self._ours and self.ctx.engine.running

    def space(self) -> None:
        """Space: start a game, or pause / go on with the one under way."""
        if self.running:
            self.set_paused(not self.paused)
        else:
            self.start_game()

    def start_game(self) -> None:
        if self.ctx.patient_id is None:
            self.feedback_label.setText(self.tr("Choose a patient first"))
            return
        if self.running or self.difficulty is None:
            return
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        url = self.ctx.session_url()
        side = self.ctx.exercise_hand
        targets = int(self.targets_spin.value())
        task = GameTask(self.ctx.db_path, self.ctx.patient_id, self.difficulty, url, targets=targets, hand=side,
                        affected_hand=self.ctx.affected_hand)
        self._task = task
        for n in self.notes:
            self._remove(n)
        self.notes, self.cue, self.score, self.session_id, self.summary = [], None, 0, None, None
        self.paused = False
        self._baseline_for = -1
        self.summary_label.setVisible(False)
        self.feedback_label.setText("◌ " + self.tr("Connecting…"))
        self.cue_label.setText(self.tr("Lay your left hand flat on the table and keep it still.") if side == "left"
                               else self.tr("Lay your right hand flat on the table and keep it still."))
        self._show_score()
        self._ours = True
        hand, _ = session_hand(self.ctx.hand_length_mm, url, side=side)
        engine.start(EngineConfig(url, hand=hand), task)
        self._update_buttons()

    def set_paused(self, paused: bool) -> None:
        if not self.running or self._task is None:
            return
        self.paused = paused
        self._task.set_paused(paused)  # the guided session's pause: the game's clock stands still
        if paused:
            self.feedback_label.setText("❚❚ " + self.tr("Paused"))
            self.cue_label.setText(self.tr("The game waits until you press Space again."))
        else:
            self.feedback_label.setText("▶ " + self.tr("Here we go"))
            self.cue_label.setText("")
        self._update_buttons()

    def stop_game(self) -> None:
        if self.running:
            self.ctx.engine.stop()

    def _update_buttons(self) -> None:
        running = self.running
        self.start_button.setEnabled(self.ctx.patient_id is not None and (running or self.difficulty is not None))
        self.start_button.setText((self.tr("Go on  ▶   (Space)") if self.paused else self.tr("Pause  ❚❚   (Space)"))
                                  if running else self.tr("Start  ▶   (Space)"))
        self.stop_button.setEnabled(running)
        self.targets_spin.setEnabled(not running)

    # --- engine events ---------------------------------------------------------------------------------

    def _on_event(self, event: object) -> None:
        if not self._ours:
            return
        match event:
            case SessionStarted():
                self.session_id = event.session_id
            case Cue():
                self.cue = event
                if event.step == "go":
                    tm = self._task.protocol.timing
                    note = _Note(event.repetition, float(event.t_s), float(event.t_s) + tm.move_s,
                                 float(event.t_s) + tm.move_s + tm.hold_s)
                    self._draw_note(note)
                    self.notes.append(note)
                    self.feedback_label.setText("♪ " + self.tr("A note!"))
                elif not self.paused:
                    self.feedback_label.setText(_step_words(event.step) or self.feedback_label.text())
                # The game's sentences are marked with the protocols' (assessment.protocols.texts).
                self.cue_label.setText(QCoreApplication.translate("protocols", event.text) if not self.paused
                                       else self.cue_label.text())
                if not self.paused and event.step in SPOKEN_STEPS:
                    # Heard as well as seen, as in a guided session: the words of the headline shown.
                    words = self.feedback_label.text().lstrip("♪■○◌▶ ").strip()
                    self.ctx.speaker.say(words, speech_language(self.ctx.settings))
            case TargetJudged():
                self._judged(event)
            case Paused() if event.abandoned_repetition >= 0:
                # The pause cut this note short: off the track; it comes again after the pause.
                for n in [n for n in self.notes if n.index == event.abandoned_repetition and not n.grade]:
                    self._remove(n)
                    self.notes.remove(n)
            case CalibrationRestarted():
                self.cue_label.setText(self.tr("The hand moved. Let's try again: flat and still."))
            case CalibrationFailed():
                self.feedback_label.setText("✖ " + self.tr("The hand did not stay still"))
                self.cue_label.setText(self.tr("Rest your forearm on the table, relax, and press Space again."))
            case RecordingStopped():
                self.cue_label.setText(translated(event.message))
            case SessionEnded():
                if event.summary.get("session_id") is not None:
                    self._show_summary(event.summary)

    def _judged(self, j: TargetJudged) -> None:
        mark, word, _colour = GRADE_MARKS[j.grade]
        word, said = self.tr(word), self.tr(GRADE_SAID[j.grade])
        self.score = j.score
        for n in self.notes:
            if n.index == j.index:
                n.grade = j.grade
                self._style_note(n)
        extra = " " + self.tr("(run of {combo})").format(combo=j.combo) if j.combo > 1 else ""
        if self.paused:  # the pause stays said; the note that played out is said under it
            self.cue_label.setText(self.tr("Note {n}: {word}, +{points}{extra}.").format(
                n=j.index + 1, word=word, points=j.points, extra=extra) + " "
                + self.tr("The game waits until you press Space again."))
        else:
            self.feedback_label.setText(f"{mark} " + (self.tr("{word}! +{points}").format(word=said, points=j.points)
                                                      if j.points else said))
            self.cue_label.setText(self.tr("Note {n}: {word}{extra}.").format(n=j.index + 1, word=word, extra=extra))
        self._show_score()

    def _show_score(self) -> None:
        total = self.targets_spin.value() if self._task is None else self._task.targets
        caught = sum(1 for n in self.notes if n.grade in ("hit", "late"))
        self.score_label.setText(self.tr("Score {score}").format(score=self.score))
        self.caught_label.setText(self.tr("{caught} of {total} notes caught").format(caught=caught, total=total))

    def _on_failed(self, message: str) -> None:
        if not self._ours:
            return
        self.feedback_label.setText("✖ " + self.tr("Something went wrong"))
        self.cue_label.setText(translated(message))

    def _on_stopped(self, _reason: str) -> None:
        if not self._ours:
            return
        self._ours = False
        self.paused = False
        self._update_buttons()
        self.reload()  # the next game's targets follow this one

    def _show_summary(self, summary: dict) -> None:
        self.summary = summary
        game = summary.get("game") or {}
        lines = [game.get("words", "")]
        if game.get("best_combo", 0) > 1:
            lines.append(self.tr("Best run: {n} notes in a row.").format(n=game["best_combo"]))
        if not summary.get("complete"):
            lines.append(self.tr("The game stopped before the end. What you did is saved."))
        reps = [r for r in summary.get("repetitions", []) if r.get("reaction_time_s") is not None]
        if reps:
            lines.append(self.tr("You started closing {seconds} s after each note, on average.").format(
                seconds=number(np.mean([r["reaction_time_s"] for r in reps]), 1)))
        lines.append(self.tr("Your next game's targets follow from this one. Your therapist sees it under Progress."))
        self.feedback_label.setText("✔ " + self.tr("Finished") if summary.get("complete")
                                    else "■ " + self.tr("Stopped"))
        self.cue_label.setText("")
        self.summary_label.setText("\n".join(f"• {line}" for line in lines if line))
        self.summary_label.setVisible(True)
        self.game_finished.emit(summary)
        self.ctx.data_changed.emit()

    # --- the track -------------------------------------------------------------------------------------

    def _style_track(self) -> None:
        """The track in :attr:`look`: fonts, background, the lines', the hand's and the texts' pens and sizes
        (a note's own look follows it in :meth:`_draw_note` and :meth:`_style_note`)."""
        look = self.look
        style_plot(self.track, look)
        self.now_line.setPen(look.pen("#222222", 3))
        # The required closing: dashed, so that it is not taken for the hand's own (solid) curve.
        self.required_line.setPen(look.pen("#1f5fbf", 2, Qt.PenStyle.DashLine))
        self.hand_curve.setPen(look.pen("#1f5fbf", 6, most_px=LIVE_WIDTH_MOST * 6))  # redrawn every frame
        self.hand_dot.setSymbolSize(look.symbol_size(34))
        self.hand_dot.setSymbolBrush(look.colour("#1f5fbf"))
        self.hand_dot.setSymbolPen(pg.mkPen("#ffffff", width=look.width(3)))
        self.next_box.setPen(look.pen("#1f5fbf", 3))
        for text, colour in ((self.now_text, "#222222"), (self.required_text, "#1f5fbf"), (self.next_text, "#1f5fbf")):
            style_text(text, look, colour, NOTE_PT)
        for n in getattr(self, "notes", []):
            if n.box is not None:
                n.label.setFont(look.font(NOTE_PT))
                self._style_note(n)

    def _look_changed(self, text_scale: int, high_contrast: bool) -> None:
        self.look = PlotLook(text_scale, high_contrast)
        self._style_track()

    def _note_xy(self, n: _Note) -> tuple[list[float], list[float]]:
        lo = float(np.degrees(self._task.difficulty.required_flexion_rad))
        hi = lo + NOTE_HEIGHT_DEG
        return [n.cue_s, n.due_s, n.due_s, n.cue_s, n.cue_s], [lo, lo, hi, hi, lo]

    def _draw_note(self, n: _Note) -> None:
        x, y = self._note_xy(n)
        fill = pg.mkColor(self.look.colour("#1f5fbf"))
        fill.setAlpha(60)
        n.box = self.track.plot(x, y, pen=self.look.pen("#1f5fbf", 4), fillLevel=y[0], brush=pg.mkBrush(fill))
        n.label = pg.TextItem("♪", anchor=(0.5, 1))
        style_text(n.label, self.look, "#1f5fbf", NOTE_PT)
        n.label.setPos(0.5 * (n.cue_s + n.due_s), y[2])
        self.track.addItem(n.label)

    def _style_note(self, n: _Note) -> None:
        mark, word, colour = GRADE_MARKS.get(n.grade, WAITING_MARK)
        # Caught notes are filled, missed ones only outlined: the shape and the word carry it, not the colour.
        filled = n.grade in ("hit", "late")
        n.box.setPen(self.look.pen(colour, 4))
        n.box.setBrush(pg.mkBrush(self.look.colour(colour)) if filled else None)
        n.label.setText(f"{mark} {self.tr(word)}" if word else mark)
        n.label.setColor(self.look.colour(colour))

    def _remove(self, n: _Note) -> None:
        for item in (n.box, n.label):
            if item is not None:
                self.track.removeItem(item)

    def refresh(self, snap: StatusSnapshot) -> None:
        buf = self.ctx.engine.angles
        if buf.written == self._last_written or not self._ours:
            return
        self._last_written = buf.written
        t, a = buf.latest(int((PAST_S + 1.0) * 100))
        if t.size == 0:
            return
        closing = np.degrees(a[:, JUDGED_COLS].mean(axis=1))
        now = float(t[-1])
        self._update_baseline(t, closing)
        y = closing - self._baseline_deg
        show = t >= now - PAST_S
        finite = bool(np.isfinite(y).all())
        self.hand_curve.setData(t[show], y[show], skipFiniteCheck=finite)
        self.hand_dot.setData([now], [float(np.clip(y[-1], -8.0, 98.0))])
        self.now_line.setPos(now)
        self.now_text.setPos(now, 98.0)
        self.track.setXRange(now - PAST_S, now + AHEAD_S, padding=0)
        d = self._task.difficulty if self._task is not None else None
        if d is not None:
            req = float(np.degrees(d.required_flexion_rad))
            self.required_line.setPos(req)
            self.required_text.setPos(now + AHEAD_S, req)
            self._show_next(now, d)

    def _show_next(self, now: float, d: Difficulty) -> None:
        """The next note, drawn hollow where it will come (none while paused or after the last)."""
        if self.paused or not self.notes or len(self.notes) >= self._task.targets:
            self.next_box.setData([], [])
            self.next_text.setText("")
            return
        last = self.notes[-1]
        cue = last.cue_s + d.target_s
        n = _Note(-1, cue, cue + d.move_s, cue + d.move_s + d.hold_s)
        x, y = self._note_xy(n)
        self.next_box.setData(x, y)
        self.next_text.setText("♪ " + self.tr("next"))
        self.next_text.setPos(cue, y[2])

    def _update_baseline(self, t: np.ndarray, closing: np.ndarray) -> None:
        """The hand's rest before the newest note (as the judge takes it), so the curve shows the rise."""
        if not self.notes:
            self._baseline_deg = float(np.median(closing[t >= t[-1] - 1.0]))
            return
        n = self.notes[-1]
        if self._baseline_for == n.index:
            return
        base = closing[(t >= n.cue_s - 0.5) & (t < n.cue_s)]
        if base.size:
            self._baseline_deg = float(np.median(base))
            self._baseline_for = n.index
