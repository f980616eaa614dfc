"""Today's plan on the patient's start view: each exercise of their home program with what is done today
("Fist clench 2 x 10: 1 of 2 done"), this week's sessions, the therapist's notes, a button that sets the
exercise page to the next exercise to do (its sets and repetitions: the session then counts), and the button
that opens the program editor (:mod:`app.widgets.program_editor`).

Marks are a shape and words (✔ done, ○ to do), never a colour alone; the text is the patient's size (the
start view's style). The plan is read in a background job whenever the patient changes, sessions are
written, or the patient's day changes at midnight.
"""

from __future__ import annotations

from PySide6.QtCore import Qt, QTimer
from PySide6.QtWidgets import QGridLayout, QGroupBox, QLabel, QPushButton, QSizePolicy, QVBoxLayout, QWidget

from app.background import run_in_background
from app.context import AppContext
from app.program_data import ProgramState, program_state


class TodaysPlan(QGroupBox):
    """The chosen patient's plan for today."""

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__("Today's exercises", parent)
        self.ctx = ctx
        self.state: ProgramState | None = None
        self.items = QLabel("")
        self.items.setWordWrap(True)
        self.items.setAccessibleName("today's plan")
        self.week = QLabel("")
        self.week.setWordWrap(True)
        self.week.setAccessibleName("this week")
        self.notes = QLabel("")
        self.notes.setWordWrap(True)
        self.next_button = QPushButton("")
        self.next_button.setObjectName("primary")
        self.next_button.setToolTip("Opens the exercise page with this exercise, its sets and repetitions set (Alt+N)")
        self.next_button.clicked.connect(self.start_next)
        self.next_button.setVisible(False)
        # Its words are what to do: never squeezed (the plan beside it wraps instead).
        self.next_button.setSizePolicy(QSizePolicy.Policy.Minimum, QSizePolicy.Policy.Fixed)
        self.edit_button = QPushButton("Set the home pro&gram…")
        self.edit_button.setToolTip("For the therapist: the exercises, how often, from when")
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
                          lambda m: self.items.setText(f"✖ Cannot read today's plan: {m}"), context=self)

    def show_state(self, state: ProgramState | None) -> None:
        self.state = state
        plan = None if state is None else state.plan
        if state is None:
            self.items.setText("Choose a patient to see their exercises for today.")
        elif plan is None or plan.program is None:
            self.items.setText("No exercise program for today.")
        else:
            self.items.setText("\n".join(("✔ " if item.complete else "○ ") + item.text() for item in plan.items))
        todo = [] if plan is None else [i for i in plan.items if not i.complete]
        self.next_item = todo[0] if todo else None
        if self.next_item is not None:
            self.next_button.setText(f"&Next: {self.next_item.title} {self.next_item.exercise.dose()}  ▶")
            self.next_button.setAccessibleDescription(f"{self.next_item.title}, "
                                                      f"{_dose_words(self.next_item.exercise)}")
        self.next_button.setVisible(self.next_item is not None)
        week = None if plan is None else plan.week
        self.week.setText(f"This week: {week.sessions_done} of {week.sessions_prescribed} sessions done"
                          if week is not None and week.sessions_prescribed else "")
        notes = "" if plan is None or plan.program is None else plan.program.notes
        self.notes.setText(f"Note from your therapist: {notes}" if notes else "")
        self.week.setVisible(bool(self.week.text()))
        self.notes.setVisible(bool(notes))

    def start_next(self) -> None:
        """Set the exercise page to the next exercise to do and show it (``AppContext.exercise_requested``)."""
        if self.next_item is not None:
            e = self.next_item.exercise
            self.ctx.exercise_requested.emit(e.protocol, e.repetitions, e.sets)

    def open_editor(self) -> None:
        """The program editor for the chosen patient (modal; saving reloads every view)."""
        from app.widgets.program_editor import ProgramEditor

        if self.ctx.patient_id is None:
            return
        self.editor = ProgramEditor(self.ctx, self.state, self.window())
        self.editor.open()


def _dose_words(e) -> str:
    """A session's dose in words: "20 repetitions", or "2 sets of 10 repetitions"."""
    reps = f"{e.repetitions} repetition{'s' if e.repetitions != 1 else ''}"
    return f"{e.sets} sets of {reps}" if e.sets > 1 else reps
