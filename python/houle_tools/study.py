"""Study files: a grid of houle runs of one base case (docs/validation/solitary.md, "Parameter
study"). A study file is TOML:

    [study]
    case = "../cases/focused_wall_2d.toml"  # base case, relative to the study file
    out = "../results/solitary/study"       # results folder, relative to the study file
    jobs = 2                                # runs at a time (default 1), one thread each
    threads = 1                             # OpenMP threads of each run (default 1)
    set = ["simulation.dx=0.02"]            # overrides of every run (houle run --set syntax)
    focus_time = "earliest"                 # or a number (s); "earliest": see below
    focus_margin = 0.1                      # s added to the earliest focus time

    [grid]                                  # every combination of these lists is one run
    "wall.2.motion.focus_distance" = [1.0, 1.5]
    "wall.2.motion.heights" = [[0.02, 0.025, 0.03], [0.025, 0.03, 0.035]]

A grid key is a case key as `houle run --set` names it (docs/case-file.md). With
focus_time = "earliest" every run gets the focus time of its piston_focused paddle set to the
earliest that lets the first wave start after t = 0 (max_n x_f / c_n + T_n / 2, scheme.md 6), plus
focus_margin. read_study() checks the file and raises StudyError naming the file, the line, the
key and what is valid; the runner then checks every run's case with `houle check` before it runs
any, so that bad input writes nothing.
"""

import itertools
import re
import tomllib
from pathlib import Path

from houle_tools.wave_theory import G, goring

STUDY_KEYS = {
    "case": "the base case file (string, relative to the study file)",
    "out": "the results folder (string, relative to the study file)",
    "jobs": "runs at a time (integer >= 1)",
    "threads": "OpenMP threads of each run (integer >= 1)",
    "set": "overrides of every run (array of strings 'section.key=value')",
    "focus_time": "\"earliest\" or a number of seconds",
    "focus_margin": "seconds added to the earliest focus time (number >= 0)",
}
SET_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z0-9_]+)+=.+$")
KEY_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z0-9_]+)+$")


class StudyError(Exception):
    """Bad study file: the message is 'FILE:LINE: [section] key: problem (valid: ...)'."""


def _line_of(text, section, key):
    """Line (1-based) of `key =` inside [section] of the study text, else of [section], else 1."""
    cur, sec_line = None, None
    for n, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip() if not raw.lstrip().startswith('"') else raw.strip()
        m = re.match(r"^\[([^\[\]]+)\]\s*$", line)
        if m:
            cur = m.group(1).strip()
            if cur == section:
                sec_line = n
            continue
        if cur == section and key is not None:
            k = line.split("=", 1)[0].strip().strip('"').strip("'")
            if "=" in line and k == key:
                return n
    return sec_line or 1


class Study:
    def __init__(self, path, case, out, jobs, threads, sets, focus_time, focus_margin, grid, lines):
        self.path, self.case, self.out, self.jobs, self.threads = path, case, out, jobs, threads
        self.sets, self.focus_time, self.focus_margin, self.grid = sets, focus_time, focus_margin, grid
        self.lines = lines  # grid key -> line of the study file, for the messages of the runner

    def runs(self):
        """[(tag, {grid key: value})] for every combination of the grid, first key slowest."""
        keys = list(self.grid)
        out = []
        for values in itertools.product(*(self.grid[k] for k in keys)):
            point = dict(zip(keys, values))
            tag = "_".join(f"{k.rsplit('.', 1)[-1]}-{_tag_value(v)}" for k, v in point.items())
            out.append((tag, point))
        return out


def _tag_value(v):
    if isinstance(v, list):
        return "-".join(_tag_value(x) for x in v)
    return f"{v:g}" if isinstance(v, float) else str(v)


def toml_value(v):
    """v in TOML syntax, for houle run --set."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, list):
        return "[" + ",".join(toml_value(x) for x in v) + "]"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return repr(v)


def read_study(path):
    """The Study of the file at path; StudyError on anything invalid (see the module docstring)."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise StudyError(f"{path}: cannot read the study file: {e.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        m = re.search(r"line (\d+)", str(e))
        raise StudyError(f"{path}:{m.group(1) if m else 1}: not valid TOML: {e}") from None

    def fail(section, key, what):
        where = f"[{section}]" + (f" {key}" if key is not None else "")
        raise StudyError(f"{path}:{_line_of(text, section, key)}: {where}: {what}")

    for sec in data:
        if sec not in ("study", "grid"):
            fail(sec, None, "unknown table (valid: [study], [grid])")
        if not isinstance(data[sec], dict):
            fail(sec, None, "must be a table")
    st = data.get("study")
    if st is None:
        raise StudyError(f"{path}:1: [study]: missing (it names the base case: case = \"...\")")
    for k in st:
        if k not in STUDY_KEYS:
            fail("study", k, "unknown key (valid: " + ", ".join(STUDY_KEYS) + ")")
    if "case" not in st:
        fail("study", None, "case: missing (" + STUDY_KEYS["case"] + ")")
    if not isinstance(st["case"], str):
        fail("study", "case", "must be a string: " + STUDY_KEYS["case"])
    case = (path.parent / st["case"]).resolve()
    if not case.is_file():
        fail("study", "case", f"no such file: {case}")
    out = st.get("out", f"{path.stem}-results")
    if not isinstance(out, str) or not out:
        fail("study", "out", "must be a non-empty string: " + STUDY_KEYS["out"])
    ints = {}
    for k in ("jobs", "threads"):
        v = st.get(k, 1)
        if isinstance(v, bool) or not isinstance(v, int) or v < 1:
            fail("study", k, f"= {v!r}: must be an integer >= 1 ({STUDY_KEYS[k]})")
        ints[k] = v
    sets = st.get("set", [])
    if not isinstance(sets, list) or any(not isinstance(s, str) or not SET_RE.match(s) for s in sets):
        fail("study", "set", "must be an array of strings 'section.key=value' "
             "(e.g. \"simulation.dx=0.02\")")
    ft = st.get("focus_time")
    if ft is not None and ft != "earliest" and (isinstance(ft, bool) or not isinstance(ft, (int, float))
                                                  or not ft > 0):
        fail("study", "focus_time", f"= {ft!r}: must be \"earliest\" or a number of seconds > 0")
    fm = st.get("focus_margin", 0.1)
    if isinstance(fm, bool) or not isinstance(fm, (int, float)) or not fm >= 0:
        fail("study", "focus_margin", f"= {fm!r}: must be a number >= 0 (s)")
    grid = data.get("grid")
    if not grid:
        raise StudyError(f"{path}:{_line_of(text, 'grid', None)}: [grid]: missing or empty (one "
                         "array of values per case key, e.g. \"wall.2.motion.focus_distance\" = [1.0, 1.5])")
    lines = {}
    for k, v in grid.items():
        if not KEY_RE.match(k):
            fail("grid", k, "not a case key (valid: section.key or table.index.key as houle run "
                 "--set names it, e.g. \"wall.2.motion.focus_distance\")")
        if not isinstance(v, list) or not v:
            fail("grid", k, "must be a non-empty array of values (one run per value)")
        if any(isinstance(x, dict) for x in v):
            fail("grid", k, "values must be numbers, strings, booleans or arrays, not tables")
        lines[k] = _line_of(text, "grid", k)
    return Study(path, case, (path.parent / out).resolve(), ints["jobs"], ints["threads"], sets,
                 ft, float(fm), grid, lines)


def earliest_focus_time(heights, depth, focus_distance, g=G):
    """The smallest focus time of piston_focused: every wave n leaves the paddle (its Goring
    trajectory starts, T_n/2 before its crest passes x = 0) after t = 0:
    t_f >= max_n (x_f / c_n + T_n / 2), c_n and T_n those of Goring's wave of height A_n
    (wave_theory.goring; scheme.md 6; src/waves/solitary.cpp)."""
    t = 0.0
    for a in heights:
        _, c, T = goring(a, depth, g)
        t = max(t, focus_distance / c + T / 2)
    return t
