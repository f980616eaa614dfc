"""``glove-rehab session --headless``: a whole guided session in the terminal, stored, with its results.

    glove-rehab session --headless --patient NAME --protocol PROTOCOL [--reps N] [--sets N] [--source URL]
                        [--db PATH] [--json] [--hand left|right] [--affected-hand left|right|unknown]

The glove is read from ``--source`` (``serial://auto`` by default; ``sim://...`` gives a simulated patient
who follows the cues, see :mod:`assessment.simulated_patient_source`). The session is the one the window
runs, :class:`assessment.session.GuidedSession` (the glove's stored calibration, the protocol runner, the
gesture recogniser on every repetition, the recorder with batched durable commits of raw frames, joint
angles and events, the data-quality figures, metrics and results); this command reads the source and
feeds the pipeline with the layout's joint solver. Cues and progress go to the terminal (stderr with
``--json``); at the end the results are printed, per repetition: cued gesture, recognised gesture,
confidence and metrics; with ``--json`` one JSON object on stdout.

A simulated glove with no calibration in the database first runs its own calibration session (still,
six poses, figure-eight), is calibrated from it, and the calibration is stored for the next sessions.

The hand: ``--hand`` is the hand wearing the glove this session (default: the one the glove says it is
for); a glove for the other hand is refused with one message, and a glove that cannot say which hand it is
for (wire protocol v1) needs ``--hand``. ``--affected-hand`` records the hand the stroke affected on the
patient; a session of that hand is stored as the affected hand's, of the other as the unaffected hand's,
whose measures are then the patient's own norm (:mod:`assessment.session.norms`).
"""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from assessment.cli import open_database
from glove.cli.options import bounded_int
from glove.ranges import REPS_RANGE

# As a home program's (assessment.programs.model.SETS_RANGE), and the runner's rest between sets; plain numbers
# here so that `--help` needs no import of the protocols.
SETS_RANGE = (1, 10)
SET_REST_S = 30.0

CHUNK_FRAMES = 25  # frames handed to the pipeline at once at most (250 ms at 100 Hz)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--headless", action="store_true", help="run in the terminal, without the window")
    p.add_argument("--patient", required=True, help="the patient's name (added if new)")
    p.add_argument("--protocol", required=True, help="protocol name: index_point, fist_clench, range_of_motion")
    p.add_argument("--reps", type=bounded_int(*REPS_RANGE), default=None,
                   help=f"repetitions (of each set, with --sets), {REPS_RANGE[0]}-{REPS_RANGE[1]} (default: the "
                        "protocol's own)")
    p.add_argument("--sets", type=bounded_int(*SETS_RANGE), default=1,
                   help=f"sets of --reps repetitions, {SETS_RANGE[0]}-{SETS_RANGE[1]}, with "
                        f"{SET_REST_S:.0f} s of rest between two (default 1: one run)")
    p.add_argument("--source", default="serial://auto",
                   help="glove source URL (default: serial://auto; e.g. sim://?impairment=0.4&errors=0.1&speed=max)")
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")
    p.add_argument("--hand-length-mm", type=_hand_length, default=None, metavar="MM",
                   help="the patient's hand length, wrist crease to middle fingertip, 100-260; stored on a "
                        "patient who has none (default: the patient's stored length, else the simulated hand's "
                        "for sim://, else the default hand's, 180)")
    p.add_argument("--hand", choices=("left", "right"), default=None,
                   help="the hand wearing the glove this session (default: the hand the glove says it is for; "
                        "needed for a glove that cannot say)")
    p.add_argument("--affected-hand", choices=("left", "right", "unknown"), default=None,
                   help="the hand the stroke affected, recorded on the patient (default: as recorded before)")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")


def _hand_length(text: str) -> float:
    from assessment.storage import check_hand_length_mm

    try:
        return check_hand_length_mm(float(text))
    except ValueError as exc:
        message = str(exc) if "outside" in str(exc) else f"not a number of millimetres: {text!r}"
        raise argparse.ArgumentTypeError(message)


def _num(x, digits: int = 4):
    x = float(x)
    return round(x, digits) if np.isfinite(x) else None


def _log(args, text: str) -> None:
    print(text, file=sys.stderr if args.json else sys.stdout, flush=True)


def run(args: argparse.Namespace) -> int:
    from assessment.protocols import load_protocol

    if not args.headless:
        print("glove-rehab session: the guided session window is part of the desktop application; "
              "use --headless to run it in the terminal", file=sys.stderr)
        return 2
    try:
        protocol = load_protocol(args.protocol, args.reps)
        if args.sets > 1:
            protocol = protocol.with_sets(args.sets, protocol.reps)
    except ValueError as exc:
        print(f"glove-rehab session: {exc}", file=sys.stderr)
        return 2
    db = open_database(args, "session")
    if db is None:
        return 1
    from assessment.session import SessionError
    from assessment.storage import StorageError

    try:
        result = run_session(db, args.patient, protocol, args.source, args.hand_length_mm,
                             log=lambda text: _log(args, text), hand=args.hand, affected_hand=args.affected_hand)
    except (SessionError, StorageError) as exc:  # no glove; a full disk, read-only or damaged database
        print(f"glove-rehab session: {exc}", file=sys.stderr)
        return 1
    finally:
        db.close()
    if args.json:
        print(json.dumps(result))
    else:
        print_results(result)
    return 0 if result["status"] == "complete" else 1


def run_session(db, patient: str, protocol, source_url: str, hand_length_mm: float | None = None, log=print,
                hand: str | None = None, affected_hand: str | None = None, make_session=None) -> dict:
    """Run one guided session into ``db`` and return its results (the ``--json`` object).

    The session itself is :class:`assessment.session.GuidedSession` (what the window runs too); this only
    reads the source in chunks and feeds the pipeline. ``hand``: the hand wearing the glove (None: the
    glove's own); ``affected_hand``: recorded on the patient when given. ``make_session(patient_id,
    **kwargs)``, when given, makes the session instead (``glove-rehab game``: a
    :class:`~assessment.games.GameSession`; ``protocol`` is then unused).
    """
    from assessment.session import GuidedSession, SessionError, patient_hand_length, session_hand
    from assessment.session.feeding import feed_chunk, read_chunk
    from assessment.session.sides import GloveSideUnknown, WrongGlove
    from glove.pipeline import Pipeline, PipelineError
    from glove.solver import load_compiled_code, solver_for_layout
    from glove.sources import SourceError

    try:
        patient_id, hand_length_mm, hand_from = patient_hand_length(db, patient, hand_length_mm)
    except ValueError as exc:
        raise SessionError(str(exc)) from exc
    if affected_hand is not None and affected_hand != db.affected_hand(patient_id):
        db.set_affected_hand(patient_id, affected_hand)
        log(f"{patient}: the hand the stroke affected is recorded as {affected_hand}")
    options = dict(log=log, hand=hand, worn_hand=hand, ask="say which hand wears it with --hand left or --hand right")
    session = (GuidedSession(db, patient_id, protocol, source_url, **options) if make_session is None
               else make_session(patient_id, **options))
    try:
        source = session.open_source()
        glove = source.read_hello()
    except (SourceError, ValueError, OSError) as exc:
        raise SessionError(f"cannot open the glove at {source_url}: {exc}") from exc
    try:
        try:
            calibration = session.calibration(glove)
            hand_model, hand_from = session_hand(hand_length_mm, source_url, hand_from, side=session.side)
            log(f"hand model: {session.side} hand, {hand_model.hand_length_m * 1000:.0f} mm long ({hand_from})")
            pipeline = Pipeline(glove, hand_model, calibration,
                                solver=solver_for_layout(hand_model, glove.sensor_segments))
            load_compiled_code(hand_model, glove.sensor_segments)  # not on the first frame solved: frames would wait
            session.begin(pipeline)
        except (WrongGlove, GloveSideUnknown) as exc:  # the message is the whole story
            raise SessionError(str(exc)) from exc
        except (PipelineError, ValueError) as exc:
            raise SessionError(f"cannot process glove {glove.serial_number}: {exc}") from exc
        try:
            reason = "done"
            while not session.done:
                chunk = read_chunk(source, CHUNK_FRAMES)
                if not chunk:
                    if source.finished:
                        reason = "ended"
                        break
                    session.tick()
                    continue
                feed_chunk(session, pipeline, chunk)
            session.finish(reason)
        except PipelineError as exc:
            session.finish("error", message=str(exc))
        except KeyboardInterrupt:
            session.finish("interrupted")
            raise
    finally:
        source.close()
    result = session.results()
    result["hand_length_mm"] = _num(hand_model.hand_length_m * 1000.0, 1)
    return result


def print_results(result: dict) -> None:
    """The results as a table (degrees and seconds at this edge)."""
    print(f"\nsession {result['session_id']} "
          f"({result['status']}{': ' + result['message'] if result['message'] else ''}): "
          f"{result['title']}, patient {result['patient']}, {_hand_text(result)}, glove "
          f"{result['glove']['serial_number']} ({result['glove']['layout']})")
    head = (f"{'rep':>3}  {'cued':<12} {'recognised':<12} {'conf':>5}  {'ok':<3} {'react s':>7} {'move s':>6} "
            f"{'peak deg/s':>10} {'SPARC':>6} {'hold s':>6} {'attain':>6} {'indiv':>5}")
    print(head)
    for r in result["repetitions"]:
        m = r["metrics"]

        def f(name, scale=1.0, fmt="{:.2f}"):
            v = m.get(name)
            return "-" if v is None else fmt.format(v * scale)

        print(f"{r['index'] + 1:>3}  {r['cued']:<12} {r['recognised']:<12} {100 * (r['confidence'] or 0):>4.0f}%  "
              f"{'yes' if r['success'] else 'no':<3} {f('reaction_time_s'):>7} {f('movement_time_s'):>6} "
              f"{f('peak_speed_rad_s', np.degrees(1.0), '{:.0f}'):>10} {f('sparc'):>6} {f('hold_s'):>6} "
              f"{f('attainment'):>6} {f('individuation'):>5}")
    for r in result["repetitions"]:
        if r.get("failure_reason"):
            print(f"  repetition {r['index'] + 1}: {r['failure_reason']}")
    s = result["summary"]
    print(f"recognised as cued: {s['recognised_as_cued']} of {s['repetitions']}")
    if "success" in s:
        print(f"successful repetitions: {s['success']['successes']} of {s['success']['n']}")
    if s.get("tam"):
        print(f"norm: {result.get('norm', 'published norm')}")
        print("Total Active Motion: "
              + ", ".join(_tam_text(k, v) for k, v in s["tam"].items() if v["tam_deg"] is not None))


def _tam_text(finger: str, v: dict) -> str:
    """A finger's TAM for the terminal: its SD when known, its grade only where the protocol grades it, and
    "estimated" when its uncertainty makes it an estimate rather than a measurement."""
    sd = f" +/- {v['sd_deg']:.0f}" if v.get("sd_deg") is not None else ""
    grade = f", {v['grade']}" if v.get("graded", True) and v.get("grade") else ", not graded"
    est = ", estimated" if v.get("estimated") else ""
    norm = v.get("norm_source", "the norm")
    return f"{finger} {v['tam_deg']:.0f}{sd} deg ({v['percent_of_normal']:.0f} % of {norm}{grade}{est})"


def _hand_text(result: dict) -> str:
    role = result.get("hand_role")
    return f"{result.get('hand')} hand" + (f" ({role})" if role in ("affected", "unaffected") else "")
