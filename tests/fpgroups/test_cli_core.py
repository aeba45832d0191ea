"""Command line end to end: help, demo, JSON output, exit codes on bad input."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

import fpgroups as fg
from fpgroups.cli import main


def run(*args):
    return subprocess.run([sys.executable, "-m", "fpgroups", *args], capture_output=True,
                          text=True, timeout=120)


def test_help_lists_demo():
    out = run("--help")
    assert out.returncode == 0
    assert "demo" in out.stdout and "example" in out.stdout


def test_demo_default():
    out = run("demo")
    assert out.returncode == 0, out.stderr
    assert fg.examples.ROBOTS3 in out.stdout
    assert "FreeGroup(" in out.stdout
    assert "28 relators" in out.stdout


def test_demo_json():
    data = json.loads(run("demo", "--json", "--word", "a b").stdout)
    assert data["word"] == "a b" and data["inverse"] == "b^-1 a^-1"
    assert len(data["symmetrized_relators"]) == 28


def test_bad_input_one_line_exit_2(capsys):
    assert main(["demo", "--presentation", "<a, b | a c>"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown generator 'c'" in err[0]


def test_no_command_prints_help(capsys):
    assert main([]) == 2
    assert "usage" in capsys.readouterr().out


@pytest.mark.parametrize("argv, match", [
    (["kb", "robots3", "--budget", "nan"], "budget"),
    (["kb", "robots3", "--budget", "-1"], "budget"),
    (["identify", "robots3", "--depth", "-1"], "depth"),
    (["invariants", "trefoil", "--meridians", "0,-1"], "meridians"),
])
def test_bad_numbers_on_the_command_line_exit_2_naming_the_argument(argv, match, capsys):
    # issue 13 item 13: these were silently accepted (exit 0)
    assert main(argv) == 2
    assert match in capsys.readouterr().err
