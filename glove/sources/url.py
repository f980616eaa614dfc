"""Opening a source from a URL: ``serial://``, ``sim://``, ``replay://``.

- ``serial:///dev/ttyACM0``, ``serial://COM3``: that port. ``serial://auto``: the glove found by USB ids
  (:mod:`glove.sources.discovery`). Options: ``baud``, ``serial_number``, ``vid``, ``pid``.
- ``sim://?layout=reduced&motion=fist_clench&seed=3&impairment=0.4&hand_length_mm=172``: a simulated glove;
  the query keys are the fields of :class:`glove.simulator.scenario.Scenario` (the ``simulate`` options, with
  underscores or hyphens), plus ``speed``; the scenario checks them (:meth:`Scenario.from_query`). The
  options of a cue-following patient (``errors``, ``reaction_s``, ``movement_s``) are checked too and have
  no effect here: a scripted glove gets no cues (``assessment.simulated_patient_source`` reads them).
- ``replay:///abs/path/rec.npz``, ``replay://relative/rec.npz``: a recording. Option: ``speed``.

``speed`` is ``1`` (real time, the default), any positive factor, or ``max`` (as fast as read).
"""

from __future__ import annotations

from collections.abc import Callable
from urllib.parse import parse_qsl, unquote

from glove.sources.base import Source, SourceError
from glove.sources.recorded import RecordingSource, parse_speed

SCHEMES = ("serial", "sim", "replay")


def split_url(url: str) -> tuple[str, str, dict[str, str]]:
    """``scheme://target?k=v&...`` -> (scheme, target, options); option keys with hyphens become underscores."""
    if "://" not in url:
        raise SourceError(f"not a source URL: {url!r} (expected one of {', '.join(s + '://' for s in SCHEMES)})")
    scheme, rest = url.split("://", 1)
    target, _, query = rest.partition("?")
    options: dict[str, str] = {}
    for key, value in parse_qsl(query, keep_blank_values=True, strict_parsing=False):
        options[key.replace("-", "_")] = value
    return scheme.lower(), unquote(target), options


def open_source(url: str) -> Source:
    """Open the source a URL names; raises :class:`SourceError` (or ``ValueError``) saying what is wrong."""
    scheme, target, options = split_url(url)
    opener = _OPENERS.get(scheme)
    if opener is None:
        raise SourceError(f"unknown source scheme {scheme!r} in {url!r}; known: {', '.join(SCHEMES)}")
    return opener(url, target, options)


def _take(options: dict[str, str], known: tuple[str, ...], url: str) -> None:
    unknown = sorted(set(options) - set(known))
    if unknown:
        raise SourceError(f"{url}: unknown option(s) {', '.join(unknown)}; known: {', '.join(known)}")


def _int(text: str, what: str) -> int:
    try:
        return int(text, 0)  # 0x16c0 and 5824 alike
    except ValueError:
        raise SourceError(f"{what} must be an integer, got {text!r}") from None


def _open_serial(url: str, target: str, options: dict[str, str]) -> Source:
    from glove.sources import discovery
    from glove.sources.serial_source import DEFAULT_BAUD, SerialSource

    _take(options, ("baud", "serial_number", "vid", "pid"), url)
    if not target:
        raise SourceError(f"{url}: name a port (serial:///dev/ttyACM0, serial://COM3) or serial://auto")
    return SerialSource(
        url,
        None if target == "auto" else target,
        serial_number=options.get("serial_number") or None,
        vid=_int(options["vid"], "vid") if "vid" in options else discovery.REFERENCE_VID,
        pid=_int(options["pid"], "pid") if "pid" in options else discovery.REFERENCE_PID,
        baudrate=_int(options["baud"], "baud") if "baud" in options else DEFAULT_BAUD,
    )


def _open_replay(url: str, target: str, options: dict[str, str]) -> Source:
    from glove.files.recording import load

    _take(options, ("speed",), url)
    if not target:
        raise SourceError(f"{url}: name a recording, e.g. replay:///home/me/session.npz")
    return RecordingSource(load(target), url, parse_speed(options.get("speed", "1")))


def _open_sim(url: str, target: str, options: dict[str, str]) -> Source:
    from glove.simulator.scenario import Scenario, run_scenario

    if target:
        raise SourceError(f"{url}: a sim:// URL carries only options, e.g. sim://?motion=fist_clench&seed=3")
    speed = parse_speed(options.pop("speed", "1"))
    try:
        scenario = Scenario.from_query(options)
    except ValueError as exc:
        raise SourceError(f"{url}: {exc}") from None
    return RecordingSource(run_scenario(scenario, source=url), url, speed)


# Openers by scheme (pyserial's serial_for_url pattern): ``opener(url, target, options) -> Source``.
_OPENERS: dict[str, Callable[[str, str, dict[str, str]], Source]] = {
    "serial": _open_serial,
    "sim": _open_sim,
    "replay": _open_replay,
}
