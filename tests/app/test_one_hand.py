"""A session with one hand on the keyboard: Space starts, pauses and goes on, R says the cue again, Esc asks
before stopping (Esc goes on, Enter stops); real key events on the window. A pause stops the protocol's
clock and is stored as a marked stretch of the recording, never cut out of it."""

from __future__ import annotations

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication

from app.speech import Speaker
from assessment.protocols import Cue, ProtocolRunner, load_protocol
from assessment.storage import Database
from tests.app.conftest import add_patient
from tests.app.test_speech import RecordingBackend


def _active(window, qtbot) -> None:
    """Shortcuts need the active window (Xvfb has no window manager to make it so)."""
    window.activateWindow()
    window.raise_()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)


@pytest.mark.slow  # about 12 s under xvfb (a two-repetition session with a pause, at 4x speed)
def test_a_whole_session_is_run_with_a_few_large_keys(make_window, qtbot, db_path, screenshot):
    window = make_window(sim_speed="4")
    backend = RecordingBackend()
    window.ctx.use_speaker(Speaker(backend))
    pid = add_patient(window, qtbot)
    window.show_view(2)
    view = window.session_view
    view.reps_spin.setValue(2)
    _active(window, qtbot)
    assert view.key_hints["space"].text() == "Space: start" and view.key_hints["space"].isVisible()

    qtbot.keyClick(window, Qt.Key.Key_Space)
    assert view.running
    assert view.key_hints["space"].text() == "Space: pause" and view.key_hints["esc"].text() == "Esc: stop"
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "hold", timeout=30000)
    qtbot.keyClick(window, Qt.Key.Key_Space)  # pause in the first hold
    assert view.paused and view.cue_label.text() == "Paused" and view.key_hints["space"].text() == "Space: go on"
    task = window.ctx.engine.task
    qtbot.waitUntil(lambda: task.session.runner.paused, timeout=5000)
    screenshot(window, "3-session-paused")
    cues_before = len([e for e in backend.texts()])
    qtbot.wait(600)  # 2.4 s of stream: without the pause the hold would have ended
    assert task.session.runner.step == "hold" and view.cue is None and view.countdown_label.text() == ""
    qtbot.keyClick(window, Qt.Key.Key_R)
    qtbot.waitUntil(lambda: len(backend.texts()) == cues_before + 1, timeout=2000)
    assert backend.texts()[-1] == "Paused"  # said again, nothing new cued during the pause

    qtbot.keyClick(window, Qt.Key.Key_Space)  # go on: settle, then the first repetition again
    assert not view.paused
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "go", timeout=30000)
    assert view.cue.repetition == 0

    qtbot.keyClick(window, Qt.Key.Key_Escape)  # asked, and paused while asking
    box = view.stop_box
    assert box is not None and box.isVisible() and view.paused
    qtbot.waitUntil(lambda: task.session.runner.paused, timeout=5000)
    screenshot(box, "3-session-stop-question")
    qtbot.keyClick(box, Qt.Key.Key_Escape)  # go on
    qtbot.waitUntil(lambda: view.stop_box is None and not view.paused, timeout=2000)
    assert view.running
    qtbot.waitUntil(lambda: not task.session.runner.paused, timeout=5000)  # the clock runs again

    _active(window, qtbot)
    qtbot.keyClick(window, Qt.Key.Key_Escape)
    box = view.stop_box
    with qtbot.waitSignal(view.session_finished, timeout=30000) as finished:
        qtbot.keyClick(box, Qt.Key.Key_Return)  # stop
    assert not finished.args[0]["complete"]
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    assert view.key_hints["space"].text() == "Space: start"

    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert info.status == "incomplete"
        events = db.events(info.id)
        marks = [(t, kind, payload) for t, kind, payload in events if kind in ("paused", "resumed")]
        # The patient's pause (in the first hold, which is given again), one while asking whether to stop, and
        # perhaps the start of one for the last question (the stop may come before the next frames do).
        assert [k for _, k, _ in marks][:4] == ["paused", "resumed"] * 2 and len(marks) <= 5
        (t_p, _, first), (t_r, _, again) = marks[0], marks[1]
        assert first["step"] == "hold" and first["abandoned_repetition"] == 0
        assert again["paused_s"] > 2.0 and t_r - t_p == pytest.approx(again["paused_s"])
        # The paused stretch is in the recording, as densely as the rest (not dropped).
        t, _, _ = db.angles(info.id)
        inside = t[(t > t_p) & (t < t_r)]
        assert inside.size > 0.9 * (t_r - t_p) * 100.0 and np.max(np.diff(inside)) < 0.05
        goes = [p for _, k, p in events if k == "cue" and p["step"] == "go"]
        assert [p["repetition"] for p in goes][:2] == [0, 0]
        # Replayed from what was stored, pausing at the stored times: the same cues, pauses and repetitions.
        t, a, names = db.angles(info.id)
        replay = ProtocolRunner(load_protocol("fist_clench", reps=2), names)
        for t_m, kind, _ in marks:
            (replay.pause if kind == "paused" else replay.resume)(t_m)
        again = replay.feed(t, a, sd_rad=db.angles_sd(info.id)) + replay.finish()
        assert [(e.t_s, e.step, e.repetition) for e in again if isinstance(e, Cue)] == \
            [(t_e, p["step"], p["repetition"]) for t_e, k, p in events if k == "cue"]
        assert [(e.t_s, e.kind) for e in again if e.kind in ("paused", "resumed")] == [(m[0], m[1]) for m in marks]
        stored = db.repetitions(info.id)
        assert [r.index for r in replay.results] == [r["idx"] for r in stored]
        for r0, r1 in zip(stored, replay.results):
            assert r1.cue_s == pytest.approx(r0["cue_s"]) and r1.success == bool(r0["success"])


def test_space_starts_nothing_outside_the_session_view(make_window, qtbot):
    window = make_window()
    add_patient(window, qtbot)
    window.show_view(0)
    _active(window, qtbot)
    qtbot.keyClick(window, Qt.Key.Key_Space)
    qtbot.keyClick(window, Qt.Key.Key_R)
    QApplication.processEvents()
    assert not window.ctx.engine.running
