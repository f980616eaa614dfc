"""The protocol runner: a state machine driven by the sample stream's own time.

Fed joint angles chunk by chunk (:meth:`ProtocolRunner.feed`), it walks through the protocol's steps on the
samples' time stamps, never the wall clock, so a live session, a replay and a simulation give the same cues
at the same times, whatever the chunk sizes. It returns events (:mod:`.events`) as they happen:

- a :class:`~.events.Cue` at the start of every step: calibrate, settle, then per repetition go, hold,
  release, rest;
- at the end of calibration, :class:`~.events.Calibrated` if the hand was still (peak RMS joint speed,
  low-passed at :data:`CALIBRATION_CUTOFF_HZ`, below the protocol's ``max_speed``), else
  :class:`~.events.CalibrationRestarted` and the step again, up to ``max_attempts`` (then
  :class:`~.events.CalibrationFailed`);
- :class:`~.events.RepetitionSegmented` for repetition k once its window has closed: the window runs from
  ``PRE_CUE_S`` before its "go" (the rest that sets the noise level) to ``PRE_CUE_S`` before the next "go"
  (or the end of the protocol); the segmentation and metrics are
  :func:`~assessment.metrics.analyse_repetition`'s (onset threshold documented in
  :mod:`assessment.metrics.timing`);
- :class:`~.events.ProtocolFinished` with the success rate, TAM and active ranges, read from the held
  postures of the repetitions in which a movement was made (:meth:`ProtocolRunner.feed` takes per-frame
  SDs of the angles, which they carry).

The patient may pause (:meth:`ProtocolRunner.pause`, :meth:`ProtocolRunner.resume`): from the first sample
at or after the pause time the runner's clock stands still (:class:`~.events.Paused`), until the first sample
at or after the resume time (:class:`~.events.Resumed`). A repetition whose movement the pause cut short (in
its go, hold or release step) is abandoned and given again; one paused in its rest is measured up to the
pause. After the pause come the settle step and the next "go" (or the calibration again, if it was paused).
The samples of the pause are not timed and enter no measurement; the recording keeps them, marked by the two
events. A pause is applied at a sample's time, so the events do not depend on how the stream was chunked.

An event due at time T is emitted when the first sample at or after T arrives, and uses only the samples
before T. :attr:`ProtocolRunner.next_due_s` says when the next one is due, so a simulated patient can be
advanced exactly up to each cue and then follow it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assessment.metrics import analyse_repetition, success_rate
from assessment.metrics.range_of_motion import TamNorm, range_from_postures, tam_from_ranges
from assessment.metrics.speed import angular_velocity, movement_speed
from assessment.protocols.definitions import SET_REST_TEXT, Protocol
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
from glove.hand_model.joints import JOINT_NAMES

PRE_CUE_S = 0.5  # rest before each "go" kept in its repetition's window (the noise baseline)
# Low-pass corner of the speed the calibration's stillness is judged on, Hz. A hand that moves during the
# calibration moves its posture (below 2 Hz); at the 6 Hz of segmentation, 1° of frame noise on 20 joints
# alone would exceed the 15°/s limit and no glove with that noise could ever calibrate.
CALIBRATION_CUTOFF_HZ = 2.0


@dataclass(frozen=True)
class _Step:
    name: str  # calibrate, settle, go, hold, release, rest, done
    start_s: float
    end_s: float
    repetition: int = -1


class ProtocolRunner:
    """Runs one protocol over a stream of joint angles.

    Parameters
    ----------
    protocol
        The protocol (:func:`~assessment.protocols.load_protocol`).
    joint_names
        Column names of the angles that will be fed (the 20 model joints by default).
    tam_norms
        ``{finger: TamNorm}`` normal TAM per finger, e.g. the patient's unaffected hand
        (:func:`~assessment.metrics.range_of_motion.unaffected_hand_norms`); fingers left out (or ``None``)
        get the published 260°.
    """

    def __init__(self, protocol: Protocol, joint_names=JOINT_NAMES, tam_norms: dict[str, TamNorm] | None = None):
        self.protocol = protocol
        self.joint_names = tuple(joint_names)
        missing = [j for j in protocol.joints if j not in self.joint_names]
        if missing:
            raise ValueError(f"protocol {protocol.name} needs joints the stream lacks: {missing}")
        self._tasks = {g: protocol.task(g) for g in set(protocol.gestures)}
        self.results = []
        self.finished = False
        self.calibration_attempts = 0
        self._t = np.zeros(0)
        self._a = np.zeros((0, len(self.joint_names)))
        self._sd = np.zeros((0, len(self.joint_names)))
        self._step: _Step | None = None
        self._go_s: list[float] = []
        self._segmented = 0
        self.tam_norms = dict(tam_norms or {})
        self._t_last = -np.inf  # the last sample fed (a pause keeps none of its samples)
        self._controls: list[tuple[float, str]] = []  # pauses and resumptions asked for, not yet applied
        self._paused_step: _Step | None = None  # the step a pause stopped, while it lasts
        self._paused_at_s = np.nan

    # --- public state --------------------------------------------------------------------------------

    @property
    def step(self) -> str:
        """The current step (``''`` before the first sample, ``done`` or ``failed`` at the end)."""
        return "" if self._step is None else self._step.name

    @property
    def paused(self) -> bool:
        """Whether a pause is on (its clock stands still)."""
        return self._paused_step is not None

    @property
    def next_due_s(self) -> float:
        """Time of the next step change or event, s on the stream's clock (``inf`` when finished)."""
        if self._step is None:
            return -np.inf
        if self.finished or self.paused:
            return np.inf
        return min(self._step.end_s, self._segment_due_s())

    # --- pausing -------------------------------------------------------------------------------------

    def pause(self, t_s: float) -> None:
        """Pause from the first sample at or after ``t_s`` (s, the stream's clock); :meth:`feed` then returns
        the :class:`~.events.Paused` event. Nothing happens when a pause is already on, or at the end."""
        self._controls.append((float(t_s), "pause"))

    def resume(self, t_s: float) -> None:
        """Go on from the first sample at or after ``t_s``; :meth:`feed` then returns
        :class:`~.events.Resumed` and the next step's cue."""
        self._controls.append((float(t_s), "resume"))

    def _pause(self, t_s: float) -> list[Event]:
        if self.paused or self.finished or self._step is None:
            return []
        step, events, abandoned = self._step, [], -1
        k = self._segmented
        if k < len(self._go_s):  # repetition k's window is open
            if step.name in ("go", "hold", "release"):
                # Its movement was cut short: it is given again after the pause, and measured then.
                abandoned = k
                self._go_s.pop()
            else:
                events.append(self._segment(k, t_s))  # its movement is over: measured up to the pause
        self._paused_step, self._paused_at_s = step, float(t_s)
        events.append(Paused(t_s=float(t_s), step=step.name, repetition=step.repetition,
                             abandoned_repetition=abandoned))
        return events

    def _resume(self, t_s: float) -> list[Event]:
        if not self.paused or self.finished:
            return []
        step, self._paused_step = self._paused_step, None
        events: list[Event] = [Resumed(t_s=float(t_s), paused_s=float(t_s) - self._paused_at_s)]
        # Every repetition window is closed (measured or abandoned at the pause): what comes next is
        # measured on samples after the pause only.
        n = len(self.joint_names)
        self._t, self._a, self._sd = np.zeros(0), np.zeros((0, n)), np.zeros((0, n))
        if step.name == "calibrate":
            events.append(self._enter(_Step("calibrate", t_s, t_s + self.protocol.calibration.duration_s)))
        elif len(self._go_s) >= self.protocol.reps:
            events.append(self._finished(t_s, complete=True))  # paused in the last rest: nothing is left
        else:
            events.append(self._enter(_Step("settle", t_s, t_s + self.protocol.settle_s)))
        return events

    # --- feeding -------------------------------------------------------------------------------------

    def feed(self, t_s, angles_rad, sd_rad=None) -> list[Event]:
        """Feed samples ``t_s`` (N,) s, ``angles_rad`` (N, J) rad; returns the events now due, in time order.

        ``sd_rad`` (N, J) rad is the per-frame SD of the angles (``None``: unknown, the results' SDs are
        ``nan``).
        """
        t = np.asarray(t_s, dtype=float).reshape(-1)
        a = np.asarray(angles_rad, dtype=float).reshape(t.size, len(self.joint_names))
        sd = np.full(a.shape, np.nan) if sd_rad is None else np.asarray(sd_rad, dtype=float).reshape(a.shape)
        if self.finished or t.size == 0:
            return []
        if t[0] <= self._t_last:
            raise ValueError("sample times must increase from chunk to chunk")
        events: list[Event] = []
        if self._step is None:
            events.append(self._enter(_Step("calibrate", float(t[0]),
                                            float(t[0]) + self.protocol.calibration.duration_s)))
        # A pause or resumption takes effect at the first sample at or after its time: the samples before it
        # are taken as they would have been without it, whatever the chunks.
        start = 0
        while self._controls and not self.finished:
            at_s, what = self._controls[0]
            i = start + int(np.searchsorted(t[start:], at_s, side="left"))
            if i >= t.size:
                break
            events += self._take(t[start:i], a[start:i], sd[start:i])
            self._controls.pop(0)
            if not self.finished:
                events += self._pause(float(t[i])) if what == "pause" else self._resume(float(t[i]))
            start = i
        events += self._take(t[start:], a[start:], sd[start:])
        self._forget()
        return events

    def _take(self, t: np.ndarray, a: np.ndarray, sd: np.ndarray) -> list[Event]:
        """Samples in time order: buffered and timed, unless a pause is on (then only noted)."""
        if t.size == 0 or self.finished:
            return []
        self._t_last = float(t[-1])
        if self.paused:
            return []
        self._t = np.concatenate((self._t, t))
        self._a = np.concatenate((self._a, a))
        self._sd = np.concatenate((self._sd, sd))
        events: list[Event] = []
        while not self.finished and self._t[-1] >= self.next_due_s:
            events += self._advance()
        return events

    def finish(self) -> list[Event]:
        """The stream ended: measure what was given and close the protocol (``complete`` if it had ended)."""
        if self.finished:
            return []
        t_end = self._t_last if np.isfinite(self._t_last) else 0.0
        events: list[Event] = []
        while self._segmented < len(self._go_s):
            events.append(self._segment(self._segmented, t_end + 1e-9))
        events.append(self._finished(t_end, complete=False))
        return events

    # --- the state machine ---------------------------------------------------------------------------

    def _segment_due_s(self) -> float:
        k = self._segmented
        if k >= len(self._go_s):
            return np.inf
        if k + 1 < self.protocol.reps:
            return self._go_s[k] + self.protocol.timing.repetition_s - PRE_CUE_S
        return self._go_s[k] + self.protocol.timing.repetition_s  # the last one: at the end

    def _advance(self) -> list[Event]:
        """Handle the earliest due thing: a repetition window closing, or the current step ending."""
        due_segment = self._segment_due_s()
        if due_segment <= self._step.end_s:
            return [self._segment(self._segmented, due_segment)]
        step, end = self._step, self._step.end_s
        p, tm = self.protocol, self.protocol.timing
        if step.name == "calibrate":
            return self._end_calibration(step)
        if step.name == "settle":
            return [self._go(len(self._go_s), end)]  # the first repetition, or the next one after a pause
        if step.name == "go":
            return [self._enter(_Step("hold", end, end + tm.hold_s, step.repetition))]
        if step.name == "hold":
            return [self._enter(_Step("release", end, end + tm.release_s, step.repetition))]
        if step.name == "release":
            return [self._enter(_Step("rest", end, end + p.rest_after_s(step.repetition), step.repetition))]
        if step.name == "rest":
            if step.repetition + 1 < p.reps:
                return [self._go(step.repetition + 1, end)]
            return [self._finished(end, complete=True)]
        raise AssertionError(f"no transition from step {step.name}")

    def _enter(self, step: _Step) -> Cue:
        self._step = step
        p = self.protocol
        text = {"calibrate": p.calibration.instruction, "settle": p.settle_instruction}.get(step.name)
        gesture = p.gestures[step.repetition] if step.repetition >= 0 else ""
        if text is None and step.name == "rest" and p.ends_a_set(step.repetition):
            text = SET_REST_TEXT.format(next=(step.repetition + 1) // p.set_size + 1, sets=p.sets)
        if text is None:
            text = p.instructions[gesture] if step.name == "go" else p.instructions[step.name]
        release_due = step.start_s + p.timing.move_s + p.timing.hold_s if step.name == "go" else float("nan")
        return Cue(t_s=step.start_s, step=step.name, text=text, until_s=step.end_s, gesture=gesture,
                   repetition=step.repetition, release_due_s=release_due)

    def _go(self, k: int, t_s: float) -> Cue:
        self._go_s.append(t_s)
        return self._enter(_Step("go", t_s, t_s + self.protocol.timing.move_s, k))

    def _end_calibration(self, step: _Step) -> list[Event]:
        cal = self.protocol.calibration
        self.calibration_attempts += 1
        sel = (self._t >= step.start_s) & (self._t < step.end_s)
        t, a = self._t[sel], self._a[sel]
        peak = float(np.max(movement_speed(angular_velocity(t, a, CALIBRATION_CUTOFF_HZ)))) if t.size >= 3 else np.inf
        end = step.end_s
        if peak <= cal.max_speed_rad_s:
            calibrated = Calibrated(t_s=end, reference_rad=tuple(np.mean(a, axis=0)),
                                    attempts=self.calibration_attempts)
            return [calibrated, self._enter(_Step("settle", end, end + self.protocol.settle_s))]
        if self.calibration_attempts >= cal.max_attempts:
            self.finished = True
            self._step = _Step("failed", end, end)
            return [CalibrationFailed(t_s=end, attempts=self.calibration_attempts)]
        return [CalibrationRestarted(t_s=end, attempt=self.calibration_attempts + 1, max_speed_rad_s=peak),
                self._enter(_Step("calibrate", end, end + cal.duration_s))]

    def _segment(self, k: int, window_end_s: float) -> RepetitionSegmented:
        go = self._go_s[k]
        sel = (self._t >= go - PRE_CUE_S) & (self._t < window_end_s)
        gesture = self.protocol.gestures[k]
        tm = self.protocol.timing
        sd = self._sd[sel]
        result = analyse_repetition(self._t[sel], self._a[sel], go, self._tasks[gesture], k, self.joint_names,
                                    sd_rad=None if np.all(np.isnan(sd)) else sd,
                                    release_cue_s=go + tm.move_s + tm.hold_s)
        self.results.append(result)
        self._segmented += 1
        return RepetitionSegmented(t_s=float(window_end_s), result=result)

    def _finished(self, t_s: float, complete: bool) -> ProtocolFinished:
        self.finished = True
        self._step = _Step("done", t_s, t_s)
        measured = [r for r in self.results if r.measured]
        rate = success_rate(r.success for r in measured)
        tam, arom, arom_sd, arom_est = {}, {}, {}, {}
        p = self.protocol
        holds = [r for r in measured if r.hold_posture_rad]
        if holds:
            # The active range of every joint: between the held postures (and the rests, when the protocol asks
            # for no active extension, so that a fist-only session still has an arc).
            postures = [r.hold_posture_rad for r in holds]
            sds = [r.hold_posture_sd_rad for r in holds]
            if not p.tam_extension:
                postures += [r.rest_posture_rad for r in holds if r.rest_posture_rad]
                sds += [r.rest_posture_sd_rad for r in holds if r.rest_posture_rad]
            ranges = range_from_postures(postures, postures, self.joint_names, sds, sds)
            arom = {n: r.arom_rad for n, r in ranges.items()}
            arom_sd = {n: r.arom_sd_rad for n, r in ranges.items()}
            arom_est = {n: r.estimated for n, r in ranges.items()}
        flexed = [r for r in holds if r.gesture in p.tam_flexion]
        extended = ([r for r in holds if r.gesture in p.tam_extension] if p.tam_extension
                    else [r for r in flexed if r.rest_posture_rad])
        if flexed and extended:
            ext_post = [r.hold_posture_rad if p.tam_extension else r.rest_posture_rad for r in extended]
            ext_sd = [r.hold_posture_sd_rad if p.tam_extension else r.rest_posture_sd_rad for r in extended]
            ranges = range_from_postures([r.hold_posture_rad for r in flexed], ext_post, self.joint_names,
                                         [r.hold_posture_sd_rad for r in flexed], ext_sd)
            tam = tam_from_ranges(ranges, self.tam_norms, graded=p.tam_graded)
        return ProtocolFinished(t_s=float(t_s), complete=complete, success=rate, tam=tam, arom_rad=arom,
                                arom_sd_rad=arom_sd, arom_estimated=arom_est,
                                no_movement=len(self.results) - len(measured))

    # --- bookkeeping ---------------------------------------------------------------------------------

    def _forget(self) -> None:
        """Drop samples no pending window or check needs (a session's memory stays bounded)."""
        keep_from = self._step.start_s if self._step is not None else -np.inf
        if self._segmented < len(self._go_s):
            keep_from = min(keep_from, self._go_s[self._segmented] - PRE_CUE_S)
        elif self._step is not None and self._step.name in ("rest", "settle"):
            keep_from = min(keep_from, self._step.end_s - PRE_CUE_S)  # the next window's baseline
        cut = int(np.searchsorted(self._t, keep_from - 0.05))
        if cut > 0:
            self._t, self._a, self._sd = self._t[cut:], self._a[cut:], self._sd[cut:]
