# PyInstaller spec: a one-folder build of Glove Rehab (`make package` -> dist/glove-rehab/glove-rehab).
# Build on the platform you ship for (PyInstaller does not cross-compile); see README.md, "Packaging".
import sys
from pathlib import Path

from PyInstaller.utils.hooks import collect_submodules

ROOT = Path(SPECPATH).resolve().parent  # noqa: F821 (SPECPATH is defined by PyInstaller)

# Subcommands and benchmarks are imported by name (importlib), which PyInstaller cannot see: list them all.
hidden = collect_submodules("app") + collect_submodules("glove") + collect_submodules("assessment")
# psycopg loads its libpq wrapper by name: psycopg_binary, the compiled one with its own libpq (named, not
# collected: it refuses to be imported before psycopg).
hidden += collect_submodules("psycopg") + ["psycopg_binary", "psycopg_binary.pq", "psycopg_binary._psycopg",
                                           "psycopg_binary.version"]

# Spoken cues: app.speech imports QtTextToSpeech where it is installed (the `speech` extra, for Windows and
# macOS builds); PyInstaller's PySide6 hooks then bring its engines. Linux builds speak with the system's espeak-ng.
a = Analysis(  # noqa: F821
    [str(ROOT / "packaging" / "entry.py")],
    pathex=[str(ROOT)],
    datas=[(str(ROOT / "resources"), "resources")],
    hiddenimports=hidden,
    excludes=["tkinter", "IPython", "pytest", "hypothesis"],
    noarchive=False,
)
pyz = PYZ(a.pure)  # noqa: F821
icon = {
    "win32": ROOT / "packaging" / "windows" / "glove-rehab.ico",
    "darwin": ROOT / "packaging" / "macos" / "glove-rehab.icns",
}.get(sys.platform)
exe = EXE(  # noqa: F821
    pyz,
    a.scripts,
    [],
    exclude_binaries=True,
    name="glove-rehab",
    console=True,  # the headless commands print to the terminal; the GUI opens its own window
    icon=str(icon) if icon and icon.exists() else None,
)
coll = COLLECT(exe, a.binaries, a.datas, name="glove-rehab")  # noqa: F821
if sys.platform == "darwin":
    app = BUNDLE(coll, name="Glove Rehab.app", icon=str(icon) if icon and icon.exists() else None,  # noqa: F821
                 bundle_identifier="org.glove-rehab.app")
