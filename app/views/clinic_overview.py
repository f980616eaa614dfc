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

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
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
from app.i18n import number, short_date

# Marked and translated in context "ClinicOverviewView" (the module's functions have no ``self.tr``).
translate = QCoreApplication.translate

COLUMNS = (QT_TRANSLATE_NOOP("ClinicOverviewView", "Patient"), QT_TRANSLATE_NOOP("ClinicOverviewView", "Last session"),
           QT_TRANSLATE_NOOP("ClinicOverviewView", "Sessions\nthis week"),
           QT_TRANSLATE_NOOP("ClinicOverviewView", "Adherence\nthis week"),
           QT_TRANSLATE_NOOP("ClinicOverviewView", "TAM, last 7 days\n(% of norm)"),
           QT_TRANSLATE_NOOP("ClinicOverviewView", "TAM trend,\nlast 4 weeks"),
           QT_TRANSLATE_NOOP("ClinicOverviewView", "Needs attention"))
# The server's flags (assessment.clinic.overview.flags), in words of the window's language.
FLAG_WORDS = {"declining": QT_TRANSLATE_NOOP("ClinicOverviewView", "declining"),
              "missed sessions": QT_TRANSLATE_NOOP("ClinicOverviewView", "missed sessions"),
              "data quality": QT_TRANSLATE_NOOP("ClinicOverviewView", "data quality")}
# A TAM slope within this (percent of norm per week) is said as steady: the day-to-day noise of the figure.
STEADY_PERCENT_PER_WEEK = 0.5


def last_session_text(row: dict) -> str:
    """When the last session was, in words: "2026-12-14 09:30 UTC (1 day ago)" or "never"."""
    last = row["last_session_utc"]
    if last is None:
        return translate("ClinicOverviewView", "never")
    when = datetime.fromisoformat(last)
    days = (datetime.fromisoformat(row["as_of_utc"]) - when).days
    ago = (translate("ClinicOverviewView", "today") if days <= 0 else translate("ClinicOverviewView", "1 day ago")
           if days == 1 else translate("ClinicOverviewView", "{n} days ago").format(n=days))
    return f"{short_date(when)} {when:%H:%M} UTC ({ago})"


def adherence_text(row: dict) -> str:
    """Sessions done of those prescribed this week: "3 of 4 (75 %)", or "no program"."""
    if row["adherence_this_week"] is None:
        return translate("ClinicOverviewView", "no program")
    return (translate("ClinicOverviewView", "{done} of {prescribed}").format(
        done=row["program_sessions_done"], prescribed=row["program_sessions_prescribed"])
            + f" ({number(100 * row['adherence_this_week'], 0)} %)")


def trend_text(row: dict) -> str:
    """The TAM slope in words: "rising 1.2 % of norm a week", "steady", or "too few sessions"."""
    slope = row["tam_trend_percent_per_week"]
    if slope is None or not math.isfinite(slope):
        return translate("ClinicOverviewView", "too few sessions")
    if abs(slope) < STEADY_PERCENT_PER_WEEK:
        return translate("ClinicOverviewView", "steady")
    if slope > 0:
        return translate("ClinicOverviewView", "rising {percent} % of norm a week").format(percent=number(slope, 1))
    return translate("ClinicOverviewView", "falling {percent} % of norm a week").format(percent=number(-slope, 1))


def row_texts(row: dict) -> tuple[str, ...]:
    """The texts of one patient's row in :data:`COLUMNS` order."""
    tam = row["tam_recent_percent"]
    return (f"{row['code']}  {row['name']}", last_session_text(row), str(row["sessions_this_week"]),
            adherence_text(row), translate("ClinicOverviewView", "no figure") if tam is None else number(tam, 0),
            trend_text(row), ", ".join(translate("ClinicOverviewView", FLAG_WORDS.get(f, f)) for f in row["flags"])
            or translate("ClinicOverviewView", "nothing"))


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
        self.setWindowTitle(self.tr("Glove Rehab: clinic overview"))
        heading = QLabel(self.tr("Your patients"))
        heading.setObjectName("heading")
        self.status = QLabel(self.tr("Loading…"))
        self.status.setWordWrap(True)
        self.status.setAccessibleName(self.tr("clinic overview status"))
        self.table = QTableWidget(0, len(COLUMNS))
        self.table.setHorizontalHeaderLabels([translate("ClinicOverviewView", c) for c in COLUMNS])
        self.table.setAccessibleName(self.tr("assigned patients"))
        self.table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QAbstractItemView.SelectionMode.SingleSelection)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        self.open_button = QPushButton(self.tr("&Open the patient"))
        self.open_button.setToolTip(self.tr("The chosen patient's progress, report and home program (Enter)"))
        self.open_button.setEnabled(False)
        self.open_button.setVisible(open_patient is not None)
        self.open_button.clicked.connect(self.open_selected)
        # Enter on a row, or a double click: the item view's own "activated".
        self.table.activated.connect(lambda _index: self.open_selected())
        self.reload_button = QPushButton(self.tr("&Reload"))
        self.reload_button.setToolTip(self.tr("Read the patients again from the clinic server (F5)"))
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
        self.status.setText(self.tr("Loading from the clinic server…"))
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
        if self.rows:
            when = datetime.fromisoformat(self.rows[0]["as_of_utc"])
            as_of = f"{short_date(when)} {when:%H:%M} UTC"  # the locale's date, as the rows write theirs
            patients = (self.tr("1 patient") if len(self.rows) == 1
                        else self.tr("{n} patients").format(n=len(self.rows)))
            self.status.setText(self.tr("{patients}, {n} needing attention; as of {when}.").format(
                patients=patients, n=attention, when=as_of))
        else:
            self.status.setText(self.tr("No patients are assigned to you on this clinic server."))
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
        self.status.setText("✖ " + self.tr("Cannot read the clinic server: {reason}").format(reason=message))
