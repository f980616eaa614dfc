"""A stored session summed up for a therapist: the one place where ``history``, the PDF report and the GUI's
progress view get their figures (SI units; degrees only where they are shown).

A :class:`SessionSummary` is read through the public :class:`~assessment.storage.Database` API only:

- **success** (:class:`SuccessSummary`): successful repetitions of those where a movement was detected,
  with the 95 % Wilson score interval (:func:`assessment.metrics.success_rate`); repetitions with no
  movement detected are counted apart and enter no average;
- **per repetition** (:class:`RepetitionSummary`): outcome, why a failed one failed, the gesture
  recognised, its metrics (each a :class:`Value`: value, SD, estimated);
- **per finger** (:class:`FingerSummary`): Total Active Motion, percent of its norm, ASSH grade, whether
  the protocol grades it, and which norm was used;
- **per joint** (:class:`JointSummary`): active range of motion beside the joint's published normal
  active range (:func:`assessment.metrics.norms.joint_norms`, from ``resources/hand_model.json``; none for
  a joint without a checked published norm);
- **data quality** (:class:`DataQuality`) and the glove layout;
- **the hand** (schema v6): which hand wore the glove and its role (affected, unaffected), and the norm the
  session used (:attr:`SessionSummary.norm`: the unaffected hand's session, :mod:`assessment.session.norms`, or
  the published norms). Trends are per hand (:func:`trend_series` ``hand=``, :func:`hands_of`): a left and a
  right hand's figures are never joined into one line.

A number whose uncertainty exceeds the documented threshold is stored with ``estimated`` set (schema v5):
it is shown as "about X +/- Y deg (estimated)", never as a measurement (:func:`describe_angle`). Sessions
stored before schema v5 have no SD: they read "SD not recorded", and their repetitions' outcome follows
their success flag (they could not tell "no movement" from "not successful").

Where the session's own "finished" event (the protocol runner's :class:`~assessment.protocols.ProtocolFinished`
as stored) says more than the metric rows (the norm a TAM was taken against, whether it is graded), that is
read too; a session without it gets the published norm, as every session before it was graded against.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from datetime import datetime

import numpy as np

from assessment.metrics import OUTCOMES, PUBLISHED_NORM, TAM_NORM_RAD, assh_grade, success_rate
from assessment.metrics.norms import NORM_SEPARATOR, JointNorm, PatientNorms, joint_norms, norm_words, stored_norms
from assessment.metrics.repetition import REASON_SEPARATOR
from assessment.translations import QT_TRANSLATE_NOOP, translate, translate_message
from assessment.translations import number as _number
from glove.hand_model.joints import DIGIT_JOINTS, DIGITS, FINGERS, JOINT_NAMES

PUBLISHED_NORM_SOURCE = PUBLISHED_NORM.source  # what sessions before the norm was stored were graded against
NOT_RECORDED = "not recorded"
# A session's magnetic disturbance below this is ordinary (a second of filter start-up, a passing phone).
MAGNETIC_WARNING_S = 1.0


@dataclass(frozen=True)
class Value:
    """A stored number with how sure it is: ``value`` and ``sd`` in the stored unit (``sd`` None: not
    recorded); ``estimated`` True when the uncertainty exceeds the documented threshold, None when unknown."""

    value: float
    unit: str = ""
    sd: float | None = None
    estimated: bool | None = None


@dataclass(frozen=True)
class SuccessSummary:
    """``successes`` of ``attempts`` (repetitions with a movement detected), the 95 % Wilson interval of the
    rate (``low``-``high``, fractions; nan when no attempt) and ``no_movement`` repetitions counted apart."""

    successes: int
    attempts: int
    no_movement: int
    rate: float
    low: float
    high: float


@dataclass(frozen=True)
class RepetitionSummary:
    """One repetition: ``index`` (0-based), the gesture cued, ``outcome`` (one of :data:`OUTCOMES`),
    ``failure_reason`` (plain words; '' on success; None when not recorded), the gesture recognised and its
    confidence (None when not recorded), times (s on the session's clock), and its metrics by name."""

    index: int
    gesture: str
    outcome: str
    failure_reason: str | None
    recognised: str | None
    confidence: float | None
    cue_s: float
    onset_s: float | None
    peak_s: float | None
    metrics: dict[str, Value] = field(default_factory=dict)

    @property
    def success(self) -> bool:
        return self.outcome == "success"


@dataclass(frozen=True)
class FingerSummary:
    """Total Active Motion of a finger: ``tam`` (rad), ``percent_of_normal``, ``grade`` (ASSH), ``graded``
    (whether the protocol asked for full flexion and extension, so that the grade applies; None when not
    recorded), ``norm_rad`` and ``norm_source`` (which norm: published or the unaffected hand)."""

    finger: str
    tam: Value
    percent_of_normal: float
    grade: str
    graded: bool | None
    norm_rad: float
    norm_source: str


@dataclass(frozen=True)
class JointSummary:
    """Active range of motion of a joint (``arom``, rad) beside its published normal active range ``norm``
    (None: no published norm checked for this joint)."""

    joint: str
    arom: Value
    norm: JointNorm | None

    @property
    def percent_of_normal(self) -> float:
        """The active range as a percentage of the normal arc (nan without a norm)."""
        return float("nan") if self.norm is None else 100.0 * self.arom.value / self.norm.arc_rad

    def describe_norm(self) -> str:
        """``"0 to 90 (arc 90)"``, ``"arc 53"`` where only the arc is published, or ``"no published norm"``."""
        n = self.norm
        if n is None:
            return translate("summaries", "no published norm")
        if not (np.isfinite(n.min_rad) and np.isfinite(n.max_rad)):
            return translate("summaries", "arc {arc}").format(arc=f"{np.degrees(n.arc_rad):.0f}")
        return translate("summaries", "{low} to {high} (arc {arc})").format(
            low=f"{np.degrees(n.min_rad):.0f}", high=f"{np.degrees(n.max_rad):.0f}", arc=f"{np.degrees(n.arc_rad):.0f}")


@dataclass(frozen=True)
class DataQuality:
    """Lost frames (count and seconds), glove reconnections, seconds under magnetic disturbance, the frames
    stored, and the plain warnings they give (empty when the data are good)."""

    lost_frames: int
    lost_s: float
    reconnections: int
    magnetic_disturbance_s: float
    frames: int
    warnings: tuple[str, ...] = ()


@dataclass(frozen=True)
class SessionSummary:
    """Everything a therapist reads about one stored session (see the module docstring)."""

    info: object  # assessment.storage.SessionInfo
    repetitions: tuple[RepetitionSummary, ...]
    success: SuccessSummary
    recognised_as_cued: int
    rep_means: dict[str, float]  # mean of each repetition metric over the repetitions with movement
    fingers: dict[str, FingerSummary]
    joints: dict[str, JointSummary]
    quality: DataQuality
    metrics: dict[str, Value]  # every session-level metric by ``name`` or ``name:subject``
    norms: PatientNorms | None = None  # what the session stored of its norms (None: stored before they were)

    @property
    def session_id(self) -> int:
        return int(self.info.id)

    @property
    def hand(self) -> str:
        """The hand that wore the glove: ``left``, ``right`` or ``unknown``."""
        return getattr(self.info, "hand", "unknown")

    @property
    def hand_role(self) -> str:
        """``affected``, ``unaffected`` or ``unknown``."""
        return getattr(self.info, "hand_role", "unknown")

    @property
    def hand_words(self) -> str:
        """``"left hand (affected)"``, as the reader sees it."""
        return describe_hand(self.hand, self.hand_role)

    @property
    def norm(self) -> str:
        """The norm the session's TAMs were taken against, in words ("the unaffected right hand, session 12",
        "published norm (260 deg)", or "mixed: ..." when its fingers used different ones)."""
        return norm_words(f.norm_source for f in self.fingers.values()) if self.fingers else (
            self.norms.source if self.norms is not None else PUBLISHED_NORM_SOURCE)

    @property
    def started(self) -> datetime:
        return datetime.fromisoformat(self.info.started_utc)

    @property
    def layout(self) -> str:
        return self.info.layout

    @property
    def failed(self) -> tuple[RepetitionSummary, ...]:
        return tuple(r for r in self.repetitions if r.outcome != "success")

    @property
    def mean_tam_percent(self) -> float:
        v = [f.percent_of_normal for f in self.fingers.values() if np.isfinite(f.percent_of_normal)]
        return float(np.mean(v)) if v else float("nan")

    @property
    def any_estimated(self) -> bool:
        values = [f.tam for f in self.fingers.values()] + [j.arom for j in self.joints.values()]
        return any(v.estimated for v in values)

    @property
    def game(self) -> dict | None:
        """A game's score (``assessment.games``): ``score`` (points), ``caught`` (notes caught in time or late),
        ``hits`` (in time) and ``targets``; None for a session that is not a game."""
        m = self.metrics
        if "game_score" not in m:
            return None
        return {k: int(round(m[f"game_{k}"].value)) if f"game_{k}" in m else None
                for k in ("score", "caught", "hits", "targets")}

    def to_dict(self) -> dict:
        """A JSON-able dict (SI units, ``None`` for what is absent), as ``history --json`` prints it."""
        info = self.info
        s = self.success
        return _jsonable({
            "session_id": info.id, "started_utc": info.started_utc, "ended_utc": info.ended_utc,
            "protocol": info.protocol, "layout": info.layout, "status": info.status, "message": info.status_message,
            "hand": self.hand, "hand_role": self.hand_role, "norm": self.norm,
            "glove": info.glove.serial_number, "repetitions": len(self.repetitions),
            "successes": s.successes, "attempts": s.attempts, "no_movement": s.no_movement,
            "success_rate": s.rate, "success_ci95": [s.low, s.high],
            "recognised_as_cued": self.recognised_as_cued,
            "mean_reaction_time_s": self.rep_means.get("reaction_time_s"),
            "mean_movement_time_s": self.rep_means.get("movement_time_s"),
            "mean_peak_speed_rad_s": self.rep_means.get("peak_speed_rad_s"),
            "mean_sparc": self.rep_means.get("sparc"),
            "mean_individuation": self.rep_means.get("individuation"),
            "tam_percent_of_normal": {f: t.percent_of_normal for f, t in self.fingers.items()},
            "mean_tam_percent_of_normal": self.mean_tam_percent,
            "tam": {f: {"tam_rad": t.tam.value, "sd_rad": t.tam.sd, "estimated": t.tam.estimated,
                        "percent_of_normal": t.percent_of_normal, "grade": t.grade, "graded": t.graded,
                        "norm_rad": t.norm_rad, "norm_source": t.norm_source} for f, t in self.fingers.items()},
            "arom": {j: {"arom_rad": a.arom.value, "sd_rad": a.arom.sd, "estimated": a.arom.estimated,
                         "normal_min_rad": None if a.norm is None else a.norm.min_rad,
                         "normal_max_rad": None if a.norm is None else a.norm.max_rad,
                         "normal_arc_rad": None if a.norm is None else a.norm.arc_rad,
                         "normal_source": None if a.norm is None else a.norm.source,
                         "percent_of_normal": a.percent_of_normal}
                     for j, a in self.joints.items()},
            "failed_repetitions": [{"index": r.index, "gesture": r.gesture, "outcome": r.outcome,
                                    "failure_reason": r.failure_reason} for r in self.failed],
            "lost_frames": info.lost_frames, "reconnections": info.reconnections,
            "quality": asdict(self.quality),
            "game": self.game,
        })


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (float, np.floating)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, np.integer):
        return int(x)
    return x


# --- reading ---------------------------------------------------------------------------------------------


def _value(row: dict) -> Value:
    # Rows of a database before schema v5 have no ``sd``/``estimated`` keys.
    sd, est = row.get("sd"), row.get("estimated")
    return Value(float(row["value"]), row.get("unit") or "", None if sd is None else float(sd),
                 None if est is None else bool(est))


def _outcome(rep: dict, stored: dict | None) -> str:
    outcome = rep.get("outcome") or (stored or {}).get("outcome")
    if outcome in OUTCOMES:
        return outcome
    return "success" if rep["success"] else "not_successful"


def _finished_payload(events) -> dict:
    """The payload of the session's last "finished" event ({} when it has none)."""
    payload: dict = {}
    for _t, kind, p in events:
        if kind == "finished":
            payload = p
    return payload


def quality_warnings(info) -> tuple[str, ...]:
    """Plain data-quality warnings of a session: status, lost frames, reconnections, magnetic disturbance."""
    out = []
    # The status message is the session's own (stored in English), translated where shown.
    if info.status == "incomplete":
        out.append(translate("summaries", "incomplete: {why}").format(
            why=describe_status_message(info.status_message) or translate("summaries", "ended early")))
    elif info.status == "failed":
        out.append(translate("summaries", "failed: {why}").format(why=describe_status_message(info.status_message)))
    if info.lost_frames:
        out.append(translate("summaries", "{n} frames lost ({seconds} s)").format(
            n=info.lost_frames, seconds=_number(f"{info.lost_frames / info.rate_hz:.1f}")))
    if info.reconnections:
        out.append(translate("summaries", "glove reconnected {n}×").format(n=info.reconnections))
    if info.magnetic_disturbance_s > MAGNETIC_WARNING_S:
        out.append(translate("summaries", "{seconds} s of magnetic disturbance").format(
            seconds=f"{info.magnetic_disturbance_s:.0f}"))
    return tuple(out)


def session_summary(db, info) -> SessionSummary:
    """The summary of one stored session (``info``: its :class:`~assessment.storage.SessionInfo`)."""
    reps = db.repetitions(info.id)
    rows = db.metrics(info.id)
    events = db.events(info.id)
    finished = _finished_payload(events)
    # What the runner said of each repetition (its stored RepetitionSegmented), by index.
    segmented = {p["result"]["index"]: p["result"] for _t, kind, p in events
                 if kind == "repetition" and isinstance(p.get("result"), dict) and "index" in p["result"]}

    session: dict[str, Value] = {}
    per_rep: dict[int, dict[str, Value]] = {}
    recognised: dict[int, tuple[str, float]] = {}
    for m in rows:
        if m["repetition"] is None:
            session[m["name"] if not m["subject"] else f"{m['name']}:{m['subject']}"] = _value(m)
        else:
            per_rep.setdefault(m["repetition"], {})[m["name"]] = _value(m)
            if m["name"] == "recognition_confidence":
                recognised[m["repetition"]] = (m["subject"], float(m["value"]))

    repetitions = []
    for r in reps:
        stored = segmented.get(r["idx"])
        outcome = _outcome(r, stored)
        reason = r.get("failure_reason")
        if reason is None and stored is not None:
            reason = stored.get("failure_reason")
        if outcome == "success":
            reason = ""
        label, conf = recognised.get(r["idx"], (None, None))
        metrics = {k: v for k, v in per_rep.get(r["idx"], {}).items() if k != "recognition_confidence"}
        repetitions.append(RepetitionSummary(
            index=int(r["idx"]), gesture=r["gesture"], outcome=outcome, failure_reason=reason, recognised=label,
            confidence=conf, cue_s=float(r["cue_s"]), onset_s=r["onset_s"], peak_s=r["peak_s"], metrics=metrics))

    moved = [r for r in repetitions if r.outcome != "no_movement"]
    rate = success_rate([r.success for r in moved])
    success = SuccessSummary(rate.successes, rate.n, len(repetitions) - len(moved), rate.rate, rate.low, rate.high)
    means: dict[str, list[float]] = {}
    for r in moved:  # "no movement detected" enters no average
        for name, v in r.metrics.items():
            means.setdefault(name, []).append(v.value)
    rep_means = {k: float(np.mean(v)) for k, v in means.items()}
    recognised_as_cued = sum(1 for r in repetitions if r.recognised == r.gesture)

    fingers = {}
    tam_events = finished.get("tam") or {}
    for f in FINGERS:
        tam = session.get(f"tam_rad:{f}")
        if tam is None:
            continue
        ev = tam_events.get(f) or {}
        norm_rad = ev.get("norm_rad") or TAM_NORM_RAD
        percent = session.get(f"tam_percent_of_normal:{f}")
        percent = percent.value if percent is not None else 100.0 * tam.value / norm_rad
        if tam.sd is None and ev.get("sd_rad") is not None:
            tam = Value(tam.value, tam.unit, float(ev["sd_rad"]), tam.estimated)
        if tam.estimated is None and ev.get("estimated") is not None:
            tam = Value(tam.value, tam.unit, tam.sd, bool(ev["estimated"]))
        graded = ev.get("graded")
        fingers[f] = FingerSummary(f, tam, float(percent), assh_grade(percent),
                                   None if graded is None else bool(graded), float(norm_rad),
                                   ev.get("norm_source") or PUBLISHED_NORM_SOURCE)

    used = stored_norms(events)
    norms = {**joint_norms(), **(used.joints if used is not None else {})}  # the unaffected hand's where it has them
    arom_sd_events = finished.get("arom_sd_rad") or {}
    arom_est_events = finished.get("arom_estimated") or {}
    joints = {}
    for j in JOINT_NAMES:
        arom = session.get(f"arom_rad:{j}")
        if arom is None:
            continue
        if arom.sd is None and arom_sd_events.get(j) is not None:
            arom = Value(arom.value, arom.unit, float(arom_sd_events[j]), arom.estimated)
        if arom.estimated is None and arom_est_events.get(j) is not None:
            arom = Value(arom.value, arom.unit, arom.sd, bool(arom_est_events[j]))
        joints[j] = JointSummary(j, arom, norms.get(j))

    frames = db.frame_count(info.id)
    quality = DataQuality(int(info.lost_frames), float(info.lost_frames / info.rate_hz), int(info.reconnections),
                          float(info.magnetic_disturbance_s), frames, quality_warnings(info))
    return SessionSummary(info, tuple(repetitions), success, recognised_as_cued, rep_means, fingers, joints, quality,
                          session, used)


def patient_sessions(db, patient_id: int) -> list[SessionSummary]:
    """Every session of a patient, oldest first."""
    return [session_summary(db, s) for s in db.sessions(patient_id)]


def patient_history(db, patient: str) -> list[SessionSummary]:
    """Every session of the patient named ``patient``, oldest first (``ValueError`` if there is none)."""
    pid = db.patient_id(patient)
    if pid is None:
        raise ValueError(f"no patient named {patient!r}")
    return patient_sessions(db, pid)


def patients(db) -> list[tuple[int, str, float | None]]:
    """(id, name, hand length in mm or None) of every patient, by name.

    The storage API has no patient listing; this read-only query is the only one outside
    :mod:`assessment.storage`, kept here so that the GUI runs none of its own.
    """
    rows = db.conn.execute("SELECT id, name FROM patients ORDER BY name COLLATE NOCASE").fetchall()
    return [(int(i), str(n), db.hand_length_mm(int(i))) for i, n in rows]


# --- trends over sessions --------------------------------------------------------------------------------

# name -> (title, unit); the words marked for translation (context "summaries"), translated where shown.
TRENDS = {
    "tam": (QT_TRANSLATE_NOOP("summaries", "Total active motion"), QT_TRANSLATE_NOOP("summaries", "% of normal")),
    "arom": (QT_TRANSLATE_NOOP("summaries", "Active range of motion"), "°"),
    "success": (QT_TRANSLATE_NOOP("summaries", "Repetitions that reached the target"), "%"),
    "peak_speed": (QT_TRANSLATE_NOOP("summaries", "Peak speed"), "°/s"),
    "sparc": (QT_TRANSLATE_NOOP("summaries", "Smoothness (SPARC, closer to 0 is smoother)"), ""),
    "reaction": (QT_TRANSLATE_NOOP("summaries", "Reaction time"), "s"),
}


def hands_of(rows: list[SessionSummary]) -> list[str]:
    """The hands the sessions measured, the affected one first (then left before right, ``unknown`` last)."""
    found = {r.hand for r in rows}
    affected = [h for h in ("left", "right") if any(r.hand == h and r.hand_role == "affected" for r in rows)]
    return affected + [h for h in ("left", "right", "unknown") if h in found and h not in affected]


def trend_series(rows: list[SessionSummary], trend: str, joint: str | None = None,
                 hand: str | None = None) -> dict[str, np.ndarray]:
    """``{label: values (len(rows),)}`` of one trend over the sessions, as shown (degrees, percent; ``nan``
    where a session lacks it).

    ``joint``: for ``'arom'``, one of the 20 joints (:data:`glove.hand_model.joints.JOINT_NAMES`), in degrees; None for
    each digit's mean over its flexion joints. ``'success'`` is the percent of repetitions with movement.
    ``hand``: only that hand's sessions (``left``, ``right``, ``unknown``); the others' values are ``nan``, so
    every hand's series shares the sessions' time axis. None: every session (one hand's patient).
    """
    if hand is not None:
        every = trend_series(rows, trend, joint)
        mine = np.array([r.hand == hand for r in rows], dtype=bool)
        return {k: np.where(mine, v, np.nan) for k, v in every.items()}
    if joint is not None and joint not in JOINT_NAMES:
        raise ValueError(f"unknown joint {joint!r}")
    if joint is not None and trend != "arom":
        raise ValueError(f"the {trend!r} trend is not per joint")
    nan = float("nan")

    def col(fn) -> np.ndarray:
        return np.array([fn(r) for r in rows], dtype=float)

    def arom_deg(r: SessionSummary, j: str) -> float:
        a = r.joints.get(j)
        return nan if a is None else float(np.degrees(a.arom.value))

    if trend == "tam":
        return {f: col(lambda r, f=f: r.fingers[f].percent_of_normal if f in r.fingers else nan) for f in FINGERS}
    if trend == "arom" and joint is not None:
        return {joint: col(lambda r: arom_deg(r, joint))}
    if trend == "arom":
        out = {}
        for d in DIGITS:
            flex = [j for j in DIGIT_JOINTS[d] if j.endswith("_flex")]

            def mean_arom(r, flex=flex):
                v = [x for x in (arom_deg(r, j) for j in flex) if np.isfinite(x)]
                return float(np.mean(v)) if v else nan

            out[d] = col(mean_arom)
        return out
    if trend == "success":
        return {"reached": col(lambda r: 100.0 * r.success.rate if r.success.attempts else nan)}
    if trend == "peak_speed":
        return {"mean of repetitions": col(lambda r: np.degrees(r.rep_means.get("peak_speed_rad_s", nan)))}
    if trend == "sparc":
        return {"mean of repetitions": col(lambda r: r.rep_means.get("sparc", nan))}
    if trend == "reaction":
        return {"mean of repetitions": col(lambda r: r.rep_means.get("reaction_time_s", nan))}
    raise ValueError(f"unknown trend {trend!r}; known: {', '.join(TRENDS)}")


# --- words for the reader --------------------------------------------------------------------------------


def describe_hand(side: str, role: str) -> str:
    """``"left hand (affected)"``, ``"right hand (unaffected)"``, ``"right hand"`` (role unknown),
    ``"hand not recorded"``."""
    if side not in ("left", "right"):
        return translate("summaries", "hand not recorded")
    hand = translate("summaries", "left hand") if side == "left" else translate("summaries", "right hand")
    if role == "affected":
        return translate("summaries", "{hand} (affected)").format(hand=hand)
    if role == "unaffected":
        return translate("summaries", "{hand} (unaffected)").format(hand=hand)
    return hand


def describe_game(r: SessionSummary) -> str:
    """A game's score in words, ``"score 640, 6 of 10 notes caught"`` ('' for a session that is not a game)."""
    g = r.game
    if g is None:
        return ""
    return translate("summaries", "score {score}, {caught} of {targets} notes caught").format(
        score=g["score"], caught=g["caught"], targets=g["targets"])


def describe_angle(v: Value | None, digits: int = 0) -> str:
    """An angle as a therapist reads it: ``"72 +/- 2 deg"``; when estimated ``"about 72 +/- 9 deg (estimated)"``;
    ``"72 deg (SD not recorded)"`` for a session stored without uncertainties; ``"-"`` when absent."""
    if v is None or not np.isfinite(v.value):
        return "-"
    x = _number(f"{np.degrees(v.value):.{digits}f}")
    if v.sd is None:
        return translate("summaries", "{x} deg (SD not recorded)").format(x=x)
    sd = _number(f"{np.degrees(v.sd):.{digits}f}")
    if v.estimated:
        return translate("summaries", "about {x} +/- {sd} deg (estimated)").format(x=x, sd=sd)
    return translate("summaries", "{x} +/- {sd} deg").format(x=x, sd=sd)


def describe_success(s: SuccessSummary) -> str:
    """``"7 of 9 (78 %, 95 % CI 45-94 %); 1 without movement"``."""
    if not s.attempts:
        text = translate("summaries", "no repetition with movement")
    else:
        text = translate("summaries", "{k} of {n} ({rate} %, 95 % CI {low}-{high} %)").format(
            k=s.successes, n=s.attempts, rate=f"{100 * s.rate:.0f}", low=f"{100 * s.low:.0f}",
            high=f"{100 * s.high:.0f}")
    if s.no_movement:
        text += "; " + translate("summaries", "{n} without movement").format(n=s.no_movement)
    return text


def describe_outcome(r: RepetitionSummary) -> str:
    """The outcome in words with its reason: ``"not successful: held 0.4 s of 1.0 s"``."""
    english = {"success": "success", "not_successful": "not successful",
               "no_movement": "no movement detected"}[r.outcome]
    words = {"success": translate("summaries", "success"), "not_successful": translate("summaries", "not successful"),
             "no_movement": translate("summaries", "no movement detected")}[r.outcome]
    if r.outcome == "success":
        return words
    # The stored reason is the recogniser's English sentence (stored in the database): translated where shown.
    if not r.failure_reason:
        return words + ": " + translate("summaries", "reason not recorded")
    if r.failure_reason.strip().rstrip(".").lower() == english:
        return words
    return f"{words}: {translate_reason(r.failure_reason)}"


def translate_reason(reason: str) -> str:
    """A repetition's stored failure reason (English, one or more of
    :func:`assessment.metrics.repetition.failure_reason`'s, joined by ``"; "``) in the current language, each
    part from its marked template (context ``repetitions``, numbers with the language's decimal separator); a
    part made from no template (a reason stored by an older version) as it is."""
    return REASON_SEPARATOR.join(translate_message(part, ("repetitions",)) for part in reason.split(REASON_SEPARATOR))


def describe_grade(f: FingerSummary) -> str:
    """The ASSH grade as it applies: ``"good"``, ``"(not graded: ...)"``, or the grade with a caveat."""
    if f.graded is False:
        return translate("summaries", "not graded (the exercise does not ask for both full flexion and full "
                                      "extension)")
    if f.graded is None:
        return translate("summaries", "{grade} (grading not recorded)").format(grade=translate("grades", f.grade))
    return translate("grades", f.grade)


def describe_status_message(message: str) -> str:
    """Why a session ended, as stored with it (English: :data:`assessment.session.service.END_MESSAGES`, or the
    glove's or the engine's error), in the current language (:func:`assessment.translations.translate_message`);
    a message made from no marked text as it is."""
    return translate_message(message or "", ("sessions", "glove", "engine"))


def describe_norm_source(source: str) -> str:
    """A norm's stored source (English: ``"published norm (260 deg)"``, ``"the unaffected right hand, session
    12"``, ``"mixed: ..."``) in the current language; a published source's own name (``"aaos1965, ..."``) as it
    is."""
    head = "mixed: "
    if source.startswith(head):
        parts = NORM_SEPARATOR.join(describe_norm_source(p) for p in source[len(head):].split(NORM_SEPARATOR))
        return translate("norms", "mixed: {sources}").format(sources=parts)
    return translate_message(source, ("norms",))
