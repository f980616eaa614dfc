"""The main window: a navigation bar, one view at a time, the glove's state always in the status bar.

One timer at a fixed frame rate (60 Hz, issue 18) pulls the engine's snapshot and asks the visible view to
redraw from the ring buffer; closing the window stops the engine (with a time limit) and waits for background
jobs.

Switching views does only what the new view needs: the progress view reloads its history (a query, its
table, its trend plot, the selected session's replay) when sessions were stored since it last loaded, not on
every show, and a hidden progress view does not reload at all when a session is stored: it is marked stale
and reloads when it is next shown (a session stored mid-exercise no longer redraws a page nobody sees).
"""

from __future__ import annotations

from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QCloseEvent, QKeySequence, QShortcut
from PySide6.QtWidgets import (
    QApplication,
    QButtonGroup,
    QFrame,
    QHBoxLayout,
    QLabel,
    QMainWindow,
    QScrollArea,
    QSizePolicy,
    QStackedWidget,
    QToolButton,
    QVBoxLayout,
    QWidget,
)

from app import settings as keys
from app.background import wait_for_background
from app.context import AppContext
from app.i18n import message as translated
from app.style import apply_settings_style
from app.views.calibration import CalibrationView
from app.views.game import GameView
from app.views.live_joints import LiveJointsView
from app.views.progress import ProgressView
from app.views.session import SessionView
from app.views.start import StartView
from app.warm_up import start_warm_up
from app.widgets.link_badge import LinkBadge
from app.widgets.sync_status import SyncStatusLabel
from glove.version import __version__

FRAME_RATE_HZ = 60
STOP_TIMEOUT_S = 5.0


def scrolling(view: QWidget) -> QWidget:
    """``view`` in a frameless scroll area: a view that needs more room than the window has (text at 200 %)
    scrolls, instead of being squeezed until its words are cut. A view's ``footer`` (its next steps), when it
    has one, stays under the scroll area, always in sight."""
    area = QScrollArea()
    area.setWidgetResizable(True)
    area.setFrameShape(QFrame.Shape.NoFrame)
    area.setWidget(view)
    footer = getattr(view, "footer", None)
    if footer is None:
        return area
    view.layout().removeWidget(footer)
    page = QWidget()
    column = QVBoxLayout(page)
    column.setContentsMargins(0, 0, 0, 0)
    column.addWidget(area, 1)
    column.addWidget(footer)
    return page


class MainWindow(QMainWindow):
    """The application window. ``ctx`` carries the settings, the database path and the engine.

    :attr:`language_chosen` ``(code)`` asks for the window to be built again in another language
    (:meth:`change_language`; :func:`app.gui.open_main_window` does it).
    """

    language_chosen = Signal(str)

    def __init__(self, ctx: AppContext):
        super().__init__()
        self.ctx = ctx
        apply_settings_style(QApplication.instance(), ctx.settings)  # the patient's text size and contrast
        self.setWindowTitle(self.tr("Glove Rehab {version}").format(version=__version__))
        self.setMinimumSize(1024, 700)
        self.start_view = StartView(ctx)
        self.calibration_view = CalibrationView(ctx)
        self.session_view = SessionView(ctx)
        self.live_view = LiveJointsView(ctx)
        self.progress_view = ProgressView(ctx)
        self.views = [self.start_view, self.calibration_view, self.session_view, self.live_view, self.progress_view]
        self.game_view = GameView(ctx); self.views.append(self.game_view)  # noqa: E702 - the notes game (issue 17)

        self.stack = QStackedWidget()
        nav = QVBoxLayout()
        self.nav_buttons = QButtonGroup(self)
        self.nav_buttons.setExclusive(True)
        for i, view in enumerate(self.views):
            self.stack.addWidget(scrolling(view))
            button = QToolButton()
            button.setObjectName("nav")
            button.setText(f"{i + 1}  {view.title}")
            button.setToolTip(self.tr("{view} (Ctrl+{key})").format(view=view.title, key=i + 1))
            button.setCheckable(True)
            button.setAccessibleName(view.title)
            button.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)  # one width for all
            self.nav_buttons.addButton(button, i)
            nav.addWidget(button)
            QShortcut(QKeySequence(f"Ctrl+{i + 1}"), self, lambda i=i: self.show_view(i))
        nav.addStretch(1)
        self.nav_buttons.idClicked.connect(self.show_view)
        # Spoken cues, text size, contrast: a large button of its own, and Ctrl+, as elsewhere.
        self.settings_button = QToolButton()
        self.settings_button.setObjectName("nav")
        self.settings_button.setText(self.tr("⚙  Settings"))
        self.settings_button.setToolTip(self.tr("Settings: spoken cues, text size, contrast (Ctrl+,)"))
        self.settings_button.setAccessibleName(self.tr("Settings"))
        self.settings_button.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.settings_button.clicked.connect(self.show_preferences)
        nav.addWidget(self.settings_button)
        self.preferences_shortcut = QShortcut(QKeySequence("Ctrl+,"), self, self.show_preferences)
        self.preferences_dialog = None
        self.patient_label = QLabel(self.tr("No patient chosen"))
        self.patient_label.setWordWrap(True)
        nav.addWidget(self.patient_label)
        side = QWidget()
        side.setLayout(nav)
        # As wide as its buttons need at the patient's text size (200 % doubles them), never narrower than 200.
        side.setMinimumWidth(200)
        side.setSizePolicy(QSizePolicy.Policy.Fixed, QSizePolicy.Policy.Preferred)
        central = QWidget()
        row = QHBoxLayout(central)
        row.addWidget(side)
        row.addWidget(self.stack, 1)
        self.setCentralWidget(central)

        self.badge = LinkBadge()
        self.statusBar().addPermanentWidget(self.badge)
        self.message = QLabel("")
        self.statusBar().addWidget(self.message, 1)
        self.sync_status = SyncStatusLabel(ctx.db_path)  # hidden unless a clinic server is set up
        self.statusBar().addPermanentWidget(self.sync_status)
        ctx.data_changed.connect(self.sync_status.wake)

        self.start_view.go_session.connect(lambda: self.show_view(2))
        ctx.exercise_requested.connect(self._exercise_requested)
        self.start_view.go_calibration.connect(lambda: self.show_view(1))
        ctx.patient_changed.connect(self._patient_changed)
        ctx.engine.failed.connect(lambda m: self.message.setText(f"✖ {translated(m)}"))
        ctx.engine.started.connect(lambda: self.message.setText(""))
        self._progress_stale = True  # it has never loaded
        ctx.data_changed.connect(self._data_changed)
        QShortcut(QKeySequence.StandardKey.Quit, self, self.close)
        help_menu = self.menuBar().addMenu(self.tr("&Help"))
        self.about_action = help_menu.addAction(self.tr("&About Glove Rehab…"))
        self.about_action.setShortcut(QKeySequence(QKeySequence.StandardKey.HelpContents))  # F1
        self.about_action.triggered.connect(self.show_about)
        self.about_dialog = None

        self.timer = QTimer(self)
        # Precise: a coarse timer may slip by 5 % of its interval, which at 60 Hz drops frames.
        self.timer.setTimerType(Qt.TimerType.PreciseTimer)
        self.timer.setInterval(int(1000 / FRAME_RATE_HZ))  # 16 ms: 62.5 Hz, so that 60 frames/s are reached
        self.timer.timeout.connect(self.refresh)
        self.timer.start()
        self._restore()
        start_warm_up()
        self.show_view(keys.read(ctx.settings, keys.WINDOW_VIEW) if ctx.patient_id is not None else 0)

    def show_view(self, index: int) -> None:
        index = max(0, min(int(index), len(self.views) - 1))
        self.stack.setCurrentIndex(index)
        self.nav_buttons.button(index).setChecked(True)
        keys.write(self.ctx.settings, keys.WINDOW_VIEW, index)
        view = self.views[index]
        if view is self.progress_view:
            if self._progress_stale:
                self._progress_stale = False
                view.shown()
        elif hasattr(view, "shown"):
            view.shown()
        self.refresh()

    def change_language(self, code: str) -> None:
        """Show the window in the language ``code`` ("" the system's), already written to ``UI_LANGUAGE``:
        the window is built again (closing this one stops the glove: a language is chosen between sessions)."""
        self.language_chosen.emit(code)

    def _data_changed(self) -> None:
        """Sessions or calibrations were stored: the progress view reloads now if it is shown, else when it is."""
        if self.current_view() is self.progress_view:
            self.progress_view.reload()
        else:
            self._progress_stale = True

    def show_about(self) -> None:
        """The About dialog (Help menu, F1): program, version, data folder, privacy."""
        from app.about import AboutDialog

        if self.about_dialog is None:
            self.about_dialog = AboutDialog(self.ctx.db_path, self.ctx.settings.fileName(), self)
        self.about_dialog.open()

    def _exercise_requested(self, protocol: str, reps: int, sets: int) -> None:
        """Today's plan chose an exercise: the exercise page, set to it."""
        self.session_view.prepare(protocol, reps, sets)
        self.show_view(self.views.index(self.session_view))

    def show_preferences(self) -> None:
        """The settings dialog (spoken cues, text size, contrast); its changes apply at once."""
        from app.views.preferences import PreferencesDialog

        if self.preferences_dialog is None:
            self.preferences_dialog = PreferencesDialog(self.ctx, self)
        self.preferences_dialog.open()

    def current_view(self) -> QWidget:
        return self.views[self.stack.currentIndex()]

    def current_scroll_area(self) -> QScrollArea:
        """The scroll area the current view sits in (its page may hold a footer beside it: :func:`scrolling`)."""
        page = self.stack.currentWidget()
        return page if isinstance(page, QScrollArea) else page.findChild(QScrollArea)

    def _patient_changed(self, _pid, name: str) -> None:
        self.patient_label.setText(self.tr("Patient:\n{name}").format(name=name) if name
                                   else self.tr("No patient chosen"))

    def refresh(self) -> None:
        """One frame: the link badge, and the visible view from the ring buffer."""
        snap = self.ctx.engine.status.snapshot()
        self.badge.show_status(snap)
        self.current_view().refresh(snap)

    # --- settings and closing --------------------------------------------------------------------------

    def _restore(self) -> None:
        geometry = keys.read(self.ctx.settings, keys.WINDOW_GEOMETRY)
        if geometry is not None:
            self.restoreGeometry(geometry)
        else:
            self.resize(1280, 800)

    def closeEvent(self, event: QCloseEvent) -> None:
        self.timer.stop()
        keys.write(self.ctx.settings, keys.WINDOW_GEOMETRY, self.saveGeometry())
        if not self.ctx.engine.stop(STOP_TIMEOUT_S):
            self.message.setText(self.tr("The glove did not stop in time; closing anyway."))
        wait_for_background(int(STOP_TIMEOUT_S * 1000))
        self.ctx.close_speaker()
        self.sync_status.stop()
        self.ctx.settings.sync()
        super().closeEvent(event)
