"""The glove's link state, always visible: a shape, a word and a colour, plus the frames lost."""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication
from PySide6.QtWidgets import QHBoxLayout, QLabel, QWidget

from app.engine import StatusSnapshot
from app.style import MARKS


class LinkBadge(QWidget):
    """``● Glove: Connected · 0 frames lost``; :meth:`show_status` updates it from the engine's snapshot.

    ``named``: the state says it is the glove's ("Glove: Not connected"); without, only the state ("Not
    connected"), for a badge beside the Connect button in the glove's own box, where the longer German words
    would not fit on the line.
    """

    def __init__(self, parent: QWidget | None = None, named: bool = True):
        super().__init__(parent)
        self._named = named
        self.state_label = QLabel()
        self.state_label.setAccessibleName(self.tr("glove link state"))
        self.counters_label = QLabel()
        layout = QHBoxLayout(self)
        layout.setContentsMargins(4, 0, 4, 0)
        layout.addWidget(self.state_label)
        layout.addWidget(self.counters_label)
        self._shown: tuple | None = None
        self.show_status(StatusSnapshot())

    def show_status(self, snap: StatusSnapshot) -> None:
        key = (snap.link, snap.lost_frames, snap.reconnects, snap.dropped, snap.frames > 0)
        if key == self._shown:
            return
        self._shown = key
        shape, word, colour = MARKS.get(snap.link, ("?", snap.link, "#555555"))
        word = QCoreApplication.translate("marks", word)
        words = self.tr("Glove: {state}").format(state=word) if self._named else word
        self.state_label.setText(f"<span style='color:{colour}; font-weight:bold'>{shape} {words}</span>")
        self.state_label.setMinimumWidth(self.state_label.sizeHint().width())  # never cut by the status bar
        if snap.link == "closed" and snap.frames == 0:
            self.counters_label.setText("")
            return
        # Singular and plural chosen here: English, German and Spanish have just these two forms.
        parts = [self.tr("1 frame lost") if snap.lost_frames == 1
                 else self.tr("{n} frames lost").format(n=snap.lost_frames)]
        if snap.reconnects:
            parts.append(self.tr("1 reconnection") if snap.reconnects == 1
                         else self.tr("{n} reconnections").format(n=snap.reconnects))
        if snap.dropped:
            parts.append(self.tr("{n} dropped (computer too slow)").format(n=snap.dropped))
        self.counters_label.setText(" · ".join(parts))

    @property
    def text(self) -> str:
        return f"{self.state_label.text()} {self.counters_label.text()}"
