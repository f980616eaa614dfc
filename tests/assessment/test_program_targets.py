"""The program's targets beside what the stored sessions measured (the last 7 days of the patient's calendar)."""

from __future__ import annotations

import math
from datetime import date

import pytest

from assessment.programs import Exercise, Program, save_program
from assessment.programs.targets import target_checks
from assessment.storage import Database
from tests.assessment.program_helpers import store_session

FINGERS = ("index", "middle", "ring", "little")


def test_targets_are_set_beside_the_measured_success_and_tam(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("Ann")
        program = Program((Exercise("fist_clench", 10, 2, target_tam_rad=math.radians(200), target_success_rate=0.8),
                           Exercise("index_point", 10), Exercise("range_of_motion", 6, target_success_rate=0.5)),
                          1, 7, date(2026, 12, 1))
        save_program(db, pid, program, zone_name="Europe/Berlin")
        # Two fist sessions in the window: 20 and 7 (stopped early) repetitions with a movement, successful
        # every other one from the first: 10 + 4 of 27. TAM per finger 180 and 190 deg, the second estimated.
        a = store_session(db, pid, "fist_clench", "2026-12-10T08:00:00+00:00", moved=20, still=2)
        b = store_session(db, pid, "fist_clench", "2026-12-15T22:30:00+00:00", moved=7, status="incomplete")
        for sid, deg, est in ((a, 180, False), (b, 190, True)):
            for f in FINGERS:
                db.add_metric(sid, "tam_rad", math.radians(deg), "rad", subject=f, sd=0.1, estimated=est)
        store_session(db, pid, "fist_clench", "2026-12-08T22:30:00+00:00", moved=20)  # Dec 8 23:30: before
        store_session(db, pid, "fist_clench", "2026-12-12T08:00:00+00:00", moved=20, hand_role="unaffected")
        checks = target_checks(db, pid, program, "Europe/Berlin", date(2026, 12, 15))
    fist, rom = checks  # index point has no target
    assert (fist.first, fist.last, fist.sessions, fist.successes, fist.attempts) == \
        (date(2026, 12, 9), date(2026, 12, 15), 2, 14, 27)
    assert math.degrees(fist.tam_rad) == pytest.approx(185.0) and fist.tam_estimated
    assert fist.text() == ("Fist clench, 2026-12-09 to 2026-12-15 (2 session(s)): success 14 of 27 repetitions with "
                           "a movement (52 %), target 80 %; mean TAM about 185 deg (estimated), target 200 deg")
    assert rom.sessions == 0 and rom.text().endswith("no session, nothing to compare with the targets")
