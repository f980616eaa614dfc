"""Where the joint angles' headings come from, in plain words: the magnetometers, the hand model, the gyroscopes.

A joint angle depends on the heading (the turn about the vertical) of the palm and of its digit's IMUs relative
to each other. The pipeline says per IMU and frame whether its magnetometer was used, rejected as disturbed, or
not used at all (heading from the hand model at the reference pose, then the gyroscope), and whether the
accelerometers run on offsets the session estimated itself (no calibration); :mod:`glove.pipeline.heading_status`
turns these bits into a source per joint. This widget shows the newest frame's as one line with a symbol (never
the colour alone) and, in its tooltip, which joints lean on which source:

- ``✓`` every joint's heading from the magnetometers;
- ``⚠`` a magnetometer is rejected as disturbed (a magnet, a phone, a steel table near the hand);
- ``ⓘ`` headings from the hand model and the gyroscopes for the whole session (no magnetometer calibration, or
  a field already disturbed at the reference pose), and accelerometers self-estimated without a calibration.
"""

from __future__ import annotations

import numpy as np
from PySide6.QtWidgets import QLabel, QWidget

from glove.hand_model.joints import JOINT_NAMES
from glove.orientation import Status
from glove.pipeline.heading_status import CONSTRAINT, GYRO, MAGNETOMETER, disturbed_imus, joint_heading_sources

_FROM_MODEL = np.uint16(Status.HEADING_FROM_MODEL)
_SELF_ACC = np.uint16(Status.ACC_SELF_CALIBRATED)


class HeadingStatusLabel(QLabel):
    """One line on the heading sources of the newest frame; empty (hidden) until a frame arrives."""

    def __init__(self, parent: QWidget | None = None):
        super().__init__(parent)
        self.setAccessibleName(self.tr("heading sources"))
        self.setWordWrap(True)
        self._shown: tuple | None = None
        self.hide()

    def set_status(self, bits: np.ndarray | None, sensor_segments) -> None:
        """Show the newest frame's status: ``bits`` (S,) uint16 :class:`glove.orientation.Status` bits of each
        IMU (the pipeline's ``orientation_status`` row), ``sensor_segments`` the IMUs' segments; None hides it."""
        if bits is None or len(sensor_segments) == 0:
            self._shown = None
            self.setText("")
            self.hide()
            return
        bits = np.asarray(bits, dtype=np.uint16).reshape(1, -1)
        key = (bits.tobytes(), tuple(sensor_segments))
        if key == self._shown:
            return  # the same words as the last frame: no relayout
        self._shown = key
        sources = joint_heading_sources(bits, sensor_segments)[0]
        text = self._headline(bits[0], sources)
        if bool(np.any(bits & _SELF_ACC)):
            text += " " + self.tr("ⓘ Not calibrated: the accelerometers are corrected from this session's own data.")
        self.setText(text)
        self.setToolTip(self._details(sources))
        self.show()

    def _headline(self, bits: np.ndarray, sources: np.ndarray) -> str:
        if disturbed_imus(bits).any():
            return self.tr("⚠ Magnetic field disturbed: finger headings from the hand model and the gyroscopes.")
        if bool(np.any(bits & _FROM_MODEL)):
            return self.tr("ⓘ Headings from the hand model and the gyroscopes (they drift slowly); "
                           "a calibration adds the magnetometers.")
        if np.any(sources == CONSTRAINT):
            return self.tr("✓ Headings from the magnetometers and the joints' constraints.")
        return self.tr("✓ Headings from the magnetometers.")

    def _details(self, sources: np.ndarray) -> str:
        # One whole sentence per source (a translation may need another word order than "N joints from X").
        lines = {MAGNETOMETER: self.tr("Joints with headings from the magnetometers: {count}"),
                 CONSTRAINT: self.tr("Joints with headings from the joints' constraints: {count}"),
                 GYRO: self.tr("Joints with headings from the hand model and the gyroscopes: {count}")}
        counts = {code: int(np.sum(sources[: len(JOINT_NAMES)] == code)) for code in lines}
        return "\n".join(lines[code].format(count=n) for code, n in counts.items() if n)
