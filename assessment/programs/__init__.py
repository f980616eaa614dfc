"""Home programs and adherence (``docs/programs.md``): what a therapist prescribes, which sessions count
against it, and adherence per week, computed and stored.

Modules: :mod:`.model` (:class:`Program`, :class:`Exercise`), :mod:`.calendar` (the patient's local days and
weeks), :mod:`.counting` (which session counts), :mod:`.adherence` (a week's figures), :mod:`.plan`
(today's plan), :mod:`.store` (the database: programs, the patient's zone, stored weeks).
"""

from assessment.programs.adherence import RULE_VERSION, WeekAdherence, compute_week, program_on
from assessment.programs.counting import SessionRecord
from assessment.programs.model import Exercise, Program
from assessment.programs.plan import PlanItem, TodaysPlan, todays_plan
from assessment.programs.store import (
    StoredWeek,
    format_rate,
    patient_adherence,
    patient_timezone,
    plan_for_today,
    programs,
    refresh_adherence,
    save_program,
    set_patient_timezone,
    stored_weeks,
    weeks_to_show,
    withdraw_program,
)

__all__ = [
    "RULE_VERSION", "Exercise", "PlanItem", "Program", "SessionRecord", "StoredWeek", "TodaysPlan", "WeekAdherence",
    "compute_week", "format_rate", "patient_adherence", "patient_timezone", "plan_for_today", "program_on", "programs",
    "refresh_adherence", "save_program", "set_patient_timezone", "stored_weeks", "todays_plan", "weeks_to_show",
    "withdraw_program",
]
