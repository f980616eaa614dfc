"""Look and feel: large fonts, big focus rectangles, and shapes beside colours so nothing relies on colour.

Patients see at least 16 pt everywhere in their views (cues far larger); therapists' views use 13 pt. The
patient may make all text larger (``UI_TEXT_SCALE``, 100-200 % of these sizes) and choose a high-contrast look
(``UI_HIGH_CONTRAST``): black on white, every control framed in black, thick black focus frames, the checked
navigation button inverted (white on black) and bold, so that no state is told by a colour or a shade alone.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QApplication

BASE_PT = 13
PATIENT_PT = 18
CUE_PT = 54
COUNTDOWN_PT = 40
TABLE_PT = 14
HEADING_PT = 20
NAV_PT = 15
KEY_PT = 20  # the key hints of the session ("Space: pause")
TEXT_SCALE_RANGE = (100, 200)  # percent
# No text grows past the cue's 54 pt: the cue is read from across a room at 100 %, and doubled it would no longer
# fit its box beside the hand. The larger text size makes the small text legible, up to the cue's size.
# Minimum heights of the big buttons grow by at most LARGE_SCALE_MAX (their text stays within the cue's size).
LARGE_SCALE_MAX = 1.25

# Link and verdict marks: a shape and a word, with a colour as a third cue only (the word translated where shown,
# context "marks").
MARKS = {
    "connected": ("●", QT_TRANSLATE_NOOP("marks", "Connected"), "#1b7f3b"),
    "connecting": ("◌", QT_TRANSLATE_NOOP("marks", "Connecting…"), "#555555"),
    "lost": ("▲", QT_TRANSLATE_NOOP("marks", "Lost"), "#b00020"),
    "reconnecting": ("↻", QT_TRANSLATE_NOOP("marks", "Reconnecting…"), "#a15c00"),
    "ended": ("■", QT_TRANSLATE_NOOP("marks", "Ended"), "#555555"),
    "closed": ("○", QT_TRANSLATE_NOOP("marks", "Not connected"), "#555555"),
    "ok": ("✔", QT_TRANSLATE_NOOP("marks", "Good"), "#1b7f3b"),
    "problem": ("✖", QT_TRANSLATE_NOOP("marks", "Repeat"), "#b00020"),
    "warning": ("⚠", QT_TRANSLATE_NOOP("marks", "Check"), "#a15c00"),
}

_SHEET = """
QWidget { font-size: %(base)dpt; }
QPushButton, QToolButton { padding: 6px 14px; min-height: %(button_h)dpx; }
QPushButton:focus, QToolButton:focus, QComboBox:focus, QLineEdit:focus, QListWidget:focus, QTableWidget:focus,
QSpinBox:focus, QRadioButton:focus, QCheckBox:focus, QSlider:focus, QTreeWidget:focus {
    border: %(focus)dpx solid %(focus_colour)s; border-radius: 4px;
}
QToolButton#nav { min-width: 150px; min-height: %(big_h)dpx; text-align: left; font-size: %(nav)dpt; }
QToolButton#nav:checked { background: %(nav_checked_bg)s; color: %(nav_checked_fg)s;
                          border-left: 8px solid %(focus_colour)s; font-weight: bold; }
QLabel#cue, QWidget#patient QLabel#cue { font-size: %(cue)dpt; font-weight: bold; }
QLabel#countdown, QWidget#patient QLabel#countdown { font-size: %(countdown)dpt; font-weight: bold;
                                                     color: %(countdown_colour)s; }
QWidget#patient QLabel, QWidget#patient QPushButton, QWidget#patient QComboBox, QWidget#patient QSpinBox,
QWidget#patient QListWidget, QWidget#patient QLineEdit, QWidget#patient QRadioButton, QWidget#patient QGroupBox,
QWidget#patient QCheckBox, QWidget#patient QSlider {
    font-size: %(patient)dpt;
}
QWidget#patient QLineEdit { min-height: %(line_h)dpx; padding: 2px 6px; }
QTableWidget, QHeaderView::section { font-size: %(table)dpt; }
QPushButton#primary { font-size: %(patient)dpt; font-weight: bold; min-height: %(big_h)dpx; padding: 8px 28px; }
QLabel#heading, QWidget#patient QLabel#heading { font-size: %(heading)dpt; font-weight: bold; }
QTabBar QToolButton { padding: 0px; min-height: 0px; min-width: 0px; }
QTabBar::scroller { width: %(scroller)dpx; }
QLabel#keyhint, QWidget#patient QLabel#keyhint { font-size: %(key)dpt; font-weight: bold; padding: 4px 12px;
                                                 border: 3px solid %(fg)s; border-radius: 8px; }
"""

# High contrast: black on white everywhere; frames instead of shades; focus a thick black frame.
_HIGH_CONTRAST = """
QWidget { background: #ffffff; color: #000000; }
QPushButton, QToolButton, QComboBox, QSpinBox, QLineEdit, QListWidget, QTableWidget, QTreeWidget, QTextEdit,
QTextBrowser, QPlainTextEdit, QGroupBox, QFrame[frameShape="6"] {
    border: 2px solid #000000; background: #ffffff; color: #000000;
}
QGroupBox { margin-top: 1.4em; padding-top: 0.3em; font-weight: bold; }
QGroupBox::title { subcontrol-origin: margin; subcontrol-position: top left; left: 8px; padding: 0px 4px; }
QPushButton:disabled, QToolButton:disabled, QComboBox:disabled, QSpinBox:disabled, QLineEdit:disabled {
    border: 2px dashed #000000; color: #000000;
}
QPushButton:pressed, QToolButton:pressed { background: #000000; color: #ffffff; }
QTableWidget::item:selected, QListWidget::item:selected, QTreeWidget::item:selected,
QComboBox QAbstractItemView::item:selected { background: #000000; color: #ffffff; }
QHeaderView::section { background: #ffffff; color: #000000; border: 1px solid #000000; font-weight: bold; }
QCheckBox::indicator, QRadioButton::indicator { width: 22px; height: 22px; border: 3px solid #000000;
                                                 background: #ffffff; }
QCheckBox::indicator:checked { background: #000000; }
QRadioButton::indicator { border-radius: 13px; }
QRadioButton::indicator:checked { background: #000000; }
QSlider::groove:horizontal { height: 8px; border: 2px solid #000000; background: #ffffff; }
QSlider::handle:horizontal { width: 24px; margin: -10px 0; background: #000000; border: 2px solid #000000; }
QScrollBar:vertical { width: 22px; background: #ffffff; border: 2px solid #000000; }
QScrollBar:horizontal { height: 22px; background: #ffffff; border: 2px solid #000000; }
QScrollBar::handle { background: #000000; min-width: 40px; min-height: 40px; }
QScrollBar::add-line, QScrollBar::sub-line { width: 0px; height: 0px; }
QTabBar::tab { border: 2px solid #000000; padding: 4px 10px; background: #ffffff; color: #000000; }
QTabBar::tab:selected { background: #000000; color: #ffffff; font-weight: bold; }
QStatusBar, QMenuBar { border-top: 2px solid #000000; }
QToolTip { background: #ffffff; color: #000000; border: 2px solid #000000; }
"""


def text_scale_percent(percent: int) -> int:
    """``UI_TEXT_SCALE`` kept inside 100-200 %."""
    lo, hi = TEXT_SCALE_RANGE
    return int(min(max(int(percent), lo), hi))


def stylesheet(text_scale: int = 100, high_contrast: bool = False) -> str:
    """The application's style sheet, its font sizes scaled by ``text_scale`` percent."""
    k = text_scale_percent(text_scale) / 100.0

    def pt(size: int) -> int:
        return int(round(min(size * k, max(size, CUE_PT))))

    sheet = _SHEET % {
        "base": pt(BASE_PT), "patient": pt(PATIENT_PT), "cue": pt(CUE_PT), "countdown": pt(COUNTDOWN_PT),
        "table": pt(TABLE_PT), "heading": pt(HEADING_PT), "nav": pt(NAV_PT), "key": pt(KEY_PT),
        "focus": 6 if high_contrast else 4, "focus_colour": "#000000" if high_contrast else "#1f5fbf",
        "nav_checked_bg": "#000000" if high_contrast else "#dbe6f7",
        "nav_checked_fg": "#ffffff" if high_contrast else "#000000",
        "countdown_colour": "#000000" if high_contrast else "#1f5fbf",
        # Minimum heights grow with the text (a fixed one would clip the larger text of the same button).
        "button_h": int(round(32 * k)), "big_h": int(round(56 * min(k, LARGE_SCALE_MAX))), "line_h": int(round(40 * k)),
        "fg": "#000000", "scroller": int(round(48 * k)),  # the tabs' two arrows, when they do not all fit
    }
    return sheet + (_HIGH_CONTRAST if high_contrast else "")


class LookNotifier(QObject):
    """``changed(text_scale, high_contrast)``: the look was applied again (the patient changed it). What the
    style sheet does not reach, the plots and the 3D hand, follows it (:mod:`app.plot_look`)."""

    changed = Signal(int, bool)


_NOTIFIER: LookNotifier | None = None


def look_notifier() -> LookNotifier:
    """The one :class:`LookNotifier` of the process (made at the first call)."""
    global _NOTIFIER
    if _NOTIFIER is None:
        _NOTIFIER = LookNotifier()
    return _NOTIFIER


def apply_style(app: QApplication, text_scale: int = 100, high_contrast: bool = False) -> None:
    """Give the application the app's font size and style sheet (``text_scale`` percent, high contrast or not),
    and tell the plots and the 3D hand (:func:`look_notifier`)."""
    font = QFont(app.font())
    font.setPointSize(int(round(BASE_PT * text_scale_percent(text_scale) / 100.0)))
    app.setFont(font)
    app.setStyleSheet(stylesheet(text_scale, high_contrast))
    look_notifier().changed.emit(text_scale_percent(text_scale), bool(high_contrast))


def apply_settings_style(app: QApplication, settings) -> None:
    """The style the patient chose in ``settings`` (``UI_TEXT_SCALE``, ``UI_HIGH_CONTRAST``)."""
    from app import settings as keys

    apply_style(app, keys.read(settings, keys.UI_TEXT_SCALE), bool(keys.read(settings, keys.UI_HIGH_CONTRAST)))
