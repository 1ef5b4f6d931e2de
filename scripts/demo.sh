#!/usr/bin/env bash
# make demo: run the default case (the 2D dam break), draw its frames and plot its probes, and
# say where the results are.
set -euo pipefail
houle=${1:-build/houle}
case_file=cases/dam_break_2d.toml
out=out/demo
# The low-dissipation scheme (docs/scheme.md): with the case's own scheme (the paper's Rusanov
# flux on mirror walls) the run ends "suspect" (docs/running.md, "Health verdict"): its impact
# compresses the water by 15 % and particles cross the walls.
scheme='scheme.preset="low-dissipation"'
"$houle" check "$case_file" --set "$scheme"
# A rerun replaces the earlier demo: only the files its manifest lists (docs/running.md), the
# frames and plots drawn into it below included (houle render and plot_series list them there).
"$houle" run "$case_file" --set "$scheme" --out "$out" --overwrite
echo
# The colour range of the still-water pressure (rho g H = 2.9 kPa): the impact spikes on the wall,
# up to ten times more, would otherwise leave the water one colour.
"$houle" render "$out" --field pressure --range 0 4000
PYTHONPATH="$(dirname "$0")/../python" /usr/bin/python3 -m houle_tools.plot_series "$out"
echo
echo "Demo finished. Results are in $out/:"
echo "  $out/scene.pvd        the particles in their tank over time (open in ParaView)"
echo "  $out/particles.pvd    the particles alone over time"
echo "  $out/frames/          PNG frames of the particles coloured by pressure (houle render)"
echo "  $out/plots/probes.png pressure on the downstream wall against time"
echo "  $out/plots/gauges.png free-surface elevation at x = 0.3 m and 1.0 m against time"
echo "  $out/probes.csv       pressure on the downstream wall (Pa): 4 mm sensors, raw and 1 ms filtered"
echo "  $out/gauges.csv       free-surface elevation at x = 0.3 m and 1.0 m"
echo "  $out/diagnostics.csv  energies, mass, density error, wall crossings"
echo "  $out/run.json         run summary (particles, steps, timings, health verdict)"
