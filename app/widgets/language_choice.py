"""The choice of the window's language: a large list of the languages, each in its own name, and the system's.

Choosing writes ``UI_LANGUAGE`` and emits :attr:`LanguageChoice.language_chosen` with the code ("" for the
system's language); the main window is then built again in that language (``MainWindow.language_chosen``,
:func:`app.gui.open_main_window`), so the change takes effect at once.
"""

from __future__ import annotations

from PySide6.QtCore import QSettings, Signal
from PySide6.QtWidgets import QComboBox, QWidget

from app import settings as keys
from app.i18n import LANGUAGES


class LanguageChoice(QComboBox):
    """The languages, by their own names (``Deutsch``, ``Español``), first "the system's language".

    Parameters
    ----------
    settings : where ``UI_LANGUAGE`` is read and written.
    """

    language_chosen = Signal(str)  # the code chosen, "" for the system's language

    def __init__(self, settings: QSettings, parent: QWidget | None = None):
        super().__init__(parent)
        self.settings = settings
        self.setAccessibleName(self.tr("language of the window"))
        self.setMinimumHeight(44)  # a large target for a weak hand
        self.addItem(self.tr("The computer's language"), "")
        for code, name in LANGUAGES.items():
            self.addItem(name, code)
        i = self.findData(keys.read(settings, keys.UI_LANGUAGE))
        self.setCurrentIndex(max(i, 0))
        self.activated.connect(self._chosen)  # by the user only, not when set from the settings

    @property
    def code(self) -> str:
        return str(self.currentData())

    def _chosen(self, _index: int) -> None:
        if self.code == keys.read(self.settings, keys.UI_LANGUAGE):
            return
        keys.write(self.settings, keys.UI_LANGUAGE, self.code)
        self.language_chosen.emit(self.code)
