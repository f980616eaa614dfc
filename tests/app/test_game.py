"""The notes game in the window (app/views/game.py) with the simulated glove, end to end: Space starts it,
the cue-following simulated patient catches notes, the game is stored as a session with its metrics and
score and shows in the progress view; Space pauses, Esc stops; the start view's weekly goal counts it."""

from __future__ import annotations

import pytest
from PySide6.QtGui import QShortcut

from assessment.storage import Database
from tests.app.conftest import add_patient


def game_view(window):
    view = window.game_view
    window.show_view(window.views.index(view))
    assert window.current_view() is view
    return view


def shortcut(view, key: str) -> QShortcut:
    # Without a window manager (Xvfb) no window becomes active: shortcuts are triggered through their signal.
    (s,) = [s for s in view.findChildren(QShortcut) if s.key().toString() == key]
    return s


@pytest.mark.slow
def test_a_short_game_plays_with_the_simulated_glove_and_is_stored_with_its_score(make_window, qtbot, db_path,
                                                                                 screenshot):
    from app.speech import Speaker
    from tests.app.test_speech import RecordingBackend

    window = make_window(sim_speed="4")
    backend = RecordingBackend()
    window.ctx.use_speaker(Speaker(backend))
    pid = add_patient(window, qtbot)
    view = game_view(window)
    qtbot.waitUntil(lambda: view.difficulty is not None, timeout=5000)
    assert view.basis_label.text().startswith("Targets set for a first game")  # a new patient: the default
    view.targets_spin.setValue(3)
    shortcut(view, "Space").activated.emit()
    assert view.running and view.stop_button.isEnabled() and "Pause" in view.start_button.text()
    qtbot.waitUntil(lambda: any(n.grade for n in view.notes), timeout=60000)
    qtbot.waitUntil(lambda: view.notes and view.cue is not None and view.cue.step == "go", timeout=30000)
    qtbot.wait(600)
    screenshot(window, "6-game")
    with qtbot.waitSignal(view.game_finished, timeout=60000) as finished:
        pass
    summary = finished.args[0]
    assert summary["complete"] and summary["game"]["targets"] == 3
    assert summary["game"]["caught"] >= 2, summary["game"]  # the simulated patient follows the notes
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    assert view.summary_label.isVisible() and "notes caught" in view.summary_label.text()
    assert f"Score {summary['game']['score']}" in view.score_label.text()
    screenshot(window, "6-game-summary")
    # The cues the patient acts on were heard as well as seen: a note's arrival, the hold, the opening.
    said = backend.texts()
    assert said.count("A note!") >= 1 and any("Hold" in t for t in said), said

    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert info.protocol == "game_notes" and info.status == "complete"
        assert len(db.repetitions(info.id)) == 3
        names = {m["name"] for m in db.metrics(info.id)}
        assert {"game_score", "game_caught", "peak_speed_rad_s", "sparc", "reaction_time_s", "tam_rad"} <= names
    # The next game's targets follow this one.
    qtbot.waitUntil(lambda: view.basis_label.text().startswith("Targets set from your last 1 session"),
                    timeout=5000)
    # The game is in the progress view with its score, and counts towards the week on the start view.
    window.show_view(4)
    progress = window.progress_view
    qtbot.waitUntil(lambda: progress.table.rowCount() == 1, timeout=5000)
    assert f"score {summary['game']['score']}" in progress.table.item(0, 2).text()
    window.show_view(0)
    goal = window.start_view.weekly_goal  # beside the Start button, under the page (the main window's footer)
    qtbot.waitUntil(lambda: goal.goal_label.text().startswith("This week 1 of 5 days (✔"), timeout=5000)
    assert "streak 1 day, 0 weeks" in goal.goal_label.text()
    assert "Goal: 5 days a week (a default goal)." in goal.toolTip() and "1 day in a row" in goal.toolTip()
    screenshot(window, "1-start-weekly-goal")


@pytest.mark.slow
def test_space_pauses_the_game_and_esc_stops_it(make_window, qtbot, db_path, screenshot):
    window = make_window(sim_speed="4")
    pid = add_patient(window, qtbot, "Pat Pause")
    view = game_view(window)
    qtbot.waitUntil(lambda: view.difficulty is not None, timeout=5000)
    view.targets_spin.setValue(3)
    view.space()
    qtbot.waitUntil(lambda: len(view.notes) == 1, timeout=60000)
    shortcut(view, "Space").activated.emit()
    assert view.paused and view._task.pause_wanted and "Go on" in view.start_button.text()
    assert "Paused" in view.feedback_label.text()
    # While paused the game's clock stands still (the simulated glove streams on at 4x): the note under way is
    # taken off the track, and no new one comes.
    qtbot.wait(4000)
    assert len(view.notes) == 0
    assert "Paused" in view.feedback_label.text()
    screenshot(window, "6-game-paused")
    view.space()
    assert not view.paused
    qtbot.waitUntil(lambda: len(view.notes) == 1, timeout=20000)  # the first note again
    shortcut(view, "Esc").activated.emit()
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert info.protocol == "game_notes" and info.status == "incomplete"
        events = db.events(info.id)
        go = [(t, p["repetition"]) for t, kind, p in events if kind == "cue" and p["step"] == "go"]
        assert [r for _t, r in go[:2]] == [0, 0] and go[1][0] - go[0][0] > 4.0  # given again after the pause
        (paused,) = [p for _t, kind, p in events if kind == "paused"]
        assert paused["abandoned_repetition"] == 0 and [kind for _t, kind, _p in events].count("resumed") == 1
