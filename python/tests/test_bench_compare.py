"""Tests of houle_tools/bench/compare.py's side-by-side mode with stand-ins for the two programs
(shell scripts that append their arguments to a file): the runs alternate, houle gets the window
and the user's overrides on the bench case, DualSPHysics its case, a folder of its own, -cpu, the
threads and the window; a run that fails stops the comparison with its output; --dsph without
--dsph-case is refused. No time is asserted: the ratios are the benchmark's, not a test's.

    /usr/bin/python3 -m pytest python/tests/test_bench_compare.py
"""
import os
import stat
import subprocess
import sys

from houle_tools import ROOT


def stand_in(path, log, name, code=0):
    path.write_text(f"#!/bin/sh\necho \"{name} $*\" >> {log}\necho ran {name}\nexit {code}\n")
    path.chmod(path.stat().st_mode | stat.S_IEXEC)
    return str(path)


def compare(*args):
    env = dict(os.environ, PYTHONPATH=str(ROOT / "python"))
    return subprocess.run([sys.executable, "-m", "houle_tools.bench.compare", *args], env=env,
                          capture_output=True, text=True)


def test_side_by_side_alternates_the_two_programs(tmp_path):
    log = tmp_path / "calls.txt"
    houle = stand_in(tmp_path / "houle", log, "houle")
    dsph = stand_in(tmp_path / "dsph", log, "dsph")
    r = compare("--houle", houle, "--dsph", dsph, "--dsph-case", "cases/CaseDambreak", "--case",
                "3d", "--pairs", "3", "--window", "0.005", "--threads", "2", "--set",
                'simulation.integrator="kdk"', "--keep", str(tmp_path / "out"))
    assert r.returncode == 0, r.stdout + r.stderr
    calls = log.read_text().splitlines()
    assert [c.split()[0] for c in calls] == ["houle", "dsph"] * 3
    h = calls[0].split()
    assert h[1] == "run" and h[2].endswith("bench/dambreak_3d_large.toml")
    assert "simulation.t_end=0.005" in h and 'simulation.integrator="kdk"' in h
    d = calls[1].split()
    assert d[1] == "cases/CaseDambreak" and d[2] == str(tmp_path / "out" / "dsph")
    assert d[3:] == ["-cpu", "-ompthreads:2", "-tmax:0.005", "-tout:0.005"]
    assert r.stdout.count("ratio") == 4  # one line per pair, then the median
    assert "median ratio houle / DualSPHysics over 3 pairs" in r.stdout


def test_a_failed_run_stops_the_comparison(tmp_path):
    log = tmp_path / "calls.txt"
    houle = stand_in(tmp_path / "houle", log, "houle")
    dsph = stand_in(tmp_path / "dsph", log, "dsph", code=3)
    r = compare("--houle", houle, "--dsph", dsph, "--dsph-case", "x", "--pairs", "2")
    assert r.returncode != 0
    assert "exited with 3" in r.stderr and "ran dsph" in r.stderr
    assert len(log.read_text().splitlines()) == 2  # it stopped at the first failure


def test_dsph_needs_its_case(tmp_path):
    r = compare("--dsph", "/bin/true")
    assert r.returncode != 0 and "--dsph-case" in r.stderr
