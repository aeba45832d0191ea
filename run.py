#!/usr/bin/env python3
"""The README's two commands: ``python3 run.py demo`` and ``python3 run.py test``.

Each creates ``.venv`` beside this file if it is missing, installs the project with its
``test`` and ``plot`` extras when ``pyproject.toml`` changed since the last install, and
then runs the demo or the whole test suite (extra arguments go to the demo or to pytest).
The demo is ``python -m planning demo planar --plot demo-planar.png``: the paper's Figure 4,
five homotopy classes printed and drawn; ``python3 run.py demo tori --plot t.png`` runs
another scenario. The tests include the doctests, the notebooks and the benchmarks (once).
Needs only Python 3.10+ and access to the package registry.

    python3 run.py demo [SCENARIO ...]   the demo (default: Figure 4)
    python3 run.py test [--thorough] [PYTEST ARGS ...]
                                         the suite; --thorough runs hypothesis's
                                         'thorough' profile (1000 fresh random examples
                                         per property instead of 60 derandomized ones)
    python3 run.py lint                  ruff check and mypy (as CI runs them)
"""

from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parent
VENV = ROOT / ".venv"
BIN = VENV / ("Scripts" if os.name == "nt" else "bin")
PY = BIN / ("python.exe" if os.name == "nt" else "python")
STAMP = VENV / ".fpgroups-install-stamp"
#: the README's first command: Figure 4 of the paper, classes printed, picture written
DEMO_DEFAULT = ["planar", "--plot", "demo-planar.png"]


def _say(msg: str) -> None:
    print(f"[run.py] {msg}", file=sys.stderr, flush=True)


def ensure_env() -> None:
    """Create the virtual environment and install the project into it if needed."""
    if sys.version_info < (3, 10):  # noqa: UP036 (run by any python3, before the venv)
        sys.exit(f"run.py: Python 3.10 or newer is needed (this is {sys.version.split()[0]})")
    if not PY.exists():
        _say(f"creating virtual environment {VENV}")
        venv.EnvBuilder(with_pip=True, clear=True).create(VENV)
    digest = hashlib.sha256((ROOT / "pyproject.toml").read_bytes()).hexdigest()
    if STAMP.exists() and STAMP.read_text() == digest:
        return
    _say("installing fpgroups with extras [test,plot] (editable)")
    subprocess.run([str(PY), "-m", "pip", "install", "--quiet", "--upgrade", "pip"], check=True)
    subprocess.run([str(PY), "-m", "pip", "install", "--quiet", "-e", f"{ROOT}[test,plot]"],
                   check=True)
    STAMP.write_text(digest)


def main(argv: list[str]) -> int:
    if not argv or argv[0] not in ("demo", "test", "setup", "lint"):
        print(__doc__)
        return 2
    ensure_env()
    command, rest = argv[0], argv[1:]
    if command == "setup":
        return 0
    if command == "demo":
        args = rest or DEMO_DEFAULT
        return subprocess.run([str(PY), "-m", "planning", "demo", *args], cwd=ROOT).returncode
    if command == "lint":
        code = subprocess.run([str(PY), "-m", "ruff", "check", "."], cwd=ROOT).returncode
        if code == 0:
            code = subprocess.run([str(PY), "-m", "mypy", "fpgroups"], cwd=ROOT).returncode
        return code
    env = dict(os.environ)
    if "--thorough" in rest:
        rest = [a for a in rest if a != "--thorough"]
        env["HYPOTHESIS_PROFILE"] = "thorough"
    code = subprocess.run([str(PY), "-m", "pytest", "--nbmake", *rest], cwd=ROOT,
                          env=env).returncode
    if code == 5:  # pytest: no tests collected
        _say("pytest collected no tests: treating that as a failure")
        return 1
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
