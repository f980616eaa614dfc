"""A simulated glove on a simulated patient who follows the protocol runner's cues (``sim://`` in a session).

``glove.sources`` plays a *scripted* ``sim://`` motion: the repetitions are fixed before the first frame.
During a guided session the patient must instead answer the runner: start the gesture a reaction time
after the "go" cue, move at the hand's own speed, hold until about the "release" cue, sometimes do the
wrong gesture or only part of it. :class:`CuedSimulatedGlove` is that source. It implements the one source
interface (:class:`glove.sources.base.Source`), plus two calls the session makes:

- :meth:`CuedSimulatedGlove.attach` (the session's :class:`~assessment.protocols.ProtocolRunner`): the
  source sends no frame past the runner's next due event until the runner has seen it, exactly as
  ``ProtocolRunner.next_due_s`` is meant for, so a cue always reaches the patient before the hand has to
  answer it (the stream cannot run ahead of the cues, whatever the playback speed);
- :meth:`CuedSimulatedGlove.notify` (the runner's events): a "go" cue makes the patient plan the
  repetition (:class:`CuedPatient`); the protocol's end ends the stream.

The glove's randomness (errors, noise, bias walk, arm sway, frame losses) is drawn once, for the protocol's
longest duration (:class:`~glove.simulator.simulate.GloveSimulation`), and frames are computed a block at a
time just before they are due, from the patient's plan as it is then. A "go" cue changes the plan only
after the frames already sent (the hand answers a reaction time later), so it just drops the blocks
computed ahead; the frames sent are still those of one simulation of the final cue list (a test holds it
to that, up to a one-count rounding flip where the spline of a block differs from the whole session's by
~1e-14). The work per frame is the same whatever the session's length, and no cue stops the stream: the
longest pause a cue causes is one block's computation (about 10 ms), not a re-simulation of the whole
session (0.3 s for five repetitions, 1.5 s for twenty), during which frames were held back from the
session and lost if it was killed.

:func:`open_protocol_source` is what a session (headless now, the GUI later) calls: a ``sim://`` URL while
a protocol runs gives this source, anything else :func:`glove.sources.open_source`. Query keys of ``sim://``
here extend the one ``sim://`` schema (:func:`glove.simulator.scenario.parse_sim_options`, which checks them
against :mod:`glove.ranges` for both gloves): the scenario's options that apply to a patient (``layout``,
``seed`` the patient, ``glove_seed`` which glove, ``impairment``, ``hand_length_mm``, ``hand_breadth_mm``,
``rate_hz``, ``reference_s``, the magnetic options ``magnetic_disturbance``, ``phone_cm``, ``laptop_cm``,
``magnet_cm``, ``watch``, ``steel_table``, ``moving_sources``, ``frame_drop_rate``, and ``hand``: ``right``,
``left``, or ``unknown`` for a right glove whose hello does not say its side), plus the cue options
``errors`` (fraction of repetitions done wrong: half another gesture, or none, half only 30-60 % of the
way), ``reaction_s`` and ``movement_s`` (the nominal healthy reaction and movement times, slowed by
impairment), and ``speed`` (playback: ``1`` real time, a factor, or ``max``). ``motion``, ``reps`` and
``repetition`` of a scripted ``sim://`` URL are ignored: the protocol decides what is asked.

:func:`simulate_guided_session` is the batch counterpart for benchmarks and training: the same patient,
cued at the times the runner will cue (predicted from the protocol, then checked), simulated once.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field, replace

import numpy as np

from assessment.protocols import Cue, Event, ProtocolFinished, ProtocolRunner
from assessment.protocols.definitions import Protocol
from glove import quaternion as quat
from glove.files.recording import GroundTruth, Recording
from glove.hand_model.joints import JOINT_NAMES
from glove.motion import GESTURES, SimulatedPatient
from glove.protocol import DataFrame
from glove.simulator import SimulationConfig, simulate
from glove.simulator.scenario import CueOptions, GloveOptions, check_options, parse_sim_options, simulation_config
from glove.simulator.simulate import GloveSimulation, simulated_serial
from glove.sources.base import LinkState, Source, SourceError
from glove.sources.recorded import RecordingSource, count_frame, parse_speed, recording_frame

# Fraction of the way an incomplete repetition gets (uniform in this range); a modelling choice.
INCOMPLETE_FRACTION = (0.3, 0.6)
# How long the patient takes to react to the "release" cue, s (healthy; slowed like the reaction to "go").
RELEASE_REACTION_S = 0.3
TAIL_S = 0.5  # frames sent after the protocol's end, s
# The cue-following glove computes frames this many at a time, each block with this many samples of the
# trajectory on either side: the spline's influence falls by ~0.27 per sample, so 24 make a block's spline
# equal to the whole session's to ~1e-14 of the motion.
BLOCK_FRAMES = 50
SPLINE_MARGIN_FRAMES = 24
# Scenario options a protocol decides for a cued patient (what is asked, how often): checked, then ignored.
_IGNORED_KEYS = ("motion", "reps", "repetition")
_LABEL_DTYPE = "<U32"  # gesture and phase names in the ground truth


@dataclass(frozen=True)
class PatientSettings(CueOptions, GloveOptions):
    """A simulated patient wearing a simulated glove (the query keys of a ``sim://`` URL in a session).

    The one ``sim://`` schema extended: the glove, hand and surroundings of
    :class:`~glove.simulator.scenario.GloveOptions`, the cue options of
    :class:`~glove.simulator.scenario.CueOptions` (``errors``, ``reaction_s``, ``movement_s``), and:

    Attributes
    ----------
    glove_seed : which glove (its IMU errors, mounting); serial number ``SIM-<glove_seed>`` (0 here unless
        given; :meth:`from_url` takes the ``seed`` as a scripted ``sim://`` does).
    reference_s : how long the hand lies still in the reference pose, s; None: through the protocol's
        calibration step and a short reaction to the settle cue (a shorter one makes the calibration fail).
    speed : playback speed (``math.inf``: as fast as read).

    The values are checked by :func:`glove.simulator.scenario.check_options`, the one check of ``sim://``
    options (same ranges, same messages as a scripted ``sim://``), raised here as :class:`SourceError`.
    """

    glove_seed: int = 0
    reference_s: float | None = None
    speed: float = 1.0

    def __post_init__(self) -> None:
        try:
            check_options(self)
        except ValueError as exc:
            raise SourceError(str(exc)) from None
        if not self.speed > 0:
            raise SourceError(f"speed must be positive, got {self.speed}")

    @property
    def serial_number(self) -> str:
        return simulated_serial(self.glove_seed)

    @staticmethod
    def from_url(url: str) -> "PatientSettings":
        """The settings of a ``sim://?key=value&...`` URL; :class:`SourceError` names a bad key or value.

        Parsed and checked by :func:`glove.simulator.scenario.parse_sim_options`, as ``open_source`` does, so
        both accept the same URLs; ``motion``, ``reps`` and ``repetition`` are then ignored (the protocol
        decides what is asked).
        """
        from glove.sources.url import split_url

        scheme, target, options = split_url(url)
        if scheme != "sim" or target:
            raise SourceError(f"{url}: not a sim:// URL with options only")
        try:
            speed = parse_speed(options.pop("speed", "1"))
            values = parse_sim_options(options)
        except ValueError as exc:
            raise SourceError(f"{url}: {exc}") from None
        values = {k: v for k, v in values.items() if k not in _IGNORED_KEYS}
        if values.get("glove_seed") is None:
            values["glove_seed"] = values.get("seed", 0)
        return PatientSettings(**values, speed=speed)

    def simulation_config(self, still_until_s: float) -> SimulationConfig:
        return simulation_config(self, still_until_s, serial_number=self.serial_number)


@dataclass(frozen=True)
class Performed:
    """What the patient did for one "go" cue: ``kind`` is ``correct``, ``wrong`` or ``incomplete``."""

    repetition: int
    cue_s: float
    cued: str
    performed: str
    kind: str
    fraction: float = 1.0  # of the way to the target, for an incomplete repetition


class CuedPatient:
    """A :class:`~glove.motion.SimulatedPatient` that answers a runner's cues.

    The hand lies still in the reference pose through the calibration step, relaxes into its rest posture
    when the settle step begins, and for every "go" cue plans a repetition: the cued gesture (or, with
    probability ``errors``, another one or an incomplete one), a reaction time and a movement at the
    hand's own speed, and a hold planned to end about a reaction time after the "release" cue.

    Parameters
    ----------
    protocol : the protocol the cues come from (its calibration and settle durations).
    settings : impairment, seed, error rate, nominal timing.
    """

    def __init__(self, protocol: Protocol, settings: PatientSettings):
        self.protocol = protocol
        self.settings = settings
        settle = protocol.settle_s
        # Still through the calibration step (plus a short reaction to the settle cue); settled before "go".
        reference_s = protocol.calibration.duration_s + min(0.3, 0.1 * settle)
        if settings.reference_s is not None:
            reference_s = settings.reference_s
        transition_s = min(1.5, 0.8 * settle)
        self.patient = SimulatedPatient(settings.impairment, settings.seed, reference_s=reference_s,
                                        transition_s=transition_s)
        self._rng = np.random.default_rng(np.random.SeedSequence(settings.seed, spawn_key=(7001,)))
        self.performed: list[Performed] = []

    @property
    def reference_s(self) -> float:
        return self.patient.reference_s

    def follow(self, cue: Cue) -> Performed | None:
        """Answer a cue; only "go" cues change what the hand does. Returns what it will do, or None."""
        if cue.step != "go":
            return None
        s, p = self.settings, self.patient.profile
        cued = cue.gesture
        kind, gesture, fraction = "correct", cued, 1.0
        if s.errors > 0 and self._rng.random() < s.errors:
            if self._rng.random() < 0.5:
                kind = "wrong"
                gesture = str(self._rng.choice([g for g in GESTURES if g != cued]))
            else:
                kind = "incomplete"
                fraction = float(self._rng.uniform(*INCOMPLETE_FRACTION))
        # Plan the hold so that the release starts about a reaction time after the "release" cue.
        reaction = s.reaction_s * p.reaction_scale
        movement = s.movement_s * p.slowness * (1.0 + 0.25 * p.extra_submovements * p.impairment)
        release_due = cue.release_due_s if math.isfinite(cue.release_due_s) else cue.t_s + 3.0
        hold = max(0.3, release_due + RELEASE_REACTION_S * p.reaction_scale - cue.t_s - reaction - movement
                   - p.termination_delay_s)
        rep = self.patient.cue(gesture, cue.t_s, reaction_s=s.reaction_s, movement_s=s.movement_s, hold_s=hold,
                               release_s=s.movement_s)
        if kind == "incomplete":
            part = rep.start_rad + fraction * (rep.target_rad - rep.start_rad)
            wrist = rep.wrist_start_rad + fraction * (rep.wrist_target_rad - rep.wrist_start_rad)
            self.patient.repetitions[-1] = replace(rep, target_rad=part, wrist_target_rad=wrist)
        done = Performed(repetition=cue.repetition, cue_s=float(cue.t_s), cued=cued, performed=gesture, kind=kind,
                         fraction=fraction)
        self.performed.append(done)
        return done

    def motion(self, t_s: np.ndarray):
        """Joints ``(N, 20)``, wrist ``(N, 2)`` rad and the labels (gesture, phase, repetition) at ``t_s``."""
        joints, wrist = self.patient.sample(t_s)
        gesture, phase, rep = self.patient.labels(t_s)
        return joints, wrist, gesture, phase, rep


def longest_duration_s(protocol: Protocol) -> float:
    """Longest a protocol can last from its first sample: every calibration attempt, settle, repetitions, s."""
    cal = protocol.calibration
    return cal.duration_s * cal.max_attempts + protocol.settle_s + protocol.repetitions_s + TAIL_S


def predicted_go_times_s(protocol: Protocol, t0_s: float = 0.0) -> list[float]:
    """The "go" times of a runner whose calibration passes at once, summed in the runner's own order."""
    tm = protocol.timing
    t = t0_s + protocol.calibration.duration_s + protocol.settle_s
    out = []
    for k in range(protocol.reps):
        out.append(t)
        t = t + tm.move_s + tm.hold_s + tm.release_s + protocol.rest_after_s(k)
    return out


def _simulate(patient: CuedPatient, settings: PatientSettings, t_s: np.ndarray) -> Recording:
    joints, wrist, gesture, phase, rep = patient.motion(t_s)
    return simulate(t_s, joints, settings.simulation_config(patient.reference_s), wrist_rad=wrist,
                    gesture_labels=gesture, phase_labels=phase, rep_index=rep, source="sim (cued patient)")


class CuedSimulatedGlove(RecordingSource):
    """A simulated glove on a :class:`CuedPatient`, as a source (see the module docstring).

    A :class:`~glove.sources.recorded.RecordingSource` whose frames are computed a block at a time just
    before they are due, from the patient's plan at that moment: frames are paced, counted and closed exactly
    as a replayed recording's; only which frame may go next, and when it is computed, differ. Frames not yet
    sent are not in :attr:`recording` yet (zeros).

    Parameters
    ----------
    url : the ``sim://`` URL it was opened from (reported).
    protocol : the protocol that will cue the patient.
    settings : the patient and the glove.
    """

    def __init__(self, url: str, protocol: Protocol, settings: PatientSettings):
        self.protocol = protocol
        self.settings = settings
        self.patient = CuedPatient(protocol, settings)
        n = int(math.ceil(longest_duration_s(protocol) * settings.rate_hz)) + 1
        self._t_full = np.arange(n) / settings.rate_hz
        self._lock = threading.RLock()
        self._runner: ProtocolRunner | None = None
        rest_joints, rest_wrist, *_ = self.patient.motion(self._t_full[:1])
        self._sim = GloveSimulation(n, settings.simulation_config(self.patient.reference_s), rest_joints[0],
                                    rest_wrist[0], with_wrist=True)
        self._row = np.cumsum(self._sim.keep) - 1  # each frame's row in the recording; -1: lost on the way
        self._row[~self._sim.keep] = -1
        self._computed = 0  # frames 0 .. _computed - 1 hold the current plan
        super().__init__(_empty_recording(self._sim, "sim (cued patient)"), url, settings.speed)
        self._end_us = int(self.recording.device_timestamp_us[-1])
        self.simulations = 1  # plans the frames were computed for: the first, then one per "go" cue
        self.frames_computed = 0  # work done: each frame once, plus what a new plan discarded

    # --- the session's side --------------------------------------------------------------------------

    def attach(self, runner: ProtocolRunner) -> None:
        """The runner whose cues the patient follows: no frame is sent past its next due event unseen."""
        self._runner = runner

    def notify(self, events: list[Event]) -> None:
        """The runner's events: "go" cues plan a repetition; the protocol's end ends the stream soon after."""
        with self._lock:
            changed = False
            for e in events:
                if isinstance(e, Cue) and self.patient.follow(e) is not None:
                    changed = True
                elif isinstance(e, ProtocolFinished):
                    self._end_us = min(self._end_us, int(round((e.t_s + TAIL_S) * 1e6)))
            if changed:
                # Frames computed ahead of the stream followed the old plan; the ones sent stay as they were.
                self._computed = min(self._computed, int(self._frame_of_row(self._index)))
                self.simulations += 1

    def _frame_of_row(self, row: int) -> int:
        """The session frame number of recording row ``row`` (the frame count for ``row`` past the end)."""
        if row >= self.recording.n_frames:
            return self._sim.n_frames
        return int(round(self.recording.device_timestamp_us[row] * self.settings.rate_hz / 1e6))

    def _compute_through(self, row: int) -> None:
        """Make sure recording row ``row`` holds the current plan's frame, computing blocks up to it."""
        target = self._frame_of_row(row)
        n = self._sim.n_frames
        while self._computed <= target:
            first = self._computed
            stop = min(n, first + BLOCK_FRAMES)
            lo, hi = max(0, first - SPLINE_MARGIN_FRAMES), min(n, stop + SPLINE_MARGIN_FRAMES)
            joints, wrist, gesture, phase, rep = self.patient.motion(self._t_full[lo:hi])
            block = self._sim.frames(first, stop, lo, joints, wrist)
            inner = slice(first - lo, stop - lo)
            rows = self._row[first:stop]
            kept = rows >= 0
            rows = rows[kept]
            rec, truth = self.recording, self.recording.truth
            for dst, src in ((rec.raw_gyr, block.raw_gyr), (rec.raw_acc, block.raw_acc), (rec.raw_mag, block.raw_mag),
                             (rec.imu_status, block.imu_status), (truth.angles_rad, joints[inner]),
                             (truth.sensor_quat_wxyz, quat.from_matrix(block.sensor_rotation)),
                             (truth.palm_quat_wxyz, quat.from_matrix(block.palm_rotation)),
                             (truth.gyr_rad_s, block.true_gyr_rad_s), (truth.acc_m_s2, block.true_acc_m_s2),
                             (truth.mag_uT, block.true_mag_uT), (truth.gesture_labels, gesture[inner]),
                             (truth.phase_labels, phase[inner]), (truth.rep_index, rep[inner])):
                dst[rows] = np.asarray(src)[kept]
            self._computed = stop
            self.frames_computed += stop - first

    def _may_send(self) -> bool:
        runner = self._runner
        if runner is None or runner.finished:
            return True
        due = runner.next_due_s
        if due == -math.inf:
            # The runner has seen nothing yet: the pipeline holds the reference pose back until it has found
            # it, and no cue can come before the first "go" anyway. Keep sending (the pipeline gives up with
            # its own message if the pose never comes) rather than wait for a runner that cannot start.
            return True
        if self._index == 0:
            return True
        # Send up to and including the first frame at or after the due time: that frame makes the runner
        # emit the event, and a "go" changes the hand only a reaction time later.
        last = self.recording.device_timestamp_us[self._index - 1] * 1e-6
        return last < due

    # --- the source interface ------------------------------------------------------------------------

    @property
    def finished(self) -> bool:
        return self._closed.is_set() or self._index >= self.recording.n_frames or (
            self.recording.device_timestamp_us[self._index] > self._end_us)

    def read(self, timeout_s: float | None = None) -> DataFrame | None:
        with self._lock:
            if self.finished:
                if not self._closed.is_set():
                    self._set_state(LinkState.ENDED)
                return None
            i = self._index
            if not self._may_send():
                return None  # waiting for the runner to see the frames already sent
            ts = self.recording.device_timestamp_us
        # Paced outside the lock, so the runner's events (notify) reach the patient while a frame waits; a new
        # plan keeps every device time, so the frame's due time does not move.
        if not self._wait_until_due(ts, i, timeout_s):
            return None
        with self._lock:
            self._compute_through(i)
            self._index = i + 1
            frame = recording_frame(self.recording, i)
        return count_frame(frame, self._sequence, self._counters)


def _empty_recording(sim: GloveSimulation, source: str) -> Recording:
    """A recording of ``sim``'s frames with their device times and zeros for everything still to compute."""
    keep = sim.keep
    frame_no = np.arange(sim.n_frames)[keep]
    m, s = int(keep.sum()), len(sim.segments)
    truth = GroundTruth(
        joint_names=JOINT_NAMES, angles_rad=np.zeros((m, len(JOINT_NAMES))), sensor_quat_wxyz=np.zeros((m, s, 4)),
        palm_quat_wxyz=np.zeros((m, 4)), gyr_rad_s=np.zeros((m, s, 3)), acc_m_s2=np.zeros((m, s, 3)),
        mag_uT=np.zeros((m, s, 3)), gesture_labels=np.full(m, "", dtype=_LABEL_DTYPE),
        phase_labels=np.full(m, "", dtype=_LABEL_DTYPE), rep_index=np.full(m, -1, dtype=np.int64),
        details=sim.details())
    return Recording(
        glove=sim.glove,
        device_timestamp_us=np.rint(frame_no * 1e6 / sim.config.rate_hz).astype(np.int64),
        seq=(frame_no % 65536).astype(np.uint16),
        raw_gyr=np.zeros((m, s, 3), np.int16), raw_acc=np.zeros((m, s, 3), np.int16),
        raw_mag=np.zeros((m, s, 3), np.int16), imu_status=np.zeros((m, s), np.uint8),
        truth=truth, source=source)


def open_protocol_source(url: str, protocol: Protocol | None) -> Source:
    """The source a session reads: a cue-following simulated patient for ``sim://`` while ``protocol``
    runs, otherwise whatever :func:`glove.sources.open_source` opens for ``url``."""
    from glove.sources import open_source
    from glove.sources.url import split_url

    if protocol is not None and split_url(url)[0] == "sim":
        return CuedSimulatedGlove(url, protocol, PatientSettings.from_url(url))
    return open_source(url)


def follows_cues(source: Source) -> bool:
    """Whether the session must attach its runner and pass on its events (a cue-following source)."""
    return callable(getattr(source, "attach", None)) and callable(getattr(source, "notify", None))


def calibration_recording(settings: PatientSettings) -> Recording:
    """The simulated glove's own calibration session (still, six poses, figure-eight), as a recording."""
    from glove.simulator.scenario import Scenario, run_scenario

    # The glove of that hand: a left glove is the mirror image of the right one of the same seed, with its
    # own errors, so it is calibrated on its own calibration session.
    s = Scenario(motion="calibration", layout=settings.layout, seed=100_000 + settings.glove_seed,
                 glove_seed=settings.glove_seed, rate_hz=settings.rate_hz, hand=settings.hand)
    return run_scenario(s, source="sim calibration")


@dataclass
class GuidedSimulation:
    """A guided session simulated in one go: its recording, the patient and what it did per cue."""

    recording: Recording
    patient: CuedPatient
    go_times_s: list[float] = field(default_factory=list)

    @property
    def performed(self) -> list[Performed]:
        return self.patient.performed


def simulate_guided_session(protocol: Protocol, settings: PatientSettings, go_times_s: list[float] | None = None,
                            duration_s: float | None = None) -> GuidedSimulation:
    """Simulate a whole guided session at once: the patient cued at ``go_times_s`` (predicted by default).

    The batch path of benchmarks and training: the caller runs the runner on the reconstructed angles and
    checks that it cued at the same times (:func:`predicted_go_times_s` assumes the calibration passes at
    once); if not, it simulates again with the runner's own times.
    """
    go = predicted_go_times_s(protocol) if go_times_s is None else list(go_times_s)
    patient = CuedPatient(protocol, settings)
    tm = protocol.timing
    for k, t in enumerate(go):
        patient.follow(Cue(t_s=t, step="go", gesture=protocol.gestures[k], repetition=k,
                           release_due_s=t + tm.move_s + tm.hold_s))
    if duration_s is not None:
        duration = duration_s
    else:
        duration = go[-1] + tm.repetition_s + TAIL_S if go else protocol.calibration.duration_s + protocol.settle_s
    t = np.arange(int(math.ceil(duration * settings.rate_hz)) + 1) / settings.rate_hz
    return GuidedSimulation(_simulate(patient, settings, t), patient, go)
