"""From a joint trajectory, a hand and a sensor layout to the raw counts a glove's IMUs would send.

Physics, per IMU at each sample time t:

- orientation: earth <- palm (arm and wrist) · palm <- segment (forward kinematics) · segment <- sensor
  (mounting misalignment);
- angular rate: the body rate ``log(R(t-h)ᵀ R(t+h)) / 2h`` of that orientation (h = 0.5 ms, error O(h²));
- specific force: ``Rᵀ (p̈ + g ẑ)`` with ``p̈`` the second central difference of the sensor's position, which
  sits on the dorsal skin mid-bone, so finger, wrist and forearm motion all add linear acceleration;
- magnetic field: ``Rᵀ (B_earth + disturbance(t) + B_local(p, t))``: the uniform episodes of
  :mod:`glove.simulator.magnetic` plus, with sources or a steel table configured, the field of each dipole
  (and its image in the table) at the IMU's own position ``p`` (:mod:`glove.simulator.field_sources`);

A left hand is simulated as a left hand, not as a mirrored right hand's output: its segment poses come
from :func:`~glove.hand_model.kinematics.forward` of the left hand (the mirror image of the right hand's, with the same
joint angles), its arm moves as the mirror image of a right arm (:class:`~glove.simulator.arm.ArmMotion`),
its glove is the mirror image of the same seed's right glove (:meth:`ImuErrors.mirrored`), and every reading
is computed from those poses in the one real world (gravity, the earth's field, dipoles at their world
positions), so the pipeline's mirror of a left glove is checked by an independent path (``docs/hands.md``).

then the MPU9250 error model (:mod:`glove.simulator.imu_model`), int16 quantisation and saturation, and optionally
frames lost on the way. The joint trajectory is interpolated with a cubic spline (C2: continuous
acceleration), so rates and accelerations are defined between its samples too. Every random draw comes
from the seed through independent streams, so the same seed gives the same recording.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.interpolate import CubicSpline

from glove import quaternion as quat
from glove.files.recording import GroundTruth, Recording
from glove.hand_model.hand import Hand, hand_from_size
from glove.hand_model.handedness import check_side
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS, SEGMENT_INDEX
from glove.hand_model.kinematics import forward, sensor_offset_m
from glove.hardware.device import (
    STATUS_ACC_SATURATED,
    STATUS_GYR_SATURATED,
    STATUS_MAG_OVERFLOW,
    STATUS_MISSING,
    GloveInfo,
)
from glove.hardware.layouts import layout_segments
from glove.simulator.arm import ArmMotion, ArmMotionSettings
from glove.simulator.field_sources import DipoleSource, LocalField, SourcePlacement, SteelTable, placed_source
from glove.simulator.imu_model import ImuErrors, Mpu9250ErrorModel, apply_errors, draw_errors, draw_noise, quantise
from glove.simulator.magnetic import MagneticDisturbance, earth_field_enu, random_disturbance
from glove.version import __version__

GRAVITY_M_S2 = 9.81  # local gravity (the MPU9250 scales against standard gravity, 9.80665)
_H_S = 5e-4  # half-step of the central differences


def simulated_serial(glove_seed: int) -> str:
    """The serial number of the simulated glove ``glove_seed`` (``SIM-0007``): one glove, one serial."""
    return f"SIM-{glove_seed:04d}"


@dataclass(frozen=True)
class SimulationConfig:
    """Everything that defines a simulated glove and its surroundings, except the motion.

    Attributes
    ----------
    layout : ``'full'`` or ``'reduced'`` (``resources/layouts.json``), or ``sensor_segments`` given instead.
    rate_hz : sample rate of the glove.
    seed : the source of randomness of the session (noise, arm motion, losses).
    glove_seed : the source of the glove's own errors (biases, scales, iron, mountings); ``seed`` when None.
        The same glove worn in several sessions keeps its errors: give each session its own ``seed``.
    hand_length_mm, hand_breadth_mm : the hand (breadth from the adult ratio when None).
    side : ``'right'`` or ``'left'``: the hand simulated, wearing a glove made for it.
    glove_says_side : the glove's description names its side (``GloveInfo.hand``); when False it says
        ``'unknown'``, as a glove with wire protocol 1.0 firmware does.
    errors : the MPU9250 error model; :meth:`Mpu9250ErrorModel.ideal` for error-free sensors.
    gyr_full_scale_dps, acc_full_scale_g, mag_lsb_uT : the glove's full-scale settings.
    field_total_uT, inclination_deg : the geomagnetic field.
    magnetic_disturbances : explicit disturbance episodes; ``random_magnetic_disturbance`` adds one more.
        Both are uniform over the hand (the same field at every IMU).
    dipole_sources : dipoles with their positions given (:class:`~glove.simulator.field_sources.DipoleSource`).
    source_placements : named sources placed beside the palm's IMU at rest when simulated
        (:class:`~glove.simulator.field_sources.SourcePlacement`); moving ones move after ``still_until_s``.
    steel_table : a steel table top under the hand (:class:`~glove.simulator.field_sources.SteelTable`), or None.
    frame_drop_rate : probability that a frame is lost on the way (never during the reference pose).
    imu_miss_rate : probability that one IMU misses one frame (status bit set, counts zero).
    still_until_s : the arm is still until then (set from the motion's reference phase by :func:`simulate`).
    arm : magnitudes of the forearm's and wrist's own motion.
    heading_deg : direction the forearm points, degrees from east towards north; random when None.
    """

    layout: str = "reduced"
    sensor_segments: tuple[str, ...] | None = None
    rate_hz: float = 100.0
    seed: int = 0
    glove_seed: int | None = None
    hand_length_mm: float = 180.0
    hand_breadth_mm: float | None = None
    side: str = "right"
    glove_says_side: bool = True
    errors: Mpu9250ErrorModel = field(default_factory=Mpu9250ErrorModel)
    gyr_full_scale_dps: float = 2000.0
    acc_full_scale_g: float = 8.0
    mag_lsb_uT: float = 0.15
    field_total_uT: float = 49.8
    inclination_deg: float = 67.9
    magnetic_disturbances: tuple[MagneticDisturbance, ...] = ()
    random_magnetic_disturbance: bool = False
    dipole_sources: tuple[DipoleSource, ...] = ()
    source_placements: tuple[SourcePlacement, ...] = ()
    steel_table: SteelTable | None = None
    frame_drop_rate: float = 0.0
    imu_miss_rate: float = 0.0
    still_until_s: float = 0.0
    arm: ArmMotionSettings = field(default_factory=ArmMotionSettings)
    heading_deg: float | None = None
    serial_number: str = simulated_serial(0)

    def __post_init__(self) -> None:
        for name in ("frame_drop_rate", "imu_miss_rate"):
            v = getattr(self, name)
            if not (0.0 <= v < 0.5):
                raise ValueError(f"{name} must be in [0, 0.5), got {v}")
        check_side(self.side)

    def segments(self) -> tuple[str, ...]:
        return tuple(self.sensor_segments) if self.sensor_segments is not None else layout_segments(self.layout)

    def hand(self) -> Hand:
        return hand_from_size(self.hand_length_mm, self.hand_breadth_mm, side=self.side)


@dataclass(frozen=True)
class SensorKinematics:
    """True state of each IMU at M times: orientation (M, S, 3, 3) earth <- sensor, position (M, S, 3) m."""

    rotation: np.ndarray
    position_m: np.ndarray
    palm_rotation: np.ndarray
    wrist_m: np.ndarray | None = None


class GloveKinematics:
    """The true pose of every IMU of a glove as a smooth function of time.

    Parameters
    ----------
    t_s, angles_rad : the joint trajectory, (N,) and (N, 20) radians.
    hand, segments : the hand and the segment of each IMU.
    mounting : (S, 4) rotation segment <- sensor of each IMU.
    arm : the palm's pose in the earth frame.
    """

    def __init__(self, t_s, angles_rad, hand: Hand, segments, mounting: np.ndarray, arm: ArmMotion) -> None:
        self._angles = CubicSpline(np.asarray(t_s, float), np.asarray(angles_rad, float), axis=0)
        self._hand = hand
        self._seg_index = np.array([SEGMENT_INDEX[s] for s in segments])
        self._offset = np.array([sensor_offset_m(hand, s) for s in segments])  # (S, 3) in segment frames
        self._mount = quat.to_matrix(mounting)  # (S, 3, 3)
        self._arm = arm

    def at(self, t_s: np.ndarray) -> SensorKinematics:
        t = np.asarray(t_s, dtype=float)
        pose = forward(self._hand, self._angles(t))
        seg_r = pose.segment_rotation[:, self._seg_index]  # (M, S, 3, 3) palm <- segment
        seg_o = pose.segment_origin_m[:, self._seg_index]
        pos_palm = seg_o + np.einsum("msij,sj->msi", seg_r, self._offset)
        palm_r, wrist_p = self._arm.palm_pose(t)
        rot = palm_r[:, None] @ seg_r @ self._mount[None]
        pos = wrist_p[:, None] + np.einsum("mij,msj->msi", palm_r, pos_palm)
        return SensorKinematics(rot, pos, palm_r, wrist_p)


def true_readings(kin: GloveKinematics, t_s: np.ndarray, field_at, gravity_m_s2: float = GRAVITY_M_S2,
                  local_field: LocalField | None = None):
    """Error-free gyroscope, accelerometer and magnetometer readings (N, S, 3) in each sensor's frame.

    ``field_at(t)`` gives the magnetic field (N, 3) in the earth frame, the same at every IMU;
    ``local_field`` adds the field of local sources at each IMU's own position. Also returns the kinematics
    at ``t_s`` (the ground-truth orientations).
    """
    t = np.asarray(t_s, dtype=float)
    n = t.size
    k = kin.at(np.concatenate((t - _H_S, t, t + _H_S)))
    r_minus, r0, r_plus = k.rotation[:n], k.rotation[n : 2 * n], k.rotation[2 * n :]
    p_minus, p0, p_plus = k.position_m[:n], k.position_m[n : 2 * n], k.position_m[2 * n :]
    step = quat.from_matrix(np.swapaxes(r_minus, -1, -2) @ r_plus)
    gyr = quat.to_rotation_vector(step) / (2 * _H_S)
    accel_earth = (p_plus - 2 * p0 + p_minus) / _H_S**2
    accel_earth[..., 2] += gravity_m_s2
    acc = np.einsum("nsji,nsj->nsi", r0, accel_earth)  # Rᵀ a
    now = SensorKinematics(r0, p0, k.palm_rotation[n : 2 * n], k.wrist_m[n : 2 * n])
    if local_field is None:
        mag = np.einsum("nsji,nj->nsi", r0, field_at(t))
    else:
        field = field_at(t)[:, None, :] + local_field.at(t, p0, now.palm_rotation, now.wrist_m)
        mag = np.einsum("nsji,nsj->nsi", r0, field)
    return gyr, acc, mag, now


def _streams(seed: int, glove_seed: int | None) -> dict[str, np.random.Generator]:
    # New streams go at the end: a SeedSequence's children do not depend on how many are spawned.
    names = ("errors", "noise", "arm", "drops", "misses", "disturbance", "table")
    out = {n: np.random.default_rng(s) for n, s in zip(names, np.random.SeedSequence(seed).spawn(len(names)))}
    if glove_seed is not None:
        out["errors"] = np.random.default_rng(np.random.SeedSequence(glove_seed).spawn(1)[0])
    return out


def _labels(labels, n: int) -> np.ndarray:
    if labels is None:
        return np.full(n, "", dtype="<U1")
    arr = np.asarray(labels).astype(str)
    if arr.shape != (n,):
        raise ValueError(f"labels must be (N,) for N = {n} samples, got {arr.shape}")
    return arr


@dataclass(frozen=True)
class FrameBlock:
    """Frames ``first .. first + m - 1`` of a simulation: raw counts and status, which are kept, and the truth.

    Raw arrays are ``(m, S, 3)`` int16 and ``(m, S)`` uint8; ``keep`` is ``(m,)`` (False: the frame is lost on
    the way); the true readings are ``(m, S, 3)`` in SI units, rotations earth <- sensor ``(m, S, 3, 3)`` and
    earth <- palm ``(m, 3, 3)``.
    """

    first: int
    raw_gyr: np.ndarray
    raw_acc: np.ndarray
    raw_mag: np.ndarray
    imu_status: np.ndarray
    keep: np.ndarray
    true_gyr_rad_s: np.ndarray
    true_acc_m_s2: np.ndarray
    true_mag_uT: np.ndarray
    sensor_rotation: np.ndarray
    palm_rotation: np.ndarray


class GloveSimulation:
    """One simulated session's randomness, drawn once, and the frames it gives for a joint trajectory.

    Everything random is drawn when it is made, for frames ``0 .. n_frames - 1`` at ``config.rate_hz``: each
    IMU's errors, the arm's heading and sway, the magnetic episodes and local sources, every frame's sensor
    noise, the IMU misses and the frames lost. :meth:`frames` then computes any stretch of frames for a
    trajectory given around it. A frame depends on the trajectory only near its own time (through the
    interpolating spline, whose influence falls by about 0.27 per sample), so when the motion changes (a
    simulated patient answering a cue) only the frames the change reaches need computing again, with the
    noise they had: the cost of a change is the length of the change, not of the session.

    Parameters
    ----------
    n_frames : frames of the session (at least 4).
    config : the glove, the hand and the environment.
    rest_angles_rad, rest_wrist_rad : (20,) and (2,) or None: the posture at t = 0, where the local sources
        are placed (beside the palm's IMU at rest).
    with_wrist : whether trajectories come with wrist angles (otherwise the wrist stays at rest).
    palm_path : optional deliberate rotation of the forearm over time (see :class:`ArmMotion`).
    """

    def __init__(self, n_frames: int, config: SimulationConfig, rest_angles_rad, rest_wrist_rad=None,
                 with_wrist: bool = False, palm_path=None) -> None:
        if n_frames < 4:
            raise ValueError("a simulation needs at least 4 frames")
        self.config = config
        self.n_frames = int(n_frames)
        self.t_s = np.arange(self.n_frames) / config.rate_hz
        self.with_wrist = bool(with_wrist)
        self.segments = config.segments()
        self.hand = config.hand()
        t = self.t_s
        rng = _streams(config.seed, config.glove_seed)
        self.errors = [draw_errors(config.errors, rng["errors"]) for _ in self.segments]
        left = self.hand.side == "left"
        if left:
            # A left glove is the mirror image of the same seed's right glove: each IMU's imperfections and its
            # mounting on the segment (F M F) mirrored (ImuErrors.mirrored).
            self.errors = [e.mirrored() for e in self.errors]
        self._mounting = np.array([e.mounting_quat_wxyz for e in self.errors])
        self.arm = ArmMotion(
            rng["arm"],
            config.still_until_s,
            settings=config.arm,
            heading_rad=None if config.heading_deg is None else np.radians(config.heading_deg),
            palm_path=palm_path,
            side=self.hand.side,
        )
        self.disturbances = list(config.magnetic_disturbances)
        if config.random_magnetic_disturbance:
            self.disturbances.append(random_disturbance(rng["disturbance"], config.still_until_s + 2.0, t[-1] - 1.0))
        self.earth_field_uT = earth_field_enu(config.field_total_uT, config.inclination_deg)
        # The sources are placed relative to the hand at rest: the posture at t = 0, held still.
        t_rest = t[:4]
        rest_wrist = None if rest_wrist_rad is None else np.tile(np.asarray(rest_wrist_rad, float), (4, 1))
        rest = self._kinematics(t_rest, np.tile(np.asarray(rest_angles_rad, float), (4, 1)), rest_wrist)
        self.local_field = _local_field(config, rest, self.arm, t, self.segments, rng["table"])
        # Drawn IMU by IMU in the order simulate() always drew them: the same seed gives the same counts.
        self._noise = [draw_noise(e, config.errors, config.rate_hz, self.n_frames, rng["noise"], mirror=left)
                       for e in self.errors]
        s_count = len(self.segments)
        self._missed = None
        if config.imu_miss_rate > 0:
            self._missed = rng["misses"].random((self.n_frames, s_count)) < config.imu_miss_rate
        self.keep = np.ones(self.n_frames, dtype=bool)
        if config.frame_drop_rate > 0:
            self.keep = (rng["drops"].random(self.n_frames) >= config.frame_drop_rate) | (t < config.still_until_s)
        self.glove = GloveInfo(
            serial_number=config.serial_number,
            firmware_version=f"sim-{__version__}",
            layout=config.layout if config.sensor_segments is None else "custom",
            sensor_segments=self.segments,
            rate_hz=config.rate_hz,
            gyr_full_scale_dps=config.gyr_full_scale_dps,
            acc_full_scale_g=config.acc_full_scale_g,
            mag_lsb_uT=config.mag_lsb_uT,
            hand=self.hand.side if config.glove_says_side else "unknown",
        )

    def _kinematics(self, t_s, angles_rad, wrist_rad) -> GloveKinematics:
        arm = self.arm.with_wrist(t_s if wrist_rad is not None else None, wrist_rad)
        return GloveKinematics(t_s, angles_rad, self.hand, self.segments, self._mounting, arm)

    def _field_at(self, tt: np.ndarray) -> np.ndarray:
        out = np.broadcast_to(self.earth_field_uT, (tt.size, 3)).copy()
        for d in self.disturbances:
            out += d.field_at(tt)
        return out

    def frames(self, first: int, stop: int, motion_first: int, angles_rad, wrist_rad=None) -> FrameBlock:
        """Frames ``first .. stop - 1`` for the joint trajectory sampled at frames ``motion_first ..``.

        ``angles_rad`` (M, 20) (and ``wrist_rad`` (M, 2) when the simulation has a wrist) are the trajectory at
        frames ``motion_first .. motion_first + M - 1``, which must cover ``first .. stop - 1``; a margin of a few
        dozen frames on each side (where the session has them) makes the spline there equal to the whole
        session's to far below one count.
        """
        if not 0 <= first < stop <= self.n_frames:
            raise ValueError(f"frames {first}..{stop - 1} outside 0..{self.n_frames - 1}")
        angles = np.asarray(angles_rad, dtype=float)
        m = angles.shape[0]
        if motion_first > first or motion_first + m < stop or angles.shape != (m, N_JOINTS) or m < 4:
            raise ValueError(f"a trajectory of {m} samples from frame {motion_first} does not cover frames "
                             f"{first}..{stop - 1}")
        if self.with_wrist != (wrist_rad is not None):
            raise ValueError("wrist angles must be given exactly when the simulation has a wrist")
        if not np.all(np.isfinite(angles)) or (wrist_rad is not None and not np.all(np.isfinite(wrist_rad))):
            raise ValueError("the joint trajectory contains NaN or infinity")
        kin = self._kinematics(self.t_s[motion_first:motion_first + m], angles, wrist_rad)
        rows = slice(first, stop)
        gyr, acc, mag, now = true_readings(kin, self.t_s[rows], self._field_at, local_field=self.local_field)
        k = stop - first
        s_count = len(self.segments)
        raw = {name: np.empty((k, s_count, 3), dtype=np.int16) for name in ("gyr", "acc", "mag")}
        status = np.zeros((k, s_count), dtype=np.uint8)
        glove = self.glove
        for s, err in enumerate(self.errors):
            g, a, mm = apply_errors(gyr[:, s], acc[:, s], mag[:, s], err, self._noise[s].window(rows))
            raw["gyr"][:, s], sat_g = quantise(g, glove.gyr_lsb_per_rad_s)
            raw["acc"][:, s], sat_a = quantise(a, glove.acc_lsb_per_m_s2)
            raw["mag"][:, s], sat_m = quantise(mm, 1.0 / glove.mag_lsb_uT)
            status[:, s] |= np.where(sat_g, STATUS_GYR_SATURATED, 0).astype(np.uint8)
            status[:, s] |= np.where(sat_a, STATUS_ACC_SATURATED, 0).astype(np.uint8)
            status[:, s] |= np.where(sat_m, STATUS_MAG_OVERFLOW, 0).astype(np.uint8)
        if self._missed is not None:
            missed = self._missed[rows]
            for name in raw:
                raw[name][missed] = 0
            status[missed] = STATUS_MISSING
        return FrameBlock(first, raw["gyr"], raw["acc"], raw["mag"], status, self.keep[rows].copy(), gyr, acc, mag,
                          now.rotation, now.palm_rotation)

    def details(self) -> dict:
        """What was drawn, for the ground truth's ``details``."""
        return {
            "simulator_version": __version__,
            "hand": json.loads(self.hand.to_json()),
            "config": _config_dict(self.config),
            "imu_errors": [e.to_dict() for e in self.errors],
            "earth_field_uT": self.earth_field_uT.tolist(),
            "gravity_m_s2": GRAVITY_M_S2,
            "heading_rad": self.arm.heading_rad,
            "magnetic_disturbances": [asdict(d) for d in self.disturbances],
            **({} if self.local_field is None else {"field_sources": [asdict(s) for s in self.local_field.sources]}),
            "frames_dropped": int(self.n_frames - self.keep.sum()),
        }

    def recording(self, angles_rad, wrist_rad=None, gesture_labels=None, phase_labels=None, rep_index=None,
                  source: str = "") -> Recording:
        """The whole session for the trajectory ``angles_rad`` (n_frames, 20) (and ``wrist_rad``), with its truth."""
        n = self.n_frames
        angles = np.asarray(angles_rad, dtype=float)
        block = self.frames(0, n, 0, angles, wrist_rad)
        keep = block.keep
        frame_no = np.arange(n)[keep]
        truth = GroundTruth(
            joint_names=JOINT_NAMES,
            angles_rad=angles[keep],
            sensor_quat_wxyz=quat.from_matrix(block.sensor_rotation)[keep],
            palm_quat_wxyz=quat.from_matrix(block.palm_rotation)[keep],
            gyr_rad_s=block.true_gyr_rad_s[keep],
            acc_m_s2=block.true_acc_m_s2[keep],
            mag_uT=block.true_mag_uT[keep],
            gesture_labels=_labels(gesture_labels, n)[keep],
            phase_labels=_labels(phase_labels, n)[keep],
            rep_index=(np.full(n, -1) if rep_index is None else np.asarray(rep_index, dtype=np.int64))[keep],
            details=self.details(),
        )
        return Recording(
            glove=self.glove,
            device_timestamp_us=np.rint(frame_no * 1e6 / self.config.rate_hz).astype(np.int64),
            seq=(frame_no % 65536).astype(np.uint16),
            raw_gyr=block.raw_gyr[keep],
            raw_acc=block.raw_acc[keep],
            raw_mag=block.raw_mag[keep],
            imu_status=block.imu_status[keep],
            truth=truth,
            source=source,
        )


def simulate(
    t_s: np.ndarray,
    angles_rad: np.ndarray,
    config: SimulationConfig,
    wrist_rad: np.ndarray | None = None,
    gesture_labels=None,
    phase_labels=None,
    rep_index=None,
    source: str = "",
    palm_path=None,
) -> Recording:
    """Simulate the glove for one joint trajectory sampled at the glove's own rate.

    Parameters
    ----------
    t_s : (N,) uniform sample times in seconds at ``config.rate_hz``, starting at 0.
    angles_rad : (N, 20) joint angles in :data:`JOINT_NAMES` order.
    wrist_rad : (N, 2) wrist flexion and radial deviation, or None for a wrist at rest.
    gesture_labels, phase_labels, rep_index : (N,) per-sample labels kept in the ground truth.
    palm_path : optional deliberate rotation of the forearm over time (see :class:`ArmMotion`).

    Returns the recording: raw counts, the glove description and the ground truth for every frame kept.
    """
    t = np.asarray(t_s, dtype=float)
    angles = np.asarray(angles_rad, dtype=float)
    n = t.size
    if t.ndim != 1 or n < 4:
        raise ValueError("t_s must be (N,) with at least 4 samples")
    if angles.shape != (n, N_JOINTS):
        raise ValueError(f"angles_rad must be (N, 20) with N = {n}, got {angles.shape}")
    if not (np.all(np.isfinite(angles)) and np.all(np.isfinite(t))):
        raise ValueError("the joint trajectory contains NaN or infinity")
    dt = 1.0 / config.rate_hz
    if abs(t[0]) > 1e-9 or np.max(np.abs(np.diff(t) - dt)) > 1e-6 * dt + 1e-9:
        raise ValueError(f"t_s must start at 0 and be uniform at {config.rate_hz} Hz")
    wrist = None if wrist_rad is None else np.asarray(wrist_rad, dtype=float)
    sim = GloveSimulation(n, config, angles[0], None if wrist is None else wrist[0], with_wrist=wrist is not None,
                          palm_path=palm_path)
    return sim.recording(angles, wrist, gesture_labels, phase_labels, rep_index, source=source)


def _local_field(config: SimulationConfig, kin: GloveKinematics, arm: ArmMotion, t: np.ndarray, segments,
                 rng: np.random.Generator) -> LocalField | None:
    """The local sources of a configuration, placed relative to the hand at rest; None when there are none."""
    if not (config.dipole_sources or config.source_placements or config.steel_table is not None):
        return None
    c, s = np.cos(arm.heading_rad), np.sin(arm.heading_rad)
    rest_rot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    rest_origin = np.array([0.0, 0.0, arm.settings.table_height_m])
    # The palm's IMU at the first sample (the reference pose), in the rest frame.
    palm = segments.index("palm") if "palm" in segments else 0
    palm_rest = rest_rot.T @ (kin.at(t[:1]).position_m[0, palm] - rest_origin)
    placed = tuple(
        placed_source(p.kind, p.distance_m, palm_rest, p.moving, config.still_until_s, p.period_s)
        for p in config.source_placements
    )
    return LocalField(config.dipole_sources + placed, config.steel_table, rest_rot, rest_origin, rng)


def _config_dict(config: SimulationConfig) -> dict:
    d = asdict(config)
    d["errors"] = asdict(config.errors)
    # Without local sources the recorded configuration stays what it was before they existed (same files).
    for key, empty in (("dipole_sources", ()), ("source_placements", ()), ("steel_table", None)):
        if getattr(config, key) == empty:
            d.pop(key)
    return json.loads(json.dumps(d, default=list))


def imu_errors_of(rec: Recording) -> list[ImuErrors]:
    """The errors each IMU of a simulated recording was given (for calibration tests)."""
    if rec.truth is None:
        raise ValueError("not a simulated recording: it has no ground truth")
    return [ImuErrors.from_dict(d) for d in rec.truth.details["imu_errors"]]
