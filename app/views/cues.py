"""Plain words for the protocol runner's cues, and the end-of-session feedback: honest, and encouraging."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

from app.i18n import number

# The words are marked here and translated where they are shown (QCoreApplication.translate, context "cues").
translate = QCoreApplication.translate

GESTURE_WORDS = {
    "fist_clench": QT_TRANSLATE_NOOP("cues", "make a fist"),
    "index_point": QT_TRANSLATE_NOOP("cues", "point your index finger"),
    "open_hand": QT_TRANSLATE_NOOP("cues", "open your hand wide"),
    "pinch": QT_TRANSLATE_NOOP("cues", "pinch thumb and index"),
    "thumbs_up": QT_TRANSLATE_NOOP("cues", "thumbs up"),
}

# step -> (shape, headline); the shape is a second cue beside the words, never the only one.
STEP_HEADLINES = {
    "calibrate": ("■", QT_TRANSLATE_NOOP("cues", "Hand flat and still")),
    "settle": ("○", QT_TRANSLATE_NOOP("cues", "Relax")),
    "go": ("▶", QT_TRANSLATE_NOOP("cues", "Go: {gesture}")),
    "hold": ("■", QT_TRANSLATE_NOOP("cues", "Hold")),
    "release": ("○", QT_TRANSLATE_NOOP("cues", "Relax")),
    "rest": ("○", QT_TRANSLATE_NOOP("cues", "Rest")),
}

SOUNDED_STEPS = ("go", "hold", "release")


def headline(step: str, gesture: str = "") -> tuple[str, str]:
    """The shape and plain-words headline of a cue's step, with the gesture (if any) in words, translated."""
    shape, text = STEP_HEADLINES.get(step, ("", step.capitalize()))
    words = GESTURE_WORDS.get(gesture)
    words = translate("cues", words) if words else gesture.replace("_", " ")
    return shape, translate("cues", text).format(gesture=words)


def _mean(values) -> float | None:
    v = [x for x in values if x is not None and np.isfinite(x)]
    return float(np.mean(v)) if v else None


def _attainment_line(mean: float, reps: list[dict]) -> str:
    """How far the hand went on average, said as what it is: a reading of the glove, "about" so much; and when
    a repetition's attainment is an estimate (its SD above the documented threshold, ``attainment_estimated``;
    ``docs/metrics.md``), said as one in words, with its spread, never by colour alone."""
    line = translate("cues", "On average you moved about {percent} % of the way to the target posture").format(
        percent=number(min(mean, 1.5) * 100, 0))
    measured = [r for r in reps if r.get("attainment") is not None and np.isfinite(r["attainment"])]
    if any(r.get("attainment_estimated") for r in measured):
        sds = [r["attainment_sd"] for r in measured if r.get("attainment_sd") is not None]
        # The repetitions share the glove's errors (the same joints guessed the same way), so the spread of
        # the average is that of one repetition (RMS of their SDs), not divided by the square root of their count.
        if sds:
            line += translate("cues", " (an estimate, give or take {percent} %: the glove cannot see every joint of "
                              "your fingers)").format(percent=number(100 * np.sqrt(np.mean(np.square(sds))), 0))
        else:
            line += translate("cues", " (an estimate: the glove cannot see every joint of your fingers)")
    return line + "."


def summary_lines(summary: dict) -> list[str]:
    """The end summary for the patient, in short plain sentences."""
    reps = summary.get("repetitions", [])
    planned = int(summary.get("reps_planned", len(reps)))
    n, ok = len(reps), sum(1 for r in reps if r.get("success"))
    lines = []
    if summary.get("failure"):
        lines.append(translate("cues", "The session could not be saved completely: {reason}").format(
            reason=summary["failure"]))
    if summary.get("complete"):
        lines.append(translate("cues", "Well done: you finished all {n} repetitions.").format(n=planned))
    elif n:
        lines.append(translate("cues", "The session stopped after {n} of {planned} repetitions. What you did is "
                               "saved.").format(n=n, planned=planned))
    else:
        lines.append(translate("cues", "The session stopped before the first repetition was measured."))
    if n:
        if ok == n:
            lines.append(translate("cues", "You reached the target every time ({ok} of {n}).").format(ok=ok, n=n))
        elif ok:
            lines.append(translate("cues", "You reached the target in {ok} of {n} repetitions.").format(ok=ok, n=n))
        else:
            lines.append(translate("cues", "The target was not reached this time (0 of {n}). Every attempt trains "
                                   "your hand.").format(n=n))
        attain = _mean(r.get("attainment") for r in reps)
        if attain is not None:
            lines.append(_attainment_line(attain, reps))
        reaction = _mean(r.get("reaction_time_s") for r in reps)
        if reaction is not None:
            lines.append(translate("cues", "You started moving {seconds} s after “Go”, on average.").format(
                seconds=number(reaction, 1)))
        missed = sum(1 for r in reps if not r.get("detected"))
        # Singular and plural by hand: English, German and Spanish all have just these two forms.
        if missed == 1:
            lines.append(translate("cues", "No movement was seen in 1 repetition."))
        elif missed:
            lines.append(translate("cues", "No movement was seen in {n} repetitions.").format(n=missed))
    tam = {f: v for f, v in (summary.get("tam_percent") or {}).items() if np.isfinite(v)}
    if tam and summary.get("protocol") in ("fist_clench", "range_of_motion"):
        line = translate("cues", "Your fingers bent to about {percent} % of a typical full range").format(
            percent=number(np.mean(list(tam.values())), 0))
        sds = [v for f, v in (summary.get("tam_percent_sd") or {}).items() if f in tam and np.isfinite(v)]
        if summary.get("tam_estimated") and sds:
            # An estimate is said as one, with its spread: the glove does not measure the finger tips.
            line += translate("cues", " (an estimate, give or take {percent} %: the glove cannot see your finger "
                              "tips)").format(percent=number(np.mean(sds), 0))
        lines.append(line + ".")
    lines.append(translate("cues", "Your therapist can see the details under Progress."))
    return lines
