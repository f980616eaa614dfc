"""One guided session, two adapters: the same seeded session run headless and through the GUI's engine
(its worker thread and :class:`~app.engine.guided_task.GuidedSessionTask`) stores the same rows."""

from __future__ import annotations

import math

import numpy as np
import pytest

from app.engine import Engine, EngineConfig
from app.engine.events import ENGINE_EVENTS, SessionEnded
from app.engine.guided_task import GuidedSessionTask
from assessment.cli.session import run_session
from assessment.protocols import load_protocol
from assessment.session import session_hand
from assessment.storage import Database

# A patient who sometimes does the wrong gesture or only part of it (failed repetitions too), on a
# reduced glove with frame losses and magnetic disturbance (the data-quality figures are not all zero).
SIM = ("sim://?layout=reduced&impairment=0.3&errors=0.5&seed=7&glove_seed=33&frame_drop_rate=0.002"
       "&magnetic_disturbance=1&speed=max")
PATIENT = "Grace Hopper"
REPS = 4


def stored(db_path) -> dict:
    """Every stored row of the one session, without ids and wall-clock times."""
    with Database.open(db_path) as db:
        (info,) = db.sessions()
        reps = [{k: v for k, v in r.items() if k != "id"} for r in db.repetitions(info.id)]
        t, a, names = db.angles(info.id)
        sd = db.angles_sd(info.id)
        return {
            "angles": (t, a, sd),
            "session": (info.protocol, info.layout, info.status, info.status_message, info.source,
                        info.calibration_id is not None, info.joint_names, info.hand, info.hand_role),
            "quality": (info.lost_frames, info.reconnections, info.magnetic_disturbance_s),
            "frames": db.frame_count(info.id), "samples": t.size,
            "repetitions": reps, "metrics": db.metrics(info.id), "events": db.events(info.id),
            "calibration": db.latest_calibration(info.glove_id, "imu")[1],
        }


def same(a, b, path="") -> None:
    """``a == b``, floats to 1e-9 relative (the vectorised pipeline runs on chunks of other sizes)."""
    if isinstance(a, float) and isinstance(b, float):
        assert math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) or (math.isnan(a) and math.isnan(b)), (path, a, b)
    elif isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), (path, a.keys(), getattr(b, "keys", lambda: b)())
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, (list, tuple)):
        assert isinstance(b, (list, tuple)) and len(a) == len(b), (path, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    else:
        assert a == b, (path, a, b)


@pytest.mark.parametrize("side", ["right", "left"])
def test_the_gui_task_and_the_headless_session_store_the_same_rows(qtbot, tmp_path, side):
    headless_db, gui_db = tmp_path / "headless.sqlite3", tmp_path / "gui.sqlite3"
    protocol = load_protocol("fist_clench", REPS)
    sim = SIM + f"&hand={side}"
    with Database.open(headless_db) as db:
        result = run_session(db, PATIENT, protocol, sim, log=lambda _text: None, hand=side, affected_hand=side)
    assert result["status"] == "complete" and (result["hand"], result["hand_role"]) == (side, "affected")

    with Database.open(gui_db) as db:
        pid = db.add_patient(PATIENT, affected_hand=side)
    engine = Engine()
    task = GuidedSessionTask(gui_db, pid, "fist_clench", REPS, sim, hand=side)
    events = []
    engine.task_event.connect(events.append)
    hand, _ = session_hand(None, sim, side=side)
    with qtbot.waitSignal(engine.stopped, timeout=180_000) as stopped:
        engine.start(EngineConfig(sim, hand=hand), task)
    assert stopped.args == ["done"]
    summary = [e for e in events if isinstance(e, SessionEnded)][-1].summary
    # Only state changes cross the worker boundary, each as a typed event: no string kinds, none per sample.
    assert all(isinstance(e, ENGINE_EVENTS) for e in events), {type(e) for e in events}
    assert summary["complete"] and len(summary["repetitions"]) == REPS

    headless, gui = stored(headless_db), stored(gui_db)
    # The session is not trivial: failed repetitions, lost frames and magnetic disturbance were stored.
    outcomes = [r["outcome"] for r in headless["repetitions"]]
    assert len(outcomes) == REPS and "success" in outcomes and set(outcomes) - {"success"}, outcomes
    assert headless["quality"][0] > 0 and headless["quality"][2] > 0, headless["quality"]
    assert {"recognition_confidence", "tam_rad", "arom_rad", "success_rate", "recognition_agreement"} <= {
        m["name"] for m in headless["metrics"]}
    assert {"cue", "calibrated", "repetition", "recognition", "finished"} <= {k for _, k, _ in headless["events"]}
    # Joint angles and their SDs, sample for sample (the vectorised pipeline to float32 rounding).
    (t_h, a_h, sd_h), (t_g, a_g, sd_g) = headless.pop("angles"), gui.pop("angles")
    assert sd_h is not None and sd_h.shape == a_h.shape and np.isfinite(sd_h).all() and (sd_h > 0).all()
    assert np.array_equal(t_h, t_g) and np.allclose(a_h, a_g, atol=1e-6) and np.allclose(sd_h, sd_g, rtol=1e-5)
    # Session metrics carry their SD and whether they are estimates.
    tam = [m for m in headless["metrics"] if m["name"] == "tam_rad"]
    assert len(tam) == 4 and all(m["sd"] is not None and m["estimated"] in (0, 1) for m in tam), tam
    same(headless, gui)
    # And the window was told what the terminal was.
    assert [r["success"] for r in summary["repetitions"]] == [r["success"] for r in result["repetitions"]]
