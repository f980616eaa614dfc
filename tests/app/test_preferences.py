"""The settings dialog: opened with the Settings button and Ctrl+,, every change applied at once (the speaker's
volume and rate, the window's text size and contrast) and remembered for the next start."""

from __future__ import annotations

from PySide6.QtCore import Qt
from PySide6.QtWidgets import QApplication, QFormLayout

from app import settings as keys
from app.speech import Speaker
from app.style import apply_style
from tests.app.test_speech import RecordingBackend


def test_settings_apply_at_once_and_are_remembered(make_window, qtbot, settings_path, screenshot):
    window = make_window()
    backend = RecordingBackend()
    window.ctx.use_speaker(Speaker(backend))
    window.settings_button.click()
    dialog = window.preferences_dialog
    qtbot.waitExposed(dialog)
    assert isinstance(dialog.form, QFormLayout) and dialog.form.rowCount() >= 6  # the place for more rows
    screenshot(dialog, "6-settings")

    dialog.volume_slider.setValue(40)
    dialog.rate_slider.setValue(-3)
    assert dialog.volume_label.text() == "40 %" and dialog.rate_label.text() == "slower (-3)"
    keys.write(window.ctx.settings, keys.UI_LANGUAGE, "es")
    dialog.test_button.click()
    qtbot.waitUntil(lambda: len(backend.spoken) == 1, timeout=2000)
    text, language, volume, rate = backend.spoken[0]
    assert text and language == "es" and (volume, rate) == (0.4, -0.3)

    dialog.speech_check.setChecked(False)
    assert not window.ctx.speaker.enabled and not dialog.test_button.isEnabled()
    dialog.text_scale_spin.setValue(150)
    dialog.contrast_check.setChecked(True)
    sheet = QApplication.instance().styleSheet()
    assert "font-size: 20pt" in sheet and "border: 6px solid #000000" in sheet  # 13 pt x 1.5, thick black focus
    qtbot.keyClick(dialog, Qt.Key.Key_Escape)
    qtbot.waitUntil(lambda: not dialog.isVisible(), timeout=2000)
    window.close()

    again = keys.open_settings(settings_path)
    assert [keys.read(again, k) for k in (keys.SPEECH_ENABLED, keys.SPEECH_VOLUME, keys.SPEECH_RATE,
                                          keys.UI_TEXT_SCALE, keys.UI_HIGH_CONTRAST)] == [0, 40, -3, 150, 1]
    reopened = make_window()  # the next start: the same look, the same voice
    try:
        assert "font-size: 20pt" in QApplication.instance().styleSheet()
        assert not reopened.ctx.speaker.enabled and reopened.ctx.speaker.volume_percent == 40
        reopened.show_preferences()
        d = reopened.preferences_dialog
        assert (d.text_scale_spin.value(), d.contrast_check.isChecked(), d.speech_check.isChecked()) == (150, True,
                                                                                                      False)
        d.close()
    finally:
        apply_style(QApplication.instance())


def test_ctrl_comma_opens_the_settings(make_window, qtbot):
    window = make_window()
    window.activateWindow()
    qtbot.waitUntil(window.isActiveWindow, timeout=5000)
    qtbot.keyClick(window, Qt.Key.Key_Comma, Qt.KeyboardModifier.ControlModifier)
    qtbot.waitUntil(lambda: window.preferences_dialog is not None and window.preferences_dialog.isVisible(),
                    timeout=2000)
    window.preferences_dialog.close()
