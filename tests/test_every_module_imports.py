"""Every module of the three packages imports (issue 12).

The packages re-export lazily and most commands import what they use when they run, so a stale import left by a
move (``from glove.hand import ...`` after ``glove.hand`` became ``glove.hand_model``) fails only when that one
code path runs: no other test need reach it. This walks every module of ``glove``, ``assessment`` and ``app``
and imports it, in a fresh interpreter started from the checkout (so an editable install that points at another
copy of the packages cannot hide a stale name).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("glove", "assessment", "app")

# Imports each module found under the packages (``__main__`` modules run a program, so they are left out) and
# prints, as JSON, the package each was found in and every module that failed with its exception.
_IMPORT_ALL = f"""
import importlib, json, pkgutil, sys
failed, counted, origins = {{}}, 0, {{}}
for name in {PACKAGES!r}:
    package = importlib.import_module(name)
    origins[name] = list(package.__path__)
    for info in pkgutil.walk_packages(package.__path__, name + "."):
        if info.name.rsplit(".", 1)[-1] == "__main__":
            continue
        counted += 1
        try:
            importlib.import_module(info.name)
        except Exception as exc:
            failed[info.name] = repr(exc)
print(json.dumps({{"failed": failed, "counted": counted, "origins": origins}}))
"""


def test_every_module_of_the_packages_imports_from_this_checkout():
    out = subprocess.run(
        [sys.executable, "-c", _IMPORT_ALL], cwd=ROOT, capture_output=True, text=True, check=True,
        env={**os.environ, "QT_QPA_PLATFORM": "offscreen"},
    )
    result = json.loads(out.stdout.splitlines()[-1])
    for name, paths in result["origins"].items():
        assert paths == [str(ROOT / name)], f"{name} imported from {paths}, not from this checkout"
    assert result["counted"] > 200  # the walk found the packages' modules, not an empty folder
    assert result["failed"] == {}
