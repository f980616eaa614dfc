"""Fixtures of the GUI tests: a temporary database and settings file per test, the app's style, and
screenshots of the views in ``out/screenshots`` (under a virtual X server the 3D hand is drawn with OpenGL).

Qt warnings fail these tests (``qt_log_level_fail``), as Python warnings fail every test.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")

from app.gui import prepare_qt  # noqa: E402 - before pytest-qt creates the QApplication

prepare_qt()

ROOT = Path(__file__).resolve().parents[2]
SCREENSHOTS = ROOT / "out" / "screenshots"


def pytest_collection_modifyitems(items):
    for item in items:
        if "tests/app" in str(item.fspath).replace(os.sep, "/"):
            item.add_marker(pytest.mark.qt_log_level_fail("WARNING"))


@pytest.fixture
def db_path(tmp_path) -> Path:
    return tmp_path / "sessions.sqlite3"


@pytest.fixture
def settings_path(tmp_path, monkeypatch) -> Path:
    path = tmp_path / "settings.ini"
    monkeypatch.setenv("GLOVE_REHAB_SETTINGS", str(path))
    # The windows of the tests are silent (app.speech) unless a test gives its speaker a backend of its own.
    monkeypatch.setenv("GLOVE_REHAB_SPEECH", "none")
    return path


@pytest.fixture
def make_window(qtbot, qapp, db_path, settings_path):
    """``make_window(sim_speed='8')``: a main window on the temporary database, the simulated glove chosen."""
    from app.context import AppContext
    from app.main_window import MainWindow
    from app.settings import open_settings
    from app.style import apply_style

    apply_style(qapp)
    made = []

    def make(sim_speed: str = "8", simulated: bool = True):
        ctx = AppContext(open_settings(settings_path), db_path, sim_speed=sim_speed)
        if simulated:
            ctx.set_source("sim", sim_layout="full")
        window = MainWindow(ctx)
        qtbot.addWidget(window)
        window.resize(1280, 800)
        window.show()
        qtbot.waitExposed(window)
        made.append(window)
        return window

    yield make
    for window in made:
        window.close()
        assert not window.ctx.engine.running, "the engine thread outlived its window"


@pytest.fixture
def screenshot(qapp):
    """``screenshot(widget, name)``: save ``out/screenshots/NAME.png`` (the GL hand composited in)."""
    from PySide6.QtGui import QPainter

    SCREENSHOTS.mkdir(parents=True, exist_ok=True)

    def save(widget, name: str) -> Path:
        qapp.processEvents()
        pixmap = widget.grab()
        from app.widgets.hand3d import Hand3DView

        # QWidget.grab() leaves OpenGL widgets blank on some drivers: paint their framebuffers in.
        painter = QPainter(pixmap)
        for hand in widget.findChildren(Hand3DView):
            if hand.isVisible() and hand.uses_opengl:
                pos = hand.view.mapTo(widget, hand.view.rect().topLeft())
                # Only where it is seen: a hand partly scrolled out of view is cut as on the screen.
                painter.setClipRegion(hand.view.visibleRegion().translated(pos))
                painter.drawImage(pos, hand.grab_image())
        painter.end()
        path = SCREENSHOTS / f"{name}.png"
        pixmap.save(str(path))
        return path

    return save


def add_patient(window, qtbot, name: str = "Ann Example") -> int:
    start = window.start_view
    start.new_name.setText(name)
    start.add_button.click()
    qtbot.waitUntil(lambda: window.ctx.patient_name == name, timeout=5000)
    return window.ctx.patient_id


def pytest_sessionfinish(session, exitstatus):
    """Destroy every window, GL surfaces included, while Qt is still whole.

    Left to interpreter shutdown, Python may free the QApplication before the OpenGL windows and their shared
    context, and Qt then crashes in its own teardown.
    """
    import gc

    from PySide6.QtCore import QCoreApplication, QEvent
    from PySide6.QtWidgets import QApplication

    app = QApplication.instance()
    if app is None:
        return
    for widget in app.topLevelWidgets():
        widget.close()
        widget.deleteLater()
    QCoreApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    app.processEvents()
    gc.collect()
