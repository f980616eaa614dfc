"""Spoken cues: the session's cue said aloud by the platform's own speech, nothing sent off the machine.

A :class:`Speaker` says the cue the session view shows, in the window's language, at the volume and rate the
patient chose, and can be switched off (``SPEECH_ENABLED``, ``SPEECH_VOLUME``, ``SPEECH_RATE``). It never
blocks the GUI thread: :meth:`Speaker.say` only posts the text to the speaker's own thread, where a backend
speaks it. A patient must hear the current step, not a queue: a new cue stops the one being said, and a cue
still waiting when a newer one comes is dropped unsaid.

Backends (:class:`SpeechBackend`), chosen by :func:`default_backend`:

- :class:`EspeakBackend`: the ``espeak-ng`` program (Debian/Ubuntu package ``espeak-ng``, 100+ languages)
  run as a subprocess; the first choice on Linux.
- :class:`QtSpeechBackend`: Qt's QtTextToSpeech (in the ``PySide6-Addons`` wheel, the ``speech`` extra):
  SAPI/WinRT on Windows, AVSpeechSynthesizer on macOS, the first choice there. On Linux its only engine talks
  to a speech-dispatcher daemon: the first use waits ~4 s for the daemon to start, and on a machine without
  a sound output the daemon was seen to hang (and the program's exit with it), so it comes second there.
- :class:`SilentBackend`: none is there; it says why (the preferences show it).

All of them speak on the machine itself. ``$GLOVE_REHAB_SPEECH`` forces one: ``qt``, ``espeak``, ``none``
(``auto`` is the default). The tests' windows run with ``none`` unless a test gives its own backend.
"""

from __future__ import annotations

import logging
import os
import shutil
import subprocess
import sys
from typing import Callable

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QLocale, QObject, QThread, Signal, Slot

from app import settings as keys

log = logging.getLogger(__name__)

ENV_VAR = "GLOVE_REHAB_SPEECH"
STOP_TIMEOUT_S = 2.0
# espeak-ng's own scales: amplitude 0-200 (100 its normal), speed in words per minute (175 its normal).
ESPEAK_NORMAL_WPM = 175.0
ESPEAK_MAX_AMPLITUDE = 100  # 100 % volume is espeak's normal loudness (above it the voice clips)


def volume_fraction(percent: int) -> float:
    """``SPEECH_VOLUME`` (0-100 %) as the 0-1 volume of a backend."""
    return min(max(float(percent), 0.0), 100.0) / 100.0


def rate_fraction(step: int) -> float:
    """``SPEECH_RATE`` (-10 slow .. 10 fast, 0 the voice's own) as the -1..1 rate of a backend."""
    return min(max(float(step), -10.0), 10.0) / 10.0


def _tr(text: str) -> str:
    """``text`` (context ``speech``) in the window's language: the reasons are shown in the settings dialog."""
    return QCoreApplication.translate("speech", text)


def speech_language(settings) -> str:
    """The language cues are spoken in: the window's (:func:`app.i18n.current_language`, which ``--language``
    may set for one run), else ``UI_LANGUAGE``, else the locale's (``de_DE``)."""
    from app.i18n import current_language

    shown = current_language()
    code = keys.read(settings, keys.UI_LANGUAGE)
    if shown and shown != "en":
        return shown
    return code or QLocale().name()


def language_candidates(language: str) -> list[str]:
    """Voice names to try for ``language`` (``de_DE``, ``de-de``, ``de``), most specific first, lower case."""
    code = language.replace("_", "-").lower().strip("-")
    if not code or code == "c":
        return []
    base = code.split("-")[0]
    return [code] if code == base else [code, base]


class SpeechBackend:
    """How a cue is spoken; a backend is used from the speaker's thread only.

    :meth:`speak` returns at once (the speech goes on by itself) and stops anything still being said.
    """

    name = "none"

    def unavailable_reason(self) -> str:
        """Why this backend cannot speak on this machine, in the window's language (shown in the settings);
        empty when it can."""
        return ""

    def speak(self, text: str, language: str) -> None:
        """Start saying ``text`` in ``language`` (a code such as ``de`` or ``de_DE``)."""
        raise NotImplementedError

    def stop(self) -> None:
        """Stop what is being said (nothing when silent)."""

    def set_volume(self, volume: float) -> None:
        """``volume`` 0 (silent) .. 1 (full), for what is said next."""

    def set_rate(self, rate: float) -> None:
        """``rate`` -1 (slowest) .. 1 (fastest), 0 the voice's own, for what is said next."""

    def close(self) -> None:
        """Stop and let go of the platform's speech."""
        self.stop()


class SilentBackend(SpeechBackend):
    """No speech on this machine; ``reason`` says why."""

    def __init__(self, reason: str = QT_TRANSLATE_NOOP("speech", "spoken cues are switched off for this run")):
        self.reason = reason

    def unavailable_reason(self) -> str:
        return _tr(self.reason)

    def speak(self, text: str, language: str) -> None:
        pass


class EspeakBackend(SpeechBackend):
    """``espeak-ng`` as a subprocess: one process per cue, ended when the next cue comes.

    Parameters
    ----------
    program : the ``espeak-ng`` executable (None: looked up on ``PATH``).
    """

    name = "espeak-ng"

    def __init__(self, program: str | None = None):
        self.program = program or shutil.which("espeak-ng")
        self.volume = 1.0
        self.rate = 0.0
        self._voices: set[str] | None = None
        self._process: subprocess.Popen | None = None

    def unavailable_reason(self) -> str:
        return "" if self.program else QCoreApplication.translate("speech", "the espeak-ng program is not installed")

    def voices(self) -> set[str]:
        """The language codes espeak-ng has voices for (``de``, ``en-gb``, ``es``, ...), lower case."""
        if self._voices is None:
            out = subprocess.run([self.program, "--voices"], capture_output=True, text=True, timeout=10,
                                 check=False).stdout
            # Lines of "Pty Language Age/Gender VoiceName File Other": the second column is the language. MBROLA
            # voices (files mb/...) are listed even when their separate data is not installed: left out.
            rows = [line.split() for line in out.splitlines()[1:]]
            self._voices = {r[1].lower() for r in rows if len(r) > 4 and not r[4].startswith("mb/")}
        return self._voices

    def voice(self, language: str) -> str:
        """The espeak-ng voice for ``language``: the most specific one it has, English when it has none."""
        voices = self.voices()
        for code in language_candidates(language):
            if code in voices:
                return code
            # A language it has only with regions (fr: fr-fr, fr-be): the language's own country first.
            regional = sorted((v for v in voices if v.startswith(code + "-")), key=lambda v: v != f"{code}-{code}")
            if regional:
                return regional[0]
        return "en"

    def command(self, text: str, language: str) -> list[str]:
        """The command line that says ``text``: voice, amplitude (volume), words per minute (rate)."""
        amplitude = int(round(ESPEAK_MAX_AMPLITUDE * min(max(self.volume, 0.0), 1.0)))
        # A rate step of 1 (of 10) is a factor 2^(1/10): -1 is half the normal speed, +1 twice it.
        wpm = int(round(ESPEAK_NORMAL_WPM * 2.0 ** min(max(self.rate, -1.0), 1.0)))
        return [self.program, "-v", self.voice(language), "-a", str(amplitude), "-s", str(wpm), "--", text]

    def speak(self, text: str, language: str) -> None:
        self.stop()
        # The audio goes to the machine's own sound output; espeak's messages (no sound card) go nowhere.
        self._process = subprocess.Popen(self.command(text, language), stdin=subprocess.DEVNULL,
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def render(self, text: str, language: str, wav_path: str | os.PathLike) -> None:
        """Write what :meth:`speak` would say to a WAV file instead of the sound output (for checks)."""
        cmd = self.command(text, language)
        subprocess.run(cmd[:1] + ["-w", str(wav_path)] + cmd[1:], check=True, timeout=30,
                       stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    def stop(self) -> None:
        process, self._process = self._process, None
        if process is not None and process.poll() is None:
            process.terminate()
            try:
                process.wait(timeout=1.0)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait()

    def set_volume(self, volume: float) -> None:
        self.volume = float(volume)

    def set_rate(self, rate: float) -> None:
        self.rate = float(rate)


def qt_speech_engines() -> list[str]:
    """The QtTextToSpeech engines of this machine, best first, Qt's test engine left out; empty when the
    QtTextToSpeech module (PySide6-Addons) is not installed."""
    try:
        from PySide6.QtTextToSpeech import QTextToSpeech
    except ImportError:
        return []
    return [e for e in QTextToSpeech.availableEngines() if e != "mock"]


class QtSpeechBackend(SpeechBackend):
    """Qt's QtTextToSpeech with engine ``engine`` (None: the first of :func:`qt_speech_engines`).

    The QTextToSpeech object is made on first use, in the speaker's thread, which owns it from then on.
    """

    name = "QtTextToSpeech"

    def __init__(self, engine: str | None = None):
        engines = qt_speech_engines() if engine is None else [engine]
        self.engine = engines[0] if engines else None
        self.name = f"QtTextToSpeech ({self.engine})" if self.engine else "QtTextToSpeech"
        self._tts = None
        self._volume, self._rate = 1.0, 0.0

    def unavailable_reason(self) -> str:
        if self.engine is None:
            return QCoreApplication.translate("speech", "Qt's text-to-speech (PySide6-Addons) is not installed or "
                                                        "has no engine")
        return ""

    def _speech(self):
        if self._tts is None:
            from PySide6.QtTextToSpeech import QTextToSpeech

            self._tts = QTextToSpeech(self.engine)
            if self._tts.state() == QTextToSpeech.State.Error:
                log.warning("QtTextToSpeech %s: %s", self.engine, self._tts.errorString())
        return self._tts

    def locale(self, language: str) -> QLocale | None:
        """The engine's locale for ``language``: the same one, else one of the same language; None if none."""
        tts = self._speech()
        available = list(tts.availableLocales())
        wanted = QLocale(language.replace("-", "_"))
        for loc in available:
            if loc.name() == wanted.name():
                return loc
        same = [loc for loc in available if loc.language() == wanted.language()]
        return same[0] if same else None

    def speak(self, text: str, language: str) -> None:
        tts = self._speech()
        loc = self.locale(language)
        if loc is not None and tts.locale() != loc:
            tts.setLocale(loc)  # and a voice of it, the engine's default one
        tts.setVolume(self._volume)
        tts.setRate(self._rate)
        tts.say(text)  # stops what is being said

    def stop(self) -> None:
        if self._tts is not None:
            from PySide6.QtTextToSpeech import QTextToSpeech

            self._tts.stop(QTextToSpeech.BoundaryHint.Immediate)

    def set_volume(self, volume: float) -> None:
        self._volume = min(max(float(volume), 0.0), 1.0)

    def set_rate(self, rate: float) -> None:
        self._rate = min(max(float(rate), -1.0), 1.0)

    def close(self) -> None:
        self.stop()
        if self._tts is not None:
            self._tts.deleteLater()
            self._tts = None


def default_backend(choice: str | None = None, platform: str = sys.platform) -> SpeechBackend:
    """The backend ``choice`` names (``qt``, ``espeak``, ``none``; None: ``$GLOVE_REHAB_SPEECH`` or ``auto``).

    ``auto``: on Linux espeak-ng when installed, else QtTextToSpeech when it has an engine; elsewhere the other
    way round; else silence (with the reason)."""
    choice = (choice or os.environ.get(ENV_VAR) or "auto").lower()
    makers = {"qt": QtSpeechBackend, "espeak": EspeakBackend}
    if choice == "none":
        return SilentBackend()
    if choice in makers:
        return makers[choice]()
    if choice != "auto":
        raise ValueError(f"${ENV_VAR}: unknown speech backend {choice!r} (qt, espeak, none or auto)")
    for name in ("espeak", "qt") if platform.startswith("linux") else ("qt", "espeak"):
        backend = makers[name]()
        if not backend.unavailable_reason():
            return backend
    return SilentBackend(QT_TRANSLATE_NOOP("speech", "no speech on this machine: install espeak-ng, or Qt's "
                                                     "text-to-speech (pip install 'glove-rehab[speech]')"))


class _SpeechWorker(QObject):
    """Lives in the speaker's thread and drives the backend there."""

    def __init__(self, make_backend: Callable[[], SpeechBackend], current: Callable[[], int]):
        super().__init__()
        self._make_backend = make_backend
        self._current = current
        self.backend: SpeechBackend | None = None

    @Slot(int, str, str, float, float)
    def say(self, generation: int, text: str, language: str, volume: float, rate: float) -> None:
        if generation != self._current():
            return  # a newer cue came while this one waited: the patient hears the current step only
        if self.backend is None:
            self.backend = self._make_backend()
        try:
            self.backend.stop()
            if text:
                self.backend.set_volume(volume)
                self.backend.set_rate(rate)
                self.backend.speak(text, language)
        except Exception:  # speech is a help, never a reason for the session to fail
            log.exception("speaking %r failed", text)

    @Slot()
    def close(self) -> None:
        if self.backend is not None:
            self.backend.close()


class Speaker(QObject):
    """Says cues in its own thread with ``backend`` (an object, or a function that makes one there).

    Parameters
    ----------
    backend : the :class:`SpeechBackend`, or a function returning one (called once, in the speaker's
        thread, so a Qt backend belongs to that thread).
    enabled, volume_percent, rate : as ``SPEECH_ENABLED`` (bool), ``SPEECH_VOLUME`` (0-100) and
        ``SPEECH_RATE`` (-10..10).
    """

    _request = Signal(int, str, str, float, float)
    _close = Signal()

    def __init__(self, backend: SpeechBackend | Callable[[], SpeechBackend] | None = None, enabled: bool = True,
                 volume_percent: int = 80, rate: int = 0, parent: QObject | None = None):
        super().__init__(parent)
        if backend is None:
            backend = default_backend()
        self._backend = backend if isinstance(backend, SpeechBackend) else None
        make = (lambda: backend) if isinstance(backend, SpeechBackend) else backend
        self.enabled = bool(enabled)
        self.volume_percent = int(volume_percent)
        self.rate = int(rate)
        self.last_text = ""
        self.last_language = ""
        self._generation = 0
        self._thread = QThread()
        self._thread.setObjectName("speech")
        self._worker = _SpeechWorker(make, lambda: self._generation)
        self._worker.moveToThread(self._thread)
        self._request.connect(self._worker.say)
        self._close.connect(self._worker.close)
        self._thread.start()

    @classmethod
    def from_settings(cls, settings, backend=None, parent: QObject | None = None) -> "Speaker":
        """A speaker with the patient's choices in ``settings``."""
        speaker = cls(backend, parent=parent)
        speaker.apply_settings(settings)
        return speaker

    def apply_settings(self, settings) -> None:
        """Take ``SPEECH_ENABLED``, ``SPEECH_VOLUME`` and ``SPEECH_RATE`` from ``settings`` (at once)."""
        self.set_enabled(bool(keys.read(settings, keys.SPEECH_ENABLED)))
        self.volume_percent = int(keys.read(settings, keys.SPEECH_VOLUME))
        self.rate = int(keys.read(settings, keys.SPEECH_RATE))

    @property
    def backend_name(self) -> str:
        return self._backend.name if self._backend is not None else "speech"

    def unavailable_reason(self) -> str:
        """Why nothing can be heard (no backend); empty when the backend can speak."""
        return self._backend.unavailable_reason() if self._backend is not None else ""

    def set_enabled(self, enabled: bool) -> None:
        self.enabled = bool(enabled)
        if not self.enabled:
            self.stop()

    def say(self, text: str, language: str) -> None:
        """Say ``text`` in ``language`` now, instead of anything still being said or waiting; returns at once.
        Nothing is said when the speaker is off (the text is kept for :meth:`repeat`)."""
        self.last_text, self.last_language = text, language
        if not self.enabled or not text:
            return
        self._post(text, language)

    def repeat(self) -> None:
        """Say the last cue again (the patient asked: R)."""
        if self.last_text:
            self.say(self.last_text, self.last_language)

    def stop(self) -> None:
        """Stop what is being said; what waits is dropped."""
        self._post("", "")

    def _post(self, text: str, language: str) -> None:
        self._generation += 1
        self._request.emit(self._generation, text, language, volume_fraction(self.volume_percent),
                           rate_fraction(self.rate))

    def close(self, timeout_s: float = STOP_TIMEOUT_S) -> bool:
        """Stop speaking and end the speaker's thread within ``timeout_s``; True when it has ended."""
        if not self._thread.isRunning():
            return True
        self._generation += 1  # whatever still waits is stale
        self._close.emit()
        self._thread.quit()
        return bool(self._thread.wait(int(timeout_s * 1000)))
