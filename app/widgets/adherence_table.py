"""Adherence per week for the therapist: sessions done of those prescribed, week by week, and the programs
set (the progress view's Adherence tab and the program editor). Figures from :mod:`assessment.programs`."""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHeaderView,
    QLabel,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from app.background import run_in_background
from app.context import AppContext
from app.i18n import short_date
from app.program_data import ProgramState, program_state
from assessment.programs import format_rate
from assessment.programs.report import exercises_text

WEEK_COLUMNS = (QT_TRANSLATE_NOOP("AdherenceTable", "Week of\n(Monday)"),
                QT_TRANSLATE_NOOP("AdherenceTable", "Sessions done /\nprescribed"),
                QT_TRANSLATE_NOOP("AdherenceTable", "Adherence"),
                QT_TRANSLATE_NOOP("AdherenceTable", "Stopped early\n(not counted)"),
                QT_TRANSLATE_NOOP("AdherenceTable", "Note"))


class AdherenceTable(QWidget):
    """The weekly adherence of the chosen patient, with the program in force above it; reloads itself when
    the patient changes or sessions are written."""

    def __init__(self, ctx: AppContext, parent: QWidget | None = None, *, follow: bool = True):
        super().__init__(parent)
        self.ctx = ctx
        self.summary = QLabel("")
        self.summary.setWordWrap(True)
        self.table = QTableWidget(0, len(WEEK_COLUMNS))
        self.table.setHorizontalHeaderLabels([self.tr(c) for c in WEEK_COLUMNS])
        self.table.setAccessibleName(self.tr("adherence per week"))
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.rule = QLabel(self.tr("A session counts when it ran the prescribed exercise to its end with at least the "
                           "prescribed sets × repetitions, in each of which the glove measured a movement; each "
                           "day counts at most its sessions, each week at most its days. Weeks run Monday to "
                           "Sunday in the patient's calendar."))
        self.rule.setWordWrap(True)
        layout = QVBoxLayout(self)
        layout.addWidget(self.summary)
        layout.addWidget(self.table, 1)
        layout.addWidget(self.rule)
        if follow:
            ctx.patient_changed.connect(lambda *_: self.reload())
            ctx.data_changed.connect(self.reload)
            self.reload()

    def reload(self) -> None:
        pid = self.ctx.patient_id
        if pid is None:
            self.show_state(None)
            return
        run_in_background(lambda: program_state(self.ctx.db_path, pid), self.show_state,
                          lambda m: self.summary.setText("✖ " + self.tr("Cannot read the program: {reason}").format(
                              reason=m)), context=self)

    def show_state(self, state: ProgramState | None) -> None:
        self.table.setRowCount(0)
        if state is None or not state.programs:
            self.summary.setText(self.tr("No home program set for this patient."))
            return
        current = state.plan.program if state.plan is not None else None
        self.summary.setText(self.tr("No program in force today.") if current is None else
                             self.tr("Program in force since {start}: {exercises}; {per_day} a day, {days} days a "
                                     "week.").format(start=short_date(current.start),
                                                     exercises=exercises_text(current),
                                                     per_day=current.sessions_per_day, days=current.days_per_week)
                             + "".join(f"\n{c.text(short_date)}." for c in state.targets))
        for w in reversed(state.weeks):  # newest first
            notes = [] if w.final else [self.tr("this week, so far")]
            if w.revised:
                notes.append(self.tr("revised: the earlier figure is kept"))
            row = self.table.rowCount()
            self.table.insertRow(row)
            for col, text in enumerate((short_date(w.week_start), f"{w.sessions_done} / {w.sessions_prescribed}",
                                        format_rate(w.rate), str(w.sessions_partial), "; ".join(notes))):
                self.table.setItem(row, col, QTableWidgetItem(text))

    def rows(self) -> list[list[str]]:
        """The table's text, row by row (for tests and screen readers' summaries)."""
        return [[self.table.item(r, c).text() for c in range(self.table.columnCount())]
                for r in range(self.table.rowCount())]
