"""The program's translations without Qt: the languages offered, a marker for texts, and a reader of the .ts files.

The window translates with Qt (``tr()`` and the compiled ``.qm`` files, :mod:`app.i18n`); the PDF report and the
texts that live in this layer (protocol titles, cue sentences) cannot import Qt, so they are marked with
:func:`QT_TRANSLATE_NOOP` (extracted by ``pyside6-lupdate``, which knows the name) or looked up with
:meth:`Catalog.translate` (``translate("Context", "text")``, which lupdate extracts too), and read here from the
same ``resources/translations/glove_rehab_<code>.ts`` files the ``.qm`` files are compiled from: one set of
translations for the window and the report.

Numbers and dates in the report follow the language's conventions (:func:`format_number`, :func:`format_date`),
the same as Qt's default locale for that language in the window (``QLocale("de")``: ``12,5``, ``15.12.26``).
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from contextlib import contextmanager
from datetime import date, datetime
from functools import lru_cache
from pathlib import Path

from resources import path as resource_path

#: The languages offered: code -> the language's own name (shown in its own language, so anyone finds theirs).
LANGUAGES = {"en": "English", "de": "Deutsch", "es": "Español"}
#: The language the source texts are written in (it needs no translation file).
SOURCE_LANGUAGE = "en"
TRANSLATIONS_FOLDER = "translations"

# The language's decimal separator and short date, as Qt's default locale of the language writes them
# (QLocale("en") is en_US: 12.5, 12/15/26; "de": 12,5, 15.12.26; "es": 12,5, 15/12/26).
_DECIMAL = {"en": ".", "de": ",", "es": ","}
_SHORT_DATE = {"en": "{d.month}/{d.day}/{yy}", "de": "{d.day:02d}.{d.month:02d}.{yy}", "es": "{d.day}/{d.month}/{yy}"}


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - the name pyside6-lupdate looks for
    """Mark ``text`` for translation in ``context`` and give it back unchanged (translated where it is shown)."""
    return text


def ts_file(language: str) -> Path:
    """The translation source of ``language`` (``resources/translations/glove_rehab_<code>.ts``)."""
    return resource_path(f"{TRANSLATIONS_FOLDER}/glove_rehab_{language}.ts")


def read_ts(file: str | Path) -> dict[tuple[str, str], str]:
    """The finished translations of a Qt Linguist .ts file: ``(context, source) -> translation``.

    Unfinished, vanished and obsolete entries are left out (the source text is then shown, as Qt does).
    """
    table: dict[tuple[str, str], str] = {}
    root = ET.parse(file).getroot()
    for context in root.iter("context"):
        name = context.findtext("name", "")
        for message in context.iter("message"):
            translation = message.find("translation")
            if translation is None or translation.get("type") in ("unfinished", "vanished", "obsolete"):
                continue
            if translation.text:
                table[(name, message.findtext("source", ""))] = translation.text
    return table


class Catalog:
    """The translations of one language, for Qt-free code.

    Parameters
    ----------
    language : a code of :data:`LANGUAGES`; the source language (or one without a file) translates nothing.
    """

    def __init__(self, language: str = SOURCE_LANGUAGE):
        if language not in LANGUAGES:
            raise ValueError(f"unknown language {language!r}: choose one of {', '.join(LANGUAGES)}")
        self.language = language
        self._table = {} if language == SOURCE_LANGUAGE else read_ts(ts_file(language))

    def translate(self, context: str, text: str) -> str:
        """``text`` (as written in the source, in ``context``) in this catalog's language, else as it is."""
        return self._table.get((context, text), text)

    def number(self, value: float, decimals: int = 1) -> str:
        """``value`` with ``decimals`` digits after the language's decimal separator (:func:`format_number`)."""
        return format_number(value, decimals, self.language)

    def date(self, when: date | datetime) -> str:
        """``when`` in the language's short date (:func:`format_date`)."""
        return format_date(when, self.language)


@lru_cache(maxsize=None)
def catalog(language: str = SOURCE_LANGUAGE) -> Catalog:
    """The (cached) :class:`Catalog` of ``language``."""
    return Catalog(language)


# The language this layer writes its texts in (the report's, the summaries' words): English unless the window
# (app.i18n.apply_language) or a report (:func:`use_language`) says otherwise. A plain module value, not a context
# variable: the window's background jobs run in pool threads and must write the window's language.
_active = [SOURCE_LANGUAGE]


def set_language(language: str) -> None:
    """Make ``language`` (a code of :data:`LANGUAGES`) the one :func:`translate` writes."""
    if language not in LANGUAGES:
        raise ValueError(f"unknown language {language!r}: choose one of {', '.join(LANGUAGES)}")
    _active[0] = language


def current_language() -> str:
    """The language :func:`translate` writes now."""
    return _active[0]


@contextmanager
def use_language(language: str) -> Iterator[Catalog]:
    """``with use_language("de"):`` texts, numbers of :func:`translate` and :func:`number` in German; the language
    of before afterwards."""
    before = _active[0]
    set_language(language)
    try:
        yield catalog(language)
    finally:
        _active[0] = before


def translate(context: str, text: str) -> str:
    """``text`` (marked in ``context``: lupdate extracts ``translate("Context", "text")``) in the current
    language (:func:`current_language`)."""
    return catalog(_active[0]).translate(context, text)


def number(text: str) -> str:
    """A number already formatted (``"12.5"``, ``"12.5 %"``) with the current language's decimal separator."""
    sep = _DECIMAL.get(_active[0], ".")
    return text if sep == "." else text.replace(".", sep)


def format_number(value: float, decimals: int, language: str = SOURCE_LANGUAGE) -> str:
    """``value`` rounded to ``decimals`` digits, written with the decimal separator of ``language`` (``12,5``)."""
    text = f"{value:.{decimals}f}"
    return text.replace(".", _DECIMAL.get(language, "."))


def format_date(when: date | datetime, language: str = SOURCE_LANGUAGE) -> str:
    """``when`` in the short date of ``language``: en ``12/15/26``, de ``15.12.26``, es ``15/12/26``."""
    return _SHORT_DATE.get(language, _SHORT_DATE["en"]).format(d=when, yy=f"{when.year % 100:02d}")


# --- messages made from marked templates (glove.messages) -----------------------------------------------------

_FIELD = re.compile(r"\{([a-z_]+)\}")
_NUMBER = re.compile(r"[-+]?\d+\.\d+")  # a parameter that is one decimal number


@lru_cache(maxsize=None)
def _templates(language: str, context: str) -> tuple[tuple[re.Pattern, str], ...]:
    """The templates of ``context`` (sources with a ``{field}``) that ``language`` translates, as patterns that
    read an English message back into its fields, the most specific (most literal characters) first."""
    out = []
    for (ctx, source), text in catalog(language)._table.items():
        if ctx != context or not _FIELD.search(source):
            continue
        parts, pos = [], 0
        for field in _FIELD.finditer(source):
            parts.append(re.escape(source[pos:field.start()]))
            name = field.group(1)
            parts.append(f"(?P<{name}>.+?)" if f"(?P<{name}>" not in "".join(parts) else f"(?P={name})")
            pos = field.end()
        parts.append(re.escape(source[pos:]))
        literal = len(_FIELD.sub("", source))
        out.append((literal, re.compile("".join(parts), re.DOTALL), text))
    out.sort(key=lambda item: -item[0])
    return tuple((pattern, text) for _, pattern, text in out)


def translate_message(text: str, contexts: tuple[str, ...] = ("glove",)) -> str:
    """A message of the Qt-free layer (English, as the command line prints it) in the current language.

    ``text`` is either a marked text of one of ``contexts`` itself (a segment's plain name) or made from a
    marked template (:mod:`glove.messages`): the template is found by reading the message back, translated, and
    filled with the message's own parameters, each translated in turn (a nested message, a marked word) and
    numbers written with the language's decimal separator. A message made from no marked template comes back
    as it is (English), never half translated.
    """
    language = _active[0]
    if language == SOURCE_LANGUAGE or not text:
        return text
    table = catalog(language)._table
    for context in contexts:
        if (context, text) in table:
            return table[(context, text)]
    for context in contexts:
        for pattern, translation in _templates(language, context):
            found = pattern.fullmatch(text)
            if found:
                fields = {k: _translate_field(v, contexts) for k, v in found.groupdict().items()}
                # A nested {message} must be a marked one itself (glove.messages): else this is not its template.
                if "message" in fields and fields["message"] == found.group("message"):
                    continue
                return translation.format(**fields)
    return text


def _translate_field(value: str, contexts: tuple[str, ...]) -> str:
    """One parameter of a message: a marked text or message translated, else its numbers localised."""
    translated = translate_message(value, contexts)
    if translated != value:
        return translated
    # Only a parameter that is a number as a whole: a port's or a file's name keeps its points.
    return number(value) if _NUMBER.fullmatch(value) else value
