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


# --- messages of the Qt-free layers, English where made, translated where shown ---------------------------------


def test_a_calibration_problem_of_the_glove_layer_reads_back_into_its_template_in_german_and_spanish():
    import numpy as np

    from assessment.translations import translate_message, use_language
    from glove.calibration.gyroscope import gyro_bias
    from glove.calibration.session import sensor_problem

    # A real fit on a short, shaking still period: its problems as the glove layer words them (English).
    rng = np.random.default_rng(3)
    cal = gyro_bias(rng.normal(0.0, 0.2, (50, 3)), 100.0)
    english = [sensor_problem("index_middle", "gyroscope", p) for p in cal.problems]
    assert english[0] == "index finger, middle bone gyroscope: still period 0.5 s is shorter than 2 s"
    assert english[1].startswith("index finger, middle bone gyroscope: the sensor moved: rms rate 0.")
    assert [translate_message(e) for e in english] == english  # English: as it came
    with use_language("de"):
        german = [translate_message(e) for e in english]
    assert german[0] == "Zeigefinger, Mittelglied, Drehratensensor: die Ruhephase war 0,5 s lang, nötig sind 2 s"
    assert german[1].startswith("Zeigefinger, Mittelglied, Drehratensensor: der Sensor hat sich bewegt: Drehrate 0,")
    with use_language("es"):
        assert translate_message(english[0]) == ("índice, falange media, giroscopio: el periodo quieto duró 0,5 s; "
                                                 "hacen falta 2 s")
        # A message made from no marked template comes back whole, never half translated.
        assert translate_message("index finger, middle bone: a text nobody marked") == \
            "index finger, middle bone: a text nobody marked"


def test_the_errors_of_a_recording_and_of_the_serial_link_are_translated_with_their_parameters(tmp_path):
    from assessment.translations import translate_message, use_language
    from glove.files.recording import RecordingError, load
    from glove.sources.base import SourceError
    from glove.sources.serial_source import SerialSource

    missing = tmp_path / "gone.v1.npz"
    with pytest.raises(RecordingError) as gone:
        load(missing)
    assert str(gone.value) == f"{missing}: no such recording"
    port = str(tmp_path / "ttyNONE")
    source = SerialSource(f"serial://{port}", port)  # a port that is not there: the real "no hello" message
    try:
        with pytest.raises(SourceError) as silent:
            source.read_hello(timeout_s=0.3)
    finally:
        source.close()
    message = str(silent.value)
    assert message.startswith(f"no hello from a glove on {port} within 0.3 s (state connecting; 0 bytes read")
    assert message.endswith("): is the glove plugged in and running the glove-rehab firmware?")
    with use_language("de"):
        assert translate_message(str(gone.value)) == f"{missing}: diese Aufnahme gibt es nicht"  # its points kept
        german = translate_message(message)
    assert german.startswith(f"kein Handschuh hat sich an {port} innerhalb von 0,3 s gemeldet (Zustand verbindet; "
                             "0 Bytes gelesen")
    assert f"letzter Fehler: {port} kann nicht geöffnet werden: " in german
    assert german.endswith("Ist der Handschuh eingesteckt und läuft darauf die Glove-Rehab-Software?")
    for english in ("no hello", "bytes read", "last error", "cannot open", "plugged in"):
        assert english not in german, english


def test_failure_reasons_grades_norms_and_targets_stay_english_where_stored_and_are_translated_where_shown():
    from datetime import date

    import numpy as np

    from assessment.metrics.norms import PatientNorms
    from assessment.metrics.range_of_motion import PUBLISHED_NORM
    from assessment.metrics.repetition import RepetitionTask, failure_reason
    from assessment.programs.targets import TargetCheck
    from assessment.summaries import describe_norm_source, translate_reason
    from assessment.translations import translate, use_language

    task = RepetitionTask("fist_clench", ("index_mcp_flex", "index_pip_flex"), np.radians([80.0, 90.0]))
    reason = failure_reason(3.4, 0.3, 0.2, float("nan"), task, np.zeros(2))
    assert reason == ("started too late: 3.4 s after the cue (at most 3.0 s); did not reach the target: 30 % of the "
                      "asked-for closing (at least 50 %); did not hold the gesture: 0.2 s (at least 0.5 s)")
    own = PatientNorms(session_id=12, side="right").source
    assert (own, PUBLISHED_NORM.source) == ("the unaffected right hand, session 12", "published norm (260 deg)")
    check = TargetCheck("fist_clench", "Fist clench", date(2026, 12, 9), date(2026, 12, 15), 2, 14, 27,
                        np.radians(185.0), True, 0.8, np.radians(200.0))
    english = check.text()
    assert english == ("Fist clench, 2026-12-09 to 2026-12-15 (2 session(s)): success 14 of 27 repetitions with a "
                       "movement (52 %), target 80 %; mean TAM about 185 deg (estimated), target 200 deg")
    with use_language("de"):
        assert translate_reason(reason) == (
            "zu spät begonnen: 3,4 s nach dem Signal (höchstens 3,0 s); Ziel nicht erreicht: 30 % des verlangten "
            "Schließens (mindestens 50 %); die Haltung nicht lange genug gehalten: 0,2 s (mindestens 0,5 s)")
        assert describe_norm_source(f"mixed: {PUBLISHED_NORM.source}; {own}") == \
            "gemischt: veröffentlichter Normwert (260 Grad); die nicht betroffene rechte Hand, Sitzung 12"
        assert [translate("grades", g) for g in ("excellent", "good", "fair", "poor")] == \
            ["sehr gut", "gut", "mäßig", "schwach"]
        assert check.text() == ("Faust schließen, 2026-12-09 bis 2026-12-15 (2 Sitzung(en)): Erfolg bei 14 von 27 "
                                "Wiederholungen mit Bewegung (52 %), Ziel 80 %; mittlerer TAM etwa 185 Grad "
                                "(geschätzt), Ziel 200 Grad")
    with use_language("es"):
        assert translate_reason("a reason an older version stored; no movement detected") == \
            "a reason an older version stored; ningún movimiento detectado"
    assert check.text() == english  # the words chosen when said


def test_a_recording_stopped_by_a_full_disk_is_said_in_german_and_stored_in_english(tmp_path):
    from assessment.summaries import describe_status_message
    from assessment.translations import translate_message, use_language
    from tests.assessment.test_storage import child, record_until_stopped

    with Database.open(tmp_path / "db.sqlite3") as db:
        sid = db.start_session(db.add_patient("P"), child.glove(), "fist_clench")
        db.conn.execute(f"PRAGMA max_page_count = {db.conn.execute('PRAGMA page_count').fetchone()[0] + 40}")
        err, _ = record_until_stopped(db, sid)
        stored = db.session(sid).status_message
    assert stored == str(err) and str(err).startswith("Recording stopped: the disk is full (")
    with use_language("de"):
        german = translate_message(str(err), ("sessions",))
        assert describe_status_message(stored) == german
    assert german.startswith("Aufnahme gestoppt: die Festplatte ist voll (")
    assert "Messungen wurden gespeichert" in german
    assert re.search(r"die letzten \d+ Messungen \(\d+,\d\d s\) nicht", german), german


def test_every_segment_and_link_state_has_its_marked_words():
    from glove.hand_model.joints import DIGIT_SEGMENTS, SEGMENT_BONE_WORDS, SEGMENT_DISPLAY_NAMES, SEGMENT_NAMES
    from glove.sources.base import LINK_STATE_WORDS, LinkState

    assert set(SEGMENT_DISPLAY_NAMES) == set(SEGMENT_NAMES)
    assert {s.split("_", 1)[1] for d in DIGIT_SEGMENTS for s in DIGIT_SEGMENTS[d]} == set(SEGMENT_BONE_WORDS)
    assert LINK_STATE_WORDS == tuple(s.value for s in LinkState)
    words = Catalog("de")
    for text in (*SEGMENT_DISPLAY_NAMES.values(), *SEGMENT_BONE_WORDS.values(), *LINK_STATE_WORDS):
        assert words.translate("glove", text) != text, text
