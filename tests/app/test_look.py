"""The window at 200 % text and in high contrast, and at Qt's 200 % scaling: every view fits the screen, no
text is cut off (each label and button at least its size hint, inside the window), the session's controls and
key hints are visible; screenshots of every view land in out/screenshots (hc200-*, scale2-*) to look at."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys

import pytest
from PySide6.QtWidgets import (
    QAbstractButton,
    QAbstractScrollArea,
    QApplication,
    QComboBox,
    QGraphicsView,
    QLabel,
    QSpinBox,
    QWidget,
)

from app import settings as keys
from app.style import apply_style, stylesheet
from tests.app.conftest import ROOT, SCREENSHOTS, add_patient

CHECKED = (QLabel, QAbstractButton, QComboBox, QSpinBox)


def _inside_scrolling(w: QWidget) -> bool:
    """Inside a scroll area's viewport or a graphics view (where being partly out of sight is by design)."""
    p = w.parentWidget()
    while p is not None:
        if isinstance(p, (QAbstractScrollArea, QGraphicsView)) and not isinstance(w, QAbstractScrollArea):
            return True
        p = p.parentWidget()
    return False


def cut_off(root: QWidget) -> list[str]:
    """The visible texts of ``root`` that do not fit: smaller than their size hint (a wrapped label: than its
    height for its width), or reaching out of the window (unless they are in a scroll area, to scroll to)."""
    problems = []
    window = root.window().rect()
    for w in root.findChildren(QWidget):
        if not isinstance(w, CHECKED) or not w.isVisible() or w.width() <= 0:
            continue
        text = w.text() if isinstance(w, (QLabel, QAbstractButton)) else type(w).__name__
        if isinstance(w, QLabel) and not text.strip():
            continue
        name = f"{type(w).__name__} {text[:40]!r}"
        hint = w.minimumSizeHint()
        if isinstance(w, QLabel) and w.wordWrap():
            if w.height() + 1 < w.heightForWidth(w.width()):
                problems.append(f"{name}: {w.height()} px high, its text needs {w.heightForWidth(w.width())}")
        elif w.width() + 1 < hint.width() or w.height() + 1 < hint.height():
            problems.append(f"{name}: {w.width()}x{w.height()} px, needs {hint.width()}x{hint.height()}")
        top_left = w.mapTo(root.window(), w.rect().topLeft())
        bottom_right = w.mapTo(root.window(), w.rect().bottomRight())
        if not _inside_scrolling(w) and not (window.contains(top_left) and window.contains(bottom_right)):
            problems.append(f"{name}: reaches out of the window")
    return problems


def look_at_every_view(window, qtbot, screenshot, prefix: str) -> dict[str, list[str]]:
    """Screenshots of every view, the settings dialog and a session's hold; what is cut off in each."""
    problems = {}
    screen = window.screen().availableGeometry()
    window.resize(screen.width(), screen.height())
    qtbot.wait(50)
    assert window.width() <= screen.width() and window.height() <= screen.height(), (
        f"the window needs {window.width()}x{window.height()} on a {screen.width()}x{screen.height()} screen")
    add_patient(window, qtbot)
    for i, view in enumerate(window.views):
        window.show_view(i)
        qtbot.wait(50)
        name = f"{prefix}-{i + 1}-{view.title.lower().replace(' ', '-')}"
        screenshot(window, name)
        viewport = window.current_scroll_area().viewport()
        if view.height() > viewport.height() or view.width() > viewport.width():
            screenshot(view, f"{name}-scrolled")  # the whole view, to look at what scrolling shows
        problems[view.title] = cut_off(window)
    window.show_preferences()
    dialog = window.preferences_dialog
    qtbot.waitExposed(dialog)
    screenshot(dialog, f"{prefix}-settings")
    problems["Settings"] = cut_off(dialog)
    dialog.close()
    # A session in its hold: the cue, the countdown, the key hints and the controls.
    view = window.session_view
    window.show_view(2)
    view.reps_spin.setValue(1)
    view.start_session()
    qtbot.waitUntil(lambda: view.cue is not None and view.cue.step == "hold", timeout=30000)
    screenshot(window, f"{prefix}-3-exercise-hold")
    problems["Exercise (hold)"] = cut_off(window)
    for w in (view.stop_button, view.pause_button, *view.key_hints.values(), view.cue_label, view.countdown_label):
        assert w.isVisible(), w.text()
    viewport = window.current_scroll_area().viewport()
    assert view.width() <= viewport.width() and view.height() <= viewport.height(), "the exercise view scrolls"
    view.stop_session()
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=10000)
    lines = [f"{where}: {p}" for where, found in problems.items() for p in found]
    (SCREENSHOTS / f"{prefix}-cut-off.txt").write_text("\n".join(lines or ["nothing cut off"]) + "\n")
    return problems


@pytest.fixture
def restore_style(qapp):
    yield
    apply_style(qapp)  # the next tests see the normal look


def test_the_style_sheet_scales_its_text_and_high_contrast_frames_every_control():
    normal, large, contrast = stylesheet(100), stylesheet(200), stylesheet(100, high_contrast=True)
    assert "font-size: 13pt" in normal and "font-size: 54pt" in normal
    # The small text doubles, up to the cue's size; the cue stays (doubled it would not fit beside the hand).
    assert "font-size: 26pt" in large and "font-size: 36pt" in large and "font-size: 54pt" in large
    assert not [size for size in re.findall(r"font-size: (\d+)pt", large) if int(size) > 54]
    assert stylesheet(250) == large and stylesheet(50) == normal  # kept inside 100-200 %
    assert "background: #ffffff; color: #000000" in contrast and "border: 6px solid #000000" in contrast
    assert "#dbe6f7" not in contrast  # the checked view is inverted and bold, not a pale shade


@pytest.mark.slow
def test_every_view_fits_at_200_percent_text_in_high_contrast(make_window, qtbot, screenshot, settings_path,
                                                              restore_style):
    settings = keys.open_settings(settings_path)
    keys.write(settings, keys.UI_HIGH_CONTRAST, 1)
    keys.write(settings, keys.UI_TEXT_SCALE, 200)
    settings.sync()
    window = make_window(sim_speed="8")
    assert "font-size: 26pt" in QApplication.instance().styleSheet()
    problems = look_at_every_view(window, qtbot, screenshot, "hc200")
    assert not any(problems.values()), problems


SCALED = os.environ.get("QT_SCALE_FACTOR") == "2"


@pytest.mark.skipif(not SCALED, reason="runs in its own process at QT_SCALE_FACTOR=2 (the next test)")
def test_every_view_fits_at_qt_scale_2(make_window, qtbot, screenshot, restore_style):
    window = make_window(sim_speed="8")
    assert window.devicePixelRatio() == 2.0
    problems = look_at_every_view(window, qtbot, screenshot, "scale2")
    assert not any(problems.values()), problems


@pytest.mark.slow
@pytest.mark.skipif(SCALED, reason="this is the process that starts the scaled one")
def test_the_window_at_qt_scale_2_on_a_large_screen():
    if shutil.which("xvfb-run") is None:
        pytest.skip("xvfb-run is not installed: no virtual screen large enough for 200 % scaling")
    env = {**os.environ, "QT_SCALE_FACTOR": "2"}
    env.pop("DISPLAY", None)
    env.pop("QT_QPA_PLATFORM", None)
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 2600x1700x24", sys.executable, "-m", "pytest", "-q", "-p",
           "no:cacheprovider", f"{__file__}::test_every_view_fits_at_qt_scale_2"]
    done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and "1 passed" in done.stdout, done.stdout[-4000:] + done.stderr[-2000:]


# --- the plots and the 3D hand (app.plot_look) ---------------------------------------------------------------


def test_the_plot_look_grows_with_the_text_and_is_black_on_white_in_high_contrast():
    from PySide6.QtCore import Qt
    from PySide6.QtGui import QColor

    from app.plot_look import AXIS_LABEL_PT, HC_COLOURS, TICK_PT, PlotLook

    normal, large = PlotLook(100, False), PlotLook(200, True)
    assert normal.font(TICK_PT).pointSize() == TICK_PT and large.font(TICK_PT).pointSize() == 2 * TICK_PT
    assert large.pt(AXIS_LABEL_PT) == 2 * AXIS_LABEL_PT and large.font(TICK_PT).bold()
    assert PlotLook(250, False).scale == 2.0 and PlotLook(50, False).scale == 1.0  # kept inside 100-200 %
    # Lines: twice as wide at 200 %, half as wide again in high contrast.
    thin, thick = normal.pen("#1f5fbf", 2), large.pen("#1f5fbf", 2)
    assert thin.widthF() == 2.0 and thick.widthF() == 6.0
    assert PlotLook(200, False).pen("#1f5fbf", 2).widthF() == 4.0
    # A curve redrawn every frame grows at most to what it is given (a wide line costs the frame in proportion).
    assert large.width(4, most_px=6) == 6.0 and normal.width(4, most_px=6) == 4.0 and large.width(1, most_px=1) == 1
    # Colours: the app's blue as itself, and black in high contrast; every other colour a dark one, >= 9:1 on white.
    assert thin.color() == QColor("#1f5fbf") and thick.color() == QColor("#000000")
    assert large.background == "#ffffff" and large.foreground == "#000000" and normal.foreground != "#000000"

    def contrast(colour: str) -> float:
        def lum(c: QColor) -> float:
            ch = [v / 255.0 for v in (c.red(), c.green(), c.blue())]
            ch = [v / 12.92 if v <= 0.03928 else ((v + 0.055) / 1.055) ** 2.4 for v in ch]
            return 0.2126 * ch[0] + 0.7152 * ch[1] + 0.0722 * ch[2]

        return 1.05 / (lum(QColor(colour)) + 0.05)

    for k, colour in enumerate(("#1f5fbf", "#b00020", "#1b7f3b", "#a15c00", "#6a1b9a", "#555555")):
        hc = large.series_pen(colour, k).color().name()
        assert hc in HC_COLOURS + ("#000000",) and contrast(hc) >= 9.0, (colour, hc)
        assert normal.series_pen(colour, k).color().name() == colour
    # Neighbouring curves differ in their line style in high contrast (solid where asked: the live view's).
    styles = [large.series_pen("#1f5fbf", k).style() for k in range(4)]
    assert len(set(styles)) == 4 and styles[0] == Qt.PenStyle.SolidLine
    assert {normal.series_pen("#1f5fbf", k).style() for k in range(4)} == {Qt.PenStyle.SolidLine}
    assert large.series_pen("#1f5fbf", 1, styled=False).style() == Qt.PenStyle.SolidLine
    assert large.symbol_size(10) > 2 * normal.symbol_size(10) - 1e-9


def _axis_pt(axis) -> int:
    return int(re.match(r"(\d+)pt", axis.labelStyle["font-size"]).group(1))


def test_the_views_plots_are_drawn_in_the_look_chosen_and_follow_a_change(make_window, qtbot, settings_path,
                                                                         screenshot, restore_style):
    """Built in high contrast at 150 %, every plot's ticks and axis names are 1.5 times their size, black on
    white, its curves black or dark; the 3D hand is drawn on white. Changed in the settings (apply_style), they
    follow at once (out/screenshots/hc150-3-exercise.png)."""
    from PySide6.QtGui import QColor

    from app.plot_look import AXIS_LABEL_PT, HC_COLOURS, TICK_PT
    from app.widgets.hand3d import HC_BACKGROUND_RGB

    settings = keys.open_settings(settings_path)
    keys.write(settings, keys.UI_HIGH_CONTRAST, 1)
    keys.write(settings, keys.UI_TEXT_SCALE, 150)
    settings.sync()
    window = make_window(sim_speed="8")
    plots = {"live": window.live_view.plot, "session": window.session_view.plot,
             "trend": window.progress_view.trend_plot, "curve": window.progress_view.curve_plot,
             "game": window.game_view.track}

    def check(pt_tick: int, pt_label_max: int, hc: bool) -> None:
        for name, plot in plots.items():
            item = plot.getPlotItem()
            assert plot.backgroundBrush().color() == QColor("#ffffff"), name
            for side in ("left", "bottom"):
                axis = item.getAxis(side)
                assert axis.style["tickFont"].pointSize() == pt_tick, (name, side)
                # A vertical axis' name may be smaller where the plot is too low for it, never below 100 %.
                assert AXIS_LABEL_PT <= _axis_pt(axis) <= pt_label_max, (name, side, axis.labelStyle)
                assert (axis.pen().color() == QColor("#000000")) == hc, (name, side)
                assert (axis.labelStyle["color"] == "#000000") == hc
        curves = [window.session_view.fingers_curve, window.session_view.thumb_curve, window.game_view.hand_curve,
                  *window.live_view.curves.values()]
        assert curves[-1] is not curves[2]  # the live view has curves of its own
        for curve in curves:
            colour = curve.opts["pen"].color().name()
            assert (colour in HC_COLOURS) == hc, colour
        for view in (window.session_view, window.progress_view):
            assert view.hand_view.high_contrast == hc
            assert (view.hand_view.background_rgb() == HC_BACKGROUND_RGB) == hc

    check(round(1.5 * TICK_PT), round(1.5 * AXIS_LABEL_PT), True)
    start = window.start_view

    def goal_row() -> tuple[int, int]:  # (row, column span) of the weekly goal under the start page
        nav = start._footer_layout
        row, _col, _rows, cols = nav.getItemPosition(nav.indexOf(start.weekly_goal))
        return row, cols

    assert goal_row() == (0, 3) and nav_row(start) == 1  # at 150 %: a row of its own above the next steps
    labels = window.session_view.curve_labels
    assert labels[0].textItem.font().pointSize() == round(1.5 * 13) and labels[0].color == QColor("#000000")
    assert not window.session_view.plot.getPlotItem().legend.isVisible()  # from 150 %: the names at the ends
    screen = window.screen().availableGeometry()
    window.resize(screen.width(), screen.height())  # as look_at_every_view: the patient's whole screen
    window.show_view(2)
    qtbot.wait(50)
    screenshot(window, "hc150-3-exercise")  # every view at 200 %: test_every_view_fits_at_200_percent_text_...
    assert not cut_off(window), cut_off(window)
    # The patient turns high contrast off and the text back to 100 %: the plots follow without a restart.
    apply_style(QApplication.instance(), 100, False)
    check(TICK_PT, AXIS_LABEL_PT, False)
    assert window.session_view.plot.getPlotItem().legend.isVisible()
    assert window.session_view.curve_labels[0].color == QColor("#1f5fbf")
    assert goal_row() == (0, 1) and nav_row(start) == 0  # beside the next steps again


def nav_row(start) -> int:
    """The row of the start page's Start button under the page."""
    nav = start._footer_layout
    return nav.getItemPosition(nav.indexOf(start.start_button))[0]


def test_the_start_page_fits_1280x800_with_a_home_program(make_window, qtbot, db_path, screenshot):
    """At 100 % text, a patient with a two-exercise home program and a session today: the start page does not
    scroll and nothing on it is cut off (the weekly goal beside the Start button); at 200 % it scrolls
    (test_every_view_fits_at_200_percent_text_in_high_contrast)."""
    from datetime import datetime, timezone

    from assessment.programs import Exercise, Program, save_program
    from assessment.programs.calendar import local_zone_name, today
    from assessment.storage import Database
    from tests.assessment.program_helpers import store_session

    window = make_window()
    assert (window.width(), window.height()) == (1280, 800)
    pid = add_patient(window, qtbot, "Cy Example")
    zone = local_zone_name()
    with Database.open(db_path) as db:
        save_program(db, pid, Program((Exercise("fist_clench", 5, 2), Exercise("index_point", 10, 1)),
                                      sessions_per_day=2, days_per_week=5, start=today(zone)), zone_name=zone)
        store_session(db, pid, "fist_clench", datetime.now(timezone.utc).isoformat(), moved=10)
    window.ctx.data_changed.emit()
    window.show_view(0)
    view = window.start_view
    qtbot.waitUntil(lambda: "Fist clench" in view.todays_plan.items.text()
                    and "streak" in view.weekly_goal.goal_label.text(), timeout=5000)
    qtbot.wait(50)
    screenshot(window, "start-1280x800-home-program")
    viewport = window.current_scroll_area().viewport()
    assert view.height() <= viewport.height() and view.width() <= viewport.width(), (
        f"the start page needs {view.width()}x{view.height()}, the window has {viewport.width()}x{viewport.height()}")
    assert view.weekly_goal.isVisible() and view.start_button.isVisible()
    assert not cut_off(window), cut_off(window)


def test_the_trend_in_high_contrast_tells_its_lines_apart_by_style_and_marker(make_window, qtbot, db_path,
                                                                             settings_path, screenshot,
                                                                             restore_style):
    """Five fingers' active range over three sessions in high contrast: dark lines, each its own line style
    and marker (and its name in the legend under the plot), never its colour alone (out/screenshots/hc100-*)."""
    from app.plot_look import HC_COLOURS
    from assessment.storage import Database
    from tests.app.test_progress import N_SESSIONS, seed_sessions

    seed_sessions(db_path)
    with Database.open(db_path) as db, db.transaction() as c:  # a week apart: lines between the sessions
        c.execute("UPDATE sessions SET started_utc = printf('2026-11-%02dT10:00:00+00:00', 7 * id)")
    settings = keys.open_settings(settings_path)
    keys.write(settings, keys.UI_HIGH_CONTRAST, 1)
    settings.sync()
    window = make_window()
    qtbot.waitUntil(lambda: window.start_view.patients.count() == 1, timeout=5000)
    window.start_view.patients.setCurrentRow(0)
    window.show_view(4)
    view = window.progress_view
    qtbot.waitUntil(lambda: view.table.rowCount() == N_SESSIONS, timeout=5000)
    view.trend_combo.setCurrentIndex(view.trend_combo.findData("arom"))
    items = view.trend_plot.getPlotItem().listDataItems()
    assert len(items) == 5
    looks = {(item.opts["pen"].style(), item.opts["symbol"]) for item in items}
    assert len(looks) == 5  # no two alike but for their colour
    colours = [item.opts["pen"].color().name() for item in items]
    assert set(colours) <= set(HC_COLOURS) and len(set(colours)) == 5  # dark, and each its own
    assert all(item.opts["pen"].widthF() >= 3.0 for item in items)
    assert all(word in view.trend_legend.text() for word in ("thumb", "index", "middle", "ring", "little"))
    screenshot(view, "hc100-5-progress-trend")
