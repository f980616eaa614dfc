"""Opening a patient from the clinic overview (app.views.clinic_patient) against the test server: the home's
progress view and report from the server's data, a program edited there reaching the home at its next sync,
the private copy gone when the window closes; all with the keyboard."""

from __future__ import annotations

import pytest

from assessment.clinic import admin
from assessment.clinic.sync import sync
from assessment.programs import programs
from assessment.storage import Database
from assessment.summaries import patient_sessions

pytest.importorskip("pytestqt")


@pytest.fixture
def opened_patient(clinic, make_enrolled_home, qtbot, tmp_path, monkeypatch):
    """An enrolled home with 3 uploaded sessions, and the therapist's overview with that patient opened by
    pressing Enter on the row."""
    from PySide6.QtCore import Qt

    from app.gui import overview_loader, patient_opener
    from app.views.clinic_overview import ClinicOverviewView

    monkeypatch.setenv("GLOVE_REHAB_SETTINGS", str(tmp_path / "settings.ini"))
    home = make_enrolled_home(3)
    with Database.open(home.db_path) as db:
        assert sync(db, home.credential, home.credential_file).error is None
    pw = admin.add_therapist(clinic.admin, "t_open", "Dr Open")
    admin.assign(clinic.admin, "t_open", "P-A")
    dsn = clinic.dsn("t_open", pw)
    windows: list = []
    view = ClinicOverviewView(overview_loader(dsn), open_patient=patient_opener(dsn, windows=windows))
    qtbot.addWidget(view)
    view.show()
    view.reload()
    qtbot.waitUntil(lambda: view.table.rowCount() == 1 and view.open_button.isEnabled(), timeout=10_000)
    view.activateWindow()
    view.table.setFocus()
    qtbot.keyClick(view.table, Qt.Key.Key_Return)
    assert len(windows) == 1
    window = windows[0]
    qtbot.waitUntil(lambda: window.progress is not None and window.progress.table.rowCount() == 3, timeout=15_000)
    yield home, window
    # Closed (and so deleted: WA_DeleteOnClose) while Qt is whole, unless the test closed it.
    import shiboken6
    from PySide6.QtCore import QCoreApplication, QEvent

    if shiboken6.isValid(window):
        window.close()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


def test_the_patient_opens_on_the_homes_progress_from_the_server(opened_patient, qtbot, tmp_path):
    home, window = opened_patient
    assert "3 sessions from the clinic server" in window.status.text()
    with Database.open(home.db_path) as db:
        at_home = patient_sessions(db, home.patient_id)
    shown = [window.progress.table.item(r, 0).text() for r in range(window.progress.table.rowCount())]
    assert len(shown) == len(at_home)
    # The report is the home's, written from the copy.
    out = tmp_path / "clinic-report.pdf"
    window.progress.write_report(str(out))
    qtbot.waitUntil(out.exists, timeout=30_000)
    assert out.read_bytes().startswith(b"%PDF")


def test_a_program_saved_in_the_patients_window_reaches_the_home(opened_patient, qtbot):
    from PySide6.QtWidgets import QApplication

    home, window = opened_patient
    window.program_button.click()
    editor = window.editor
    qtbot.waitUntil(editor.save_button.isEnabled, timeout=10_000)
    editor.rows[0].chosen.setChecked(True)
    editor.rows[0].reps.setValue(12)
    editor.notes.setPlainText("From the clinic: slowly")
    editor.save_button.click()
    qtbot.waitUntil(lambda: "saved on the clinic server" in window.status.text(), timeout=10_000)
    with Database.open(window.ctx.db_path) as copy:  # the window's own copy follows
        assert programs(copy, window.ctx.patient_id)[-1].notes == "From the clinic: slowly"
    with Database.open(home.db_path) as db:
        assert sync(db, home.credential, home.credential_file).programs_received == 1
        got = programs(db, home.patient_id)[-1]
    assert got.origin == "clinic" and got.notes == "From the clinic: slowly"
    assert got.exercises[0].protocol == editor.rows[0].protocol and got.exercises[0].repetitions == 12
    QApplication.processEvents()


def test_closing_the_window_deletes_the_copy(opened_patient, qtbot):
    from PySide6.QtCore import Qt

    _home, window = opened_patient
    folder = window.copy.db_path.parent
    assert folder.exists()
    window.activateWindow()
    qtbot.keyClick(window, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not folder.exists(), timeout=10_000)


def test_screenshot_of_the_patients_window(opened_patient, qtbot):
    """The patient's window as the therapist sees it, for the screenshot set (out/screenshots)."""
    from pathlib import Path

    _home, window = opened_patient
    window.resize(1400, 900)
    qtbot.wait(300)
    out = Path("out/screenshots")
    out.mkdir(parents=True, exist_ok=True)
    assert window.grab().save(str(out / "clinic-patient.png"))


def test_a_window_closed_before_its_copy_arrived_leaves_no_patient_data_behind(qtbot, tmp_path, monkeypatch):
    import threading

    from app.views.clinic_patient import ClinicPatientWindow
    from assessment.clinic.errors import ClinicError

    monkeypatch.setenv("GLOVE_REHAB_SETTINGS", str(tmp_path / "settings.ini"))
    started, release = threading.Event(), threading.Event()

    def slow_connect():  # a server that answers late, then not at all
        started.set()
        release.wait(10)
        raise ClinicError("the connection to the clinic server was lost")

    window = ClinicPatientWindow(slow_connect, "P-A", "Ann Example")
    window.show()
    assert started.wait(10)
    folder = window.folder
    assert folder.exists()
    threading.Timer(0.3, release.set).start()
    window.close()  # while the copy is still on its way
    assert not folder.exists()
