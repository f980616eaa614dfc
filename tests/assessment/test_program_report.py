"""The report's home-program page: the program in force, the programs set, the adherence per week."""

from __future__ import annotations

import re
from datetime import date

from assessment.programs import Exercise, Program, save_program
from assessment.report import report_figures, write_report
from assessment.storage import Database
from tests.assessment.program_helpers import store_session
from tests.assessment.test_report import page_text


def test_the_report_has_a_program_page_with_adherence_per_week(tmp_path):
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        pid = db.add_patient("Ann")
        first = Program((Exercise("fist_clench", 10, 2, target_tam_rad=3.4907, target_success_rate=0.8),),
                        sessions_per_day=2, days_per_week=5, start=date(2026, 11, 30), end=date(2026, 12, 6),
                        notes="Slowly, and breathe.", author="T. Therapist", created_utc="2026-11-29T10:00:00+00:00")
        save_program(db, pid, first, zone_name="Europe/Berlin")
        store_session(db, pid, "fist_clench", "2026-11-30T09:00:00+00:00", moved=20)  # Monday: 1 done
        for hour in (8, 12, 16):  # Tuesday: 3 done, 2 count
            store_session(db, pid, "fist_clench", f"2026-12-01T{hour:02d}:00:00+00:00", moved=20)
        store_session(db, pid, "fist_clench", "2026-12-02T09:00:00+00:00", moved=6, status="incomplete")
        pages = report_figures(db, "Ann")
        out = write_report(db, "Ann", tmp_path / "ann.pdf")
    texts = [page_text(p) for p in pages]
    found = [t for t in texts if "Home program and adherence" in t]
    assert len(found) == 1 and texts.index(found[0]) == 1  # right after the sessions
    text = found[0]
    assert "Fist clench 2 x 10, target TAM 200 deg, target success 80 %" in text
    assert "set 2026-11-29 by T. Therapist" in text and "2026-12-06" in text
    # 2 sessions a day, 5 days a week: 10 prescribed; Monday 1 + Tuesday 2 (of 3) = 3 done; Wednesday stopped early.
    assert re.search(r"2026-11-30 3 / 10 30 % 1\b", text), text
    assert "Europe/Berlin" in text and "stopped early" in text
    assert "Targets" not in text  # no program in force today (it ended on December 6th): nothing to compare
    assert len(re.findall(rb"/Type\s*/Page(?!s)", out.read_bytes())) == len(pages)

    with Database.open(path) as db:  # a patient without a program gets no such page
        db.add_patient("Bob")
        assert not any("Home program" in page_text(p) for p in report_figures(db, "Bob"))


def test_a_long_program_continues_its_weeks_on_further_pages(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("Ann")
        save_program(db, pid, Program((Exercise("fist_clench", 10),), 1, 7, start=date(2025, 1, 6),
                                      end=date(2026, 11, 29)), zone_name="UTC")  # 99 weeks, Monday to Sunday
        texts = [page_text(p) for p in report_figures(db, "Ann")]
    program_pages = [t for t in texts if t.startswith("Home program") or t.startswith("Adherence per week (cont")]
    assert len(program_pages) >= 2
    weeks = set(re.findall(r"(20\d\d-\d\d-\d\d) 0 / 7 0 %", " ".join(program_pages)))
    assert len(weeks) == 99 and min(weeks) == "2025-01-06" and max(weeks) == "2026-11-23"


def test_the_program_page_puts_the_targets_beside_what_was_measured(tmp_path):
    from assessment.programs.calendar import today

    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("Ann")
        day = today("UTC")
        save_program(db, pid, Program((Exercise("fist_clench", 10, target_success_rate=0.8),), 1, 7, start=day),
                     zone_name="UTC")
        text = page_text(report_figures(db, "Ann")[1])
    assert (f"Targets, against what the glove measured: Fist clench, {day} to {day}: no session, nothing to "
            "compare with the targets.") in text


def test_the_program_page_in_german(tmp_path):
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        pid = db.add_patient("Ann")
        save_program(db, pid, Program((Exercise("fist_clench", 10, 2, target_tam_rad=3.4907),), sessions_per_day=2,
                                      days_per_week=5, start=date(2026, 11, 30), author="T. Therapist",
                                      created_utc="2026-11-29T10:00:00+00:00"), zone_name="Europe/Berlin")
        text = " ".join(page_text(p) for p in report_figures(db, "Ann", "de"))
    assert "Heimprogramm und Therapietreue" in text and "Programm gültig seit 2026-11-30" in text
    assert "Faust schließen 2 x 10, Ziel-TAM 200 Grad" in text and "festgelegt am 2026-11-29 von T. Therapist" in text
    assert "Woche (Montag)" in text and "Program in force" not in text
