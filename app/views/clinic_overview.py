"""The therapist's clinic view (``glove-rehab clinic`` with no action): every assigned patient with the last
session, this week's sessions and adherence, the TAM and its trend, and the flags, read from the clinic
server (:func:`assessment.clinic.overview.overview` on the therapist's own login, so the server's row-level
security decides what is shown).

Everything is said in words (the trend as "falling 3.1 % of norm a week", the flags as "declining",
"missed sessions", "data quality"), never by colour alone; the table is read with the keyboard (arrows move
between patients, Enter or Alt+O opens the chosen patient, F5 or Alt+R reloads) and its text is large.
Loading runs in the background, so the window never waits on the network; a refused or unreachable server
is said in the status line.
"""

from __future__ import annotations

import math
from datetime import datetime
from typing import Callable

from PySide6.QtCore import Qt
from PySide6.QtGui import QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QAbstractItemView,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from app.background import run_in_background

COLUMNS = ("Patient", "Last session", "Sessions\nthis week", "Adherence\nthis week", "TAM, last 7 days\n(% of norm)",
           "TAM trend,\nlast 4 weeks", "Needs attention")
# A TAM slope within this (percent of norm per week) is said as steady: the day-to-day noise of the figure.
STEADY_PERCENT_PER_WEEK = 0.5


def last_session_text(row: dict) -> str:
    """When the last session was, in words: "2026-12-14 09:30 UTC (1 day ago)" or "never"."""
    last = row["last_session_utc"]
    if last is None:
        return "never"
    when = datetime.fromisoformat(last)
    days = (datetime.fromisoformat(row["as_of_utc"]) - when).days
    ago = "today" if days <= 0 else "1 day ago" if days == 1 else f"{days} days ago"
    return f"{when:%Y-%m-%d %H:%M} UTC ({ago})"


def adherence_text(row: dict) -> str:
    """Sessions done of those prescribed this week: "3 of 4 (75 %)", or "no program"."""
    if row["adherence_this_week"] is None:
        return "no program"
    return (f"{row['program_sessions_done']} of {row['program_sessions_prescribed']} "
            f"({100 * row['adherence_this_week']:.0f} %)")


def trend_text(row: dict) -> str:
    """The TAM slope in words: "rising 1.2 % of norm a week", "steady", or "too few sessions"."""
    slope = row["tam_trend_percent_per_week"]
    if slope is None or not math.isfinite(slope):
        return "too few sessions"
    if abs(slope) < STEADY_PERCENT_PER_WEEK:
        return "steady"
    return f"{'rising' if slope > 0 else 'falling'} {abs(slope):.1f} % of norm a week"


def row_texts(row: dict) -> tuple[str, ...]:
    """The texts of one patient's row in :data:`COLUMNS` order."""
    tam = row["tam_recent_percent"]
    return (f"{row['code']}  {row['name']}", last_session_text(row), str(row["sessions_this_week"]),
            adherence_text(row), "no figure" if tam is None else f"{tam:.0f}", trend_text(row),
            ", ".join(row["flags"]) or "nothing")


class ClinicOverviewView(QWidget):
    """The therapist's patients from the clinic server.

    Parameters
    ----------
    load : callable
        Returns the overview rows (:func:`assessment.clinic.overview.overview`); run in a worker thread, so
        it opens its own connection. An exception's message is shown in the status line.
    open_patient : callable, optional
        Opens a patient's row (its dict from ``load``): the patient's own window
        (:class:`app.views.clinic_patient.ClinicPatientWindow`). None: the view only lists.
    """

    def __init__(self, load: Callable[[], list[dict]], parent: QWidget | None = None, *,
                 open_patient: Callable[[dict], None] | None = None):
        super().__init__(parent)
        self.load = load
        self.open_patient = open_patient
        self.rows: list[dict] = []
        self.setWindowTitle("Glove Rehab: clinic overview")
        heading = QLabel("Your patients")
        heading.setObjectName("heading")
        self.status = QLabel("Loading…")
        self.status.setWordWrap(True)
        self.status.setAccessibleName("clinic overview status")
        self.table = QTableWidget(0, len(COLUMNS))
        self.table.setHorizontalHeaderLabels(COLUMNS)
        self.table.setAccessibleName("assigned patients")
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.open_button = QPushButton("&Open the patient")
        self.open_button.setToolTip("The chosen patient's progress, report and home program (Enter)")
        self.open_button.setEnabled(False)
        self.open_button.setVisible(open_patient is not None)
        self.open_button.clicked.connect(self.open_selected)
        # Enter on a row, or a double click: the item view's own "activated".
        self.table.activated.connect(lambda _index: self.open_selected())
        self.reload_button = QPushButton("&Reload")
        self.reload_button.setToolTip("Read the patients again from the clinic server (F5)")
        self.reload_button.clicked.connect(self.reload)
        # In this view and its children, so it also works where the view sits in a bigger window.
        QShortcut(QKeySequence("F5"), self, activated=self.reload,
                  context=Qt.ShortcutContext.WidgetWithChildrenShortcut)
        top = QHBoxLayout()
        top.addWidget(heading, 1)
        top.addWidget(self.open_button)
        top.addWidget(self.reload_button)
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addWidget(self.status)
        layout.addWidget(self.table, 1)
        self.setTabOrder(self.table, self.open_button)
        self.setTabOrder(self.open_button, self.reload_button)

    def reload(self) -> None:
        """Read the overview again (in the background)."""
        self.reload_button.setEnabled(False)
        self.status.setText("Loading from the clinic server…")
        run_in_background(self.load, self.show_rows, self.show_error, context=self)

    def show_rows(self, rows: list[dict]) -> None:
        self.reload_button.setEnabled(True)
        self.rows = list(rows)
        self.table.setRowCount(0)
        for r in self.rows:
            i = self.table.rowCount()
            self.table.insertRow(i)
            for col, text in enumerate(row_texts(r)):
                self.table.setItem(i, col, QTableWidgetItem(text))
        attention = sum(1 for r in self.rows if r["flags"])
        as_of = self.rows[0]["as_of_utc"][:16].replace("T", " ") + " UTC" if self.rows else "now"
        self.status.setText(f"{len(self.rows)} patient{'s' if len(self.rows) != 1 else ''}, "
                            f"{attention} needing attention; as of {as_of}." if self.rows else
                            "No patients are assigned to you on this clinic server.")
        self.open_button.setEnabled(bool(self.rows))
        if self.rows:
            self.table.selectRow(0)
            self.table.setFocus()

    def open_selected(self) -> None:
        """Open the chosen patient (nothing when the view only lists, or no row is chosen)."""
        row = self.table.currentRow()
        if self.open_patient is not None and 0 <= row < len(self.rows):
            self.open_patient(self.rows[row])

    def show_error(self, message: str) -> None:
        self.reload_button.setEnabled(True)
        self.status.setText(f"✖ Cannot read the clinic server: {message}")
