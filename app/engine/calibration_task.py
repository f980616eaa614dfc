"""The calibration wizard's work in the worker thread: capture the session, follow its steps, calibrate.

A thin adapter: the steps are followed live by :class:`glove.calibration.wizard_steps.WizardSteps` (Qt-free,
beside the rest of calibration; its docstring says what each step is and when it counts), this task feeds it
each chunk in SI units and publishes its progress in ``status.progress``.

At the end the whole recording goes to :func:`glove.calibration_session.calibrate_session`, the final still to
the pipeline's reference-pose check (:func:`reference_verdict`), and a calibration without hard failures is
stored for the glove. Each problem's step comes from its code (:class:`glove.calibration.problems.ProblemCode`),
never from its words. Verdicts are in plain words for the patient: a sensor is named by where it sits on the
hand ("your thumb and all four fingers"), never by the model's segment names, in the window's language
(:func:`assessment.translations.translate`, context ``calibration``; the sensors' own fit problems, from
:mod:`glove.calibration`, through their marked templates, :func:`assessment.translations.translate_message`).
"""

from __future__ import annotations

import numpy as np

from app.engine.chunks import FrameChunk
from app.engine.events import CalibrationDone, CalibrationStepBegan, EngineEvent
from app.engine.status import EngineStatus
from app.engine.tasks import EngineTask
from assessment.session import CALIBRATION_KIND
from assessment.storage import Database
from assessment.translations import QT_TRANSLATE_NOOP, number, translate, translate_message
from glove.calibration.problems import STEPS, CalibrationError, CalibrationProblem, ProblemCode
from glove.calibration.session import calibrate_session
from glove.calibration.wizard_steps import WizardSteps
from glove.hand_model.hand import Hand, default_hand
from glove.hand_model.joints import SEGMENT_BONE_WORDS
from glove.hardware.device import GloveInfo
from glove.pipeline import Pipeline, PipelineError

NOT_HELD_AT_END = QT_TRANSLATE_NOOP("calibration", "the hand was not held flat and still long enough at the end")


class CalibrationTask(EngineTask):
    """Captures a calibration session and reports each step's progress in ``status.progress``."""

    name = "calibration"

    def __init__(self, db_path, hand: Hand | None = None):
        self.db_path = db_path
        self.hand = hand or default_hand()
        self.chunks: list[FrameChunk] = []
        self.glove: GloveInfo | None = None
        self.steps: WizardSteps | None = None
        self._status: EngineStatus | None = None

    @property
    def step(self) -> int:
        return 0 if self.steps is None else self.steps.step

    @property
    def reference_start(self) -> int:
        return 0 if self.steps is None else self.steps.reference_start

    def begin(self, glove: GloveInfo, pipeline: Pipeline, status: EngineStatus) -> list[EngineEvent]:
        self.glove, self._status = glove, status
        self.steps = WizardSteps(glove.rate_hz, glove.sensor_segments.index("palm"))
        self._publish()
        return [CalibrationStepBegan(STEPS[0], 0)]

    # --- live progress ---------------------------------------------------------------------------------

    def frames(self, chunk: FrameChunk, out, t0_us: int) -> list[EngineEvent]:
        self.chunks.append(chunk)
        begun = self.steps.feed(*self.glove.to_si(chunk.raw_gyr, chunk.raw_acc, chunk.raw_mag))
        self.done = self.steps.done
        self._publish()
        return [CalibrationStepBegan(STEPS[i], i) for i in begun]

    def _publish(self) -> None:
        self._status.update_progress(calibration_step=self.steps.step, calibration_progress=tuple(self.steps.progress),
                                     poses_found=self.steps.poses_found)

    # --- the result ------------------------------------------------------------------------------------

    def end(self, reason: str) -> list[EngineEvent]:
        if self.glove is None or not self.chunks:
            problem = CalibrationProblem(ProblemCode.NO_DATA, translate("calibration", "no data came from the glove"))
            return [CalibrationDone(ok=False, stored=False, problems=(problem.text,), reason=reason)]
        from glove.files.recording import Recording

        c = self.chunks
        rec = Recording(glove=self.glove, source="calibration wizard",
                        device_timestamp_us=np.concatenate([x.device_timestamp_us for x in c]),
                        seq=np.concatenate([x.seq for x in c]), raw_gyr=np.concatenate([x.raw_gyr for x in c]),
                        raw_acc=np.concatenate([x.raw_acc for x in c]), raw_mag=np.concatenate([x.raw_mag for x in c]),
                        imu_status=np.concatenate([x.imu_status for x in c]))
        verdicts: dict[str, list[str]] = {s: [] for s in STEPS}
        unfinished = tuple(STEPS[i] for i in range(len(STEPS)) if self.steps.progress[i] < 1.0)
        try:
            report = calibrate_session(rec)
        except CalibrationError as exc:
            verdicts[exc.problem.code.step].append(plain_calibration_problem(exc.problem))
            return [CalibrationDone(ok=False, stored=False, verdicts=verdicts, unfinished=unfinished, reason=reason)]
        for problem in report.issues:
            verdicts[problem.code.step].append(plain_calibration_problem(problem))
        for problem in self._reference_problems(rec, report.calibration):
            verdicts[problem.code.step].append(problem.text)
        hard = bool(verdicts["still"] or verdicts["poses"])
        stored, cal_id = False, None
        if not hard:
            with Database.open(self.db_path) as db:
                glove_id = db.register_glove(self.glove)
                cal_id = db.add_calibration(glove_id, CALIBRATION_KIND, report.calibration.to_dict())
                stored = True
        ok = not any(verdicts.values())
        return [CalibrationDone(ok=ok, stored=stored, verdicts=verdicts, unfinished=unfinished, reason=reason,
                                calibration_id=cal_id)]

    def _reference_problems(self, rec, calibration) -> list[CalibrationProblem]:
        return reference_verdict(rec, self.hand, calibration, self.reference_start if self.step >= 3 else None)


# --- plain words for the patient ----------------------------------------------------------------------------

_DIGIT_WORDS = {"thumb": QT_TRANSLATE_NOOP("calibration", "your thumb"),
                "index": QT_TRANSLATE_NOOP("calibration", "your index finger"),
                "middle": QT_TRANSLATE_NOOP("calibration", "your middle finger"),
                "ring": QT_TRANSLATE_NOOP("calibration", "your ring finger"),
                "little": QT_TRANSLATE_NOOP("calibration", "your little finger")}


def hand_parts(segments) -> str:
    """Where on the hand sensors sit, in plain words: ``("thumb_proximal", "index_middle")`` -> "your thumb and
    your index finger"; the palm is "the back of your hand"."""
    digits = []
    for seg in segments:
        digit = "palm" if seg == "palm" else seg.split("_", 1)[0]
        if digit not in digits:
            digits.append(digit)
    words = [translate("calibration", "the back of your hand") if d == "palm"
             else translate("calibration", _DIGIT_WORDS[d]) if d in _DIGIT_WORDS else d for d in digits]
    fingers = [d for d in digits if d in _DIGIT_WORDS and d != "thumb"]
    if len(fingers) == 4:  # "your index finger, your middle finger, ..." reads long: say it once
        words = [w for d, w in zip(digits, words) if d not in fingers]
        words.append(translate("calibration", "all four fingers"))
    if len(words) <= 1:
        return "".join(words)
    return ", ".join(words[:-1]) + translate("calibration", " and ") + words[-1]


def plain_calibration_problem(problem: CalibrationProblem) -> str:
    """A problem of :func:`glove.calibration_session.calibrate_session` ("index finger, middle bone
    magnetometer: ...") with the sensor named by where it sits on the hand, as one sentence: "The sensor on
    your index finger (middle bone): ..."."""
    if not problem.segment:
        return sentence(translate_message(problem.text))
    _, sep, rest = problem.text.partition(": ")
    if not sep:
        return sentence(translate_message(problem.text))
    # Which bone, beside the finger ("index finger, middle bone" -> "middle bone"), in the window's language.
    bone = SEGMENT_BONE_WORDS.get(problem.segment.partition("_")[2], "")
    part = hand_parts([problem.segment]) + (f" ({translate('glove', bone)})" if bone else "")
    return sentence(translate("calibration", "the sensor on {part}: {problem}").format(
        part=part, problem=translate_message(rest)))


def sentence(text: str) -> str:
    """``text`` as one sentence: a capital first letter and one final full stop (none added after ``?``,
    ``!`` or ``…``), so that sentences joined by :func:`sentences` read "... degrees. Keep ...", never
    "degrees).;"."""
    text = text.strip()
    if not text:
        return text
    text = text[0].upper() + text[1:]
    return text if text[-1] in ".?!…" else text + "."


def sentences(texts) -> str:
    """Several problems as sentences in a row (:func:`sentence` each, a space between)."""
    return " ".join(sentence(t) for t in texts if t.strip())


def reference_problems(quality, segments) -> list[str]:
    """The reference pose's verdict (:class:`glove.alignment.AlignmentQuality`) in plain words for the patient,
    from the same figures and thresholds as :func:`glove.alignment.reference_alignment`."""
    from glove.pipeline.alignment import (
        MAX_PALM_TILT_DEG,
        MAX_REFERENCE_SPREAD_DEG,
        MAX_SEGMENT_TILT_DEG,
        MIN_REFERENCE_S,
    )

    segs = tuple(segments)
    out = []
    if quality.duration_s < MIN_REFERENCE_S:
        out.append(translate("calibration", "Hold your hand still for longer (you held it {held} s; {needed} s are "
                                            "needed).").format(held=number(f"{quality.duration_s:.1f}"),
                                                               needed=f"{MIN_REFERENCE_S:.0f}"))
    moving = [segs[i] for i in np.flatnonzero(np.asarray(quality.spread_deg) > MAX_REFERENCE_SPREAD_DEG)]
    if moving:
        out.append(translate("calibration", "Keep your hand still: {parts} moved.").format(parts=hand_parts(moving)))
    if quality.palm_tilt_deg > MAX_PALM_TILT_DEG:
        out.append(translate("calibration", "Lay your hand flat on the table: the back of your hand was tilted "
                                            "{degrees} degrees.").format(degrees=f"{quality.palm_tilt_deg:.0f}"))
    bent = [segs[i] for i in np.flatnonzero(np.asarray(quality.segment_tilt_deg) > MAX_SEGMENT_TILT_DEG)]
    if bent:
        one = len(set(s.split("_", 1)[0] for s in bent)) == 1
        out.append((translate("calibration", "Straighten your fingers and lay them flat: {parts} was bent.") if one
                    else translate("calibration", "Straighten your fingers and lay them flat: {parts} were bent."))
                   .format(parts=hand_parts(bent)))
    return out


def reference_verdict(rec, hand: Hand, calibration, start_frame: int | None) -> list[CalibrationProblem]:
    """The reference-pose verdict of :mod:`glove.alignment` on the wizard's final still step: its problems,
    each with its code and its plain words.

    The pipeline is fed from ``start_frame``, where the final flat-and-still step began, so that it judges
    that pose as a session's pipeline would judge the pose at its start (its orientation filter starts there
    from the accelerometer and magnetometer). ``None``: the wizard never reached that step.
    """
    not_held = [CalibrationProblem(ProblemCode.REFERENCE_NOT_HELD, translate("calibration", NOT_HELD_AT_END))]
    if start_frame is None:
        return not_held
    s = slice(int(start_frame), None)
    p = Pipeline(rec.glove, hand, calibration)
    try:
        p.feed(rec.raw_gyr[s], rec.raw_acc[s], rec.raw_mag[s], rec.imu_status[s], rec.device_timestamp_us[s])
        p.end_of_stream()  # the wizard stops while the hand is still held flat
    except PipelineError as exc:
        return [CalibrationProblem(ProblemCode.REFERENCE_NOT_HELD, translate_message(str(exc)))]
    if not p.aligned:
        return not_held
    return [CalibrationProblem(ProblemCode.REFERENCE_POSE, text)
            for text in reference_problems(p.alignment.quality, rec.glove.sensor_segments)]
