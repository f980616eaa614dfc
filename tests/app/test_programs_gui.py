"""The home program in the window: today's plan on the start view, the therapist's program editor driven
with real key events, and the adherence tab of the progress view."""

from __future__ import annotations

from datetime import datetime, timezone

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QDialog

from assessment.programs import Exercise, Program, programs, save_program
from assessment.programs.calendar import local_zone_name, today
from assessment.programs.model import MAX_SESSION_REPS
from assessment.storage import Database
from tests.app.conftest import add_patient
from tests.assessment.program_helpers import store_session


def open_editor(window, qtbot):
    plan = window.start_view.todays_plan
    qtbot.waitUntil(lambda: plan.state is not None, timeout=5000)
    plan.edit_button.setFocus()
    qtbot.keyClick(plan.edit_button, Qt.Key.Key_Space)  # a real key press on the button
    editor = plan.editor
    qtbot.waitUntil(lambda: editor is not None and editor.save_button.isEnabled(), timeout=5000)
    qtbot.waitExposed(editor)
    editor.activateWindow()  # a window manager would; a bare virtual X server has none
    qtbot.waitUntil(editor.isActiveWindow, timeout=5000)
    return editor


def set_spin(qtbot, spin, text: str) -> None:
    spin.setFocus()
    qtbot.keyClick(spin, Qt.Key.Key_A, Qt.KeyboardModifier.ControlModifier)
    qtbot.keyClicks(spin, text)


def test_a_therapist_sets_the_program_with_the_keyboard_and_the_plan_shows_it(make_window, qtbot, db_path,
                                                                               screenshot):
    window = make_window()
    pid = add_patient(window, qtbot, "Ann Example")
    plan = window.start_view.todays_plan
    qtbot.waitUntil(lambda: plan.items.text() == "No exercise program for today.", timeout=5000)
    editor = open_editor(window, qtbot)
    assert editor.isVisible() and editor.message.text() == "No program yet: choose the exercises."

    fist = editor.rows[1]
    assert fist.protocol == "fist_clench" and not fist.sets.isEnabled()
    fist.chosen.setFocus()
    qtbot.keyClick(fist.chosen, Qt.Key.Key_Space)
    assert fist.chosen.isChecked() and fist.sets.isEnabled()
    qtbot.keyClick(fist.chosen, Qt.Key.Key_Tab)
    assert fist.sets.hasFocus()  # Tab goes on to the exercise's sets
    qtbot.keyClick(fist.sets, Qt.Key.Key_Up)  # 1 -> 2 sets
    set_spin(qtbot, fist.reps, "12")
    set_spin(qtbot, fist.success, "80")
    set_spin(qtbot, editor.per_day, "3")
    set_spin(qtbot, editor.days, "6")
    editor.notes.setFocus()
    qtbot.keyClicks(editor.notes, "Slowly, and breathe.")
    qtbot.keyClick(editor.notes, Qt.Key.Key_Tab)
    assert editor.author.hasFocus()  # Tab leaves the notes
    qtbot.keyClicks(editor.author, "T. Therapist")
    screenshot(editor, "program-editor")
    qtbot.keyClick(editor.author, Qt.Key.Key_Return)  # Enter saves
    qtbot.waitUntil(lambda: editor.result() == QDialog.DialogCode.Accepted, timeout=5000)

    with Database.open(db_path) as db:
        (p,) = programs(db, pid)
    assert p.exercises == (Exercise("fist_clench", 12, 2, target_success_rate=0.8),)
    assert (p.sessions_per_day, p.days_per_week, p.notes, p.author) == (3, 6, "Slowly, and breathe.", "T. Therapist")
    qtbot.waitUntil(lambda: "Fist clench 2 x 12: 0 of 3 done" in plan.items.text(), timeout=5000)
    assert plan.items.text().startswith("○ ")
    assert window.session_view.reps_spin.maximum() >= MAX_SESSION_REPS  # every program can be done there
    # "Next" (Alt+N) opens the exercise page set to the plan's next exercise: its sets and repetitions.
    assert plan.next_button.isVisible() and plan.next_button.text() == "&Next: Fist clench 2 x 12  ▶"
    assert plan.next_button.accessibleDescription() == "Fist clench, 2 sets of 12 repetitions"
    window.session_view.prepare("index_point", 3, 1)
    plan.next_button.click()
    view = window.session_view
    assert window.current_view() is view
    assert (view.protocol_combo.currentData(), view.sets_spin.value(), view.reps_spin.value()) == ("fist_clench", 2, 12)
    window.show_view(0)
    assert plan.notes.text() == "Note from your therapist: Slowly, and breathe."
    screenshot(window, "1-start-todays-plan")

    # Opened again, it starts from that program; Escape leaves it unchanged.
    editor = open_editor(window, qtbot)
    qtbot.waitUntil(lambda: editor.rows[1].chosen.isChecked(), timeout=5000)
    assert (editor.rows[1].sets.value(), editor.rows[1].reps.value(), editor.per_day.value()) == (2, 12, 3)
    assert not editor.rows[0].chosen.isChecked()
    qtbot.keyClick(editor.rows[1].reps, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: editor.result() == QDialog.DialogCode.Rejected and not editor.isVisible(), timeout=5000)
    with Database.open(db_path) as db:
        assert len(programs(db, pid)) == 1


def test_the_editor_says_what_is_wrong_and_saves_nothing(make_window, qtbot, db_path):
    window = make_window()
    pid = add_patient(window, qtbot, "Bea Example")
    editor = open_editor(window, qtbot)
    qtbot.keyClick(editor.rows[0].chosen, Qt.Key.Key_Return)  # no exercise ticked
    assert editor.message.text() == "✖ Tick at least one exercise." and editor.isVisible()
    editor.rows[2].chosen.setChecked(True)  # then chosen, but the dialog is left with Escape
    qtbot.keyClick(editor, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not editor.isVisible(), timeout=5000)
    with Database.open(db_path) as db:
        assert programs(db, pid) == []


def test_the_plan_counts_the_sessions_done_today_and_the_therapist_sees_the_weeks(make_window, qtbot, db_path):
    window = make_window()
    pid = add_patient(window, qtbot, "Cy Example")
    zone_name = local_zone_name()
    day = today(zone_name)
    now = datetime.now(timezone.utc).isoformat()
    with Database.open(db_path) as db:
        save_program(db, pid, Program((Exercise("fist_clench", 5, 2, target_success_rate=0.5),), sessions_per_day=2,
                                      days_per_week=7, start=day), zone_name=zone_name)
        store_session(db, pid, "fist_clench", now, moved=10)
        store_session(db, pid, "fist_clench", now, moved=10)
        store_session(db, pid, "fist_clench", now, moved=3, status="incomplete")
    window.ctx.data_changed.emit()  # what a finished session does
    plan = window.start_view.todays_plan
    qtbot.waitUntil(lambda: plan.items.text() == "✔ Fist clench 2 x 5: 2 of 2 done, 1 stopped early", timeout=5000)
    assert plan.week.text().startswith("This week: 2 of ") and not plan.next_button.isVisible()  # nothing left today
    # At midnight the plan turns to the new day (here: the plan shown was yesterday's).
    import dataclasses
    from datetime import timedelta

    plan.state = dataclasses.replace(plan.state, today=day - timedelta(days=1))
    plan.items.setText("yesterday's")
    plan.reload_on_new_day()
    qtbot.waitUntil(lambda: plan.state.today == day and plan.items.text() != "yesterday's", timeout=5000)

    from app.widgets.adherence_table import AdherenceTable

    (adherence,) = window.progress_view.findChildren(AdherenceTable)
    qtbot.waitUntil(lambda: bool(adherence.rows()), timeout=5000)
    week = adherence.rows()[0]
    assert week[1].startswith("2 / ") and week[3] == "1" and week[4] == "this week, so far"
    assert "Fist clench 2 x 5" in adherence.summary.text()
    # The target beside what was measured: 5 + 5 + 2 successful of 23 repetitions with a movement.
    from app.i18n import short_date

    # The window writes the dates in its locale's short format (the command line and the report: ISO 8601).
    assert f"Fist clench, {short_date(day)} to {short_date(day)} (3 session(s)): success 12 of 23 repetitions with " \
        "a movement (52 %), " \
        "target 50 %." in adherence.summary.text()


def test_a_session_in_sets_runs_from_the_exercise_page_with_the_rest_between_sets(make_window, qtbot, db_path):
    window = make_window(sim_speed="10")
    pid = add_patient(window, qtbot, "Dee Example")
    view = window.session_view
    window.show_view(window.views.index(view))
    view.prepare("fist_clench", 1, 2)  # two sets of one repetition
    view.start_session()
    assert view.reps_total == 2 and not view.sets_spin.isEnabled()
    # The rest between the sets is a cue of its own, shown like every other.
    qtbot.waitUntil(lambda: view.cue is not None and "Set 2 of 2" in view.cue.text, timeout=60_000)
    with qtbot.waitSignal(view.session_finished, timeout=60_000) as finished:
        pass
    assert finished.args[0]["complete"] and finished.args[0]["sets"] == 2 and len(finished.args[0]["repetitions"]) == 2
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=10_000)
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        rests = [p["text"] for _t, kind, p in db.events(info.id) if kind == "cue" and p.get("step") == "rest"]
    assert "Rest for a moment. Set 2 of 2 starts soon." in rests
