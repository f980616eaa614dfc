"""The hand model of a session: the patient's measured hand length, else (a simulated patient) the
simulated hand's, else the default hand.

A length given for a session is stored on a patient who has none (a new one, or one never measured),
never over one already stored.
"""

from __future__ import annotations

from assessment.storage import Database, check_hand_length_mm
from glove.hand_model.hand import Hand, default_hand, hand_from_size


def patient_hand_length(db: Database, patient: str, hand_length_mm: float | None = None
                        ) -> tuple[int, float | None, str]:
    """(patient id, hand length to use or None, where it came from) for patient ``patient`` (by name,
    added if new). Raises ``ValueError`` for a length outside the hand model's range."""
    hand_length_mm = check_hand_length_mm(hand_length_mm)
    pid = db.patient_id(patient)
    if pid is None:
        return db.add_patient(patient, hand_length_mm=hand_length_mm), hand_length_mm, "--hand-length-mm, stored"
    stored = db.hand_length_mm(pid)
    if hand_length_mm is None:
        return pid, stored, "the patient's stored length"
    if stored is None:
        db.set_hand_length_mm(pid, hand_length_mm)
        return pid, hand_length_mm, "--hand-length-mm, stored"
    return pid, hand_length_mm, f"--hand-length-mm; the patient's stored {stored:g} mm is kept"


def session_hand(hand_length_mm: float | None, source_url: str, hand_from: str = "the patient's stored length",
                 side: str | None = "right") -> tuple[Hand, str]:
    """(hand model, where its size came from) for a session on ``source_url`` measuring hand ``side``
    (``left`` or ``right``; None: right, the model's default).

    With no length known, a simulated patient (``sim://``) is measured with its own hand (length and
    breadth from the URL), any other glove with the default hand. The simulated patient's breadth is used
    only when its own length is.
    """
    from assessment.simulated_patient_source import PatientSettings
    from glove.sources.url import split_url

    side = side or "right"
    settings = PatientSettings.from_url(source_url) if split_url(source_url)[0] == "sim" else None
    if hand_length_mm is None and settings is not None:
        hand_length_mm, hand_from = settings.hand_length_mm, "the simulated patient's"
    if hand_length_mm is None:
        return default_hand(side=side), "the default hand's"
    breadth = settings.hand_breadth_mm if settings is not None and hand_length_mm == settings.hand_length_mm else None
    return hand_from_size(hand_length_mm, breadth, side=side), hand_from
