#!/usr/bin/python3
"""Checkpoints, restarts and interrupts of parallel runs against the uninterrupted serial run,
particle by particle (by id) and series by series (houle_tools.mpi_compare; docs/cluster.md).
Exits 1 when a difference passes its tolerance.

--scenario restart: a run to t_end / 2 on N1 processes writes its final checkpoint, a run on N2
processes continues it to t_end (--resume, or --restart FILE into another folder when N1 and N2
are both above 1 and differ), for the --pairs N1:N2, by default (1, 2), (3, 2), (2, 1): a serial
checkpoint on several processes, and back. The result must be the serial run's to --tolerance; a
continuation on the same number of processes (default (2, 2)) must be the uninterrupted run on
that number bit for bit. A corrupted checkpoint (one of the last pair's) must be refused on 3
processes with exit code 2, before anything is written.

--scenario interrupt: a run on 3 processes gets SIGTERM on one process (rank 1) while it runs;
all processes must stop at the same step, write the checkpoint and the outputs and exit with
code 5; --resume on 2 processes then ends where the serial run ends, to --tolerance.

  PYTHONPATH=python /usr/bin/python3 -m houle_tools.mpi_restart --houle build/houle --case cases/dam_break_2d.toml \\
      --out /tmp/restart --scenario restart
"""
import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

from houle_tools.mpi import add_mpiexec_option, mpi_env, mpirun
from houle_tools.mpi_compare import by_id, compare, first_dt, last_snapshot
from houle_tools.runner import check_case, run_quiet


def rank_pids(mpirun_pid):
    """{rank: pid} of the processes that mpirun started (its children, OMPI_COMM_WORLD_RANK)."""
    ranks = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = open(f"/proc/{entry}/stat").read()
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            if ppid != mpirun_pid:
                continue
            env = open(f"/proc/{entry}/environ", "rb").read().split(b"\0")
        except (OSError, ValueError, IndexError):
            continue
        for e in env:
            if e.startswith(b"OMPI_COMM_WORLD_RANK="):
                ranks[int(e.split(b"=", 1)[1])] = int(entry)
    return ranks


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--houle", default="build/houle")
    add_mpiexec_option(ap)
    ap.add_argument("--case", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--scenario", choices=["restart", "interrupt"], required=True)
    ap.add_argument("--steps", type=int, default=40, help="about how many time steps to run")
    ap.add_argument("--tolerance", type=float, default=1e-9,
                    help="largest difference allowed from the serial run (as mpi_compare.py)")
    ap.add_argument("--set", dest="sets", action="append", default=[])
    ap.add_argument("--pairs", nargs="+", default=["1:2", "3:2", "2:1", "2:2"], metavar="N1:N2",
                    help="restart scenario: checkpoint on N1 processes, continue on N2 (1: "
                         "serial, without mpirun); N1 = N2 is compared with the uninterrupted "
                         "run on N1 bit for bit")
    args = ap.parse_args()
    sets = []
    for s in args.sets:
        sets += ["--set", s]
    dt = first_dt(args.houle, args.case, sets)
    t_end = args.steps * dt
    # The intervals are set explicitly: they must not follow t_end, which the restarts change.
    every = t_end / 2 if args.scenario == "restart" else t_end / 30
    sets += ["--set", f"output.interval={every:.9g}", "--set", "output.forces=true"]
    for key in ("probe_interval", "gauge_interval", "diagnostics_interval", "force_interval"):
        sets += ["--set", f"output.{key}={t_end / 8 if args.scenario == 'restart' else every:.9g}"]
    env = mpi_env(1)
    shutil.rmtree(args.out, ignore_errors=True)

    def command(n, out, t, extra=()):
        prefix = [] if n == 0 else mpirun(args.mpiexec, n)
        return prefix + [args.houle, "run", args.case, "--threads", "1", "--out", out] + sets + [
            "--set", f"simulation.t_end={t:.9g}"] + list(extra)

    def run(n, tag, t, extra=(), expect=0):
        """Runs on n processes (0: serial, without mpirun) into args.out/tag."""
        out = os.path.join(args.out, tag)
        cmd = command(n, out, t, extra)
        run_quiet(cmd, env=env, expect=expect)
        return out

    serial = run(0, "serial", t_end)
    ref = by_id(last_snapshot(serial))
    ref_run = json.load(open(os.path.join(serial, "run.json")))
    dx = check_case(args.houle, args.case, sets)["dx"]
    scale_u = max(float(np.max(np.linalg.norm(ref["velocity"], axis=1))), 1e-12)
    rho0 = float(np.median(ref["density"]))
    print(f"{args.case}: t_end = {t_end:.4g} s ({ref_run['steps']} steps), "
          f"{len(ref['id'])} particles, scenario {args.scenario}")
    failed = False

    def check(label, out, against, tolerance, processes):
        nonlocal failed
        info = json.load(open(os.path.join(out, "run.json")))
        problems = []
        if info["status"] != "done" or info["processes"] != max(processes, 1):
            problems.append(f"run.json: status {info['status']}, {info['processes']} processes")
        if info["steps"] != ref_run["steps"]:
            problems.append(f"{info['steps']} steps, the serial run {ref_run['steps']}")
        diffs, more = compare(against, out, dx, scale_u, rho0)
        problems += more
        bad = [k for k, v in diffs.items() if not v <= tolerance]
        text = ", ".join(f"{k} {v:.2e}" for k, v in diffs.items())
        verdict = "FAIL: " + ", ".join(problems + bad) if problems or bad else "ok"
        print(f"  {label}: {text}; {verdict}")
        failed = failed or bool(problems or bad)

    if args.scenario == "restart":
        t_mid = t_end / 2
        pairs = [tuple(int(n) for n in p.split(":")) for p in args.pairs]
        # The uninterrupted run on N processes for each pair (N, N): the bit-for-bit reference.
        uninterrupted = {a: run(a, f"np{a}", t_end) for a, b in pairs if a == b and a > 1}
        for first, then in ((0 if a == 1 else a, b) for a, b in pairs):
            tag = f"from{max(first, 1)}to{max(then, 1)}"
            out = run(first, tag, t_mid)
            if first > 1 and then > 1 and first != then:
                # --restart FILE into another folder: the series continue there.
                last = sorted(os.listdir(os.path.join(out, "checkpoints")))[-1]
                out = run(then, tag + "-elsewhere", t_end,
                          ["--restart", os.path.join(out, "checkpoints", last)])
            else:
                run(then if then > 1 else 0, tag, t_end, ["--resume"])
            if first == then:
                check(f"checkpoint on {then}, restart on {then} vs uninterrupted {then} "
                      f"(bit for bit)", out, uninterrupted[then], 0.0, then)
            else:
                check(f"checkpoint on {max(first, 1)}, restart on {then} vs serial", out, serial,
                      args.tolerance, then)
        # A corrupted checkpoint is refused by every process: exit code 2, nothing written.
        a, b = pairs[-1]
        checkpoints = os.path.join(args.out, f"from{a}to{b}", "checkpoints")
        damaged = os.path.join(args.out, "damaged.houle")
        data = bytearray(open(os.path.join(checkpoints, sorted(os.listdir(checkpoints))[0]),
                              "rb").read())
        data[len(data) // 2] ^= 0xFF
        open(damaged, "wb").write(bytes(data))
        run(3, "refused", t_end, ["--restart", damaged], expect=2)
        if os.path.exists(os.path.join(args.out, "refused")):
            print("  a refused checkpoint left an output folder")
            failed = True
        else:
            print("  a corrupted checkpoint on 3 processes: refused, exit code 2, nothing written")
        return 1 if failed else 0

    # interrupt: SIGTERM to rank 1 of 3 once the run has written its second snapshot.
    out = os.path.join(args.out, "np3")
    cmd = command(3, out, t_end)
    log = open(os.path.join(args.out, "np3.log"), "w")
    proc = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 120
    while not os.path.exists(os.path.join(out, "particles_000002.pvtu")):
        if proc.poll() is not None or time.time() > deadline:
            proc.kill()
            sys.exit(f"{' '.join(cmd)} ended or stalled before its second snapshot")
        time.sleep(0.01)
    ranks = rank_pids(proc.pid)
    if 1 not in ranks:
        proc.kill()
        sys.exit(f"no process of rank 1 among the children of mpirun: {ranks}")
    os.kill(ranks[1], signal.SIGTERM)
    code = proc.wait(timeout=120)
    log.close()
    info = json.load(open(os.path.join(out, "run.json")))
    stopped = info["steps"]
    if code != 5 or info["status"] != "interrupted" or not os.path.exists(info["checkpoint"]):
        print(open(os.path.join(args.out, "np3.log")).read())
        sys.exit(f"the interrupted run: exit code {code} (expected 5), status {info['status']}, "
                 f"checkpoint {info['checkpoint']}")
    if stopped >= ref_run["steps"]:
        sys.exit(f"the signal came too late: the run had ended (step {stopped})")
    print(f"  SIGTERM to rank 1 of 3: all stopped at step {stopped} with exit code 5")
    run(2, "np3", t_end, ["--resume"])
    check(f"interrupted on 3 at step {stopped}, resumed on 2 vs serial", out, serial,
          args.tolerance, 2)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
