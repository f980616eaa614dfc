"""Bad input to the engine's commands: each case ends in one clear line, a non-zero exit, and no file changed.

The cases are those of a probe of the build (issue 14): garbage and altered recordings, calibration files
that are empty, not text or hold NaN, a glove that vanishes during ``record``, a source with no frames.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from app.cli import main
from glove.files.recording import Recording, RecordingError, load, save
from glove.simulator.scenario import Scenario, run_scenario
from tests.glove.test_sources_serial import first_line

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("bad-input")
    common = ["--layout", "full", "--glove-seed", "7"]
    assert main(["simulate", "--motion", "calibration", *common, "--out", str(d / "cal.npz")]) == 0
    assert main(["calibrate", "--in", str(d / "cal.npz"), "--out", str(d / "cal.json")]) == 0
    assert main(["simulate", "--motion", "fist_clench", "--reps", "1", *common, "--out", str(d / "fist.npz")]) == 0
    return d


def _one_line_error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    return err


def test_a_file_that_is_not_an_archive_is_named_and_never_offered_to_unpickle(tmp_path, capsys):
    bad = tmp_path / "garbage.npz"
    bad.write_bytes(np.random.default_rng(0).bytes(1000))
    assert main(["reconstruct", "--in", str(bad), "--out", str(tmp_path / "o.npz")]) == 2
    err = _one_line_error(capsys)
    assert str(bad) in err and "not an .npz archive" in err and "pickle" not in err
    assert not (tmp_path / "o.npz").exists()


def _rewrite(src: Path, dst: Path, **changes) -> None:
    with np.load(src) as z:
        arrays = {k: z[k] for k in z.files}
    arrays.update(changes)
    np.savez(dst, **arrays)


def test_a_recording_whose_time_holds_nan_or_was_altered_is_refused(files, tmp_path):
    t = load(files / "fist.npz").t_s
    nan_t = t.copy()
    nan_t[10] = np.nan
    _rewrite(files / "fist.npz", tmp_path / "nan.npz", t_s=nan_t)
    with pytest.raises(RecordingError, match="t_s holds 1 NaN .* frame 10"):
        load(tmp_path / "nan.npz")
    _rewrite(files / "fist.npz", tmp_path / "shifted.npz", t_s=t + 0.5)
    with pytest.raises(RecordingError, match="t_s disagrees with device_timestamp_us"):
        load(tmp_path / "shifted.npz")


def test_ground_truth_with_nan_is_refused(files, tmp_path):
    with np.load(files / "fist.npz") as z:
        angles = z["true_angles_rad"].copy()
    angles[5, 3] = np.nan
    _rewrite(files / "fist.npz", tmp_path / "truth.npz", true_angles_rad=angles)
    with pytest.raises(RecordingError, match="true_angles_rad holds NaN"):
        load(tmp_path / "truth.npz")


@pytest.mark.parametrize("content, expected", [
    (b"{}", "no 'glove' and no 'calibration' section"),
    (b"\x84\x85 not text", "not text"),
    (b"{not json", "not valid JSON"),
    (b"[1, 2]", "no 'glove' and no 'calibration' section"),
])
def test_a_calibration_file_that_is_not_one_says_so_with_its_name(files, tmp_path, capsys, content, expected):
    cal = tmp_path / "cal.json"
    cal.write_bytes(content)
    code = main(["reconstruct", "--in", str(files / "fist.npz"), "--calibration", str(cal), "--out",
                 str(tmp_path / "o.npz")])
    assert code == 2
    err = _one_line_error(capsys)
    assert str(cal) in err and expected in err
    assert cal.read_bytes() == content and not (tmp_path / "o.npz").exists()


def test_a_calibration_with_a_nan_bias_names_the_value(files, tmp_path, capsys):
    doc = json.loads((files / "cal.json").read_text())
    doc["calibration"]["imus"][2]["gyr"]["bias_rad_s"][1] = float("nan")
    cal = tmp_path / "nan.json"
    cal.write_text(json.dumps(doc))
    code = main(["reconstruct", "--in", str(files / "fist.npz"), "--calibration", str(cal), "--out",
                 str(tmp_path / "o.npz")])
    assert code == 2
    err = _one_line_error(capsys)
    assert "bias_rad_s holds NaN or infinity" in err and "got (3,)" not in err


def test_record_from_a_source_with_no_frames_writes_nothing_and_fails(files, tmp_path, capsys):
    rec = load(files / "fist.npz")
    s = rec.glove.n_imus
    empty = Recording(glove=rec.glove, device_timestamp_us=np.zeros(0, np.int64), seq=np.zeros(0, np.uint16),
                      raw_gyr=np.zeros((0, s, 3), np.int16), raw_acc=np.zeros((0, s, 3), np.int16),
                      raw_mag=np.zeros((0, s, 3), np.int16), imu_status=np.zeros((0, s), np.uint8))
    save(empty, tmp_path / "empty.npz")
    out = tmp_path / "out.npz"
    assert main(["record", "--source", f"replay://{tmp_path / 'empty.npz'}", "--seconds", "5", "--out", str(out)]) == 1
    assert "no frames came from" in _one_line_error(capsys)
    assert not out.exists()


def test_record_says_when_the_glove_vanished_and_keeps_the_frames_before(tmp_path, capsys):
    """The probe's case: the glove's process killed mid-recording; ``record`` used to exit 0 with 0 disconnects."""
    glove = subprocess.Popen([sys.executable, "-m", "app", "simulate-glove", "--motion", "fist_clench", "--reps", "3",
                              "--seed", "2", "--reference-s", "1"], cwd=ROOT, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True)
    try:
        path = first_line(glove)
        killer = threading.Timer(2.0, lambda: os.kill(glove.pid, signal.SIGKILL))
        killer.start()
        out = tmp_path / "rec.npz"
        code = main(["record", "--source", f"serial://{path}", "--seconds", "60", "--timeout-s", "5",
                     "--out", str(out), "--json"])
        killer.join()
    finally:
        if glove.poll() is None:
            glove.kill()
        glove.wait(timeout=10)
        glove.stdout.close()
        glove.stderr.close()
    captured = capsys.readouterr()
    assert code == 1
    summary = json.loads(captured.out)
    assert summary["glove_lost"] is True and summary["disconnects_at_end"] >= 1
    assert "the glove was lost" in summary["stopped"]
    assert "did not come back" in captured.err and "Traceback" not in captured.err
    kept = load(out)
    assert kept.n_frames == summary["frames"] > 50  # about 2 s at 100 Hz were recorded before the kill


def test_a_bad_seed_or_rate_never_reaches_the_simulator(tmp_path, capsys):
    for option, value in (("--seed", "-1"), ("--rate-hz", "nan"), ("--reps", "1e20"), ("--impairment", "inf")):
        with pytest.raises(SystemExit) as exit_:
            main(["simulate", "--motion", "rest", option, value, "--out", str(tmp_path / "x.npz")])
        assert exit_.value.code == 2
        assert option in _one_line_error(capsys)
    assert not (tmp_path / "x.npz").exists()


def test_a_scenario_recording_round_trips_unchanged(tmp_path):
    """The new checks refuse nothing the program writes itself."""
    rec = run_scenario(Scenario(motion="pinch", reps=1, seed=9, layout="reduced", reference_s=1.0))
    again = load(save(rec, tmp_path / "r.npz"))
    assert np.array_equal(again.raw_gyr, rec.raw_gyr) and np.array_equal(again.truth.angles_rad, rec.truth.angles_rad)
