"""Which calibration a session's glove runs with: the latest one stored for its serial number, or, for a
simulated glove that has none, one made from the glove's own simulated calibration session.

A real glove without a stored calibration runs on raw sensors without the magnetometer (the session says
so); the GUI's calibration wizard or ``glove-rehab calibrate`` makes one.

A calibration made here says which hand's glove it was made for (``glove_hand`` beside the calibration's
own keys): a simulated left glove and right glove of one seed share a serial number but not their errors
(the left one is the mirror image), so neither may run on the other's calibration.
"""

from __future__ import annotations

from typing import Callable

from assessment.storage import Database
from glove.calibration import GloveCalibration
from glove.hardware.device import GloveInfo

CALIBRATION_KIND = "imu"  # as the calibration wizard and ``glove-rehab calibrate`` store it


def stored_calibration(db: Database, glove: GloveInfo,
                       log: Callable[[str], None] = lambda _text: None
                       ) -> tuple[int, int | None, GloveCalibration | None]:
    """(glove id, calibration id, calibration) of ``glove`` in ``db``; the calibration only if it is
    readable and fits the glove (same number of IMUs), else ``(glove id, None, None)``."""
    glove_id = db.register_glove(glove)
    found = db.latest_calibration(glove_id, CALIBRATION_KIND)
    if found is None:
        return glove_id, None, None
    cal_id, params = found
    try:
        calibration = GloveCalibration.from_dict(params)
    except (KeyError, TypeError, ValueError):
        calibration = None
    if calibration is None or len(calibration.imus) != glove.n_imus:
        log(f"calibration {cal_id} of glove {glove.serial_number} does not fit it; ignored")
        return glove_id, None, None
    made_for = params.get("glove_hand")
    if made_for is not None and made_for != glove.hand:
        log(f"calibration {cal_id} of glove {glove.serial_number} was made for its {made_for}-hand glove; ignored")
        return glove_id, None, None
    log(f"calibration {cal_id} of glove {glove.serial_number} (stored)")
    return glove_id, cal_id, calibration


def glove_calibration(db: Database, source, glove: GloveInfo, log: Callable[[str], None] = lambda _text: None
                      ) -> tuple[int, int | None, GloveCalibration | None]:
    """(glove id, calibration id, calibration) for a session reading ``source``.

    A simulated glove (:class:`~assessment.simulated_patient_source.CuedSimulatedGlove`) with no usable
    stored calibration first runs its own calibration session (still, six poses, figure-eight), is
    calibrated from it, and the calibration is stored for the next sessions.
    """
    from assessment.simulated_patient_source import CuedSimulatedGlove, calibration_recording

    glove_id, cal_id, calibration = stored_calibration(db, glove, log)
    if calibration is not None:
        return glove_id, cal_id, calibration
    if isinstance(source, CuedSimulatedGlove):
        from glove.calibration.session import calibrate_session

        log(f"glove {glove.serial_number} has no calibration: running its calibration session "
            "(still, six poses, figure-eight)")
        report = calibrate_session(calibration_recording(source.settings))
        for problem in report.problems:
            log(f"  calibration: {problem}")
        cal_id = db.add_calibration(glove_id, CALIBRATION_KIND,
                                    {**report.calibration.to_dict(), "glove_hand": glove.hand})
        log(f"calibration {cal_id} stored for glove {glove.serial_number}")
        return glove_id, cal_id, report.calibration
    log(f"glove {glove.serial_number} has no calibration: raw sensors, no magnetometer (run `glove-rehab calibrate`)")
    return glove_id, None, None
