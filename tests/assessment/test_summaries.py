"""The one session-summary module against a seeded database with known figures, and the Wilson interval."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.metrics import success_rate
from assessment.metrics.norms import joint_norms
from assessment.storage import Database
from assessment.summaries import (
    PUBLISHED_NORM_SOURCE,
    Value,
    describe_angle,
    describe_outcome,
    describe_success,
    patient_history,
    patients,
    trend_series,
)
from glove.hand_model.joints import JOINT_NAMES
from tests.assessment import report_seed as seed


@pytest.fixture(scope="module")
def history(tmp_path_factory):
    path = tmp_path_factory.mktemp("summaries") / "seed.db"
    seed.seed(path)
    with Database.open(path) as db:
        yield patient_history(db, seed.PATIENT), patients(db)


@pytest.mark.parametrize("k, n, low, high", [
    # Wilson score interval, z = 1.96 (Newcombe 1998, Table I; Brown, Cai & DasGupta 2001).
    (8, 10, 0.4902, 0.9433), (0, 10, 0.0, 0.2775), (10, 10, 0.7225, 1.0), (1, 2, 0.0945, 0.9055),
    (81, 263, 0.2553, 0.3662), (15, 148, 0.0624, 0.1605),
])
def test_the_success_interval_is_wilsons(k, n, low, high):
    r = success_rate([True] * k + [False] * (n - k))
    assert (r.successes, r.n) == (k, n)
    assert r.low == pytest.approx(low, abs=1e-4) and r.high == pytest.approx(high, abs=1e-4)


def test_sessions_are_dated_and_in_order(history):
    rows, listed = history
    assert len(rows) == len(seed.DAYS)
    assert [r.started.date() for r in rows] == [seed.session_date(s).date() for s in range(len(seed.DAYS))]
    assert [r.layout for r in rows] == list(seed.LAYOUTS)
    assert [name for _, name, _ in listed] == [seed.PATIENT]


def test_no_movement_is_counted_apart_and_enters_no_average(history):
    rows, _ = history
    for s, (r, outcomes) in enumerate(zip(rows, seed.OUTCOMES)):
        if s == 0:  # stored before v5: no movement could not be told from not successful
            assert (r.success.successes, r.success.attempts, r.success.no_movement) == (2, 6, 0)
            continue
        k, n, z = outcomes.count("s"), outcomes.count("s") + outcomes.count("n"), outcomes.count("0")
        assert (r.success.successes, r.success.attempts, r.success.no_movement) == (k, n, z)
        ref = success_rate([o == "s" for o in outcomes if o != "0"])
        assert (r.success.low, r.success.high) == pytest.approx((ref.low, ref.high))
        moved = [i for i, o in enumerate(outcomes) if o != "0"]
        assert r.rep_means["reaction_time_s"] == pytest.approx(np.mean([seed.reaction_s(s, i) for i in moved]))
    assert describe_success(rows[1].success) == "3 of 5 (60 %, 95 % CI 23-88 %); 1 without movement"


def test_failed_repetitions_say_why(history):
    rows, _ = history
    latest = rows[2]
    assert [r.outcome for r in latest.repetitions] == ["success"] * 3 + ["not_successful"]
    assert describe_outcome(latest.repetitions[3]) == f"not successful: {seed.REASON}"
    assert describe_outcome(rows[1].repetitions[5]) == "no movement detected"
    assert describe_outcome(rows[0].repetitions[2]) == "not successful: reason not recorded"
    assert [r.index for r in rows[3].failed] == [2]


def test_fingers_carry_grade_norm_and_how_sure(history):
    rows, _ = history
    old, reduced, last = rows[0], rows[2], rows[5]
    assert old.fingers["index"].tam.sd is None and old.fingers["index"].norm_source == PUBLISHED_NORM_SOURCE
    assert old.fingers["index"].graded is None
    little = reduced.fingers["little"]
    assert little.tam.estimated and np.degrees(little.tam.sd) == pytest.approx(seed.ESTIMATED_SD_DEG)
    assert little.percent_of_normal == seed.TAM_PERCENT["little"][2] and little.grade == "poor"
    assert not reduced.fingers["index"].tam.estimated and reduced.fingers["index"].grade == "fair"
    assert last.fingers["middle"].norm_source == seed.UNAFFECTED_NORM and last.fingers["middle"].grade == "good"
    assert last.fingers["index"].graded is True


def test_joints_sit_beside_their_published_normal_ranges(history):
    rows, _ = history
    norms = joint_norms()
    for s, r in enumerate(rows):
        assert set(r.joints) == set(JOINT_NAMES)
        for j in JOINT_NAMES:
            a = r.joints[j]
            assert np.degrees(a.arom.value) == pytest.approx(seed.arom_deg(s, j))
            assert a.norm == norms.get(j)
            if a.norm is not None:
                assert a.percent_of_normal == pytest.approx(100 * a.arom.value / norms[j].arc_rad)
    a = rows[0].joints
    pip = norms["index_pip_flex"]
    assert a["index_pip_flex"].describe_norm() == (f"{np.degrees(pip.min_rad):.0f} to {np.degrees(pip.max_rad):.0f} "
                                                   f"(arc {np.degrees(pip.arc_rad):.0f})")
    assert a["thumb_tmc_flex"].describe_norm() == "arc 53"  # Cooney 1981 gives the arc only
    assert a["index_mcp_abd"].describe_norm() == "no published norm" and np.isnan(a["index_mcp_abd"].percent_of_normal)
    assert rows[0].joints["index_dip_flex"].arom.sd is None
    assert rows[1].joints["index_dip_flex"].arom.estimated and not rows[1].joints["index_pip_flex"].arom.estimated


def test_data_quality_per_session(history):
    rows, _ = history
    q = rows[3].quality
    assert (q.lost_frames, q.reconnections, q.magnetic_disturbance_s) == (30, 1, 12.5)
    assert q.lost_s == pytest.approx(0.3) and q.frames == 200
    assert any("30 frames lost" in w for w in q.warnings) and any("incomplete" in w for w in q.warnings)
    assert rows[2].quality.warnings == ()


def test_trends_over_sessions(history):
    rows, _ = history
    np.testing.assert_allclose(trend_series(rows, "tam")["ring"], seed.TAM_PERCENT["ring"])
    np.testing.assert_allclose(trend_series(rows, "arom", "middle_pip_flex")["middle_pip_flex"],
                               [seed.arom_deg(s, "middle_pip_flex") for s in range(len(rows))])
    success = trend_series(rows, "success")["reached"]
    assert success[1] == pytest.approx(60.0) and success[5] == pytest.approx(100.0)
    with pytest.raises(ValueError):
        trend_series(rows, "tam", "index_pip_flex")


def test_numbers_are_worded_by_how_sure_they_are():
    r = float(np.radians(1.0))
    assert describe_angle(Value(72 * r, "rad", 2 * r, False)) == "72 +/- 2 deg"
    assert describe_angle(Value(72 * r, "rad", 9 * r, True)) == "about 72 +/- 9 deg (estimated)"
    assert describe_angle(Value(72 * r, "rad")) == "72 deg (SD not recorded)"
    assert describe_angle(None) == "-"


def test_history_json_carries_the_new_figures(history, tmp_path, capsys):
    import json

    from app.cli import main

    path = tmp_path / "seed.db"
    seed.seed(path)
    assert main(["history", "--patient", seed.PATIENT, "--db", str(path), "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)["sessions"]
    assert rows[1]["no_movement"] == 1 and rows[1]["attempts"] == 5 and rows[1]["success_ci95"][0] > 0.2
    assert rows[2]["tam"]["little"]["estimated"] is True and rows[0]["tam"]["little"]["sd_rad"] is None
    assert rows[3]["quality"]["lost_frames"] == 30
    assert rows[2]["failed_repetitions"] == [{"index": 3, "gesture": "fist_clench", "outcome": "not_successful",
                                              "failure_reason": seed.REASON}]
    assert main(["history", "--patient", seed.PATIENT, "--db", str(path)]) == 0
    out = capsys.readouterr().out
    assert "2026-10-19" in out and "~54" in out and "30 frames lost" in out and "~: about, estimated" in out
