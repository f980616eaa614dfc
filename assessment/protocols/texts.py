"""The protocols' words, marked for translation: titles and cue sentences of ``resources/protocols.json``, the
rest between two sets, and the notes game's (:mod:`assessment.games.notes`).

lupdate cannot read JSON, so every text the protocols show is repeated here with the marker it extracts
(context ``protocols``); the window shows ``QCoreApplication.translate("protocols", text)`` and the report
``Catalog.translate("protocols", text)``. A test checks that the two lists stay the same
(``tests/assessment/test_translations.py``), and the game's too.
"""

from __future__ import annotations

from assessment.translations import QT_TRANSLATE_NOOP

CONTEXT = "protocols"

PROTOCOL_TEXTS = (
    QT_TRANSLATE_NOOP("protocols", "Fist clench"),
    QT_TRANSLATE_NOOP("protocols", 'Index point ("number one")'),
    QT_TRANSLATE_NOOP("protocols", "Range of motion: open and close every finger fully"),
    QT_TRANSLATE_NOOP("protocols", "Lay your hand flat on the table, fingers straight and together, and keep it "
                                   "still."),
    QT_TRANSLATE_NOOP("protocols", "Relax your hand on the table."),
    QT_TRANSLATE_NOOP("protocols", "Relax your hand."),
    QT_TRANSLATE_NOOP("protocols", "Make a fist: close all your fingers, thumb over them. Go!"),
    QT_TRANSLATE_NOOP("protocols", "Close your hand as tightly as you can: bend every finger fully. Go!"),
    QT_TRANSLATE_NOOP("protocols", "Open your hand as wide as you can: straighten and spread every finger. Go!"),
    QT_TRANSLATE_NOOP("protocols", "Point with your index finger: curl the other fingers in, keep the index "
                                   "straight. Go!"),
    QT_TRANSLATE_NOOP("protocols", "Hold it."),
    QT_TRANSLATE_NOOP("protocols", "Open your hand and relax."),
    QT_TRANSLATE_NOOP("protocols", "Rest."),
)

SET_REST_TEXT = QT_TRANSLATE_NOOP("protocols", "Rest for a moment. Set {next} of {sets} starts soon.")
"""The cue of a rest between sets (``next``: the set to come, ``sets``: their number)."""

#: The notes game's title and cue sentences (assessment.games.notes.TITLE, INSTRUCTIONS), shown like a protocol's.
GAME_TEXTS = (
    QT_TRANSLATE_NOOP("protocols", "Catch the notes (game)"),
    QT_TRANSLATE_NOOP("protocols", "A note! Close your hand to catch it."),
    QT_TRANSLATE_NOOP("protocols", "Hold it."),
    QT_TRANSLATE_NOOP("protocols", "Open your hand."),
    QT_TRANSLATE_NOOP("protocols", "Get ready for the next note."),
)


def protocol_texts(raw: dict) -> set[str]:
    """Every text of the protocols in ``raw`` (``resources/protocols.json`` as parsed) that a person reads."""
    texts = set()
    for p in raw["protocols"].values():
        texts.update((p["title"], p["calibration"]["instruction"], p["settle"]["instruction"]))
        texts.update(p["instructions"].values())
    return texts
