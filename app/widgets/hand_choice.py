"""Which hand: the hand the stroke affected (recorded on the patient) and the hand today's exercise is for.

Two groups of large radio buttons, in words (never told by colour), each with a keyboard mnemonic and
arrow keys within its group:

- "Stroke affected": left, right, not known (stored on the patient);
- "Exercising today": the left or the right hand, each saying its role ("affected", "the other hand", whose
  sessions become the patient's own norm), the affected hand chosen by default.

The glove must then be for that hand (the session refuses another with one message, and asks which hand
wears a glove that cannot say: :mod:`assessment.session.sides`). Bound to the window's
:class:`~app.context.AppContext` (:meth:`HandChoice.bind`), it reads the chosen patient's affected side
and stores the one the user chooses (background jobs), and keeps the context's hands up to date.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtWidgets import (
    QButtonGroup,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QRadioButton,
    QSizePolicy,
    QVBoxLayout,
    QWidget,
)

from app import data
from app.background import run_in_background

# Marked here, translated where shown (context "HandChoice").
AFFECTED_CHOICES = (("left", QT_TRANSLATE_NOOP("HandChoice", "&Left")),
                    ("right", QT_TRANSLATE_NOOP("HandChoice", "R&ight")),
                    ("unknown", QT_TRANSLATE_NOOP("HandChoice", "Not &known")))
EXERCISE_CHOICES = (("left", QT_TRANSLATE_NOOP("HandChoice", "Le&ft hand")),
                    ("right", QT_TRANSLATE_NOOP("HandChoice", "Ri&ght hand")))


GLOVE_HINT = QT_TRANSLATE_NOOP("HandChoice", "Put the glove on that hand.")
NORM_HINT = QT_TRANSLATE_NOOP("HandChoice", "The other hand is the norm.")


def _tr(text: str) -> str:
    return QCoreApplication.translate("HandChoice", text)


def exercise_words(side: str, affected: str) -> str:
    """A hand's button text: ``"Left hand (affected)"``, ``"Right hand (the other)"``, or just the hand when
    the affected side is not known (mnemonics kept)."""
    text = _tr(dict(EXERCISE_CHOICES)[side])
    if affected not in ("left", "right"):
        return text
    if side == affected:
        return QCoreApplication.translate("HandChoice", "{hand} (affected)").format(hand=text)
    return QCoreApplication.translate("HandChoice", "{hand} (the other)").format(hand=text)


class HandChoice(QGroupBox):
    """The two choices; :attr:`changed` ``(affected, exercise)`` when either changes by the user or
    :meth:`set_affected`."""

    changed = Signal(str, str)
    affected_chosen = Signal(str)  # the user chose the affected side (to be stored on the patient)

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        self.setTitle(self.tr("3. Which hand?"))
        self.setObjectName("hand_choice")
        self.affected_buttons: dict[str, QRadioButton] = {}
        self.exercise_buttons: dict[str, QRadioButton] = {}
        self.affected_group = QButtonGroup(self)
        self.exercise_group = QButtonGroup(self)
        affected_row = QHBoxLayout()
        for side, text in AFFECTED_CHOICES:
            b = QRadioButton(_tr(text))
            b.setAccessibleName({"left": self.tr("stroke affected: left"), "right": self.tr("stroke affected: right"),
                                 "unknown": self.tr("stroke affected: unknown")}[side])
            b.setMinimumHeight(32)  # large targets for a weak hand
            self.affected_group.addButton(b)
            self.affected_buttons[side] = b
            affected_row.addWidget(b)
        affected_row.addStretch(1)
        exercise_box = QVBoxLayout()  # one answer a row: each says its role in words
        exercise_box.setSpacing(2)
        for side, _text in EXERCISE_CHOICES:
            b = QRadioButton()
            b.setAccessibleName(self.tr("exercise the left hand") if side == "left"
                                else self.tr("exercise the right hand"))
            b.setMinimumHeight(32)
            self.exercise_group.addButton(b)
            self.exercise_buttons[side] = b
            exercise_box.addWidget(b)
        self.affected_buttons["unknown"].setChecked(True)
        self.exercise_buttons["right"].setChecked(True)
        for side, b in self.affected_buttons.items():  # connected once both groups have a choice
            b.toggled.connect(lambda on, s=side: on and self._affected_toggled(s))
        for b in self.exercise_buttons.values():
            b.toggled.connect(lambda on: on and self._exercise_toggled())
        self.message = QLabel("")
        self.message.setWordWrap(True)
        self.message.setVisible(False)  # only when there is something to say
        self.hint = QLabel("")
        self.hint.setWordWrap(True)
        # One row per question, its answers beside it; the hint under both.
        grid = QGridLayout()
        grid.addWidget(QLabel(self.tr("Stroke affected:")), 0, 0)
        grid.addLayout(affected_row, 0, 1)
        today = QLabel(self.tr("Exercising today:"))
        today.setAlignment(Qt.AlignmentFlag.AlignLeft | Qt.AlignmentFlag.AlignTop)
        grid.addWidget(today, 1, 0)
        grid.addLayout(exercise_box, 1, 1)
        grid.setColumnStretch(1, 1)
        grid.setVerticalSpacing(2)  # the answers are 32 px targets already; the box must fit under the glove
        layout = QVBoxLayout(self)
        layout.setSpacing(2)
        layout.addLayout(grid)
        layout.addWidget(self.hint)
        layout.addWidget(self.message)
        self.setSizePolicy(QSizePolicy.Policy.Preferred, QSizePolicy.Policy.Fixed)  # never squeezed into overlap
        self._ctx = None
        self._wanted: tuple[int, str] | None = None  # the affected side to store, and the one being stored
        self._writing: tuple[int, str] | None = None
        self._user_chose = False  # since the patient's recorded side was asked for
        self._words()

    @property
    def affected(self) -> str:
        return next(s for s, b in self.affected_buttons.items() if b.isChecked())

    @property
    def exercise(self) -> str:
        return next(s for s, b in self.exercise_buttons.items() if b.isChecked())

    def set_affected(self, side: str) -> None:
        """Show the patient's recorded affected side; today's hand becomes the affected hand (when known)."""
        for b in list(self.affected_buttons.values()) + list(self.exercise_buttons.values()):
            b.blockSignals(True)
        self.affected_buttons.get(side, self.affected_buttons["unknown"]).setChecked(True)
        if side in self.exercise_buttons:
            self.exercise_buttons[side].setChecked(True)
        for b in list(self.affected_buttons.values()) + list(self.exercise_buttons.values()):
            b.blockSignals(False)
        self._emit()

    def bind(self, ctx) -> None:
        """Follow ``ctx`` (an :class:`~app.context.AppContext`): the chosen patient's recorded affected side
        is shown, a side the user chooses is stored on the patient, and ``ctx.set_hands`` follows the choice."""
        self._ctx = ctx
        ctx.patient_changed.connect(self._patient_changed)
        self.changed.connect(ctx.set_hands)
        self.affected_chosen.connect(self._store_affected)
        self.changed.emit(self.affected, self.exercise)

    def _patient_changed(self, patient_id, _name: str) -> None:
        if patient_id is None:
            return
        self._user_chose = False

        def recorded(side: str, pid=int(patient_id)) -> None:
            # A choice the user made while the database was asked, or another patient chosen since, wins.
            if not self._user_chose and self._ctx.patient_id == pid:
                self.set_affected(side)

        run_in_background(lambda: data.affected_hand(self._ctx.db_path, int(patient_id)), recorded,
                          self._failed, context=self)

    def _store_affected(self, side: str) -> None:
        pid = self._ctx.patient_id
        if pid is None:
            self.message.setText(self.tr("Choose the patient first: the affected hand is recorded for them."))
            self.message.setVisible(True)
            return
        # One write at a time, the latest choice last: two quick choices must not land in the wrong order.
        self._wanted = (int(pid), side)
        if self._writing is None:
            self._write_next()

    def _write_next(self) -> None:
        pid, side = self._writing = self._wanted
        run_in_background(lambda: data.set_affected_hand(self._ctx.db_path, pid, side), self._written,
                          self._write_failed, context=self)

    def _written(self, _side: str) -> None:
        done, self._writing = self._writing, None
        if self._wanted != done:
            self._write_next()
        else:
            self.message.setVisible(False)

    def _write_failed(self, message: str) -> None:
        self._writing = None
        self._failed(message)

    def _failed(self, message: str) -> None:
        self.message.setText(f"✖ {message}")
        self.message.setVisible(True)

    def _affected_toggled(self, side: str) -> None:
        self._user_chose = True
        if side in self.exercise_buttons:
            self.exercise_buttons[side].blockSignals(True)
            self.exercise_buttons[side].setChecked(True)
            self.exercise_buttons[side].blockSignals(False)
        self.affected_chosen.emit(side)
        self._emit()

    def _exercise_toggled(self) -> None:
        self._user_chose = True
        self._emit()

    def _words(self) -> None:
        for side, b in self.exercise_buttons.items():
            b.setText(exercise_words(side, self.affected))
        self.hint.setText(_tr(GLOVE_HINT) + (" " + _tr(NORM_HINT) if self.affected in ("left", "right") else ""))

    def _emit(self) -> None:
        self._words()
        self.changed.emit(self.affected, self.exercise)
