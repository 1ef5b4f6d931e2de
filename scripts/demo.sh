#!/usr/bin/env bash
# make demo: run the default case (the 2D dam break) and say where the results are.
set -euo pipefail
houle=${1:-build/houle}
case_file=cases/dam_break_2d.toml
out=out/demo
"$houle" check "$case_file"
"$houle" run "$case_file" --out "$out"
echo
echo "Demo finished. Results are in $out/:"
echo "  $out/particles.pvd    particles over time (open in ParaView)"
echo "  $out/probes.csv       pressure on the downstream wall (Pa)"
echo "  $out/gauges.csv       free-surface elevation at x = 0.3 m and 1.0 m"
echo "  $out/diagnostics.csv  energies, mass, density error, wall crossings"
echo "  $out/run.json         run summary (particles, steps, timings)"
