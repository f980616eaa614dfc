"""The fault probe: the program driven by a user and a hostile file, and what it says back.

``glove-rehab bench faults`` runs the real command line (one process per case, as a user would) on a
catalogue of bad input: numeric options out of range (NaN, infinity, negative, huge) for every command that
takes them, files that are not what they claim (garbage, empty, truncated, JSON of the wrong kind, NaN
values, a text file or a folder given as a database, a read-only database, a database with a damaged page,
an empty recording), and checks each case the way issue 14 asks:

- the command ends with a non-zero exit (a refused case) or with the documented, bounded success;
- no traceback anywhere in its output, and the last line it prints explains the problem (one line);
- no file it had no business changing changed: content (SHA-256) and mode of every input file, before and
  after (a read-only command given a new path creates nothing there).

It prints one line per case and the counts: cases, refused, tracebacks (the target is 0), unchanged files.
The kill -9 half of the probe is ``glove-rehab bench kill``; the full-disk cases need a tmpfs mount and are
tests (tests/assessment/test_storage_faults.py).
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sqlite3
import stat
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

_TIMEOUT_S = 120.0  # a case still running then counts as "ran silently" (a failure)


@dataclass
class Case:
    """One probe case: the arguments after ``glove-rehab``, the files it must not change, the outcome wanted."""

    name: str
    argv: list[str]
    protected: list[Path] = field(default_factory=list)
    must_not_exist: list[Path] = field(default_factory=list)
    success_ok: bool = False  # a documented, bounded success is acceptable


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--only", default="", help="run only the cases whose name contains this text")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")


def _fingerprint(path: Path) -> tuple[str, int] | None:
    if not path.exists():
        return None
    if path.is_dir():
        return ("<dir>", stat.S_IMODE(path.stat().st_mode))
    return (hashlib.sha256(path.read_bytes()).hexdigest(), stat.S_IMODE(path.stat().st_mode))


def _run(argv: list[str], cwd: Path) -> subprocess.CompletedProcess:
    try:
        return subprocess.run([sys.executable, "-m", "app.cli", *argv], cwd=cwd, capture_output=True, text=True,
                              timeout=_TIMEOUT_S, env=dict(os.environ, GLOVE_REHAB_DB=str(cwd / "default.sqlite3")))
    except subprocess.TimeoutExpired as exc:
        return subprocess.CompletedProcess(exc.cmd, returncode=-999, stdout=str(exc.stdout or ""),
                                           stderr=f"still running after {_TIMEOUT_S:.0f} s")


def _last_line(text: str) -> str:
    lines = [ln for ln in text.strip().splitlines() if ln.strip()]
    return lines[-1].strip() if lines else ""


# --- the files the cases use ----------------------------------------------------------------------------

def _make_files(d: Path) -> dict[str, Path]:
    """A good recording, a good database, and every kind of bad file."""
    files = {}
    good = d / "good.npz"
    subprocess.run([sys.executable, "-m", "app.cli", "simulate", "--motion", "fist_clench", "--reps", "1",
                    "--out", str(good)], cwd=d, check=True, capture_output=True)
    files["good"] = good
    garbage = d / "garbage.npz"
    garbage.write_bytes(os.urandom(4096))
    files["garbage"] = garbage
    empty = d / "empty.npz"
    empty.write_bytes(b"")
    files["empty"] = empty
    truncated = d / "truncated.npz"
    truncated.write_bytes(good.read_bytes()[: good.stat().st_size // 2])
    files["truncated"] = truncated
    text = d / "notes.txt"
    text.write_text("not a database\n")
    os.chmod(text, 0o644)
    files["text"] = text
    latin = d / "latin1.json"
    latin.write_bytes("{\"calibration\": \"caf\u00e9\"}".encode("latin-1") + b"\x84\x85")
    files["latin1"] = latin
    wrong_json = d / "wrong.json"
    wrong_json.write_text("{}")
    files["wrong_json"] = wrong_json
    db = d / "good.sqlite3"
    subprocess.run([sys.executable, "-m", "app.cli", "session", "--headless", "--patient", "Probe", "--protocol",
                    "fist_clench", "--reps", "1", "--db", str(db), "--source", "sim://?speed=max"],
                   cwd=d, check=True, capture_output=True)
    files["db"] = db
    readonly = d / "readonly.sqlite3"
    readonly.write_bytes(db.read_bytes())
    os.chmod(readonly, 0o444)
    files["readonly_db"] = readonly
    damaged = d / "damaged.sqlite3"
    damaged.write_bytes(db.read_bytes())
    _damage_one_page(damaged)
    files["damaged_db"] = damaged
    folder = d / "a_folder"
    folder.mkdir()
    files["folder"] = folder
    return files


def _damage_one_page(path: Path) -> None:
    """Overwrite the middle of one table page (not the header, not page 1) with garbage, as a bad sector would."""
    conn = sqlite3.connect(path)
    try:
        page_size = conn.execute("PRAGMA page_size").fetchone()[0]
        root = conn.execute("SELECT rootpage FROM sqlite_master WHERE name = 'frame_batches'").fetchone()[0]
    finally:
        conn.close()
    with open(path, "r+b") as f:
        f.seek((root - 1) * page_size + 8)
        f.write(os.urandom(page_size - 16))


def _cases(d: Path, f: dict[str, Path]) -> list[Case]:
    out = d / "out"
    cases: list[Case] = []
    bad_numbers = ("nan", "inf", "-inf", "-1", "1e20", "abc")
    for v in bad_numbers + ("0",):
        cases.append(Case(f"record --seconds {v}", ["record", "--source", "sim://", "--seconds", v, "--out",
                                                     str(out / f"rec_{v}.npz")], must_not_exist=[out / f"rec_{v}.npz"]))
    for v in bad_numbers + ("1000000", "0"):
        cases.append(Case(f"session --reps {v}", ["session", "--headless", "--patient", "P", "--protocol",
                                                   "fist_clench", "--reps", v, "--db", str(f["db"]), "--source",
                                                   "sim://?speed=max"], protected=[f["db"]]))
    for opt in ("--reps", "--rate-hz", "--seed", "--impairment", "--hand-length-mm", "--phone-cm",
                "--frame-drop-rate"):
        for v in ("nan", "inf", "-1", "1e20"):
            target = out / f"sim{opt}{v}.npz"
            cases.append(Case(f"simulate {opt} {v}", ["simulate", "--motion", "fist_clench", opt, v, "--out",
                                                       str(target)], must_not_exist=[target]))
    for v in ("nan", "inf", "-5", "1e20"):
        cases.append(Case(f"session --hand-length-mm {v}", ["session", "--headless", "--patient", "P", "--protocol",
                                                             "fist_clench", "--hand-length-mm", v, "--db",
                                                             str(f["db"]), "--source", "sim://?speed=max"],
                          protected=[f["db"]]))
    for kind in ("garbage", "empty", "truncated", "text", "folder"):
        cases.append(Case(f"reconstruct a {kind} recording", ["reconstruct", "--in", str(f[kind]), "--out",
                                                               str(out / f"angles_{kind}.npz")],
                          protected=[f[kind]], must_not_exist=[out / f"angles_{kind}.npz"]))
        cases.append(Case(f"calibrate a {kind} recording", ["calibrate", "--in", str(f[kind]), "--out",
                                                             str(out / f"cal_{kind}.json")],
                          protected=[f[kind]], must_not_exist=[out / f"cal_{kind}.json"]))
        cases.append(Case(f"record replay:// of a {kind} recording", ["record", "--source", f"replay://{f[kind]}",
                                                                       "--seconds", "1", "--out",
                                                                       str(out / f"replay_{kind}.npz")],
                          protected=[f[kind]], must_not_exist=[out / f"replay_{kind}.npz"]))
    for kind in ("latin1", "wrong_json", "garbage", "text"):
        cases.append(Case(f"reconstruct with a {kind} calibration", ["reconstruct", "--in", str(f["good"]),
                                                                      "--calibration", str(f[kind]), "--out",
                                                                      str(out / f"with_{kind}.npz")],
                          protected=[f[kind], f["good"]], must_not_exist=[out / f"with_{kind}.npz"]))
    for kind in ("text", "folder", "garbage", "damaged_db"):
        for command in (["history", "--patient", "Probe"], ["report", "--patient", "Probe", "--out",
                                                             str(out / f"report_{kind}.pdf")],
                        ["session", "--headless", "--patient", "Probe", "--protocol", "fist_clench", "--reps", "1",
                         "--source", "sim://?speed=max"]):
            cases.append(Case(f"{command[0]} --db a {kind}", [*command, "--db", str(f[kind])], protected=[f[kind]],
                              must_not_exist=[out / f"report_{kind}.pdf"]))
    cases.append(Case("history --db a read-only database", ["history", "--patient", "Probe", "--db",
                                                            str(f["readonly_db"])], protected=[f["readonly_db"]],
                      success_ok=True))
    cases.append(Case("session --db a read-only database", ["session", "--headless", "--patient", "Probe",
                                                            "--protocol", "fist_clench", "--reps", "1", "--db",
                                                            str(f["readonly_db"]), "--source", "sim://?speed=max"],
                      protected=[f["readonly_db"]]))
    for command in (["history", "--patient", "Probe"], ["report", "--patient", "Probe", "--out",
                                                         str(out / "report_new.pdf")]):
        new = d / "new_folder" / f"{command[0]}.sqlite3"
        cases.append(Case(f"{command[0]} --db a new path", [*command, "--db", str(new)],
                          must_not_exist=[new, d / "new_folder"]))
    cases.append(Case("recover a damaged database", ["recover", "--db", str(f["damaged_db"]), "--out",
                                                     str(out / "recovered.sqlite3")], protected=[f["damaged_db"]],
                      success_ok=True))
    cases.append(Case("record from a serial port that does not exist", ["record", "--source",
                                                                        "serial:///dev/does-not-exist", "--seconds",
                                                                        "1", "--out", str(out / "serial.npz")],
                      must_not_exist=[out / "serial.npz"]))
    cases.append(Case("session from an unknown source scheme", ["session", "--headless", "--patient", "Probe",
                                                                "--protocol", "fist_clench", "--db", str(f["db"]),
                                                                "--source", "ftp://glove"], protected=[f["db"]]))
    cases.append(Case("session with an unknown protocol", ["session", "--headless", "--patient", "Probe",
                                                           "--protocol", "juggling", "--db", str(f["db"]), "--source",
                                                           "sim://"], protected=[f["db"]]))
    cases.append(Case("sim:// with an unknown option", ["record", "--source", "sim://?volume=11", "--seconds", "1",
                                                        "--out", str(out / "volume.npz")],
                      must_not_exist=[out / "volume.npz"]))
    return cases


def run_case(case: Case, cwd: Path) -> dict:
    before = {str(p): _fingerprint(p) for p in case.protected}
    proc = _run(case.argv, cwd)
    text = proc.stdout + proc.stderr
    changed = [p for p in before if _fingerprint(Path(p)) != before[p]]
    created = [str(p) for p in case.must_not_exist if p.exists()]
    traceback = "Traceback (most recent call last)" in text
    last = _last_line(proc.stderr) or _last_line(proc.stdout)
    refused = proc.returncode not in (0, -999)
    ok = (not traceback and not changed and not created and proc.returncode != -999
          and (refused or case.success_ok) and bool(last))
    return {"case": case.name, "exit": proc.returncode, "ok": ok, "traceback": traceback, "changed": changed,
            "created": created, "said": last[:200]}


def run_probe(only: str = "") -> dict:
    results = []
    with tempfile.TemporaryDirectory(prefix="glove-rehab-faults-") as tmp:
        d = Path(tmp)
        (d / "out").mkdir()
        files = _make_files(d)
        for case in _cases(d, files):
            if only and only not in case.name:
                continue
            r = run_case(case, d)
            results.append(r)
            print(f"  {'ok  ' if r['ok'] else 'FAIL'} {r['case']:<48} exit {r['exit']:>4}: {r['said']}",
                  file=sys.stderr, flush=True)
    return {"cases": len(results), "ok": sum(r["ok"] for r in results),
            "refused": sum(r["exit"] not in (0, -999) for r in results),
            "tracebacks": sum(r["traceback"] for r in results),
            "files_changed": sum(bool(r["changed"]) for r in results),
            "files_created": sum(bool(r["created"]) for r in results),
            "still_running": sum(r["exit"] == -999 for r in results), "results": results}


def run(args: argparse.Namespace) -> int:
    res = run_probe(args.only)
    if args.json:
        print(json.dumps(res))
        return 0
    print(f"fault probe: {res['cases']} cases, {res['ok']} as they should be; refused {res['refused']}, "
          f"tracebacks {res['tracebacks']}, files changed {res['files_changed']}, files created "
          f"{res['files_created']}, still running after {_TIMEOUT_S:.0f} s {res['still_running']}")
    for r in res["results"]:
        if not r["ok"]:
            print(f"  FAIL {r['case']}: exit {r['exit']}, {r['said']}"
                  f"{', changed ' + ', '.join(r['changed']) if r['changed'] else ''}"
                  f"{', created ' + ', '.join(r['created']) if r['created'] else ''}")
    return 0

