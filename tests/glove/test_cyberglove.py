"""Tests of glove.datasets.cyberglove: reading, mapping, deduplication and resampling of the CyberGlove recordings.

The core tests use synthetic files and ``tests/glove/data/cyberglove_slice.csv``: 450 rows of
``reach_grasp_s3_zip_tie.csv`` from West & Hogan, "Kinematic Hand Synergies Differ Between Reach-and-Grasp
and Functional Object Manipulation", doi:10.5281/zenodo.14532969 (provenance in ``data/README.md``). The
tests marked ``shared_data`` read every shared recording and are skipped when ``../shared/data`` is absent.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import resources
from glove.datasets import cyberglove as cg
from glove.datasets.shared_data import SHARED_DATA_ENV, expected_shared_data_dir, shared_data_dir
from glove.hand_model.hand import joint_limits_rad
from glove.hand_model.joints import FINGERS, JOINT_INDEX, JOINT_NAMES

SLICE = Path(__file__).parent / "data" / "cyberglove_slice.csv"
HEADER = ",".join(("time_s",) + cg.CYBERGLOVE_COLUMNS)
COL = {c: i for i, c in enumerate(cg.CYBERGLOVE_COLUMNS)}


def _write(path: Path, header: str, rows) -> Path:
    lines = [header] + [",".join(f"{v:.5f}" if isinstance(v, float) else str(v) for v in r) for r in rows]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _rows(t, raw):
    return [[float(ti), *map(float, r)] for ti, r in zip(t, raw)]


def _raw_from_model(angles: np.ndarray) -> np.ndarray:
    """Inverse of the mapping for the 20 mapped columns (palm_arch and wrist left at 0)."""
    m = cg._mapping()
    raw = np.zeros((angles.shape[0], cg.N_COLUMNS))
    raw[:, m.joint_col] = (angles - m.joint_offset_rad) / m.joint_gain
    return raw


def _trajectory(t, angles, wrist=None) -> cg.JointTrajectory:
    t = np.asarray(t, dtype=float)
    return cg.JointTrajectory(t, angles, JOINT_NAMES, np.zeros((t.size, 2)) if wrist is None else wrist, "test")


# --- header and content validation -------------------------------------------------------------------------


@pytest.fixture
def good_rows():
    rng = np.random.default_rng(1)
    return _rows(np.arange(5) * 0.02, rng.normal(0.0, 0.3, (5, cg.N_COLUMNS)))


def test_good_file_reads(tmp_path, good_rows):
    traj = cg.read_trial(_write(tmp_path / "ok.csv", HEADER, good_rows))
    assert traj.angles_rad.shape == (5, 20) and traj.wrist_rad.shape == (5, 2)
    assert traj.joint_names == JOINT_NAMES
    np.testing.assert_allclose(traj.t_s, np.arange(5) * 0.02)


@pytest.mark.parametrize(
    "header, match",
    [
        (HEADER.replace(",wrist_yaw", ""), r"missing columns \['wrist_yaw'\]"),
        (HEADER + ",extra", r"unexpected columns \['extra'\]"),
        (HEADER.replace("time_s", "t"), r"missing columns \['time_s'\]"),
        (HEADER.replace("index_mcp,index_pip", "index_pip,index_mcp"), "wrong order"),
    ],
)
def test_malformed_header_is_a_clear_error(tmp_path, good_rows, header, match):
    with pytest.raises(ValueError, match=match):
        cg.read_trial(_write(tmp_path / "bad.csv", header, good_rows))


def test_non_numeric_value_is_an_error(tmp_path, good_rows):
    good_rows[2][5] = "abc"
    with pytest.raises(ValueError, match="non-numeric"):
        cg.read_trial(_write(tmp_path / "bad.csv", HEADER, good_rows))


def test_short_row_is_an_error(tmp_path, good_rows):
    good_rows[3] = good_rows[3][:-1]
    with pytest.raises(ValueError, match="non-numeric value or wrong number of fields"):
        cg.read_trial(_write(tmp_path / "bad.csv", HEADER, good_rows))


def test_nan_is_an_error(tmp_path, good_rows):
    good_rows[1][COL["ring_pip"] + 1] = "nan"
    with pytest.raises(ValueError, match=r"NaN or infinite values, first in column 'ring_pip' of data row 2"):
        cg.read_trial(_write(tmp_path / "bad.csv", HEADER, good_rows))


@pytest.mark.parametrize("t_bad", [0.02, 0.01, -0.5])
def test_time_that_does_not_increase_is_an_error(tmp_path, good_rows, t_bad):
    good_rows[2][0] = t_bad  # row 1 is at 0.02 s
    with pytest.raises(ValueError, match="time does not increase at data row 3"):
        cg.read_trial(_write(tmp_path / "bad.csv", HEADER, good_rows))


def test_empty_file_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="no data rows"):
        cg.read_trial(_write(tmp_path / "empty.csv", HEADER, []))


def test_large_step_back_starts_a_new_repetition(tmp_path):
    rng = np.random.default_rng(2)
    t = np.r_[np.arange(50) * 0.03, -0.2 + np.arange(7) * 0.03]  # back by 1.67 s: a new repetition
    raw = rng.normal(0.0, 0.3, (57, cg.N_COLUMNS))
    path = _write(tmp_path / "two.csv", HEADER, _rows(t, raw))
    reps = cg.read_repetitions(path)
    assert [len(r) for r in reps] == [50, 7]
    second = cg.read_trial(path, repetition=1)
    np.testing.assert_allclose(second.t_s, t[50:])
    np.testing.assert_allclose(second.angles_rad, cg.map_columns(raw[50:])[0], atol=1e-5)
    with pytest.raises(IndexError, match="holds 2 repetitions"):
        cg.read_trial(path, repetition=2)


def test_postures_header_has_no_time(tmp_path):
    rng = np.random.default_rng(3)
    raw = rng.normal(0.0, 0.3, (4, cg.N_COLUMNS))
    ok = _write(tmp_path / "p.csv", ",".join(cg.CYBERGLOVE_COLUMNS), raw.tolist())
    np.testing.assert_allclose(cg.read_postures(ok), cg.map_columns(raw)[0], atol=1e-5)  # 5 decimals written
    with pytest.raises(ValueError, match=r"unexpected columns \['time_s'\]"):
        cg.read_postures(_write(tmp_path / "t.csv", HEADER, _rows(range(4), raw)))


def test_trajectory_validates_shapes():
    with pytest.raises(ValueError, match=r"angles_rad must be \(N, 20\)"):
        cg.JointTrajectory(np.arange(3.0), np.zeros((3, 19)), JOINT_NAMES, np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"wrist_rad must be \(N, 2\)"):
        cg.JointTrajectory(np.arange(3.0), np.zeros((3, 20)), JOINT_NAMES, np.zeros((2, 2)))
    with pytest.raises(ValueError, match="strictly increasing"):
        cg.JointTrajectory(np.array([0.0, 1.0, 1.0]), np.zeros((3, 20)), JOINT_NAMES, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="joint_names"):
        cg.JointTrajectory(np.arange(3.0), np.zeros((3, 20)), JOINT_NAMES[::-1], np.zeros((3, 2)))


# --- deduplication -----------------------------------------------------------------------------------------


def test_dedup_drops_exactly_the_repeated_rows(tmp_path):
    rng = np.random.default_rng(4)
    values = rng.normal(0.0, 0.3, (6, cg.N_COLUMNS))
    values[4] = values[2]  # equal to an earlier, non-adjacent row: a real sample, kept
    runs = [3, 1, 4, 2, 1, 5]  # how many times each value is logged
    raw = np.repeat(values, runs, axis=0)
    raw[-1, COL["wrist_yaw"]] += 1e-3  # differs in one column only: kept
    t = np.arange(raw.shape[0]) * 0.005
    path = _write(tmp_path / "rep.csv", HEADER, _rows(t, raw))
    first = np.r_[0, np.cumsum(runs)[:-1]]
    expected_t = np.r_[t[first], t[-1]]
    for keep_end in (False, True):  # the last row differs from its predecessor: kept either way
        traj = cg.read_trial(path, keep_end=keep_end)
        np.testing.assert_allclose(traj.t_s, expected_t)  # the first row of each run keeps its time
        np.testing.assert_allclose(traj.angles_rad, cg.map_columns(np.r_[values, raw[-1:]])[0], atol=1e-5)
        np.testing.assert_allclose(traj.wrist_rad, cg.map_columns(np.r_[values, raw[-1:]])[1], atol=1e-5)


def test_keep_end_keeps_the_held_final_posture(tmp_path):
    rng = np.random.default_rng(6)
    raw = np.repeat(rng.normal(0.0, 0.3, (3, cg.N_COLUMNS)), [2, 2, 6], axis=0)  # ends with a held posture
    t = np.arange(raw.shape[0]) * 0.03
    path = _write(tmp_path / "held.csv", HEADER, _rows(t, raw))
    np.testing.assert_allclose(cg.read_trial(path, keep_end=False).t_s, t[[0, 2, 4]])
    held = cg.read_trial(path)
    np.testing.assert_allclose(held.t_s, t[[0, 2, 4, 9]])
    np.testing.assert_allclose(held.angles_rad[-1], held.angles_rad[-2])


def test_slice_dedup_counts():
    data = np.loadtxt(SLICE, delimiter=",", skiprows=1)
    reps = cg.read_repetitions(SLICE)
    assert len(reps) == 2  # the slice ends 100 rows into the second repetition
    boundary = int(np.flatnonzero(np.diff(data[:, 0]) < 0)[0]) + 1
    strict = cg.read_repetitions(SLICE, keep_end=False)
    for rep, rep_strict, block in zip(reps, strict, (data[:boundary], data[boundary:])):
        repeated = np.all(block[1:, 1:] == block[:-1, 1:], axis=1)
        assert len(rep_strict) == block.shape[0] - repeated.sum()
        assert len(rep) == len(rep_strict) + int(repeated[-1])
        assert rep.t_s[-1] == block[-1, 0]  # the held end of the repetition is kept
    assert sum(len(r) for r in strict) < 0.6 * data.shape[0]  # most logged rows repeat the previous one


# --- the mapping -------------------------------------------------------------------------------------------


def test_mapping_resource_is_complete():
    data = resources.load_json("cyberglove_mapping.json")
    assert set(data["joints"]) == set(JOINT_NAMES)
    used = [data["joints"][n]["column"] for n in JOINT_NAMES] + [data["wrist"][w]["column"] for w in cg.WRIST_NAMES]
    assert len(used) == len(set(used)), "a column feeds two angles"
    assert set(cg.CYBERGLOVE_COLUMNS) - set(used) == {"palm_arch"}
    assert {"palm_arch", "wrist_pitch", "wrist_yaw"} <= set(data["unmapped"])
    assert "10.5281/zenodo.14532969" in data["sources"]["west_hogan"]
    assert all(data["joints"][n].get("note") for n in JOINT_NAMES)


def test_flexion_columns_map_with_negative_sign():
    for finger in FINGERS:
        for joint in ("mcp", "pip", "dip"):
            raw = np.zeros(cg.N_COLUMNS)
            raw[COL[f"{finger}_{joint}"]] = -0.7  # flexed, as the data records it
            angles, _ = cg.map_columns(raw)
            assert angles[JOINT_INDEX[f"{finger}_{joint}_flex"]] == pytest.approx(0.7)
    raw = np.zeros(cg.N_COLUMNS)
    raw[COL["thumb_mcp"]], raw[COL["thumb_ip"]] = -0.4, -0.3
    angles, _ = cg.map_columns(raw)
    assert angles[JOINT_INDEX["thumb_mcp_flex"]] == pytest.approx(0.4)
    assert angles[JOINT_INDEX["thumb_ip_flex"]] == pytest.approx(0.3)


def test_spread_hand_maps_to_positive_abduction():
    # Spreading in the data (its abduction axis is positive towards the little finger): the index goes
    # radially (negative), ring and little ulnarly (positive), the thumb away from the index (negative).
    raw = np.zeros(cg.N_COLUMNS)
    raw[COL["index_abd"]], raw[COL["ring_abd"]], raw[COL["little_abd"]] = -0.3, 0.3, 0.4
    raw[COL["thumb_abd"]] = -0.2
    raw[COL["middle_abd"]] = -0.05  # middle finger moving radially
    angles, _ = cg.map_columns(raw)
    for finger in FINGERS:
        assert angles[JOINT_INDEX[f"{finger}_mcp_abd"]] > 0, finger
    assert angles[JOINT_INDEX["thumb_tmc_abd"]] > 0


def test_thumb_rotation_and_wrist():
    raw = np.zeros((2, cg.N_COLUMNS))
    raw[1, COL["thumb_rot"]] = np.radians(-100.0)  # thumb rotated across the palm
    raw[1, COL["wrist_pitch"]] = np.radians(20.0)  # wrist extended (flexion negative in the data)
    raw[1, COL["wrist_yaw"]] = np.radians(-10.0)  # ulnar deviation
    angles, wrist = cg.map_columns(raw)
    tmc = np.degrees(angles[:, JOINT_INDEX["thumb_tmc_flex"]])
    np.testing.assert_allclose(tmc, [-15.0, 35.0])  # 0.5 * 100 - 15
    np.testing.assert_allclose(np.degrees(wrist[1]), [-20.0, -10.0])
    np.testing.assert_allclose(wrist[0], 0.0)


def test_fist_like_posture_in_the_slice_maps_to_positive_flexion():
    data = np.loadtxt(SLICE, delimiter=",", skiprows=1)[:, 1:]
    flex_cols = [COL[f"{f}_{j}"] for f in FINGERS for j in ("mcp", "pip")]
    fist = data[np.argmin(data[:, flex_cols].sum(axis=1))]  # most flexed row, as recorded (negative)
    angles, _ = cg.map_columns(fist)
    for f in FINGERS:
        assert angles[JOINT_INDEX[f"{f}_mcp_flex"]] > np.radians(40), f
        assert angles[JOINT_INDEX[f"{f}_pip_flex"]] > np.radians(20), f
    first, _ = cg.map_columns(data[0])  # the trial starts with the hand open
    assert np.mean(first[[JOINT_INDEX[f"{f}_mcp_flex"] for f in FINGERS]]) < np.radians(20)


def test_outside_limits_fraction():
    lim = joint_limits_rad()
    angles = np.tile(lim.mean(axis=1), (4, 1))
    angles[0, 0] = lim[0, 1] + 0.01
    angles[1, 0] = lim[0, 0] - 0.01
    angles[2, 5] = lim[5, 1]  # on the limit: inside
    frac = cg.outside_limits_fraction(angles)
    assert frac.shape == (20,)
    assert frac[0] == 0.5 and frac[5] == 0.0 and np.all(frac[1:] == 0.0)
    with pytest.raises(ValueError):
        cg.outside_limits_fraction(np.zeros((3, 19)))


# --- resampling --------------------------------------------------------------------------------------------


def _irregular_sine(seed: int = 5, amp: float = 0.5, freq_hz: float = 1.0):
    """A 1 Hz sine seen by a ~40 Hz sensor logged at 200 Hz: many repeated rows, jittered update times."""
    rng = np.random.default_rng(seed)
    t_updates = np.cumsum(rng.uniform(0.018, 0.032, 160))  # ~40 Hz, irregular
    t_log = np.arange(0.0, t_updates[-1], 0.005)
    idx = np.searchsorted(t_updates, t_log, side="right") - 1
    ok = idx >= 0
    t_log, idx = t_log[ok], idx[ok]
    value = amp * np.sin(2 * np.pi * freq_hz * t_updates)
    raw = np.zeros((t_log.size, cg.N_COLUMNS))
    raw[:, COL["index_mcp"]] = value[idx]
    raw[:, COL["wrist_pitch"]] = value[idx]
    return t_log, raw


def test_resample_is_uniform_and_keeps_the_span(tmp_path):
    t, raw = _irregular_sine()
    traj = cg.read_trial(_write(tmp_path / "sine.csv", HEADER, _rows(t, raw)))
    for rate in (60.0, 100.0, 250.0):
        out = cg.resample(traj, rate)
        np.testing.assert_allclose(np.diff(out.t_s), 1.0 / rate, rtol=0, atol=1e-9)
        assert out.t_s[0] == traj.t_s[0]
        assert 0.0 <= traj.t_s[-1] - out.t_s[-1] < 1.0 / rate
        assert out.angles_rad.shape == (out.t_s.size, 20) and out.wrist_rad.shape == (out.t_s.size, 2)


def _errors(out: cg.JointTrajectory, x: np.ndarray, amp: float, w: float) -> tuple[float, float, float]:
    """Max error of value, rate and acceleration against amp * sin(w t), each relative to its peak."""
    inner = (out.t_s > out.t_s[0] + 0.3) & (out.t_s < out.t_s[-1] - 0.3)  # away from the padded edges
    rate = np.gradient(x, out.t_s)
    accel = np.gradient(rate, out.t_s)
    s, c = np.sin(w * out.t_s), np.cos(w * out.t_s)
    return (
        np.max(np.abs(x - amp * s)[inner]) / amp,
        np.max(np.abs(rate - amp * w * c)[inner]) / (amp * w),
        np.max(np.abs(accel + amp * w**2 * s)[inner]) / (amp * w**2),
    )


def test_resample_recovers_a_sine_and_its_derivatives_from_irregular_samples():
    # Exact update times, irregular at ~40 Hz: errors come from the linear joins and the smoothing alone
    # (the 6 Hz Gaussian keeps 99 % of a 1 Hz sine). Measured about 1.3 %, 1.4 % and 5 %.
    amp, w = 0.5, 2 * np.pi * 1.0
    for seed in range(3):
        t = np.cumsum(np.random.default_rng(seed).uniform(0.018, 0.032, 160))
        angles = np.zeros((t.size, 20))
        angles[:, JOINT_INDEX["middle_pip_flex"]] = amp * np.sin(w * t)
        out = cg.resample(_trajectory(t, angles), 100.0)
        ev, er, ea = _errors(out, out.angles_rad[:, JOINT_INDEX["middle_pip_flex"]], amp, w)
        assert ev < 0.02 and er < 0.02 and ea < 0.08, (seed, ev, er, ea)


def test_resample_recovers_a_sine_logged_with_repeated_rows(tmp_path):
    # The same sine seen as the data are: ~40 Hz updates logged at 200 Hz, each update repeated until the
    # next. The logged time of an update is late by 0-5 ms, which adds up to 1.6 % error in value and about
    # 7 % in rate (measured over 8 seeds: at most 3.1 % and 6.9 %); the bounds leave a small margin.
    amp, w = 0.5, 2 * np.pi * 1.0
    t, raw = _irregular_sine(amp=amp)
    traj = cg.read_trial(_write(tmp_path / "sine.csv", HEADER, _rows(t, raw)))
    assert len(traj) < 0.3 * t.size  # the reader dropped the repeated rows
    out = cg.resample(traj, 100.0)
    x = out.angles_rad[:, JOINT_INDEX["index_mcp_flex"]]
    ev, er, _ = _errors(out, -x, amp, w)  # the data's flexion is negative
    assert ev < 0.04 and er < 0.09, (ev, er)
    np.testing.assert_allclose(out.wrist_rad[:, 0], x, atol=1e-12)  # the wrist is smoothed the same way


def test_resample_does_not_overshoot_the_data():
    # A step (the worst case for ringing) and the real slice: the output stays within the data's range.
    t = np.arange(0.0, 2.0, 0.025)
    angles = np.where(t < 1.0, 0.0, 1.0)[:, None] * np.ones(20)
    out = cg.resample(_trajectory(t, angles), 100.0)
    assert out.angles_rad.min() >= -1e-12 and out.angles_rad.max() <= 1.0 + 1e-12
    for rep in cg.read_repetitions(SLICE):
        out = cg.resample(rep, 100.0)
        assert np.all(out.angles_rad >= rep.angles_rad.min(axis=0) - 1e-9)
        assert np.all(out.angles_rad <= rep.angles_rad.max(axis=0) + 1e-9)


def test_resample_holds_the_value_through_stillness():
    # Still for 2 s (the sensor repeats itself, so only one sample survives dedup), then a ramp.
    t = np.r_[0.0, 2.0 + np.arange(40) * 0.025]
    x = np.r_[0.0, 0.02 * np.arange(1, 41)]
    out = cg.resample(_trajectory(t, x[:, None] * np.ones(20)), 100.0)
    still = out.t_s < 1.85
    assert np.max(np.abs(out.angles_rad[still])) < 1e-9  # no drift across the gap


def test_resample_rejects_bad_arguments():
    traj = _trajectory([0.0, 0.1], np.zeros((2, 20)))
    with pytest.raises(ValueError):
        cg.resample(traj, 0.0)
    with pytest.raises(ValueError):
        cg.resample(_trajectory([0.0], np.zeros((1, 20))), 100.0)


# --- shared data -------------------------------------------------------------------------------------------


def test_shared_data_dir_follows_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv(SHARED_DATA_ENV, str(tmp_path))
    assert shared_data_dir() == tmp_path == expected_shared_data_dir()
    monkeypatch.setenv(SHARED_DATA_ENV, str(tmp_path / "absent"))
    assert shared_data_dir() is None and expected_shared_data_dir() == tmp_path / "absent"


def _cyberglove_dir() -> Path:
    # Only called by tests marked shared_data (skipped by tests/conftest.py when the folder is absent).
    return shared_data_dir() / "cyberglove"


@pytest.mark.shared_data
def test_all_reach_grasp_files_load_and_resample():
    files = sorted(_cyberglove_dir().glob("reach_grasp_s*_*.csv"))
    assert len(files) == 25
    for f in files:
        reps = cg.read_repetitions(f)
        assert len(reps) >= 1, f.name
        for rep in reps:
            assert rep.angles_rad.shape[1] == 20 and len(rep) > 50, rep.source
            assert 5.0 < rep.duration_s < 15.0, rep.source
            assert np.all(np.isfinite(rep.angles_rad)) and np.all(np.isfinite(rep.wrist_rad))
        out = cg.resample(reps[0], 100.0)
        assert np.all(out.angles_rad <= reps[0].angles_rad.max(axis=0) + 1e-9)
        assert np.all(out.angles_rad >= reps[0].angles_rad.min(axis=0) - 1e-9)


@pytest.mark.shared_data
def test_posture_files_give_5000_postures():
    files = sorted(_cyberglove_dir().glob("manipulation_postures_s*.csv"))
    assert len(files) == 5
    for f in files:
        p = cg.read_postures(f)
        assert p.shape == (5000, 20), f.name
        assert np.all(np.isfinite(p))


@pytest.mark.shared_data
def test_shared_data_supports_the_signs():
    # The evidence of docs/cyberglove-mapping.md, re-checked: finger flexion is mostly positive, spreading
    # is the large excursion of each abduction, and the derived abduction columns obey their constraint.
    d = _cyberglove_dir()
    raw = np.vstack([np.loadtxt(f, delimiter=",", skiprows=1)[:, 1:] for f in sorted(d.glob("reach_grasp_s*_*.csv"))])
    angles, wrist = cg.map_columns(raw)
    for f in FINGERS:
        assert np.median(angles[:, JOINT_INDEX[f"{f}_mcp_flex"]]) > np.radians(20), f
    for f in ("index", "ring", "little"):
        p1, p99 = np.percentile(angles[:, JOINT_INDEX[f"{f}_mcp_abd"]], [1, 99])
        assert p99 > -2 * p1 and p99 > np.radians(15), f
    constraint = raw[:, COL["index_abd"]] + 2.058 * raw[:, COL["middle_abd"]] + raw[:, COL["ring_abd"]]
    assert np.max(np.abs(constraint)) < np.radians(0.01)
    assert np.median(wrist[:, 0]) < 0  # grasping in wrist extension
