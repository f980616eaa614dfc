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
