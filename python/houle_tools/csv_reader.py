"""The CSV series of a houle run (probes.csv, gauges.csv, diagnostics.csv, forces.csv;
docs/running.md) for the Python tools: a header line of column names, then rows of numbers, `nan`, `inf` and `-inf`
included. read_csv() checks the whole file and returns a Table: column name -> numpy array.

    from houle_tools.csv_reader import CsvError, read_csv

    probes = read_csv("out/run/probes.csv")
    t = probes["time"]                        # one column
    p = probes.matrix(probes.names[1:])       # rows x columns, in the order asked
"""
import csv
from collections.abc import Mapping

import numpy as np


class CsvError(ValueError):
    """A CSV file that is missing or malformed: its path, the line (None for the whole file) and
    what is wrong, as "path:line: what"."""

    def __init__(self, path, line, what):
        self.path, self.line, self.what = str(path), line, what
        super().__init__(f"{path}:{line}: {what}" if line is not None else f"{path}: {what}")


class Table(Mapping):
    """The columns of one CSV file: table[name] is a 1-D float array, `names` the header in the
    file's order, `rows` the number of data rows, `path` the file."""

    def __init__(self, path, names, data):
        self.path = str(path)
        self.names = list(names)
        self.rows = data.shape[0]
        self._data = data
        self._index = {n: i for i, n in enumerate(self.names)}

    def __getitem__(self, name):
        if name not in self._index:
            raise KeyError(f"{self.path}: no column '{name}' (columns: {', '.join(self.names)})")
        return self._data[:, self._index[name]]

    def __iter__(self):
        return iter(self.names)

    def __len__(self):
        return len(self.names)

    def matrix(self, names=None):
        """The columns `names` (default: all, in the file's order) as one rows x columns array."""
        if names is None:
            return self._data.copy()
        return np.column_stack([self[n] for n in names]) if names else np.empty((self.rows, 0))


def read_csv(path):
    """The table of the CSV file `path`. Raises CsvError, naming the file and the line, for a
    missing or empty file, an empty or duplicate column name, a row with another number of fields
    than the header, or a field that is not a number."""
    try:
        fh = open(path, newline="", encoding="utf-8")
    except FileNotFoundError:
        raise CsvError(path, None, "no such file") from None
    with fh:
        reader = csv.reader(fh)
        try:
            names = next(reader, None)
            if names is None:
                raise CsvError(path, None, "empty file (expected a header line of column names)")
            if not names:
                raise CsvError(path, 1, "empty header line (expected column names)")
            seen = set()
            for k, name in enumerate(names, start=1):
                if not name.strip():
                    raise CsvError(path, 1, f"column {k} of the header has no name")
                if name in seen:
                    raise CsvError(path, 1, f"column name '{name}' appears twice")
                seen.add(name)
            rows = []
            for row in reader:
                line = reader.line_num
                if len(row) != len(names):
                    raise CsvError(path, line, f"{len(row)} fields, the header has {len(names)}")
                try:
                    rows.append(np.array(row, dtype=float))
                except ValueError:
                    k, cell = next((k, c) for k, c in enumerate(row) if not _is_number(c))
                    what = f"'{cell}' in column '{names[k]}' is not a number"
                    raise CsvError(path, line, what) from None
        except UnicodeDecodeError as e:
            raise CsvError(path, None, f"not UTF-8 text ({e.reason}, byte {e.object[e.start]:#x})") \
                from None
        except csv.Error as e:
            raise CsvError(path, reader.line_num or None, str(e)) from None
    data = np.vstack(rows) if rows else np.empty((0, len(names)))
    return Table(path, names, data)


def _is_number(cell):
    try:
        np.float64(cell)
        return True
    except ValueError:
        return False
