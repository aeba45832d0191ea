"""Both command lines end to end, as a user runs them: help, demos, JSON, bad input."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
FPGROUPS_COMMANDS = ["convert", "demo", "dehn-check", "dehn-sweep", "equal", "identify",
                     "invariants", "kb", "simplify"]


def run(*args, check_rc: int | None = 0):
    env = {**os.environ, "PYTHONWARNINGS": "ignore"}
    p = subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True,
                       text=True, timeout=120, env=env)
    if check_rc is not None:
        assert p.returncode == check_rc, (p.returncode, p.stdout[-2000:], p.stderr[-2000:])
    return p


@pytest.mark.parametrize("module", ["fpgroups", "planning"])
def test_top_level_help_lists_commands_with_examples(module):
    out = run(module, "--help").stdout
    assert "examples:" in out and "--json" in out
    names = FPGROUPS_COMMANDS if module == "fpgroups" else ["demo", "batch"]
    for name in names:
        assert name in out


@pytest.mark.parametrize("command", FPGROUPS_COMMANDS)
def test_every_fpgroups_command_explains_itself(command):
    out = run("fpgroups", command, "--help").stdout
    assert "example: fpgroups " + command in out and "--json" in out


@pytest.mark.parametrize("command", ["demo", "batch"])
def test_every_planning_command_explains_itself(command):
    out = run("planning", command, "--help").stdout
    assert "example:" in out and "--json" in out


def test_fpgroups_demo_and_json_outputs():
    assert "GAP:" in run("fpgroups", "demo").stdout
    r = json.loads(run("fpgroups", "identify", "robots3", "--json").stdout)
    assert r["recognized"] and r["name"] == "Z x F2"
    inv = json.loads(run("fpgroups", "invariants", "<x, y | x y x = y x y>", "--groups",
                         "S3", "--json").stdout)
    assert inv["abelian_invariants"] == [0] and inv["alexander"] == "t**2 - t + 1"
    sweep = json.loads(run("fpgroups", "dehn-sweep", "robots3", "surface2", "--processes",
                           "1", "--max-length", "8", "--json").stdout)
    assert [r["complete"] for r in sweep["results"]] == [False, True]
    kb = json.loads(run("fpgroups", "kb", "ZxF2", "--word", "a A", "--json").stdout)
    assert kb["confluent"] is True and kb["normal_forms"] == {"a A": "1"}


def test_snappy_text_is_accepted_where_presentations_are(tmp_path):
    snappy = "Generators:\n   a,b\nRelators:\n   aaabABBAb\n"
    inv = json.loads(run("fpgroups", "invariants", snappy, "--groups", "", "--json").stdout)
    assert inv["alexander"] == "t**2 - 3*t + 1"
    f = tmp_path / "m004.txt"
    f.write_text(snappy)
    assert run("fpgroups", "convert", f"@{f}").stdout.strip() == "<a, b | a^3 b a^-1 b^-2 a^-1 b>"


@pytest.mark.parametrize("fmt", ["gap", "snappy", "text"])
def test_convert_round_trips_through_every_readable_format(fmt):
    out = run("fpgroups", "convert", "robots3", "--to", fmt).stdout
    back = run("fpgroups", "convert", out).stdout.strip()
    assert back == run("fpgroups", "convert", "robots3").stdout.strip()


def test_planning_demo_json_picture_and_quiet_stderr(tmp_path):
    p = run("planning", "demo", "planar", "--k", "3", "--json")
    data = json.loads(p.stdout)
    costs = [c["cost"] for c in data["classes"]]
    assert len(costs) == 3 and costs == sorted(costs) and round(costs[0], 6) == 145.0
    assert p.stderr == ""                     # no progress bar when not on a terminal
    png = tmp_path / "planar.png"
    out = run("planning", "demo", "planar", "--k", "2", "--plot", str(png)).stdout
    assert "cost 145.000" in out and png.read_bytes()[:4] == b"\x89PNG"


def test_planning_batch_json():
    data = json.loads(run("planning", "batch", "planar", "--queries", "3", "--k", "2",
                          "--processes", "1", "--json").stdout)
    assert len(data["queries"]) == 3
    assert all(len(q["costs"]) == 2 and q["costs"] == sorted(q["costs"])
               for q in data["queries"])


@pytest.mark.parametrize("args, needle", [
    (("fpgroups", "identify", "<a, b | c>"), "unknown generator 'c'"),
    (("fpgroups", "dehn-check", "nosuch"), "no example named 'nosuch'"),
    (("fpgroups", "invariants", "<a, b | a^>"), "error"),
    (("fpgroups", "invariants", "@/no/such/file"), "cannot read"),
    (("fpgroups", "dehn-sweep"), "give presentations"),
    (("fpgroups", "dehn-check", "Z2", "--max-length", "0"), "must be positive"),
    (("planning", "demo", "planar", "--k", "0"), "--k must be a positive"),
    (("planning", "batch", "planar", "--queries", "0"), "must be positive"),
])
def test_bad_input_gives_one_line_and_exit_2(args, needle):
    p = run(*args, check_rc=2)
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in p.stderr, p.stderr


@pytest.mark.parametrize("args", [("fpgroups", "bogus"), ("planning", "demo", "nowhere"),
                                  ("planning",), ("fpgroups", "identify")])
def test_usage_errors_exit_2_without_traceback(args):
    p = run(*args, check_rc=2)
    assert "Traceback" not in p.stderr and ("usage:" in p.stderr or "usage:" in p.stdout)


def test_console_scripts_are_installed():
    bindir = Path(sys.executable).parent
    for script in ("fpgroups", "hplan"):
        exe = bindir / script
        assert exe.exists(), f"{exe} not installed: install the project as the README says"
        p = subprocess.run([str(exe), "--help"], capture_output=True, text=True, timeout=60)
        assert p.returncode == 0 and "examples:" in p.stdout


def test_readme_commands_are_the_ones_ci_runs():
    readme = (ROOT / "README.md").read_text().splitlines()
    block = readme[readme.index("```sh") + 1:readme.index("```sh") + 3]
    assert block[0].startswith("python3 run.py demo") and block[1].startswith("python3 run.py test")
    ci = (ROOT / ".ci" / "run").read_text().strip().splitlines()[-1]
    assert ci.startswith("python3 run.py test")
    run_py = (ROOT / "run.py").read_text()
    assert '"-m", "planning", "demo"' in run_py
    assert 'DEMO_DEFAULT = ["planar", "--plot", ' in run_py


def test_progress_bar_shows_on_a_terminal_only():
    import fcntl
    import pty
    import struct
    import termios
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))  # 24 x 100
    cmd = [sys.executable, "-m", "planning", "batch", "planar", "--queries", "6", "--k", "2",
           "--processes", "1"]
    p = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=slave)
    os.close(slave)
    chunks = []
    while True:
        try:
            chunk = os.read(master, 4096)
        except OSError:        # EIO once the child has closed the terminal
            break
        if not chunk:
            break
        chunks.append(chunk)
    os.close(master)
    out = p.stdout.read()
    assert p.wait(timeout=60) == 0 and b"6 queries" in out
    assert b"queries:" in b"".join(chunks)       # tqdm's "queries: 100%|..." on the tty
