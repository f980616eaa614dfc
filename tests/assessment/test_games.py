"""The notes game (assessment/games): hits judged from the measured angles, never from the cues; a simulated
patient who follows the cues scores, one whose hand stays still scores 0; the difficulty follows the
patient's stored sessions; the runner's pause holds the next note back."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.games import (
    DEFAULT,
    GameSession,
    HitJudge,
    Target,
    difficulty_for,
    game_protocol,
    is_game,
    judged_joints,
    patient_difficulty,
    recent_hand,
    rejudge,
)
from assessment.games.difficulty import MOVE_RANGE_S, REACH_FRACTION, REQUIRED_RANGE_RAD, RecentHand
from assessment.games.judge import SUSTAIN_S
from assessment.games.play import play as play_game
from assessment.protocols import Cue, ProtocolRunner
from assessment.storage import Database
from assessment.summaries import patient_sessions
from glove.hand_model.joints import FINGERS, JOINT_INDEX, JOINT_NAMES

RATE_HZ = 100.0
SIM = "sim://?layout=reduced&glove_seed=12&speed=max&hand=right"
REQUIRED = np.radians(30.0)
JOINTS = judged_joints()


def closing_stream(duration_s: float, closings, rng_seed: int = 0, rest_rad: float = 0.1):
    """(t, angles) of a hand that closes its fingers by ``amplitude`` rad at each (start_s, duration_s,
    amplitude_rad, hold_s) of ``closings`` (minimum-jerk in, held, minimum-jerk out), with 0.3 deg noise."""
    t = np.arange(int(duration_s * RATE_HZ)) / RATE_HZ
    flex = np.full(t.shape, rest_rad)

    def mj(x):
        x = np.clip(x, 0.0, 1.0)
        return 10 * x**3 - 15 * x**4 + 6 * x**5

    for start, dur, amp, hold in closings:
        up = mj((t - start) / dur)
        down = mj((t - start - dur - hold) / dur)
        flex += amp * (up - down)
    a = np.zeros((t.size, len(JOINT_NAMES)))
    a[:, [JOINT_INDEX[j] for j in JOINTS]] = flex[:, None]
    a += np.random.default_rng(rng_seed).normal(0.0, np.radians(0.3), a.shape)
    return t, a


def judge_all(t, a, targets, chunk: int | None = None):
    judge = HitJudge(REQUIRED, JOINTS)
    for target in targets:
        judge.add_target(target)
    out = []
    step = t.size if chunk is None else chunk
    for i in range(0, t.size, step):
        out += judge.feed(t[i:i + step], a[i:i + step])
    return out + judge.finish(), judge


TARGETS = [Target(k, 2.0 + 6.0 * k, 2.0 + 6.0 * k + 2.5, 2.0 + 6.0 * k + 3.5) for k in range(4)]


def test_a_hand_that_does_not_move_catches_nothing_though_every_note_was_cued():
    for rest in (0.1, np.radians(70.0)):  # open, and closed all along (no rise over its rest)
        t, a = closing_stream(26.0, [], rest_rad=rest)
        judged, judge = judge_all(t, a, TARGETS)
        assert [j.grade for j in judged] == ["miss"] * 4
        assert judge.score.points == 0 and judge.score.caught == 0 and judge.score.targets == 4


def test_grades_follow_what_the_fingers_did():
    # In time; late (reached after the "hold" cue); only part of the way; not at all.
    t, a = closing_stream(26.0, [(2.3, 1.2, np.radians(45), 1.0), (8.0 + 1.9, 1.2, np.radians(45), 1.0),
                                 (14.3, 1.2, np.radians(24), 1.0)])
    judged, judge = judge_all(t, a, TARGETS)
    assert [j.grade for j in judged] == ["hit", "late", "close", "miss"]
    assert [j.points for j in judged] == [100, 50 + 10, 20, 0]  # a run of two: the second gets the combo
    hit = judged[0]
    assert 2.3 < hit.caught_s < 2.3 + 1.2 and hit.t_s == pytest.approx(hit.caught_s + SUSTAIN_S)
    assert REQUIRED <= hit.peak_closing_rad <= np.radians(46)  # the closing up to the catch
    assert judged[2].peak_closing_rad == pytest.approx(np.radians(24), abs=np.radians(1.5))
    assert judge.score.words() == "Score 180: 2 of 4 notes caught (1 in time, 1 late)"


def test_a_flick_shorter_than_the_sustain_is_not_a_catch():
    t, a = closing_stream(8.0, [(2.5, 0.1, np.radians(45), 0.0)])
    judged, _ = judge_all(t, a, TARGETS[:1])
    assert judged[0].grade != "hit" and judged[0].grade != "late"


def test_the_judgments_do_not_depend_on_the_chunking():
    t, a = closing_stream(26.0, [(2.3, 1.2, np.radians(45), 1.0), (9.9, 1.2, np.radians(45), 1.0),
                                 (14.3, 1.2, np.radians(24), 1.0), (20.1, 1.0, np.radians(35), 0.5)], rng_seed=3)
    whole, _ = judge_all(t, a, TARGETS)
    for chunk in (1, 7, 50):
        assert [(j.t_s, j.to_dict()) for j in judge_all(t, a, TARGETS, chunk)[0]] == [
            (j.t_s, j.to_dict()) for j in whole]


def test_the_difficulty_follows_the_recent_range_and_speed():
    mild = difficulty_for(RecentHand(np.radians(70), 1.5, 0.4, (1, 2, 3)))
    severe = difficulty_for(RecentHand(np.radians(25), 0.3, 1.0, (4, 5)))
    assert mild.required_flexion_rad == pytest.approx(REACH_FRACTION * np.radians(70))
    assert severe.required_flexion_rad == pytest.approx(REACH_FRACTION * np.radians(25))
    assert mild.move_s < severe.move_s and MOVE_RANGE_S[0] <= mild.move_s and severe.move_s <= MOVE_RANGE_S[1]
    assert mild.basis == "Targets set from your last 3 sessions"
    assert difficulty_for(RecentHand(np.nan, np.nan, np.nan, ())) == DEFAULT
    assert DEFAULT.basis.startswith("Targets set for a first game")
    tiny = difficulty_for(RecentHand(np.radians(2), 0.1, 0.5, (1,)))
    assert tiny.required_flexion_rad == pytest.approx(REQUIRED_RANGE_RAD[0])


def test_the_game_is_a_protocol_at_the_difficultys_tempo():
    p = game_protocol(DEFAULT, targets=4)
    assert p.name == "game_notes" and is_game(p.name) and not is_game("fist_clench")
    assert p.reps == 4 and p.timing.move_s == DEFAULT.move_s and p.timing.repetition_s == DEFAULT.target_s
    with pytest.raises(ValueError):
        game_protocol(DEFAULT, targets=0)
    with pytest.raises(ValueError):
        judged_joints(("thumb",))


def test_a_note_the_pause_cut_short_is_taken_off_the_track_and_judged_when_it_comes_again():
    """The game pauses as a guided session does (the runner's clock stands still): a note under way is
    dropped from the judge, the runner gives it again after the pause, and that one is judged."""
    from assessment.protocols import Paused

    p = game_protocol(DEFAULT, targets=2)
    runner = ProtocolRunner(p)
    judge = HitJudge(DEFAULT.required_flexion_rad, judged_joints(FINGERS))
    t = np.arange(0, 80.0, 0.01)
    a = np.zeros((t.size, len(JOINT_NAMES)))
    gos, judged, paused_at = [], [], None
    for i in range(0, t.size, 10):
        events = runner.feed(t[i:i + 10], a[i:i + 10])
        for e in events:
            if isinstance(e, Paused) and e.abandoned_repetition >= 0:
                judge.drop_target(e.abandoned_repetition)
            if isinstance(e, Cue) and e.step == "go":
                gos.append((e.repetition, e.t_s))
                judge.add_target(Target(e.repetition, e.t_s, e.t_s + p.timing.move_s,
                                        e.t_s + p.timing.move_s + p.timing.hold_s))
        judged += judge.feed(t[i:i + 10], a[i:i + 10])
        if len(gos) == 1 and paused_at is None and t[i] > gos[0][1] + 0.5:
            runner.pause(float(t[i + 10]))  # half a second into the first note
            paused_at = float(t[i + 10])
        if paused_at is not None and runner.paused and t[i] > paused_at + 20.0:
            runner.resume(float(t[i + 10]))
        if runner.finished:
            break
    judged += judge.finish()
    assert [r for r, _ in gos] == [0, 0, 1]  # the first note was given again after the pause
    assert gos[1][1] > paused_at + 20.0
    assert [j.index for j in judged] == [0, 1]  # each judged once: the cut-short one never
    assert all(j.grade == "miss" for j in judged)  # the hand never moved
    assert runner.finished and len(runner.results) == 2


# --- the whole game through the pipeline, with the simulated glove ----------------------------------------


@pytest.fixture(scope="module")
def db(tmp_path_factory):
    with Database.open(tmp_path_factory.mktemp("games") / "db.sqlite3") as d:
        yield d


def play(db: Database, patient_id: int, url: str, targets: int = 4, still: bool = False) -> GameSession:
    session = GameSession(db, patient_id, patient_difficulty(db, patient_id, "right"), url, targets=targets,
                          hand="right")

    def hold_still(source):
        source.patient.follow = lambda cue: None  # hears every cue, never moves

    return play_game(session, prepare=hold_still if still else None)


def stored_game(db: Database, session_id: int) -> dict:
    return {m["name"]: m["value"] for m in db.metrics(session_id) if m["repetition"] is None}


@pytest.mark.slow
def test_a_simulated_patient_who_follows_scores_and_one_who_stays_still_does_not(db):
    pid = db.add_patient("Follower")
    game = play(db, pid, SIM + "&impairment=0.3&seed=11")
    assert game.status == "complete"
    info = db.session(game.session_id)
    assert info.protocol == "game_notes" and info.status == "complete"
    m = stored_game(db, game.session_id)
    assert m["game_targets"] == 4 and m["game_caught"] >= 3 and m["game_score"] >= 300
    # Stored as a session with the same metrics: repetitions = targets, TAM, speed, smoothness.
    reps = db.repetitions(game.session_id)
    assert len(reps) == 4
    rep_metrics = {x["name"] for x in db.metrics(game.session_id) if x["repetition"] is not None}
    assert {"reaction_time_s", "peak_speed_rad_s", "sparc"} <= rep_metrics
    assert any(k.startswith("tam_rad") for k in (f"{x['name']}" for x in db.metrics(game.session_id)))
    judged = [p for _t, kind, p in db.events(game.session_id) if kind == "target_judged"]
    assert len(judged) == 4 and judged[-1]["score"] == m["game_score"]
    # Live == batch: the stored angles judged at once give the same notes as the live judge did.
    again = rejudge(db, game.session_id)
    assert [j.grade for j in again] == [p["grade"] for p in judged]
    assert [j.score for j in again] == [p["score"] for p in judged]
    for j, p in zip(again, judged):
        if p["caught_s"] is not None:
            assert j.caught_s == pytest.approx(p["caught_s"], abs=1e-6)
        assert j.peak_closing_rad == pytest.approx(p["peak_closing_rad"], abs=1e-5)

    still = db.add_patient("Still")
    game = play(db, still, SIM + "&impairment=0.3&seed=11", still=True)
    m = stored_game(db, game.session_id)
    assert m["game_targets"] == 4 and m["game_caught"] == 0 and m["game_score"] == 0
    cues = [p for _t, kind, p in db.events(game.session_id) if kind == "cue" and p["step"] == "go"]
    assert len(cues) == 4  # the notes came; the hand did not answer them
    assert [j.grade for j in rejudge(db, game.session_id)] == ["miss"] * 4


@pytest.mark.slow
def test_the_next_games_difficulty_follows_the_stored_sessions(db):
    mild, severe = db.add_patient("Mild"), db.add_patient("Severe")
    assert patient_difficulty(db, mild, "right") == DEFAULT  # a new patient: the default, said so
    for pid, impairment in ((mild, 0.1), (severe, 0.7)):
        play(db, pid, SIM + f"&impairment={impairment}&seed=5", targets=3)
    d_mild, d_severe = patient_difficulty(db, mild, "right"), patient_difficulty(db, severe, "right")
    assert d_mild.sessions and d_mild.basis == "Targets set from your last 1 session"
    assert d_mild.required_flexion_rad > d_severe.required_flexion_rad
    assert d_mild.move_s <= d_severe.move_s  # both may be at the 1.2 s floor (test_the_difficulty_follows_...)
    # ... and is what the stored figures give.
    assert d_severe == difficulty_for(recent_hand(patient_sessions(db, severe), "right"))
    assert patient_difficulty(db, severe, "left") == DEFAULT  # the other hand has no session


@pytest.mark.slow
def test_a_game_shows_in_history_with_its_score(db, capsys):
    import json

    from app.cli import main

    pid = db.add_patient("Gamer")
    game = play(db, pid, SIM + "&impairment=0.2&seed=3", targets=3)
    score = int(stored_game(db, game.session_id)["game_score"])
    assert main(["history", "--patient", "Gamer", "--db", str(db.path), "--json"]) == 0
    row = json.loads(capsys.readouterr().out)["sessions"][0]
    assert row["protocol"] == "game_notes" and row["repetitions"] == 3 and row["mean_peak_speed_rad_s"] > 0
    assert row["game"]["score"] == score and row["game"]["targets"] == 3
    assert main(["history", "--patient", "Gamer", "--db", str(db.path)]) == 0
    out = capsys.readouterr().out
    assert f"game: score {score}, {row['game']['caught']} of 3 notes caught" in out


@pytest.mark.slow
def test_bench_game_cross_validates_over_held_out_patients():
    from assessment.benchmarks.game import measure

    grid = [(0.6, 1.5), (1.0, 0.7)]
    r = measure(2, 3, grid=grid)
    rates = np.array(r["rates"])
    assert rates.shape == (2, 2) and np.all((rates >= 0) & (rates <= 1))
    assert len(r["folds"]) == 2 and all(tuple(f["choice"]) in grid for f in r["folds"])
    # Each held-out figure is the held-out patient's own rate at the choice made without it.
    for f in r["folds"]:
        assert f["rate"] == rates[f["held_out"], grid.index(tuple(f["choice"]))]
    assert r["held_out_rate_min"] <= r["held_out_rate_mean"] <= r["held_out_rate_max"]
    # The easier setting catches at least as many notes as the harder one, for every patient.
    assert np.all(rates[:, 0] >= rates[:, 1])


@pytest.mark.slow
def test_the_game_command_plays_and_stores_a_game(db, capsys):
    import json

    from app.cli import main

    path = str(db.path)  # the module's database: the simulated glove's calibration is stored there already
    args = ["game", "--patient", "Cli", "--targets", "3", "--source", SIM + "&impairment=0.2&seed=4", "--db", path]
    assert main(args + ["--json"]) == 0
    captured = capsys.readouterr()
    result = json.loads(captured.out)
    assert result["protocol"] == "game_notes" and result["status"] == "complete"
    assert result["game"]["targets"] == 3 and result["game"]["difficulty"]["sessions"] == []
    assert "Targets set for a first game" in captured.err
    assert main(args) == 0  # the second game is set from the first
    out = capsys.readouterr().out
    assert "Targets set from your last 1 session" in out and "notes caught" in out
    with pytest.raises(SystemExit) as bad:  # 3-30 notes
        main(["game", "--patient", "Cli", "--targets", "2", "--db", path])
    assert bad.value.code == 2 and "from 3 to 30" in capsys.readouterr().err
