"""Settings remembered between runs (QSettings): last patient, glove choice, window geometry, plotted joints.

Every key the app reads or writes is declared once below, in :data:`SETTINGS`, with its type and default;
code reads and writes through :func:`read` and :func:`write` with those declarations, never with a literal
key. Everything goes through :func:`open_settings`, so tests point it at a temporary file
(``GLOVE_REHAB_SETTINGS`` or an explicit path) and never touch the user's settings.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

from PySide6.QtCore import QByteArray, QSettings

ENV_VAR = "GLOVE_REHAB_SETTINGS"
ORGANIZATION = "Glove Rehab"
APPLICATION = "glove-rehab"


@dataclass(frozen=True)
class Setting:
    """One remembered value: its QSettings ``key``, its ``type`` (str, int, tuple of str, or bytes for Qt's
    saved geometry) and the ``default`` read when it is missing or unreadable."""

    key: str
    type: type
    default: Any
    doc: str = ""


PATIENT_LAST = Setting("patient/last", str, "", "the name of the patient chosen last")
GLOVE_KIND = Setting("glove/kind", str, "auto", "the glove choice: auto, port or sim (app.context.SOURCE_KINDS)")
GLOVE_PORT = Setting("glove/port", str, "", "the serial port chosen")
GLOVE_SIM_LAYOUT = Setting("glove/sim_layout", str, "full", "the simulated glove's layout: full or reduced")
GLOVE_SIM_GLOVE_SEED = Setting("glove/sim_glove_seed", int, 1,
                               "the simulated glove's own seed (its IMU errors and serial number SIM-<seed>)")
GLOVE_SIM_SEED = Setting("glove/sim_seed", int, 1, "the next simulated patient's seed (incremented on use)")
SESSION_PROTOCOL = Setting("session/protocol", str, "fist_clench", "the protocol chosen last")
SESSION_REPS = Setting("session/reps", int, 5, "the repetitions chosen last")
LIVE_JOINTS = Setting("live/joints", tuple,
                      ("index_mcp_flex", "index_pip_flex", "middle_mcp_flex", "thumb_mcp_flex"),
                      "the joints plotted in the live view")
WINDOW_VIEW = Setting("window/view", int, 0, "the view shown last (its index)")
WINDOW_GEOMETRY = Setting("window/geometry", bytes, None, "the window's geometry (QWidget.saveGeometry)")
SPEECH_ENABLED = Setting("speech/enabled", int, 1, "whether cues are spoken aloud: 1 yes, 0 no")
SPEECH_VOLUME = Setting("speech/volume", int, 80, "the spoken cues' volume, percent (0-100)")
SPEECH_RATE = Setting("speech/rate", int, 0, "the spoken cues' rate, -10 (slow) to 10 (fast); 0 the voice's own")
UI_LANGUAGE = Setting("ui/language", str, "", "the language of the window: a code such as en, de, es; empty for "
                      "the system's")
UI_HIGH_CONTRAST = Setting("ui/high_contrast", int, 0, "the high-contrast look: 1 on, 0 off")
UI_TEXT_SCALE = Setting("ui/text_scale", int, 100, "the size of the window's text, percent of normal (100-200)")
SESSION_SETS = Setting("session/sets", int, 1, "the sets chosen last (each of SESSION_REPS repetitions)")

#: Every key the app remembers.
SETTINGS = (PATIENT_LAST, GLOVE_KIND, GLOVE_PORT, GLOVE_SIM_LAYOUT, GLOVE_SIM_GLOVE_SEED, GLOVE_SIM_SEED,
            SESSION_PROTOCOL, SESSION_REPS, LIVE_JOINTS, WINDOW_VIEW, WINDOW_GEOMETRY, SPEECH_ENABLED, SPEECH_VOLUME,
            SPEECH_RATE, UI_LANGUAGE, UI_HIGH_CONTRAST, UI_TEXT_SCALE, SESSION_SETS)


def open_settings(path: str | os.PathLike | None = None) -> QSettings:
    """The settings store: ``path`` (an INI file), else ``$GLOVE_REHAB_SETTINGS``, else the user's."""
    path = path or os.environ.get(ENV_VAR)
    if path:
        return QSettings(str(path), QSettings.Format.IniFormat)
    return QSettings(QSettings.Format.IniFormat, QSettings.Scope.UserScope, ORGANIZATION, APPLICATION)


def read(settings: QSettings, setting: Setting):
    """The value of ``setting``, of its type; its default when missing or unreadable."""
    value = settings.value(setting.key, None)
    if value is None:
        return setting.default
    if setting.type is str:
        return str(value)
    if setting.type is int:
        try:
            return int(value)
        except (TypeError, ValueError):
            return setting.default
    if setting.type is tuple:
        # Stored as one comma-separated string (an INI file reads a one-item list back as a plain string).
        return tuple(v for v in value.split(",") if v) if isinstance(value, str) else tuple(str(v) for v in value)
    if setting.type is bytes:
        return value if isinstance(value, QByteArray) and not value.isEmpty() else setting.default
    raise TypeError(f"setting {setting.key}: unsupported type {setting.type!r}")


def write(settings: QSettings, setting: Setting, value) -> None:
    """Remember ``value`` for ``setting``."""
    if setting.type is tuple:
        value = ",".join(value)
    elif setting.type in (str, int):
        value = setting.type(value)
    settings.setValue(setting.key, value)
