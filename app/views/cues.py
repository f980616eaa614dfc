"""Plain words for the protocol runner's cues, and the end-of-session feedback: honest, and encouraging."""

from __future__ import annotations

import numpy as np

GESTURE_WORDS = {
    "fist_clench": "make a fist",
    "index_point": "point your index finger",
    "open_hand": "open your hand wide",
    "pinch": "pinch thumb and index",
    "thumbs_up": "thumbs up",
}

# step -> (shape, headline); the shape is a second cue beside the words, never the only one.
STEP_HEADLINES = {
    "calibrate": ("■", "Hand flat and still"),
    "settle": ("○", "Relax"),
    "go": ("▶", "Go: {gesture}"),
    "hold": ("■", "Hold"),
    "release": ("○", "Relax"),
    "rest": ("○", "Rest"),
}

SOUNDED_STEPS = ("go", "hold", "release")


def headline(step: str, gesture: str = "") -> tuple[str, str]:
    """The shape and plain-words headline of a cue's step, with the gesture (if any) in words."""
    shape, text = STEP_HEADLINES.get(step, ("", step.capitalize()))
    return shape, text.format(gesture=GESTURE_WORDS.get(gesture, gesture.replace("_", " ")))


def _mean(values) -> float | None:
    v = [x for x in values if x is not None and np.isfinite(x)]
    return float(np.mean(v)) if v else None


def _attainment_line(mean: float, reps: list[dict]) -> str:
    """How far the hand went on average, said as what it is: a reading of the glove, "about" so much; and when
    a repetition's attainment is an estimate (its SD above the documented threshold, ``attainment_estimated``;
    ``docs/metrics.md``), said as one in words, with its spread, never by colour alone."""
    line = f"On average you moved about {min(mean, 1.5) * 100:.0f} % of the way to the target posture"
    measured = [r for r in reps if r.get("attainment") is not None and np.isfinite(r["attainment"])]
    if any(r.get("attainment_estimated") for r in measured):
        sds = [r["attainment_sd"] for r in measured if r.get("attainment_sd") is not None]
        # The repetitions share the glove's errors (the same joints guessed the same way), so the spread of
        # the average is that of one repetition (RMS of their SDs), not divided by the square root of their count.
        spread = f", give or take {100 * np.sqrt(np.mean(np.square(sds))):.0f} %" if sds else ""
        line += f" (an estimate{spread}: the glove cannot see every joint of your fingers)"
    return line + "."


def summary_lines(summary: dict) -> list[str]:
    """The end summary for the patient, in short plain sentences."""
    reps = summary.get("repetitions", [])
    planned = int(summary.get("reps_planned", len(reps)))
    n, ok = len(reps), sum(1 for r in reps if r.get("success"))
    lines = []
    if summary.get("failure"):
        lines.append("The session could not be saved completely: " + summary["failure"])
    if summary.get("complete"):
        lines.append(f"Well done: you finished all {planned} repetitions.")
    elif n:
        lines.append(f"The session stopped after {n} of {planned} repetitions. What you did is saved.")
    else:
        lines.append("The session stopped before the first repetition was measured.")
    if n:
        if ok == n:
            lines.append(f"You reached the target every time ({ok} of {n}).")
        elif ok:
            lines.append(f"You reached the target in {ok} of {n} repetitions.")
        else:
            lines.append(f"The target was not reached this time (0 of {n}). Every attempt trains your hand.")
        attain = _mean(r.get("attainment") for r in reps)
        if attain is not None:
            lines.append(_attainment_line(attain, reps))
        reaction = _mean(r.get("reaction_time_s") for r in reps)
        if reaction is not None:
            lines.append(f"You started moving {reaction:.1f} s after “Go”, on average.")
        missed = sum(1 for r in reps if not r.get("detected"))
        if missed:
            lines.append(f"No movement was seen in {missed} repetition{'s' if missed > 1 else ''}.")
    tam = {f: v for f, v in (summary.get("tam_percent") or {}).items() if np.isfinite(v)}
    if tam and summary.get("protocol") in ("fist_clench", "range_of_motion"):
        line = f"Your fingers bent to about {np.mean(list(tam.values())):.0f} % of a typical full range"
        sds = [v for f, v in (summary.get("tam_percent_sd") or {}).items() if f in tam and np.isfinite(v)]
        if summary.get("tam_estimated") and sds:
            # An estimate is said as one, with its spread: the glove does not measure the finger tips.
            line += f" (an estimate, give or take {np.mean(sds):.0f} %: the glove cannot see your finger tips)"
        lines.append(line + ".")
    lines.append("Your therapist can see the details under Progress.")
    return lines
