"""The therapist's program editor: a patient's home program (exercises with sets and repetitions, optional
targets, sessions a day, days a week, start and end, notes), and their adherence per week.

A modal dialog opened from the start view (:class:`app.widgets.todays_plan.TodaysPlan`). It opens on the
patient's latest program, to change; saving stores a **new** program that replaces it from its start date
(``docs/programs.md``), the old one stays in the history. Every control is reachable with Tab and has an
Alt shortcut; Enter saves, Escape cancels. Wrong input is said in words above the buttons, nothing is saved.
"""

from __future__ import annotations

import math
from datetime import date
from typing import Callable

from PySide6.QtCore import QCoreApplication, QDate
from PySide6.QtWidgets import (
    QCheckBox,
    QDateEdit,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QLabel,
    QLineEdit,
    QPlainTextEdit,
    QSpinBox,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from app.background import run_in_background
from app.context import AppContext
from app.i18n import date_edit_format, short_date
from app.program_data import ProgramState, program_state, save_program
from app.widgets.adherence_table import AdherenceTable
from assessment.programs import Exercise, Program
from assessment.programs.model import (
    DAYS_PER_WEEK_RANGE,
    PER_DAY_RANGE,
    REPETITIONS_RANGE,
    SETS_RANGE,
    TAM_TARGET_RANGE_DEG,
)
from assessment.protocols import load_protocol, protocol_names
from assessment.translations import translate_message

# Large controls: the dialog is used at a desk, perhaps by a therapist beside the patient.
STYLE = "QSpinBox, QDateEdit, QLineEdit, QCheckBox { min-height: 40px; } QPlainTextEdit { min-height: 80px; }"


def _qdate(d: date) -> QDate:
    return QDate(d.year, d.month, d.day)


def _date(q: QDate) -> date:
    return date(q.year(), q.month(), q.day())


class ExerciseRow:
    """One protocol's controls: chosen or not, sets, repetitions, and its two optional targets."""

    def __init__(self, grid: QGridLayout, row: int, protocol: str, number: int):
        self.protocol = protocol
        title = QCoreApplication.translate("protocols", load_protocol(protocol).title)
        self.chosen = QCheckBox(f"&{number}  {title}")
        self.sets = QSpinBox()
        self.sets.setRange(*SETS_RANGE)
        self.reps = QSpinBox()
        self.reps.setRange(*REPETITIONS_RANGE)
        self.reps.setValue(10)
        self.tam = QSpinBox()  # 0: no target (shown in words)
        self.tam.setRange(0, int(TAM_TARGET_RANGE_DEG[1]))
        self.tam.setSpecialValueText(QCoreApplication.translate("ProgramEditor", "no target"))
        self.tam.setSuffix(" °")
        self.success = QSpinBox()
        self.success.setRange(0, 100)
        self.success.setSpecialValueText(QCoreApplication.translate("ProgramEditor", "no target"))
        self.success.setSuffix(" %")
        for w, what in ((self.sets, QCoreApplication.translate("ProgramEditor", "sets")),
                        (self.reps, QCoreApplication.translate("ProgramEditor", "repetitions a set")),
                        (self.tam, QCoreApplication.translate("ProgramEditor", "TAM target, degrees")),
                        (self.success, QCoreApplication.translate("ProgramEditor", "success target, percent"))):
            w.setAccessibleName(f"{title}: {what}")
        for col, w in enumerate((self.chosen, self.sets, self.reps, self.tam, self.success)):
            grid.addWidget(w, row, col)
        self.chosen.toggled.connect(self._enable)
        self._enable(False)

    def _enable(self, on: bool) -> None:
        for w in (self.sets, self.reps, self.tam, self.success):
            w.setEnabled(on)

    def widgets(self) -> tuple[QWidget, ...]:
        return self.chosen, self.sets, self.reps, self.tam, self.success

    def show(self, exercise: Exercise | None) -> None:
        self.chosen.setChecked(exercise is not None)
        if exercise is None:
            return
        self.sets.setValue(exercise.sets)
        self.reps.setValue(exercise.repetitions)
        self.tam.setValue(0 if exercise.target_tam_rad is None else round(math.degrees(exercise.target_tam_rad)))
        self.success.setValue(0 if exercise.target_success_rate is None else
                              round(100 * exercise.target_success_rate))

    def exercise(self) -> Exercise | None:
        """The exercise as set (None when not chosen); ``ValueError`` with a plain message."""
        if not self.chosen.isChecked():
            return None
        tam = self.tam.value()
        if 0 < tam < TAM_TARGET_RANGE_DEG[0]:
            raise ValueError(QCoreApplication.translate("ProgramEditor", "a TAM target must be at least {deg}°").format(
                deg=f"{TAM_TARGET_RANGE_DEG[0]:g}"))
        return Exercise(self.protocol, self.reps.value(), self.sets.value(),
                        target_tam_rad=math.radians(tam) if tam else None,
                        target_success_rate=self.success.value() / 100 if self.success.value() else None)


class ProgramEditor(QDialog):
    """Set the home program of the context's patient (see the module docstring)."""

    def __init__(self, ctx: AppContext, state: ProgramState | None = None, parent: QWidget | None = None, *,
                 store: Callable[[Program], None] | None = None):
        super().__init__(parent)
        self.ctx = ctx
        # Where a saved program goes (called in a worker thread): the context's database, or the clinic server
        # and the clinic's copy (app.views.clinic_patient).
        self.store = store or (lambda program: save_program(ctx.db_path, self.patient_id, program))
        self.patient_id = ctx.patient_id
        self.state: ProgramState | None = None
        self.setWindowTitle(self.tr("Home program: {name}").format(name=ctx.patient_name))
        self.setStyleSheet(STYLE)

        box = QGroupBox(self.tr("Exercises: tick each one, then its sets and repetitions"))
        grid = QGridLayout(box)
        for col, text in enumerate((self.tr("Exercise"), self.tr("Sets"), self.tr("Repetitions\na set"),
                                    self.tr("Target TAM\n(optional)"), self.tr("Target success\n(optional)"))):
            grid.addWidget(QLabel(text), 0, col)
        self.rows = [ExerciseRow(grid, i + 1, name, i + 1) for i, name in enumerate(protocol_names())]

        self.per_day = QSpinBox()
        self.per_day.setRange(*PER_DAY_RANGE)
        self.per_day.setValue(2)
        self.days = QSpinBox()
        self.days.setRange(*DAYS_PER_WEEK_RANGE)
        self.days.setValue(5)
        self.start = QDateEdit()
        self.start.setCalendarPopup(True)
        self.start.setDisplayFormat(date_edit_format())  # the locale's, with a four-digit year
        self.has_end = QCheckBox(self.tr("&Ends on:"))
        self.end = QDateEdit()
        self.end.setCalendarPopup(True)
        self.end.setDisplayFormat(date_edit_format())
        self.end.setEnabled(False)
        self.has_end.toggled.connect(self.end.setEnabled)
        self.notes = QPlainTextEdit()
        self.notes.setTabChangesFocus(True)  # Tab leaves the notes: the dialog stays keyboard operable
        self.notes.setAccessibleName(self.tr("notes for the patient"))
        self.author = QLineEdit()
        self.author.setAccessibleName(self.tr("who sets the program"))
        form = QFormLayout()
        for label, w in ((self.tr("Sessions of each exercise a &day:"), self.per_day),
                         (self.tr("Days a &week:"), self.days), (self.tr("&Starts on:"), self.start),
                         (self.has_end, self.end), (self.tr("&Notes for the patient:"), self.notes),
                         (self.tr("Set &by:"), self.author)):
            if isinstance(label, str):
                lab = QLabel(label)
                lab.setBuddy(w)
                form.addRow(lab, w)
            else:
                form.addRow(label, w)

        editor = QWidget()
        el = QVBoxLayout(editor)
        el.addWidget(box)
        el.addLayout(form)
        self.adherence = AdherenceTable(ctx, follow=False)
        self.tabs = QTabWidget()
        self.tabs.addTab(editor, self.tr("&Program"))
        self.tabs.addTab(self.adherence, self.tr("&Adherence"))
        self.message = QLabel(self.tr("Reading the patient's program…"))
        self.message.setWordWrap(True)
        self.buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Save | QDialogButtonBox.StandardButton.Cancel)
        self.save_button = self.buttons.button(QDialogButtonBox.StandardButton.Save)
        self.save_button.setText(self.tr("Save the pro&gram"))
        self.save_button.setDefault(True)
        self.save_button.setEnabled(False)
        self.buttons.accepted.connect(self.save)
        self.buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(self.tabs, 1)
        layout.addWidget(self.message)
        layout.addWidget(self.buttons)
        order = [w for r in self.rows for w in r.widgets()] + [self.per_day, self.days, self.start, self.has_end,
                                                                self.end, self.notes, self.author]
        for a, b in zip(order, order[1:]):
            self.setTabOrder(a, b)
        self.rows[0].chosen.setFocus()
        if state is not None:
            self.show_state(state)
        run_in_background(lambda: program_state(ctx.db_path, self.patient_id), self.show_state,
                          lambda m: self.message.setText("✖ " + self.tr("Cannot read the program: {reason}").format(
                              reason=m)), context=self)

    def show_state(self, state: ProgramState) -> None:
        """Fill the editor from the patient's latest program (once), and the adherence tab."""
        first = self.state is None
        self.state = state
        self.adherence.show_state(state)
        self.start.setMinimumDate(_qdate(state.today))
        self.end.setMinimumDate(_qdate(state.today))
        self.save_button.setEnabled(True)
        if not first:
            return
        latest = state.latest
        self.message.setText(self.tr("No program yet: choose the exercises.") if latest is None else
                             self.tr("Changing the program set on {date}: saving sets a new one from its start date; "
                                     "the old one stays in the history.").format(date=latest.created_utc[:10]))
        self.start.setDate(_qdate(max(state.today, latest.start) if latest else state.today))
        if latest is None:
            return
        for row in self.rows:
            row.show(latest.exercise(row.protocol))
        self.per_day.setValue(latest.sessions_per_day)
        self.days.setValue(latest.days_per_week)
        self.has_end.setChecked(latest.end is not None and latest.end >= state.today)
        if latest.end is not None and latest.end >= state.today:
            self.end.setDate(_qdate(latest.end))
        self.notes.setPlainText(latest.notes)
        self.author.setText(latest.author)

    def program(self) -> Program:
        """The program as entered; ``ValueError`` with a message for the therapist."""
        exercises = tuple(e for e in (r.exercise() for r in self.rows) if e is not None)
        if not exercises:
            raise ValueError(self.tr("Tick at least one exercise."))
        start = _date(self.start.date())
        if self.state is not None and start < self.state.today:
            raise ValueError(self.tr("The program cannot start before today ({date}).").format(
                date=short_date(self.state.today)))
        return Program(exercises, sessions_per_day=self.per_day.value(), days_per_week=self.days.value(),
                       start=start, end=_date(self.end.date()) if self.has_end.isChecked() else None,
                       notes=self.notes.toPlainText().strip(), author=self.author.text().strip())

    def save(self) -> None:
        try:
            program = self.program()
        except ValueError as exc:
            self.message.setText(f"✖ {translate_message(str(exc), ('programs',))}")
            return
        self.save_button.setEnabled(False)
        self.message.setText(self.tr("Saving…"))

        def done(_result) -> None:
            self.ctx.data_changed.emit()
            self.accept()

        def failed(message: str) -> None:
            self.save_button.setEnabled(True)
            self.message.setText("✖ " + self.tr("The program was not saved: {reason}").format(reason=message))

        run_in_background(lambda: self.store(program), done, failed, context=self)
