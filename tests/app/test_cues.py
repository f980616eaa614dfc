"""The end-of-session summary a patient reads: plain sentences, and an estimate said as one."""

from app.views.cues import summary_lines


def _summary(**extra):
    base = {"protocol": "fist_clench", "reps_planned": 2, "complete": True, "failure": "",
            "repetitions": [{"success": True, "detected": True, "attainment": 0.9, "reaction_time_s": 0.4}] * 2,
            "tam_percent": {"index": 80.0, "middle": 90.0}}
    return {**base, **extra}


def test_an_estimated_tam_is_said_as_an_estimate_with_its_spread():
    lines = summary_lines(_summary(tam_percent_sd={"index": 6.0, "middle": 8.0}, tam_estimated=True))
    line = next(text for text in lines if "typical full range" in text)
    assert "about 85 %" in line and "an estimate, give or take 7 %" in line


def test_a_measured_tam_has_no_estimate_note():
    line = next(text for text in summary_lines(_summary(tam_estimated=False)) if "typical full range" in text)
    assert "estimate" not in line and line.endswith("range.")


def test_the_attainment_is_said_as_about_so_much():
    line = next(text for text in summary_lines(_summary()) if "of the way" in text)
    assert line == "On average you moved about 90 % of the way to the target posture."


def test_an_estimated_attainment_is_said_as_an_estimate_with_its_spread():
    reps = [{"success": True, "detected": True, "attainment": 0.6, "attainment_sd": 0.12,
             "attainment_estimated": True, "reaction_time_s": 0.4},
            {"success": True, "detected": True, "attainment": 0.8, "attainment_sd": 0.16,
             "attainment_estimated": False, "reaction_time_s": 0.4},
            {"success": False, "detected": False, "attainment": None, "attainment_sd": None,
             "attainment_estimated": False}]
    line = next(text for text in summary_lines(_summary(repetitions=reps)) if "of the way" in text)
    assert line.startswith("On average you moved about 70 % of the way")
    assert "(an estimate, give or take 14 %" in line  # RMS of 12 and 16
    # Below the threshold (no repetition estimated): no estimate note, whatever the SD.
    for r in reps:
        r["attainment_estimated"] = False
    line = next(text for text in summary_lines(_summary(repetitions=reps)) if "of the way" in text)
    assert "estimate" not in line
