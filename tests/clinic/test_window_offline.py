"""The network gone during a session in the real window: the guided session runs and is stored as if there were
no clinic, the status bar says the sessions wait and why, and when the server is back the next pass sends them
(the window's own BackgroundSync, a real PostgreSQL server, a real simulated-glove session)."""

from __future__ import annotations

import dataclasses

import pytest

from assessment.clinic import credentials
from assessment.clinic.local_server import free_port
from assessment.storage import Database
from tests.clinic.home_seed import PATIENT

pytest.importorskip("pytestqt")


def test_a_session_with_the_server_unreachable_is_stored_and_sent_when_it_is_back(
        clinic, make_enrolled_home, qtbot, tmp_path, monkeypatch):
    from app.context import AppContext
    from app.main_window import MainWindow
    from app.settings import open_settings

    monkeypatch.setenv("GLOVE_REHAB_SETTINGS", str(tmp_path / "settings.ini"))
    home = make_enrolled_home(1)
    reachable = home.credential
    # The network is gone: the home's credential names a port where nothing listens.
    credentials.save(dataclasses.replace(reachable, port=free_port()), home.credential_file)

    ctx = AppContext(open_settings(), home.db_path, sim_speed="8")
    ctx.set_source("sim", sim_layout="full")
    window = MainWindow(ctx)
    qtbot.addWidget(window)
    window.resize(1280, 800)
    window.show()
    try:
        label = window.sync_status
        assert label.sync is not None  # a clinic is set up: the window syncs in the background
        qtbot.waitUntil(lambda: "waiting to upload" in label.text(), timeout=20_000)
        assert "1 session waiting to upload" in label.text() and "cannot be reached" in label.text()

        with Database.open(home.db_path) as db:
            pid = db.patient_id(PATIENT)
        ctx.set_patient(pid, PATIENT)
        window.show_view(window.views.index(window.session_view))
        view = window.session_view
        view.protocol_combo.setCurrentIndex(view.protocol_combo.findData("fist_clench"))
        view.reps_spin.setValue(2)
        view.start_session()
        with qtbot.waitSignal(view.session_finished, timeout=60_000) as finished:
            pass
        assert finished.args[0]["complete"] and len(finished.args[0]["repetitions"]) == 2
        qtbot.waitUntil(lambda: not ctx.engine.running, timeout=10_000)
        # The stored session woke the sync: it failed, and says so; both sessions wait.
        qtbot.waitUntil(lambda: "2 sessions waiting to upload" in label.text(), timeout=20_000)
        assert "cannot be reached" in label.text()

        # The network is back: the next pass (here woken, as the next session or the timer would) sends both.
        credentials.save(reachable, home.credential_file)
        label.wake()
        qtbot.waitUntil(lambda: "nothing waiting to upload" in label.text(), timeout=30_000)
        on_server = clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0]
        assert on_server == 2
    finally:
        window.close()
        assert not ctx.engine.running
