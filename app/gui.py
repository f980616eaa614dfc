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


def run_clinic_view(dsn: str, ca_file: str | None = None, language: str | None = None) -> int:
    """The therapist's clinic view in a window of its own (``glove-rehab clinic`` with no action); a patient
    opens in a window of their own."""
    from app.i18n import apply_language, chosen_language
    from app.settings import open_settings
    from app.views.clinic_overview import ClinicOverviewView

    app = _application()
    apply_language(chosen_language(open_settings(), language))
    view = ClinicOverviewView(overview_loader(dsn, ca_file), open_patient=patient_opener(dsn, ca_file))
    view.resize(1400, 800)
    view.show()
    view.reload()
    return int(app.exec())


def open_main_window(ctx_factory, language: str | None = None):
    """Build the main window in its language and show it; built again, in the new language, when the user
    chooses another (``MainWindow.language_chosen``: the old window is closed, which stops the glove).

    Parameters
    ----------
    ctx_factory : makes a new :class:`~app.context.AppContext` (each window has its own engine and signals).
    language : a code of :data:`app.i18n.LANGUAGES` for the first window (``--language``); None: the setting's.

    Returns
    -------
    A one-item list holding the window shown (the item is replaced when the window is built again).
    """
    from PySide6.QtWidgets import QApplication

    from app.i18n import apply_language, chosen_language
    from app.main_window import MainWindow

    shown: list = []

    def build(code: str | None) -> None:
        ctx = ctx_factory()
        apply_language(chosen_language(ctx.settings, code))  # before any widget is made: texts are read then
        window = MainWindow(ctx)
        window.language_chosen.connect(rebuild)
        window.show()
        shown[:] = [window]

    def rebuild(_code: str) -> None:
        old = shown[0]
        app = QApplication.instance()
        quits = app.quitOnLastWindowClosed()
        app.setQuitOnLastWindowClosed(False)  # between the two windows there is none
        old.close()  # saves its geometry and view, stops the glove
        build(None)  # the setting just written
        app.setQuitOnLastWindowClosed(quits)
        old.deleteLater()

    build(language)
    return shown


def run(db_path: str | None = None, settings_path: str | None = None, sim_speed: str = "1",
        language: str | None = None) -> int:
    """Create the Qt application and the main window (in ``language``, else the chosen one), run until it
    closes; the exit code."""
    from app.context import AppContext
    from app.settings import open_settings

    app = _application()
    shown = open_main_window(lambda: AppContext(open_settings(settings_path), db_path, sim_speed), language)
    code = int(app.exec())
    # Destroy the window (and its OpenGL surfaces) while Qt is whole, not during interpreter shutdown.
    from PySide6.QtCore import QCoreApplication, QEvent

    shown[0].deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    return code
