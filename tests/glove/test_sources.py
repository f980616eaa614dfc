"""Sources by URL: sim://, replay://, the record command, and URL errors."""

import json
import math
import time

import numpy as np
import pytest

from app.cli import main
from glove.files.recording import load, save
from glove.simulator.scenario import Scenario, run_scenario
from glove.sources import LinkState, SourceError, open_source, split_url


def test_split_url():
    assert split_url("serial:///dev/ttyACM0?baud=115200") == ("serial", "/dev/ttyACM0", {"baud": "115200"})
    assert split_url("sim://?hand-length-mm=172&seed=3") == ("sim", "", {"hand_length_mm": "172", "seed": "3"})
    assert split_url("replay://rel/dir/rec.npz") == ("replay", "rel/dir/rec.npz", {})


@pytest.mark.parametrize("url, match", [
    ("/dev/ttyACM0", "not a source URL"),
    ("usb://x", "unknown source scheme"),
    ("sim://?colour=red", "unknown option"),
    ("sim://?seed=three", "not a valid int"),
    ("sim://?motion=juggle", "motion must be one of"),
    ("sim://?impairment=2", "impairment must be a number from 0 to 1, got 2.0"),
    ("sim://?reps=1000000", "reps must be a whole number from 1 to 500"),
    ("sim://?rate_hz=nan", "rate_hz='nan' is not a valid float"),
    ("sim://?layout=tiny", "layout must be full or reduced"),
    ("replay://?speed=max", "name a recording"),
    ("serial://", "name a port"),
    ("sim://?speed=0", "positive"),
])
def test_bad_urls_say_what_is_wrong(url, match):
    with pytest.raises((SourceError, ValueError), match=match):
        open_source(url)


def test_sim_url_gives_the_scenario_frames_with_query_keys_as_simulate_options():
    url = "sim://?layout=reduced&motion=fist_clench&seed=3&impairment=0.4&hand_length_mm=172&reps=1&speed=max"
    expected = run_scenario(Scenario(motion="fist_clench", layout="reduced", seed=3, impairment=0.4, hand_length_mm=172,
                                     reps=1))
    with open_source(url) as src:
        assert src.read_hello() == expected.glove
        frames = list(src)
        assert src.state == LinkState.ENDED and src.finished
        c = src.counters()
    assert len(frames) == expected.n_frames == c.frames_ok
    assert np.array_equal([f.device_timestamp_us for f in frames], expected.device_timestamp_us)
    assert np.array_equal(np.stack([f.raw_gyr for f in frames]), expected.raw_gyr)
    assert np.array_equal(np.stack([f.imu_status for f in frames]), expected.imu_status)


def test_sim_frame_drops_are_counted_as_lost_frames():
    with open_source("sim://?motion=pinch&reps=1&seed=1&frame_drop_rate=0.05&speed=max") as src:
        frames = list(src)
        c = src.counters()
    seq = np.array([f.seq for f in frames], dtype=np.int64)
    missing = int(np.sum((np.diff(seq) - 1) % 65536))
    assert missing > 0 and c.lost_frames == missing and c.frames_ok == len(frames)


@pytest.fixture(scope="module")
def short_recording(tmp_path_factory):
    rec = run_scenario(Scenario(motion="open_hand", reps=1, seed=5, reference_s=0.5))
    return rec, save(rec, tmp_path_factory.mktemp("rec") / "short.npz")


def test_replay_as_fast_as_possible_and_paced_by_the_device_clock(short_recording):
    rec, path = short_recording
    with open_source(f"replay://{path}?speed=max") as src:
        assert sum(1 for _ in src) == rec.n_frames
    # Paced: the first 51 frames span 0.5 s of device time; at speed 5 that is 0.1 s of wall time.
    with open_source(f"replay://{path}?speed=5") as src:
        t0 = time.monotonic()
        for _ in range(51):
            assert src.read(timeout_s=2.0) is not None
        elapsed = time.monotonic() - t0
        assert src.speed == 5.0
    assert 0.1 <= elapsed < 1.0
    assert math.isinf(open_source(f"replay://{path}?speed=max").speed)


def test_replay_read_timeout_returns_none_before_the_frame_is_due(short_recording):
    _, path = short_recording
    with open_source(f"replay://{path}?speed=0.01") as src:
        assert src.read(timeout_s=1.0) is not None  # the first frame is due at once
        assert src.read(timeout_s=0.05) is None  # the second, 1 s of wall time later
        assert not src.finished


def test_record_from_sim_then_replay_gives_the_same_frames(tmp_path, capsys):
    out = tmp_path / "rec.npz"
    url = "sim://?motion=index_point&reps=1&seed=2&frame_drop_rate=0.02&speed=max"
    assert main(["record", "--source", url, "--seconds", "4", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert {"frames", "lost_frames", "crc_errors"} <= set(summary)
    rec = load(out)
    assert rec.truth is None and rec.source == url
    assert summary["frames"] == rec.n_frames and 3.9 < rec.t_s[-1] < 4.0  # frames may be lost at the end
    expected = run_scenario(Scenario(motion="index_point", reps=1, seed=2, frame_drop_rate=0.02))
    k = np.searchsorted(expected.device_timestamp_us, rec.device_timestamp_us)
    assert np.array_equal(expected.raw_acc[k], rec.raw_acc) and np.array_equal(expected.seq[k], rec.seq)
    assert np.array_equal(k, np.arange(k[0], k[0] + rec.n_frames))  # every frame the simulation kept
    # The simulator dropped some frames on the way: their sequence numbers are missing.
    assert summary["lost_frames"] == int(np.sum((np.diff(rec.seq.astype(np.int64)) - 1) % 65536)) > 0
    with open_source(f"replay://{out}?speed=max") as src:
        again = list(src)
        assert src.counters().lost_frames == summary["lost_frames"]
    assert np.array_equal(np.stack([f.raw_mag for f in again]), rec.raw_mag)


def test_record_reports_a_bad_source(tmp_path, capsys):
    assert main(["record", "--source", "replay:///nonexistent.npz", "--seconds", "1", "--out",
                 str(tmp_path / "x.npz")]) == 2
    assert "no such recording" in capsys.readouterr().err


def test_sim_url_options_take_the_type_their_scenario_field_declares():
    src = open_source("sim://?layout=reduced&motion=rest&reps=1&glove_seed=5&hand_breadth_mm=none&speed=max")
    try:
        assert src.read_hello().serial_number == "SIM-0005"  # an int glove seed, not 5.0
    finally:
        src.close()
    with pytest.raises(SourceError, match="not a valid int"):
        open_source("sim://?glove_seed=2.5")


@pytest.mark.parametrize("hand, says", [("left", "left"), ("right", "right"), ("unknown", "unknown")])
def test_sim_url_hand_is_the_side_the_glove_says(hand, says):
    """``sim://?hand=`` picks the hand simulated; ``unknown`` is a right glove whose hello does not say."""
    with open_source(f"sim://?motion=pinch&reps=1&seed=2&hand={hand}&speed=max") as src:
        assert src.read_hello().hand == says
    side = run_scenario(Scenario(motion="pinch", reps=1, seed=2, hand=hand)).truth.details["hand"]["side"]
    assert side == ("right" if hand == "unknown" else hand)


def test_a_bad_sim_hand_says_what_is_wrong():
    with pytest.raises((SourceError, ValueError), match="hand must be left, right, unknown, got 'both'"):
        open_source("sim://?motion=pinch&hand=both")


def test_a_recording_keeps_its_side_and_an_old_one_reads_as_unknown(tmp_path):
    rec = run_scenario(Scenario(motion="pinch", reps=1, seed=4, hand="left", reference_s=1.0))
    back = load(save(rec, tmp_path / "left.npz"))
    assert back.glove.hand == "left" and back.glove == rec.glove
    # A file written before the side was stored: its glove description has no "hand".
    data = dict(np.load(tmp_path / "left.npz", allow_pickle=False))
    old = json.loads(str(data["glove_json"]))
    del old["hand"]
    data["glove_json"] = np.array(json.dumps(old))
    np.savez(tmp_path / "old.npz", **data)
    assert load(tmp_path / "old.npz").glove.hand == "unknown"
