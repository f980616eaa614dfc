"""Opening the desktop application (the ``glove-rehab`` command with no subcommand)."""

from __future__ import annotations

import sys


def prepare_qt() -> None:
    """What must be set before the QApplication exists: OpenGL contexts shared between the 3D views
    (pyqtgraph's shader programs are created once and used by every GL widget)."""
    from PySide6.QtCore import QCoreApplication, Qt

    QCoreApplication.setAttribute(Qt.ApplicationAttribute.AA_ShareOpenGLContexts)


def _application():
    """The one QApplication (made if there is none yet), named and styled for Glove Rehab."""
    from PySide6.QtWidgets import QApplication

    from app.settings import APPLICATION, ORGANIZATION
    from app.style import apply_style
    from glove.version import __version__

    if QApplication.instance() is None:
        prepare_qt()
    app = QApplication.instance() or QApplication(sys.argv[:1])
    app.setOrganizationName(ORGANIZATION)
    app.setApplicationName(APPLICATION)
    app.setApplicationVersion(__version__)
    apply_style(app)
    return app


def overview_loader(dsn: str, ca_file: str | None = None):
    """A function that reads the overview on a new verified connection of ``dsn`` (the therapist's login)."""
    def load() -> list[dict]:
        from assessment.clinic.connect import connect_admin
        from assessment.clinic.overview import overview

        with connect_admin(dsn, ca_file) as conn:  # verify-full TLS; autocommit, read only here
            return overview(conn)

    return load


def patient_opener(dsn: str, ca_file: str | None = None, windows: list | None = None):
    """A function that opens an overview row's patient in a :class:`ClinicPatientWindow` on ``dsn`` (the
    therapist's login); the windows opened are kept in ``windows`` (Qt must not lose the last reference)."""
    windows = [] if windows is None else windows

    def connect():
        from assessment.clinic.connect import connect_admin

        return connect_admin(dsn, ca_file)

    def open_patient(row: dict):
        from app.views.clinic_patient import ClinicPatientWindow

        window = ClinicPatientWindow(connect, row["code"], row["name"])
        windows[:] = [w for w in windows if _alive(w)] + [window]
        window.resize(1400, 900)
        window.show()
        return window

    return open_patient


def _alive(widget) -> bool:
    import shiboken6

    return shiboken6.isValid(widget)


def run_clinic_view(dsn: str, ca_file: str | None = None) -> int:
    """The therapist's clinic view in a window of its own (``glove-rehab clinic`` with no action); a patient
    opens in a window of their own."""
    from app.views.clinic_overview import ClinicOverviewView

    app = _application()
    view = ClinicOverviewView(overview_loader(dsn, ca_file), open_patient=patient_opener(dsn, ca_file))
    view.resize(1400, 800)
    view.show()
    view.reload()
    return int(app.exec())


def run(db_path: str | None = None, settings_path: str | None = None, sim_speed: str = "1") -> int:
    """Create the Qt application and the main window, run until it closes; the exit code."""
    from app.context import AppContext
    from app.main_window import MainWindow
    from app.settings import open_settings

    app = _application()
    ctx = AppContext(open_settings(settings_path), db_path, sim_speed)
    window = MainWindow(ctx)
    window.show()
    code = int(app.exec())
    # Destroy the window (and its OpenGL surfaces) while Qt is whole, not during interpreter shutdown.
    from PySide6.QtCore import QCoreApplication, QEvent

    window.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    return code
