"""The About dialog: the program, its version (the one in :mod:`glove.version`), where the data lives, privacy."""

from __future__ import annotations

from html import escape
from pathlib import Path

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import QDialog, QDialogButtonBox, QLabel, QVBoxLayout, QWidget

from glove.version import __version__

PROGRAM_NAME = "Glove Rehab"
PRIVACY = QT_TRANSLATE_NOOP("AboutDialog", "Patient data stays on this computer: nothing is sent anywhere. The "
                            "session database and every "
                            "recording, calibration, export and report the program writes are readable by you only.")


HEADLINE = QT_TRANSLATE_NOOP("AboutDialog", "Hand rehabilitation at home after stroke, with an IMU data glove.")
DATA_FOLDER = QT_TRANSLATE_NOOP("AboutDialog", "Data folder:")
DATABASE = QT_TRANSLATE_NOOP("AboutDialog", "Session database:")
SETTINGS = QT_TRANSLATE_NOOP("AboutDialog", "Settings:")
PRIVACY_HEADING = QT_TRANSLATE_NOOP("AboutDialog", "Privacy:")


def about_text(db_path: Path, settings_file: str) -> str:
    """The dialog's text (rich text), in the window's language."""
    def tr(text: str) -> str:
        return escape(QCoreApplication.translate("AboutDialog", text))

    return (f"<h2>{PROGRAM_NAME} {escape(__version__)}</h2>"
            f"<p>{tr(HEADLINE)}</p>"
            f"<p><b>{tr(DATA_FOLDER)}</b> {escape(str(Path(db_path).parent))}<br>"
            f"<b>{tr(DATABASE)}</b> {escape(str(db_path))}<br>"
            f"<b>{tr(SETTINGS)}</b> {escape(settings_file)}</p>"
            f"<p><b>{tr(PRIVACY_HEADING)}</b> {tr(PRIVACY)}</p>")


class AboutDialog(QDialog):
    """Modal About box; Enter or Esc closes it."""

    def __init__(self, db_path: Path, settings_file: str, parent: QWidget | None = None):
        super().__init__(parent)
        self.setWindowTitle(self.tr("About {program}").format(program=PROGRAM_NAME))
        self.text = QLabel(about_text(db_path, settings_file))
        self.text.setTextFormat(Qt.TextFormat.RichText)
        self.text.setWordWrap(True)
        self.text.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse
                                          | Qt.TextInteractionFlag.TextSelectableByKeyboard)
        self.text.setAccessibleName(self.tr("about"))
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        buttons.button(QDialogButtonBox.StandardButton.Close).setDefault(True)
        layout = QVBoxLayout(self)
        layout.addWidget(self.text)
        layout.addWidget(buttons)
        self.setMinimumWidth(560)
