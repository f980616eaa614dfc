"""The calibration wizard: four steps, each with a picture, its progress from the data, and a verdict.

The engine captures the calibration session (:class:`~app.engine.calibration_task.CalibrationTask`) and
follows the steps live; at the end the glove's calibration is computed, checked and stored for this glove.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication
from PySide6.QtWidgets import (
    QFrame,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QProgressBar,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from app.context import AppContext
from app.engine import EngineConfig, StatusSnapshot
from app.engine.calibration_task import CalibrationTask, sentences
from app.engine.events import CalibrationDone, CalibrationStepBegan
from app.i18n import message as translated
from app.style import MARKS
from app.widgets.step_picture import StepPicture
from glove.calibration.problems import STEPS

# Marked here, translated where shown (context "CalibrationView"): :func:`step_text`.
STEP_TEXT = {
    "still": (QT_TRANSLATE_NOOP("CalibrationView", "Keep still"),
              QT_TRANSLATE_NOOP("CalibrationView", "Lay your hand flat on the table and keep it completely still.")),
    "poses": (QT_TRANSLATE_NOOP("CalibrationView", "Six poses"),
              QT_TRANSLATE_NOOP("CalibrationView", "Hold the hand still in six poses: flat, palm up, thumb up, thumb "
                                "down, fingers up, fingers down. Hold each for three seconds.")),
    "figure_eight": (QT_TRANSLATE_NOOP("CalibrationView", "Figure of eight"),
                     QT_TRANSLATE_NOOP("CalibrationView", "Draw a slow, large figure of eight in the air, turning the "
                                       "forearm over as you go, away from metal and electronics.")),
    "reference": (QT_TRANSLATE_NOOP("CalibrationView", "Flat again"),
                  QT_TRANSLATE_NOOP("CalibrationView", "Lay the hand flat on the table again, fingers straight and "
                                    "together.")),
}


def step_text(step: str) -> tuple[str, str]:
    """A calibration step's (title, instruction) in the window's language."""
    return tuple(QCoreApplication.translate("CalibrationView", text) for text in STEP_TEXT[step])


class StepRow(QFrame):
    """One step: number and title, its progress bar and its verdict (a mark and words)."""

    def __init__(self, index: int, step: str, parent: QWidget | None = None):
        super().__init__(parent)
        self.step = step
        self.setFrameShape(QFrame.Shape.StyledPanel)
        title, _ = step_text(step)
        self.title = QLabel(f"{index + 1}. {title}")
        self.title.setObjectName("heading")
        self.bar = QProgressBar()
        self.bar.setRange(0, 100)
        self.bar.setFormat("%p %")
        self.bar.setAccessibleName(self.tr("{step} progress").format(step=title))
        self.verdict = QLabel("")
        self.verdict.setWordWrap(True)
        layout = QGridLayout(self)
        layout.addWidget(self.title, 0, 0)
        layout.addWidget(self.bar, 0, 1)
        layout.addWidget(self.verdict, 1, 0, 1, 2)
        layout.setColumnStretch(1, 1)

    def set_active(self, active: bool) -> None:
        self.setStyleSheet("StepRow { border: 3px solid #1f5fbf; background: #eef3fb; }" if active else "")
        self.title.setText(("▶ " if active else "") + self.title.text().removeprefix("▶ "))

    def set_verdict(self, problems: list[str] | None) -> None:
        if problems is None:
            self.verdict.setText("")
            return
        key = "ok" if not problems else "problem"
        shape, word, colour = MARKS[key]
        word = QCoreApplication.translate("marks", word)
        # Each problem is a sentence: joined as sentences ("... 12 degrees. Keep ..."), never "degrees).;".
        body = "" if not problems else ": " + sentences(problems[:3]) + (" …" if len(problems) > 3 else "")
        self.verdict.setText(f"<span style='color:{colour}; font-weight:bold'>{shape} {word}</span>{body}")


class CalibrationView(QWidget):
    """The calibration wizard page: the steps, their picture and progress, and the verdict on the result."""

    title = "Calibrate"

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.title = self.tr("Calibrate")
        self.ctx = ctx
        self.setObjectName("patient")
        heading = QLabel(self.tr("Calibrate the glove"))
        heading.setObjectName("heading")
        intro = QLabel(self.tr("Once per glove, or when it has been stored somewhere new. Takes about a minute and "
                               "a half."))
        intro.setWordWrap(True)
        self.rows = [StepRow(i, s) for i, s in enumerate(STEPS)]
        self.picture = StepPicture(STEPS[0])
        self.instruction = QLabel(step_text(STEPS[0])[1])
        self.instruction.setWordWrap(True)
        self.instruction.setAccessibleName(self.tr("instruction"))
        self.result = QLabel("")
        self.result.setWordWrap(True)
        self.result.setAccessibleName(self.tr("calibration result"))
        self.start_button = QPushButton(self.tr("Start calibration  ▶"))
        self.start_button.setObjectName("primary")
        self.start_button.clicked.connect(self.start)
        self.stop_button = QPushButton(self.tr("Cancel  ■"))
        self.stop_button.clicked.connect(self.cancel)
        self.stop_button.setEnabled(False)
        left = QVBoxLayout()
        for r in self.rows:
            left.addWidget(r)
        left.addStretch(1)
        right = QVBoxLayout()
        right.addWidget(self.picture, 1)
        right.addWidget(self.instruction)
        right.addWidget(self.result)
        buttons = QHBoxLayout()
        buttons.addStretch(1)
        buttons.addWidget(self.stop_button)
        buttons.addWidget(self.start_button)
        right.addLayout(buttons)
        body = QHBoxLayout()
        body.addLayout(left, 1)
        body.addLayout(right, 1)
        layout = QVBoxLayout(self)
        layout.addWidget(heading)
        layout.addWidget(intro)
        layout.addLayout(body, 1)
        self._ours = False
        self.outcome: CalibrationDone | None = None
        ctx.engine.task_event.connect(self._on_event)
        ctx.engine.stopped.connect(self._on_stopped)
        ctx.engine.failed.connect(self._on_failed)
        self._show_step(0)

    def start(self) -> None:
        engine = self.ctx.engine
        if engine.running:
            engine.stop()
        self.outcome = None
        for r in self.rows:
            r.set_verdict(None)
            r.bar.setValue(0)
        self.result.setText(self.tr("Connecting to the glove…"))
        self._ours = True
        url = self.ctx.source_url(motion="calibration")
        engine.start(EngineConfig(url, hand=self.ctx.hand(), use_solver=False),
                     CalibrationTask(self.ctx.db_path, self.ctx.hand()))
        self.start_button.setEnabled(False)
        self.stop_button.setEnabled(True)
        self._show_step(0)

    def cancel(self) -> None:
        if self._ours and self.ctx.engine.running:
            self.ctx.engine.stop()

    def _show_step(self, index: int) -> None:
        index = min(index, len(STEPS) - 1)
        for i, r in enumerate(self.rows):
            r.set_active(i == index and self._ours)
        self.picture.set_step(STEPS[index])
        self.instruction.setText(step_text(STEPS[index])[1])

    def _on_event(self, event: object) -> None:
        match event:
            case CalibrationStepBegan(index=index) if self._ours:
                self.result.setText("")
                self._show_step(index)
            case CalibrationDone():
                self._show_outcome(event)

    def _show_outcome(self, done: CalibrationDone) -> None:
        self.outcome = done
        for r in self.rows:
            if r.step in done.verdicts:
                r.set_verdict(done.verdicts[r.step])
        if done.ok:
            self.result.setText(self.tr("✔ Calibration stored for this glove. Every step was good."))
        elif done.stored:
            self.result.setText(self.tr("⚠ Calibration stored, but some steps should be repeated when you can "
                                        "(see above)."))
        else:
            extra = sentences(done.problems)
            self.result.setText("✖ " + self.tr("Calibration not stored.") + " " + (extra + " " if extra else "")
                                + self.tr("Repeat the steps marked Repeat, then press Start calibration."))
        self.ctx.data_changed.emit()

    def _on_failed(self, message: str) -> None:
        if self._ours:
            self.result.setText(f"✖ {translated(message)}")

    def _on_stopped(self, _reason: str) -> None:
        if not self._ours:
            return
        self._ours = False
        self.start_button.setEnabled(True)
        self.stop_button.setEnabled(False)
        for r in self.rows:
            r.set_active(False)

    def refresh(self, snap: StatusSnapshot) -> None:
        if not self._ours:
            return
        progress = snap.progress.get("calibration_progress")
        if progress:
            for r, value in zip(self.rows, progress):
                r.bar.setValue(int(round(100 * value)))
