"""The ``glove-rehab`` command: argparse subcommands, the GUI when none is given.

Each layer lists its commands (``glove.cli.COMMANDS``, ``assessment.cli.COMMANDS``) and benchmarks
(``glove.benchmarks.BENCHMARKS``, ``assessment.benchmarks.BENCHMARKS``, ``app.benchmarks.BENCHMARKS``) as
``name -> (module, one-line help)``; this module only collects them. A command's module (and whatever it
imports: numpy, scipy, numba, Qt) is loaded only when that command runs or shows its ``--help``: the parser of
every other command is a name and a line of help, so ``glove-rehab --version`` or ``history`` start at once.
Qt is imported on the GUI path alone, so headless commands work without a display.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from app.benchmarks import BENCHMARKS as APP_BENCHMARKS
from assessment.benchmarks import BENCHMARKS as ASSESSMENT_BENCHMARKS
from assessment.cli import COMMANDS as ASSESSMENT_COMMANDS
from assessment.translations import LANGUAGES
from glove.benchmarks import BENCHMARKS as GLOVE_BENCHMARKS
from glove.cli import COMMANDS as GLOVE_COMMANDS
from glove.version import __version__

COMMANDS: dict[str, tuple[str, str]] = {**GLOVE_COMMANDS, **ASSESSMENT_COMMANDS}
BENCHMARKS: dict[str, tuple[str, str]] = {**GLOVE_BENCHMARKS, **ASSESSMENT_BENCHMARKS, **APP_BENCHMARKS}
BENCH_HELP = "run a benchmark and print its figures"
_TOP_OPTIONS_WITH_VALUE = ("--db", "--language")


class _Parser(argparse.ArgumentParser):
    """argparse with a one-line refusal: a bad option is named in one line with its rule, not after a
    screenful of usage (subcommands inherit the class through ``add_subparsers``)."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {message} (see {self.prog} --help)\n")


def build_parser(argv: Sequence[str] | None = None, *, full: bool = False) -> argparse.ArgumentParser:
    """The command-line parser for ``argv``: complete for the command ``argv`` names (or for every command
    with ``full=True``), a name and its help for the others."""
    words = _positionals(sys.argv[1:] if argv is None else argv)
    chosen = words[0] if words else None
    parser = _Parser(
        prog="glove-rehab",
        description="Hand rehabilitation with an IMU data glove. With no command, opens the application.",
    )
    parser.add_argument("--version", action="version", version=f"glove-rehab {__version__}")
    parser.add_argument("--db", default=None, help="session database for the window (default: $GLOVE_REHAB_DB or "
                        "the user's data directory)")
    parser.add_argument("--language", default=None, choices=tuple(LANGUAGES),
                        help="language of the window for this run (default: the one chosen in the "
                        "window, else the system's)")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module, help_text) in COMMANDS.items():
        _add_command(sub, name, module, help_text, load=full or name == chosen)
    bench = sub.add_parser("bench", help=BENCH_HELP)
    if full or chosen == "bench":
        bench_sub = bench.add_subparsers(dest="benchmark", metavar="NAME", required=True)
        which = words[1] if len(words) > 1 else None
        for name, (module, help_text) in BENCHMARKS.items():
            _add_command(bench_sub, name, module, help_text, load=full or name == which)
    return parser


def _add_command(sub: argparse._SubParsersAction, name: str, module: str, help_text: str, load: bool) -> None:
    p = sub.add_parser(name, help=help_text, description=help_text)
    if load:
        mod = importlib.import_module(module)
        mod.add_arguments(p)
        p.set_defaults(func=mod.run)


def _positionals(argv: Sequence[str]) -> list[str]:
    """The words of ``argv`` that are not options: the command, then (for ``bench``) the benchmark."""
    words, skip = [], False
    for word in argv:
        if skip:
            skip = False
        elif word in _TOP_OPTIONS_WITH_VALUE and not words:
            skip = True
        elif not word.startswith("-"):
            words.append(word)
            if len(words) == 2:
                break
    return words


def main(argv: list[str] | None = None) -> int:
    """Run the command line; returns the process exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if args.command is None:
        return _open_gui(args)
    if args.command == "clinic" and args.action is None:
        return _open_clinic_view(args)
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


def _open_gui(args: argparse.Namespace) -> int:
    # Qt is imported here only, so the headless commands never load it.
    from app.gui import run

    return run(db_path=args.db, language=args.language)


def _open_clinic_view(args: argparse.Namespace) -> int:
    if not args.view_dsn:
        print("glove-rehab clinic: give the therapist's connection with --dsn or $GLOVE_REHAB_CLINIC_DSN",
              file=sys.stderr)
        return 2
    from app.gui import run_clinic_view

    return run_clinic_view(args.view_dsn, args.view_ca, args.language)


if __name__ == "__main__":
    sys.exit(main())
