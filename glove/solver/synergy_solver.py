"""Reduced layouts: inverse kinematics in the synergy subspace (paper eqs. 26-28) as a MAP estimate.

Unknowns: whitened subspace coordinates ``u`` of the independent joints, ``theta_free = mu + M S^(1/2) u``
(M: principal directions of the synergy model, S: their variances; the finger DIPs follow from PIP, see
``dip=``). For each frame the solver minimises

    sum_s |log(R_meas_s R_s(theta)^T)|^2 / sigma^2  +  |u|^2  +  sum_j (theta_j - clip(theta_j))^2 / sigma_lim^2

(orientation residuals of every IMU segment against the model's, the Gaussian synergy prior, and a stiff
penalty outside the joint range) by Levenberg-Marquardt with the subspace Jacobian ``J_s = J · dtheta/du``
(``J``: geometric angular Jacobians, paper eq. 28), and clips the result to the range.

Start: the closed-form MAP of the linearised problem. One IMU on a digit shows exactly two numbers, the root
abduction and a flexion sum (:mod:`glove.solver.geometry`), so with the Gaussian prior the linearised MAP is
a Gaussian conditional; LM then only corrects for the noise model, the DIP curve and the limits (1-3
iterations). ``warm_start=True`` starts from the previous frame's solution instead (measured: more
iterations, the same answer); it makes :meth:`solve` a loop over frames.

Flexion sums can pass 180 deg (a ring finger's MCP + PIP), where an orientation alone cannot tell +190 from
-170 deg. The solver unwraps each sum causally, frame to frame, from a first frame placed on the branch
nearest the prior mean; :meth:`solve` and :meth:`step` share that state, so feeding frames one by one or in
blocks gives the same numbers as one call (to rounding, 1e-12 rad; held by a test).

Each frame's unwrapping, closed-form start, LM and posterior run compiled (:mod:`glove.solver.ik_numba`, frame
by frame) for the default DIP rule without warm start; the numpy code here, vectorised over frames, is the
reference it is tested against (``backend='numpy'``) and runs the other options.
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.hand import Hand
from glove.hand_model.joints import FINGERS, N_JOINTS, indices
from glove.hardware.layouts import validate_segments
from glove.solver.geometry import (
    abduction_and_flexion,
    digit_geometry,
    rotation_log,
    segment_axes,
    segment_position,
    segment_rotations,
)  # fmt: skip
from glove.synergy.dip import DIP_COUPLING, dip_from_pip, dip_sd_rad
from glove.synergy.model import SynergyModel, load_synergy_model

DIP_RULES = ("curve", "coupling", "synergy")
DEFAULT_NOISE_DEG = 2.0
"""Default RMS orientation error of each IMU (degrees), as an EKF gives in motion."""
NOISE_FLOOR_DEG = 0.05
LIMIT_SIGMA_DEG = 0.25
SD_SCALE = 1.4
"""Factor on the Laplace posterior SD (see :meth:`SynergySolver.solve_with_sd`) of a prior fitted on real
hands: the grasp component's factor of :data:`glove.solver.mixture.SD_SCALES`, chosen on calibration data."""

_PIP = indices(f"{f}_pip_flex" for f in FINGERS)
_DIP = indices(f"{f}_dip_flex" for f in FINGERS)


def _rows_times(x: np.ndarray, m: np.ndarray) -> np.ndarray:
    """``x @ m.T`` for rows ``x`` (N, a) and a matrix ``m`` (b, a), one row at a time: a 2-D product over all
    frames at once would let BLAS block the rows differently for different N, and live (N = 1) would no
    longer give bit-identical numbers to batch."""
    return np.matmul(m[None], x[:, :, None])[:, :, 0]


class SynergySolver:
    """MAP joint angles from the orientations of any set of IMU segments under the synergy prior.

    Parameters
    ----------
    hand
        The hand model (its rest directions; orientations do not depend on lengths).
    sensor_segments
        Segment of each IMU (the palm among them), in the order of the orientations given to :meth:`solve`.
    model
        The synergy model (default: ``resources/synergy_model.json``).
    noise_deg
        RMS orientation error of each IMU, degrees (weights the data against the prior).
    n_components
        Principal components kept (default: the model's ``n_components``).
    dip
        ``'coupling'`` (default: the published DIP-PIP coupling of active motion,
        :func:`glove.synergy.dip.dip_from_pip`, with its spread :func:`glove.synergy.dip.dip_sd_rad` in the SD),
        ``'curve'`` (the model's DIP(PIP) curve: the CyberGlove software's own function, not a measurement) or
        ``'synergy'`` (the DIPs are joints of the Gaussian prior like any other, learnt from the same columns).
        The last two score best against the CyberGlove's DIP columns because those columns are that function
        (``resources/layout_optimisation.md``); a simulated fist's DIPs (2/3 PIP) ``'synergy'``, the default
        before issue 11, read 40-60 deg short.
    max_iter, tol_rad
        LM iterations per frame at most; a frame stops when no joint moves more than ``tol_rad``.
    warm_start
        Start each frame from the previous frame's solution instead of the closed-form MAP.
    sd_scale
        Factor on the Laplace posterior SD of :meth:`solve_with_sd` (default :data:`SD_SCALE`).
    backend
        ``'numba'`` (the per-frame LM and posterior compiled, :mod:`glove.solver.ik_numba`; ``dip='coupling'``
        without warm start only), ``'numpy'`` (the readable reference, vectorised over frames) or ``'auto'``
        (numba where it applies and loads). The two agree to rounding (``tests/glove/test_solver_reference.py``).
    """

    def __init__(
        self,
        hand: Hand,
        sensor_segments,
        model: SynergyModel | None = None,
        noise_deg: float = DEFAULT_NOISE_DEG,
        n_components: int | None = None,
        dip: str = "coupling",
        max_iter: int = 10,
        tol_rad: float = 1e-5,
        warm_start: bool = False,
        sd_scale: float | None = None,
        backend: str = "auto",
    ):
        self.sensor_segments = validate_segments(sensor_segments)
        if dip not in DIP_RULES:
            raise ValueError(f"dip must be one of {DIP_RULES}, got {dip!r}")
        if not noise_deg >= 0:
            raise ValueError(f"noise_deg must be >= 0, got {noise_deg}")
        self.hand = hand
        self.model = model if model is not None else load_synergy_model()
        self.noise_deg = float(noise_deg)
        self.dip = dip
        self.max_iter = int(max_iter)
        self.tol_rad = float(tol_rad)
        self.warm_start = bool(warm_start)
        sd_scale = SD_SCALE if sd_scale is None else sd_scale
        if not sd_scale > 0:
            raise ValueError(f"sd_scale must be > 0, got {sd_scale}")
        self._geometry = digit_geometry(hand)
        self._sensors = [i for i, s in enumerate(self.sensor_segments) if s != "palm"]
        self._segs = [self.sensor_segments[i] for i in self._sensors]
        k = self.model.n_components if n_components is None else int(n_components)
        self.n_components = k

        # Joints the subspace parameterises; the DIPs follow PIP unless dip == 'synergy'.
        self._free = list(range(N_JOINTS)) if dip == "synergy" else [j for j in range(N_JOINTS) if j not in _DIP]
        cov = self.model.covariance(k)[np.ix_(self._free, self._free)]
        var, vec = np.linalg.eigh(cov)
        order = np.argsort(var)[::-1][: min(k, len(self._free))]
        var, vec = np.maximum(var[order], 0.0), vec[:, order]
        keep = var > 1e-12 * var.max()
        self._basis = vec[:, keep] * np.sqrt(var[keep])  # (F, K): theta_free = mu + basis @ u
        self._mu = self.model.mean_rad[self._free]
        self._basis_pinv = np.linalg.pinv(self._basis)
        self._t_const = np.zeros((1, N_JOINTS, self._basis.shape[1]))
        self._t_const[0, self._free] = self._basis
        if dip == "coupling":
            row = {j: i for i, j in enumerate(self._free)}
            for p, d in zip(_PIP, _DIP):
                self._t_const[0, d] = DIP_COUPLING * self._basis[row[p]]
        self._abd_cols = [self._geometry[segment_position(s)[0]].abd for s in self._segs]
        self._flex_sel = np.zeros((len(self._segs), N_JOINTS))
        for i, seg in enumerate(self._segs):
            digit, k = segment_position(seg)
            self._flex_sel[i, list(self._geometry[digit].flex[:k])] = 1.0
        self._lim = self.model.limits_rad
        # Variance of the free joints the kept components do not represent (0 with all of them kept).
        full = self.model.covariance(N_JOINTS)[np.ix_(self._free, self._free)]
        self._unmodelled_var = np.zeros(N_JOINTS)
        self._unmodelled_var[self._free] = np.maximum(np.diag(full) - np.sum(self._basis**2, axis=1), 0.0)
        self.sd_scale = float(sd_scale)

        sigma = np.radians(max(self.noise_deg, NOISE_FLOOR_DEG))
        # Per-axis error of a segment's orientation relative to the palm: both IMUs' errors, each sigma^2/3.
        self._w = 1.0 / (sigma * np.sqrt(2.0 / 3.0))
        self._wl = 1.0 / np.radians(LIMIT_SIGMA_DEG)
        self._obs_sigma = sigma * np.sqrt(2.0 / 3.0)
        self._linear_init_setup()
        self.backend = self._resolve_backend(backend)
        if self.backend == "numba":
            self._numba_setup()
        self.reset()

    # --- public interface ----------------------------------------------------------------------------------

    def reset(self) -> None:
        """Forget the previous frames (flexion-sum unwrapping, warm start)."""
        self._last_raw = None  # (S',) raw flexion sums of the previous frame
        self._offset = None  # (S',) whole turns added to them
        self._last_u = None
        self.last_iterations = np.zeros(0, dtype=int)

    def solve(self, seg_rot_palm: np.ndarray) -> np.ndarray:
        """Joint angles (N, 20) rad (JOINT_NAMES order) from palm <- segment rotations (N, S, 3, 3).

        Continues from the frames given before (see the module docstring); :meth:`reset` starts afresh.
        """
        if self.backend == "numba":
            return self._solve_numba(self._measured(seg_rot_palm), want_sd=False)[0]
        u, _ = self._solve_u(self._measured(seg_rot_palm))
        return self._output(u) if u.shape[0] else np.zeros((0, N_JOINTS))

    def step(self, seg_rot_palm_frame: np.ndarray) -> np.ndarray:
        """Joint angles (20,) of one frame (S, 3, 3): the same numbers as :meth:`solve` over the same frames."""
        return self.solve(np.asarray(seg_rot_palm_frame, dtype=float)[None])[0]

    def solve_with_sd(self, seg_rot_palm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (N, 20) rad, as :meth:`solve`, and the 1-SD error of each (N, 20) rad.

        The SD is the Laplace (Gauss-Newton) posterior of the MAP problem at its solution, mapped from the
        subspace coordinates to the joints (:mod:`glove.solver.posterior`), plus what the subspace does not
        represent: the variance of the components left out, and for the DIPs the spread of the DIP-PIP
        coupling (:func:`glove.synergy.dip.dip_sd_rad`).
        """
        th, sd, _ = self.solve_with_evidence(seg_rot_palm)
        return th, sd

    def solve_with_evidence(
        self, seg_rot_palm: np.ndarray, want_sd: bool = True
    ) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        """:meth:`solve_with_sd` and the negative log evidence (N,) of each frame under this solver's prior
        (Laplace approximation; what :class:`glove.solver.mixture.MixtureSolver` compares priors by).
        ``want_sd=False`` gives None for the SD (faster)."""
        return self._evidence(self._measured(seg_rot_palm), want_sd)

    def _evidence(self, meas: np.ndarray, want_sd: bool, abd_raw=None):
        """:meth:`solve_with_evidence` of the IMU segments' rotations ``meas`` (N, S', 3, 3); ``abd_raw``: their
        :meth:`_abd_raw` when already known (the components of a mixture share it)."""
        if self.backend == "numba":
            return self._solve_numba(meas, want_sd, abd_raw)
        u, meas = self._solve_u(meas, abd_raw)
        if u.shape[0] == 0:
            return np.zeros((0, N_JOINTS)), np.zeros((0, N_JOINTS)) if want_sd else None, np.zeros(0)
        sd, nle = self._posterior(u, meas, want_sd)
        return self._output(u), sd, nle

    def step_with_sd(self, seg_rot_palm_frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (20,) and their SD (20,) rad of one frame (S, 3, 3), as :meth:`solve_with_sd`."""
        th, sd = self.solve_with_sd(np.asarray(seg_rot_palm_frame, dtype=float)[None])
        return th[0], sd[0]

    def _measured(self, seg_rot_palm: np.ndarray) -> np.ndarray:
        """The IMU segments' rotations (N, S', 3, 3) of the input (N, S, 3, 3), checked."""
        r = np.asarray(seg_rot_palm, dtype=float)
        if r.ndim != 4 or r.shape[1:] != (len(self.sensor_segments), 3, 3):
            raise ValueError(f"expected (N, {len(self.sensor_segments)}, 3, 3) rotations, got shape {r.shape}")
        return r[:, self._sensors]

    def _solve_u(self, meas: np.ndarray, abd_raw=None) -> tuple[np.ndarray, np.ndarray]:
        """MAP subspace coordinates (N, K) of the frames, and their measured IMU rotations (N, S', 3, 3)
        (``meas``: the :meth:`_measured` rotations; ``abd_raw``: their :meth:`_abd_raw` when known)."""
        r = meas
        if r.shape[0] == 0:
            return np.zeros((0, self._basis.shape[1])), meas
        abd, flex = self._observe(meas, abd_raw)
        if self.warm_start:
            u = np.empty((r.shape[0], self._basis.shape[1]))
            iters = np.empty(r.shape[0], dtype=int)
            for t in range(r.shape[0]):
                u0 = self._closed_form(abd[t : t + 1], flex[t : t + 1]) if self._last_u is None else self._last_u[None]
                u[t : t + 1], iters[t : t + 1] = self._refine(u0, meas[t : t + 1])
                self._last_u = u[t]
            self.last_iterations = iters
            return u, meas
        u, self.last_iterations = self._refine(self._closed_form(abd, flex), meas)
        self._last_u = u[-1]
        return u, meas

    # --- the model -----------------------------------------------------------------------------------------

    def theta(self, u: np.ndarray) -> np.ndarray:
        """Postures (N, 20) rad of whitened subspace coordinates ``u`` (N, K)."""
        th = np.zeros((u.shape[0], N_JOINTS))
        th[:, self._free] = self._mu + _rows_times(u, self._basis)
        if self.dip == "curve":
            for f, p, d in zip(FINGERS, _PIP, _DIP):
                th[:, d] = self.model.dip_curve(f, th[:, p])
        elif self.dip == "coupling":
            for f, p, d in zip(FINGERS, _PIP, _DIP):
                th[:, d] = dip_from_pip(f, th[:, p])
        return th

    def _dtheta_du(self, th: np.ndarray) -> np.ndarray:
        """Jacobian of :meth:`theta`: (N, 20, K) with the DIP curve, else the same (1, 20, K) for every frame."""
        if self.dip != "curve":
            return self._t_const
        n = th.shape[0]
        t = np.repeat(self._t_const, n, axis=0)
        row = {j: i for i, j in enumerate(self._free)}
        for f, p, d in zip(FINGERS, _PIP, _DIP):
            t[:, d] = self.model.dip_curve.slope(f, th[:, p])[:, None] * self._basis[row[p]]
        return t

    def _subspace_jacobian(self, th: np.ndarray) -> np.ndarray:
        """``J_s = J dtheta/du`` (N, 3 S', K): palm-frame angular velocity of each IMU segment per unit of u
        (paper eq. 28), from each segment's abduction axis and flexion axis (the columns of J)."""
        t = self._dtheta_du(th)
        abd_axis, flex_axis = segment_axes(self._geometry, th, self._segs)
        abd_rows = t[:, self._abd_cols]  # (N or 1, S', K)
        flex_rows = np.einsum("sj,njk->nsk", self._flex_sel, t)  # sum of the flexion rows each segment sees
        js = abd_axis[None, :, :, None] * abd_rows[:, :, None, :] + flex_axis[:, :, :, None] * flex_rows[:, :, None, :]
        return js.reshape(th.shape[0], -1, t.shape[-1])

    # --- observations and the closed-form start --------------------------------------------------------------

    def _linear_init_setup(self) -> None:
        """The linear observation model y = H theta of (abduction, flexion sum) per IMU, and its MAP gain."""
        rows = []
        for seg in self._segs:
            digit, k = segment_position(seg)
            g = self._geometry[digit]
            h = np.zeros(N_JOINTS)
            h[g.abd] = 1.0
            rows.append(h)
            h = np.zeros(N_JOINTS)
            h[list(g.flex[:k])] = 1.0
            rows.append(h)
        self._h = np.array(rows).reshape(-1, N_JOINTS)
        c = self.model.covariance(N_JOINTS)
        s = self._h @ c @ self._h.T + self._obs_sigma**2 * np.eye(self._h.shape[0])
        self._gain = np.linalg.solve(s, self._h @ c).T  # (20, 2S')
        self._sum_mean = (self._h @ self.model.mean_rad)[1::2]

    def _abd_raw(self, meas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Abduction (N, S') and flexion sum (N, S') in (-pi, pi] of each IMU segment (no state)."""
        if self.backend == "numba":
            from glove.solver.ik_numba import abduction_and_raw_flexion

            return abduction_and_raw_flexion(np.ascontiguousarray(meas), *self._nb_observe)
        n, s = meas.shape[:2]
        abd = np.empty((n, s))
        raw = np.empty((n, s))
        for i, seg in enumerate(self._segs):
            digit, _ = segment_position(seg)
            abd[:, i], raw[:, i] = abduction_and_flexion(self._geometry[digit], meas[:, i])
        return abd, raw

    def _observe(self, meas: np.ndarray, abd_raw=None) -> tuple[np.ndarray, np.ndarray]:
        """Abduction (N, S') and causally unwrapped flexion sum (N, S') of each IMU segment (``abd_raw``: the
        :meth:`_abd_raw` of ``meas`` when already known)."""
        abd, raw = self._abd_raw(meas) if abd_raw is None else abd_raw
        # Unwrap in time: each step the turn nearest the previous frame (np.unwrap's rule, carried over calls).
        prev = raw[:1] if self._last_raw is None else self._last_raw[None]
        if self._offset is None:
            self._offset = 2.0 * np.pi * np.round((self._sum_mean - raw[0]) / (2.0 * np.pi))
        d = np.diff(np.concatenate([prev, raw]), axis=0)
        correction = np.mod(d + np.pi, 2.0 * np.pi) - np.pi - d
        offset = self._offset + np.cumsum(correction, axis=0)
        self._offset = offset[-1]
        self._last_raw = raw[-1]
        return abd, raw + offset

    def _closed_form(self, abd: np.ndarray, flex: np.ndarray) -> np.ndarray:
        """Whitened coordinates (N, K) of the linearised MAP posture."""
        y = np.empty((abd.shape[0], 2 * abd.shape[1]))
        y[:, 0::2] = abd
        y[:, 1::2] = flex
        th = self.model.mean_rad + _rows_times(y - self._h @ self.model.mean_rad, self._gain)
        return _rows_times(th[:, self._free] - self._mu, self._basis_pinv)

    # --- Levenberg-Marquardt ------------------------------------------------------------------------------------

    def _cost_terms(self, u: np.ndarray, meas: np.ndarray):
        th = self.theta(u)
        model_rot = segment_rotations(self._geometry, th, self._segs)
        e = rotation_log(meas @ np.swapaxes(model_rot, -1, -2))  # (N, S', 3) palm-frame residual
        v = th - np.clip(th, self._lim[:, 0], self._lim[:, 1])
        cost = self._w**2 * np.sum(e**2, axis=(1, 2)) + np.sum(u**2, axis=1) + self._wl**2 * np.sum(v**2, axis=1)
        return th, e, v, cost

    def _refine(self, u: np.ndarray, meas: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """LM from ``u`` (N, K) for frames ``meas`` (N, S', 3, 3); returns the solution and iterations per frame."""
        u = u.copy()
        n, k = u.shape
        th, e, v, cost = self._cost_terms(u, meas)
        lam = np.full(n, 1e-3)
        iters = np.zeros(n, dtype=int)
        active = np.arange(n)
        eye = np.eye(k)
        for _ in range(self.max_iter):
            if active.size == 0:
                break
            a_th, a_e, a_v, a_u = th[active], e[active], v[active], u[active]
            a = self._w * self._subspace_jacobian(a_th)  # (A, 3S', K); d(residual)/du = -J_s
            hess = np.einsum("nrk,nrl->nkl", a, a) + eye
            grad = np.einsum("nrk,nr->nk", a, self._w * a_e.reshape(active.size, -1)) - a_u
            if np.any(a_v != 0.0):
                # Penalty rows of the joints outside the range: wl * (theta_j - clip(theta_j)).
                t = np.broadcast_to(self._dtheta_du(a_th), (active.size,) + self._t_const.shape[1:])
                wmask = self._wl**2 * (a_v != 0.0)
                hess = hess + np.einsum("nj,njk,njl->nkl", wmask, t, t)
                grad = grad - np.einsum("nj,njk->nk", self._wl**2 * a_v, t)
            hd = hess + lam[active, None, None] * (np.diagonal(hess, axis1=1, axis2=2)[:, :, None] * eye)
            du = np.linalg.solve(hd, grad[:, :, None])[..., 0]
            cand = a_u + du
            c_th, c_e, c_v, c_cost = self._cost_terms(cand, meas[active])
            better = c_cost <= cost[active]
            acc = active[better]
            u[acc], th[acc], e[acc], v[acc], cost[acc] = (cand[better], c_th[better], c_e[better], c_v[better],
                                                          c_cost[better])
            lam[acc] *= 0.3
            lam[active[~better]] *= 10.0
            iters[active] += 1
            moved = np.max(np.abs(c_th - a_th), axis=1)
            # Stop when the step no longer moves any joint (accepted or not: rounding decides at the optimum).
            done = (moved < self.tol_rad) | (lam[active] > 1e6)
            active = active[~done]
        return u, iters

    # --- posterior ---------------------------------------------------------------------------------------

    def _posterior_sd(self, u: np.ndarray) -> np.ndarray:
        """1-SD error (N, 20) rad of the joints at the MAP coordinates ``u`` (N, K), see :meth:`_posterior`."""
        return self._posterior(u)[0]

    def _posterior(
        self, u: np.ndarray, meas: np.ndarray | None = None, want_sd: bool = True
    ) -> tuple[np.ndarray | None, np.ndarray | None]:
        """1-SD error (N, 20) rad of the joints at the MAP coordinates ``u`` (N, K), and with ``meas`` the
        negative log evidence (N,) of the frames under this prior (Laplace: half the cost at the MAP plus half
        the log-determinant of the Gauss-Newton Hessian; constants common to every prior dropped).

        ``cov_u = (A^T A + I + limit rows)^-1`` is the Gauss-Newton (Laplace) posterior of the cost minimised
        by :meth:`_refine`, at its solution; ``T = dtheta/du`` maps it to the joints. The Laplace variance
        assumes the model is exact (the prior the true hand's distribution, the noise ``noise_deg``);
        :attr:`sd_scale` widens it by the factor measured on held-out data (:data:`SD_SCALE`). Added
        unscaled: the variance of the principal components the subspace leaves out, and for DIPs that follow
        PIP the spread of the coupling itself. ``want_sd=False`` skips the SD (None).
        """
        th = self.theta(u)
        n, k = u.shape
        a = self._w * self._subspace_jacobian(th)
        hess = np.einsum("nrk,nrl->nkl", a, a) + np.eye(k)
        t = np.broadcast_to(self._dtheta_du(th), (n,) + self._t_const.shape[1:])
        v = th - np.clip(th, self._lim[:, 0], self._lim[:, 1])
        if np.any(v != 0.0):
            hess = hess + np.einsum("nj,njk,njl->nkl", self._wl**2 * (v != 0.0), t, t)
        sd = nle = None
        if want_sd:
            # T H^-1 T^T through the Cholesky factor: diag = |L^-1 T^T|^2 column-wise.
            chol = np.linalg.cholesky(hess)
            x = np.linalg.solve(chol, np.swapaxes(t, 1, 2))  # (N, K, 20)
            var = self.sd_scale**2 * np.sum(x * x, axis=1) + self._unmodelled_var
            if self.dip != "synergy":
                for f, p, d in zip(FINGERS, _PIP, _DIP):
                    var[:, d] += dip_sd_rad(f, th[:, p]) ** 2
            sd = np.sqrt(var)
        if meas is not None:
            cost = self._cost_terms(u, meas)[3]
            nle = 0.5 * cost + 0.5 * np.linalg.slogdet(hess)[1]
        return sd, nle

    # --- the compiled path (glove.solver.ik_numba) ------------------------------------------------------------

    def _resolve_backend(self, backend: str) -> str:
        if backend not in ("auto", "numba", "numpy"):
            raise ValueError(f"backend must be 'auto', 'numba' or 'numpy', got {backend!r}")
        applies = self.dip == "coupling" and not self.warm_start
        if backend == "numpy" or (backend == "auto" and not applies):
            return "numpy"
        if not applies:
            raise ValueError("backend 'numba' covers dip='coupling' without warm start only")
        try:
            from glove.solver import ik_numba  # noqa: F401 - the import compiles or loads the kernel
        except (ImportError, RuntimeError):  # no numba; or it cannot cache, e.g. a frozen app without sources
            if backend == "numba":
                raise
            return "numpy"
        return "numba"

    def _numba_setup(self) -> None:
        """The kernel's constants: everything of the cost and the subspace Jacobian that no frame changes."""
        segs = [self._geometry[segment_position(s)[0]] for s in self._segs]
        t = self._t_const
        abd_axis, _ = segment_axes(self._geometry, np.zeros((1, N_JOINTS)), self._segs)
        self._nb_t = np.ascontiguousarray(t[0])
        self._nb_abd_axis = np.ascontiguousarray(abd_axis)
        self._nb_abd_rows = np.ascontiguousarray(t[:, self._abd_cols][0])
        self._nb_flex_rows = np.ascontiguousarray(np.einsum("sj,njk->nsk", self._flex_sel, t)[0])
        self._nb_params = (
            np.ascontiguousarray(self._basis), np.ascontiguousarray(self._mu),
            np.array(self._free, dtype=np.int64), np.array(_PIP, dtype=np.int64),
            np.array(_DIP, dtype=np.int64), float(DIP_COUPLING),
            np.array([g.base for g in segs]), np.array([g.twist for g in segs]),
            np.array([g.to_segment for g in segs]), np.array(self._abd_cols, dtype=np.int64),
            np.ascontiguousarray(self._flex_sel), np.ascontiguousarray(self._lim, dtype=float),
            float(self._w), float(self._wl),
        )  # fmt: skip
        self._nb_observe = (self._nb_params[6], self._nb_params[7], np.array([g.twist_sin for g in segs]),
                            self._nb_params[8])
        mean = np.ascontiguousarray(self.model.mean_rad)
        self._nb_start = (np.ascontiguousarray(self._h @ mean), mean, np.ascontiguousarray(self._gain),
                          self._nb_params[2], self._nb_params[1], np.ascontiguousarray(self._basis_pinv))

    def _solve_numba(self, meas: np.ndarray, want_sd: bool, abd_raw=None):
        """:meth:`_evidence` through the compiled LM and posterior (the same numbers to rounding)."""
        from glove.solver.ik_numba import observe_and_start, refine_and_posterior

        n = meas.shape[0]
        if n == 0:
            self.last_iterations = np.zeros(0, dtype=int)
            return np.zeros((0, N_JOINTS)), np.zeros((0, N_JOINTS)) if want_sd else None, np.zeros(0)
        abd, raw = self._abd_raw(meas) if abd_raw is None else abd_raw
        if self._offset is None:
            self._offset = 2.0 * np.pi * np.round((self._sum_mean - raw[0]) / (2.0 * np.pi))
        state = np.stack([raw[0] if self._last_raw is None else self._last_raw, self._offset])
        u0, _ = observe_and_start(np.ascontiguousarray(abd), np.ascontiguousarray(raw), state, *self._nb_start)
        self._last_raw, self._offset = state[0], state[1]
        u, iters, th, var, logdet, cost = refine_and_posterior(
            u0, np.ascontiguousarray(meas), self._nb_params, self._nb_t, self._nb_abd_axis, self._nb_abd_rows,
            self._nb_flex_rows, self.max_iter, self.tol_rad,
        )  # fmt: skip
        self.last_iterations = iters.astype(int)
        self._last_u = u[-1]
        sd = None
        if want_sd:
            var = self.sd_scale**2 * var + self._unmodelled_var
            for f, p, d in zip(FINGERS, _PIP, _DIP):
                var[:, d] += dip_sd_rad(f, th[:, p]) ** 2
            sd = np.sqrt(var)
        nle = 0.5 * cost + 0.5 * logdet
        return np.clip(th, self._lim[:, 0], self._lim[:, 1]), sd, nle

    def _output(self, u: np.ndarray) -> np.ndarray:
        return np.clip(self.theta(u), self._lim[:, 0], self._lim[:, 1])
