"""Tests of the study-file reader (houle_tools/study.py) and of the study runner's input checks
(houle_tools.validation.focused --study): bad input names the file, the line and the key, exits 2
and writes nothing; the earliest focus time agrees with the one houle enforces.

    PYTHONPATH=python /usr/bin/python3 -m pytest python/tests/test_study.py [--houle build/houle]
"""

import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import pytest

from houle_tools import ROOT
from houle_tools.study import StudyError, earliest_focus_time, read_study

CASE = ROOT / "cases" / "focused_wall_2d.toml"

GOOD = f"""# a study
[study]
case = "{CASE}"
jobs = 2
set = ["simulation.dx=0.02"]
focus_time = "earliest"

[grid]
"wall.1.motion.focus_distance" = [1.0, 1.5, 2.0]
"wall.1.motion.heights" = [[0.02, 0.025], [0.03, 0.035]]
"""


class StudyReader(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.d = Path(self.dir.name)

    def tearDown(self):
        self.dir.cleanup()

    def write(self, text, name="s.toml"):
        p = self.d / name
        p.write_text(text)
        return p

    def error(self, text):
        p = self.write(text)
        with self.assertRaises(StudyError) as cm:
            read_study(p)
        return str(cm.exception), p

    def test_good_file_gives_the_product_of_the_grid(self):
        st = read_study(self.write(GOOD))
        runs = st.runs()
        self.assertEqual(len(runs), 6)
        self.assertEqual(len({t for t, _ in runs}), 6, "tags must be unique")
        self.assertEqual(runs[1][1], {"wall.1.motion.focus_distance": 1.0,
                                      "wall.1.motion.heights": [0.03, 0.035]})
        self.assertEqual((st.jobs, st.threads, st.focus_time), (2, 1, "earliest"))
        self.assertEqual(st.lines["wall.1.motion.heights"], 10)

    def test_unknown_study_key_names_file_line_and_key(self):
        msg, p = self.error(GOOD.replace("jobs = 2", "jbos = 2"))
        self.assertIn(f"{p}:4:", msg)
        self.assertIn("jbos", msg)
        self.assertIn("jobs", msg)  # what is valid

    def test_bad_jobs(self):
        msg, p = self.error(GOOD.replace("jobs = 2", "jobs = 0"))
        self.assertIn(f"{p}:4:", msg)
        self.assertIn("jobs", msg)
        self.assertIn(">= 1", msg)

    def test_grid_value_must_be_an_array(self):
        msg, p = self.error(GOOD.replace("= [1.0, 1.5, 2.0]", "= 1.5"))
        self.assertIn(f"{p}:9:", msg)
        self.assertIn("wall.1.motion.focus_distance", msg)
        self.assertIn("array", msg)

    def test_grid_key_must_be_a_case_key(self):
        msg, p = self.error(GOOD.replace('"wall.1.motion.heights"', '"heights"'))
        self.assertIn(f"{p}:10:", msg)
        self.assertIn("heights", msg)

    def test_missing_case_file(self):
        msg, p = self.error(GOOD.replace(str(CASE), "nowhere.toml"))
        self.assertIn(f"{p}:3:", msg)
        self.assertIn("case", msg)
        self.assertIn("nowhere.toml", msg)

    def test_invalid_toml_names_the_line(self):
        msg, p = self.error(GOOD.replace("jobs = 2", "jobs = = 2"))
        self.assertIn(f"{p}:4:", msg)

    def test_unknown_table_and_empty_grid(self):
        msg, p = self.error(GOOD + "\n[extra]\na = 1\n")
        self.assertIn(f"{p}:12:", msg)
        self.assertIn("[extra]", msg)
        msg, p = self.error(GOOD.split("[grid]")[0] + "[grid]\n")
        self.assertIn("[grid]", msg)
        self.assertIn(f"{p}:8:", msg)

    def test_bad_focus_time(self):
        msg, p = self.error(GOOD.replace('"earliest"', '"soon"'))
        self.assertIn(f"{p}:6:", msg)
        self.assertIn("focus_time", msg)


class StudyAgainstHoule(unittest.TestCase):
    """Needs the houle binary: the Python focus-time rule against the parser's, and the runner's
    refusal of a grid value that houle refuses."""

    @pytest.fixture(autouse=True)
    def _houle(self, houle):
        self.houle = houle

    def check(self, *sets):
        cmd = [self.houle, "check", str(CASE)] + [x for s in sets for x in ("--set", s)]
        return subprocess.run(cmd, capture_output=True, text=True).returncode

    def test_earliest_focus_time_is_the_parsers(self):
        heights, depth, x_f = [0.02, 0.025, 0.03], 0.1, 1.2
        t = earliest_focus_time(heights, depth, x_f)
        base = ["simulation.dx=0.02", "wall.1.motion.heights=[0.02,0.025,0.03]",
                f"wall.1.motion.focus_distance={x_f}"]
        self.assertEqual(self.check(*base, f"wall.1.motion.focus_time={t * (1 + 1e-6)}"), 0)
        self.assertEqual(self.check(*base, f"wall.1.motion.focus_time={t * (1 - 1e-4)}"), 2)

    def test_runner_refuses_a_bad_grid_value_and_writes_nothing(self):
        with tempfile.TemporaryDirectory() as d:
            p = Path(d) / "s.toml"
            p.write_text(GOOD.replace("[1.0, 1.5, 2.0]", "[1.0, -1.5]")
                         .replace("jobs = 2", 'jobs = 2\nout = "never"'))
            r = subprocess.run([sys.executable, "-m", "houle_tools.validation.focused", "--study",
                                str(p), "--houle", self.houle], capture_output=True, text=True,
                               env=dict(os.environ, PYTHONPATH=str(ROOT / "python")))
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(f"{p}:10:", r.stderr)
            self.assertIn("focus_distance", r.stderr)
            self.assertFalse((Path(d) / "never").exists(), "bad input must write nothing")

