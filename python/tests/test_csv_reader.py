"""Tests of houle_tools/csv_reader.py: every malformed input is a CsvError naming the file, the
line and what is wrong; a file that houle wrote reads back to the same numbers (results/, NaN
included).

    PYTHONPATH=python /usr/bin/python3 -m pytest python/tests/test_csv_reader.py
"""
import csv
import math
import os
import tempfile
import unittest

import numpy as np

from houle_tools import ROOT
from houle_tools.csv_reader import CsvError, Table, read_csv

# Series written by houle and kept in results/: gauges with NaN (no fluid above the gauge while the
# wave runs up the wall) and a diagnostics file (integer columns step and wall_crossings).
WRITTEN = [ROOT / "results/solitary/force/runs/A0.50/gauges.csv",
           ROOT / "results/wave-flume/quick/runs/f1.25/diagnostics.csv"]


class Files(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, text, name="series.csv"):
        path = os.path.join(self.dir.name, name)
        with open(path, "w", newline="") as fh:
            fh.write(text)
        return path

    def assertFails(self, text, line, what):
        """Reading `text` raises a CsvError at `line` whose message names the file and holds
        `what`."""
        path = self.write(text)
        with self.assertRaises(CsvError) as cm:
            read_csv(path)
        e = cm.exception
        self.assertIsInstance(e, ValueError)
        self.assertEqual(e.path, path)
        self.assertEqual(e.line, line)
        prefix = f"{path}:{line}: " if line is not None else f"{path}: "
        self.assertTrue(str(e).startswith(prefix), str(e))
        self.assertIn(what, str(e))


class Errors(Files):
    def test_missing_file(self):
        path = os.path.join(self.dir.name, "absent.csv")
        with self.assertRaises(CsvError) as cm:
            read_csv(path)
        self.assertEqual(str(cm.exception), f"{path}: no such file")

    def test_empty_file(self):
        self.assertFails("", None, "empty file")

    def test_empty_header_line(self):
        self.assertFails("\n0,1\n", 1, "empty header line")

    def test_empty_column_name(self):
        self.assertFails("time,,p\n0,1,2\n", 1, "column 2 of the header has no name")
        self.assertFails("time, \n0,1\n", 1, "column 2 of the header has no name")

    def test_duplicate_column_name(self):
        self.assertFails("time,p,q,p\n0,1,2,3\n", 1, "column name 'p' appears twice")

    def test_too_few_fields(self):
        self.assertFails("time,p,q\n0,1,2\n0.1,1\n", 3, "2 fields, the header has 3")

    def test_too_many_fields(self):
        self.assertFails("time,p\n0,1\n0.1,1,2\n", 3, "3 fields, the header has 2")

    def test_blank_line(self):
        self.assertFails("time,p\n0,1\n\n0.2,1\n", 3, "0 fields, the header has 2")

    def test_truncated_last_line(self):
        self.assertFails("time,p,q\n0,1,2\n0.1,1", 3, "2 fields, the header has 3")

    def test_not_a_number(self):
        self.assertFails("time,p\n0,1\n0.1,abc\n", 3, "'abc' in column 'p' is not a number")
        self.assertFails("time,p\n0,1\n0.1,\n", 3, "'' in column 'p' is not a number")
        self.assertFails("time,p\n0,1\n0.1,1.5e\n", 3, "'1.5e' in column 'p' is not a number")

    def test_not_utf8(self):
        path = os.path.join(self.dir.name, "latin1.csv")
        with open(path, "wb") as fh:
            fh.write(b"time,p\n0,1\n0.1,\xff\n")
        with self.assertRaises(CsvError) as cm:
            read_csv(path)
        self.assertEqual(str(cm.exception),
                         f"{path}: not UTF-8 text (invalid start byte, byte 0xff)")


class Reading(Files):
    def test_columns_rows_and_nan(self):
        t = read_csv(self.write("time,a,b\n0,1,nan\n0.5,-inf,2e-3\n1,inf,-0\n"))
        self.assertIsInstance(t, Table)
        self.assertEqual(t.names, ["time", "a", "b"])
        self.assertEqual(list(t), t.names)
        self.assertEqual((len(t), t.rows), (3, 3))
        np.testing.assert_array_equal(t["time"], [0.0, 0.5, 1.0])
        np.testing.assert_array_equal(t["a"], [1.0, -math.inf, math.inf])
        self.assertTrue(math.isnan(t["b"][0]))
        self.assertEqual(t["b"].dtype, np.float64)
        self.assertIn("a", t)
        self.assertNotIn("c", t)
        with self.assertRaises(KeyError) as cm:
            t["c"]
        self.assertIn("no column 'c' (columns: time, a, b)", str(cm.exception))

    def test_matrix(self):
        t = read_csv(self.write("time,a,b\n0,1,2\n1,3,4\n"))
        np.testing.assert_array_equal(t.matrix(), [[0, 1, 2], [1, 3, 4]])
        np.testing.assert_array_equal(t.matrix(["b", "a"]), [[2, 1], [4, 3]])
        self.assertEqual(t.matrix([]).shape, (2, 0))
        self.assertEqual(read_csv(self.write("time,a\n0,1\n")).matrix(["a"]).shape, (1, 1))

    def test_header_only(self):
        t = read_csv(self.write("time,a\n"))
        self.assertEqual((t.names, t.rows), (["time", "a"], 0))
        self.assertEqual(t.matrix().shape, (0, 2))
        self.assertEqual(t["a"].shape, (0,))

    def test_round_trip_of_houle_output(self):
        """Each series houle wrote reads to the numbers of its text, and writing the table back
        (shortest round-trip decimals, as houle writes) and reading it again gives the same bits."""
        for path in WRITTEN:
            with self.subTest(path=path.name):
                t = read_csv(path)
                with open(path, newline="") as fh:
                    rows = list(csv.reader(fh))
                self.assertEqual(t.names, rows[0])
                self.assertEqual(t.rows, len(rows) - 1)
                self.assertGreater(t.rows, 40)
                expected = np.array([[float(c) for c in r] for r in rows[1:]])
                got = t.matrix()
                np.testing.assert_array_equal(np.isnan(got), np.isnan(expected))
                np.testing.assert_array_equal(np.nan_to_num(got), np.nan_to_num(expected))
                text = ",".join(t.names) + "\n" + "".join(
                    ",".join(repr(float(x)) for x in row) + "\n" for row in got)
                again = read_csv(self.write(text, path.name)).matrix()
                self.assertEqual(again.tobytes(), got.tobytes())
        self.assertTrue(np.isnan(read_csv(WRITTEN[0]).matrix()).any(), "the gauges hold NaN")

