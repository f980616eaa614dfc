"""One filter object for a whole glove: S sensors, ``update()`` per frame and ``run()`` over a recording."""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass

import numpy as np

from glove import quaternion as quat
from glove.orientation import frames as frames_mod
from glove.orientation.euler_ekf import EulerEkf
from glove.orientation.initial import from_acc_mag
from glove.orientation.inputs import Status, check_rate, prepare
from glove.orientation.rest import RestDetector
from glove.orientation.settings import DEFAULT_SETTINGS, OrientationSettings
from glove.orientation.vector_ekf import VectorEkf

_NOT_INITIALISED = np.uint16(Status.NOT_INITIALISED)
_REST = np.uint16(Status.REST)

#: Implementations of the per-frame loop (``OrientationFilter(backend=...)``). Both give the same numbers (to
#: rounding, checked to 1e-9 by the tests); ``"numba"`` is several times faster, ``"numpy"`` is the readable
#: reference. ``"auto"`` takes numba when it can be imported.
BACKENDS: tuple[str, ...] = ("auto", "numba", "numpy")
#: Environment variable giving the backend when none is passed (default ``"auto"``), e.g. ``numpy`` to debug.
BACKEND_ENV = "GLOVE_ORIENTATION_BACKEND"


@functools.cache
def _numba_loop_class() -> type | None:
    try:
        from glove.orientation.kernel_numba import NumbaLoop
    # ImportError without numba; RuntimeError where numba cannot cache, e.g. in a frozen app without sources.
    except Exception:  # noqa: BLE001
        return None
    return NumbaLoop


def numba_available() -> bool:
    """Whether the compiled loop can be loaded (numba is a dependency, but the numpy path works without it)."""
    return _numba_loop_class() is not None


def resolve_backend(backend: str | None, settings: OrientationSettings) -> str:
    """The backend that runs: ``"numba"`` or ``"numpy"``.

    ``None`` reads :data:`BACKEND_ENV` (default ``"auto"``). ``"auto"`` is ``"numba"`` when the compiled loop
    loads (numba installed) and the observation model is ``"vector"`` (the compiled loop covers that model only),
    else ``"numpy"``.
    Asking for ``"numba"`` where it cannot run raises ``ValueError``.
    """
    name = os.environ.get(BACKEND_ENV, "auto") if backend is None else backend
    if name not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {name!r}")
    if name == "numpy":
        return name
    possible = settings.observation == "vector" and numba_available()
    if name == "numba" and not possible:
        why = (
            "numba is not installed (or cannot load the compiled loop)"
            if settings.observation == "vector"
            else "it runs the 'vector' model only"
        )
        raise ValueError(f"backend 'numba' is not available: {why}")
    return "numba" if possible else "numpy"


@dataclass(frozen=True)
class BatchResult:
    """Output of :meth:`OrientationFilter.run`.

    Attributes
    ----------
    quaternion
        (N, S, 4) wxyz, sensor to ENU; NaN before a sensor's first valid accelerometer sample.
    status
        (N, S) uint16 :class:`~glove.orientation.inputs.Status` bits.
    """

    quaternion: np.ndarray
    status: np.ndarray


class OrientationFilter:
    """Orientation of S IMUs from gyroscope, accelerometer and (optionally) magnetometer samples.

    Each sensor starts from its first valid accelerometer sample (with the magnetometer for the heading when there
    is one) and is then advanced frame by frame. ``update()`` and ``run()`` share one code path, so feeding a
    recording frame by frame gives the same numbers as running it at once.

    Parameters
    ----------
    n_sensors
        S, the number of IMUs.
    rate_hz
        Sample rate, Hz (the device's nominal rate; the sample period is ``1 / rate_hz``).
    settings
        Filter settings; :data:`~glove.orientation.settings.DEFAULT_SETTINGS` when ``None``.
    backend
        Implementation of the per-frame loop, one of :data:`BACKENDS`; ``None`` for :data:`BACKEND_ENV` or
        ``"auto"`` (see :func:`resolve_backend`). It changes the speed, not the numbers.
    """

    def __init__(
        self,
        n_sensors: int,
        rate_hz: float,
        settings: OrientationSettings | None = None,
        backend: str | None = None,
    ) -> None:
        if int(n_sensors) != n_sensors or n_sensors < 1:
            raise ValueError(f"n_sensors must be a positive integer, got {n_sensors!r}")
        self.n_sensors = int(n_sensors)
        self.rate_hz = check_rate(rate_hz)
        self.settings = DEFAULT_SETTINGS if settings is None else settings
        #: ``"numba"`` or ``"numpy"``: the implementation of the per-frame loop this filter runs.
        self.backend = resolve_backend(backend, self.settings)
        dt = 1.0 / self.rate_hz
        core_class = VectorEkf if self.settings.observation == "vector" else EulerEkf
        self._core = core_class(self.n_sensors, dt, self.settings)
        if self.backend == "numba":
            self._run_frames = _numba_loop_class()(self._core)
        #: Screen the inputs in one compiled pass (the same numbers; ``bench throughput`` times both).
        self.compiled_inputs = self.backend == "numba"
        self._rest = RestDetector(self.n_sensors, dt, self.settings)
        self._initialised = np.zeros(self.n_sensors, dtype=bool)
        self._status = np.full(self.n_sensors, _NOT_INITIALISED)
        # Once every sensor has started, the loop skips the start-up check for good.
        self._all_started = False

    @property
    def quaternion(self) -> np.ndarray:
        """(S, 4) current orientations, wxyz sensor to ENU (NaN for sensors not yet initialised)."""
        return np.where(self._initialised[:, None], self._core.q, np.nan)

    @property
    def gyr_bias_rad_s(self) -> np.ndarray:
        """(S, 3) current gyroscope bias estimates, rad/s (zeros for the paper's model, which has none)."""
        return self._core.bias_rad_s.copy()

    def turn_sensors(self, turns_wxyz: np.ndarray) -> None:
        """Turn every started sensor's state by ``turns_wxyz`` (S, 4), ``q <- q turn`` (sensor frame): an input's
        correction changed (``glove.calibration.self_acc``), and the state moves where the new one puts gravity
        rather than swinging there over seconds. The filter's earth-frame memory stays as it is."""
        turned = quat.multiply(self._core.q, np.asarray(turns_wxyz, dtype=float))
        turned /= np.linalg.norm(turned, axis=-1, keepdims=True)
        self._core.q = np.where(self._initialised[:, None], turned, self._core.q)

    @property
    def status(self) -> np.ndarray:
        """(S,) uint16 status bits of the last frame."""
        return self._status.copy()

    def update(self, gyr_rad_s: object, acc_m_s2: object, mag_uT: object | None = None) -> np.ndarray:
        """Advance by one frame.

        Parameters
        ----------
        gyr_rad_s, acc_m_s2, mag_uT
            (S, 3) samples of this frame (or (3,) when S is 1), rad/s, m/s^2 and uT; ``mag_uT`` may be ``None``.

        Returns
        -------
        (S, 4) orientations after this frame ((4,) for (3,) inputs).
        """
        one = np.ndim(gyr_rad_s) == 1

        def frame(a: object) -> object:
            if a is None:
                return None
            a = np.asarray(a, dtype=np.float64)
            if a.shape != ((3,) if one else (self.n_sensors, 3)):
                raise ValueError(f"update() expects arrays of shape ({self.n_sensors}, 3), got {a.shape}")
            return a.reshape(1, self.n_sensors, 3)

        result = self.run(frame(gyr_rad_s), frame(acc_m_s2), frame(mag_uT))
        return result.quaternion[0, 0] if one else result.quaternion[0]

    def run(self, gyr_rad_s: object, acc_m_s2: object, mag_uT: object | None = None) -> BatchResult:
        """Advance by N frames, continuing from the current state.

        Parameters
        ----------
        gyr_rad_s, acc_m_s2, mag_uT
            (N, S, 3) samples (rad/s, m/s^2, uT); ``mag_uT`` may be ``None`` (6-axis).

        Raises
        ------
        ValueError
            On wrong shapes or a sensor count other than S.
        """
        prepared = prepare(gyr_rad_s, acc_m_s2, mag_uT, self.settings, compiled=self.compiled_inputs)
        fr = frames_mod.build(prepared, self.settings)
        if fr.n_sensors != self.n_sensors:
            raise ValueError(f"this filter runs {self.n_sensors} sensors, the inputs hold {fr.n_sensors}")
        rest = self._rest.block(fr.acc_g, fr.acc_ok, fr.gyr_rad_s, fr.gyr_ok)
        fr.set_rest(rest)
        n = fr.n_frames
        out = np.empty((n, self.n_sensors, 4))
        status = fr.flags | (rest * _REST)
        # Start-up frames (until every sensor has had a valid accelerometer sample) always run in numpy.
        k = 0
        while k < n and not self._all_initialised():
            self._initialise(fr, k)
            self._step(fr, k, status, out)
            out[k][~self._initialised] = np.nan
            status[k][~self._initialised] |= _NOT_INITIALISED
            k += 1
        if k < n:
            if self.backend == "numba":
                self._run_frames(fr, k, status, out)
            else:
                for j in range(k, n):
                    self._step(fr, j, status, out)
        self._status = status[-1].copy()
        return BatchResult(out, status)

    def _step(self, fr: frames_mod.Frames, k: int, status: np.ndarray, out: np.ndarray) -> None:
        """One frame of the numpy reference loop."""
        added = self._core.step(fr, k)
        if added is not None:
            status[k] |= added
        out[k] = self._core.q

    def _all_initialised(self) -> bool:
        if not self._all_started:
            self._all_started = bool(self._initialised.all())
        return self._all_started

    def _initialise(self, fr: frames_mod.Frames, k: int) -> None:
        which = fr.acc_ok[k] & ~self._initialised
        if not which.any():
            return
        acc = np.where(which[:, None], fr.acc_g[k], [0.0, 0.0, 1.0])
        with_mag = which & fr.mag_ok[k]
        mag = np.where(with_mag[:, None], fr.acc_mag[k][:, :, 1], [0.0, 1.0, 0.0])
        q0 = np.where(with_mag[:, None], from_acc_mag(acc, mag), from_acc_mag(acc))
        self._core.initialise(which, q0, with_mag)
        self._initialised |= which
