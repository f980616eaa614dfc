"""The alignment's per-frame quaternion work compiled with numba (:meth:`glove.pipeline.alignment.Alignment`).

Each frame's segment orientations and their rotations relative to the palm are a few dozen products per IMU;
in numpy every product is a pass over the whole recording with its own temporary (``quat.multiply`` stacks
four of them, ``quat.to_matrix`` fills nine), so the alignment cost more than the orientation filter itself.
Here one loop over frames and IMUs does them with the values in registers.

The formulas are those of :mod:`glove.quaternion`, written out in the same order (``multiply``: each
component's four products summed left to right; ``to_matrix``: ``1 - 2 (y y + z z)`` ...; ``conjugate``: the
signs flipped), and numba compiles them without reassociation or fused multiply-adds (no ``fastmath``): the
results are the numpy path's to the bit (held by ``tests/glove/test_alignment_kernels.py``), so a recording
processed with either, or live one frame at a time, gives the same numbers.

Compilation: ``cache=True``, as the other kernels (``docs/orientation.md``, "Compiled kernels").
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, nogil=True)
def _segment_quat(q, f, s, mount, out):
    """``out`` (4,) <- ``q[f, s] ⊗ conjugate(mount[s])`` (:meth:`Alignment.segment_quats`)."""
    pw, px, py, pz = q[f, s, 0], q[f, s, 1], q[f, s, 2], q[f, s, 3]
    qw, qx, qy, qz = mount[s, 0], -mount[s, 1], -mount[s, 2], -mount[s, 3]
    out[0] = pw * qw - px * qx - py * qy - pz * qz
    out[1] = pw * qx + px * qw + py * qz - pz * qy
    out[2] = pw * qy - px * qz + py * qw + pz * qx
    out[3] = pw * qz + px * qy - py * qx + pz * qw


@njit(cache=True, nogil=True)
def segment_quats(q, mount):
    """Segment orientations (N, S, 4) earth <- segment of sensor orientations ``q`` (N, S, 4) and mountings
    ``mount`` (S, 4) segment <- sensor."""
    n, n_s = q.shape[0], q.shape[1]
    out = np.empty((n, n_s, 4))
    seg = np.empty(4)
    for f in range(n):
        for s in range(n_s):
            _segment_quat(q, f, s, mount, seg)
            for i in range(4):
                out[f, s, i] = seg[i]
    return out


@njit(cache=True, nogil=True)
def relative_to_palm(q, mount, palm):
    """Rotations (N, S, 3, 3) palm <- segment of each IMU's segment from sensor orientations ``q`` (N, S, 4),
    mountings ``mount`` (S, 4) and the palm IMU's index ``palm`` (:meth:`Alignment.relative_to_palm`)."""
    n, n_s = q.shape[0], q.shape[1]
    out = np.empty((n, n_s, 3, 3))
    seg = np.empty(4)
    for f in range(n):
        _segment_quat(q, f, palm, mount, seg)
        # conjugate(palm)
        pw, px, py, pz = seg[0], -seg[1], -seg[2], -seg[3]
        for s in range(n_s):
            _segment_quat(q, f, s, mount, seg)
            qw, qx, qy, qz = seg[0], seg[1], seg[2], seg[3]
            w = pw * qw - px * qx - py * qy - pz * qz
            x = pw * qx + px * qw + py * qz - pz * qy
            y = pw * qy - px * qz + py * qw + pz * qx
            z = pw * qz + px * qy - py * qx + pz * qw
            out[f, s, 0, 0] = 1 - 2 * (y * y + z * z)
            out[f, s, 0, 1] = 2 * (x * y - w * z)
            out[f, s, 0, 2] = 2 * (x * z + w * y)
            out[f, s, 1, 0] = 2 * (x * y + w * z)
            out[f, s, 1, 1] = 1 - 2 * (x * x + z * z)
            out[f, s, 1, 2] = 2 * (y * z - w * x)
            out[f, s, 2, 0] = 2 * (x * z - w * y)
            out[f, s, 2, 1] = 2 * (y * z + w * x)
            out[f, s, 2, 2] = 1 - 2 * (x * x + y * y)
    return out
