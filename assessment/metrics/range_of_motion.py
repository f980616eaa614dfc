"""Active range of motion per joint, and Total Active Motion (TAM) per finger with its ASSH grade.

Active range of motion (AROM) of a joint: the largest and smallest angle the patient reached by their own
effort and the arc between them, ``AROM = θ_max - θ_min`` (rad). In a session the two ends are read from
*held postures* (:mod:`~assessment.metrics.plateau`: the median of each hold), never from single samples,
which noise biases outwards (:func:`range_from_postures`); :func:`active_range` of raw samples is kept for
signals without holds.

Total Active Motion of a finger (American Society for Surgery of the Hand, Clinical Assessment Committee;
Kleinert & Verdan, "Report of the Committee on Tendon Injuries", J Hand Surg Am 8(5 Pt 2):794-798, 1983):

    TAM = (flex_MCP + flex_PIP + flex_DIP) - (deficit_MCP + deficit_PIP + deficit_DIP),

with ``flex_j = max(θ_max,j, 0)`` the active flexion and ``deficit_j = max(θ_min,j, 0)`` the extension
deficit (how far short of straight the joint stays when the patient extends). Hyperextension (θ_min < 0) is
not a deficit and adds nothing: TAM measures the arc from straight into flexion, as the ASSH method counts
it. The normal value is 260° (MCP 85 + PIP 110 + DIP 65, the same committee).

ASSH grade of a finger, from TAM as a percentage of normal (the ASSH classification reported by Kleinert &
Verdan 1983: excellent = normal, good = more than 75 % of normal, fair = more than 50 %, poor = less than
50 %):

    excellent  >= 100 % (normal TAM)
    good       >= 75 %
    fair       >= 50 %
    poor       <  50 %

Other scales exist and are not used here (Strickland & Glogovac 1980 grade PIP + DIP only, with 85/70/50 %
bands; some tables put "excellent" at 85-100 %).
The boundaries (75 %, 50 %) go to the better grade here. The normal is the TAM of the patient's
unaffected hand when it has been measured well enough (:func:`unaffected_hand_norms`; which session, by
:func:`assessment.session.norms.patient_norms`), else the published 260° (:data:`PUBLISHED_NORM`); each result
says which (``norm_source``).

TAM is *graded* only when both of its ends were asked for: full active flexion (a fist) and full active
extension (an open hand) in the same session. Read after a fist clench alone its extension end is the
relaxed rest posture, not an active extension, and after index point the index is told to stay straight:
those TAMs are given (``graded`` false, ``grade`` empty) but not graded.

Uncertainty: with ``sd`` the SD of each end (from the held postures), the SD of an arc is
``sqrt(sd_max² + sd_min²)`` and that of TAM the root sum of squares over the terms that count (joint errors
taken as independent). An arc or a TAM is *estimated* when any joint value it uses is
(:mod:`~assessment.metrics.estimated`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assessment.metrics.estimated import ESTIMATED_SD_RAD, is_estimated
from assessment.translations import QT_TRANSLATE_NOOP
from glove.hand_model.joints import FINGERS, JOINT_NAMES
from glove.synergy.dip import DIP_COUPLING_SD_RAD

TAM_NORM_DEG = 260.0
TAM_NORM_RAD = float(np.radians(TAM_NORM_DEG))
# (lower bound in percent of normal, grade), best first.
# The grades' names are stored (English) and marked (context "grades"): shown translated (summaries.describe_grade).
ASSH_GRADES: tuple[tuple[float, str], ...] = ((100.0, QT_TRANSLATE_NOOP("grades", "excellent")),
                                              (75.0, QT_TRANSLATE_NOOP("grades", "good")),
                                              (50.0, QT_TRANSLATE_NOOP("grades", "fair")),
                                              (0.0, QT_TRANSLATE_NOOP("grades", "poor")))
TAM_JOINT_KINDS = ("mcp_flex", "pip_flex", "dip_flex")


@dataclass(frozen=True)
class TamNorm:
    """The normal TAM of one finger, rad, and where it comes from (said beside every result)."""

    norm_rad: float
    source: str


# A norm's source is stored in English and marked (context "norms"): shown translated (summaries.describe_norm).
PUBLISHED_NORM = TamNorm(TAM_NORM_RAD, QT_TRANSLATE_NOOP("norms", "published norm ({degrees} deg)").format(
    degrees=f"{TAM_NORM_DEG:.0f}"))
GIVEN_NORM = QT_TRANSLATE_NOOP("norms", "given norm")


@dataclass(frozen=True)
class JointRange:
    """Active range of one joint, rad: its two ends and their SDs (``nan`` when unknown)."""

    joint: str
    min_rad: float
    max_rad: float
    min_sd_rad: float = float("nan")
    max_sd_rad: float = float("nan")

    @property
    def arom_rad(self) -> float:
        return self.max_rad - self.min_rad

    @property
    def arom_sd_rad(self) -> float:
        """SD of the arc, rad: the two ends' errors taken as independent."""
        return float(np.hypot(self.min_sd_rad, self.max_sd_rad))

    @property
    def estimated(self) -> bool:
        """Either end is an estimate (its SD above the threshold of :mod:`~assessment.metrics.estimated`)."""
        return bool(is_estimated(self.min_sd_rad) or is_estimated(self.max_sd_rad))


@dataclass(frozen=True)
class FingerTAM:
    """Total Active Motion of one finger.

    Attributes
    ----------
    finger : one of :data:`glove.hand_model.joints.FINGERS`.
    flexion_rad : active flexion summed over MCP, PIP and DIP, rad.
    extension_deficit_rad : extension deficits summed over the three joints, rad.
    tam_rad : flexion minus deficits, rad.
    percent_of_normal : 100 × TAM / normal.
    grade : ASSH grade (``excellent``, ``good``, ``fair``, ``poor``); ``""`` when not graded.
    sd_rad : SD of the TAM, rad (``nan`` when the angles came without SDs).
    estimated : a joint value it uses is an estimate, not a measurement.
    graded : both full active flexion and full active extension were asked for, so the ASSH grade applies.
    norm_rad, norm_source : the normal TAM used, rad, and where it comes from.
    """

    finger: str
    flexion_rad: float
    extension_deficit_rad: float
    tam_rad: float
    percent_of_normal: float
    grade: str
    sd_rad: float = float("nan")
    estimated: bool = False
    graded: bool = True
    norm_rad: float = TAM_NORM_RAD
    norm_source: str = PUBLISHED_NORM.source


def active_range(angles_rad: np.ndarray, joint_names=JOINT_NAMES) -> dict[str, JointRange]:
    """Per joint min, max and arc of ``angles_rad`` (N, J) rad with columns ``joint_names`` (J,).

    Non-finite samples (lost frames) are ignored; a joint with no finite sample is left out.
    """
    a = np.asarray(angles_rad, dtype=float)
    names = tuple(joint_names)
    if a.ndim != 2 or a.shape[1] != len(names):
        raise ValueError(f"angles must be (N, {len(names)}), got {a.shape}")
    out = {}
    for j, name in enumerate(names):
        col = a[:, j][np.isfinite(a[:, j])]
        if col.size:
            out[name] = JointRange(name, float(col.min()), float(col.max()))
    return out


def assh_grade(percent_of_normal: float) -> str:
    """ASSH grade of a TAM given as a percentage of normal (thresholds in the module docstring)."""
    p = float(percent_of_normal)
    if not np.isfinite(p):
        raise ValueError("TAM percentage must be finite")
    for lower, grade in ASSH_GRADES:
        if p >= lower:
            return grade
    return "poor"


def total_active_motion(ranges: dict[str, JointRange], finger: str, norm_rad: float | TamNorm = PUBLISHED_NORM,
                        graded: bool = True) -> FingerTAM:
    """TAM of ``finger`` from the active ranges of its MCP, PIP and DIP flexion (see module docstring).

    Parameters
    ----------
    ranges
        Per joint ranges (:func:`range_from_postures` or :func:`active_range`); must hold the finger's three
        flexion joints. Their ``max`` is the flexion end, their ``min`` the extension end.
    finger
        One of :data:`glove.hand_model.joints.FINGERS` (the thumb has its own norms and is not graded by TAM here).
    norm_rad
        Normal TAM: a :class:`TamNorm`, or a number in rad (then of unnamed source, "given norm").
    graded
        Whether the session asked for full active flexion and extension (else no ASSH grade).
    """
    if finger not in FINGERS:
        raise ValueError(f"TAM is defined here for {', '.join(FINGERS)}, not {finger!r}")
    norm = norm_rad if isinstance(norm_rad, TamNorm) else TamNorm(
        float(norm_rad), PUBLISHED_NORM.source if float(norm_rad) == TAM_NORM_RAD else GIVEN_NORM)
    if not norm.norm_rad > 0.0:
        raise ValueError("the normal TAM must be positive")
    try:
        joints = [ranges[f"{finger}_{k}"] for k in TAM_JOINT_KINDS]
    except KeyError as exc:
        raise ValueError(f"TAM of {finger} needs the range of {exc.args[0]}") from exc
    flexion = sum(max(r.max_rad, 0.0) for r in joints)
    deficit = sum(max(r.min_rad, 0.0) for r in joints)
    tam = flexion - deficit
    # Only the terms that count carry their error into TAM (a hyperextended end adds nothing, nor its error).
    terms = [r.max_sd_rad for r in joints if r.max_rad > 0.0] + [r.min_sd_rad for r in joints if r.min_rad > 0.0]
    sd = float(np.sqrt(np.sum(np.square(terms)))) if terms else 0.0
    estimated = bool(np.any(is_estimated(np.array(terms, dtype=float)))) if terms else False
    percent = 100.0 * tam / norm.norm_rad
    return FingerTAM(finger=finger, flexion_rad=flexion, extension_deficit_rad=deficit, tam_rad=tam,
                     percent_of_normal=percent, grade=assh_grade(percent) if graded else "", sd_rad=sd,
                     estimated=estimated, graded=bool(graded), norm_rad=norm.norm_rad, norm_source=norm.source)


def _norm_of(norm_rad, finger: str):
    return norm_rad.get(finger, PUBLISHED_NORM) if isinstance(norm_rad, dict) else norm_rad


def tam_all_fingers(angles_rad: np.ndarray, joint_names=JOINT_NAMES,
                    norm_rad: float | TamNorm | dict[str, float | TamNorm] = PUBLISHED_NORM,
                    graded: bool = True) -> dict[str, FingerTAM]:
    """TAM of every finger whose three flexion joints are among ``joint_names``, from raw samples.

    ``norm_rad`` is one normal for all fingers or ``{finger: normal}`` (e.g. :func:`unaffected_hand_norms`;
    a finger left out gets the published norm). A session's TAM is read from held postures instead
    (:func:`tam_from_ranges` on :func:`range_from_postures`).
    """
    return tam_from_ranges(active_range(angles_rad, joint_names), norm_rad, graded)


def tam_from_ranges(ranges: dict[str, JointRange],
                    norm_rad: float | TamNorm | dict[str, float | TamNorm] = PUBLISHED_NORM,
                    graded: bool = True) -> dict[str, FingerTAM]:
    """TAM of every finger whose three flexion joints are in ``ranges`` (normals as :func:`tam_all_fingers`)."""
    out = {}
    for f in FINGERS:
        if all(f"{f}_{k}" in ranges for k in TAM_JOINT_KINDS):
            out[f] = total_active_motion(ranges, f, _norm_of(norm_rad, f), graded)
    return out


def range_from_postures(flexed_rad: np.ndarray, extended_rad: np.ndarray, joint_names=JOINT_NAMES,
                        flexed_sd_rad: np.ndarray | None = None,
                        extended_sd_rad: np.ndarray | None = None) -> dict[str, JointRange]:
    """Per joint range from held postures: the largest of ``flexed_rad`` and the smallest of ``extended_rad``.

    Parameters
    ----------
    flexed_rad, extended_rad
        ``(K, J)`` and ``(M, J)`` held postures, rad (:func:`~assessment.metrics.plateau.held_posture`), the
        first read for the flexion end, the second for the extension end (for an AROM over every hold, pass
        the same postures twice). Non-finite entries are ignored.
    joint_names
        ``(J,)`` column names.
    flexed_sd_rad, extended_sd_rad
        Their SDs, same shapes, rad; ``None`` for unknown. Each end carries the SD of the posture it came from.

    A joint with no finite posture at either end is left out.
    """
    names = tuple(joint_names)
    hi, lo = (np.atleast_2d(np.asarray(x, dtype=float)) for x in (flexed_rad, extended_rad))
    for x in (hi, lo):
        if x.shape[1] != len(names):
            raise ValueError(f"postures must be (K, {len(names)}), got {x.shape}")
    shi = np.full(hi.shape, np.nan) if flexed_sd_rad is None else np.atleast_2d(np.asarray(flexed_sd_rad, dtype=float))
    slo = np.full(lo.shape,
                  np.nan) if extended_sd_rad is None else np.atleast_2d(np.asarray(extended_sd_rad, dtype=float))
    out = {}
    for j, name in enumerate(names):
        ih, il = np.flatnonzero(np.isfinite(hi[:, j])), np.flatnonzero(np.isfinite(lo[:, j]))
        if ih.size and il.size:
            kh, kl = ih[np.argmax(hi[ih, j])], il[np.argmin(lo[il, j])]
            out[name] = JointRange(name, float(lo[kl, j]), float(hi[kh, j]), float(slo[kl, j]), float(shi[kh, j]))
    return out


# The largest SD a TAM of the unaffected hand may have to be a norm: what the DIP coupling alone adds (no layout
# measures a DIP: it enters a TAM at most twice, flexion and extension deficit, each with the coupling's SD)
# on top of MCPs and PIPs measured to the estimate threshold (four terms of at most 5 deg). Every full-layout
# TAM is within it (11-16 deg on a healthy simulated hand); a reduced-layout TAM, whose MCP/PIP split or whole
# finger is inferred (24-82 deg), is not, and the published norm stays.
NORM_MAX_TAM_SD_RAD = float(np.sqrt(2.0 * DIP_COUPLING_SD_RAD ** 2 + 4.0 * ESTIMATED_SD_RAD ** 2))


def unaffected_hand_norms(tam: dict[str, FingerTAM], session_id: int, side: str | None = None
                          ) -> dict[str, TamNorm]:
    """Normals from the TAMs measured on the patient's unaffected hand (``side``) in session ``session_id``.

    A finger's TAM becomes its normal when it was graded (full flexion and extension were asked for) and
    its SD is at most :data:`NORM_MAX_TAM_SD_RAD` (unknown SDs pass): a TAM is always an estimate through
    its DIPs, but the affected hand's DIPs come from the same coupling, so the ratio compares like with
    like. Other fingers are left out and so get the published norm. The source reads "the unaffected
    right hand, session 12" (without ``side``: "unaffected hand, session 12").
    """
    source = (f"the unaffected {side} hand, session {int(session_id)}" if side
              else f"unaffected hand, session {int(session_id)}")
    return {f: TamNorm(float(t.tam_rad), source) for f, t in tam.items()
            if t.graded and np.isfinite(t.tam_rad) and t.tam_rad > 0.0
            and not float(t.sd_rad) > NORM_MAX_TAM_SD_RAD}
