"""``bench disturbance`` on one held-out CyberGlove repetition: the uncalibrated conditions' figures and targets."""

import pytest

from glove.benchmarks.disturbance import measure


@pytest.mark.shared_data
def test_one_repetition_uncalibrated_with_and_without_the_self_estimate(shared_data):
    folder = shared_data / "cyberglove"
    on = measure(folder, 1, ("full",), conditions=("uncalibrated",))["layouts"]["full"]
    off = measure(folder, 1, ("full",), conditions=("uncalibrated",), acc_self=False)["layouts"]["full"]
    # The clean run is calibrated: the self-estimate leaves it alone.
    assert on["clean"]["per_joint_deg"] == off["clean"]["per_joint_deg"]
    assert on["uncalibrated"]["target"]["kind"] == "worst" and on["uncalibrated"]["target"]["limit_deg"] == 3.0
    # Measured on s4's first repetition: mean over the joints 1.31 deg against 2.40 on the raw accelerometers (worst
    # 5.1 against 8.2).
    assert on["uncalibrated"]["mean_deg"] < 0.8 * off["uncalibrated"]["mean_deg"], (on["uncalibrated"],
                                                                                   off["uncalibrated"])
