"""What a protocol runner tells the world: cues and events as plain, frozen data.

The GUI shows them, the terminal prints them, the recorder stores them (``session_events``, through
:meth:`Event.to_dict`), and a simulated patient can follow the cues. Every event carries ``t_s``, the time on
the sample stream's own clock (s) at which it happened, so a replay produces the same events at the same
times.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import ClassVar

import numpy as np

from assessment.metrics import FingerTAM, RepetitionResult, SuccessRate


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    if isinstance(x, (float, np.floating)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    return x


@dataclass(frozen=True)
class Event:
    """Base of every event: its time on the stream's clock, s."""

    t_s: float
    kind: ClassVar[str] = "event"

    def to_dict(self) -> dict:
        """JSON-able payload (without ``t_s`` and ``kind``, which are stored beside it); ``nan`` -> ``None``."""
        d = asdict(self)
        d.pop("t_s")
        return _jsonable(d)


@dataclass(frozen=True)
class Cue(Event):
    """An instruction to the patient, from ``t_s`` until ``until_s``.

    ``step`` is one of ``calibrate``, ``settle``, ``go``, ``hold``, ``release``, ``rest``; ``gesture`` and
    ``repetition`` are set for the steps of a repetition (``repetition`` -1 otherwise). A "go" cue also says
    when the runner will cue the release (``release_due_s``), which is what a simulated patient needs to
    plan how long it holds.
    """

    step: str = ""
    text: str = ""
    until_s: float = float("nan")
    gesture: str = ""
    repetition: int = -1
    release_due_s: float = float("nan")
    kind: ClassVar[str] = "cue"


@dataclass(frozen=True)
class CalibrationRestarted(Event):
    """The hand moved during calibration (peak speed ``max_speed_rad_s``); attempt ``attempt`` begins."""

    attempt: int = 0
    max_speed_rad_s: float = float("nan")
    kind: ClassVar[str] = "calibration_restarted"


@dataclass(frozen=True)
class Calibrated(Event):
    """The hand held still in the reference pose; ``reference_rad`` its mean posture (J,), rad."""

    reference_rad: tuple[float, ...] = ()
    attempts: int = 1
    kind: ClassVar[str] = "calibrated"


@dataclass(frozen=True)
class CalibrationFailed(Event):
    """The hand never held still for the calibration; the protocol stops."""

    attempts: int = 0
    kind: ClassVar[str] = "calibration_failed"


@dataclass(frozen=True)
class Paused(Event):
    """The patient paused the protocol at ``t_s`` during step ``step``: its clock stands still until
    :class:`Resumed`. A repetition cut short by the pause (``abandoned_repetition``, -1 when none) is given
    again after it; its samples up to the pause stay in the recording, marked by this event."""

    step: str = ""
    repetition: int = -1
    abandoned_repetition: int = -1
    kind: ClassVar[str] = "paused"


@dataclass(frozen=True)
class Resumed(Event):
    """The protocol goes on at ``t_s`` after a pause of ``paused_s`` seconds (stream time), with the settle
    step (or the calibration again, if it was paused) before the next "go"."""

    paused_s: float = float("nan")
    kind: ClassVar[str] = "resumed"


@dataclass(frozen=True)
class RepetitionSegmented(Event):
    """A repetition was segmented and measured (at ``t_s``, once its window closed)."""

    result: RepetitionResult = field(default=None)  # type: ignore[assignment]
    kind: ClassVar[str] = "repetition"


@dataclass(frozen=True)
class ProtocolFinished(Event):
    """The protocol ended: ``complete`` when every repetition was given, else stopped early.

    ``success`` is the success rate over the repetitions in which a movement was made (``no_movement``
    of them had none and enter no average); ``tam`` each finger's Total Active Motion (with its SD, whether
    it is estimated, graded, and against which normal) and ``arom_rad`` each joint's active range, both
    read from the held postures of those repetitions (:mod:`assessment.metrics.plateau`), with
    ``arom_sd_rad`` the SD of each range and ``arom_estimated`` whether it is an estimate.
    """

    complete: bool = True
    success: SuccessRate | None = None
    tam: dict[str, FingerTAM] = field(default_factory=dict)
    arom_rad: dict[str, float] = field(default_factory=dict)
    arom_sd_rad: dict[str, float] = field(default_factory=dict)
    arom_estimated: dict[str, bool] = field(default_factory=dict)
    no_movement: int = 0
    kind: ClassVar[str] = "finished"
