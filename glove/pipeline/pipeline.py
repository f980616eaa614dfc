"""Raw glove frames to joint angles: calibration, orientation, alignment, joint solver.

One object, :class:`Pipeline`, runs a session whether its frames arrive one at a time (live, in the GUI's
worker thread) or all at once (offline reprocessing, :func:`reconstruct`); every stage is causal, so the two
give the same numbers. The stages:

1. counts to SI units, then the glove's stored calibration (:mod:`glove.calibration`);
2. the still reference pose at the start (:mod:`glove.pipeline.reference`): frames are held back until it
   has been found; its mean rate refines each gyroscope's bias;
3. orientation of every IMU (:mod:`glove.orientation`), from the first frame on;
4. alignment (:mod:`glove.pipeline.alignment`): mountings from the reference pose, then, once the fingers have
   flexed enough, the palm IMU's yaw from their flexion axes, used from the next frame on;
5. optionally (``PipelineSettings.heading_constraints``), each segment's heading relative to its parent
   corrected by the joints' kinematic constraints (:mod:`glove.solver.heading_constraints`);
6. the joint solver, from each segment's orientation relative to the palm.

Both hands: stages 4-6 work in the canonical hand model, the right hand's. For a left hand the orientations
of stage 3 (earth <- sensor, measured on the left hand) are mirrored into it, ``q -> (w, -x, y, -z)``
(:mod:`glove.hand_model.handedness`, ``docs/hands.md``), before alignment; the joint angles that come out keep their one
sign convention. ``sensor_quat_wxyz`` of the output stays the measured (physical) orientation.

Frames come out in order, each exactly once, with their device time; the ones held back during the
reference pose come out together when it ends.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

import numpy as np

from glove import quaternion as quat
from glove.calibration import GloveCalibration
from glove.calibration.self_acc import AccSelfCalibration, SelfAccSettings
from glove.hand_model.hand import Hand
from glove.hand_model.handedness import mirror_quaternions, wrong_glove_message
from glove.hardware.device import STATUS_MISSING, GloveInfo
from glove.messages import QT_TRANSLATE_NOOP
from glove.orientation import OrientationFilter, OrientationSettings, Status
from glove.orientation.mag_screen import MagScreen, MagScreenSettings, consensus_dip
from glove.pipeline.alignment import Alignment, mean_quaternion, reference_alignment, refine_palm_yaw
from glove.pipeline.alignment import load_compiled_code as load_alignment_code
from glove.pipeline.heading_anchor import (
    TwistRefiner,
    anchor_offsets,
    implausible_headings,
    turn_about_vertical,
    with_twist,
)
from glove.pipeline.reference import ReferenceSettings, first_reference
from glove.quaternion import to_matrix
from glove.solver.heading_constraints import HeadingConstraints, HeadingConstraintSettings


class PipelineError(RuntimeError):
    """The session cannot be processed (no reference pose, wrong glove); the message says what to do."""


@dataclass(frozen=True)
class PipelineSettings:
    """Choices of the whole pipeline.

    Attributes
    ----------
    orientation : settings of the orientation filter.
    reference : still detection of the reference pose.
    use_magnetometer : fuse the magnetometer (needs a calibration with one; without, 6-axis).
    refine_min_flexion_deg : flexion from the reference that counts towards the palm-yaw refinement.
    refine_after_frames : finger-frames of such flexion needed before refining.
    heading_constraints : correct relative headings from the joints' kinematic constraints
        (:mod:`glove.solver.heading_constraints`), or None (off: the headings as the filter gives them).
    mag_screen : test every magnetometer sample against the calibrated local field before the filter
        (:mod:`glove.orientation.mag_screen`) and give the filter only the undisturbed ones; None: the filter's
        own test only.
    model_headings : an IMU with no trusted field at the reference pose (disturbed there, or no magnetometer
        calibration) takes its heading from the hand model there and runs without its magnetometer for the
        session (:mod:`glove.pipeline.heading_anchor`); False: its heading as the filter gives it.
    model_twist_frames : such an IMU's mounting twist is measured from this many frames of its flexion (after
        the palm-yaw refinement) and applied from then on (``heading_anchor.TwistRefiner``); 0: never.
    model_twist_stages : ... and re-estimated from all its frames so far at twice, four times ... that many,
        this many estimates in all.
    model_twist_min_flexion_deg : a frame counts towards a twist when its segment has turned this far from rest.
    model_heading_limit_deg : with the screen on, an IMU it passed whose heading at the reference pose implies a
        mounting twist further than this from the others' (``heading_anchor.implausible_headings``) takes its
        heading from the model too; 0: no such check.
    acc_self_calibration : without a calibration, estimate each accelerometer's offset and scales from the
        session's quiet stretches (:mod:`glove.calibration.self_acc`), refitted at fixed stream positions once
        the reference pose is found, the mountings turned to match; None: raw accelerometers.
    """

    orientation: OrientationSettings = field(default_factory=OrientationSettings)
    reference: ReferenceSettings = field(default_factory=ReferenceSettings)
    use_magnetometer: bool = True
    refine_min_flexion_deg: float = 25.0
    refine_after_frames: int = 200
    heading_constraints: HeadingConstraintSettings | None = None
    mag_screen: MagScreenSettings | None = field(default_factory=MagScreenSettings)
    model_headings: bool = True
    model_twist_frames: int = 75
    model_twist_stages: int = 5
    model_twist_min_flexion_deg: float = 15.0
    model_heading_limit_deg: float = 10.0
    acc_self_calibration: SelfAccSettings | None = field(default_factory=SelfAccSettings)


@dataclass(frozen=True)
class PipelineOutput:
    """Frames the pipeline has finished, in order.

    Attributes
    ----------
    frame_index : (K,) position of each frame in the stream (0 = the first frame fed).
    device_timestamp_us : (K,) the device clock of each frame.
    sensor_quat_wxyz : (K, S, 4) orientation of each IMU, earth <- sensor.
    segment_rot_palm : (K, S, 3, 3) each IMU's segment relative to the palm (palm <- segment), in the
        canonical (right-hand) model: for a left hand, the mirror ``F R F`` of its own (``docs/hands.md``).
    angles_rad : (K, 20) joint angles, or None when the pipeline has no solver.
    refined : (K,) bool, the palm IMU's yaw had been refined for this frame.
    orientation_status : (K, S) uint16, what the orientation filter did (:class:`glove.orientation.Status`),
        with the pipeline's own bits: ``MAG_DISTURBED`` where the field screen rejected the sample,
        ``HEADING_FROM_MODEL`` for an IMU whose heading came from the hand model, ``HEADING_CONSTRAINED`` for an
        IMU corrected by a joint constraint (:func:`glove.pipeline.heading_status.joint_heading_sources` turns
        them into which joints lean on which).
    angles_sd_rad : (K, 20) 1-SD uncertainty of each joint angle (rad), present whenever ``angles_rad`` is
        (``docs/joint-uncertainty.md``); NaN for a solver that gives none.
    """

    frame_index: np.ndarray
    device_timestamp_us: np.ndarray
    sensor_quat_wxyz: np.ndarray
    segment_rot_palm: np.ndarray
    angles_rad: np.ndarray | None
    refined: np.ndarray
    orientation_status: np.ndarray
    angles_sd_rad: np.ndarray | None = None

    @property
    def magnetic_disturbance(self) -> np.ndarray:
        """(K,) bool: some IMU's magnetometer was rejected as disturbed in this frame (heading from the gyroscope)."""
        return np.any((self.orientation_status & np.uint16(Status.MAG_DISTURBED)) != 0, axis=1)

    @staticmethod
    def empty(n_imus: int, with_angles: bool) -> "PipelineOutput":
        return PipelineOutput(
            np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), np.zeros((0, n_imus, 4)),
            np.zeros((0, n_imus, 3, 3)), np.zeros((0, 20)) if with_angles else None, np.zeros(0, dtype=bool),
            np.zeros((0, n_imus), dtype=np.uint16), np.zeros((0, 20)) if with_angles else None,
        )  # fmt: skip

    @staticmethod
    def concatenate(parts: list["PipelineOutput"]) -> "PipelineOutput":
        with_angles = parts[0].angles_rad is not None
        return PipelineOutput(
            np.concatenate([p.frame_index for p in parts]),
            np.concatenate([p.device_timestamp_us for p in parts]),
            np.concatenate([p.sensor_quat_wxyz for p in parts]),
            np.concatenate([p.segment_rot_palm for p in parts]),
            np.concatenate([p.angles_rad for p in parts]) if with_angles else None,
            np.concatenate([p.refined for p in parts]),
            np.concatenate([p.orientation_status for p in parts]),
            np.concatenate([p.angles_sd_rad for p in parts]) if with_angles else None,
        )


class Pipeline:
    """A glove session from raw frames to joint angles, fed in chunks of any size.

    Parameters
    ----------
    glove : the glove's description (layout, rate, full scales, the hand it is made for).
    hand : the patient's hand model; ``hand.side`` is the hand that wears the glove. A glove that says it is
        for the other hand is refused (``PipelineError``); one that cannot say (``glove.hand == 'unknown'``)
        is processed as ``hand.side``.
    calibration : the glove's stored calibration, or None (raw sensors, 6-axis: every heading comes from the hand
        model at the reference pose and then from the gyroscope, with a slow drift).
    solver : an object with ``step(seg_rot_palm (S, 3, 3)) -> (20,)`` and ``solve((K, S, 3, 3)) -> (K, 20)``
        that continue the same state, and their ``step_with_sd``/``solve_with_sd`` twins that also return each
        angle's SD (the pipeline calls those when the solver has them); or None to stop at segment orientations.
    """

    def __init__(
        self,
        glove: GloveInfo,
        hand: Hand,
        calibration: GloveCalibration | None = None,
        settings: PipelineSettings = PipelineSettings(),
        solver=None,
    ) -> None:
        if calibration is not None and len(calibration.imus) != glove.n_imus:
            raise PipelineError(QT_TRANSLATE_NOOP("glove", "the calibration is for {n} IMUs, this glove has "
                                                           "{glove_n}").format(n=len(calibration.imus),
                                                                               glove_n=glove.n_imus))
        if glove.hand in ("left", "right") and glove.hand != hand.side:
            raise PipelineError(wrong_glove_message(glove.hand, hand.side))
        self.glove = glove
        self.hand = hand
        # Alignment and solving happen in the canonical (right-hand) model; a left glove's orientations are
        # mirrored into it (see the module docstring).
        self._model_hand = hand.with_side("right")
        self._mirror = hand.side == "left"
        self.calibration = calibration
        self.settings = settings
        self.solver = solver
        self.use_mag = settings.use_magnetometer and calibration is not None
        self._filter = OrientationFilter(glove.n_imus, glove.rate_hz, settings.orientation)
        load_alignment_code()  # before the first frame: loading it then would hold up the frames behind the reference
        self._held: list[tuple[np.ndarray, ...]] = []  # SI frames held back until the reference is found
        self._n_fed = 0
        self.alignment: Alignment | None = None
        self.reference_window: slice | None = None
        self._bias = np.zeros((glove.n_imus, 3))
        self._refined = False
        self._flexed_frames = 0
        self._refine_buffer: list[np.ndarray] = []
        self._constraints = None
        self._constrained = np.zeros(glove.n_imus, dtype=bool)
        if settings.heading_constraints is not None:
            self._constraints = HeadingConstraints(self._model_hand, glove.sensor_segments, glove.rate_hz,
                                                   settings.heading_constraints)
            self._constrained[[c.child for c in self._constraints.constraints]] = True
        self._screen = None
        self._twists: TwistRefiner | None = None
        self._disturbed: np.ndarray | None = None  # (n, S) the screen's flags of the frames being oriented
        if self.use_mag and settings.mag_screen is not None:
            fields = np.array([imu.mag.field_uT for imu in calibration.imus], dtype=float)
            residuals = np.array([imu.mag.residual_uT for imu in calibration.imus], dtype=float)
            self._screen = MagScreen(fields, glove.rate_hz, settings.mag_screen, residuals)
        #: (S,) bool, the IMUs whose heading came from the hand model at the reference pose (set with it).
        self.model_heading = np.zeros(glove.n_imus, dtype=bool)
        #: (S,) rad, the turn about the vertical given to each IMU's (canonical) orientation for that.
        self.heading_offsets_rad = np.zeros(glove.n_imus)
        #: The in-session accelerometer fit of a glove without a calibration (None with one, or when off).
        self.acc_self = None
        if calibration is None and settings.acc_self_calibration is not None:
            self.acc_self = AccSelfCalibration(glove.n_imus, glove.rate_hz, settings.acc_self_calibration)
        self._acc_ref = None  # (S, 3) raw mean acceleration over the aligned part of the reference pose
        self._finger_imus = np.array([s.split("_", 1)[0] in ("index", "middle", "ring", "little")
                                      for s in glove.sensor_segments])

    # -- stage 1 -------------------------------------------------------------------------------------------
    def _to_si(self, raw_gyr, raw_acc, raw_mag, imu_status):
        gyr, acc, mag = self.glove.to_si(raw_gyr, raw_acc, raw_mag)
        if self.calibration is not None:
            gyr, acc, mag = self.calibration.apply(gyr, acc, mag)
        missing = (np.asarray(imu_status) & STATUS_MISSING) != 0
        for a in (gyr, acc, mag):
            a[missing] = np.nan  # the filter skips a missing sample (see glove.orientation.inputs)
        return gyr, acc, mag

    # -- the public stream interface -----------------------------------------------------------------------
    def feed(self, raw_gyr, raw_acc, raw_mag, imu_status, device_timestamp_us) -> PipelineOutput:
        """Process the next frames (n, S, 3) counts, (n, S) status, (n,) device time; return what is finished."""
        if self.acc_self is None:
            return self._feed(raw_gyr, raw_acc, raw_mag, imu_status, device_timestamp_us)
        # The self-estimated accelerometer corrections change only at multiples of update_frames of the stream:
        # the chunk is cut there, so any chunking gives the same frames the same corrections.
        step = self.acc_self.update_frames
        ts = np.asarray(device_timestamp_us).reshape(-1)
        cuts = [0] + [c - self._n_fed for c in range((self._n_fed // step + 1) * step, self._n_fed + ts.size, step)]
        parts = []
        for a, b in zip(cuts, cuts[1:] + [ts.size]):
            parts.append(self._feed(raw_gyr[a:b], raw_acc[a:b], raw_mag[a:b], imu_status[a:b], ts[a:b]))
            if self._n_fed % step == 0 and self.alignment is not None:
                self._update_acc_self()
        return parts[0] if len(parts) == 1 else PipelineOutput.concatenate(parts)

    def _update_acc_self(self) -> None:
        """Refit the accelerometers from the session so far and correct the samples from the next frame on. The
        filter's states are turned to where the new correction puts gravity (else their tilt would swing for
        seconds), and each mounting by the change at the reference pose, so that the reference pose still
        gives the model's joint angles."""
        est = self.acc_self
        old = est.offset_m_s2.copy(), est.matrix.copy()
        if est.settings.axis_gain > 0:
            # The offsets along the flexion axes, from the MCP constraint since the last refit (AccSelfCalibration.
            # feed_joint_residuals): the axis is the segment's y in the sensor frame, mirrored back for a left hand.
            axis = quat.rotate_inverse(self.alignment.mounting_wxyz, np.array([0.0, 1.0, 0.0]))
            add = est.settings.axis_gain * est.gravity * est.take_axis_tilts()[:, None] * axis
            est.add_axis_offset(add * [1.0, -1.0, 1.0] if self._mirror else add)
        est.update()
        # A state q becomes q C (C: AccSelfCalibration.change_turns); the mounting segment <- sensor, M C.
        at_ref = est.change_turns(est.correct(self._acc_ref, *old), *old)
        mounting = quat.positive_w(quat.multiply(self.alignment.mounting_wxyz, self._canonical(at_ref)))
        self.alignment = dataclasses.replace(self.alignment, mounting_wxyz=mounting)
        up = quat.rotate_inverse(self._filter.quaternion, np.array([0.0, 0.0, 1.0]))
        self._filter.turn_sensors(est.change_turns(up, *old))

    def _feed(self, raw_gyr, raw_acc, raw_mag, imu_status, device_timestamp_us) -> PipelineOutput:
        ts = np.asarray(device_timestamp_us, dtype=np.int64).reshape(-1)
        gyr, acc, mag = self._to_si(raw_gyr, raw_acc, raw_mag, imu_status)
        if self.acc_self is not None:
            self.acc_self.feed(acc, gyr)
            acc = self.acc_self.apply(acc)  # the estimate of the frames before these (see feed)
        first = self._n_fed
        self._n_fed += ts.size
        if self.alignment is None:
            self._held.append((gyr, acc, mag, ts))
            return self._try_reference()
        return self._track(gyr, acc, mag, ts, first)

    @property
    def aligned(self) -> bool:
        return self.alignment is not None

    @property
    def gyr_bias_rad_s(self) -> np.ndarray:
        """(S, 3) the gyroscope biases now, rad/s, on top of any calibration: the mean rate over the still
        reference pose plus what the filter has learnt since (at rest and from gravity). Zero before the
        reference pose."""
        return self._bias + self._filter.gyr_bias_rad_s

    def end_of_stream(self) -> PipelineOutput:
        """The stream has ended: a still pose held up to its last frame is taken as the reference.

        Returns the frames this releases (none when already aligned or when no reference pose was held).
        """
        if self.alignment is not None or not self._held:
            return PipelineOutput.empty(self.glove.n_imus, self.solver is not None)
        return self._try_reference(final=True)

    # -- stage 2-4: the reference pose ---------------------------------------------------------------------
    def _try_reference(self, final: bool = False) -> PipelineOutput:
        gyr, acc, mag, ts = (np.concatenate(parts) for parts in zip(*self._held))
        rate = self.glove.rate_hz
        window = first_reference(gyr, acc, rate, self.settings.reference, final=final)
        if window is None:
            if gyr.shape[0] / rate > self.settings.reference.give_up_s:
                raise PipelineError(
                    QT_TRANSLATE_NOOP("glove", "no reference pose in the first {seconds} s: start with the hand "
                                               "flat on the table and still for at least a second").format(
                        seconds=f"{self.settings.reference.give_up_s:.0f}")
                )
            return PipelineOutput.empty(self.glove.n_imus, self.solver is not None)
        self._held = []
        self.reference_window = window
        # What the gyroscopes read while still is their bias now (it changes from one power-up to the next).
        self._bias = np.nanmean(gyr[window], axis=0)
        disturbed = None
        if self._screen is not None:
            feat = self._screen.features(gyr - self._bias, acc, mag)
            self._screen.set_reference_dip(consensus_dip(feat, window, self._screen.norm_band))
            disturbed = self._screen.classify(feat)
        if self.settings.model_headings:
            if not self.use_mag:
                self.model_heading = np.ones(self.glove.n_imus, dtype=bool)
            elif disturbed is not None:
                self.model_heading = disturbed[window].mean(axis=0) > self._screen.settings.anchor_fraction
        self._disturbed = disturbed
        q, status = self._orient(gyr, acc, mag)
        # The filter settles during the first part of the still pose; align on its second half.
        mid = window.start + (window.stop - window.start) // 2
        align = slice(mid, window.stop)
        canonical = self._canonical(q)
        if self._screen is not None and self.settings.model_headings and self.settings.model_heading_limit_deg > 0:
            # A field bent where the screen cannot see it shows as a heading the joints do not allow.
            odd = implausible_headings(mean_quaternion(canonical[align]), self.glove.sensor_segments,
                                       self._model_hand, self.model_heading,
                                       np.radians(self.settings.model_heading_limit_deg))
            if odd.any():
                self.model_heading = self.model_heading | odd
                self._filter = OrientationFilter(self.glove.n_imus, rate, self.settings.orientation)
                q, status = self._orient(gyr, acc, mag)
                canonical = self._canonical(q)
        if self.model_heading.any():
            self.heading_offsets_rad = anchor_offsets(mean_quaternion(canonical[align]), self.glove.sensor_segments,
                                                      self._model_hand, self.model_heading)
            canonical = turn_about_vertical(canonical, self.heading_offsets_rad)
            if self.settings.model_twist_frames > 0:
                self._twists = TwistRefiner(self.glove.sensor_segments, self._model_hand, self.model_heading,
                                            self.settings.model_twist_min_flexion_deg, self.settings.model_twist_frames,
                                            self.settings.model_twist_stages)
        self.alignment = reference_alignment(canonical, self.glove.sensor_segments, self._model_hand, align, rate)
        if self.acc_self is not None:
            self._acc_ref = np.nanmean(acc[align], axis=0)
        return self._finish(q, status, ts, 0)

    def _canonical(self, q: np.ndarray) -> np.ndarray:
        """Measured orientations (..., S, 4) in the canonical hand model: mirrored for a left hand."""
        return mirror_quaternions(q) if self._mirror else q

    def _orient(self, gyr, acc, mag) -> tuple[np.ndarray, np.ndarray]:
        """The filter on (n, S, 3) SI samples, the magnetometer withheld where the screen flagged it
        (``self._disturbed``, (n, S) or None) or for the IMUs whose heading comes from the model; returns
        orientations (n, S, 4) and status (n, S) with the pipeline's bits."""
        disturbed = self._disturbed
        if not self.use_mag:
            result = self._filter.run(gyr - self._bias, acc, None)
            status = result.status
        else:
            withheld = np.broadcast_to(self.model_heading, mag.shape[:2])
            if disturbed is not None:
                withheld = withheld | disturbed
            valid = np.all(np.isfinite(mag), axis=-1)
            result = self._filter.run(gyr - self._bias, acc, np.where(withheld[..., None], np.nan, mag))
            status = result.status.copy()
            # A sample withheld here is a disturbed one, not an invalid one (the filter saw a NaN).
            hidden = withheld & valid
            status[hidden] &= np.uint16(~Status.MAG_INVALID & 0xFFFF)
            if disturbed is not None:
                status[disturbed & valid] |= np.uint16(Status.MAG_DISTURBED)
        status = status | (self.model_heading * np.uint16(Status.HEADING_FROM_MODEL)).astype(np.uint16)
        status |= (self._constrained * np.uint16(Status.HEADING_CONSTRAINED)).astype(np.uint16)
        if self.acc_self is not None:
            status |= (self.acc_self.active * np.uint16(Status.ACC_SELF_CALIBRATED)).astype(np.uint16)
        return result.quaternion, status

    def _track(self, gyr, acc, mag, ts, first) -> PipelineOutput:
        self._disturbed = self._screen.block(gyr - self._bias, acc, mag) if self._screen is not None else None
        q, status = self._orient(gyr, acc, mag)
        return self._finish(q, status, ts, first)

    def _finish(self, q: np.ndarray, status: np.ndarray, ts: np.ndarray, first: int) -> PipelineOutput:
        """Alignment (refining the palm yaw once enough flexion was seen), then the solver.

        ``q`` (n, S, 4) are the measured orientations of frames ``first .. first + n - 1`` of the stream.
        """
        n = q.shape[0]
        measured, q = q, self._canonical(q)
        if self.model_heading.any():
            q = turn_about_vertical(q, self.heading_offsets_rad)
        rel = self.alignment.relative_to_palm(q)
        palm_q = self._palm_quats(self.alignment, q) if self._constraints is not None else None
        refined = np.full(n, self._refined)
        if not self._refined:
            # Count flexed finger IMUs from the end of the reference pose on; the frame where the count
            # reaches the threshold is the last one aligned without refinement.
            after_ref = np.arange(first, first + n) >= self.reference_window.stop
            count = self._flexed_frames + np.cumsum(np.where(after_ref, self._flexion_count(rel), 0))
            reached = np.flatnonzero(count >= self.settings.refine_after_frames)
            last = n - 1 if reached.size == 0 else int(reached[0])
            self._refine_buffer.append(q[after_ref & (np.arange(n) <= last)])
            self._flexed_frames = int(count[last])
            if reached.size:
                self.alignment = refine_palm_yaw(
                    self.alignment, np.concatenate(self._refine_buffer), self._model_hand,
                    self.settings.refine_min_flexion_deg,
                )
                self._refine_buffer = []
                self._refined = True
                rel[last + 1 :] = self.alignment.relative_to_palm(q[last + 1 :])
                if palm_q is not None:
                    palm_q[last + 1 :] = self._palm_quats(self.alignment, q[last + 1 :])
                refined[last + 1 :] = True
        if self._twists is not None and self._twists.pending:
            # The IMUs whose heading came from the model: their own mounting twists, from flexions seen once the
            # palm's yaw is refined; each applies from the frame after the one that completed its measurement.
            up = quat.rotate_inverse(self._palm_quats(self.alignment, q), np.array([0.0, 0.0, 1.0]))
            for i, k, phi in self._twists.feed(rel, up, refined):
                self.alignment = with_twist(self.alignment, i, phi)
                self.heading_offsets_rad[i] += phi
                q[k + 1 :, i] = turn_about_vertical(q[k + 1 :, i : i + 1], np.array([phi]))[:, 0]
                rel[k + 1 :, i] = self.alignment.relative_to_palm(q[k + 1 :])[:, i]
        if self.acc_self is not None and self.acc_self.settings.axis_gain > 0:
            # What the finger segments' flexion axes say of their IMUs' tilt, once the palm's yaw is known.
            use = refined[:, None] & self._finger_imus[None, :]
            self.acc_self.feed_joint_residuals(np.where(use, rel[..., 2, 1], np.nan), -rel[..., 2, 0],
                                               1.0 - rel[..., 2, 2])
        if self._constraints is not None:
            rel = self._constraints.correct(to_matrix(palm_q), rel)
        angles = sd = None
        if self.solver is not None:
            angles, sd = self._solve(rel)
        return PipelineOutput(np.arange(first, first + n), ts, measured, rel, angles, refined, status, sd)

    @staticmethod
    def _palm_quats(alignment: Alignment, q: np.ndarray) -> np.ndarray:
        """(n, 4) the palm segment's orientation earth <- palm under ``alignment``."""
        return alignment.segment_quats(q)[:, alignment.sensor_segments.index("palm")]

    def _solve(self, rel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (n, 20) and their SD (n, 20) of ``rel`` (n, S, 3, 3); a single frame goes through
        ``step`` (the live path), more through ``solve``."""
        if hasattr(self.solver, "solve_with_sd"):
            if rel.shape[0] > 1:
                return self.solver.solve_with_sd(rel)
            a, s = self.solver.step_with_sd(rel[0])
            return a[None], s[None]
        # A solver that cannot say how sure it is: its angles carry an unknown (NaN) SD, never a made-up one.
        angles = self.solver.solve(rel) if rel.shape[0] > 1 else self.solver.step(rel[0])[None]
        return angles, np.full(angles.shape, np.nan)

    def _flexion_count(self, rel: np.ndarray) -> np.ndarray:
        """(n,) finger IMUs per frame turned more than the refinement threshold from their flat pose."""
        segs = self.alignment.sensor_segments
        fingers = [i for i, s in enumerate(segs) if s.split("_", 1)[0] in ("index", "middle", "ring", "little")]
        if not fingers:
            return np.zeros(rel.shape[0])
        # Rotation angle of palm <- segment beyond the finger's rest splay: trace formula, splay is tiny.
        z = np.clip(rel[:, fingers, 2, 2], -1.0, 1.0)  # cos of the tilt of the segment's normal from the palm's
        return np.sum(np.degrees(np.arccos(z)) > self.settings.refine_min_flexion_deg, axis=1)


def reconstruct(
    rec, hand: Hand, calibration: GloveCalibration | None = None, settings: PipelineSettings = PipelineSettings(),
    solver=None
) -> PipelineOutput:
    """A whole recording at once (the batch path): the same numbers as feeding it frame by frame."""
    p = Pipeline(rec.glove, hand, calibration, settings, solver)
    out = p.feed(rec.raw_gyr, rec.raw_acc, rec.raw_mag, rec.imu_status, rec.device_timestamp_us)
    if not p.aligned:
        raise PipelineError(QT_TRANSLATE_NOOP("glove", "the recording ended before a reference pose was found: it "
                                                       "needs the hand still and flat at the start"))
    return out
