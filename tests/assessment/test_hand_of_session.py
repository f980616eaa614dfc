"""The hand of a session without a glove: which hand a session measures (and the glove refused), its role,
the unaffected hand as the patient's norm, and trends and history per hand (direct Database calls)."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import numpy as np
import pytest

from app.cli import main
from assessment.metrics.norms import NORMS_EVENT, PatientNorms, stored_norms
from assessment.metrics.range_of_motion import NORM_MAX_TAM_SD_RAD, PUBLISHED_NORM
from assessment.session.norms import patient_norms
from assessment.session.sides import GloveSideUnknown, WrongGlove, hand_role, session_side
from assessment.storage import Database, SessionRecorder
from assessment.summaries import hands_of, patient_history, trend_series
from glove.hand_model.joints import FINGERS, JOINT_NAMES
from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments

from .report_seed import storage_clock

DEG = np.pi / 180.0
START = datetime(2026, 11, 2, 10, 0, tzinfo=timezone.utc)


# --- the hand a session measures --------------------------------------------------------------------------

def test_a_glove_that_says_its_hand_is_that_hand_unless_the_exercise_is_for_the_other():
    assert session_side("left", None) == "left"
    assert session_side("left", "left") == "left"
    assert session_side("right", "right", worn_hand="right") == "right"
    with pytest.raises(WrongGlove) as exc:
        session_side("right", "left")
    assert str(exc.value) == ("This glove is for the right hand. Today's exercise is for the left hand: "
                              "put on the left-hand glove, or choose the right hand.")
    with pytest.raises(WrongGlove, match="This glove is for the left hand"):
        session_side("left", None, worn_hand="right")  # the glove knows better than what was said


def test_a_glove_that_cannot_say_needs_the_hand_said():
    with pytest.raises(GloveSideUnknown, match="does not say which hand it is for: say it with --hand"):
        session_side("unknown", None, ask="say it with --hand")
    with pytest.raises(GloveSideUnknown):  # the exercise's hand is not the hand wearing the glove
        session_side("unknown", "left")
    assert session_side("unknown", "left", worn_hand="left") == "left"
    assert session_side("unknown", None, worn_hand="right") == "right"
    with pytest.raises(WrongGlove, match="This glove is for the right hand. Today's exercise is for the left"):
        session_side("unknown", "left", worn_hand="right")
    with pytest.raises(ValueError):
        session_side("left", "both")


def test_the_role_of_a_hand_follows_the_patients_affected_side(tmp_path):
    assert hand_role("left", "left") == "affected" and hand_role("left", "right") == "unaffected"
    assert hand_role("unknown", "right") == "unknown"
    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("P")
        assert db.affected_hand(pid) == "unknown"
        db.set_affected_hand(pid, "left")
        assert db.affected_hand(pid) == "left"
        with pytest.raises(ValueError):
            db.set_affected_hand(pid, "both")
        with pytest.raises(ValueError):
            db.affected_hand(pid + 1)


# --- the unaffected hand as the norm ----------------------------------------------------------------------

def store(db, pid, day, hand, role, tam_deg, sd_deg=11.4, graded=True, status="complete", lost=0,
          layout="full", norms: PatientNorms | None = None) -> int:
    """A stored session of hand ``hand`` with TAM ``tam_deg`` (per finger or one for all), at ``day``."""
    glove = GloveInfo("SEED-1", "test", layout, layout_segments(layout), 100.0, hand=hand)
    with storage_clock(START + timedelta(days=day)):
        sid = db.start_session(pid, glove, "range_of_motion", source="seed://", hand=hand, hand_role=role)
        rec = SessionRecorder(db, sid)
        n = glove.n_imus
        seq = np.arange(100, dtype=np.uint16)
        if lost:
            seq = np.concatenate([seq[:50], seq[50:] + lost]).astype(np.uint16)
        z = np.zeros((100, n, 3), np.int16)
        rec.add_frames(np.arange(100, dtype=np.int64) * 10_000, seq, z, z, z, np.zeros((100, n), np.uint8))
        if norms is not None:
            rec.add_event(0.0, NORMS_EVENT, norms.to_event())
        tam_events = {}
        for f in FINGERS:
            t = float((tam_deg[f] if isinstance(tam_deg, dict) else tam_deg) * DEG)
            norm = norms.tam[f] if norms is not None and f in norms.tam else PUBLISHED_NORM
            db.add_metric(sid, "tam_rad", t, "rad", subject=f, sd=sd_deg * DEG, estimated=True)
            db.add_metric(sid, "tam_percent_of_normal", 100.0 * t / norm.norm_rad, "%", subject=f)
            tam_events[f] = {"tam_rad": t, "sd_rad": sd_deg * DEG, "estimated": True, "graded": graded,
                             "norm_rad": norm.norm_rad, "norm_source": norm.source}
        for j in JOINT_NAMES:
            est = j.endswith("_dip_flex")
            db.add_metric(sid, "arom_rad", (60.0 + (10 if hand == "right" else 0)) * DEG, "rad", subject=j,
                          sd=(11.3 if est else 2.0) * DEG, estimated=est)
        rec.add_event(30.0, "finished", {"complete": True, "tam": tam_events})
        rec.finish(status, "" if status == "complete" else "the glove stream ended before the protocol did")
    return sid


def test_the_norm_is_the_unaffected_hands_most_recent_good_session(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("P", affected_hand="left")
        assert patient_norms(db, pid, "left", "affected").session_id is None  # nothing measured yet
        first = store(db, pid, 0, "right", "unaffected", 250.0)
        good = store(db, pid, 1, "right", "unaffected", {"index": 255.0, "middle": 262.0, "ring": 258.0,
                                                            "little": 240.0})
        store(db, pid, 2, "right", "unaffected", 270.0, graded=False)  # a fist only: not graded, no norm
        store(db, pid, 3, "right", "unaffected", 270.0, status="incomplete")
        store(db, pid, 4, "right", "unaffected", 270.0, lost=40)  # frames lost: not a good session
        store(db, pid, 5, "right", "unaffected", 270.0, layout="reduced", sd_deg=30.0)  # too uncertain
        store(db, pid, 6, "left", "affected", 150.0)  # the affected hand is never its own norm
        norms = patient_norms(db, pid, "left", "affected")
        assert norms.session_id == good and norms.side == "right"
        assert norms.source == f"the unaffected right hand, session {good}"
        assert norms.tam["index"].norm_rad == pytest.approx(255.0 * DEG)
        assert norms.tam["little"].norm_rad == pytest.approx(240.0 * DEG)
        assert {n.source for n in norms.tam.values()} == {norms.source}
        # Its measured joint ranges are the joints' norms; the DIPs, estimated on every glove, are not.
        assert norms.joints["index_pip_flex"].arc_rad == pytest.approx(70.0 * DEG)
        assert not any(j.endswith("_dip_flex") for j in norms.joints)
        # Only sessions before a given start count; the unaffected hand and an unknown side use published norms.
        before = db.session(good).started_utc
        assert patient_norms(db, pid, "left", "affected", before_utc=before).session_id == first
        assert patient_norms(db, pid, "right", "unaffected").session_id is None
        assert patient_norms(db, pid, "left", "unknown").session_id is None
        assert PatientNorms.from_event(norms.to_event()).to_event() == norms.to_event()
        assert 18.0 * DEG < NORM_MAX_TAM_SD_RAD < 19.0 * DEG


def test_trends_history_and_the_norm_are_per_hand(tmp_path, capsys):
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        pid = db.add_patient("Lefty", affected_hand="left")
        store(db, pid, 0, "left", "affected", 130.0)  # before the unaffected hand was measured
        right = store(db, pid, 1, "right", "unaffected", 260.0)
        norms = patient_norms(db, pid, "left", "affected")
        store(db, pid, 2, "left", "affected", 156.0, norms=norms)
        rows = patient_history(db, "Lefty")
        assert [r.hand for r in rows] == ["left", "right", "left"] and hands_of(rows) == ["left", "right"]
        assert [r.hand_words for r in rows] == ["left hand (affected)", "right hand (unaffected)",
                                                "left hand (affected)"]
        assert rows[0].norm == PUBLISHED_NORM.source
        assert rows[2].norm == f"the unaffected right hand, session {right}"
        assert rows[2].fingers["index"].percent_of_normal == pytest.approx(60.0)
        assert rows[2].joints["index_pip_flex"].norm.source == rows[2].norm  # the AROM's norm too
        assert rows[2].joints["index_pip_flex"].percent_of_normal == pytest.approx(60.0 / 70.0 * 100.0)
        assert rows[0].joints["index_pip_flex"].norm.source.startswith("aaos")  # published
        left = trend_series(rows, "tam", hand="left")["index"]
        right_tam = trend_series(rows, "tam", hand="right")["index"]
        assert np.allclose(left[[0, 2]], [50.0, 60.0]) and np.isnan(left[1])
        assert np.isnan(right_tam[[0, 2]]).all() and right_tam[1] == pytest.approx(100.0)
        assert rows[2].to_dict()["hand"] == "left" and rows[2].to_dict()["norm"] == rows[2].norm
    assert main(["history", "--patient", "Lefty", "--db", str(path)]) == 0
    out = capsys.readouterr().out
    left_block, right_block = out.split("\nleft hand (affected): 2 session(s)")[1].split("\nright hand (unaffected)")
    assert f"norm: the unaffected right hand, session {right}" in left_block.splitlines()[0]
    assert "norm: published norm (260 deg)" in left_block  # the first session's own norm, said on its line
    assert right_block.startswith(": 1 session(s); norm: published norm (260 deg)")
    assert stored_norms([]) is None


def test_the_report_says_each_hand_and_the_norm_it_used(tmp_path):
    from assessment.report import report_figures
    from tests.assessment.test_report import page_text

    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("Lefty", affected_hand="left")
        store(db, pid, 0, "left", "affected", 130.0)
        right = store(db, pid, 1, "right", "unaffected", 260.0)
        store(db, pid, 2, "left", "affected", 156.0, norms=patient_norms(db, pid, "left", "affected"))
        pages = [page_text(f) for f in report_figures(db, "Lefty")]
    own = f"the unaffected right hand, session {right}"
    assert "range of motion, left hand (affected)" in pages[0] and "right hand (unaffected)" in pages[0]
    # One line per hand in the trends, the hand named in the legend.
    assert "index, left" in pages[1] and "index, right" in pages[1]
    assert "solid: left hand (affected); dashed: right hand (unaffected)." in pages[1]
    latest = [p for p in pages if p.startswith("Latest session of the")]
    assert len(latest) == 2 and latest[0].startswith("Latest session of the left hand (affected)")
    assert latest[1].startswith("Latest session of the right hand (unaffected)")
    assert f"Norm: {own}." in latest[0] and "Norm: published norm (260 deg)." in latest[1]
    left_pages = " ".join(pages[pages.index(latest[0]):pages.index(latest[1])])
    assert own in left_pages.split("Total Active Motion and ASSH grade")[1]  # the finger table's norm used


def test_a_simulated_glove_never_runs_on_the_calibration_of_its_other_hand(tmp_path):
    """A left and a right simulated glove of one seed share a serial number but not their errors."""
    from assessment.session.calibration import CALIBRATION_KIND, stored_calibration
    from glove.calibration import GloveCalibration, ImuCalibration

    right = GloveInfo("SIM-0005", "sim", "reduced", layout_segments("reduced"), 100.0, hand="right")
    left = GloveInfo("SIM-0005", "sim", "reduced", layout_segments("reduced"), 100.0, hand="left")
    params = GloveCalibration(tuple(ImuCalibration() for _ in range(right.n_imus))).to_dict()
    with Database.open(tmp_path / "db.sqlite3") as db:
        gid = db.register_glove(right)
        cal = db.add_calibration(gid, CALIBRATION_KIND, {**params, "glove_hand": "right"})
        assert stored_calibration(db, right)[1] == cal
        said = []
        assert stored_calibration(db, left, said.append)[1:] == (None, None)
        assert said == [f"calibration {cal} of glove SIM-0005 was made for its right-hand glove; ignored"]
        plain = db.add_calibration(gid, CALIBRATION_KIND, params)  # the wizard's: a real glove is one hand's
        assert stored_calibration(db, left)[1] == plain
