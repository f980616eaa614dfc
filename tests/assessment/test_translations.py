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
