"""The window's language: which one (the ``UI_LANGUAGE`` setting, else the system's), its translators, its locale.

:func:`apply_language` installs Glove Rehab's translations (``resources/translations/glove_rehab_<code>.qm``,
compiled from the .ts files with ``make translations``) and Qt's own (``qtbase_<code>.qm``, so standard buttons
such as Close and Cancel are translated too), and makes the language's locale the default, so numbers and dates
are written the way the patient reads them (:func:`number`, :func:`short_date`: ``12,5`` and ``15.12.26`` in
German). It must run before the window is built: texts are translated when a widget is made, so a language
chosen later takes effect when the window is built again (:func:`app.gui.open_main_window`).
"""

from __future__ import annotations

from datetime import date, datetime

from PySide6.QtCore import QCoreApplication, QDate, QLibraryInfo, QLocale, QSettings, QTranslator

from app import settings as keys
from assessment.translations import LANGUAGES, SOURCE_LANGUAGE, TRANSLATIONS_FOLDER, set_language, translate_message
from resources import path as resource_path

__all__ = ["LANGUAGES", "apply_language", "chosen_language", "current_language", "date_edit_format", "message",
           "number", "short_date", "system_language"]

_installed: list[QTranslator] = []  # kept alive while installed (Qt does not own them)
_current = [SOURCE_LANGUAGE]  # the language applied last


def system_language() -> str:
    """The system locale's language when it is one of :data:`LANGUAGES`, else English."""
    code = QLocale.system().name().split("_")[0]
    return code if code in LANGUAGES else SOURCE_LANGUAGE


def chosen_language(settings: QSettings, override: str | None = None) -> str:
    """The language of the window: ``override`` (``--language``), else the ``UI_LANGUAGE`` setting, else
    (empty or unknown) the system's (:func:`system_language`)."""
    for code in (override, keys.read(settings, keys.UI_LANGUAGE)):
        if code in LANGUAGES:
            return code
    return system_language()


def _locale(language: str) -> QLocale:
    """The locale of ``language``: the system's own when it speaks that language (its country's dates), else
    the language's default; group separators left out (``1234,5``: the way the report writes numbers)."""
    system = QLocale.system()
    locale = system if system.name().split("_")[0] == language else QLocale(language)
    locale.setNumberOptions(QLocale.NumberOption.OmitGroupSeparator)
    return locale


def apply_language(language: str) -> str:
    """Install the translators of ``language`` (replacing any installed before) and make its locale the default.

    Returns the language applied (English for an unknown code). Call it before the widgets are made.
    """
    app = QCoreApplication.instance()
    if language not in LANGUAGES:
        language = SOURCE_LANGUAGE
    for translator in _installed:
        if app is not None:
            app.removeTranslator(translator)
    _installed.clear()
    if language != SOURCE_LANGUAGE:
        ours = QTranslator()
        if not ours.load(str(resource_path(f"{TRANSLATIONS_FOLDER}/glove_rehab_{language}.qm"))):
            raise FileNotFoundError(f"the translations of {language!r} cannot be read (run `make translations`)")
        qt_own = QTranslator()
        # Qt's standard buttons and dialogs; a Qt without its translations still shows ours.
        qt_loaded = qt_own.load(f"qtbase_{language}", QLibraryInfo.path(QLibraryInfo.LibraryPath.TranslationsPath))
        for translator in (ours, qt_own) if qt_loaded else (ours,):
            if app is not None:
                app.installTranslator(translator)
            _installed.append(translator)
    QLocale.setDefault(_locale(language))
    _localize_plot_ticks()
    _current[0] = language
    set_language(language)  # the words the Qt-free layer writes for the window (assessment.summaries)
    return language


def _localize_plot_ticks() -> None:
    """The plots' tick labels with the default locale's decimal separator: pyqtgraph writes a point whatever the
    locale (read at each redraw, so a language chosen later applies). Installed once."""
    import pyqtgraph as pg

    if getattr(pg.AxisItem.tickStrings, "_localized", False):
        return
    plain = pg.AxisItem.tickStrings

    def tick_strings(self, values, scale, spacing):
        strings = plain(self, values, scale, spacing)
        point = QLocale().decimalPoint()
        return strings if point == "." else [s.replace(".", point) for s in strings]

    tick_strings._localized = True
    pg.AxisItem.tickStrings = tick_strings


def current_language() -> str:
    """The language applied last (:func:`apply_language`; English before any): the PDF report is written in it."""
    return _current[0]


def number(value: float, decimals: int = 1) -> str:
    """``value`` in the default locale with ``decimals`` digits: ``12.5`` in English, ``12,5`` in German."""
    return QLocale().toString(float(value), "f", int(decimals))


def short_date(when: date | datetime | QDate) -> str:
    """``when`` in the default locale's short date format (``12/15/26``, ``15.12.26``, ``15/12/26``)."""
    if not isinstance(when, QDate):
        when = QDate(when.year, when.month, when.day)
    return QLocale().toString(when, QLocale.FormatType.ShortFormat)


def message(text: str) -> str:
    """A message of the engine or of the Qt-free layers (English: what the log and the command line print) in
    the window's language (:func:`assessment.translations.translate_message`, contexts ``engine``, ``glove`` and
    ``sessions``); a message made from no marked text as it came."""
    return translate_message(text, ("engine", "glove", "sessions"))


def date_edit_format() -> str:
    """The default locale's short date format with a four-digit year, for a date a person types or picks
    (``dd.MM.yyyy`` in German, ``M/d/yyyy`` in English, ``d/M/yyyy`` in Spanish): a two-digit year is ambiguous
    in an editor."""
    fmt = QLocale().dateFormat(QLocale.FormatType.ShortFormat)
    return fmt if "yyyy" in fmt else fmt.replace("yy", "yyyy")
