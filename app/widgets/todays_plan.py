"""Today's plan on the patient's start view: each exercise of their home program with what is done today
("Fist clench 2 x 10: 1 of 2 done"), this week's sessions, the therapist's notes, a button that sets the
exercise page to the next exercise to do (its sets and repetitions: the session then counts), and the button
that opens the program editor (:mod:`app.widgets.program_editor`).

Marks are a shape and words (✔ done, ○ to do), never a colour alone; the text is the patient's size (the
start view's style). The plan is read in a background job whenever the patient changes, sessions are
written, or the patient's day changes at midnight.
"""

from __future__ import annotations

from PySide6.QtCore import QCoreApplication, Qt, QTimer
from PySide6.QtWidgets import QGridLayout, QGroupBox, QLabel, QPushButton, QSizePolicy, QVBoxLayout, QWidget

from app.background import run_in_background
from app.context import AppContext
from app.program_data import ProgramState, program_state


def _title(title: str) -> str:
    """A protocol's title in the window's language (marked in :mod:`assessment.protocols.texts`)."""
    return QCoreApplication.translate("protocols", title)


class TodaysPlan(QGroupBox):
    """The chosen patient's plan for today."""

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.setTitle(self.tr("Today's exercises"))
        self.ctx = ctx
        self.state: ProgramState | None = None
        self.items = QLabel("")
        self.items.setWordWrap(True)
        self.items.setAccessibleName(self.tr("today's plan"))
        self.week = QLabel("")
        self.week.setWordWrap(True)
        self.week.setAccessibleName(self.tr("this week"))
        self.notes = QLabel("")
        self.notes.setWordWrap(True)
        self.next_button = QPushButton("")
        self.next_button.setObjectName("primary")
        self.next_button.setToolTip(self.tr("Opens the exercise page with this exercise, its sets and repetitions "
                                            "set (Alt+N)"))
        self.next_button.clicked.connect(self.start_next)
        self.next_button.setVisible(False)
        # Its words are what to do: never squeezed (the plan beside it wraps instead).
        self.next_button.setSizePolicy(QSizePolicy.Policy.Minimum, QSizePolicy.Policy.Fixed)
        self.edit_button = QPushButton(self.tr("Set the home pro&gram…"))
        self.edit_button.setToolTip(self.tr("For the therapist: the exercises, how often, from when"))
        self.edit_button.clicked.connect(self.open_editor)
        self.editor = None
        self.next_item = None  # the first exercise of today's plan still to do (its PlanItem)
        # Two rows across the start page, so that the page keeps its height at 1280 x 800: the plan beside the
        # button to its next exercise (its dose in words: what makes the session count); the week and the
        # therapist's notes beside the therapist's button.
        layout = QGridLayout(self)
        layout.addWidget(self.items, 0, 0)
        layout.addWidget(self.next_button, 0, 1, Qt.AlignmentFlag.AlignTop)
        details = QVBoxLayout()
        details.setSpacing(0)
        details.addWidget(self.week)
        details.addWidget(self.notes)
        layout.addLayout(details, 1, 0)
        layout.addWidget(self.edit_button, 1, 1, Qt.AlignmentFlag.AlignTop | Qt.AlignmentFlag.AlignRight)
        layout.setColumnStretch(0, 1)
        layout.setVerticalSpacing(4)
        ctx.patient_changed.connect(lambda *_: self.reload())
        ctx.data_changed.connect(self.reload)
        # Past midnight in the patient's calendar the plan is a new day's: checked once a minute (cheap).
        self.day_timer = QTimer(self)
        self.day_timer.setInterval(60_000)
        self.day_timer.timeout.connect(self.reload_on_new_day)
        self.day_timer.start()
        self.reload()

    def reload_on_new_day(self) -> None:
        from assessment.programs.calendar import today

        if self.state is not None and today(self.state.zone_name) != self.state.today:
            self.reload()

    def reload(self) -> None:
        pid = self.ctx.patient_id
        self.edit_button.setEnabled(pid is not None)
        if pid is None:
            self.show_state(None)
            return
        run_in_background(lambda: program_state(self.ctx.db_path, pid), self.show_state,
                          lambda m: self.items.setText("✖ " + self.tr("Cannot read today's plan: {reason}").format(
                              reason=m)), context=self)

    def show_state(self, state: ProgramState | None) -> None:
        self.state = state
        plan = None if state is None else state.plan
        if state is None:
            self.items.setText(self.tr("Choose a patient to see their exercises for today."))
        elif plan is None or plan.program is None:
            self.items.setText(self.tr("No exercise program for today."))
        else:
            self.items.setText("\n".join(("✔ " if item.complete else "○ ") + self._item_text(item)
                                         for item in plan.items))
        todo = [] if plan is None else [i for i in plan.items if not i.complete]
        self.next_item = todo[0] if todo else None
        if self.next_item is not None:
            e = self.next_item.exercise
            self.next_button.setText(self.tr("&Next: {exercise} {dose}  ▶").format(
                exercise=_title(self.next_item.title), dose=e.dose()))
            reps = (self.tr("1 repetition") if e.repetitions == 1
                    else self.tr("{n} repetitions").format(n=e.repetitions))
            self.next_button.setAccessibleDescription(
                self.tr("{exercise}, {sets} sets of {repetitions}").format(
                    exercise=_title(self.next_item.title), sets=e.sets, repetitions=reps) if e.sets > 1
                else self.tr("{exercise}, {repetitions}").format(exercise=_title(self.next_item.title),
                                                                 repetitions=reps))
        self.next_button.setVisible(self.next_item is not None)
        week = None if plan is None else plan.week
        self.week.setText(self.tr("This week: {done} of {prescribed} sessions done").format(
            done=week.sessions_done, prescribed=week.sessions_prescribed)
                          if week is not None and week.sessions_prescribed else "")
        notes = "" if plan is None or plan.program is None else plan.program.notes
        self.notes.setText(self.tr("Note from your therapist: {notes}").format(notes=notes) if notes else "")
        self.week.setVisible(bool(self.week.text()))
        self.notes.setVisible(bool(notes))

    def start_next(self) -> None:
        """Set the exercise page to the next exercise to do and show it (``AppContext.exercise_requested``)."""
        if self.next_item is not None:
            e = self.next_item.exercise
            self.ctx.exercise_requested.emit(e.protocol, e.repetitions, e.sets)

    def _item_text(self, item) -> str:
        """``"Fist clench 2 x 10: 1 of 2 done"`` in the window's language (the words of ``PlanItem.text``)."""
        words = f"{_title(item.title)} {item.exercise.dose()}: " + self.tr("{done} of {per_day} done").format(
            done=min(item.done, item.per_day), per_day=item.per_day)
        if item.done > item.per_day:
            words += " " + self.tr("({n} more than asked)").format(n=item.done - item.per_day)
        if item.partial:
            words += ", " + self.tr("{n} stopped early").format(n=item.partial)
        return words

    def open_editor(self) -> None:
        """The program editor for the chosen patient (modal; saving reloads every view)."""
        from app.widgets.program_editor import ProgramEditor

        if self.ctx.patient_id is None:
            return
        self.editor = ProgramEditor(self.ctx, self.state, self.window())
        self.editor.open()

