"""The command-line path a user takes: simulate a calibration and a session, calibrate, reconstruct."""

import numpy as np
import pytest

from app.cli import main
from glove.files.recording import load
from glove.hand_model.joints import JOINT_NAMES, indices


@pytest.fixture(scope="module", params=["right", "left"])
def files(tmp_path_factory, request):
    d = tmp_path_factory.mktemp("cli")
    common = ["--layout", "full", "--glove-seed", "3", "--hand", request.param]
    assert main(["simulate", "--motion", "calibration", *common, "--seed", "50", "--out", str(d / "cal.npz")]) == 0
    assert main(["calibrate", "--in", str(d / "cal.npz"), "--out", str(d / "cal.json")]) == 0
    assert main(["simulate", "--motion", "fist_clench", "--reps", "2", *common, "--seed", "51", "--hand-length-mm",
                 "170",
                 "--out", str(d / "fist.npz")]) == 0
    return d


def test_reconstruct_writes_angles_close_to_the_truth(files):
    out = files / "angles.npz"
    # The side is the one the glove says (no --hand).
    assert main(["reconstruct", "--in", str(files / "fist.npz"), "--calibration", str(files / "cal.json"),
                 "--hand-length-mm", "170", "--out", str(out)]) == 0
    assert (out.stat().st_mode & 0o777) == 0o600
    with np.load(out) as z:
        assert list(z["joint_names"]) == list(JOINT_NAMES)
        angles, t, sd = z["angles_rad"], z["t_s"], z["angles_sd_rad"]
    rec = load(files / "fist.npz")
    assert angles.shape == (rec.n_frames, 20) and t[0] == 0.0
    assert sd.shape == angles.shape and np.all(np.isfinite(sd)) and np.all(sd > 0)
    dips = indices([f"{f}_dip_flex" for f in ("index", "middle", "ring", "little")])
    assert np.all(np.degrees(sd[:, dips]) > 5.0)  # no IMU on a distal phalanx: estimated
    moving = rec.truth.phase_labels != "reference"
    mcp_pip = indices([f"{f}_{j}_flex" for f in ("index", "middle", "ring", "little") for j in ("mcp", "pip")])
    rmse = np.degrees(np.sqrt(np.mean((angles[moving][:, mcp_pip] - rec.truth.angles_rad[moving][:, mcp_pip]) ** 2,
                                      axis=0)))
    assert rmse.max() < 4.0, rmse  # measured joints of the full layout


def test_reconstruct_refuses_another_gloves_calibration(files, tmp_path, capsys):
    assert main(["simulate", "--motion", "rest", "--reps", "1", "--layout", "full", "--glove-seed", "4",
                 "--out", str(tmp_path / "other.npz")]) == 0
    code = main(["reconstruct", "--in", str(tmp_path / "other.npz"), "--calibration", str(files / "cal.json"),
                 "--out", str(tmp_path / "a.npz")])
    assert code == 2 and "calibration is for glove" in capsys.readouterr().err


def test_reconstruct_refuses_a_damaged_recording(tmp_path, capsys):
    bad = tmp_path / "bad.npz"
    bad.write_bytes(b"PK\x03\x04 not really a zip")
    assert main(["reconstruct", "--in", str(bad), "--out", str(tmp_path / "a.npz")]) == 2
    assert "not a glove-rehab recording (not an .npz archive" in capsys.readouterr().err


def test_reconstruct_refuses_a_glove_for_the_other_hand(files, tmp_path, capsys):
    side = load(files / "fist.npz").glove.hand  # what the simulated glove says
    other = {"right": "left", "left": "right"}[side]
    code = main(["reconstruct", "--in", str(files / "fist.npz"), "--calibration", str(files / "cal.json"),
                 "--hand", other, "--out", str(tmp_path / "a.npz")])
    assert code == 2
    assert f"This glove is for the {side} hand. Today's exercise is for the {other} hand" in capsys.readouterr().err
