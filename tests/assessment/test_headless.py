"""The headless commands end to end: ``session --headless --json``, ``history``, ``report`` into a temp db."""

from __future__ import annotations

import contextlib
import io
import json
import re
import shutil
import subprocess

import pytest

from app.cli import main
from assessment.storage import Database

SIM = "sim://?impairment=0.3&seed=4&glove_seed=21&speed=max"


def run_cli(capsys, *argv) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture(scope="module", params=("right", "left"))
def db_with_sessions(request, tmp_path_factory):
    """Two sessions of one patient whose ``request.param`` hand is affected, wearing that hand's glove (the
    second session reuses the glove's calibration), and their outputs.

    capsys is per test; the module-scoped runs capture stdout and stderr themselves.
    """
    path = tmp_path_factory.mktemp("headless") / "sessions.db"
    results = []
    for k, (protocol, reps) in enumerate((("fist_clench", 3), ("index_point", 2))):
        out, err = io.StringIO(), io.StringIO()
        # The first session records the affected side; the second takes the hand from the glove's hello.
        extra = ["--affected-hand", request.param, "--hand", request.param] if k == 0 else []
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(["session", "--headless", "--patient", "Ada Lovelace", "--protocol", protocol, "--reps",
                         str(reps), "--source", SIM + f"&hand={request.param}", "--db", str(path), "--json",
                         *extra])
        results.append((code, out.getvalue(), err.getvalue()))
    return path, results


def test_headless_session_prints_one_json_object_and_stores_the_session(db_with_sessions):
    path, results = db_with_sessions
    code, out, err = results[0]
    assert code == 0
    res = json.loads(out)  # one JSON object, nothing else on stdout
    assert res["status"] == "complete" and res["protocol"] == "fist_clench" and res["reps_planned"] == 3
    assert res["glove"] == {"serial_number": "SIM-0021", "layout": "reduced", "n_imus": 6}
    side = res["hand"]
    assert side in ("left", "right") and res["hand_role"] == "affected"
    assert res["norm"] == "published norm (260 deg)"  # the unaffected hand was never measured
    assert len(res["repetitions"]) == 3
    for k, r in enumerate(res["repetitions"]):
        assert r["index"] == k and r["cued"] == "fist_clench"
        assert r["recognised"] == "fist_clench" and 0.6 <= r["confidence"] <= 1.0
        assert r["success"] and 0.1 < r["metrics"]["reaction_time_s"] < 1.5
        assert (r["outcome"], r["failure_reason"]) == ("success", "")
        assert {"movement_time_s", "peak_speed_rad_s", "sparc", "hold_s", "attainment"} <= set(r["metrics"])
    assert res["summary"]["recognised_as_cued"] == 3 and res["summary"]["success"]["successes"] == 3
    assert set(res["summary"]["tam"]) == {"index", "middle", "ring", "little"}
    for tam in res["summary"]["tam"].values():  # with its uncertainty, its norm, and whether it is graded
        assert tam["sd_deg"] > 0 and isinstance(tam["estimated"], bool) and isinstance(tam["graded"], bool)
        assert tam["norm_deg"] == 260.0 and "published" in tam["norm_source"]
    # Progress and cues went to stderr: the calibration session first (no calibration stored yet).
    assert "no calibration: running its calibration session" in err and "GO" in err and "repetition 3" in err
    with Database.open(path) as db:
        assert db.integrity_check() == []
        (s1, s2) = db.sessions(db.patient_id("Ada Lovelace"))
        assert s1.status == "complete" and s1.calibration_id == res["calibration_id"] is not None
        assert (s1.hand, s1.hand_role, s2.hand, s2.hand_role) == (side, "affected", side, "affected")
        assert db.affected_hand(db.patient_id("Ada Lovelace")) == side
        assert db.frame_count(s1.id) == res["quality"]["frames"] > 3000
        reps = db.repetitions(s1.id)
        assert [r["gesture"] for r in reps] == ["fist_clench"] * 3
        conf = [m for m in db.metrics(s1.id) if m["name"] == "recognition_confidence"]
        assert [m["subject"] for m in conf] == ["fist_clench"] * 3
        kinds = {k for _, k, _ in db.events(s1.id)}
        assert {"cue", "calibrated", "repetition", "recognition", "finished"} <= kinds
        t, angles, names = db.angles(s1.id)
        assert angles.shape == (t.size, 20) and t.size > 3000
        sd = db.angles_sd(s1.id)  # each angle's SD, stored beside it
        assert sd.shape == angles.shape and (sd > 0).all()
        assert [r["outcome"] for r in reps] == ["success"] * 3


def test_the_second_session_reuses_the_stored_calibration(db_with_sessions):
    path, results = db_with_sessions
    first, second = (json.loads(r[1]) for r in results)
    assert results[1][0] == 0 and second["status"] == "complete"
    assert second["calibration_id"] == first["calibration_id"]
    assert "(stored)" in results[1][2] and "running its calibration session" not in results[1][2]
    assert [r["recognised"] for r in second["repetitions"]] == ["index_point", "index_point"]
    assert all(r["metrics"]["individuation"] is not None for r in second["repetitions"])


def test_history_lists_the_sessions(db_with_sessions, capsys):
    path, results = db_with_sessions
    code, out, _ = run_cli(capsys, "history", "--patient", "Ada Lovelace", "--db", str(path), "--json")
    assert code == 0
    hist = json.loads(out)
    rows = hist["sessions"]
    assert [r["protocol"] for r in rows] == ["fist_clench", "index_point"]
    assert [r["session_id"] for r in rows] == [json.loads(r[1])["session_id"] for r in results]
    assert rows[0]["status"] == "complete" and rows[0]["repetitions"] == 3 and rows[0]["recognised_as_cued"] == 3
    assert 0.1 < rows[0]["mean_reaction_time_s"] < 1.5 and rows[0]["mean_tam_percent_of_normal"] > 20
    code, out, _ = run_cli(capsys, "history", "--patient", "Ada Lovelace", "--db", str(path))
    assert code == 0 and "fist_clench" in out and "index_point" in out and "2 session(s)" in out
    code, _, err = run_cli(capsys, "history", "--patient", "Nobody", "--db", str(path))
    assert code == 1 and "no patient" in err


def test_report_writes_a_pdf_with_pages(db_with_sessions, capsys, tmp_path):
    path, _ = db_with_sessions
    pdf = tmp_path / "report.pdf"
    code, out, _ = run_cli(capsys, "report", "--patient", "Ada Lovelace", "--out", str(pdf), "--db", str(path))
    assert code == 0 and "wrote" in out
    data = pdf.read_bytes()
    assert data[:5] == b"%PDF-" and data.rstrip().endswith(b"%%EOF")
    # Sessions, progress, the latest session's joints and fingers, the repetitions.
    assert len(re.findall(rb"/Type\s*/Page(?!s)", data)) == 4
    if shutil.which("pdftoppm"):
        subprocess.run(["pdftoppm", "-png", "-r", "40", str(pdf), str(tmp_path / "page")], check=True)
        pages = sorted(tmp_path.glob("page*.png"))
        assert len(pages) == 4 and all(p.stat().st_size > 5000 for p in pages)
    code, _, err = run_cli(capsys, "report", "--patient", "Nobody", "--out", str(tmp_path / "x.pdf"), "--db", str(path))
    assert code == 1 and "no patient" in err and not (tmp_path / "x.pdf").exists()


def test_session_needs_headless_and_a_known_protocol(capsys, tmp_path):
    code, _, err = run_cli(capsys, "session", "--patient", "A", "--protocol", "fist_clench", "--db",
                           str(tmp_path / "d.db"))
    assert code == 2 and "--headless" in err
    code, _, err = run_cli(capsys, "session", "--headless", "--patient", "A", "--protocol", "juggling",
                           "--db", str(tmp_path / "d.db"))
    assert code == 2 and "unknown protocol" in err
    code, _, err = run_cli(capsys, "session", "--headless", "--patient", "A", "--protocol", "fist_clench",
                           "--source", "sim://?wobble=1", "--db", str(tmp_path / "d.db"))
    assert code == 1 and "unknown option" in err


def test_time_under_magnetic_disturbance_is_stored(db_with_sessions, capsys, tmp_path):
    path, results = db_with_sessions
    assert json.loads(results[0][1])["quality"]["magnetic_disturbance_s"] < 1.0  # a clean room
    code, out, _ = run_cli(capsys, "session", "--headless", "--patient", "Ada Lovelace", "--protocol", "fist_clench",
                           "--reps", "3", "--source", SIM + "&magnetic_disturbance=1", "--db", str(path), "--json")
    assert code == 0
    quality = json.loads(out)["quality"]
    assert quality["magnetic_disturbance_s"] > 1.0  # the episode lasts 3-8 s
    with Database.open(path) as db:
        latest = db.sessions(db.patient_id("Ada Lovelace"))[-1]
        assert latest.magnetic_disturbance_s == pytest.approx(quality["magnetic_disturbance_s"])


def test_hand_length_is_stored_on_a_new_patient_and_used_for_the_pipeline(tmp_path, capsys, monkeypatch):
    import glove.pipeline

    used = []
    real = glove.pipeline.Pipeline

    def spy(glove_info, hand, *args, **kwargs):
        used.append(round(hand.hand_length_m * 1000.0, 3))
        return real(glove_info, hand, *args, **kwargs)

    monkeypatch.setattr(glove.pipeline, "Pipeline", spy)
    path = tmp_path / "sessions.db"
    common = ["session", "--headless", "--protocol", "fist_clench", "--reps", "1", "--source", SIM, "--db", str(path),
              "--json"]
    code, out, err = run_cli(capsys, *common, "--patient", "Big Hand", "--hand-length-mm", "205")
    assert code == 0, err
    assert json.loads(out)["hand_length_mm"] == 205.0 and used == [205.0]
    with Database.open(path) as db:
        assert db.hand_length_mm(db.patient_id("Big Hand")) == 205.0
    # The next session of the patient uses the stored length without being told.
    code, out, err = run_cli(capsys, *common, "--patient", "Big Hand")
    assert code == 0, err
    assert json.loads(out)["hand_length_mm"] == 205.0 and used == [205.0, 205.0]
    assert "205 mm long (the patient's stored length)" in err
    # Unknown: the simulated patient's own hand (180 mm by default), and nothing is stored.
    code, out, err = run_cli(capsys, *common, "--patient", "Unmeasured")
    assert code == 0 and json.loads(out)["hand_length_mm"] == 180.0
    with Database.open(path) as db:
        assert db.hand_length_mm(db.patient_id("Unmeasured")) is None


def test_a_hand_length_outside_the_model_is_refused_before_anything_is_stored(tmp_path, capsys):
    path = tmp_path / "sessions.db"
    for bad, why in (("300", "outside 100-260 mm"), ("long", "not a number of millimetres")):
        with pytest.raises(SystemExit) as exit_:
            main(["session", "--headless", "--patient", "X", "--protocol", "fist_clench", "--source", SIM,
                  "--db", str(path), "--hand-length-mm", bad])
        assert exit_.value.code == 2
        assert why in capsys.readouterr().err
    assert not path.exists()


def test_a_glove_for_the_other_hand_is_refused_and_one_that_cannot_say_needs_the_hand(tmp_path, capsys):
    path = tmp_path / "sessions.db"
    common = ["session", "--headless", "--patient", "Lefty", "--protocol", "fist_clench", "--reps", "1", "--db",
              str(path), "--json"]
    code, out, err = run_cli(capsys, *common, "--source", SIM + "&hand=right", "--hand", "left")
    assert code == 1 and out == ""
    assert err.strip().splitlines()[-1] == (
        "glove-rehab session: This glove is for the right hand. Today's exercise is for the left hand: "
        "put on the left-hand glove, or choose the right hand.")
    code, _, err = run_cli(capsys, *common, "--source", SIM + "&hand=unknown")
    assert code == 1 and err.strip().splitlines()[-1] == (
        "glove-rehab session: This glove does not say which hand it is for: say which hand wears it with "
        "--hand left or --hand right.")
    with Database.open(path) as db:
        assert db.sessions() == []  # refused before anything was stored
    code, out, err = run_cli(capsys, *common, "--source", SIM + "&hand=unknown", "--hand", "right")
    assert code == 0, err
    assert json.loads(out)["hand"] == "right" and json.loads(out)["hand_role"] == "unknown"


@pytest.mark.slow
def test_the_unaffected_hand_is_the_norm_of_the_affected_one(tmp_path, capsys):
    """A patient whose left hand is affected: the right hand's range-of-motion session is the left hand's norm."""
    path = tmp_path / "sessions.db"
    sim = "sim://?layout=full&impairment={}&seed=4&glove_seed={}&speed=max&hand={}"
    common = ["session", "--headless", "--patient", "Lefty", "--protocol", "range_of_motion", "--reps", "2",
              "--db", str(path), "--json"]
    code, out, err = run_cli(capsys, *common, "--affected-hand", "left", "--source", sim.format(0.0, 31, "right"))
    assert code == 0, err
    right = json.loads(out)
    assert (right["hand"], right["hand_role"], right["norm"]) == ("right", "unaffected", "published norm (260 deg)")
    code, out, err = run_cli(capsys, *common, "--source", sim.format(0.5, 32, "left"))
    assert code == 0, err
    left = json.loads(out)
    own = f"the unaffected right hand, session {right['session_id']}"
    assert (left["hand"], left["hand_role"], left["norm"]) == ("left", "affected", own)
    assert f"norm: {own}" in err
    for f, tam in left["summary"]["tam"].items():
        assert tam["norm_source"] == own and tam["norm_deg"] == pytest.approx(right["summary"]["tam"][f]["tam_deg"],
                                                                              abs=0.06)
        assert tam["percent_of_normal"] == pytest.approx(100.0 * tam["tam_deg"] / tam["norm_deg"], abs=0.1)
    code, out, _ = run_cli(capsys, "history", "--patient", "Lefty", "--db", str(path))
    assert code == 0 and f"left hand (affected): 1 session(s); norm: {own}" in out


def test_a_session_in_sets_rests_between_them_and_counts_for_the_program(tmp_path, capsys):
    """``--sets 2 --reps 2``: four repetitions measured, the rest between the sets said, and the session is one
    done session of a program of 2 x 2."""
    from datetime import date

    from assessment.programs import Exercise, Program, plan_for_today, save_program
    from assessment.programs.calendar import local_zone_name

    db = tmp_path / "s.db"
    with Database.open(db) as d:
        pid = d.add_patient("Sam Sets")
        save_program(d, pid, Program((Exercise("fist_clench", 2, 2),), sessions_per_day=1, days_per_week=7,
                                     start=date.today()), zone_name=local_zone_name())
    code, out, err = run_cli(capsys, "session", "--headless", "--patient", "Sam Sets", "--protocol", "fist_clench",
                             "--reps", "2", "--sets", "2", "--source", SIM + "&hand=right", "--db", str(db),
                             "--json")
    assert code == 0, err
    result = json.loads(out)
    assert result["sets"] == 2 and result["reps_planned"] == 4 and len(result["repetitions"]) == 4
    assert "4 repetitions in 2 sets" in err and "Set 2 of 2 starts soon" in err
    with Database.open(db) as d:
        (info,) = d.sessions(pid)
        assert info.status == "complete"
        (item,) = plan_for_today(d, pid).items
        assert item.complete
