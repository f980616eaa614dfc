"""The display paces and thins what it draws, never what is measured: a guided session drawn by the window's
frame timer stores every sample the pipeline produced, the ring buffer holds the same rows, the window drew
only samples that were measured, and once the stream ended the timer drew the newest one."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.storage import Database
from tests.app.conftest import add_patient


@pytest.mark.slow  # about 15 s under xvfb (a one-repetition session at 4x real time)
def test_a_drawn_session_stores_every_sample_and_the_timer_draws_the_newest(make_window, qtbot, db_path):
    window = make_window(sim_speed="4")
    pid = add_patient(window, qtbot)
    window.show_view(2)
    view = window.session_view
    view.reps_spin.setValue(1)
    buf = window.ctx.engine.angles
    drawn = []  # every posture the 3D hand was given while the session ran
    real_set_angles = view.hand_view.set_angles

    def spy(angles_rad, force=False):
        drawn.append(np.array(angles_rad, dtype=float))
        real_set_angles(angles_rad, force)

    view.hand_view.set_angles = spy
    with qtbot.waitSignal(view.session_finished, timeout=60000):
        view.start_session()
    qtbot.waitUntil(lambda: not window.ctx.engine.running, timeout=10000)
    window.refresh()  # the timer's frame after the end
    assert len(drawn) > 50  # the timer drew the session as it ran

    t_buf, a_buf = buf.latest()
    assert buf.written == t_buf.size  # the whole session is still in the buffer
    # The newest sample drawn once the stream ended, and nothing drawn that was not measured.
    assert view._last_written == buf.written
    np.testing.assert_array_equal(view.hand_view._last, a_buf[-1])
    measured = {row.tobytes() for row in a_buf}
    # (The flat hand is drawn before any sample, when the session's hand model is chosen.)
    assert all(d.tobytes() in measured or not d.any() for d in drawn)
    with Database.open(db_path) as db:
        (info,) = db.sessions(pid)
        t_db, a_db, _ = db.angles(info.id)
    # Every sample stored, the same as the ring buffer's (stored as float32), at the same times.
    assert a_db.shape == a_buf.shape
    np.testing.assert_allclose(a_db, a_buf, atol=1e-6, rtol=0)
    np.testing.assert_allclose(np.diff(t_db), np.diff(t_buf), atol=1e-6)
