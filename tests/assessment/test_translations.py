"""The translations without Qt (issue 17): the protocols' words marked for lupdate, the .ts reader, numbers in
the language's format, and the PDF report in German and Spanish."""

from __future__ import annotations

import re

import pytest

import resources
from assessment.protocols.texts import PROTOCOL_TEXTS, protocol_texts
from assessment.report import report_figures
from assessment.storage import Database
from assessment.translations import LANGUAGES, Catalog, catalog, format_date, format_number, read_ts, ts_file
from tests.assessment import report_seed as seed
from tests.assessment.test_report import page_text


def test_every_text_of_the_protocols_is_marked_for_translation():
    # protocols.json cannot be read by lupdate: assessment/protocols/texts.py repeats its texts with the marker.
    assert set(PROTOCOL_TEXTS) == protocol_texts(resources.load_json("protocols.json"))


@pytest.mark.parametrize("code", ["de", "es"])
def test_the_catalog_reads_the_finished_translations_of_the_ts_file(code):
    table = read_ts(ts_file(code))
    assert len(table) > 400
    words = Catalog(code)
    for text in PROTOCOL_TEXTS:  # every protocol text translated, and not left as it was
        assert words.translate("protocols", text) not in ("", text) or text == "Rest."
    assert words.translate("protocols", "a text nobody wrote") == "a text nobody wrote"  # the source, as Qt does
    assert words.translate("cues", "Rest") == table[("cues", "Rest")]


def test_english_translates_nothing_and_an_unknown_language_is_refused():
    assert catalog("en").translate("Report", "Sessions") == "Sessions"
    with pytest.raises(ValueError, match="unknown language 'xx'"):
        Catalog("xx")
    assert set(LANGUAGES) == {"en", "de", "es"}


def test_numbers_and_dates_in_the_languages_format():
    from datetime import date

    assert [format_number(12.45, 1, c) for c in ("en", "de", "es")] == ["12.4", "12,4", "12,4"] or \
        [format_number(12.45, 1, c) for c in ("en", "de", "es")] == ["12.5", "12,5", "12,5"]
    assert format_number(1234.5, 1, "de") == "1234,5"  # no group separator, as the window writes it
    day = date(2026, 12, 5)
    assert [format_date(day, c) for c in ("en", "de", "es")] == ["12/5/26", "05.12.26", "5/12/26"]


@pytest.fixture(scope="module")
def seeded(tmp_path_factory):
    path = tmp_path_factory.mktemp("report_i18n") / "seed.db"
    seed.seed(path)
    return path


@pytest.mark.parametrize("code, words", [
    ("de", ("Fortschrittsbericht", "Sitzungen", "So lesen Sie diesen Bericht", "Fortschritt im Verlauf",
            "Aktiver Bewegungsumfang pro Gelenk", "Zeigefinger PIP Beugung", "Seite 1 von",
            "Grad (geschätzt)", "keine Bewegung erkannt", "Faust schließen, vollständig")),
    ("es", ("informe de progreso", "Sesiones", "Cómo leer este informe", "Progreso en el tiempo",
            "Amplitud activa de movimiento por articulación", "índice PIP flexión", "página 1 de",
            "grados (estimado)", "ningún movimiento detectado", "cerrar el puño, completa")),
])
def test_the_report_in_german_and_spanish_has_its_words_and_decimal_commas(seeded, code, words):
    with Database.open(seeded) as db:
        text = " ".join(page_text(f) for f in report_figures(db, seed.PATIENT, code))
        english = " ".join(page_text(f) for f in report_figures(db, seed.PATIENT))
    for w in words:
        assert w in text, w
    assert "How to read this report" not in text and "How to read this report" in english
    # The data-quality column's lost seconds ("(0.3 s)" in English) with a decimal comma.
    lost = re.findall(r"\((\d+[.,]\d) s\)", text)
    assert lost and all("," in x for x in lost), lost
    assert re.findall(r"\((\d+\.\d) s\)", english)
    # Dates stay ISO 8601 in every language.
    assert seed.session_date(0).strftime("%Y-%m-%d") in text
    # The summaries' words were the report's only while it was drawn: the history command's stay English.
    from assessment.summaries import describe_hand
    from assessment.translations import current_language

    assert current_language() == "en" and describe_hand("left", "affected") == "left hand (affected)"


def test_the_games_cues_and_the_set_rest_are_protocol_texts_translated_in_both_languages():
    from assessment.games import notes
    from assessment.protocols import definitions
    from assessment.protocols.texts import GAME_TEXTS, SET_REST_TEXT

    # The game's title and cue sentences are shown through context "protocols": each one marked there.
    assert {notes.TITLE, *notes.INSTRUCTIONS.values()} == set(GAME_TEXTS)
    assert definitions.SET_REST_TEXT is SET_REST_TEXT
    for code in ("de", "es"):
        words = Catalog(code)
        for text in (*GAME_TEXTS, SET_REST_TEXT):
            assert words.translate("protocols", text) != text, (code, text)
    rest = Catalog("de").translate("protocols", SET_REST_TEXT).format(next=2, sets=3)
    assert rest == "Ruhen Sie sich kurz aus. Satz 2 von 3 beginnt gleich."


def test_the_weekly_goal_and_the_games_words_in_german_and_spanish():
    from datetime import date

    from assessment.games import DEFAULT, Difficulty, GameScore
    from assessment.programs.goal import GoalStatus, WeekGoal
    from assessment.summaries import describe_game
    from assessment.translations import use_language

    week = WeekGoal(date(2026, 12, 14), 5, (True, True, False, True, False, False, False), False)
    status = GoalStatus(date(2026, 12, 17), week, week_streak=1, day_streak=2, today_met=True, sessions_per_day=2)
    score = GameScore(points=640, counts={"hit": 5, "late": 1, "miss": 4}, targets=10, best_combo=3)
    game = type("Row", (), {"game": {"score": 640, "caught": 6, "targets": 10}})()
    english = (status.short_line(), status.lines(), score.words(), describe_game(game), DEFAULT.basis)
    assert english[0] == "This week 3 of 5 days (✔Mo ✔Tu ✔Th) · streak 2 days, 1 week"
    assert english[1][0] == "Goal: 5 days a week, 2 sessions each day (a default goal)"
    assert english[2] == "Score 640: 6 of 10 notes caught (5 in time, 1 late)"
    with use_language("de"):
        assert status.short_line() == "Diese Woche 3 von 5 Tagen (✔Mo ✔Di ✔Do) · Serie 2 Tage, 1 Woche"
        lines = status.lines()
        assert lines[0] == "Ziel: 5 Tage pro Woche, 2 Sitzungen pro Tag (ein Standardziel)"
        assert lines[1].startswith("Diese Woche: 3 von 5 Tagen geschafft") and "✔Mo ✔Di ○Mi ✔Do" in lines[1]
        assert lines[2] == "Serie: 1 Woche in Folge mit erreichtem Ziel, 2 Tage in Folge geübt"
        assert score.words() == "640 Punkte: 6 von 10 Noten gefangen (5 rechtzeitig, 1 spät)"
        assert describe_game(game) == "640 Punkte, 6 von 10 Noten gefangen"
        assert Difficulty(0.4, 3.0, sessions=(1, 2)).basis == "Ziele aus Ihren letzten 2 Sitzungen"
    with use_language("es"):
        assert status.short_line() == "Esta semana 3 de 5 días (✔Lu ✔Ma ✔Ju) · racha 2 días, 1 semana"
        assert DEFAULT.basis.startswith("Objetivos para un primer juego")
    # Back in English afterwards: the words are chosen when said, not when the objects are made.
    assert (status.short_line(), status.lines(), score.words(), describe_game(game), DEFAULT.basis) == english
