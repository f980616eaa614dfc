"""The clinic sync in the status bar: "3 sessions waiting to upload", and the background sync behind it.

Shown only when this computer has a clinic credential beside its session database (``glove-rehab sync
--setup``); with none, the window is as it was. The sync runs in
:class:`assessment.clinic.sync.BackgroundSync`'s own thread with its own database connection, so a session
being recorded never waits for it; this widget only reads its status, on a timer of the GUI thread (the
status is a small immutable object read under a lock), and wakes it when a session has been stored.
"""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QTimer
from PySide6.QtWidgets import QLabel, QWidget

from assessment.clinic.credentials import credential_path

POLL_MS = 2000
INTERVAL_S = 300.0


class SyncStatusLabel(QLabel):
    """The sync state for the status bar; :meth:`stop` ends the background sync (on closing the window)."""

    def __init__(self, db_path: str | Path, parent: QWidget | None = None, *, interval_s: float = INTERVAL_S,
                 poll_ms: int = POLL_MS):
        super().__init__(parent)
        self.setAccessibleName(self.tr("clinic sync state"))
        self.sync = None  # assessment.clinic.sync.BackgroundSync, when a credential is set up
        if not credential_path(db_path).exists():
            self.hide()
            return
        # The PostgreSQL driver is loaded only where a clinic server is set up.
        from assessment.clinic.sync import BackgroundSync

        self.setText(self.tr("Clinic: checking…"))
        self.sync = BackgroundSync(db_path, interval_s=interval_s)
        self.sync.start()
        self.timer = QTimer(self)
        self.timer.setInterval(poll_ms)
        self.timer.timeout.connect(self.refresh)
        self.timer.start()

    def refresh(self) -> None:
        status = None if self.sync is None else self.sync.status
        if status is not None:
            self.setText(self.tr("Clinic: {status}").format(status=status.describe()))

    def wake(self) -> None:
        """A session was stored: send it soon."""
        if self.sync is not None:
            self.sync.wake()

    def stop(self, timeout_s: float = 5.0) -> bool:
        return True if self.sync is None else self.sync.stop(timeout_s)
