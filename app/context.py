"""What the views share: the engine, the settings, the database location, the patient and the glove chosen."""

from __future__ import annotations

from pathlib import Path
from urllib.parse import urlencode

from PySide6.QtCore import QObject, QSettings, Signal

from app import settings as keys
from app.engine import Engine
from assessment.storage import resolve_db_path
from glove.hand_model.hand import Hand, default_hand, hand_from_size

SOURCE_KINDS = ("auto", "port", "sim")
LEFT_GLOVE_SEED_OFFSET = 1_000_000  # the simulated left glove's seed beside the right one's


class AppContext(QObject):
    """Shared state of one window.

    Parameters
    ----------
    settings : where choices are remembered.
    db_path : the session database (None: ``$GLOVE_REHAB_DB`` or the user's default).
    sim_speed : playback speed of the simulated glove (``'1'`` real time; tests go faster).
    """

    patient_changed = Signal(object, str)  # id (or None), name
    hand_changed = Signal(str)  # the hand the exercise is for, 'left' or 'right': the 3D hand redraws
    source_changed = Signal()
    data_changed = Signal()  # sessions or calibrations were written: views reload
    # Today's plan asks for an exercise (protocol, repetitions of a set, sets): the exercise page is set to it.
    exercise_requested = Signal(str, int, int)

    def __init__(self, settings: QSettings, db_path: str | Path | None = None, sim_speed: str = "1",
                 parent: QObject | None = None):
        super().__init__(parent)
        self.settings = settings
        self.db_path, _ = resolve_db_path(db_path)
        self.sim_speed = sim_speed
        self.engine = Engine(self)
        self.patient_id: int | None = None
        self.patient_name = ""
        self.hand_length_mm: float | None = None
        self._hand: Hand | None = None
        # The hand of today's exercise (the start view's hand choice) and the patient's affected side.
        self.exercise_hand = "right"
        self.affected_hand: str | None = None  # None: as recorded on the patient
        # A simulated glove is made for the exercise's hand; tests set 'unknown' (a glove that cannot say)
        # or the other hand (a wrong glove).
        self.sim_hand: str | None = None
        self.source_kind = keys.read(settings, keys.GLOVE_KIND)
        if self.source_kind not in SOURCE_KINDS:
            self.source_kind = keys.GLOVE_KIND.default
        self.port = keys.read(settings, keys.GLOVE_PORT)
        self.sim_layout = keys.read(settings, keys.GLOVE_SIM_LAYOUT)
        self._speaker = None

    # --- spoken cues -----------------------------------------------------------------------------------

    @property
    def speaker(self):
        """The window's :class:`app.speech.Speaker` (made on first use, with the patient's choices)."""
        if self._speaker is None:
            from app.speech import Speaker

            self._speaker = Speaker.from_settings(self.settings, parent=self)
        return self._speaker

    def use_speaker(self, speaker) -> None:
        """Speak with ``speaker`` from now on (a test's own backend); the previous one is closed."""
        self.close_speaker()
        self._speaker = speaker

    def close_speaker(self) -> None:
        """Stop speaking and end the speaker's thread (the window closes)."""
        if self._speaker is not None:
            self._speaker.close()

    # --- patient ---------------------------------------------------------------------------------------

    def set_patient(self, patient_id: int | None, name: str, hand_length_mm: float | None = None) -> None:
        """Choose the patient; ``hand_length_mm`` is theirs (None: not measured, the default hand)."""
        self.patient_id, self.patient_name = patient_id, name
        self.hand_length_mm = hand_length_mm
        self._hand = None
        self.affected_hand = None  # as recorded, until the start view has read it or the user has chosen
        keys.write(self.settings, keys.PATIENT_LAST, name)
        self.patient_changed.emit(patient_id, name)

    def hand(self) -> Hand:
        """The patient's hand model, for the pipeline and the 3D hand: scaled from their hand length, or
        the default hand when it is not known, on the side of today's exercise (:attr:`exercise_hand`)."""
        if self._hand is None:
            side = self.exercise_hand
            self._hand = default_hand(side=side) if self.hand_length_mm is None else hand_from_size(
                self.hand_length_mm, side=side)
        return self._hand

    def set_hands(self, affected: str, exercise: str) -> None:
        """The patient's affected side (``left``, ``right``, ``unknown``) and the hand today's exercise is for
        (``left`` or ``right``)."""
        if exercise not in ("left", "right"):
            raise ValueError(f"the exercise is for the left or the right hand, not {exercise!r}")
        changed = exercise != self.exercise_hand
        self.affected_hand, self.exercise_hand = affected, exercise
        if changed:
            self._hand = None
            self.hand_changed.emit(exercise)

    # --- glove -----------------------------------------------------------------------------------------

    def set_source(self, kind: str, port: str = "", sim_layout: str | None = None) -> None:
        if kind not in SOURCE_KINDS:
            raise ValueError(f"unknown glove choice {kind!r}")
        self.source_kind, self.port = kind, port
        if sim_layout:
            self.sim_layout = sim_layout
        keys.write(self.settings, keys.GLOVE_KIND, kind)
        keys.write(self.settings, keys.GLOVE_PORT, port)
        keys.write(self.settings, keys.GLOVE_SIM_LAYOUT, self.sim_layout)
        self.source_changed.emit()

    def source_description(self) -> str:
        if self.source_kind == "sim":
            return f"simulated glove ({self.sim_layout} layout)"
        if self.source_kind == "port":
            return f"glove on {self.port}"
        return "glove found automatically"

    def source_url(self, motion: str = "fist_clench", reps: int = 8) -> str:
        """The URL of the chosen glove; a simulated one performs ``motion`` ``reps`` times."""
        if self.source_kind == "sim":
            return self._sim_url(motion=motion, reps=reps)
        return self._glove_url()

    def session_url(self) -> str:
        """The URL of the chosen glove for a guided session: a simulated one is a patient who follows the
        session's cues (:mod:`assessment.simulated_patient_source`), so it takes no motion."""
        return self._sim_url() if self.source_kind == "sim" else self._glove_url()

    def _glove_url(self) -> str:
        if self.source_kind == "port" and self.port:
            return f"serial://{self.port}"
        return "serial://auto"

    def _sim_url(self, **motion) -> str:
        # One simulated glove (its IMU errors and serial number SIM-<glove seed>) for the calibration wizard
        # and the sessions, so a calibration the wizard stores is found again by the sessions. The wizard's
        # scripted calibration motion runs with the glove's seed as its own seed (a scenario's glove_seed
        # defaults to its seed, so the URL stays what it was when scripted streams had no glove_seed); a
        # session's patient gets a new seed and names the glove by glove_seed. Any other scripted motion (the
        # live view's) gets a new seed and no glove_seed: another simulated glove each time.
        glove_seed = keys.read(self.settings, keys.GLOVE_SIM_GLOVE_SEED)
        hand = self.sim_hand or self.exercise_hand
        if hand == "left":
            # A left glove is another glove, as a real one is another device: its own serial number, so that
            # neither hand's glove runs on the other's stored calibration.
            glove_seed += LEFT_GLOVE_SEED_OFFSET
        if not motion:
            seeds = {"seed": self.next_sim_seed(), "glove_seed": glove_seed}
        elif motion.get("motion") == "calibration":
            seeds = {"seed": glove_seed}
        else:
            seeds = {"seed": self.next_sim_seed()}
        return "sim://?" + urlencode({"layout": self.sim_layout, **motion, **seeds, "speed": self.sim_speed,
                                      **({"hand": hand} if hand != "right" else {})})

    def next_sim_seed(self) -> int:
        seed = keys.read(self.settings, keys.GLOVE_SIM_SEED)
        keys.write(self.settings, keys.GLOVE_SIM_SEED, seed + 1)
        return seed
