"""Both hands in the window: the progress view per hand with the norm it uses."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt

from assessment.session.norms import patient_norms
from assessment.storage import Database
from tests.assessment.test_hand_of_session import store


def seed_two_hands(db_path) -> int:
    """A patient whose left hand is affected: two left sessions around one of the right (unaffected) hand."""
    with Database.open(db_path) as db:
        pid = db.add_patient("Lefty", affected_hand="left")
        store(db, pid, 0, "left", "affected", 130.0)
        right = store(db, pid, 1, "right", "unaffected", 260.0)
        store(db, pid, 2, "left", "affected", 156.0, norms=patient_norms(db, pid, "left", "affected"))
    return right


def test_the_progress_view_trends_each_hand_apart_and_says_its_norm(make_window, qtbot, db_path, screenshot):
    right = seed_two_hands(db_path)
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    qtbot.waitUntil(lambda: view.table.rowCount() == 3, timeout=5000)
    assert view.table.item(0, 2).text() == "range of motion\nleft hand (affected)\nfull glove"
    assert [view.hand_combo.itemText(i) for i in range(view.hand_combo.count())] == [
        "Left hand (affected): 2 sessions", "Right hand (unaffected): 1 session"]
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("tam"))
    curves = {item.name(): np.asarray(item.yData) for item in view.trend_plot.getPlotItem().listDataItems()}
    np.testing.assert_allclose(curves["index (hollow: estimated)"], [50.0, 60.0])  # the left hand's two sessions
    legend = view.trend_legend.text()
    assert f"norm: the unaffected right hand, session {right} (earlier sessions: published norm (260 deg))" in legend
    screenshot(window, "5-progress-per-hand")
    view.hand_combo.setFocus()
    qtbot.keyClick(view.hand_combo, Qt.Key.Key_Down)  # by keyboard: the other hand
    assert view.hand_combo.currentIndex() == 1
    curves = {item.name(): np.asarray(item.yData) for item in view.trend_plot.getPlotItem().listDataItems()}
    np.testing.assert_allclose(curves["index (hollow: estimated)"], [100.0])
    assert "norm: published norm (260 deg)" in view.trend_legend.text()
    # A joint's active range beside the unaffected hand's arc, where that hand measured it.
    view.hand_combo.setCurrentIndex(0)
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("arom"))
    view.joint_combo.setCurrentIndex(view.joint_combo.findData("index_pip_flex"))
    assert f"normal arc 70° (the unaffected right hand, session {right})" in view.trend_legend.text()
    view.table.selectRow(1)
    qtbot.waitUntil(lambda: "Session 2" in view.detail_label.text(), timeout=5000)
    assert view.hand_view.hand.side == "right"  # the replay draws the hand the session measured
    view.table.selectRow(2)
    qtbot.waitUntil(lambda: "Session 3" in view.detail_label.text(), timeout=5000)
    assert view.hand_view.hand.side == "left"
    assert "left hand (affected)" in view.detail_label.text()
    assert f"Norm: the unaffected right hand, session {right}." in view.detail_label.text()


def thumb_right_of_little(view) -> bool:
    """Whether the drawn hand's thumb tip is right of its little fingertip on the screen (the camera the
    3D hand uses, on the posture it shows): a left hand, palm down, seen by its owner."""
    from app.widgets.hand3d import project_to_screen
    from glove.hand_model.kinematics import forward

    tips = forward(view.hand, view._last).fingertip_m[0] * 1000.0  # thumb, index, middle, ring, little
    x = project_to_screen(tips, view.hand)[:, 0]
    return bool(x[0] > x[4])


def save_hand(view, name: str, qtbot) -> np.ndarray:
    """The 3D hand's own picture (its GL framebuffer, once drawn), saved as ``out/screenshots/NAME.png``;
    returns it as a grey-level array (rows, columns)."""
    from PySide6.QtGui import QImage

    from tests.app.conftest import SCREENSHOTS

    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    qtbot.wait(300)  # the GL window redraws on its own update
    qtbot.waitUntil(lambda: not view.grab_image().isNull(), timeout=5000)
    image = view.grab_image()
    assert image.save(str(SCREENSHOTS / f"{name}.png"))
    grey = image.convertToFormat(QImage.Format.Format_Grayscale8)
    return np.array(grey.constBits(), dtype=np.uint8).reshape(grey.height(), grey.bytesPerLine())[:, :grey.width()]


def test_the_hand3d_draws_a_left_hand_as_its_owner_sees_it(qtbot):
    """An open left hand's thumb is right of its little finger on the screen, a right hand's left of it, and
    the two pictures are mirror images (looked at: out/screenshots/hand3d-left-open.png, -right-)."""
    from app.widgets.hand3d import Hand3DView
    from glove.hand_model.hand import default_hand

    view = Hand3DView(default_hand(side="left"))
    qtbot.addWidget(view)
    view.resize(420, 360)
    view.show()
    qtbot.waitExposed(view)
    spread = np.zeros(20)
    spread[[1]] = np.radians(30.0)  # the thumb away from the palm, so that it stands out
    view.set_angles(spread, force=True)
    assert thumb_right_of_little(view)
    left = save_hand(view, "hand3d-left-open", qtbot).astype(float)
    view.set_hand(default_hand(side="right"))
    assert not thumb_right_of_little(view)
    right = save_hand(view, "hand3d-right-open", qtbot).astype(float)
    # The pictures themselves: the left hand is the right one flipped left to right, not the right one.
    assert np.abs(left - right[:, ::-1]).mean() < 0.2 * np.abs(left - right).mean()


def test_a_guided_session_with_a_left_glove_runs_through_the_window(make_window, qtbot, db_path, screenshot):
    """Real clicks and keys: a new patient, the left hand chosen as the affected one, a session with the
    simulated left-hand glove, stored as the affected left hand; the 3D hand is a left hand."""
    window = make_window(sim_speed="8")
    start = window.start_view
    qtbot.mouseClick(start.new_name, Qt.MouseButton.LeftButton)
    qtbot.keyClicks(start.new_name, "Lena Left")
    qtbot.keyClick(start.new_name, Qt.Key.Key_Return)
    qtbot.waitUntil(lambda: window.ctx.patient_name == "Lena Left", timeout=5000)
    choice = start.hand_choice
    # By keyboard: the arrow keys move within a question's answers (words on every button, no colour).
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    start.connect_button.setFocus()  # Tab reaches the hand choice after the glove's controls, as it sits below
    qtbot.waitUntil(start.connect_button.hasFocus, timeout=5000)
    qtbot.keyClick(start.connect_button, Qt.Key.Key_Tab)
    focused = window.focusWidget()
    assert focused in choice.affected_buttons.values()  # the first question's answers
    # The arrow keys move within its answers, towards "Right" (between "Left" and "Not known"); Space chooses.
    qtbot.keyClick(focused, Qt.Key.Key_Right if focused is choice.affected_buttons["left"] else Qt.Key.Key_Left)
    assert window.focusWidget() is choice.affected_buttons["right"]
    qtbot.keyClick(window.focusWidget(), Qt.Key.Key_Space)
    assert choice.affected == "right" and choice.exercise == "right" and window.ctx.exercise_hand == "right"
    qtbot.mouseClick(choice.affected_buttons["left"], Qt.MouseButton.LeftButton)
    assert choice.exercise == "left" and window.ctx.exercise_hand == "left"
    assert choice.exercise_buttons["left"].text() == "Le&ft hand (affected)"
    assert choice.exercise_buttons["right"].text() == "Ri&ght hand (the other)"
    assert choice.hint.text() == "Put the glove on that hand. The other hand is the norm."
    assert "hand=left" in window.ctx.session_url()
    pid = window.ctx.patient_id
    with Database.open(db_path) as db:
        qtbot.waitUntil(lambda: db.affected_hand(pid) == "left", timeout=5000)
    screenshot(window, "1-start-left-hand")
    qtbot.mouseClick(start.start_button, Qt.MouseButton.LeftButton)
    view = window.session_view
    assert window.current_view() is view
    view.protocol_combo.setCurrentIndex(view.protocol_combo.findData("fist_clench"))
    view.reps_spin.setFocus()
    view.reps_spin.selectAll()
    qtbot.keyClicks(view.reps_spin, "2")
    assert view.reps_spin.value() == 2
    qtbot.mouseClick(view.start_button, Qt.MouseButton.LeftButton)
    assert view.instruction_label.text() == "Lay your left hand flat on the table and keep it still."
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "hold", timeout=30000)
    qtbot.waitUntil(lambda: view.hand_view._last is not None and view.hand_view._last.max() > 0.5, timeout=10000)
    assert view.hand_view.hand.side == "left" and thumb_right_of_little(view.hand_view)
    save_hand(view.hand_view, "3-hand3d-left-fist", qtbot)
    screenshot(window, "3-session-left-hand")
    with qtbot.waitSignal(view.session_finished, timeout=60000) as finished:
        pass
    summary = finished.args[0]
    assert summary["complete"] and (summary["hand"], summary["hand_role"]) == ("left", "affected")
    assert all(r["success"] for r in summary["repetitions"]), summary["repetitions"]
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert (info.status, info.hand, info.hand_role, info.glove.hand) == ("complete", "left", "affected", "left")
        # The simulated left glove is another glove than the right one: its own serial, its own calibration.
        assert info.glove.serial_number == "SIM-1000001" and info.calibration_id is not None


def test_the_window_refuses_the_wrong_glove_and_asks_when_the_glove_cannot_say(make_window, qtbot, db_path):
    window = make_window(sim_speed="8")
    from tests.app.conftest import add_patient

    pid = add_patient(window, qtbot, "Rita Right")
    qtbot.mouseClick(window.start_view.hand_choice.affected_buttons["right"], Qt.MouseButton.LeftButton)
    window.show_view(2)
    view = window.session_view
    view.reps_spin.setValue(1)
    # A left-hand glove for today's right hand: one plain message, nothing stored.
    window.ctx.sim_hand = "left"
    qtbot.mouseClick(view.start_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: not view.running and "This glove is for" in view.instruction_label.text(), timeout=20000)
    assert view.instruction_label.text() == ("This glove is for the left hand. Today's exercise is for the right "
                                             "hand: put on the right-hand glove, or choose the left hand.")
    assert view.cue_label.text() == "This glove cannot be used" and not view.summary_label.isVisible()
    # A glove that cannot say: the window asks; the wrong answer is refused, the right one starts the session.
    window.ctx.sim_hand = "unknown"
    qtbot.mouseClick(view.start_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: view.which_hand.isVisible(), timeout=20000)
    assert "does not say which hand" in view.which_hand.label.text() and view.cue_label.text() == "Which hand?"
    qtbot.mouseClick(view.which_hand.buttons["left"], Qt.MouseButton.LeftButton)
    assert "This glove is for the left hand. Today's exercise is for the right hand" in view.instruction_label.text()
    assert not view.which_hand.isVisible()
    qtbot.waitUntil(lambda: not view.running, timeout=5000)
    qtbot.mouseClick(view.start_button, Qt.MouseButton.LeftButton)
    qtbot.waitUntil(lambda: view.which_hand.isVisible() and not view.running, timeout=20000)
    right = view.which_hand.buttons["right"]
    assert right.focusPolicy() & Qt.FocusPolicy.TabFocus and right.text() == "&Right hand"
    qtbot.keyClick(right, Qt.Key.Key_Space)  # by keyboard
    with qtbot.waitSignal(view.session_finished, timeout=60000) as finished:
        pass
    assert finished.args[0]["hand"] == "right"
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)  # the refused starts stored no session
        assert (info.hand, info.hand_role, info.glove.hand) == ("right", "affected", "unknown")
