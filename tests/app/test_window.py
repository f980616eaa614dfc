"""The desktop application end to end, headless: window, patient, a whole guided session from the
simulated glove into the database, the progress view, closing mid-session, calibration, live joints."""

from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from PySide6.QtCore import Qt

from assessment.storage import Database
from tests.app.conftest import ROOT, add_patient


def test_the_window_opens_and_a_patient_is_created_and_remembered(make_window, qtbot, db_path, screenshot):
    window = make_window()
    assert window.windowTitle().startswith("Glove Rehab")
    assert window.current_view() is window.start_view
    assert not window.start_view.start_button.isEnabled()  # no patient yet
    pid = add_patient(window, qtbot, "Ann Example")
    with Database.open(db_path) as db:
        assert db.patient_id("Ann Example") == pid
    assert window.start_view.start_button.isEnabled()
    assert "Ann Example" in window.patient_label.text()
    screenshot(window, "1-start")
    window.close()
    again = make_window()  # the same settings file: the patient is chosen again
    qtbot.waitUntil(lambda: again.ctx.patient_id == pid, timeout=5000)


def test_every_view_has_a_keyboard_shortcut(make_window):
    # Without a window manager (Xvfb) no window becomes active, so shortcuts are checked by their keys and
    # triggered through their own signal.
    from PySide6.QtGui import QShortcut

    window = make_window()
    shortcuts = {s.key().toString(): s for s in window.findChildren(QShortcut)}
    for i, view in enumerate(window.views):
        shortcuts[f"Ctrl+{i + 1}"].activated.emit()
        assert window.current_view() is view
    assert "Esc" in {s.key().toString() for s in window.session_view.findChildren(QShortcut)}


def test_connecting_the_simulated_glove_shows_its_state(make_window, qtbot, screenshot):
    window = make_window(sim_speed="1")
    start = window.start_view
    start.connect_button.click()
    qtbot.waitUntil(lambda: "Connected" in window.badge.text, timeout=10000)
    qtbot.waitUntil(lambda: "12 sensors" in start.glove_label.text(), timeout=10000)
    assert "frames lost" in window.badge.text
    screenshot(window, "1-start-connected")
    start.connect_button.click()  # disconnect
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    qtbot.waitUntil(lambda: "Not connected" in window.badge.text, timeout=1000)  # on the next frame


def test_a_three_repetition_session_runs_through_the_gui_into_the_database(make_window, qtbot, db_path, screenshot,
                                                                          monkeypatch):
    window = make_window(sim_speed="6")
    pid = add_patient(window, qtbot)
    window.start_view.start_button.click()
    view = window.session_view
    assert window.current_view() is view
    view.protocol_combo.setCurrentIndex(view.protocol_combo.findData("fist_clench"))
    view.reps_spin.setValue(3)
    view.start_session()
    assert view.stop_button.isEnabled()
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "hold", timeout=30000)
    assert view.cue_label.text() == "Hold"
    qtbot.waitUntil(lambda: view.hand_view._last is not None and view.hand_view._last.max() > 0.5, timeout=10000)
    screenshot(window, "3-session-hold")
    with qtbot.waitSignal(view.session_finished, timeout=60000) as finished:
        pass
    summary = finished.args[0]
    assert summary["complete"] and len(summary["repetitions"]) == 3
    # The simulated patient follows the cues (a healthy reaction of ~0.3 s plus the recogniser's onset
    # threshold), rather than a motion scripted before the session that the cues happened to meet.
    reactions = [r["reaction_time_s"] for r in summary["repetitions"]]
    assert all(r is not None and 0.15 <= r <= 0.9 for r in reactions), reactions
    assert all(r["success"] for r in summary["repetitions"]), summary["repetitions"]
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=5000)
    assert view.summary_label.isVisible() and "Well done" in view.summary_label.text()
    # Each attainment has its SD; the summary says "about" so much, and "an estimate" in words when one is.
    assert all(r["attainment_sd"] > 0 for r in summary["repetitions"])
    estimate = any(r["attainment_estimated"] for r in summary["repetitions"])
    assert "you moved about" in view.summary_label.text()
    assert ("of the way to the target posture (an estimate" in view.summary_label.text()) == estimate
    assert view.reps_label.text().startswith("Repetition 3 of 3")
    screenshot(window, "3-session-summary")

    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert info.status == "complete" and info.protocol == "fist_clench"
        reps = db.repetitions(info.id)
        assert len(reps) == 3
        assert all(0.15 <= r["onset_s"] - r["cue_s"] <= 0.9 for r in reps), reps
        assert info.source.startswith("sim://") and "motion=" not in info.source  # the cue-following patient
        assert db.frame_count(info.id) > 3000
        t, a, _ = db.angles(info.id)
        assert a.shape[0] == t.size > 3000
        assert any(kind == "cue" for _, kind, _ in db.events(info.id))
        assert any(m["name"] == "tam_rad" for m in db.metrics(info.id))
        timing = [m for m in db.metrics(info.id) if m["name"] in ("reaction_time_s", "peak_speed_rad_s", "attainment")]
        assert len(timing) == 9 and all(m["sd"] is not None and m["estimated"] is not None for m in timing)
        assert db.integrity_check() == []

    window.show_view(4)
    progress = window.progress_view
    qtbot.waitUntil(lambda: progress.table.rowCount() == 1, timeout=5000)
    assert "complete" in progress.table.item(0, 3).text()
    qtbot.waitUntil(lambda: progress.detail is not None and progress.reps_table.rowCount() == 3, timeout=5000)
    progress.slider.setValue(progress.slider.maximum() // 2)
    screenshot(window, "5-progress")
    # Export and the PDF report, in the background.
    out = db_path.parent / "export"
    progress.export_session(str(out))
    qtbot.waitUntil(lambda: "Exported" in progress.message.text(), timeout=10000)
    assert (out / f"session-{info.id}-angles.csv").is_file()
    # The PDF report is the one of ``glove-rehab report`` (several pages with plots), drawn in a pool thread.
    import threading

    from assessment import report

    drawn_in = []
    real_write = report.write_report

    def spy(*args, **kwargs):
        drawn_in.append(threading.current_thread() is threading.main_thread())
        return real_write(*args, **kwargs)

    monkeypatch.setattr(report, "write_report", spy)
    pdf = db_path.parent / "report.pdf"
    progress.write_report(str(pdf))
    assert not progress.report_button.isEnabled()  # until the background job answers
    qtbot.waitUntil(lambda: "Report written" in progress.message.text(), timeout=20000)
    assert drawn_in == [False]
    assert progress.report_button.isEnabled()
    body = pdf.read_bytes()
    assert body[:5] == b"%PDF-"
    pages = len(re.findall(rb"/Type\s*/Page\b", body))
    assert pages == 4, pages  # the sessions, the progress plots, the latest session, its repetitions


def test_closing_mid_session_leaves_a_consistent_database(make_window, qtbot, db_path):
    window = make_window(sim_speed="4")
    pid = add_patient(window, qtbot)
    window.show_view(2)
    view = window.session_view
    view.reps_spin.setValue(5)
    view.start_session()
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "go", timeout=30000)
    window.close()
    assert not window.ctx.engine.running
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        assert info.status == "incomplete" and "stopped" in info.status_message
        assert db.frame_count(info.id) > 0
        assert db.integrity_check() == []
        assert db.recovered_sessions == []  # closed properly, not left to recovery


def test_the_calibration_wizard_stores_a_calibration_for_the_glove(make_window, qtbot, db_path, screenshot):
    window = make_window(sim_speed="max")
    window.show_view(1)
    view = window.calibration_view
    screenshot(window, "2-calibration")
    view.start()
    qtbot.waitUntil(lambda: view.outcome is not None, timeout=60000)
    assert view.outcome.stored, view.outcome
    # The simulated glove does every step right, the final flat one too.
    assert view.outcome.ok, view.outcome
    assert all(r.bar.value() == 100 for r in view.rows)
    assert "stored" in view.result.text()
    screenshot(window, "2-calibration-done")
    with Database.open(db_path) as db:
        glove_id = db.conn.execute("SELECT id FROM gloves").fetchone()[0]
        assert db.latest_calibration(glove_id, "imu") is not None


@pytest.mark.slow  # about 11 s under xvfb (measured with --durations=10)
def test_live_joints_plot_the_chosen_joints_in_degrees(make_window, qtbot, screenshot):
    window = make_window(sim_speed="1")
    window.show_view(3)
    view = window.live_view
    assert view.selected()  # the default choice
    view._toggle()
    qtbot.waitUntil(lambda: window.ctx.engine.angles.written > 600, timeout=20000)
    qtbot.waitUntil(lambda: view._last_written > 100 and view.traces.full_redraws > 0, timeout=5000)
    screenshot(window, "4-live-joints")
    assert view.plot.getPlotItem().getAxis("left").labelUnits == "°"


def test_main_opens_the_window_in_a_subprocess(tmp_path):
    code = (
        "import sys\n"
        "from PySide6.QtCore import QTimer\n"
        "from PySide6.QtWidgets import QApplication\n"
        "app = QApplication(sys.argv[:1])\n"
        "QTimer.singleShot(1500, app.quit)\n"
        "from app.cli import main\n"
        f"sys.exit(main(['--db', {str(tmp_path / 'db.sqlite3')!r}]))\n"
    )
    env = {**os.environ, "GLOVE_REHAB_SETTINGS": str(tmp_path / "s.ini")}
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "s.ini").is_file()  # the window closed through its closeEvent and saved its settings


def test_headless_commands_do_not_load_qt():
    code = ("import sys, app.cli; app.cli.build_parser(full=True); "
            "print(any(m.startswith('PySide6') for m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_restarting_the_engine_at_once_neither_hangs_nor_leaks_a_thread(qtbot):
    # A stream stopped and another started at once: the first thread's late ``finished`` must not act on
    # the second (it once waited on it forever).
    from app.engine import Engine, EngineConfig

    engine = Engine()
    url = "sim://?layout=reduced&motion=fist_clench&reps=2&seed=1&speed=1"
    engine.start(EngineConfig(url))
    qtbot.waitUntil(lambda: engine.status.snapshot().frames > 0, timeout=10000)
    assert engine.stop(5.0)
    engine.start(EngineConfig(url))
    qtbot.wait(200)  # lets the first thread's queued signals arrive
    assert engine.running
    with qtbot.waitSignal(engine.stopped, timeout=5000):
        engine.stop(5.0)
    assert not engine.running


def test_the_about_dialog_shows_the_version_data_folder_and_privacy(make_window, qtbot, db_path, screenshot):
    from glove.version import __version__

    window = make_window()
    action = window.about_action
    assert action.shortcut().toString() == "F1"
    assert action in window.menuBar().actions()[0].menu().actions()  # the Help menu (Alt+H)
    action.trigger()
    dialog = window.about_dialog
    qtbot.waitUntil(dialog.isVisible, timeout=2000)
    text = dialog.text.text()
    assert f"Glove Rehab {__version__}" in text
    assert str(db_path.parent) in text and str(db_path) in text
    assert "nothing is sent anywhere" in text
    screenshot(dialog, "6-about")
    qtbot.keyClick(dialog, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not dialog.isVisible(), timeout=2000)
