"""The question for a glove that cannot say which hand it is for: which hand is wearing the glove.

Two large buttons in words ("Left hand", "Right hand"), keyboard operable (mnemonics, Tab, Space), shown in
the session view when the glove's hello does not carry its side (wire protocol v1). :attr:`answered` carries
``'left'`` or ``'right'``; the session view then checks the answer against today's hand and starts again.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Signal
from PySide6.QtWidgets import QFrame, QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

QUESTION = QT_TRANSLATE_NOOP("WhichHand", "This glove does not say which hand it is for. Which hand is wearing the "
                             "glove?")


class WhichHand(QFrame):
    """The question with its two answers; hidden until :meth:`ask`."""

    answered = Signal(str)

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        self.setObjectName("which_hand")
        self.setFrameShape(QFrame.Shape.StyledPanel)
        self.label = QLabel(QCoreApplication.translate("WhichHand", QUESTION))
        self.label.setWordWrap(True)
        self.label.setAccessibleName(self.tr("which hand question"))
        self.buttons = {}
        row = QHBoxLayout()
        for side, text, name in (("left", self.tr("&Left hand"), self.tr("the left hand is wearing the glove")),
                                 ("right", self.tr("&Right hand"), self.tr("the right hand is wearing the glove"))):
            b = QPushButton(text)
            b.setMinimumHeight(48)  # a large target
            b.setAccessibleName(name)
            b.clicked.connect(lambda _checked=False, s=side: self._answer(s))
            self.buttons[side] = b
            row.addWidget(b)
        layout = QVBoxLayout(self)
        layout.addWidget(self.label)
        layout.addLayout(row)
        self.setVisible(False)

    def ask(self) -> None:
        """Show the question, the keyboard focus on its first answer."""
        self.setVisible(True)
        self.buttons["left"].setFocus()

    def _answer(self, side: str) -> None:
        self.setVisible(False)
        self.answered.emit(side)
