"""The clinic sync in the status bar: absent without a clinic credential; with one, the background sync's
state ("2 sessions waiting to upload", and why), while the window stays responsive."""

from __future__ import annotations

from assessment.clinic import credentials
from assessment.clinic.local_server import free_port
from tests.clinic.home_seed import PATIENT, make_home


def test_without_a_clinic_server_the_window_shows_no_sync_state(make_window):
    window = make_window()
    assert window.sync_status.isHidden() and window.sync_status.sync is None


def test_an_unreachable_clinic_server_is_said_and_the_sessions_wait(qtbot, db_path, tmp_path):
    from app.widgets.sync_status import SyncStatusLabel

    make_home(db_path, 2, seconds=1.0)
    cred = credentials.HomeCredential(host="localhost", port=free_port(), dbname="clinic", user="home_x",
                                      password="x", ca_pem="-----BEGIN CERTIFICATE-----\n", patient_id="0",
                                      patient_code="P", local_patient=PATIENT)
    credentials.save(cred, credentials.credential_path(db_path))
    label = SyncStatusLabel(db_path, interval_s=0.1, poll_ms=50)
    qtbot.addWidget(label)
    try:
        qtbot.waitUntil(lambda: "waiting to upload" in label.text(), timeout=10_000)
        assert label.text().startswith("Clinic: 2 sessions waiting to upload")
        assert "cannot be reached" in label.text()
    finally:
        assert label.stop(5.0)
