"""Spoken cues (app.speech): what is said for each cue, in which language, that a new cue drops a stale one, that
off is silent, that volume and rate reach the backend; and the machine's real backend where it has one."""

from __future__ import annotations

import threading
import time
import wave

import numpy as np
import pytest
from PySide6.QtCore import QLocale

from app import settings as keys
from app.speech import (
    EspeakBackend,
    QtSpeechBackend,
    SilentBackend,
    Speaker,
    SpeechBackend,
    default_backend,
    language_candidates,
    qt_speech_engines,
)
from app.views.cues import headline
from assessment.protocols import Cue
from tests.app.conftest import add_patient


class RecordingBackend(SpeechBackend):
    """A test double: records what it is asked to say, with the volume and rate then set, and in which thread;
    ``speak_s`` makes each utterance take that long (a slow platform)."""

    name = "test double"

    def __init__(self, speak_s: float = 0.0):
        self.speak_s = speak_s
        self.spoken: list[tuple[str, str, float, float]] = []
        self.stops = 0
        self.threads: set[str] = set()
        self.volume, self.rate = 1.0, 0.0
        self.started = threading.Event()

    def speak(self, text: str, language: str) -> None:
        self.threads.add(threading.current_thread().name)
        self.spoken.append((text, language, self.volume, self.rate))
        self.started.set()
        time.sleep(self.speak_s)

    def stop(self) -> None:
        self.stops += 1

    def set_volume(self, volume: float) -> None:
        self.volume = volume

    def set_rate(self, rate: float) -> None:
        self.rate = rate

    def texts(self) -> list[str]:
        return [s[0] for s in self.spoken]


@pytest.fixture
def speaker(qapp):
    made = []

    def make(backend, **kwargs):
        s = Speaker(backend, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        assert s.close(), "the speaker's thread did not end"


def test_a_new_cue_stops_the_one_being_said_and_the_waiting_ones_are_dropped(speaker, qtbot):
    backend = RecordingBackend(speak_s=0.4)
    s = speaker(backend)
    s.say("Go: make a fist", "en")
    assert backend.started.wait(2.0)
    t0 = time.perf_counter()
    s.say("Hold", "en")
    s.say("Relax", "en")
    took_s = time.perf_counter() - t0
    assert took_s < 0.05, "say() waited for the backend"  # the GUI thread never waits for speech
    qtbot.waitUntil(lambda: backend.texts()[-1:] == ["Relax"], timeout=3000)
    qtbot.wait(100)
    assert backend.texts() == ["Go: make a fist", "Relax"]  # "Hold" came while busy and was stale by then
    assert backend.stops >= 2  # each cue stops the one before it
    assert threading.main_thread().name not in backend.threads


def test_off_is_silent_and_switching_off_stops_the_voice(speaker, qtbot):
    backend = RecordingBackend()
    s = speaker(backend, enabled=False)
    s.say("Hold", "en")
    qtbot.wait(200)
    assert backend.spoken == []
    assert s.last_text == "Hold"  # kept, so R can say it once speech is on
    s.set_enabled(True)
    s.repeat()
    qtbot.waitUntil(lambda: backend.texts() == ["Hold"], timeout=2000)
    stops = backend.stops
    s.set_enabled(False)
    qtbot.waitUntil(lambda: backend.stops > stops, timeout=2000)
    s.say("Relax", "en")
    qtbot.wait(200)
    assert backend.texts() == ["Hold"]


def test_volume_and_rate_from_the_settings_reach_the_backend(speaker, qtbot, settings_path):
    settings = keys.open_settings(settings_path)
    keys.write(settings, keys.SPEECH_VOLUME, 30)
    keys.write(settings, keys.SPEECH_RATE, -5)
    backend = RecordingBackend()
    s = speaker(backend)
    s.apply_settings(settings)
    s.say("Hold", "de")
    qtbot.waitUntil(lambda: len(backend.spoken) == 1, timeout=2000)
    assert backend.spoken[0] == ("Hold", "de", pytest.approx(0.30), pytest.approx(-0.5))
    keys.write(settings, keys.SPEECH_VOLUME, 100)
    keys.write(settings, keys.SPEECH_RATE, 10)
    s.apply_settings(settings)
    s.say("Relax", "de")
    qtbot.waitUntil(lambda: len(backend.spoken) == 2, timeout=2000)
    assert backend.spoken[1][2:] == (pytest.approx(1.0), pytest.approx(1.0))


def test_espeak_is_asked_for_a_voice_of_the_language_with_the_chosen_volume_and_rate():
    b = EspeakBackend(program="espeak-ng")
    b._voices = {"de", "en-gb", "en-us", "es", "es-419", "fr-fr", "fr-be", "pt", "pt-br"}
    assert [b.voice(x) for x in ("de_DE", "de", "es_MX", "es-419", "fr", "pt_BR", "en_US", "xx", "", "C")] == \
        ["de", "de", "es", "es-419", "fr-fr", "pt-br", "en-us", "en", "en", "en"]
    b.set_volume(0.5)
    b.set_rate(-1.0)
    assert b.command("Hold", "de_DE") == ["espeak-ng", "-v", "de", "-a", "50", "-s", "88", "--", "Hold"]
    b.set_volume(1.0)
    b.set_rate(0.0)
    assert b.command("-x", "es")[-6:] == ["-a", "100", "-s", "175", "--", "-x"]  # a text is never an option
    assert language_candidates("de_AT") == ["de-at", "de"]


def test_the_backend_is_chosen_by_the_environment(monkeypatch):
    monkeypatch.setenv("GLOVE_REHAB_SPEECH", "none")
    assert isinstance(default_backend(), SilentBackend) and default_backend().unavailable_reason()
    with pytest.raises(ValueError, match="unknown speech backend"):
        default_backend("loud")
    # auto: espeak-ng first on Linux (Qt's engine there needs a speech-dispatcher), Qt's first elsewhere.
    monkeypatch.setattr("app.speech.qt_speech_engines", lambda: ["sapi"])
    monkeypatch.setattr("shutil.which", lambda name: f"/usr/bin/{name}")
    assert isinstance(default_backend("auto", platform="linux"), EspeakBackend)
    assert isinstance(default_backend("auto", platform="win32"), QtSpeechBackend)
    assert default_backend("auto", platform="win32").engine == "sapi"
    monkeypatch.setattr("shutil.which", lambda _name: None)
    assert isinstance(default_backend("auto", platform="linux"), QtSpeechBackend)
    assert "espeak-ng" in default_backend("espeak").unavailable_reason()
    monkeypatch.setattr("app.speech.qt_speech_engines", lambda: [])
    silent = default_backend("auto", platform="darwin")
    assert isinstance(silent, SilentBackend) and "espeak-ng" in silent.unavailable_reason()


@pytest.mark.slow  # about 11 s under xvfb (a whole one-repetition session)
def test_each_cue_of_a_session_is_said_in_the_windows_language(make_window, qtbot):
    window = make_window(sim_speed="8")
    keys.write(window.ctx.settings, keys.UI_LANGUAGE, "de")
    backend = RecordingBackend()
    window.ctx.use_speaker(Speaker(backend))
    add_patient(window, qtbot)
    view = window.session_view
    window.show_view(2)
    view.reps_spin.setValue(1)
    shown = []
    window.ctx.engine.task_event.connect(lambda e: shown.append(headline(e.step, e.gesture)[1])
                                         if isinstance(e, Cue) else None)
    with qtbot.waitSignal(view.session_finished, timeout=60000):
        view.start_session()
    qtbot.waitUntil(lambda: backend.texts()[-1:] == ["Finished"], timeout=3000)
    said = backend.texts()
    assert shown[:2] == ["Hand flat and still", "Relax"] and "Go: make a fist" in shown and "Hold" in shown
    # What is said is what was shown, in order (a cue may be dropped only when a newer one came at once).
    it = iter(shown + ["Finished"])
    assert all(text in it for text in said), (said, shown)
    assert {"Go: make a fist", "Hold", "Finished"} <= set(said)
    assert {s[1] for s in backend.spoken} == {"de"}


# --- the machine's own speech ------------------------------------------------------------------------------

def _wav(path) -> tuple[float, float]:
    """(duration s, RMS amplitude of 16-bit samples) of a WAV file."""
    with wave.open(str(path)) as w:
        frames = np.frombuffer(w.readframes(w.getnframes()), dtype=np.int16).astype(float)
        return w.getnframes() / w.getframerate(), float(np.sqrt(np.mean(frames ** 2)))


# Qt Multimedia (under QtTextToSpeech) says so when the machine has no PipeWire; speech goes on without it.
QT_AUDIO_NOTES = pytest.mark.qt_log_ignore(r"pipewire")


@QT_AUDIO_NOTES
def test_the_real_backend_speaks_with_the_chosen_voice_volume_and_rate(tmp_path, qtbot):
    backend = default_backend("auto")
    if isinstance(backend, SilentBackend):
        pytest.skip(f"no speech on this machine: {backend.unavailable_reason()}")
    if isinstance(backend, QtSpeechBackend):
        _qt_speaks(backend, qtbot)
        return
    # What speak() would play, written to files: a faster rate is shorter, a lower volume quieter.
    runs = {}
    for name, volume, rate in (("normal", 1.0, 0.0), ("fast", 1.0, 1.0), ("quiet", 0.3, 0.0)):
        backend.set_volume(volume)
        backend.set_rate(rate)
        backend.render("Make a fist. Hold. Open your hand.", "en", tmp_path / f"{name}.wav")
        runs[name] = _wav(tmp_path / f"{name}.wav")
    normal_s, normal_rms = runs["normal"]
    assert 1.0 < normal_s < 6.0 and normal_rms > 300.0
    assert runs["fast"][0] < 0.7 * normal_s
    assert runs["quiet"][1] < 0.5 * normal_rms
    assert backend.voice("de_DE") == "de" and backend.voice("es_ES") in ("es", "es-es")
    backend.set_rate(0.0)
    backend.render("Mach eine Faust", "de", tmp_path / "de.wav")
    assert _wav(tmp_path / "de.wav")[0] > 0.5
    # And played: the process starts at once and a new cue ends it.
    backend.speak("Make a fist. Hold. Open your hand. Relax.", "en")
    first = backend._process
    backend.speak("Relax", "en")
    assert first.poll() is not None
    backend.stop()


def _qt_speaks(backend: QtSpeechBackend, qtbot) -> None:
    """``backend`` says a cue in German with the volume and rate set, and stops when asked."""
    from PySide6.QtTextToSpeech import QTextToSpeech

    assert backend.unavailable_reason() == ""
    backend.set_volume(0.4)
    backend.set_rate(-0.5)
    backend.speak("Mach eine Faust", "de_DE")
    tts = backend._tts
    assert tts.state() != QTextToSpeech.State.Error, tts.errorString()
    assert tts.volume() == pytest.approx(0.4, abs=0.01) and tts.rate() == pytest.approx(-0.5, abs=0.01)
    if any(loc.language() == QLocale.Language.German for loc in tts.availableLocales()):
        assert tts.locale().language() == QLocale.Language.German
    qtbot.waitUntil(lambda: tts.state() == QTextToSpeech.State.Speaking, timeout=5000)
    backend.stop()
    qtbot.waitUntil(lambda: tts.state() == QTextToSpeech.State.Ready, timeout=5000)
    backend.close()


@QT_AUDIO_NOTES
def test_qt_speech_says_a_cue(qapp, qtbot):
    """Qt's text-to-speech (PySide6-Addons) with its own test engine, where the module is installed."""
    pytest.importorskip("PySide6.QtTextToSpeech", reason="PySide6-Addons (QtTextToSpeech) is not installed")
    from PySide6.QtTextToSpeech import QTextToSpeech

    if "mock" not in QTextToSpeech.availableEngines():
        pytest.skip("Qt's test engine for text-to-speech is not there")
    backend = QtSpeechBackend("mock")
    assert backend.unavailable_reason() == ""
    backend.set_volume(0.4)
    backend.set_rate(-0.5)
    backend.speak("Make a fist", "en_GB")
    tts = backend._tts
    assert tts.volume() == pytest.approx(0.4) and tts.rate() == pytest.approx(-0.5)
    qtbot.waitUntil(lambda: tts.state() == QTextToSpeech.State.Speaking, timeout=3000)
    backend.stop()
    qtbot.waitUntil(lambda: tts.state() == QTextToSpeech.State.Ready, timeout=3000)
    backend.close()
    assert qt_speech_engines() == [e for e in QTextToSpeech.availableEngines() if e != "mock"]
