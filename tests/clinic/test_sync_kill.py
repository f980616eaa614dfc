"""``kill -9`` of a sync at random points, 100 times: no duplicate, nothing lost.

Each round forks the test process (everything already imported, so a round costs the sync and not Python's
start-up), runs a sync pass with raw frames in the child, and SIGKILLs it after a random delay spread over a
whole pass. After every kill: every session on the server is whole and every session the home noted is on
the server. Every tenth round a pass then runs to the end (the resume): the server must hold each session of
the home exactly once, byte for byte; then both sides are cleared so the next rounds kill a pass from the
start again. The server's primary keys would refuse a duplicate row outright; what is checked here is that
nothing is half there, nothing missing, and the home's notes never run ahead of the server.
"""

from __future__ import annotations

import os
import signal
import time

import numpy as np
import pytest

from assessment.clinic.sync import sync
from assessment.storage import Database
from tests.clinic.sync_checks import assert_marks_on_server, assert_server_consistent, assert_server_matches_home

ROUNDS = 100
RESUME_EVERY = 10


def _child_sync(home) -> None:
    try:
        with Database.open(home.db_path, recover=False) as db:
            sync(db, home.credential, home.credential_file, frames=True)
    finally:
        os._exit(0)


def _timed_pass(home, admin=None) -> float:
    """Seconds a child takes for one pass (the home's and the server's state cleared first, given ``admin``)."""
    if admin is not None:
        with Database.open(home.db_path, recover=False) as db:
            _clear(db, admin)
    pid = os.fork()
    if pid == 0:
        _child_sync(home)
    t0 = time.monotonic()
    os.waitpid(pid, 0)
    return time.monotonic() - t0


@pytest.mark.slow
def test_kill_9_of_a_sync_at_random_points_leaves_no_duplicate_and_loses_nothing(clinic, make_enrolled_home):
    n_sessions = 6
    home = make_enrolled_home(n_sessions, seconds=10.0)
    full_pass_s = max(_timed_pass(home, clinic.admin) for _ in range(2))  # from nothing, in a child like the rounds
    idle_pass_s = _timed_pass(home)  # everything is there: connect, find nothing to send
    with Database.open(home.db_path, recover=False) as db:
        _clear(db, clinic.admin)
    per_session_s = max(full_pass_s - idle_pass_s, 0.05) / n_sessions
    rng = np.random.default_rng(15)
    killed_running = noted_behind = resumes = 0
    # The machine is shared: passes run slower or faster than measured. The spread of the delays follows
    # what the rounds show (longer after a kill that let nothing through, shorter after a pass that ended).
    scale = 1.0
    for _ in range(ROUNDS):
        with Database.open(home.db_path, recover=False) as db:
            noted = db.conn.execute("SELECT count(*) FROM sync_uploads").fetchone()[0]
            if noted == n_sessions:  # the kills let everything through in the end: check, and start again
                assert_server_matches_home(db, clinic.admin, frames=True)
                _clear(db, clinic.admin)
                resumes += 1
                noted = 0
        # A delay spread over what is left of a pass, so that most kills land inside one.
        time_left_s = idle_pass_s + per_session_s * (n_sessions - noted)
        pid = os.fork()
        if pid == 0:
            _child_sync(home)
        time.sleep(rng.uniform(0.0, scale * time_left_s))
        os.kill(pid, signal.SIGKILL)
        _, status = os.waitpid(pid, 0)
        killed_running += os.WIFSIGNALED(status)
        before = noted
        with Database.open(home.db_path, recover=False) as db:
            assert_server_consistent(clinic.admin)
            assert_marks_on_server(db, clinic.admin)
            noted = db.conn.execute("SELECT count(*) FROM sync_uploads").fetchone()[0]
            on_server = clinic.admin.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0]
            noted_behind += on_server > noted  # killed between a server commit and the home's note
        if not os.WIFSIGNALED(status):
            scale *= 0.8
        elif noted == before and on_server == noted:
            scale *= 1.25
    with Database.open(home.db_path, recover=False) as db:  # the last resume
        result = sync(db, home.credential, home.credential_file, frames=True)
        assert result.error is None and result.waiting == 0
        assert_server_matches_home(db, clinic.admin, frames=True)
    print(f"{ROUNDS} kills, {killed_running} of a running sync; {noted_behind} between a server commit and the home's "
          f"note; {resumes + 1} resumes checked; a whole pass {full_pass_s:.2f} s, connecting {idle_pass_s:.2f} s")
    # The delays must land inside passes, or the test would prove nothing.
    assert killed_running >= ROUNDS // 2
    assert resumes >= 2


def _clear(db: Database, admin) -> None:
    db.conn.execute("DELETE FROM sync_uploads")
    admin.execute("DELETE FROM clinic.sessions")


@pytest.mark.slow
def test_kill_9_of_the_sync_command_itself_leaves_no_duplicate_and_loses_nothing(clinic, make_enrolled_home):
    """The real ``glove-rehab sync --frames`` process, SIGKILLed a few times during its pass (fewer rounds:
    each pays Python's start-up), then run to the end."""
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    # Sessions long enough that the pass outlasts the start-up's jitter (with 20 s ones a pass of ~0.3 s on a
    # quiet machine often ended before the first kill).
    home = make_enrolled_home(8, seconds=45.0)
    cmd = [sys.executable, "-m", "app.cli", "sync", "--db", str(home.db_path), "--frames"]
    rng = np.random.default_rng(16)
    t0 = time.monotonic()
    subprocess.run(cmd + ["--status"], cwd=root, capture_output=True, check=True)
    start_up_s = time.monotonic() - t0
    killed = 0
    for _ in range(3):
        proc = subprocess.Popen(cmd, cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        # Around the end of the start-up (its time varies by a few tenths of a second from run to run): a kill
        # after the pass ended would leave nothing for the next rounds.
        time.sleep(start_up_s * rng.uniform(0.8, 1.1))
        proc.send_signal(signal.SIGKILL)
        killed += proc.wait() == -signal.SIGKILL
        with Database.open(home.db_path, recover=False) as db:
            assert_server_consistent(clinic.admin)
            assert_marks_on_server(db, clinic.admin)
    done = subprocess.run(cmd, cwd=root, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with Database.open(home.db_path, recover=False) as db:
        assert_server_matches_home(db, clinic.admin, frames=True)
    assert killed >= 2
