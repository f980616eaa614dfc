"""The patient's local calendar: which day and which week a session belongs to.

Sessions are stored with their start in UTC (``sessions.started_utc``); a program's dates are days of the
patient's own calendar. A session belongs to the local date of its start in the patient's time zone
(``patients.timezone``, an IANA name such as ``Europe/Berlin``), so a session begun at 23:30 local time
counts on that day even when it is already the next day in UTC, and daylight saving time is the zone's own.
Weeks are ISO weeks, Monday to Sunday, in that calendar.

A patient's zone is stored when their first program is set (the zone this computer is set to, or the one
given); storing it, rather than asking the computer each time, keeps the figures the same on any machine,
the clinic server's included.
"""

from __future__ import annotations

import os
from datetime import date, datetime, timedelta, timezone, tzinfo
from pathlib import Path
from zoneinfo import ZoneInfo, ZoneInfoNotFoundError


def zone(name: str) -> tzinfo:
    """The IANA time zone ``name``; ``ValueError`` with a plain message for an unknown one."""
    try:
        return ZoneInfo(name)
    except (ZoneInfoNotFoundError, ValueError, TypeError):
        raise ValueError(f"unknown time zone {name!r}: give an IANA name such as Europe/Berlin or "
                         "America/New_York") from None


def local_zone_name(env: dict | None = None, localtime: Path = Path("/etc/localtime")) -> str:
    """The IANA name of this computer's time zone: ``$TZ`` when it names one, else the zone
    ``/etc/localtime`` links to, else ``UTC`` (a computer that does not say is taken as UTC)."""
    env = os.environ if env is None else env
    candidates = [env.get("TZ", "").removeprefix(":")]
    try:
        target = str(localtime.resolve())
        if "zoneinfo/" in target:
            candidates.append(target.split("zoneinfo/", 1)[1])
    except OSError:
        pass
    for name in candidates:
        if name:
            try:
                zone(name)
                return name
            except ValueError:
                continue
    return "UTC"


def parse_utc(text: str) -> datetime:
    """A stored ISO 8601 time (``+00:00`` or ``Z``) as an aware datetime; a naive one is taken as UTC."""
    t = datetime.fromisoformat(text.replace("Z", "+00:00"))
    return t if t.tzinfo is not None else t.replace(tzinfo=timezone.utc)


def local_date(utc_text: str, zone_name: str) -> date:
    """The patient's calendar date of the instant ``utc_text`` (ISO 8601) in zone ``zone_name``."""
    return parse_utc(utc_text).astimezone(zone(zone_name)).date()


def today(zone_name: str, now_utc: datetime | None = None) -> date:
    """Today in the patient's calendar (``now_utc`` for tests; aware)."""
    now = datetime.now(timezone.utc) if now_utc is None else now_utc
    return now.astimezone(zone(zone_name)).date()


def week_start(day: date) -> date:
    """The Monday of ``day``'s ISO week."""
    return day - timedelta(days=day.weekday())


def week_days(monday: date) -> list[date]:
    """The seven days of the week starting ``monday``."""
    return [monday + timedelta(days=i) for i in range(7)]
