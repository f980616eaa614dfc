"""How sure a joint angle is: the threshold of "estimated", and orientation errors propagated to joints.

Every joint angle the solvers give travels with its 1-SD uncertainty in radians (``angles_sd_rad``,
``docs/joint-uncertainty.md``). A joint whose SD exceeds :data:`ESTIMATED_SD_RAD` is *estimated*, not
measured: the GUI, history and report say so.

The full layout's SD (:func:`full_layout_sd`) propagates each IMU's orientation error through the relative
orientation and the decomposition (:mod:`glove.solver.geometry`). Error model (:class:`ImuErrorModel`): the
orientation of the IMU on segment ``s`` is off by a small rotation ``eps_s`` in the segment's own frame
(``R_true = R_est exp([eps_s])``; x along the bone, y the flexion axis, z out of the back of the finger),
zero mean, independent between IMUs, with per-axis variances ``v_s = (v_x, v_y, v_z)`` shared by the IMUs of a
class (palm, thumb, finger proximal phalanx, finger middle phalanx). An error fixed in the segment's frame
(what alignment leaves of a mounting error, a heading offset learnt at the reference pose) turns with the
segment, which is why a finger's abduction gets less sure as it flexes: at 90 deg of MCP flexion the
proximal IMU's roll error about the bone is an abduction error. With ``rel = palm <- segment``:

- the palm-relative error of segment ``s`` is ``delta = rel eps_s - eps_palm`` (palm frame); a digit's root
  joints (abduction ``a``, flexion ``b``) are the least-squares pair on the two axes they turn the segment
  about, ``A = [abduction axis, flexion axis]`` (palm frame): ``(da, db) = pinv(A) delta``, so
  ``var_a = sum_k (p_a . rel_k)^2 v_s,k + sum_k p_a,k^2 v_palm,k`` (``p_a``: the row of ``pinv(A)``);
- a joint between two IMU segments turns about the proximal segment's y axis, so to first order
  ``d theta = eps_distal,y - eps_proximal,y`` and ``var = v_prox,y + v_dist,y``;
- a DIP no IMU observes follows the coupling of active motion (:mod:`glove.synergy.dip`):
  ``var = dip_sd^2 + (2/3)^2 var_PIP``.

Each measured joint also carries a residual variance of its own (``joint_sd_deg``): what the IMU model does
not explain, such as the hand model's joint axes differing from the hand's. Every variance is linear in the
model's 12 + 20 parameters (:func:`full_layout_design`), so they are fitted by non-negative least squares on
squared joint errors, then scaled by one factor fitted on coverage; the shipped values
(:data:`FULL_LAYOUT_IMU_ERROR`) were chosen by ``glove-rehab bench uncertainty --fit``, and its
cross-validated coverage figures are on held-out subjects and patients (``docs/joint-uncertainty.md``). The
earth frame drops out: only palm-relative rotations enter, which are all the solvers see.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from glove.hand_model.joints import FINGERS, JOINT_NAMES, N_JOINTS, indices
from glove.solver.geometry import DigitGeometry, segment_axes, segment_rotations
from glove.synergy.dip import DIP_COUPLING, dip_sd_rad

ESTIMATED_SD_RAD = float(np.radians(5.0))
"""A joint angle whose SD exceeds this (5 deg, rad) is "estimated", not "measured": the project's default
(agreed between the branches), of the order of the reading error usually allowed a goniometer on a finger joint, so that
"measured" means "as good as the therapist's own instrument". No measured joint of the full layout comes
near it (about 1.5-2 deg, ``docs/joint-uncertainty.md``); every DIP is above it."""

_PIP = indices(f"{f}_pip_flex" for f in FINGERS)
_DIP = indices(f"{f}_dip_flex" for f in FINGERS)


def is_estimated(sd_rad) -> np.ndarray:
    """Bool array (shape of ``sd_rad``): the angle is estimated (SD above :data:`ESTIMATED_SD_RAD`, or unknown)."""
    sd = np.asarray(sd_rad, dtype=float)
    return ~(sd <= ESTIMATED_SD_RAD)  # NaN (no SD) counts as estimated


IMU_CLASSES = ("palm", "thumb", "proximal", "middle")
"""Classes of IMUs sharing one error model: the palm, the thumb's bones, the fingers' proximal phalanges, the
fingers' middle (and distal) phalanges."""

AXES = ("x", "y", "z")


def imu_class(segment: str) -> str:
    """The :data:`IMU_CLASSES` entry of the IMU on ``segment``."""
    if segment == "palm":
        return "palm"
    if segment.startswith("thumb_"):
        return "thumb"
    return "proximal" if segment.endswith("_proximal") else "middle"


@dataclass(frozen=True)
class ImuErrorModel:
    """Per-axis RMS orientation error of each IMU class, in the segment's frame (see the module docstring).

    Attributes
    ----------
    sd_deg : dict of str to tuple of 3 float
        ``{class: (x, y, z)}`` RMS error about each axis of the segment's frame, degrees.
    joint_sd_deg : dict of str to float
        Residual SD of each measured joint (JOINT_NAMES), degrees; missing joints have none.
    """

    sd_deg: dict
    joint_sd_deg: dict = field(default_factory=dict)

    def variances_rad2(self) -> np.ndarray:
        """Parameter vector (32,) rad^2: 12 IMU terms (classes in :data:`IMU_CLASSES` order, axes x, y, z within
        each), then one residual per joint in JOINT_NAMES order."""
        imu = np.radians(np.array([self.sd_deg[c] for c in IMU_CLASSES], dtype=float)).reshape(-1) ** 2
        joint = np.radians(np.array([self.joint_sd_deg.get(n, 0.0) for n in JOINT_NAMES], dtype=float)) ** 2
        return np.concatenate([imu, joint])

    def scaled(self, factor: float) -> "ImuErrorModel":
        """The same model with every SD (each IMU axis and each joint's residual) times ``factor``: every joint's
        SD of :func:`full_layout_sd` but the DIPs' then scales by ``factor`` exactly (the variances are linear
        in the parameters)."""
        return ImuErrorModel.from_variances(self.variances_rad2() * float(factor) ** 2)

    @staticmethod
    def from_variances(v_rad2: np.ndarray) -> "ImuErrorModel":
        sd = np.degrees(np.sqrt(np.maximum(np.asarray(v_rad2, dtype=float), 0.0)))
        imu = sd[: 3 * len(IMU_CLASSES)].reshape(len(IMU_CLASSES), 3)
        return ImuErrorModel(
            {c: tuple(float(round(x, 3)) for x in imu[i]) for i, c in enumerate(IMU_CLASSES)},
            {n: float(round(x, 3)) for n, x in zip(JOINT_NAMES, sd[3 * len(IMU_CLASSES) :]) if x > 0},
        )


FULL_LAYOUT_IMU_ERROR = ImuErrorModel(
    {
        "palm": (1.226, 0, 0), "thumb": (0.664, 0.614, 0),
        "proximal": (1.797, 0, 0), "middle": (0, 0.968, 0),
    },
    {
        "thumb_tmc_flex": 0.315, "thumb_ip_flex": 0.586, "index_mcp_flex": 0.553, "index_pip_flex": 0.982,
        "middle_mcp_flex": 0.445, "middle_mcp_abd": 0.725, "middle_pip_flex": 1.13, "ring_mcp_flex": 0.714,
        "ring_mcp_abd": 0.225, "ring_pip_flex": 1.043, "little_mcp_flex": 0.626, "little_mcp_abd": 0.572,
    },
)  # fmt: skip
"""The full layout's error model as shipped: ``glove-rehab bench uncertainty --fit --subjects s1,s2,s3,s4,s5
--repetitions-per-subject 4 --patients 10 --patient-seed 5000`` (``fitted_on_all``,
:func:`glove.benchmarks.uncertainty.fit_full_sd_model`): the variances by non-negative least squares on all
five CyberGlove subjects and ten simulated patients, then every SD times 0.976, the factor whose coverage
comes closest to the targets with real and simulated motion weighing the same (least squares matches the
variance of heavy-tailed errors, which over-covers within 1 SD). Zeros are axes whose errors the fit found no
trace of. Before (fitted on s1-s3 only, no factor): 64 % / 90 % within 1 / 2 SD on the other two subjects,
cross-validated 70 / 94 real and 75 / 95 simulated; now, cross-validated (each fold's model fitted on the
others), 68 / 93 and 72 / 94 (``docs/joint-uncertainty.md``). All five subjects are in the fit, so "as
shipped" can no longer score real motion: the cross-validated figure is the one to go by."""

FULL_LAYOUT_FIT_DATA = {"subjects": ("s1", "s2", "s3", "s4", "s5"), "repetitions_per_subject": 4,
                        "patient_seeds": tuple(range(5000, 5010))}
"""What :data:`FULL_LAYOUT_IMU_ERROR` was fitted on (``bench uncertainty`` scores it on the rest only)."""


def _param(cls: str, axis: int) -> int:
    return IMU_CLASSES.index(cls) * 3 + axis


def _pinv_3x2(a: np.ndarray) -> np.ndarray:
    """``pinv(A) = (A^T A)^-1 A^T`` (N, 2, 3) of full-rank (N, 3, 2) matrices (the two axes never align)."""
    g = np.einsum("nki,nkj->nij", a, a)
    det = g[:, 0, 0] * g[:, 1, 1] - g[:, 0, 1] * g[:, 1, 0]
    inv = np.stack([np.stack([g[:, 1, 1], -g[:, 0, 1]], -1),
                    np.stack([-g[:, 1, 0], g[:, 0, 0]], -1)], -2) / det[:, None, None]
    return inv @ np.swapaxes(a, -1, -2)


def full_layout_design(geometry: dict[str, DigitGeometry], sensor_segments, theta: np.ndarray) -> np.ndarray:
    """Coefficients ``C`` (N, 20, 32) with ``var(theta_j) = C[:, j] @ v`` for the measured joints (DIP rows 0),
    ``v`` = :meth:`ImuErrorModel.variances_rad2`.

    Parameters
    ----------
    geometry
        :func:`glove.solver.geometry.digit_geometry` of the hand.
    sensor_segments
        Segment of each IMU (the palm among them); a joint between no two of them keeps zero rows.
    theta : np.ndarray, shape (N, 20)
        Postures (rad): they set each segment's rotation and axes.
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    segs = set(sensor_segments)
    n_imu = 3 * len(IMU_CLASSES)
    c = np.zeros((theta.shape[0], N_JOINTS, n_imu + N_JOINTS))
    for d, g in geometry.items():
        first = g.segments[0]
        if first in segs:
            rel = segment_rotations(geometry, theta, [first])[:, 0]  # (N, 3, 3) palm <- segment
            abd_axis, flex_axis = segment_axes(geometry, theta, [first])
            a = np.stack([np.broadcast_to(abd_axis[0], flex_axis[:, 0].shape), flex_axis[:, 0]], axis=-1)
            p = _pinv_3x2(a)  # (N, 2, 3)
            c[:, g.abd, n_imu + g.abd] = c[:, g.flex[0], n_imu + g.flex[0]] = 1.0
            for row, j in ((0, g.abd), (1, g.flex[0])):
                on_seg = np.einsum("ni,nik->nk", p[:, row], rel) ** 2  # (p . rel_k)^2
                for k in range(3):
                    c[:, j, _param(imu_class(first), k)] += on_seg[:, k]
                    c[:, j, _param("palm", k)] += p[:, row, k] ** 2
        for k in (1, 2):
            if g.segments[k] in segs and g.segments[k - 1] in segs:
                c[:, g.flex[k], n_imu + g.flex[k]] = 1.0
                c[:, g.flex[k], _param(imu_class(g.segments[k - 1]), 1)] += 1.0
                c[:, g.flex[k], _param(imu_class(g.segments[k]), 1)] += 1.0
    return c


def full_layout_sd(
    geometry: dict[str, DigitGeometry], sensor_segments, theta: np.ndarray,
    error: ImuErrorModel = FULL_LAYOUT_IMU_ERROR, measured_dips: tuple[str, ...] = (),
) -> np.ndarray:
    """1-SD (N, 20) rad of the full layout's joint angles ``theta`` (N, 20) under the module's error model.

    Parameters
    ----------
    geometry
        :func:`glove.solver.geometry.digit_geometry` of the hand.
    sensor_segments
        Segment of each IMU (the palm among them).
    theta : np.ndarray, shape (N, 20)
        The solver's joint angles (rad).
    error
        The IMUs' error model.
    measured_dips
        Fingers whose distal phalanx carries an IMU (their DIP is measured, not coupled).
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    var = full_layout_design(geometry, sensor_segments, theta) @ error.variances_rad2()
    for f, p, j in zip(FINGERS, _PIP, _DIP):
        if f not in measured_dips:
            var[:, j] = dip_sd_rad(f, theta[:, p]) ** 2 + DIP_COUPLING**2 * var[:, p]
    return np.sqrt(var)


def synergy_laplace_sd(solver, theta: np.ndarray) -> np.ndarray:
    """First-version 1-SD (N, 20) rad of a :class:`glove.solver.synergy_solver.SynergySolver`'s MAP postures ``theta``.

    The Laplace approximation of the MAP problem at its optimum: ``Cov_u = (w^2 J_s^T J_s + I)^-1`` in the
    whitened subspace (``J_s``: the subspace Jacobian, ``w``: the orientation weight), mapped to the joints
    with ``dtheta/du``, plus the prior variance of the components the subspace leaves out (a joint direction
    no IMU and no kept component covers keeps its prior spread: large, never zero). Written by branch
    ``uncert`` so that the pipeline and ``bench uncertainty`` have a reduced-layout SD; branch ``prior``
    owns the solver and replaces it with its calibrated posterior.
    """
    theta = np.atleast_2d(np.asarray(theta, dtype=float))
    js = solver._w * solver._subspace_jacobian(theta)  # (N, 3S', K)
    k = js.shape[-1]
    hess = np.einsum("nrk,nrl->nkl", js, js) + np.eye(k)
    cov_u = np.linalg.inv(hess)
    t = np.broadcast_to(solver._dtheta_du(theta), (theta.shape[0], N_JOINTS, k))
    var = np.einsum("njk,nkl,njl->nj", t, cov_u, t)
    full = solver.model.covariance(N_JOINTS)
    kept = solver.model.covariance(solver.n_components)
    left_out = np.clip(np.diag(full - kept), 0.0, None)
    var = var + left_out[None]
    # No IMU sees a DIP: whatever the prior says of DIP given PIP was learnt from the CyberGlove software's own
    # DIP function, so a DIP is never surer than the published coupling's spread across people.
    var[:, _DIP] += dip_sd_rad("index", theta[:, _PIP]) ** 2
    return np.sqrt(var)
