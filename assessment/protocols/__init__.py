"""Guided protocols: definitions (``resources/protocols.json``), the runner, and its cues and events.

Modules: :mod:`.definitions` (:class:`Protocol`, :func:`load_protocol`), :mod:`.events` (cues and events as
plain data), :mod:`.runner` (:class:`ProtocolRunner`, the state machine on the stream's own clock).
"""

from assessment.protocols.definitions import Calibration, Protocol, Timing, load_protocol, protocol_names
from assessment.protocols.events import (
    Calibrated,
    CalibrationFailed,
    CalibrationRestarted,
    Cue,
    Event,
    Paused,
    ProtocolFinished,
    RepetitionSegmented,
    Resumed,
)
from assessment.protocols.runner import PRE_CUE_S, ProtocolRunner

__all__ = [
    "PRE_CUE_S", "Calibrated", "Calibration", "CalibrationFailed", "CalibrationRestarted", "Cue", "Event",
    "Paused", "Protocol", "ProtocolFinished", "ProtocolRunner", "RepetitionSegmented", "Resumed", "Timing",
    "load_protocol", "protocol_names",
]
