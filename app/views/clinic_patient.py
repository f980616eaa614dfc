"""One patient opened from the clinic overview: the same progress view and report as at the patient's home,
from the clinic server's data, and the home program, edited here and sent to the home at its next sync.

The window copies the patient's rows from the server into a private temporary database
(:mod:`assessment.clinic.patient_copy`, in the background, on the therapist's own login) and shows the home's
:class:`~app.views.progress.ProgressView` on it: every figure, trend, detail and the PDF report come from
the same code as at home. A program saved here goes to the server (:func:`send_program`: the policies admit
only assigned patients) and into the copy, so the adherence shown follows it; the home applies it at its next
sync. Closing the window deletes the copy.
"""

from __future__ import annotations

import shutil
from pathlib import Path
from typing import Callable

from PySide6.QtCore import Qt
from PySide6.QtGui import QCloseEvent, QKeyEvent
from PySide6.QtWidgets import QHBoxLayout, QLabel, QPushButton, QVBoxLayout, QWidget

from app.background import run_in_background
from app.context import AppContext
from app.settings import open_settings

# A connection of the therapist's login, opened on demand in a worker thread (it is closed after each use).
Connect = Callable[[], "object"]


def copy_from_server(connect: Connect, code: str, folder: Path):
    """Copy the patient ``code`` into ``folder`` (private); the :class:`PatientCopy` (runs in a worker)."""
    from assessment.clinic.patient_copy import copy_patient

    with connect() as conn:
        return copy_patient(conn, code, folder / "patient.sqlite3")


def send_to_server(connect: Connect, code: str, db_path, patient_id: int, program) -> None:
    """Store ``program`` on the server for the home, then in the copy (runs in a worker)."""
    from app.program_data import save_program
    from assessment.clinic.programs_sync import send_program

    with connect() as conn:
        stored = send_program(conn, code, program)
    save_program(db_path, patient_id, stored)


class ClinicPatientWindow(QWidget):
    """A patient of the clinic overview in a window of its own.

    Parameters
    ----------
    connect : callable
        Opens a verified connection of the therapist's login (a context manager); called in worker threads.
    code, name : str
        The patient's clinic code and display name.
    """

    def __init__(self, connect: Connect, code: str, name: str, parent: QWidget | None = None):
        super().__init__(parent)
        self.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        self.connect_server = connect
        self.code = code
        self.copy = None
        self.ctx: AppContext | None = None
        self.progress = None
        self.setWindowTitle(self.tr("Glove Rehab: {code} {name} (clinic)").format(code=code, name=name))
        heading = QLabel(f"{code}  {name}")
        heading.setObjectName("heading")
        self.status = QLabel(self.tr("Reading this patient's sessions from the clinic server…"))
        self.status.setWordWrap(True)
        self.status.setAccessibleName(self.tr("patient window status"))
        self.program_button = QPushButton(self.tr("Home &program…"))
        self.program_button.setToolTip(self.tr("Set or change this patient's home program; it reaches their home "
                                               "at its next upload (Alt+P)"))
        self.program_button.setEnabled(False)
        self.program_button.clicked.connect(self.edit_program)
        self.close_button = QPushButton(self.tr("&Close"))
        self.close_button.clicked.connect(self.close)
        top = QHBoxLayout()
        top.addWidget(heading, 1)
        top.addWidget(self.program_button)
        top.addWidget(self.close_button)
        self.body = QVBoxLayout(self)
        self.body.addLayout(top)
        self.body.addWidget(self.status)
        # The folder is the window's from the start: closed before the copy arrived, the window still removes it.
        from assessment.clinic.patient_copy import private_copy_dir

        self.folder = private_copy_dir()
        run_in_background(lambda: copy_from_server(self.connect_server, code, self.folder), self._show_copy,
                          self._copy_failed, context=self)

    def _copy_failed(self, message: str) -> None:
        self.status.setText("✖ " + self.tr("Cannot read this patient from the clinic server: {error}").format(
            error=message))

    def _show_copy(self, copy) -> None:
        from app.views.progress import ProgressView

        self.copy = copy
        self.ctx = AppContext(open_settings(), copy.db_path, parent=self)
        self.ctx.set_patient(copy.patient_id, copy.name)
        self.progress = ProgressView(self.ctx)
        self.body.addWidget(self.progress, 1)
        self.progress.reload()
        self.program_button.setEnabled(True)
        # Singular and plural by hand: English, German and Spanish all have just these two forms.
        if copy.sessions == 1:
            sessions = self.tr("1 session from the clinic server, as uploaded by the patient's home.")
        else:
            sessions = self.tr("{n} sessions from the clinic server, as uploaded by the patient's home.").format(
                n=copy.sessions)
        self.status.setText(sessions + " " + self.tr("A program you save here reaches the home at its next upload."))

    def edit_program(self) -> None:
        """The home program editor, saving to the server (and to this window's copy)."""
        from app.widgets.program_editor import ProgramEditor

        if self.ctx is None:
            return
        ctx, code = self.ctx, self.code

        def store(program) -> None:
            send_to_server(self.connect_server, code, ctx.db_path, ctx.patient_id, program)

        editor = ProgramEditor(ctx, store=store, parent=self)
        editor.setWindowModality(Qt.WindowModality.WindowModal)
        editor.accepted.connect(lambda: self.status.setText(
            self.tr("The program is saved on the clinic server; it reaches the patient's home at its next upload.")))
        editor.open()
        self.editor = editor

    def keyPressEvent(self, event: QKeyEvent) -> None:  # noqa: N802 - Qt's name
        if event.key() == Qt.Key.Key_Escape:  # Escape closes the window (what its children do not use)
            self.close()
            return
        super().keyPressEvent(event)

    def closeEvent(self, event: QCloseEvent) -> None:  # noqa: N802 - Qt's name
        from app.background import wait_for_background

        # The copy's job and the progress view's read the folder: let them end, then remove it (the copy, or
        # whatever part of it a copy still running when the window closed has written).
        wait_for_background()
        if self.progress is not None:
            self.progress.setParent(None)
            self.progress.deleteLater()
            self.progress = None
        shutil.rmtree(self.folder, ignore_errors=True)
        self.copy = None
        super().closeEvent(event)
