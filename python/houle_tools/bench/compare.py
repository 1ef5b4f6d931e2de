#!/usr/bin/env python3
"""Runs bench/dambreak_2d_large.toml (DualSPHysics's own 2D dam break at dp = 0.004 m) and prints
one line per figure next to DualSPHysics 5.4's figures on a 2-core machine (docs/performance.md,
"Against DualSPHysics").

    houle_tools.bench.compare [--houle build/houle] [--threads 2] [--t-end 0.005] [--quick]

Side by side with a DualSPHysics binary the user built (nothing of it is in this project; docs/
performance.md says how to build it from its public repository):

    houle_tools.bench.compare --case 2d|3d --dsph BIN --dsph-case PREFIX [--window 0.01]
        [--pairs 3] [--threads 2] [--set KEY=VALUE ...] [--dsph-arg ARG ...]

runs, in turn, houle on bench/dambreak_{2d,3d}_large.toml to t = window and `BIN PREFIX OUT -cpu
-ompthreads:THREADS -tmax:WINDOW -tout:WINDOW` (PREFIX: the case GenCase wrote, e.g.
dir/CaseDambreak), PAIRS times, A B A B on the same machine, and prints each wall time and the
median of the per-pair ratios houle / DualSPHysics (the machine's speed drifts: only the ratios
of one sitting compare). `--set` passes case overrides to houle (e.g. the integrator), `--dsph-arg`
extra arguments to DualSPHysics. Without --dsph, --case 3d runs houle alone on the 3D case.

--quick runs the first 0.005 s only (about 5 % of the steps) and extrapolates the wall time to
0.1 s with the measured steps per second and the full run's step count. When `perf` works, the run
is wrapped in `perf stat` and the CPU time and cycles per pair interaction are printed too: on a
shared machine they are steadier than the wall time.

Pair interactions are counted as houle's run.json counts them, the way DualSPHysics does: every
neighbour l of every fluid particle k (fluid or ghost) counts once for k, so a fluid pair counts
twice.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

from houle_tools import ROOT

# The cases live in the project's bench/ folder (this module moved out of it into the package).
CASE = str(ROOT / "bench" / "dambreak_2d_large.toml")
CASES = {"2d": CASE, "3d": str(ROOT / "bench" / "dambreak_3d_large.toml")}


def timed(cmd, env=None, log=None):
    """Wall seconds of one run of cmd; exits with its log when it fails."""
    start = time.monotonic()
    r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    seconds = time.monotonic() - start
    if log:
        with open(log, "a") as f:
            f.write(" ".join(cmd) + "\n" + r.stdout + "\n")
    if r.returncode != 0:
        sys.exit(f"{cmd[0]} exited with {r.returncode}:\n{r.stdout[-2000:]}")
    return seconds


def side_by_side(a):
    """A B A B: houle and DualSPHysics on the same window, PAIRS times; each time and the median
    of the per-pair ratios."""
    out = a.keep or tempfile.mkdtemp(prefix="houle-side-by-side-")
    os.makedirs(out, exist_ok=True)
    log = os.path.join(out, "runs.log")
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    houle = [a.houle, "run", CASES[a.case], "--threads", str(a.threads), "--out",
             os.path.join(out, "houle"), "--overwrite", "--set", f"simulation.t_end={a.window}",
             "--set", f"output.interval={a.window}"]
    for kv in a.set:
        houle += ["--set", kv]
    dsph = [a.dsph, a.dsph_case, os.path.join(out, "dsph"), "-cpu", f"-ompthreads:{a.threads}",
            f"-tmax:{a.window}", f"-tout:{a.window}"] + list(a.dsph_arg)
    print("houle:       ", " ".join(houle))
    print("DualSPHysics:", " ".join(dsph), flush=True)
    ratios = []
    for k in range(a.pairs):
        th = timed(houle, env, log)
        td = timed(dsph, env, log)
        ratios.append(th / td)
        print(f"pair {k + 1}: houle {th:.2f} s, DualSPHysics {td:.2f} s, ratio {th / td:.3f}", flush=True)
    ratios.sort()
    median = ratios[len(ratios) // 2] if len(ratios) % 2 else 0.5 * (ratios[len(ratios) // 2 - 1] + ratios[len(ratios) // 2])
    print(f"median ratio houle / DualSPHysics over {a.pairs} pairs: {median:.3f} "
          f"(min {ratios[0]:.3f}, max {ratios[-1]:.3f}); the runs' output: {log}")
    if a.keep is None:
        shutil.rmtree(out, ignore_errors=True)
    return median

# DualSPHysics v5.4 CPU (OpenMP, 2 threads) on its 2D dam-break case, 0.1 s, as quoted in the issue.
DSPH = {
    "wall": "397-417 s",
    "steps": "7884",
    "rhs": "7884 (Verlet: 1 per step)",
    "pairs": "~2.1e10 (50 M/s x ~407 s)",
    "psteps": "2.4-2.5 M/s",
    "pairs_s": "50 M/s",
}
FULL_STEPS = 5551  # houle's steps for the full 0.1 s (houle check; the full run confirms it)


def perf_works():
    if shutil.which("perf") is None:
        return False
    r = subprocess.run(["perf", "stat", "-e", "task-clock", "true"], capture_output=True)
    return r.returncode == 0


def parse_perf(path):
    out = {}
    with open(path) as f:
        for line in f:
            parts = line.strip().split(",")
            if len(parts) < 3 or parts[0] in ("", "<not counted>", "<not supported>"):
                continue
            try:
                out[parts[2].split(":")[0]] = float(parts[0])
            except ValueError:
                pass
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--houle", default="build/houle")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--t-end", type=float, default=None, help="simulated time (default: the case's 0.1 s)")
    ap.add_argument("--quick", action="store_true", help="same as --t-end 0.005")
    ap.add_argument("--keep", default=None, help="output folder to keep (default: a temporary one)")
    ap.add_argument("--progress", action="store_true", help="show houle's progress lines")
    ap.add_argument("--case", choices=sorted(CASES), default="2d",
                    help="bench/dambreak_2d_large.toml or bench/dambreak_3d_large.toml")
    ap.add_argument("--dsph", default=None, help="a DualSPHysics binary: run side by side")
    ap.add_argument("--dsph-case", default=None, help="the case GenCase wrote (its path prefix)")
    ap.add_argument("--dsph-arg", action="append", default=[], help="an extra DualSPHysics argument")
    ap.add_argument("--window", type=float, default=0.01, help="simulated time of each side-by-side run")
    ap.add_argument("--pairs", type=int, default=3, help="alternated pairs of runs")
    ap.add_argument("--set", action="append", default=[], help="a case override for houle")
    a = ap.parse_args()
    if a.dsph:
        if not a.dsph_case:
            sys.exit("--dsph needs --dsph-case: the case GenCase wrote for it (its path prefix)")
        if a.pairs < 1 or not a.window > 0:
            sys.exit("--pairs must be at least 1 and --window positive")
        side_by_side(a)
        return
    t_end = 0.005 if a.quick and a.t_end is None else a.t_end

    out = a.keep or tempfile.mkdtemp(prefix="houle-compare-")
    # perf writes perf-stat.csv into the run's folder: the run owns it (docs/running.md).
    cmd = [a.houle, "run", CASES[a.case], "--threads", str(a.threads), "--out", out,
           "--overwrite", "--own", "perf-stat.csv"]
    for kv in a.set:
        cmd += ["--set", kv]
    if t_end is not None:
        cmd += ["--set", f"simulation.t_end={t_end}", "--set", f"output.interval={t_end}"]
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    perf_file = os.path.join(out, "perf-stat.csv")
    use_perf = perf_works()
    if use_perf:
        cmd = ["perf", "stat", "-x,", "-o", perf_file, "-e", "task-clock,cycles,instructions"] + cmd
    print("running:", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL,
                       stderr=None if a.progress else subprocess.DEVNULL)
    if r.returncode != 0:
        sys.exit(f"houle exited with {r.returncode} (rerun with --progress to see its messages)")
    with open(os.path.join(out, "run.json")) as f:
        j = json.load(f)

    wall, steps, rhs, pairs = j["wall_time"], j["steps"], j["rhs_evaluations"], j["pair_interactions"]
    nf = j["particles"]["fluid"]
    rows = [
        ("case", f"{nf} fluid particles, max {j['particles']['max_ghosts']} ghosts, "
                 f"{j['simulated_time']:.4g} s simulated, {j['threads']} threads", "125000 + 2501 boundary, 0.1 s, 2 threads"),
        ("wall time", f"{wall:.1f} s", DSPH["wall"]),
    ]
    if t_end is not None and t_end < 0.1 and a.case == "2d":
        rows.append(("wall time extrapolated to 0.1 s", f"{wall * FULL_STEPS / steps:.0f} s "
                     f"(x {FULL_STEPS}/{steps} steps)", DSPH["wall"]))
    rows += [
        ("steps", f"{steps}", DSPH["steps"]),
        ("RHS evaluations", f"{rhs} ({rhs / max(steps, 1):.0f} per step)", DSPH["rhs"]),
        ("pair interactions", f"{pairs:.4g} ({pairs / (rhs * nf):.1f} per particle and RHS)", DSPH["pairs"]),
        ("particle-steps/s", f"{nf * steps / wall / 1e6:.2f} M/s", DSPH["psteps"]),
        ("pair interactions/s", f"{pairs / wall / 1e6:.1f} M/s", DSPH["pairs_s"]),
    ]
    if use_perf:
        p = parse_perf(perf_file)
        cpu_s = p.get("task-clock", 0.0) / 1e3  # msec
        cyc = p.get("cycles", 0.0)
        ins = p.get("instructions", 0.0)
        rows.append(("CPU time (all threads)", f"{cpu_s:.1f} s ({cpu_s / wall:.2f} cores busy)", "-"))
        if cpu_s > 0:
            rows.append(("pair interactions per CPU-second", f"{pairs / cpu_s / 1e6:.1f} M/s", "25 M/s per thread"))
        if cyc > 0:
            rows.append(("cycles per pair interaction", f"{cyc / pairs:.1f} ({ins / cyc:.2f} instructions/cycle)", "-"))
    if a.case != "2d":  # the quoted DualSPHysics figures are those of the 2D case
        rows = [(name, ours, "-") for name, ours, _ in rows]
    w = max(len(r[0]) for r in rows)
    print(f"{'figure':<{w}}  {'houle':<44}  DualSPHysics 5.4 (issue 8, 2D case; --dsph to run it here)")
    for name, ours, theirs in rows:
        print(f"{name:<{w}}  {ours:<44}  {theirs}")
    if a.keep is None:
        shutil.rmtree(out, ignore_errors=True)


if __name__ == "__main__":
    main()
