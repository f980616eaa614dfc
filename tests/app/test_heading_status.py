"""The live view's heading-sources line (app.widgets.heading_status) on the status bits of real pipeline runs:
a simulated glove with a magnet beside the hand, and one without any calibration."""

from __future__ import annotations

import numpy as np
import pytest

from app.widgets.heading_status import HeadingStatusLabel
from glove.calibration.session import calibrate_session
from glove.hand_model.hand import hand_from_size
from glove.orientation import Status
from glove.pipeline import reconstruct
from glove.simulator.scenario import Scenario, run_scenario


@pytest.fixture(scope="module")
def runs():
    """The pipeline's per-frame status (K, S) of a calibrated glove with a magnet 3 cm from the palm, of the same
    glove clean, and of it uncalibrated; with the IMUs' segments."""
    cal = calibrate_session(run_scenario(Scenario(motion="calibration", layout="full", seed=3))).calibration
    hand = hand_from_size(180.0)
    out = {}
    for name, kw, c in (("magnet", {"magnet_cm": 3.0}, cal), ("clean", {}, cal), ("uncalibrated", {}, None)):
        rec = run_scenario(Scenario(motion="fist_clench", layout="full", reps=2, seed=3, **kw))
        out[name] = reconstruct(rec, hand, c).orientation_status
    return out, rec.glove.sensor_segments


def test_a_disturbed_field_says_so_in_words_and_a_symbol(qtbot, runs):
    status, segs = runs
    label = HeadingStatusLabel()
    qtbot.addWidget(label)
    assert label.isHidden()  # nothing to say before a frame
    rows = np.flatnonzero(np.any(status["magnet"] & np.uint16(Status.MAG_DISTURBED), axis=1))
    assert rows.size  # the magnet is seen by the screen (the real bits, not made up)
    label.set_status(status["magnet"][rows[-1]], segs)
    assert not label.isHidden()
    assert label.text().startswith("⚠ Magnetic field disturbed: finger headings from the hand model")
    assert "Joints with headings from the hand model and the gyroscopes: " in label.toolTip()


def test_a_clean_frame_and_an_uncalibrated_glove(qtbot, runs):
    status, segs = runs
    label = HeadingStatusLabel()
    qtbot.addWidget(label)
    clean = status["clean"][-1]
    assert not np.any(clean & np.uint16(Status.MAG_DISTURBED | Status.HEADING_FROM_MODEL))
    label.set_status(clean, segs)
    assert label.text() == "✓ Headings from the magnetometers."
    assert label.toolTip() == "Joints with headings from the magnetometers: 20"
    raw = status["uncalibrated"][-1]
    assert np.all(raw & np.uint16(Status.HEADING_FROM_MODEL))
    assert np.any(raw & np.uint16(Status.ACC_SELF_CALIBRATED))  # the fingers moved enough by the end
    label.set_status(raw, segs)
    assert label.text().startswith("ⓘ Headings from the hand model and the gyroscopes")
    assert "accelerometers are corrected from this session's own data" in label.text()
    label.set_status(None, segs)
    assert label.isHidden()
