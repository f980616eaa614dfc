"""The therapist's clinic view against the test server: the assigned patients only (the server's row-level
security), every figure and flag in words, keyboard operable, and a refused login said plainly."""

from __future__ import annotations

import uuid
from datetime import timedelta

import pytest

from assessment.clinic import admin
from tests.clinic.test_overview import INSERT

pytest.importorskip("pytestqt")


@pytest.fixture
def therapist_view(clinic, qtbot):
    from app.gui import overview_loader
    from app.views.clinic_overview import ClinicOverviewView

    a = clinic.admin
    now = a.execute("SELECT now()").fetchone()[0]
    falling = admin.add_patient(a, "P-1", "Ann Falling")
    admin.add_patient(a, "P-2", "Bob Never")
    other = admin.add_patient(a, "P-3", "Cy Elsewhere")
    for k in range(12):  # two sessions a day over 6 days, TAM falling 1 % of norm a day
        t = now - timedelta(days=k / 2, hours=1)
        a.execute(INSERT, (str(uuid.uuid4()), falling, t, 70.0 + k / 2, 0.9, 0))
    a.execute(INSERT, (str(uuid.uuid4()), other, now - timedelta(hours=2), 50.0, 0.7, 0))
    pw = admin.add_therapist(a, "t_view", "Dr View")
    admin.assign(a, "t_view", "P-1")
    admin.assign(a, "t_view", "P-2")
    view = ClinicOverviewView(overview_loader(clinic.dsn("t_view", pw)))
    qtbot.addWidget(view)
    view.show()
    return view


def _cells(view) -> list[list[str]]:
    t = view.table
    return [[t.item(r, c).text() for c in range(t.columnCount())] for r in range(t.rowCount())]


def test_the_view_lists_the_assigned_patients_with_their_figures_in_words(therapist_view, qtbot):
    from PySide6.QtCore import Qt

    view = therapist_view
    view.reload()
    qtbot.waitUntil(lambda: view.table.rowCount() == 2, timeout=10_000)
    rows = _cells(view)
    assert [r[0] for r in rows] == ["P-1  Ann Falling", "P-2  Bob Never"]  # not P-3: not assigned
    ann, bob = rows
    assert ann[2] == str(view.rows[0]["sessions_this_week"]) and 0 < int(ann[2]) <= 12  # this UTC week
    assert ann[3] == "no program"
    assert ann[5].startswith("falling ") and ann[5].endswith("% of norm a week")
    assert abs(float(ann[5].split()[1]) - 7.0) < 0.5  # 1 % a day
    assert "declining" in ann[6]
    assert bob[1] == "never" and bob[4] == "no figure" and bob[5] == "too few sessions"
    assert "missed sessions" in bob[6]
    assert view.status.text().startswith("2 patients, 2 needing attention")
    # The keyboard: the table has the focus on the first patient, Down moves, F5 reloads.
    assert view.table.hasFocus() or view.table.currentRow() == 0
    view.table.setFocus()
    qtbot.keyClick(view.table, Qt.Key.Key_Down)
    assert view.table.currentRow() == 1
    view.table.setRowCount(0)
    view.activateWindow()
    qtbot.waitUntil(view.isActiveWindow, timeout=5_000)
    qtbot.keyClick(view.table, Qt.Key.Key_F5)
    qtbot.waitUntil(lambda: view.table.rowCount() == 2, timeout=10_000)


def test_a_refused_login_is_said_in_the_status_line(clinic, qtbot):
    from app.gui import overview_loader
    from app.views.clinic_overview import ClinicOverviewView

    admin.add_therapist(clinic.admin, "t_wrong", "Dr Wrong")
    view = ClinicOverviewView(overview_loader(clinic.dsn("t_wrong", "not the password")))
    qtbot.addWidget(view)
    view.reload()
    qtbot.waitUntil(lambda: view.status.text().startswith("✖ Cannot read the clinic server"), timeout=10_000)
    assert view.table.rowCount() == 0 and view.reload_button.isEnabled()


def test_clinic_with_no_action_and_no_connection_says_what_to_give(capsys, monkeypatch):
    from app.cli import main

    monkeypatch.delenv("GLOVE_REHAB_CLINIC_DSN", raising=False)
    assert main(["clinic"]) == 2
    assert "--dsn" in capsys.readouterr().err
