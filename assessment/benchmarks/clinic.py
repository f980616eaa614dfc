"""The clinic server under a clinic's load: ``glove-rehab bench clinic``.

On a PostgreSQL server (``--dsn``/``--ca`` of one the clinic has, or, by default, one started for the run in
a temporary folder, :mod:`assessment.clinic.local_server`; loopback only, TLS with certificate verification
as a home connects), it measures:

1. **Overview query p95**: a synthetic clinic of ``--patients`` patients (1,000) with ``--days`` days (90) of
   2 sessions a day, under therapists of 50 patients each; :func:`assessment.clinic.overview.overview` on a
   therapist's own login (the row-level security policies in the path), ``--queries`` times; also on a
   therapist assigned every patient (the worst case), and for comparison the reference query that reads every
   session of the window instead of the server's daily aggregates. Target p95 < 200 ms for both therapists.
2. **One session's upload**: a 10-minute session at 100 Hz (60,000 joint-angle samples of 20 joints with their
   SDs, 2,400 batches, 100 repetitions with their metrics and events, the home's full summary), one sync pass
   from a home's SQLite through TLS as the home's login; median and worst of 5. Target < 2 s.
3. **20 homes at once**: 20 homes (each its own login, patient and session database with 3 sessions of 60 s)
   start a sync pass at the same moment, each in a process of its own; errors, the slowest pass, and a check
   that the server holds every session exactly once. Target: no error.

Where the synthetic clinic comes from: ``--templates`` cue-following simulated patients
(:mod:`assessment.simulated_patient_source`, impairment 0.2-0.8) each run a real guided fist-clench
session (glove simulation, calibration, pipeline, runner, metrics) and their summaries give the figures
(mean TAM percent of norm, mean flexion AROM, success rate) as a function of impairment. Each synthetic
patient recovers from a random impairment over the days (with day-to-day noise); a session's figures are
the templates' interpolated at its impairment. Its stored ``summary`` is a compact one (those figures and
the template it came from), not the 7 kB the home sends: the overview reads only the figure columns, and
180,000 full summaries would only fill the disk. The 10-minute session's angles are a smooth synthetic
motion stored through the real recorder: the upload's cost depends on the rows and bytes, not the values.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing
import shutil
import statistics
import tempfile
import time
import uuid
from pathlib import Path

import numpy as np

from glove.cli.options import bounded_int

THERAPIST_PATIENTS = 50
TARGET_OVERVIEW_P95_S = 0.200
TARGET_UPLOAD_S = 2.0
HOMES_AT_ONCE = 20


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--patients", type=bounded_int(1, 100_000), default=1000, help="patients of the clinic (1,000)")
    p.add_argument("--days", type=bounded_int(1, 3650), default=90, help="days of 2 sessions a day (90)")
    p.add_argument("--queries", type=bounded_int(10, 100_000), default=200, help="overview queries timed (200)")
    p.add_argument("--templates", type=bounded_int(1, 9), default=3,
                   help="simulated patients whose sessions give the figures (3)")
    p.add_argument("--homes", type=bounded_int(1, 90), default=HOMES_AT_ONCE, help="homes syncing at once (20)")
    p.add_argument("--dsn", default=None, help="an administrator's connection string to a clinic database that "
                   "may be filled and emptied (default: a PostgreSQL started for the run)")
    p.add_argument("--ca", default=None, help="the CA certificate of --dsn's server")
    p.add_argument("--json", action="store_true", help="print the figures as one JSON object")


# --- templates: real sessions of simulated patients ------------------------------------------------------


def template_figures(workdir: Path, n: int, log=print) -> list[dict]:
    """Figures of ``n`` guided sessions of simulated patients (impairment spread over 0.2-0.8)."""
    from assessment.cli.session import run_session
    from assessment.clinic.sync import _summary_figures
    from assessment.protocols import load_protocol
    from assessment.storage import Database
    from assessment.summaries import session_summary

    impairments = np.linspace(0.2, 0.8, n) if n > 1 else np.array([0.5])
    out = []
    with Database.open(workdir / "templates.sqlite3") as db:
        for k, imp in enumerate(impairments):
            url = f"sim://?impairment={imp:.2f}&seed={7000 + k}&speed=max"
            run_session(db, f"Template {k}", load_protocol("fist_clench", 3), url, log=lambda _t: None)
            info = db.sessions()[-1]
            summary = session_summary(db, info)
            fig = _summary_figures(summary)
            out.append({"impairment": float(imp), **fig, "summary": summary.to_dict()})
            log(f"  template {k}: impairment {imp:.2f}, TAM {fig['mean_tam_percent']:.0f} % of norm, "
                f"success {fig['success_rate']}")
    return out


def _interp(templates: list[dict], key: str, impairment: np.ndarray) -> np.ndarray:
    pts = sorted((t["impairment"], t[key]) for t in templates if t[key] is not None)
    if not pts:
        return np.full(impairment.shape, np.nan)
    xs, ys = zip(*pts)
    return np.interp(impairment, xs, ys)


# --- the synthetic clinic --------------------------------------------------------------------------------


def fill_clinic(conn, templates: list[dict], n_patients: int, days: int, seed: int = 15) -> dict:
    """Patients, therapists (50 patients each) and ``n_patients * days * 2`` sessions, as the administrator
    (COPY: the table owner is not subject to the policies). Returns the therapists' logins and passwords."""
    from psycopg import sql

    from assessment.clinic import admin

    rng = np.random.default_rng(seed)
    now = time.time()
    pids = [str(uuid.uuid4()) for _ in range(n_patients)]
    with conn.cursor().copy("COPY clinic.patients (id, code, display_name) FROM STDIN") as cp:
        for i, pid in enumerate(pids):
            cp.write_row((pid, f"B{i:05d}", f"Bench Patient {i}"))
    therapists = {}
    for t in range(math.ceil(n_patients / THERAPIST_PATIENTS)):
        login = f"bench_t{t:03d}_{uuid.uuid4().hex[:6]}"
        therapists[login] = admin.add_therapist(conn, login, f"Bench Therapist {t}")
        with conn.cursor().copy("COPY clinic.assignments (therapist_role, patient_id) FROM STDIN") as cp:
            for pid in pids[t * THERAPIST_PATIENTS:(t + 1) * THERAPIST_PATIENTS]:
                cp.write_row((login, pid))
    everyone = f"bench_all_{uuid.uuid4().hex[:6]}"
    therapists[everyone] = admin.add_therapist(conn, everyone, "Bench Therapist (every patient)")
    with conn.cursor().copy("COPY clinic.assignments (therapist_role, patient_id) FROM STDIN") as cp:
        for pid in pids:
            cp.write_row((everyone, pid))

    cols = ("uuid", "patient_id", "protocol", "layout", "rate_hz", "glove_json", "joint_names", "started_utc",
            "ended_utc", "status", "summary", "mean_tam_percent", "mean_arom_rad", "success_rate", "quality_warnings",
            "n_repetitions", "n_metrics", "n_events", "n_angle_samples")
    copy_sql = sql.SQL("COPY clinic.sessions ({}) FROM STDIN").format(sql.SQL(", ").join(map(sql.Identifier, cols)))
    t_day = np.arange(days)
    for pid in pids:
        start_imp, gain = rng.uniform(0.3, 0.9), rng.uniform(0.0, 0.5)
        # Recovery over the days, not always: some patients stall or decline (the overview must flag them).
        drift = -gain if rng.random() < 0.8 else rng.uniform(0.0, 0.2)
        imp = np.clip(start_imp + drift * t_day / max(days, 1) + rng.normal(0, 0.03, days), 0.0, 1.0)
        imp = np.repeat(imp, 2)
        tam = _interp(templates, "mean_tam_percent", imp) + rng.normal(0, 2.0, imp.size)
        arom = _interp(templates, "mean_arom_rad", imp)
        succ = np.clip(_interp(templates, "success_rate", imp) + rng.normal(0, 0.05, imp.size), 0, 1)
        poor = rng.random(imp.size) < 0.05
        with conn.cursor().copy(copy_sql) as cp:
            for k in range(imp.size):
                day = days - 1 - k // 2
                t0 = now - day * 86400 - (10 if k % 2 == 0 else 4) * 3600 + rng.uniform(-1800, 1800)
                started = time.strftime("%Y-%m-%dT%H:%M:%S+00:00", time.gmtime(t0))
                ended = time.strftime("%Y-%m-%dT%H:%M:%S+00:00", time.gmtime(t0 + 300))
                summary = {"synthetic": True, "impairment": round(float(imp[k]), 3),
                           "mean_tam_percent_of_normal": float(tam[k]), "success_rate": float(succ[k])}
                cp.write_row((str(uuid.uuid4()), pid, "fist_clench", "reduced", 100.0, "{}", "{}", started, ended,
                              "complete", json.dumps(summary), float(tam[k]),
                              None if not np.isfinite(arom[k]) else float(arom[k]), float(succ[k]), int(poor[k]),
                              10, 40, 30, 30000))
    conn.execute("ANALYZE clinic.sessions")
    conn.execute("ANALYZE clinic.patients")
    conn.execute("ANALYZE clinic.assignments")
    return therapists


# --- measurements ---------------------------------------------------------------------------------------


def time_overview(dsn: str, n_queries: int, query: str | None = None) -> tuple[list[float], int]:
    """Seconds of each of ``n_queries`` overview queries on one connection, and the patients it returned
    (``query``: default :data:`assessment.clinic.overview.OVERVIEW_SQL`)."""
    import psycopg

    from assessment.clinic.overview import OVERVIEW_SQL, overview

    query = query or OVERVIEW_SQL

    times = []
    with psycopg.connect(dsn, autocommit=True) as conn:
        rows = overview(conn, query)  # warm the connection's plan and cache as a therapist's open view would
        for _ in range(n_queries):
            t0 = time.perf_counter()
            rows = overview(conn, query)
            times.append(time.perf_counter() - t0)
    return times, len(rows)


def p95(times: list[float]) -> float:
    return float(np.percentile(times, 95))


def make_home_db(db_path: Path, patient: str, *, sessions: int = 1, minutes: float = 10.0) -> int:
    """A home database with ``sessions`` sessions of ``minutes`` at 100 Hz each (angles with SDs, a repetition
    every 6 s with its metrics and cue event, TAM and AROM metrics); returns the patient's local id."""
    from assessment.storage import Database, SessionRecorder
    from glove.hand_model.joints import JOINT_NAMES
    from glove.hardware.device import GloveInfo
    from glove.hardware.layouts import layout_segments

    class Rep:
        def __init__(self, k):
            self.index, self.gesture, self.cue_s = k, "fist_clench", 6.0 * k
            self.onset_s, self.peak_s = 6.0 * k + 0.5, 6.0 * k + 1.5
            self.release_s, self.release_end_s = 6.0 * k + 3.0, 6.0 * k + 4.0
            self.success, self.outcome, self.failure_reason = True, "success", ""

        def metrics(self):
            return {"reaction_time_s": (0.5, "s"), "peak_speed_rad_s": (3.0, "rad/s"), "hold_s": (1.2, "s"),
                    "sparc": (-1.5, "1"), "individuation": (0.9, "1")}

    with Database.open(db_path) as db:
        pid = db.add_patient(patient)
        glove = GloveInfo("BENCH-reduced", "bench", "reduced", layout_segments("reduced"), 100.0)
        gid = db.register_glove(glove)
        n = int(minutes * 60 * 100)
        t = np.arange(n) / 100.0
        a = 0.7 * (1 - np.cos(2 * np.pi * t[:, None] / 6.0)) * np.linspace(0.5, 1.0, len(JOINT_NAMES))
        for _ in range(sessions):
            sid = db.start_session(pid, glove, "fist_clench", glove_id=gid)
            rec = SessionRecorder(db, sid)
            for k in range(0, n, 2500):  # as the pipeline hands them over, a few seconds at a time
                rec.add_angles(t[k:k + 2500], a[k:k + 2500], np.full_like(a[k:k + 2500], 0.05))
                rec.flush()
            for k in range(int(minutes * 10)):
                rid = db.add_repetition(sid, Rep(k))
                db.add_metric(sid, "recognition_confidence", 0.95, "1", subject="fist_clench", repetition_id=rid)
                rec.add_event(6.0 * k, "cue", {"text": "Make a fist", "index": k})
            for f in ("index", "middle", "ring", "little"):
                db.add_metric(sid, "tam_rad", 3.8, "rad", subject=f, sd=0.05, estimated=False)
            for j in JOINT_NAMES:
                db.add_metric(sid, "arom_rad", 1.2, "rad", subject=j, sd=0.05, estimated=False)
            rec.finish("complete")
    return pid


def _enrol(conn, code: str, name: str, address, db_path: Path, local_patient: str):
    from assessment.clinic import admin, credentials

    admin.add_patient(conn, code, name)
    cred = admin.enrol_home(conn, code, address).with_local_patient(local_patient)
    path = credentials.save(cred, credentials.credential_path(db_path))
    return cred, path


def time_upload(conn, address, workdir: Path, repeats: int = 5) -> list[float]:
    """Seconds of one sync pass that sends the 10-minute session (``repeats`` times, the server's copy
    removed in between)."""
    from assessment.clinic.sync import sync
    from assessment.storage import Database

    db_path = workdir / "long" / "home.sqlite3"
    db_path.parent.mkdir()
    make_home_db(db_path, "Long Session")
    cred, path = _enrol(conn, "LONG", "Long Session", address, db_path, "Long Session")
    times = []
    with Database.open(db_path) as db:
        for _ in range(repeats):
            t0 = time.perf_counter()
            result = sync(db, cred, path)
            times.append(time.perf_counter() - t0)
            if result.error or len(result.uploaded) != 1:
                raise RuntimeError(f"the upload failed: {result.error}")
            db.conn.execute("DELETE FROM sync_uploads")
            conn.execute("DELETE FROM clinic.sessions WHERE patient_id = %s", (cred.patient_id,))
    return times


def _home_pass(db_path: str, credential_file: str, sessions: int, go, results) -> None:
    """One home's sync pass in a process of its own (:func:`homes_at_once`): puts ``(seconds, error)`` on
    ``results``, the error None when all ``sessions`` went up."""
    try:
        from assessment.clinic import credentials
        from assessment.clinic.sync import sync
        from assessment.storage import Database

        cred = credentials.load(credential_file)
        with Database.open(db_path) as db:
            go.wait(timeout=300)
            t0 = time.perf_counter()
            result = sync(db, cred, credential_file)
            dt = time.perf_counter() - t0
        error = result.error or (None if len(result.uploaded) == sessions else
                                 f"{len(result.uploaded)} of {sessions} sessions sent")
        results.put((dt, error))
    except Exception as exc:  # noqa: BLE001 - every failure is a figure of this benchmark
        results.put((None, f"{type(exc).__name__}: {exc}"))


def homes_at_once(conn, address, workdir: Path, n_homes: int, sessions: int = 3) -> dict:
    """``n_homes`` homes start a sync pass together, each in a process of its own with its own login, patient and
    database (copies of one with ``sessions`` sessions of 60 s, given new session UUIDs); their errors, the
    slowest pass, and whether the server then holds each home's sessions exactly once."""
    from assessment.storage import Database

    template = workdir / "home-template.sqlite3"
    make_home_db(template, "Home Patient", sessions=sessions, minutes=1.0)
    homes = []
    for h in range(n_homes):
        db_path = workdir / f"home{h:02d}" / "home.sqlite3"
        db_path.parent.mkdir()
        shutil.copyfile(template, db_path)
        with Database.open(db_path) as db:
            with db.transaction() as c:
                for (sid,) in c.execute("SELECT id FROM sessions").fetchall():
                    c.execute("UPDATE sessions SET uuid = ? WHERE id = ?", (str(uuid.uuid4()), sid))
        cred, path = _enrol(conn, f"HOME{h:02d}", f"Home Patient {h}", address, db_path, "Home Patient")
        homes.append((db_path, cred, path))
    # Real processes, as 20 homes are 20 computers: each its own interpreter (no shared GIL), its own SQLite
    # and server connections; they open their databases, then start their passes together at a barrier.
    ctx = multiprocessing.get_context("spawn")
    go = ctx.Barrier(n_homes)
    results = ctx.Queue()
    procs = [ctx.Process(target=_home_pass, args=(str(db_path), str(path), sessions, go, results),
                         name=f"home{h:02d}") for h, (db_path, _cred, path) in enumerate(homes)]
    t0 = time.perf_counter()
    for p in procs:
        p.start()
    outcomes = [results.get(timeout=600) for _ in procs]
    for p in procs:
        p.join(60)
    wall = time.perf_counter() - t0
    errors = [e for _dt, e in outcomes if e] + [f"home process {p.name} ended with exit code {p.exitcode}"
                                                for p in procs if p.exitcode not in (0, None)]
    times = [dt for dt, _e in outcomes if dt is not None]
    on_server = conn.execute("SELECT count(*), count(DISTINCT uuid) FROM clinic.sessions s JOIN clinic.patients p "
                             "ON p.id = s.patient_id WHERE p.code LIKE %s", ("HOME%",)).fetchone()
    return {"homes": n_homes, "sessions_each": sessions, "errors": errors, "wall_s": wall,
            "slowest_pass_s": max(times) if times else None,
            "median_pass_s": statistics.median(times) if times else None,
            "sessions_on_server": int(on_server[0]), "distinct_on_server": int(on_server[1])}


# --- the command ----------------------------------------------------------------------------------------


def run(args: argparse.Namespace) -> int:
    """Print the figures (about two minutes for the full clinic on two cores)."""
    import signal
    import sys

    import psycopg

    from assessment.clinic import admin
    from assessment.clinic.connect import verified_dsn
    from assessment.clinic.local_server import LocalServer
    from assessment.clinic.overview import SESSIONS_OVERVIEW_SQL

    # A stopped benchmark still stops the server it started (the finally below).
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    log = (lambda *_a, **_k: None) if args.json else print
    workdir = Path(tempfile.mkdtemp(prefix="glove-rehab-bench-clinic-"))
    server = None
    try:
        if args.dsn:
            dsn = verified_dsn(args.dsn, args.ca)
            params = psycopg.conninfo.conninfo_to_dict(dsn)
            ca_file, host, port = params.get("sslrootcert"), params.get("host"), int(params.get("port") or 5432)
            where = f"{host}:{port}"
        else:
            server = LocalServer.create()  # its own folder: the server account must reach it
            server.start()
            with psycopg.connect(server.dsn(), autocommit=True) as c:
                c.execute("CREATE DATABASE bench_clinic")
            dsn = server.dsn(dbname="bench_clinic")
            ca_file, host, port = server.ca_file, "localhost", server.port
            where = f"PostgreSQL started for the run on 127.0.0.1:{port}"
        figures: dict = {"server": where, "patients": args.patients, "days": args.days}
        with psycopg.connect(dsn, autocommit=True) as conn:
            admin.init_clinic(conn)
            figures["server_version"] = conn.info.server_version
            address = admin.ServerAddress(host=str(host), port=port, dbname=conn.info.dbname,
                                          ca_pem=Path(ca_file).read_text())
            log(f"clinic server: {where}")
            log(f"templates: {args.templates} guided sessions of simulated patients")
            t0 = time.perf_counter()
            templates = template_figures(workdir, args.templates, log=log)
            figures["templates"] = [{k: v for k, v in t.items() if k != "summary"} for t in templates]
            log(f"  ({time.perf_counter() - t0:.0f} s)")
            t0 = time.perf_counter()
            therapists = fill_clinic(conn, templates, args.patients, args.days)
            n_sessions = conn.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0]
            figures["sessions"] = int(n_sessions)
            figures["fill_s"] = time.perf_counter() - t0
            log(f"synthetic clinic: {args.patients} patients, {n_sessions} sessions over {args.days} days, "
                f"{len(therapists) - 1} therapists of up to {THERAPIST_PATIENTS} patients "
                f"({figures['fill_s']:.0f} s to fill)")

            def login_dsn(login):
                return psycopg.conninfo.make_conninfo(dsn, user=login, password=therapists[login])

            first = next(iter(therapists))
            everyone = list(therapists)[-1]
            times, n_rows = time_overview(login_dsn(first), args.queries)
            figures["overview_p95_s"], figures["overview_median_s"] = p95(times), statistics.median(times)
            figures["overview_patients"] = n_rows
            log(f"overview, therapist of {n_rows} patients: p95 {1000 * p95(times):.1f} ms, median "
                f"{1000 * statistics.median(times):.1f} ms over {args.queries} queries (target p95 < "
                f"{1000 * TARGET_OVERVIEW_P95_S:.0f} ms)")
            times, n_rows = time_overview(login_dsn(everyone), max(10, args.queries // 4))
            figures["overview_all_p95_s"], figures["overview_all_patients"] = p95(times), n_rows
            log(f"overview, therapist of every patient ({n_rows}): p95 {1000 * p95(times):.1f} ms, median "
                f"{1000 * statistics.median(times):.1f} ms over {len(times)} queries (target p95 < "
                f"{1000 * TARGET_OVERVIEW_P95_S:.0f} ms)")
            # The reference query over every session of the window (what the overview read before the daily
            # aggregates), on the same login, for comparison.
            times, _ = time_overview(login_dsn(everyone), 10, SESSIONS_OVERVIEW_SQL)
            figures["overview_all_reference_p95_s"] = p95(times)
            log(f"  the same from every session of the window (reference query): p95 {1000 * p95(times):.1f} ms, "
                f"median {1000 * statistics.median(times):.1f} ms over {len(times)} queries")
            up = time_upload(conn, address, workdir)
            figures["upload_median_s"], figures["upload_max_s"] = statistics.median(up), max(up)
            log(f"upload of one 10-minute session (60,000 samples x 20 joints with SDs, summary, repetitions): "
                f"median {statistics.median(up):.2f} s, worst {max(up):.2f} s of {len(up)} (target < "
                f"{TARGET_UPLOAD_S:.0f} s)")
            together = homes_at_once(conn, address, workdir, args.homes)
            figures["homes_at_once"] = together
            log(f"{together['homes']} homes syncing at once ({together['sessions_each']} sessions of 60 s each): "
                f"{len(together['errors'])} errors, slowest pass {together['slowest_pass_s']:.2f} s, all done in "
                f"{together['wall_s']:.2f} s; server holds {together['sessions_on_server']} sessions "
                f"({together['distinct_on_server']} distinct, {together['homes'] * together['sessions_each']} sent)")
            for e in together["errors"][:5]:
                log(f"  error: {e}")
        ok = (max(figures["overview_p95_s"], figures["overview_all_p95_s"]) < TARGET_OVERVIEW_P95_S
              and figures["upload_max_s"] < TARGET_UPLOAD_S
              and not together["errors"]
              and together["sessions_on_server"] == together["distinct_on_server"] == args.homes * 3)
        figures["targets_met"] = ok
        if args.json:
            print(json.dumps(figures))
        else:
            print("targets: " + ("all met" if ok else "NOT all met"))
        return 0
    finally:
        if server is not None:
            server.destroy()
        shutil.rmtree(workdir, ignore_errors=True)
