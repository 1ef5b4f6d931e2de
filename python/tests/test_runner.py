"""Tests of houle_tools/runner.py: check_case() reads `houle check --json` (the figures the MPI
comparisons and benchmarks need, the text report's), a refused case is a CaseRefused naming the
key; run_quiet() and run_logged() stop on an unexpected exit code with the command and its
output (run_logged: the log starts with the command line).

    /usr/bin/python3 -m pytest python/tests/test_runner.py [--houle build/houle]
"""
import math
import subprocess

import pytest

from houle_tools import ROOT
from houle_tools.runner import CaseRefused, check_case, run_logged, run_quiet

CASE = ROOT / "cases" / "dam_break_2d.toml"


def test_check_case_reads_the_json_report(houle):
    c = check_case(houle, CASE, ["--set", "simulation.dx=0.02"])
    assert c["format"] == 1 and c["valid"] is True and c["dimension"] == 2
    assert c["dx"] == 0.02
    assert c["fluid_particles"] > 0 and c["initial_dt"] > 0
    assert c["steps"] == math.ceil(c["t_end"] / c["initial_dt"])
    text = subprocess.run([houle, "check", str(CASE), "--set", "simulation.dx=0.02"],
                          capture_output=True, text=True, check=True).stdout
    assert f"initial dt = {c['initial_dt']:.3e} s" in text
    assert f"fluid particles   {c['fluid_particles']}\n" in text


def test_check_case_refused(houle):
    with pytest.raises(CaseRefused) as e:
        check_case(houle, CASE, ["--set", "simulation.t_ned=1"])
    assert e.value.code == 2
    assert "t_ned" in e.value.message


def test_run_quiet():
    assert run_quiet(["true"]).returncode == 0
    assert run_quiet(["false"], expect=1).returncode == 1
    with pytest.raises(SystemExit, match="exit code 1, expected 0"):
        run_quiet(["sh", "-c", "echo said; exit 1"])


def test_run_logged(tmp_path):
    log = tmp_path / "a.log"
    assert run_logged(["sh", "-c", "echo out; echo err >&2"], log) == 0
    assert log.read_text() == "$ sh -c echo out; echo err >&2\nout\nerr\n"
    assert run_logged(["sh", "-c", "exit 3"], log, stop=False) == 3
    with pytest.raises(SystemExit, match="failed \\(3\\)"):
        run_logged(["sh", "-c", "echo why; exit 3"], log)
