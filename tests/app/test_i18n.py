"""The window in the patient's language (issue 17): the translation files complete and compiled, the window
built in German and in Spanish, numbers and dates in the locale's format, the language chosen in the window.

The completeness check runs lupdate over the code exactly as ``make translations`` does, on copies of the .ts
files, so a text added without its translation, or one left behind after its code went, fails here.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from datetime import date
from pathlib import Path

import pytest

from assessment.translations import LANGUAGES, SOURCE_LANGUAGE, read_ts

ROOT = Path(__file__).resolve().parents[2]
FOLDER = ROOT / "resources" / "translations"
TRANSLATED = [code for code in LANGUAGES if code != SOURCE_LANGUAGE]
BIN = Path(sys.executable).parent
# The same call as the Makefile's `translations` target.
LUPDATE_ARGS = ["-extensions", "py", "-locations", "none", "-no-obsolete", "-source-language", "en",
                "app", "assessment", "glove"]
PLACEHOLDER = re.compile(r"\{[a-z_]*\}|%\d|%n")


def _tool(name: str) -> str:
    path = BIN / name
    if not path.exists():
        found = shutil.which(name)
        if found is None:
            pytest.fail(f"{name} is missing: it comes with PySide6-Essentials")
        return found
    return str(path)


def _messages(ts: Path) -> list[tuple[str, str, str | None, str]]:
    """(context, source, translation type, translation) of every message of a .ts file."""
    import xml.etree.ElementTree as ET

    out = []
    for context in ET.parse(ts).getroot().iter("context"):
        for message in context.iter("message"):
            translation = message.find("translation")
            out.append((context.findtext("name"), message.findtext("source"), translation.get("type"),
                        translation.text or ""))
    return out


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory) -> dict[str, Path]:
    """Copies of the .ts files brought up to date with the code by lupdate."""
    folder = tmp_path_factory.mktemp("ts")
    copies = {code: folder / f"glove_rehab_{code}.ts" for code in TRANSLATED}
    for code, copy in copies.items():
        shutil.copy(FOLDER / copy.name, copy)
    subprocess.run([_tool("pyside6-lupdate"), *LUPDATE_ARGS, "-ts", *map(str, copies.values())], cwd=ROOT,
                   check=True, capture_output=True)
    return copies


@pytest.mark.parametrize("code", TRANSLATED)
def test_every_text_of_the_code_is_translated_and_none_is_left_over(code, regenerated):
    committed = _messages(FOLDER / f"glove_rehab_{code}.ts")
    fresh = _messages(regenerated[code])
    assert len(committed) > 100
    new = sorted({(c, s) for c, s, _, _ in fresh} - {(c, s) for c, s, _, _ in committed})
    assert not new, f"texts not yet in the {code} file (run `make translations` and translate them): {new[:10]}"
    left = sorted((c, s) for c, s, kind, _ in fresh if kind in ("vanished", "obsolete"))
    assert not left, f"texts no longer in the code (run `make translations`): {left[:10]}"
    unfinished = [(c, s) for c, s, kind, text in committed if kind is not None or not text.strip()]
    assert not unfinished, f"untranslated in {code}: {unfinished[:10]}"


@pytest.mark.parametrize("code", TRANSLATED)
def test_every_translation_keeps_the_placeholders_and_the_mnemonic_of_its_source(code):
    for context, source, _, text in _messages(FOLDER / f"glove_rehab_{code}.ts"):
        assert sorted(PLACEHOLDER.findall(source)) == sorted(PLACEHOLDER.findall(text)), (context, source, text)
        # A keyboard mnemonic (&A) in the source needs one in the translation; "&&" is a plain ampersand.
        has = lambda s: "&" in s.replace("&&", "")  # noqa: E731
        assert has(source) == has(text), (context, source, text)


@pytest.mark.parametrize("code", TRANSLATED)
def test_the_committed_qm_file_is_the_compiled_ts_file(code, tmp_path):
    qm = tmp_path / f"glove_rehab_{code}.qm"
    subprocess.run([_tool("pyside6-lrelease"), str(FOLDER / f"glove_rehab_{code}.ts"), "-qm", str(qm)],
                   check=True, capture_output=True)
    assert qm.read_bytes() == (FOLDER / qm.name).read_bytes(), "run `make translations` and commit the .qm"


@pytest.fixture
def language(qapp):
    """``language(code)``: install the translators and locale of ``code``; English and the locale of before
    afterwards (the other tests read English texts and the default locale)."""
    from PySide6.QtCore import QLocale

    from app.i18n import apply_language

    before = QLocale()
    yield apply_language
    apply_language(SOURCE_LANGUAGE)
    QLocale.setDefault(before)


def _texts(widget) -> set[str]:
    from PySide6.QtWidgets import QAbstractButton, QGroupBox, QLabel

    texts = set()
    for kind, read in ((QLabel, "text"), (QAbstractButton, "text"), (QGroupBox, "title")):
        for child in widget.findChildren(kind):
            texts.add(getattr(child, read)())
    return texts


@pytest.mark.parametrize("code, words", [
    ("de", {"Übung", "Kein Patient gewählt", "Fortschritt", "Kalibrieren"}),
    ("es", {"Ejercicio", "Ningún paciente elegido", "Progreso", "Calibrar"}),
])
def test_the_main_window_is_built_in_german_and_in_spanish(code, words, language, make_window, qtbot):
    language(code)
    window = make_window()
    shown = " ".join(_texts(window))
    assert all(w in shown for w in words), (words, shown[:400])
    assert window.session_view.title == {"de": "Übung", "es": "Ejercicio"}[code]
    translations = read_ts(FOLDER / f"glove_rehab_{code}.ts")
    session = _texts(window.session_view)
    assert translations[("SessionView", "Press Start when you are ready")] in session
    assert window.menuBar().actions()[0].text() == translations[("MainWindow", "&Help")]


def test_numbers_and_dates_follow_the_locale(language):
    from app.i18n import date_edit_format, number, short_date
    from app.views.cues import summary_lines

    summary = {"protocol": "fist_clench", "reps_planned": 2, "complete": True,
               "repetitions": [{"success": True, "detected": True, "attainment": 0.9, "reaction_time_s": 0.45}] * 2}
    language("de")
    assert number(12.5) == "12,5" and number(1234.5) == "1234,5"
    assert short_date(date(2026, 12, 5)) == "05.12.26"
    assert date_edit_format() == "dd.MM.yyyy"  # the program editor's dates: the locale's, with four digits
    lines = summary_lines(summary)
    assert "Gut gemacht! Sie haben alle 2 Wiederholungen geschafft." in lines
    assert any("0,5\u00a0s nach „Los“" in line for line in lines), lines  # a no-break space before the unit
    language("es")
    assert number(12.5) == "12,5" and short_date(date(2026, 12, 5)) == "5/12/26" and date_edit_format() == "d/M/yyyy"
    language("en")
    assert number(12.5) == "12.5" and short_date(date(2026, 12, 5)) == "12/5/26"
    assert any("0.5 s after “Go”" in line for line in summary_lines(summary))


def test_the_command_line_takes_the_language_of_the_window_and_of_the_report():
    from app.cli import build_parser

    assert build_parser(["--language", "de"]).parse_args(["--language", "de"]).language == "de"
    assert build_parser([]).parse_args([]).language is None  # the setting's, else the system's
    args = build_parser(["report"]).parse_args(["report", "--patient", "A", "--out", "a.pdf", "--language", "es"])
    assert args.language == "es"
    with pytest.raises(SystemExit):
        build_parser(["--language", "xx"]).parse_args(["--language", "xx"])


def test_the_reports_formats_are_the_windows(language):
    from app.i18n import number, short_date
    from assessment.translations import format_date, format_number

    for code in LANGUAGES:
        language(code)
        assert format_number(1234.56, 1, code) == number(1234.56, 1)
        assert format_date(date(2026, 12, 5), code) == short_date(date(2026, 12, 5))


def test_the_language_comes_from_the_setting_else_the_system(settings_path):
    from PySide6.QtCore import QLocale

    from app import settings as keys
    from app.i18n import chosen_language, system_language
    from app.settings import open_settings

    settings = open_settings(settings_path)
    system = QLocale.system().name().split("_")[0]
    assert system_language() == (system if system in LANGUAGES else "en")
    assert chosen_language(settings) == system_language()  # "" (not chosen): the system's
    keys.write(settings, keys.UI_LANGUAGE, "es")
    assert chosen_language(settings) == "es"
    assert chosen_language(settings, "de") == "de"  # --language wins for the run
    keys.write(settings, keys.UI_LANGUAGE, "xx")  # unknown: the system's again
    assert chosen_language(settings) == system_language()


def test_choosing_a_language_builds_the_window_again_in_it(qtbot, qapp, db_path, settings_path, language):
    from PySide6.QtCore import QCoreApplication, QEvent

    from app import settings as keys
    from app.context import AppContext
    from app.gui import open_main_window
    from app.settings import open_settings
    from app.widgets.language_choice import LanguageChoice

    def ctx():
        c = AppContext(open_settings(settings_path), db_path, sim_speed="8")
        c.set_source("sim", sim_layout="full")
        return c

    shown = open_main_window(ctx, "en")
    first = shown[0]
    qtbot.waitExposed(first)
    assert first.session_view.title == "Exercise"
    choice = LanguageChoice(first.ctx.settings)
    qtbot.addWidget(choice)
    assert choice.accessibleName() and choice.minimumHeight() >= 44
    assert [choice.itemText(i) for i in range(1, choice.count())] == ["English", "Deutsch", "Español"]
    choice.language_chosen.connect(first.change_language)
    choice.setCurrentIndex(choice.findData("de"))
    choice.activated.emit(choice.currentIndex())  # as a click on the item does
    second = shown[0]
    assert second is not first and second.isVisible()
    assert keys.read(second.ctx.settings, keys.UI_LANGUAGE) == "de"
    assert second.session_view.title == "Übung" and not first.ctx.engine.running
    second.close()
    second.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)


def _cut_off(window) -> list[str]:
    """The visible one-line texts (buttons, radio buttons, check boxes, plain labels that do not wrap) wider than
    the room their widget has: a text Qt cuts or elides."""
    from PySide6.QtCore import Qt
    from PySide6.QtGui import QFont, QFontMetrics
    from PySide6.QtWidgets import QAbstractButton, QCheckBox, QLabel, QListWidget, QRadioButton, QTabBar

    cut = []
    for kind in (QAbstractButton, QLabel):
        for w in window.findChildren(kind):
            text = w.text().replace("&&", "\0").replace("&", "").replace("\0", "&")
            if not w.isVisible() or not text or "\n" in text:
                continue
            if isinstance(w, QLabel) and w.wordWrap():
                if w.heightForWidth(w.width()) > w.height() + 2:  # its lines need more height than it has
                    cut.append(f"QLabel {text!r}: needs {w.heightForWidth(w.width())} px high, has {w.height()}")
                continue
            if isinstance(w, QLabel) and (w.textFormat() == Qt.TextFormat.RichText or "<" in text):
                if w.sizeHint().width() > w.width() + 2:  # the words as laid out: wider than the label
                    cut.append(f"QLabel {text!r}: needs {w.sizeHint().width()} px, has {w.width()}")
                continue
            # The room for the text: a check or radio button's indicator and a push button's frame taken off.
            frame = 24 if isinstance(w, (QRadioButton, QCheckBox)) else 4 if isinstance(w, QAbstractButton) else 0
            room = w.contentsRect().width() - frame
            metrics = w.fontMetrics()
            if isinstance(w, QAbstractButton) and w.isCheckable() and w.objectName() == "nav":
                bold = QFont(w.font())  # the checked navigation button is drawn bold (app/style.py)
                bold.setBold(True)
                metrics = QFontMetrics(bold)
            need = metrics.horizontalAdvance(text)
            if need > room:
                cut.append(f"{type(w).__name__} {text!r}: needs {need} px, has {room}")
    for box in window.findChildren(QListWidget):  # a list's items: cut at the list's right edge
        room = box.viewport().width() - 30  # the check box beside the text
        for i in range(box.count()):
            text = box.item(i).text()
            if box.isVisible() and box.fontMetrics().horizontalAdvance(text) > room:
                cut.append(f"list item {text!r}: wider than {room} px")
    for bar in window.findChildren(QTabBar):  # tabs wider than their bar get scroll arrows: some are hidden
        if bar.isVisible() and bar.sizeHint().width() > bar.width():
            cut.append(f"tabs {[bar.tabText(i) for i in range(bar.count())]}: need {bar.sizeHint().width()} px, "
                       f"have {bar.width()}")
    return cut


@pytest.mark.parametrize("code", ["en", *TRANSLATED])
def test_every_view_in_german_and_spanish_fits_1280_by_800(code, language, make_window, qtbot, screenshot):
    """Screenshots of every view in the language (out/screenshots/i18n-<code>-*.png, looked at), and no one-line
    text narrower than it needs: German words are long."""
    from app.engine.events import SessionStarted  # noqa: F401 - the session view's events, as the engine sends
    from assessment.protocols import Cue
    from tests.app.conftest import add_patient

    language(code)
    window = make_window()
    add_patient(window, qtbot, "Ana Ejemplo")
    translations = read_ts(FOLDER / f"glove_rehab_{code}.ts") if code != SOURCE_LANGUAGE else {}
    problems = []
    for index, name in enumerate(("start", "calibration", "session", "live-joints", "progress")):
        window.show_view(index)
        if name == "session":
            view = window.session_view
            view._ours, view.reps_total = True, 5  # as when the engine runs our session: a cue, then a summary
            view._on_event(Cue(t_s=1.0, step="go", text="Make a fist: close all your fingers, thumb over them. Go!",
                               until_s=3.0, gesture="fist_clench", repetition=0))
            assert view.instruction_label.text() == translations.get(
                ("protocols", "Make a fist: close all your fingers, thumb over them. Go!"),
                "Make a fist: close all your fingers, thumb over them. Go!")
            assert view.cue_label.text() == translations.get(("cues", "Go: {gesture}"), "Go: {gesture}").format(
                gesture=translations.get(("cues", "make a fist"), "make a fist"))
            screenshot(window, f"i18n-{code}-3-session-cue")
            problems += _cut_off(window)
            view._show_summary({"protocol": "fist_clench", "reps_planned": 5, "complete": True, "session_id": 1,
                                "repetitions": [{"success": i != 2, "detected": True, "attainment": 0.83,
                                                 "attainment_sd": 0.2, "attainment_estimated": True,
                                                 "reaction_time_s": 0.42} for i in range(5)],
                                "tam_percent": {"index": 81.0, "middle": 84.5}})
            view._ours = False
            qtbot.waitUntil(lambda: view.summary_label.isVisible(), timeout=2000)
            last = "Your therapist can see the details under Progress."
            assert translations.get(("cues", last), last) in view.summary_label.text()
        qtbot.wait(50)
        screenshot(window, f"i18n-{code}-{index + 1}-{name}")
        problems += _cut_off(window)
    # The game (its running button and longest feedback set as a game shows them) and the session's key hints
    # while a session runs: the words that came with the merges, looked at too.
    window.show_view(window.views.index(window.game_view))
    game = window.game_view
    qtbot.waitUntil(lambda: game.difficulty is not None, timeout=5000)
    qtbot.wait(100)  # the view's own reload (shown) done: the texts below stay
    game.start_button.setText(game.tr("Pause  ❚❚   (Space)"))  # the widest of the button's three
    game.feedback_label.setText("❚❚ " + game.tr("Paused"))
    game.cue_label.setText(game.tr("The game waits until you press Space again."))
    game.score_label.setText(game.tr("Score {score}").format(score=640))
    game.caught_label.setText(game.tr("{caught} of {total} notes caught").format(caught=6, total=10))
    qtbot.wait(50)
    assert game.start_button.text() == game.tr("Pause  ❚❚   (Space)")
    screenshot(window, f"i18n-{code}-9-game")
    problems += _cut_off(window)
    viewport = window.stack.currentWidget().viewport()
    if game.width() > viewport.width():  # the page scrolls sideways: its right edge (Stop, the score) is hidden
        problems.append(f"game view {game.width()} px wide, the page has {viewport.width()}")
    assert translations.get(("GameView", "Catch the notes"), "Catch the notes") in _texts(game)
    window.show_view(2)
    view = window.session_view
    for key, label in view.key_hints.items():
        label.setText({"space": view.tr("Space: go on"), "r": view.tr("R: repeat"), "esc": view.tr("Esc: stop")}[key])
        label.setVisible(True)
    view.pause_button.setText(view.tr("Go on  ▶"))
    view._show_cue("❚❚", view.tr("Paused"), view.tr("Press Space to go on."))
    qtbot.wait(50)
    screenshot(window, f"i18n-{code}-3-session-paused")
    problems += _cut_off(window)
    window.show_preferences()
    dialog = window.preferences_dialog
    qtbot.waitExposed(dialog)
    screenshot(dialog, f"i18n-{code}-10-settings")
    problems += _cut_off(dialog)
    assert dialog.windowTitle() == translations.get(("PreferencesDialog", "Settings"), "Settings")
    dialog.close()
    window.show_about()
    qtbot.waitExposed(window.about_dialog)
    screenshot(window.about_dialog, f"i18n-{code}-6-about")
    window.about_dialog.close()
    # The therapist's dialog and window: the home program editor, the clinic overview (rows as the server gives).
    from tests.app.test_programs_gui import open_editor

    window.show_view(0)
    editor = open_editor(window, qtbot)
    editor.resize(1000, 760)
    qtbot.wait(50)
    screenshot(editor, f"i18n-{code}-7-program-editor")
    problems += _cut_off(editor)
    editor.reject()
    from app.views.clinic_overview import ClinicOverviewView

    row = {"code": "P-1", "name": "Ana Ejemplo", "last_session_utc": "2026-12-14T09:30:00+00:00",
           "as_of_utc": "2026-12-15T12:00:00+00:00", "sessions_this_week": 3, "adherence_this_week": 0.75,
           "program_sessions_done": 3, "program_sessions_prescribed": 4, "tam_trend_percent_per_week": -3.1,
           "tam_recent_percent": 62.5, "flags": ["declining", "missed sessions"]}
    clinic = ClinicOverviewView(lambda: [row])
    qtbot.addWidget(clinic)
    clinic.resize(1400, 800)
    clinic.show()
    clinic.show_rows([row])
    qtbot.waitExposed(clinic)
    screenshot(clinic, f"i18n-{code}-8-clinic-overview")
    problems += _cut_off(clinic)
    cells = [clinic.table.item(0, c).text() for c in range(clinic.table.columnCount())]
    from app.i18n import short_date

    assert f"{short_date(date(2026, 12, 15))} 12:00 UTC" in clinic.status.text()  # "as of", the locale's date
    if code != SOURCE_LANGUAGE:
        assert translations[("ClinicOverviewView", "declining")] in cells[6]
        assert "3,1" in cells[5]  # the slope with the locale's decimal comma
    assert not problems, problems


def test_the_refusal_of_a_glove_for_the_other_hand_is_said_in_the_language(language, make_window):
    from glove.hand_model.handedness import wrong_glove_message

    window = make_window()
    view = window.session_view
    for glove_hand, today in (("left", "right"), ("right", "left")):
        message = wrong_glove_message(glove_hand, today)
        assert view._wrong_glove(message) == message  # English: the message as the pipeline says it
    language("de")
    window = make_window()
    said = window.session_view._wrong_glove(wrong_glove_message("left", "right"))
    assert said.startswith("Dieser Handschuh ist für die linke Hand. Die Übung heute ist für die rechte Hand.")
    assert window.session_view._wrong_glove("the port is busy") == "the port is busy"  # others as they came


@pytest.mark.parametrize("code", TRANSLATED)
def test_the_progress_view_with_sessions_in_german_and_spanish(code, language, make_window, qtbot, db_path,
                                                               screenshot):
    """Six seeded sessions: the table's words and numbers in the language (the summaries' words too, from the
    Qt-free layer), each tab looked at."""
    from tests.assessment import report_seed as seed

    seed.seed(db_path)
    language(code)
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    qtbot.waitUntil(lambda: view.table.rowCount() == len(seed.DAYS), timeout=5000)
    qtbot.waitUntil(lambda: view.detail is not None and view.reps_table.rowCount() > 0, timeout=5000)
    translations = read_ts(FOLDER / f"glove_rehab_{code}.ts")
    cells = [view.table.item(1, j).text() for j in range(view.table.columnCount())]
    assert cells[2].startswith(translations[("ProgressView", "fist clench")])
    assert translations[("ProgressView", "{ok} of {n}")].format(ok=3, n=5) in cells[4]
    assert translations[("summaries", "{n} without movement")].format(n=1) in view.detail_label.text()
    problems = []
    for tab in range(view.detail_tabs.count()):
        view.detail_tabs.setCurrentIndex(tab)
        qtbot.wait(30)
        screenshot(window, f"i18n-{code}-5-progress-tab{tab + 1}")
        problems += _cut_off(window)
    assert not problems, problems


def test_glove_rehab_language_de_opens_the_window_in_german(tmp_path):
    """``glove-rehab --language de`` end to end in a subprocess: the window's title and first view in German."""
    code = (
        "import sys\n"
        "from PySide6.QtCore import QTimer\n"
        "from PySide6.QtWidgets import QApplication\n"
        "app = QApplication(sys.argv[:1])\n"
        "def look():\n"
        "    w = next(w for w in app.topLevelWidgets() if w.objectName() == '' and hasattr(w, 'views'))\n"
        "    print('TITLES', '|'.join(v.title for v in w.views))\n"
        "    app.quit()\n"
        "QTimer.singleShot(1500, look)\n"
        "from app.cli import main\n"
        f"sys.exit(main(['--db', {str(tmp_path / 'db.sqlite3')!r}, '--language', 'de']))\n"
    )
    env = {**os.environ, "GLOVE_REHAB_SETTINGS": str(tmp_path / "s.ini")}
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, env=env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert "TITLES Start|Kalibrieren|Übung|Gelenke live|Fortschritt" in out.stdout, out.stdout
    assert "ui/language" not in (tmp_path / "s.ini").read_text()  # --language is for this run only


def test_the_plots_numbers_have_the_locales_decimal_separator(language, qtbot):
    import pyqtgraph as pg

    language("de")
    axis = pg.AxisItem("left")
    assert axis.tickStrings([0.2, 0.4], 1.0, 0.2) == ["0,2", "0,4"]
    language("en")
    assert axis.tickStrings([0.2, 0.4], 1.0, 0.2) == ["0.2", "0.4"]


def test_the_calibration_verdicts_words_in_german(language):
    from types import SimpleNamespace

    from app.engine.calibration_task import hand_parts, reference_problems

    segments = ("palm", "thumb_proximal", "index_middle")
    quality = SimpleNamespace(duration_s=0.5, spread_deg=[0.0, 0.0, 0.0], palm_tilt_deg=0.0,
                              segment_tilt_deg=[0.0, 40.0, 40.0])
    english = reference_problems(quality, segments)
    assert "Straighten your fingers and lay them flat: your thumb and your index finger were bent." in english
    language("de")
    assert hand_parts(["thumb_proximal", "index_middle"]) == "Ihr Daumen und Ihr Zeigefinger"
    german = reference_problems(quality, segments)
    assert german[0].startswith("Halten Sie die Hand länger ruhig (Sie hielten sie 0,5\u00a0s")
    assert "Gebeugt waren: Ihr Daumen und Ihr Zeigefinger." in german[1]


# English words of the Qt-free layers that must not show in a German window or report (issue 17): the glove's
# calibration problems, segment and bone names, failure reasons, grades, norms, the engine's errors.
ENGLISH_LEFT = ("gyroscope", "magnetometer", "first bone", "middle bone", "tip bone", "finger,", "still period",
                "the sensor moved", "figure-eight", "directions bunched", "no such recording", "did not hold",
                "started too late", "of the asked-for", "published norm", "the unaffected", "excellent", "fair",
                "poor", "session(s)", "repetitions with a movement", "not successful", "no movement detected",
                "reason not recorded", "unexpected error", " deg", "fist clench", "glove stream ended")


def _all_texts(widget) -> list[str]:
    """Every text a person can read in ``widget``: labels, buttons, group titles, tabs, table cells and headers,
    list items, the window's title."""
    from PySide6.QtWidgets import QAbstractButton, QGroupBox, QLabel, QListWidget, QTableWidget, QTabWidget

    texts = [widget.windowTitle()]
    texts += [w.text() for w in widget.findChildren(QLabel) + widget.findChildren(QAbstractButton)]
    texts += [w.title() for w in widget.findChildren(QGroupBox)]
    for tabs in widget.findChildren(QTabWidget):
        texts += [tabs.tabText(i) for i in range(tabs.count())]
    for table in widget.findChildren(QTableWidget):
        for c in range(table.columnCount()):
            header = table.horizontalHeaderItem(c)
            texts.append("" if header is None else header.text())
            texts += [table.item(r, c).text() for r in range(table.rowCount()) if table.item(r, c) is not None]
    for box in widget.findChildren(QListWidget):
        texts += [box.item(i).text() for i in range(box.count())]
    return texts


def _english_left(texts) -> list[str]:
    return sorted({f"{word!r} in {text!r}" for text in texts for word in ENGLISH_LEFT if word in text})


@pytest.mark.parametrize("code", TRANSLATED)
def test_no_english_of_the_glove_layer_left_in_the_german_window_or_report(code, language, make_window, qtbot,
                                                                          db_path, screenshot, tmp_path):
    """The calibration wizard with real fit problems of the glove layer, the engine's failure of a real
    recording error, the progress view's seeded sessions (failure reasons, grades, norms) and the PDF report,
    all in German (and in Spanish): none of :data:`ENGLISH_LEFT`, and the wizard looked at
    (i18n-<code>-2-calibration-verdicts)."""
    import numpy as np

    from app.engine.calibration_task import plain_calibration_problem
    from app.engine.events import CalibrationDone
    from assessment.report import report_figures
    from assessment.storage import Database
    from glove.calibration.gyroscope import gyro_bias
    from glove.calibration.magnetometer import fit_magnetometer
    from glove.calibration.problems import CalibrationProblem, ProblemCode
    from glove.calibration.session import sensor_problem
    from glove.files.recording import RecordingError, load
    from tests.assessment import report_seed as seed
    from tests.assessment.test_report import page_text

    seed.seed(db_path)
    language(code)
    translations = read_ts(FOLDER / f"glove_rehab_{code}.ts")
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    # Real problems of the glove layer's fits: a short, shaking still period; a figure-eight on one side only.
    rng = np.random.default_rng(7)
    gyro = gyro_bias(rng.normal(0.0, 0.2, (50, 3)), 100.0)
    side = np.abs(rng.normal(0.0, 1.0, (400, 3))) * [1.0, 1.0, 0.2] + [0.0, 0.0, 1.0]
    mag = fit_magnetometer(40.0 * side / np.linalg.norm(side, axis=1, keepdims=True) + [5.0, -3.0, 2.0])
    assert gyro.problems and mag.problems
    verdicts = {"still": [plain_calibration_problem(CalibrationProblem(ProblemCode.GYROSCOPE,
                                                                       sensor_problem("thumb_proximal", "gyroscope", p),
                                                                       "thumb_proximal")) for p in gyro.problems],
                "poses": [],
                "figure_eight": [plain_calibration_problem(CalibrationProblem(
                    ProblemCode.MAGNETOMETER, sensor_problem("index_middle", "magnetometer", p), "index_middle"))
                    for p in mag.problems],
                "reference": []}
    window.show_view(1)
    view = window.calibration_view
    view._show_outcome(CalibrationDone(ok=False, stored=True, verdicts=verdicts))
    qtbot.wait(50)
    shown = _all_texts(window)
    bone = translations[("glove", "middle bone")]
    assert any(f"({bone})" in t for t in shown), verdicts  # the bone beside the finger, in the language
    screenshot(window, f"i18n-{code}-2-calibration-verdicts")
    problems = _cut_off(window)
    viewport = window.current_scroll_area().viewport()
    if view.width() > viewport.width():  # the page scrolls sideways: its right edge is hidden
        problems.append(f"calibration view {view.width()} px wide, the page has {viewport.width()}")
    with pytest.raises(RecordingError) as exc:
        load(tmp_path / "gone.npz")
    view._ours = True
    view._on_failed(str(exc.value))
    view._ours = False
    assert view.result.text() == "✖ " + translations[("glove", "{path}: no such recording")].format(
        path=tmp_path / "gone.npz")
    shown += _all_texts(window)
    # The progress view: every tab of the latest session's details.
    window.show_view(4)
    progress = window.progress_view
    qtbot.waitUntil(lambda: progress.table.rowCount() == len(seed.DAYS), timeout=5000)
    qtbot.waitUntil(lambda: progress.detail is not None and progress.reps_table.rowCount() > 0, timeout=5000)
    for row in range(progress.table.rowCount()):
        before = progress.detail
        progress.table.selectRow(row)
        qtbot.waitUntil(lambda: progress.detail is not before or row == 0, timeout=5000)
        qtbot.wait(20)
        for tab in range(progress.detail_tabs.count()):
            progress.detail_tabs.setCurrentIndex(tab)
            shown += _all_texts(window)
    reason = translations[("repetitions", "did not hold the gesture: {held} s (at least {least} s)")].format(
        held="0,4", least="1,0")
    assert any(reason in t for t in shown), "the seeded failure reason, in the language"
    assert any(translations[("grades", "good")] in t for t in shown)
    # The PDF report in the window's language.
    with Database.open(db_path) as db:
        report = " ".join(page_text(f) for f in report_figures(db, seed.PATIENT, code))
    own = translations[("norms", "the unaffected right hand, session {session}")].format(session=2)
    assert reason in report and own in report
    assert not _english_left(shown), _english_left(shown)[:20]
    assert not _english_left([report]), _english_left([report])
    assert not problems, problems
