"""Protocol definitions: the data of ``resources/protocols.json`` as checked, frozen objects.

A protocol is a calibration step (the hand still in the reference pose), a settle step (into the rest
posture), then blocks of repetitions. A block ``{"gestures": [a, b], "reps": n}`` asks for a, b, a, b, ...
n times each (the range-of-motion test alternates opening and closing). Every repetition follows the same
timing: "go" cue, ``move_s`` to get there, "hold" for ``hold_s``, "release" and ``release_s`` to relax,
then ``rest_s`` of rest before the next "go".

A home program asks for sets (``2 x 10``: two sets of ten repetitions, :mod:`assessment.programs`):
:meth:`Protocol.with_sets` splits the repetitions into sets with :data:`SET_REST_S` of rest between them
(the last rest of each set but the last lasts that long instead of ``rest_s``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from functools import lru_cache

import numpy as np

import resources
from assessment.metrics import OnsetSettings, RepetitionTask, SuccessCriteria
from assessment.protocols.texts import SET_REST_TEXT  # noqa: F401 - the runner's and the window's cue
from glove.hand_model.joints import FINGERS, JOINT_NAMES, indices
from glove.motion import GESTURES, target_posture_rad

SET_REST_S = 30.0
"""Rest between two sets, s: a modelling choice, three ordinary rests and more, for a tired hand to recover
before the next set, short enough for a home session; the window counts it down like every step."""
# The cue of a rest between sets (``next``: the set to come, ``sets``: their number), marked for translation in
# assessment.protocols.texts with the protocols' other words.


@dataclass(frozen=True)
class Calibration:
    """Still in the reference pose for ``duration_s``; restarted when faster than ``max_speed_rad_s``."""

    duration_s: float
    max_speed_rad_s: float
    max_attempts: int
    instruction: str


@dataclass(frozen=True)
class Timing:
    """Seconds of each phase of a repetition, and of the rest after it."""

    rest_s: float
    move_s: float
    hold_s: float
    release_s: float

    @property
    def repetition_s(self) -> float:
        """From one "go" to the next."""
        return self.move_s + self.hold_s + self.release_s + self.rest_s


@dataclass(frozen=True)
class Protocol:
    """A guided protocol.

    Attributes
    ----------
    name, title : identifier and human title.
    calibration : the still reference-pose step.
    settle_s, settle_instruction : the step into the rest posture.
    gestures : the gesture of each repetition, in order.
    timing : phases of every repetition.
    instructions : text of each cue: one per gesture ("go"), and ``hold``, ``release``, ``rest``.
    joints : the joints timed and measured.
    individuation : ``{gesture: (moving fingers, still fingers)}``.
    success : criteria of a successful repetition.
    tam_flexion, tam_extension : the gestures that ask for full active flexion, and full active extension;
        TAM is read from the holds of the first (its extension end from the holds of the second, or from
        the rest before each cue when there is none) and graded only when both are asked for. No TAM when
        ``tam_flexion`` is empty.
    sets, set_rest_s : the repetitions in ``sets`` equal sets, with ``set_rest_s`` seconds of rest between
        two sets (:meth:`with_sets`; one set by default).
    """

    name: str
    title: str
    calibration: Calibration
    settle_s: float
    settle_instruction: str
    gestures: tuple[str, ...]
    timing: Timing
    instructions: dict[str, str]
    joints: tuple[str, ...]
    individuation: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = field(default_factory=dict)
    success: SuccessCriteria = field(default_factory=SuccessCriteria)
    tam_flexion: tuple[str, ...] = ()
    tam_extension: tuple[str, ...] = ()
    sets: int = 1
    set_rest_s: float = SET_REST_S

    @property
    def tam_graded(self) -> bool:
        """The protocol asks for both full active flexion and full active extension (ASSH grading applies)."""
        return bool(self.tam_flexion) and bool(self.tam_extension)

    @property
    def reps(self) -> int:
        return len(self.gestures)

    def with_reps(self, reps: int) -> "Protocol":
        """The same protocol cut or extended to ``reps`` repetitions (its gesture cycle repeated)."""
        if reps < 1:
            raise ValueError(f"a protocol needs at least one repetition, got {reps}")
        cycle = _cycle(self.gestures)
        return replace(self, gestures=tuple(cycle[i % len(cycle)] for i in range(reps)), sets=1)

    def with_sets(self, sets: int, repetitions: int, rest_s: float = SET_REST_S) -> "Protocol":
        """``sets`` sets of ``repetitions`` repetitions each (a program's ``2 x 10``), ``rest_s`` s of rest
        between two sets."""
        if int(sets) != sets or sets < 1:
            raise ValueError(f"a protocol needs at least one set, got {sets}")
        if not rest_s > 0:
            raise ValueError(f"the rest between sets must be positive, got {rest_s} s")
        return replace(self.with_reps(int(sets) * int(repetitions)), sets=int(sets), set_rest_s=float(rest_s))

    @property
    def set_size(self) -> int:
        """Repetitions in one set."""
        return self.reps // self.sets

    def ends_a_set(self, repetition: int) -> bool:
        """Repetition ``repetition`` (0-based) is the last of a set that another set follows."""
        return self.sets > 1 and (repetition + 1) % self.set_size == 0 and repetition + 1 < self.reps

    def rest_after_s(self, repetition: int) -> float:
        """The rest after repetition ``repetition`` (0-based), s: the rest between sets after the last of a set."""
        return self.set_rest_s if self.ends_a_set(repetition) else self.timing.rest_s

    @property
    def repetitions_s(self) -> float:
        """From the first "go" to the end of the last rest, s."""
        tm = self.timing
        return sum(tm.move_s + tm.hold_s + tm.release_s + self.rest_after_s(k) for k in range(self.reps))

    def task(self, gesture: str, onset: OnsetSettings = OnsetSettings()) -> RepetitionTask:
        """What a repetition of ``gesture`` asks for, for :func:`~assessment.metrics.analyse_repetition`."""
        moving, still = self.individuation.get(gesture, ((), ()))
        return RepetitionTask(gesture=gesture, joints=self.joints,
                              target_rad=target_posture_rad(gesture)[indices(self.joints)],
                              moving_fingers=moving, still_fingers=still, criteria=self.success, onset=onset)


def _cycle(gestures: tuple[str, ...]) -> tuple[str, ...]:
    """The shortest prefix whose repetition gives ``gestures`` (a, b, a, b -> a, b)."""
    for k in range(1, len(gestures) + 1):
        if all(g == gestures[i % k] for i, g in enumerate(gestures)):
            return gestures[:k]
    return gestures


def _positive(d: dict, key: str, what: str) -> float:
    v = d.get(key)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
        raise ValueError(f"protocol {what}: {key} must be a positive number, got {v!r}")
    return float(v)


def parse_protocol(name: str, d: dict, joint_sets: dict[str, list[str]]) -> Protocol:
    """One protocol from its JSON object; raises ``ValueError`` saying what is wrong."""
    try:
        cal = d["calibration"]
        calibration = Calibration(_positive(cal, "duration_s", name),
                                  np.radians(_positive(cal, "max_speed_deg_s", name)),
                                  int(cal["max_attempts"]), str(cal["instruction"]))
        timing = Timing(*(_positive(d["timing"], k, name) for k in ("rest_s", "move_s", "hold_s", "release_s")))
        gestures: list[str] = []
        for block in d["blocks"]:
            for _ in range(int(block["reps"])):
                gestures.extend(block["gestures"])
        joints = d["joints"]
        joints = tuple(joint_sets[joints] if isinstance(joints, str) else joints)
        individuation = {g: (tuple(v["moving"]), tuple(v["still"])) for g, v in d.get("individuation", {}).items()}
        protocol = Protocol(
            name=name, title=str(d["title"]), calibration=calibration,
            settle_s=_positive(d["settle"], "duration_s", name),
            settle_instruction=str(d["settle"]["instruction"]), gestures=tuple(gestures), timing=timing,
            instructions=dict(d["instructions"]), joints=joints, individuation=individuation,
            success=SuccessCriteria(**d.get("success", {})),
            tam_flexion=tuple(d.get("tam", {}).get("flexion", ())),
            tam_extension=tuple(d.get("tam", {}).get("extension", ())),
        )
    except (KeyError, TypeError) as exc:
        raise ValueError(f"protocol {name}: missing or malformed {exc}") from exc
    bad = [g for g in protocol.gestures if g not in GESTURES or g == "rest"]
    if bad or not protocol.gestures:
        raise ValueError(f"protocol {name}: gestures must be among {GESTURES[1:]}, got {list(protocol.gestures)}")
    unknown = [j for j in protocol.joints if j not in JOINT_NAMES]
    if unknown:
        raise ValueError(f"protocol {name}: unknown joints {unknown}")
    missing = [k for k in (*set(protocol.gestures), "hold", "release", "rest") if k not in protocol.instructions]
    if missing:
        raise ValueError(f"protocol {name}: no instruction for {missing}")
    for g, (moving, still) in individuation.items():
        if not set(moving) | set(still) <= set(FINGERS) or set(moving) & set(still):
            raise ValueError(f"protocol {name}: individuation of {g} needs disjoint finger sets")
    for g in (*protocol.tam_flexion, *protocol.tam_extension):
        if g not in protocol.gestures:
            raise ValueError(f"protocol {name}: TAM gesture {g!r} is not among its gestures")
    if protocol.tam_extension and not protocol.tam_flexion:
        raise ValueError(f"protocol {name}: a TAM extension gesture needs a flexion gesture")
    if calibration.max_attempts < 1:
        raise ValueError(f"protocol {name}: calibration max_attempts must be at least 1")
    return protocol


@lru_cache(maxsize=1)
def _protocols() -> dict[str, Protocol]:
    raw = resources.load_json("protocols.json")
    return {name: parse_protocol(name, d, raw["joint_sets"]) for name, d in raw["protocols"].items()}


def protocol_names() -> tuple[str, ...]:
    """Names of the shipped protocols."""
    return tuple(_protocols())


def load_protocol(name: str, reps: int | None = None) -> Protocol:
    """The shipped protocol ``name``, optionally with ``reps`` repetitions instead of its own number."""
    protocols = _protocols()
    if name not in protocols:
        raise ValueError(f"unknown protocol {name!r}; known: {', '.join(protocols)}")
    p = protocols[name]
    return p if reps is None else p.with_reps(reps)
