"""The reduced layout's per-frame Levenberg-Marquardt and Laplace posterior compiled with numba.

:meth:`glove.solver.synergy_solver.SynergySolver._refine` runs LM on all frames at once in numpy, but each frame is a
problem of a few dozen numbers (K <= 20 subspace coordinates, 3 S' residuals): the ~150 numpy calls per
iteration cost far more in call overhead, temporaries and fancy indexing than in arithmetic, and a live frame
(N = 1) pays all of that overhead for one frame. :func:`refine_and_posterior` runs the same iteration frame by
frame as one compiled loop, then the posterior at the solution (the Gauss-Newton Hessian, its Cholesky
factor, the per-joint variance ``|L^-1 T^T|^2`` and the log-determinant), reusing the cost the iteration
already has at the MAP instead of computing it again.

It reproduces the numpy code term by term (same formulas, same order of operations where numpy fixes one),
except that the damped LM system and the log-determinant go through a Cholesky factor where numpy uses LU
(both matrices are positive definite: the prior adds I), that the Gauss-Newton Hessian is regrouped into a
part no frame changes plus one number per IMU segment times a fixed matrix (:func:`_normal_equations`), that
the normal equations are not rebuilt after a rejected step (the point has not moved), and that a DIP's
posterior variance is its PIP's times the coupling squared (its row of ``dtheta/du`` is the PIP's times the
coupling). Issue 18 measured these at 1.5x on the kernel (12 -> 8 us of CPU per frame and prior, the frames of
the simulated fist clenches of ``bench throughput``). The two agree to rounding (measured: 1e-13 rad in
angles and SDs, 3e-11 in the negative log evidence, whose differences between components decide the choice);
each frame is independent, so live (one frame) and batch give identical numbers. :func:`abduction_and_raw_flexion`
compiles the observation (:func:`glove.solver.geometry.abduction_and_flexion`) for the same reason.
:mod:`glove.solver.synergy_solver` stays the readable reference; this file only follows it. It covers the solver's
default, ``dip='coupling'`` without warm start (the DIP rows of ``dtheta/du`` are then constant); the other
options run the numpy path. Held to the numpy path and to the outputs before the kernel existed by
``tests/glove/test_solver_reference.py``.

Compilation: ``cache=True`` keeps the machine code in ``__pycache__`` beside this file (compiled the
first time on a machine, then loaded from the cache; times in ``docs/orientation.md``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _theta(u, basis, mu, free, pip, dip, coupling, th):
    """``th`` (20,) <- the posture of subspace coordinates ``u`` (K,) (:meth:`SynergySolver.theta`)."""
    th[:] = 0.0
    for i in range(free.shape[0]):
        acc = 0.0
        for k in range(u.shape[0]):
            acc += basis[i, k] * u[k]
        th[free[i]] = mu[i] + acc
    for i in range(pip.shape[0]):
        th[dip[i]] = coupling * th[pip[i]]


@njit(cache=True, nogil=True)
def _log_rel(m, out, s):
    """``out[s]`` (3,) <- rotation vector of the rotation matrix ``m`` (3, 3) (:func:`rotation_log`)."""
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    diag0, diag1, diag2 = m[0, 0], m[1, 1], m[2, 2]
    best = 0
    big = tr
    if diag0 > big:
        best, big = 1, diag0
    if diag1 > big:
        best, big = 2, diag1
    if diag2 > big:
        best, big = 3, diag2
    if best == 0:
        q0, q1, q2, q3 = 1 + tr, m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]
    elif best == 1:
        q0, q1, q2, q3 = m[2, 1] - m[1, 2], 1 + 2 * m[0, 0] - tr, m[0, 1] + m[1, 0], m[0, 2] + m[2, 0]
    elif best == 2:
        q0, q1, q2, q3 = m[0, 2] - m[2, 0], m[0, 1] + m[1, 0], 1 + 2 * m[1, 1] - tr, m[1, 2] + m[2, 1]
    else:
        q0, q1, q2, q3 = m[1, 0] - m[0, 1], m[0, 2] + m[2, 0], m[1, 2] + m[2, 1], 1 + 2 * m[2, 2] - tr
    nrm = math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
    q0, q1, q2, q3 = q0 / nrm, q1 / nrm, q2 / nrm, q3 / nrm
    if q0 < 0:
        q0, q1, q2, q3 = -q0, -q1, -q2, -q3
    sv = math.sqrt(q1 * q1 + q2 * q2 + q3 * q3)
    angle = 2.0 * math.atan2(sv, q0)
    k = angle / sv if sv > 1e-12 else 2.0
    out[s, 0] = k * q1
    out[s, 1] = k * q2
    out[s, 2] = k * q3


@njit(cache=True, nogil=True)
def _rz_left(a, m, out):
    """``out`` (3, 3) <- ``m @ Rz(a)``."""
    c, s = math.cos(a), math.sin(a)
    for i in range(3):
        x, y = m[i, 0], m[i, 1]
        out[i, 0] = x * c + y * s
        out[i, 1] = -x * s + y * c
        out[i, 2] = m[i, 2]


@njit(cache=True, nogil=True)
def _mat3(a, b, out):
    """``out`` (3, 3) <- ``a @ b`` written out (a BLAS call costs more than the 27 products)."""
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[0, j] + a[i, 1] * b[1, j] + a[i, 2] * b[2, j]


@njit(cache=True, nogil=True)
def _mat3_bt(a, b, out):
    """``out`` (3, 3) <- ``a @ b.T``."""
    for i in range(3):
        for j in range(3):
            out[i, j] = a[i, 0] * b[j, 0] + a[i, 1] * b[j, 1] + a[i, 2] * b[j, 2]


@njit(cache=True, nogil=True)
def _cost(u, meas, f, p, th, e, v, sc):
    """Fill ``th`` (20,), ``e`` (S', 3), ``v`` (20,) at ``u`` for frame ``f`` of ``meas`` (N, S', 3, 3); return the
    cost (:meth:`SynergySolver._cost_terms`). ``sc`` (3, 3, 3): scratch. Arrays are indexed in place rather than
    sliced: a slice is a new array view with its own reference counting, which at a few dozen per call cost as
    much as the arithmetic."""
    basis, mu, free, pip, dip, coupling, base, twist, to_seg, abd_col, flex_sel, lim, w, wl = p
    _theta(u, basis, mu, free, pip, dip, coupling, th)
    for s in range(meas.shape[1]):
        flex = 0.0
        for j in range(th.shape[0]):
            if flex_sel[s, j] != 0.0:
                flex += th[j]
        a = th[abd_col[s]]
        ca, sa = math.cos(a), math.sin(a)
        cb, sb = math.cos(flex), math.sin(flex)
        for i in range(3):
            # B Rz(a) and X Rz(flex), as _rz_left
            x, y = base[s, i, 0], base[s, i, 1]
            sc[0, i, 0] = x * ca + y * sa
            sc[0, i, 1] = -x * sa + y * ca
            sc[0, i, 2] = base[s, i, 2]
            x, y = twist[s, i, 0], twist[s, i, 1]
            sc[1, i, 0] = x * cb + y * sb
            sc[1, i, 1] = -x * sb + y * cb
            sc[1, i, 2] = twist[s, i, 2]
        for i in range(3):
            for j in range(3):
                sc[2, i, j] = sc[0, i, 0] * sc[1, 0, j] + sc[0, i, 1] * sc[1, 1, j] + sc[0, i, 2] * sc[1, 2, j]
        for i in range(3):
            for j in range(3):
                sc[0, i, j] = (sc[2, i, 0] * to_seg[s, 0, j] + sc[2, i, 1] * to_seg[s, 1, j]
                               + sc[2, i, 2] * to_seg[s, 2, j])
        for i in range(3):
            for j in range(3):
                sc[1, i, j] = (meas[f, s, i, 0] * sc[0, j, 0] + meas[f, s, i, 1] * sc[0, j, 1]
                               + meas[f, s, i, 2] * sc[0, j, 2])
        _log_rel(sc[1], e, s)
    se = 0.0
    for s in range(e.shape[0]):
        for i in range(3):
            se += e[s, i] ** 2
    su = 0.0
    for k in range(u.shape[0]):
        su += u[k] ** 2
    sv = 0.0
    for j in range(th.shape[0]):
        c = min(max(th[j], lim[j, 0]), lim[j, 1])
        v[j] = th[j] - c
        sv += v[j] ** 2
    return w**2 * se + su + wl**2 * sv


@njit(cache=True, nogil=True)
def _cholesky(h, low):
    """``low`` (K, K) <- the lower Cholesky factor of the positive definite ``h`` (K, K)."""
    k_dim = h.shape[0]
    low[:, :] = 0.0
    for j in range(k_dim):
        d = h[j, j]
        for m in range(j):
            d -= low[j, m] * low[j, m]
        d = math.sqrt(d)
        low[j, j] = d
        for i in range(j + 1, k_dim):
            acc = h[i, j]
            for m in range(j):
                acc -= low[i, m] * low[j, m]
            low[i, j] = acc / d


@njit(cache=True, nogil=True)
def _forward(low, b, out):
    """``out`` (K,) <- ``low^-1 b``."""
    for i in range(low.shape[0]):
        acc = b[i]
        for m in range(i):
            acc -= low[i, m] * out[m]
        out[i] = acc / low[i, i]


@njit(cache=True, nogil=True)
def _forward_many(low, b, out):
    """``out`` (K, J) <- ``low^-1 b`` for the J columns of ``b`` (K, J) at once (their substitutions side by
    side: the columns' chains of dependent subtractions interleave)."""
    for i in range(low.shape[0]):
        for j in range(b.shape[1]):
            out[i, j] = b[i, j]
        for m in range(i):
            lim_ = low[i, m]
            for j in range(b.shape[1]):
                out[i, j] -= lim_ * out[m, j]
        d = low[i, i]
        for j in range(b.shape[1]):
            out[i, j] /= d


@njit(cache=True, nogil=True)
def _chol_solve(low, b, y, out):
    """``out`` (K,) <- ``(low low^T)^-1 b`` (``y``: scratch (K,))."""
    _forward(low, b, y)
    for i in range(low.shape[0] - 1, -1, -1):
        acc = y[i]
        for m in range(i + 1, low.shape[0]):
            acc -= low[m, i] * out[m]
        out[i] = acc / low[i, i]


@njit(cache=True, nogil=True)
def _normal_equations(u, th, e, v, p, t, abd_axis, abd_rows, flex_rows, h0, cross, hess, grad):
    """Gauss-Newton Hessian (K, K) and gradient (K,) at ``u`` (the body of :meth:`SynergySolver._refine`).

    The weighted subspace Jacobian of IMU segment ``s`` is ``w (a_s r_s^T + f_s q_s^T)`` (3, K): its abduction
    axis ``a_s`` (fixed) times its abduction row ``r_s`` of ``dtheta/du``, plus its flexion axis ``f_s`` (turns
    with the abduction) times its summed flexion rows ``q_s``. Both axes are unit vectors, so its part of
    ``A^T A`` is ``w^2 (r r^T + q q^T) + w^2 (a.f) (r q^T + q r^T)``: the first term is the same for every
    frame (``h0``, the prior's identity included) and the second a fixed matrix (``cross[s]``) times one
    number per frame. A frame then costs S' multiples of a (K, K) matrix instead of the (K, 3 S') Jacobian and
    its product (the same sums, regrouped: the numbers agree to rounding)."""
    base, twist, w, wl = p[6], p[7], p[12], p[13]
    abd_col = p[9]
    n_seg, k_dim = abd_rows.shape
    hess[:, :] = h0
    grad[:] = 0.0
    w2 = w * w
    for s in range(n_seg):
        # Flexion axis B Rz(abd) X e_z (segment_axes).
        ca, sa = math.cos(th[abd_col[s]]), math.sin(th[abd_col[s]])
        b = base[s]
        xz0, xz1, xz2 = twist[s, 0, 2], twist[s, 1, 2], twist[s, 2, 2]
        r0 = ca * xz0 - sa * xz1
        r1 = sa * xz0 + ca * xz1
        af = 0.0
        ae = 0.0
        fe = 0.0
        for i in range(3):
            fa = b[i, 0] * r0 + b[i, 1] * r1 + b[i, 2] * xz2
            af += abd_axis[s, i] * fa
            ae += abd_axis[s, i] * e[s, i]
            fe += fa * e[s, i]
        cs = cross[s]
        for k in range(k_dim):
            grad[k] += w2 * (abd_rows[s, k] * ae + flex_rows[s, k] * fe)
            for m in range(k_dim):
                hess[k, m] += af * cs[k, m]
    for k in range(k_dim):
        grad[k] -= u[k]
    for j in range(v.shape[0]):
        if v[j] != 0.0:
            for k in range(k_dim):
                grad[k] -= wl**2 * v[j] * t[j, k]
                for m in range(k_dim):
                    hess[k, m] += wl**2 * t[j, k] * t[j, m]


@njit(cache=True, nogil=True)
def _hessian_parts(abd_axis, abd_rows, flex_rows, w):
    """The frame-independent parts of :func:`_normal_equations`: ``h0`` (K, K) and ``cross`` (S', K, K)."""
    n_seg, k_dim = abd_rows.shape
    w2 = w * w
    h0 = np.zeros((k_dim, k_dim))
    cross = np.empty((n_seg, k_dim, k_dim))
    for s in range(n_seg):
        aa = abd_axis[s, 0] ** 2 + abd_axis[s, 1] ** 2 + abd_axis[s, 2] ** 2
        for k in range(k_dim):
            for m in range(k_dim):
                h0[k, m] += w2 * (aa * abd_rows[s, k] * abd_rows[s, m] + flex_rows[s, k] * flex_rows[s, m])
                cross[s, k, m] = w2 * (abd_rows[s, k] * flex_rows[s, m] + flex_rows[s, k] * abd_rows[s, m])
    for k in range(k_dim):
        h0[k, k] += 1.0
    return h0, cross


@njit(cache=True, nogil=True)
def refine_and_posterior(u0, meas, p, t, abd_axis, abd_rows, flex_rows, max_iter, tol):
    """LM from ``u0`` (N, K) for frames ``meas`` (N, S', 3, 3), then the Laplace posterior at the solution.

    ``p``: the solver's constants (see :meth:`SynergySolver._numba_params`); ``t`` (20, K): ``dtheta/du``;
    ``abd_axis`` (S', 3), ``abd_rows`` and ``flex_rows`` (S', K): the pieces of the subspace Jacobian that do not
    depend on the posture.

    Returns
    -------
    u (N, K), iterations (N,), theta (N, 20) unclipped at the solution, the core variance ``|L^-1 T^T|^2``
    (N, 20) before scaling, the log-determinant of the Hessian (N,), the cost at the solution (N,).
    """
    n, k_dim = u0.shape
    n_j = t.shape[0]
    u_out = np.empty((n, k_dim))
    iters = np.zeros(n, dtype=np.int64)
    th_out = np.empty((n, n_j))
    var_out = np.empty((n, n_j))
    logdet = np.empty(n)
    cost_out = np.empty(n)
    n_seg = meas.shape[1]
    th = np.empty(n_j)
    e = np.empty((n_seg, 3))
    v = np.empty(n_j)
    c_th = np.empty(n_j)
    c_e = np.empty((n_seg, 3))
    c_v = np.empty(n_j)
    h0, cross = _hessian_parts(abd_axis, abd_rows, flex_rows, p[12])
    hess = np.empty((k_dim, k_dim))
    grad = np.empty(k_dim)
    hd = np.empty((k_dim, k_dim))
    cand = np.empty(k_dim)
    du = np.empty(k_dim)
    y = np.empty(k_dim)
    low = np.empty((k_dim, k_dim))
    scratch = np.empty((3, 3, 3))
    u = np.empty(k_dim)
    pip, dip, coupling = p[3], p[4], p[5]
    is_dip = np.zeros(n_j, dtype=np.bool_)
    is_dip[dip] = True
    own = np.flatnonzero(~is_dip)
    t_own = np.ascontiguousarray(t[own].T)  # (K, J): the right-hand sides of the posterior's solves
    ys = np.empty((k_dim, own.shape[0]))
    for f in range(n):
        u[:] = u0[f]
        cost = _cost(u, meas, f, p, th, e, v, scratch)
        lam = 1e-3
        stale = True  # hess and grad are not yet those of u
        for _ in range(max_iter):
            if stale:  # after a rejected step u is unchanged, and so are they
                _normal_equations(u, th, e, v, p, t, abd_axis, abd_rows, flex_rows, h0, cross, hess, grad)
                stale = False
            hd[:, :] = hess
            for k in range(k_dim):
                hd[k, k] = hess[k, k] + lam * hess[k, k]
            # The damped Hessian is positive definite (the prior adds I): Cholesky where numpy uses LU.
            _cholesky(hd, low)
            _chol_solve(low, grad, y, du)
            for k in range(k_dim):
                cand[k] = u[k] + du[k]
            c_cost = _cost(cand, meas, f, p, c_th, c_e, c_v, scratch)
            moved = 0.0
            for j in range(n_j):
                moved = max(moved, abs(c_th[j] - th[j]))
            if c_cost <= cost:
                u[:] = cand
                th[:] = c_th
                e[:, :] = c_e
                v[:] = c_v
                cost = c_cost
                lam *= 0.3
                stale = True
            else:
                lam *= 10.0
            iters[f] += 1
            # Stop when the step no longer moves any joint (accepted or not: rounding decides at the optimum).
            if moved < tol or lam > 1e6:
                break
        # Posterior at the solution: th, e, v and cost are those of u.
        if stale:
            _normal_equations(u, th, e, v, p, t, abd_axis, abd_rows, flex_rows, h0, cross, hess, grad)
        _cholesky(hess, low)
        _forward_many(low, t_own, ys)  # L^-1 T^T for the joints with their own row of T
        for j in range(n_j):
            var_out[f, j] = 0.0
        for k in range(k_dim):
            for c in range(own.shape[0]):
                var_out[f, own[c]] += ys[k, c] * ys[k, c]
        for i in range(pip.shape[0]):
            # A DIP's row of T is the coupling times its PIP's: so is its column of L^-1 T^T.
            var_out[f, dip[i]] = coupling * coupling * var_out[f, pip[i]]
        ld = 0.0
        for k in range(k_dim):
            ld += math.log(low[k, k])
        logdet[f] = 2.0 * ld
        u_out[f] = u
        th_out[f] = th
        cost_out[f] = cost
    return u_out, iters, th_out, var_out, logdet, cost_out


@njit(cache=True, nogil=True)
def abduction_and_raw_flexion(meas, base, twist, twist_sin, to_seg):
    """Abduction and flexion sum (N, S') of each IMU segment (:func:`glove.solver.geometry.abduction_and_flexion`
    with its two refinements), from rotations ``meas`` (N, S', 3, 3) and each segment's digit's ``B``, ``X``,
    ``sin(alpha_1)`` and ``D`` (S', 3, 3) / (S',)."""
    n, n_seg = meas.shape[0], meas.shape[1]
    abd = np.empty((n, n_seg))
    raw = np.empty((n, n_seg))
    m1 = np.empty((3, 3))
    q = np.empty((3, 3))
    rz = np.empty((3, 3))
    xr = np.empty((3, 3))
    na = np.empty((3, 3))
    eye = np.eye(3)
    for s in range(n_seg):
        bt = np.ascontiguousarray(base[s].T)
        x = twist[s]
        sn = twist_sin[s]
        for f in range(n):
            _mat3(bt, meas[f, s], m1)
            _mat3_bt(m1, to_seg[s], q)  # B^T R D^T = Rz(a) X Rz(b)
            a = math.atan2(sn * q[0, 2], -sn * q[1, 2])
            b = math.atan2(sn * q[2, 0], sn * q[2, 1])
            for _ in range(2):
                _rz_left(b, x, xr)  # X Rz(b)
                _mat3_bt(xr, q, na)  # (X Rz(b)) Q^T
                a = math.atan2(na[0, 1] - na[1, 0], na[0, 0] + na[1, 1])
                _rz_left(a, eye, rz)
                _mat3(rz, x, xr)  # Rz(a) X
                # Q^T (Rz(a) X): entries (0,1), (1,0), (0,0), (1,1)
                n01 = q[0, 0] * xr[0, 1] + q[1, 0] * xr[1, 1] + q[2, 0] * xr[2, 1]
                n10 = q[0, 1] * xr[0, 0] + q[1, 1] * xr[1, 0] + q[2, 1] * xr[2, 0]
                n00 = q[0, 0] * xr[0, 0] + q[1, 0] * xr[1, 0] + q[2, 0] * xr[2, 0]
                n11 = q[0, 1] * xr[0, 1] + q[1, 1] * xr[1, 1] + q[2, 1] * xr[2, 1]
                b = math.atan2(n01 - n10, n00 + n11)
            abd[f, s] = a
            raw[f, s] = b
    return abd, raw


@njit(cache=True, nogil=True)
def observe_and_start(abd, raw, state, h_mean, mean, gain, free, mu, basis_pinv):
    """Unwrapped flexion sums (N, S') and the closed-form start (N, K) of frames' abductions ``abd`` and raw
    flexion sums ``raw`` (N, S') (:meth:`SynergySolver._observe` then :meth:`SynergySolver._closed_form`, one
    frame at a time: a live frame pays one call instead of a dozen small numpy ones).

    ``state`` (2, S'): the previous frame's raw sums and the whole turns added to them, updated in place.
    ``h_mean`` (2 S',): the observation of the prior mean; ``mean`` (20,), ``gain`` (20, 2 S'): the linearised
    MAP; ``free`` (F,), ``mu`` (F,), ``basis_pinv`` (K, F): back to whitened coordinates.
    """
    n, n_seg = raw.shape
    k_dim = basis_pinv.shape[0]
    flex = np.empty((n, n_seg))
    u0 = np.empty((n, k_dim))
    y = np.empty(2 * n_seg)
    th = np.empty(mean.shape[0])
    two_pi = 2.0 * math.pi
    for f in range(n):
        for s in range(n_seg):
            # The turn nearest the previous frame (np.unwrap's rule): np.mod(d + pi, 2 pi) - pi - d.
            d = raw[f, s] - state[0, s]
            x = (d + math.pi) % two_pi  # Python's float modulo: numpy's mod (the sign of the divisor)
            state[1, s] += x - math.pi - d
            state[0, s] = raw[f, s]
            flex[f, s] = raw[f, s] + state[1, s]
            y[2 * s] = abd[f, s] - h_mean[2 * s]
            y[2 * s + 1] = flex[f, s] - h_mean[2 * s + 1]
        for j in range(th.shape[0]):
            acc = 0.0
            for r in range(y.shape[0]):
                acc += gain[j, r] * y[r]
            th[j] = mean[j] + acc
        for k in range(k_dim):
            acc = 0.0
            for i in range(free.shape[0]):
                acc += basis_pinv[k, i] * (th[free[i]] - mu[i])
            u0[f, k] = acc
    return u0, flex
