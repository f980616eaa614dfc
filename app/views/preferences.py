"""The settings a patient chooses: spoken cues (on or off, volume, speed, a test), text size, high contrast.

Opened from the main window (the "Settings" button of the navigation, Ctrl+,). Every change is remembered
(:mod:`app.settings`) and applied at once: the speaker takes the new volume and speed for the next cue, the
window redraws with the new text size or contrast. The rows are in :attr:`PreferencesDialog.form`, a form
layout, so that other choices (the window's language) join them as rows of their own.
"""

from __future__ import annotations

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtWidgets import (
    QApplication,
    QCheckBox,
    QDialog,
    QDialogButtonBox,
    QFormLayout,
    QHBoxLayout,
    QLabel,
    QPushButton,
    QSlider,
    QSpinBox,
    QVBoxLayout,
    QWidget,
)

from app import settings as keys
from app.context import AppContext
from app.speech import speech_language
from app.style import TEXT_SCALE_RANGE, apply_settings_style

TEST_SENTENCE = QT_TRANSLATE_NOOP("PreferencesDialog", "Make a fist. Hold. Relax.")  # said in the cues' language
TEXT_SCALE_STEP = 25  # percent


def rate_words(step: int) -> str:
    """The speed of the voice in words, in the window's language: ``normal``, ``slower (-3)``, ``faster (+5)``."""
    if step == 0:
        return QCoreApplication.translate("PreferencesDialog", "normal")
    if step < 0:
        return QCoreApplication.translate("PreferencesDialog", "slower ({step})").format(step=step)
    return QCoreApplication.translate("PreferencesDialog", "faster (+{step})").format(step=step)


class PreferencesDialog(QDialog):
    """The settings dialog; ``changed`` after every change (already remembered and applied)."""

    changed = Signal()

    def __init__(self, ctx: AppContext, parent: QWidget | None = None):
        super().__init__(parent)
        self.ctx = ctx
        self.setObjectName("patient")
        self.setWindowTitle(self.tr("Settings"))
        s = ctx.settings
        speaker = ctx.speaker

        self.speech_check = QCheckBox(self.tr("Say the cues aloud"))
        self.speech_check.setChecked(bool(keys.read(s, keys.SPEECH_ENABLED)))
        self.speech_check.setAccessibleName(self.tr("spoken cues"))
        reason = speaker.unavailable_reason()
        self.speech_note = QLabel(f"⚠ {reason}." if reason
                                 else self.tr("Voice: {name}").format(name=speaker.backend_name))
        self.speech_note.setWordWrap(True)

        self.volume_slider = QSlider(Qt.Orientation.Horizontal)
        self.volume_slider.setRange(0, 100)
        self.volume_slider.setSingleStep(5)
        self.volume_slider.setPageStep(10)
        self.volume_slider.setValue(keys.read(s, keys.SPEECH_VOLUME))
        self.volume_slider.setAccessibleName(self.tr("volume"))
        self.volume_label = QLabel()
        self.rate_slider = QSlider(Qt.Orientation.Horizontal)
        self.rate_slider.setRange(-10, 10)
        self.rate_slider.setPageStep(2)
        self.rate_slider.setValue(keys.read(s, keys.SPEECH_RATE))
        self.rate_slider.setAccessibleName(self.tr("speed of the voice"))
        self.rate_label = QLabel()
        self.test_button = QPushButton(self.tr("Test the voice"))
        self.test_button.clicked.connect(self.test_voice)

        self.text_scale_spin = QSpinBox()
        self.text_scale_spin.setRange(*TEXT_SCALE_RANGE)
        self.text_scale_spin.setSingleStep(TEXT_SCALE_STEP)
        self.text_scale_spin.setSuffix(" %")
        self.text_scale_spin.setValue(keys.read(s, keys.UI_TEXT_SCALE))
        self.text_scale_spin.setAccessibleName(self.tr("text size"))
        self.contrast_check = QCheckBox(self.tr("High contrast (black on white)"))
        self.contrast_check.setChecked(bool(keys.read(s, keys.UI_HIGH_CONTRAST)))
        self.contrast_check.setAccessibleName(self.tr("high contrast"))

        #: The rows of the dialog; other settings are added as rows here (the window's language).
        self.form = QFormLayout()
        self.form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.DontWrapRows)
        self.form.addRow(self.tr("Spoken cues:"), self.speech_check)
        self.form.addRow("", self.speech_note)
        self.form.addRow(self.tr("Volume:"), self._with_value(self.volume_slider, self.volume_label))
        self.form.addRow(self.tr("Speed:"), self._with_value(self.rate_slider, self.rate_label))
        self.form.addRow("", self.test_button)
        self.form.addRow(self.tr("Text size:"), self.text_scale_spin)
        self.form.addRow(self.tr("Contrast:"), self.contrast_check)
        # The window's language: choosing one builds the window again in it (MainWindow.change_language); the
        # dialog closes first, since it belongs to the window that goes.
        from app.widgets.language_choice import LanguageChoice

        self.language_choice = LanguageChoice(s)
        self.form.addRow(self.tr("&Language:"), self.language_choice)
        self.language_choice.language_chosen.connect(self._language_chosen)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        self.close_button = buttons.button(QDialogButtonBox.StandardButton.Close)
        layout = QVBoxLayout(self)
        layout.addLayout(self.form)
        layout.addStretch(1)
        layout.addWidget(buttons)

        self._show_values()
        self.speech_check.toggled.connect(self._speech_changed)
        self.volume_slider.valueChanged.connect(self._speech_changed)
        self.rate_slider.valueChanged.connect(self._speech_changed)
        self.text_scale_spin.valueChanged.connect(self._look_changed)
        self.contrast_check.toggled.connect(self._look_changed)

    @staticmethod
    def _with_value(slider: QSlider, label: QLabel) -> QWidget:
        row = QWidget()
        h = QHBoxLayout(row)
        h.setContentsMargins(0, 0, 0, 0)
        h.addWidget(slider, 1)
        h.addWidget(label)
        return row

    def _language_chosen(self, code: str) -> None:
        self.accept()
        window = self.parent()
        if window is not None and hasattr(window, "change_language"):
            window.change_language(code)

    def _show_values(self) -> None:
        on = self.speech_check.isChecked()
        for w in (self.volume_slider, self.rate_slider, self.test_button):
            w.setEnabled(on)
        self.volume_label.setText(f"{self.volume_slider.value()} %")
        self.rate_label.setText(rate_words(self.rate_slider.value()))

    def _speech_changed(self, *_args) -> None:
        s = self.ctx.settings
        keys.write(s, keys.SPEECH_ENABLED, int(self.speech_check.isChecked()))
        keys.write(s, keys.SPEECH_VOLUME, self.volume_slider.value())
        keys.write(s, keys.SPEECH_RATE, self.rate_slider.value())
        self.ctx.speaker.apply_settings(s)
        self._show_values()
        self.changed.emit()

    def _look_changed(self, *_args) -> None:
        s = self.ctx.settings
        keys.write(s, keys.UI_TEXT_SCALE, self.text_scale_spin.value())
        keys.write(s, keys.UI_HIGH_CONTRAST, int(self.contrast_check.isChecked()))
        apply_settings_style(QApplication.instance(), s)
        self._fit()  # the dialog grows (or shrinks) with its text
        self.changed.emit()

    def _fit(self) -> None:
        """The dialog's size for its text: its size hint, and the height its wrapped labels need at the width
        it then has (the size hint takes them at another width)."""
        self.adjustSize()
        layout = self.layout()
        if layout.hasHeightForWidth():
            needed = layout.totalHeightForWidth(self.width())
            if needed > self.height():
                self.resize(self.width(), needed)

    def showEvent(self, event) -> None:
        self._fit()  # the text size may have changed since the dialog was made
        super().showEvent(event)

    def test_voice(self) -> None:
        """Say a sample of the cues with the chosen volume and speed."""
        self.ctx.speaker.say(self.tr(TEST_SENTENCE), speech_language(self.ctx.settings))
