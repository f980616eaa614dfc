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
from :func:`~glove.kinematics.forward` of the left hand (the mirror image of the right hand's, with the same
joint angles), its arm moves as the mirror image of a right arm (:class:`~glove.simulator.arm.ArmMotion`),
its glove is the mirror image of the same seed's right glove (:meth:`ImuErrors.mirrored`), and every reading
is computed from those poses in the one real world (gravity, the earth's field, dipoles at their world
positions), so the pipeline's mirror of a left glove is checked by an independent path (``docs/hands.md``).

then the MPU9250 error model (:mod:`glove.imu_model`), int16 quantisation and saturation, and optionally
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
from glove.device import STATUS_ACC_SATURATED, STATUS_GYR_SATURATED, STATUS_MAG_OVERFLOW, STATUS_MISSING, GloveInfo
from glove.hand import Hand, hand_from_size
from glove.handedness import check_side
from glove.imu_model import ImuErrors, Mpu9250ErrorModel, corrupt, draw_errors, quantise
from glove.joints import JOINT_NAMES, N_JOINTS, SEGMENT_INDEX
from glove.kinematics import forward, sensor_offset_m
from glove.layouts import layout_segments
from glove.recording import GroundTruth, Recording
from glove.simulator.arm import ArmMotion, ArmMotionSettings
from glove.simulator.field_sources import DipoleSource, LocalField, SourcePlacement, SteelTable, placed_source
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
    segments = config.segments()
    hand = config.hand()
    rng = _streams(config.seed, config.glove_seed)
    errors = [draw_errors(config.errors, rng["errors"]) for _ in segments]
    left = hand.side == "left"
    if left:
        # A left glove is the mirror image of the same seed's right glove: each IMU's imperfections and its
        # mounting on the segment (F M F) mirrored (ImuErrors.mirrored).
        errors = [e.mirrored() for e in errors]
    mounting = np.array([e.mounting_quat_wxyz for e in errors])
    arm = ArmMotion(
        rng["arm"],
        config.still_until_s,
        wrist_t_s=t if wrist_rad is not None else None,
        wrist_rad=wrist_rad,
        settings=config.arm,
        heading_rad=None if config.heading_deg is None else np.radians(config.heading_deg),
        palm_path=palm_path,
        side=hand.side,
    )
    kin = GloveKinematics(t, angles, hand, segments, mounting, arm)
    disturbances = list(config.magnetic_disturbances)
    if config.random_magnetic_disturbance:
        disturbances.append(random_disturbance(rng["disturbance"], config.still_until_s + 2.0, t[-1] - 1.0))
    b_earth = earth_field_enu(config.field_total_uT, config.inclination_deg)

    def field_at(tt: np.ndarray) -> np.ndarray:
        out = np.broadcast_to(b_earth, (tt.size, 3)).copy()
        for d in disturbances:
            out += d.field_at(tt)
        return out

    local = _local_field(config, kin, arm, t, segments, rng["table"])
    gyr, acc, mag, now = true_readings(kin, t, field_at, local_field=local)

    glove = GloveInfo(
        serial_number=config.serial_number,
        firmware_version=f"sim-{__version__}",
        layout=config.layout if config.sensor_segments is None else "custom",
        sensor_segments=segments,
        rate_hz=config.rate_hz,
        gyr_full_scale_dps=config.gyr_full_scale_dps,
        acc_full_scale_g=config.acc_full_scale_g,
        mag_lsb_uT=config.mag_lsb_uT,
        hand=hand.side if config.glove_says_side else "unknown",
    )
    s_count = len(segments)
    raw = {k: np.empty((n, s_count, 3), dtype=np.int16) for k in ("gyr", "acc", "mag")}
    status = np.zeros((n, s_count), dtype=np.uint8)
    for s, err in enumerate(errors):
        g, a, m = corrupt(gyr[:, s], acc[:, s], mag[:, s], err, config.errors, config.rate_hz, rng["noise"],
                          mirror_noise=left)
        raw["gyr"][:, s], sat_g = quantise(g, glove.gyr_lsb_per_rad_s)
        raw["acc"][:, s], sat_a = quantise(a, glove.acc_lsb_per_m_s2)
        raw["mag"][:, s], sat_m = quantise(m, 1.0 / glove.mag_lsb_uT)
        status[:, s] |= np.where(sat_g, STATUS_GYR_SATURATED, 0).astype(np.uint8)
        status[:, s] |= np.where(sat_a, STATUS_ACC_SATURATED, 0).astype(np.uint8)
        status[:, s] |= np.where(sat_m, STATUS_MAG_OVERFLOW, 0).astype(np.uint8)
    if config.imu_miss_rate > 0:
        missed = rng["misses"].random((n, s_count)) < config.imu_miss_rate
        for k in raw:
            raw[k][missed] = 0
        status[missed] = STATUS_MISSING

    keep = np.ones(n, dtype=bool)
    if config.frame_drop_rate > 0:
        keep = (rng["drops"].random(n) >= config.frame_drop_rate) | (t < config.still_until_s)
    frame_no = np.arange(n)[keep]

    palm_q = quat.from_matrix(now.palm_rotation)
    details = {
        "simulator_version": __version__,
        "hand": json.loads(hand.to_json()),
        "config": _config_dict(config),
        "imu_errors": [e.to_dict() for e in errors],
        "earth_field_uT": b_earth.tolist(),
        "gravity_m_s2": GRAVITY_M_S2,
        "heading_rad": arm.heading_rad,
        "magnetic_disturbances": [asdict(d) for d in disturbances],
        **({} if local is None else {"field_sources": [asdict(s) for s in local.sources]}),
        "frames_dropped": int(n - keep.sum()),
    }
    truth = GroundTruth(
        joint_names=JOINT_NAMES,
        angles_rad=angles[keep],
        sensor_quat_wxyz=quat.from_matrix(now.rotation)[keep],
        palm_quat_wxyz=palm_q[keep],
        gyr_rad_s=gyr[keep],
        acc_m_s2=acc[keep],
        mag_uT=mag[keep],
        gesture_labels=_labels(gesture_labels, n)[keep],
        phase_labels=_labels(phase_labels, n)[keep],
        rep_index=(np.full(n, -1) if rep_index is None else np.asarray(rep_index, dtype=np.int64))[keep],
        details=details,
    )
    return Recording(
        glove=glove,
        device_timestamp_us=np.rint(frame_no * 1e6 / config.rate_hz).astype(np.int64),
        seq=(frame_no % 65536).astype(np.uint16),
        raw_gyr=raw["gyr"][keep],
        raw_acc=raw["acc"][keep],
        raw_mag=raw["mag"][keep],
        imu_status=status[keep],
        truth=truth,
        source=source,
    )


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
