"""Look and feel: large fonts, big focus rectangles, and shapes beside colours so nothing relies on colour.

Patients see at least 16 pt everywhere in their views (cues far larger); therapists' views use 13 pt.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP
from PySide6.QtGui import QFont
from PySide6.QtWidgets import QApplication

BASE_PT = 13
PATIENT_PT = 18
CUE_PT = 54
COUNTDOWN_PT = 40
TABLE_PT = 14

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

STYLESHEET = """
QWidget { font-size: %(base)dpt; }
QPushButton, QToolButton { padding: 6px 14px; min-height: 32px; }
QPushButton:focus, QToolButton:focus, QComboBox:focus, QLineEdit:focus, QListWidget:focus, QTableWidget:focus,
QSpinBox:focus, QRadioButton:focus, QCheckBox:focus, QSlider:focus, QTreeWidget:focus {
    border: 4px solid #1f5fbf; border-radius: 4px;
}
QToolButton#nav { min-width: 150px; min-height: 56px; text-align: left; font-size: 15pt; }
QToolButton#nav:checked { background: #dbe6f7; border-left: 8px solid #1f5fbf; font-weight: bold; }
QLabel#cue, QWidget#patient QLabel#cue { font-size: %(cue)dpt; font-weight: bold; }
QLabel#countdown, QWidget#patient QLabel#countdown { font-size: %(countdown)dpt; font-weight: bold; color: #1f5fbf; }
QWidget#patient QLabel, QWidget#patient QPushButton, QWidget#patient QComboBox, QWidget#patient QSpinBox,
QWidget#patient QListWidget, QWidget#patient QLineEdit, QWidget#patient QRadioButton, QWidget#patient QGroupBox {
    font-size: %(patient)dpt;
}
QWidget#patient QLineEdit { min-height: 40px; padding: 2px 6px; }
QTableWidget, QHeaderView::section { font-size: %(table)dpt; }
QPushButton#primary { font-size: %(patient)dpt; font-weight: bold; min-height: 56px; padding: 8px 28px; }
QLabel#heading, QWidget#patient QLabel#heading { font-size: 20pt; font-weight: bold; }
""" % {"base": BASE_PT, "patient": PATIENT_PT, "cue": CUE_PT, "countdown": COUNTDOWN_PT, "table": TABLE_PT}


def apply_style(app: QApplication) -> None:
    """Give the application the app's font size and style sheet."""
    font = QFont(app.font())
    font.setPointSize(BASE_PT)
    app.setFont(font)
    app.setStyleSheet(STYLESHEET)
