"""The glove layer's words for people, marked so that the window can show them in the patient's language.

``glove/`` imports no Qt and nothing of ``assessment/``: its messages (a serial port gone, a malformed
recording, a calibration problem, a segment's plain name) are written in English, which is what the command
line and the logs print. Each such text is written once as a template in context :data:`CONTEXT`,
``QT_TRANSLATE_NOOP("glove", "no hello from a glove on {port} within {seconds} s ...")``, and filled with
``str.format``: ``pyside6-lupdate`` extracts the template into the .ts files, and the window
(:func:`assessment.translations.translate_message`) finds the template a message was made from, translates it
and fills the translation with the same parameters (those themselves marked words, such as a segment's name,
translated too; numbers with the language's decimal separator).

A placeholder named ``{message}`` holds a nested message: a template matches only when that one is a marked
message too, so that a generic template such as ``"{port}: {message}"`` never leaves a message half translated.
The other placeholders hold what needs no translation (names, numbers, the operating system's own words) or a
marked word.

A template's placeholders carry no format spec (``{seconds}``, not ``{seconds:.1f}``): the caller formats the
number first, so that the template read back from the .ts file matches the English message exactly.
"""

from __future__ import annotations

#: The translation context of every text of ``glove/``.
CONTEXT = "glove"


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 - the name pyside6-lupdate looks for
    """Mark ``text`` for translation in ``context`` and give it back unchanged (translated where it is shown)."""
    return text
