"""The weekly goal and streak on the patient's start view, beside its heading, in one short line ("This week
3 of 5 days (✔Mo ✔Tu ✔Th) · streak 2 days, 1 week"), and in full sentences (the goal and where it comes from,
every day's mark, the streaks) in its tooltip and accessible description: the start view has no height to
spare at 1280 x 800, so the goal takes the room beside the heading rather than a band of its own.

The figures are :func:`assessment.programs.goal.patient_goal`'s (from the home program when one is in force,
else a default goal; computed from the stored sessions in the patient's own calendar). Days are a shape and
a word (✔ done, ○ not yet), never a colour alone. Read in a background job whenever the patient changes,
sessions are written, or the day changes.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import Qt, QTimer
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QLabel, QVBoxLayout, QWidget

from app.background import run_in_background
from app.context import AppContext


def load_goal(db_path: Path, patient_id: int):
    """The patient's :class:`~assessment.programs.goal.GoalStatus` now (a background job: its own connection)."""
    from assessment.programs.goal import patient_goal
    from assessment.storage import Database

    with Database.open(db_path) as db:
        return patient_goal(db, patient_id)


PT = 16  # the patients' smallest size (app.style): one line beside the 20 pt heading


class WeeklyGoal(QWidget):
    """The chosen patient's weekly goal, this week's days and the streak."""

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.ctx = ctx
        self.status = None
        self.goal_label = QLabel("")
        self.goal_label.setAccessibleName(self.tr("weekly goal"))
        font = QFont(self.goal_label.font())
        font.setPointSize(PT)
        self.goal_label.setFont(font)
        self.goal_label.setStyleSheet(f"font-size: {PT}pt;")  # over the patient view's 18 pt
        self.goal_label.setWordWrap(True)  # two lines beside the heading rather than wider than the page
        self.goal_label.setAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.setSpacing(0)
        layout.addWidget(self.goal_label)
        ctx.patient_changed.connect(lambda *_: self.reload())
        ctx.data_changed.connect(self.reload)
        self.day_timer = QTimer(self)  # a new day (the patient's midnight) changes today's mark
        self.day_timer.setInterval(60_000)
        self.day_timer.timeout.connect(self._reload_on_new_day)
        self.day_timer.start()
        self.reload()

    def reload(self) -> None:
        pid = self.ctx.patient_id
        if pid is None:
            self.show_status(None)
            return
        run_in_background(lambda: load_goal(self.ctx.db_path, pid), self.show_status,
                          lambda m: self.goal_label.setText(
                              "✖ " + self.tr("Cannot read your week: {error}").format(error=m)), context=self)

    def _reload_on_new_day(self) -> None:
        from assessment.programs.calendar import today

        if self.status is not None and self.status.today != today(self.status.zone_name):
            self.reload()

    def show_status(self, status) -> None:
        self.status = status
        if status is None:
            self.goal_label.setText("")
            self.setToolTip("")
            return
        self.goal_label.setText(status.short_line())
        words = " ".join(line.rstrip(".") + "." for line in status.lines())
        self.setToolTip(words)
        self.setAccessibleDescription(words)
