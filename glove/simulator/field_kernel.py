"""The field of many still dipoles at many points, compiled: a steel table's patches at every IMU and sample.

A table top of 144 patches seen by 12 IMUs over a minute at 100 Hz is 10 million dipole evaluations: numpy
needs temporaries of (M, S, chunk, 3) for each chunk of patches, one compiled loop none (times in
``docs/simulator-disturbance.md``). Same
formula as :func:`glove.simulator.field_sources.dipole_field_uT`, term by term; the tests hold the two to 1e-9
µT. Without numba (or where it cannot load) the numpy path runs.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from glove.simulator.dipole import dipole_field_uT


@functools.cache
def _kernel():
    try:
        from numba import njit
    except Exception:  # noqa: BLE001 - no numba, or it cannot cache (frozen app): the numpy path runs
        return None

    @njit(cache=True, nogil=True)
    def still_dipoles(pos, mom, pts, constant, min_distance, out):  # pragma: no cover - compiled
        for k in range(pts.shape[0]):
            bx = 0.0
            by = 0.0
            bz = 0.0
            for p in range(pos.shape[0]):
                rx = pts[k, 0] - pos[p, 0]
                ry = pts[k, 1] - pos[p, 1]
                rz = pts[k, 2] - pos[p, 2]
                d = max(math.sqrt(rx * rx + ry * ry + rz * rz), min_distance)
                ux = rx / d
                uy = ry / d
                uz = rz / d
                mx = mom[p, 0]
                my = mom[p, 1]
                mz = mom[p, 2]
                mr = mx * ux + my * uy + mz * uz
                c = constant / (d * d * d)
                bx += c * (3.0 * ux * mr - mx)
                by += c * (3.0 * uy * mr - my)
                bz += c * (3.0 * uz * mr - mz)
            out[k, 0] += bx
            out[k, 1] += by
            out[k, 2] += bz

    return still_dipoles


def add_still_dipoles(out: np.ndarray, positions_m: np.ndarray, moments_A_m2: np.ndarray, points_m: np.ndarray,
                      constant: float, min_distance_m: float, backend: str = "auto") -> None:
    """Add the field of P still dipoles at K points to ``out`` in place.

    Parameters
    ----------
    out
        (..., 3) µT, C-contiguous float64, the shape of ``points_m``.
    positions_m, moments_A_m2
        (P, 3) dipole positions (m) and moments (A·m²), earth frame.
    points_m
        (..., 3) points, m.
    constant, min_distance_m
        µ0/4π in µT·m/A and the distance below which the distance is held, m.
    backend
        ``"auto"`` (compiled when numba loads), ``"numba"`` or ``"numpy"``.
    """
    kernel = _kernel() if backend in ("auto", "numba") else None
    if backend == "numba" and kernel is None:
        raise ValueError("backend 'numba' is not available")
    if kernel is not None:
        if not (out.flags.c_contiguous and out.dtype == np.float64):
            raise ValueError("out must be a C-contiguous float64 array")
        flat = out.reshape(-1, 3)  # a view: the kernel adds in place
        kernel(np.ascontiguousarray(positions_m, dtype=np.float64),
               np.ascontiguousarray(moments_A_m2, dtype=np.float64),
               np.ascontiguousarray(points_m, dtype=np.float64).reshape(-1, 3), float(constant), float(min_distance_m),
               flat)
        return
    # Chunks keep the (..., chunk, 3) arrays small.
    for k in range(0, positions_m.shape[0], 36):
        p, m = positions_m[k : k + 36], moments_A_m2[k : k + 36]
        out += dipole_field_uT(m, p, points_m[..., None, :]).sum(axis=-2)
