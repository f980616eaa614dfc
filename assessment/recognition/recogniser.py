"""Recognition during a session: beside the protocol runner, one answer per segmented repetition.

Feed it the same joint angles as the runner (:meth:`SessionRecogniser.feed`, before the runner's events
of that chunk), then the runner's events (:meth:`SessionRecogniser.events`): the calibration's reference
pose is kept, and every :class:`~assessment.protocols.RepetitionSegmented` is answered with a
:class:`RecognisedRepetition` (the runner's result, the postures read, the recognition). It keeps only the
samples the next repetition can still need, so a session's memory stays bounded.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assessment.metrics import RepetitionResult
from assessment.protocols import Calibrated, Event, RepetitionSegmented
from assessment.protocols.definitions import Protocol
from assessment.protocols.runner import PRE_CUE_S
from assessment.recognition.features import RepetitionPostures, gesture_features, repetition_postures
from assessment.recognition.model import GestureModel, Recognition, load_gesture_model
from glove.hand_model.joints import JOINT_NAMES


@dataclass(frozen=True)
class RecognisedRepetition:
    """A segmented repetition and what the recogniser made of it."""

    result: RepetitionResult
    postures: RepetitionPostures
    recognition: Recognition

    @property
    def cued(self) -> str:
        return self.result.gesture


def recognise_postures(postures: RepetitionPostures, reference_rad, layout: str,
                       model: GestureModel | None = None) -> Recognition:
    """The gesture of one repetition from its postures (and the calibration reference pose, or None)."""
    model = model or load_gesture_model()
    return model.recognise(gesture_features(postures, reference_rad), layout)


class SessionRecogniser:
    """Recognises every repetition of a running protocol.

    Parameters
    ----------
    protocol : the protocol the runner runs.
    layout : the glove's layout (``full``, ``reduced``; another one uses the pooled classifier).
    model : the gesture model (the shipped one by default).
    joint_names : the columns of the angles fed (the 20 model joints).
    """

    def __init__(self, protocol: Protocol, layout: str, model: GestureModel | None = None, joint_names=JOINT_NAMES):
        if tuple(joint_names) != JOINT_NAMES:
            raise ValueError("the recogniser needs the 20 model joints in JOINT_NAMES order")
        self.protocol = protocol
        self.layout = layout
        self.model = model or load_gesture_model()
        self.reference_rad: np.ndarray | None = None
        self.recognised: list[RecognisedRepetition] = []
        self._t = np.zeros(0)
        self._a = np.zeros((0, len(JOINT_NAMES)))
        self._keep_s = protocol.timing.repetition_s + 2.0 * PRE_CUE_S + 1.0

    def feed(self, t_s, angles_rad) -> None:
        """Samples ``t_s`` (N,) s, ``angles_rad`` (N, 20) rad: the same chunk the runner gets."""
        t = np.asarray(t_s, dtype=float).reshape(-1)
        if t.size == 0:
            return
        self._t = np.concatenate((self._t, t))
        self._a = np.concatenate((self._a, np.asarray(angles_rad, dtype=float).reshape(t.size, -1)))
        cut = int(np.searchsorted(self._t, self._t[-1] - self._keep_s))
        if cut > 0:
            self._t, self._a = self._t[cut:], self._a[cut:]

    def events(self, events: list[Event]) -> list[RecognisedRepetition]:
        """The runner's events of the chunk just fed; returns a recognition per repetition segmented."""
        out = []
        for e in events:
            if isinstance(e, Calibrated):
                self.reference_rad = np.asarray(e.reference_rad, dtype=float)
            elif isinstance(e, RepetitionSegmented):
                postures = repetition_postures(self._t, self._a, e.result, self.protocol)
                rec = recognise_postures(postures, self.reference_rad, self.layout, self.model)
                done = RecognisedRepetition(e.result, postures, rec)
                self.recognised.append(done)
                out.append(done)
        return out
