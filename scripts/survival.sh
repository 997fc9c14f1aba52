#!/usr/bin/env bash
# Closed-loop survival against the missed-impact rate (docs/reliability.md):
# Chapter 7's wiper_feedback (scenarios/wiper_chapter7_closed_loop.yaml, its
# Fig. 7.1 reference) and the sensorless sinusoid
# (scenarios/wiper_period_one_open_loop.yaml) on the rotational map, many
# seeds per rate, each run until the puck is lost or --impacts is reached;
# then a few points of the sinusoid on the physics backend.
#
#   scripts/survival.sh                 the figure's numbers (a few minutes)
#   SEEDS=5 IMPACTS=500 scripts/survival.sh    a quick look
#
# Writes out/survival/runs.csv (one row per run), out/survival/summary.csv
# (per controller and rate) and docs/reliability-survival.png.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${WIPER_FAULTS_BUILD:-build-faults}
seeds=${SEEDS:-20}
impacts=${IMPACTS:-2000}
rates=${RATES:-0,0.01,0.02,0.05,0.1,0.2,0.3,0.4,0.5}
out=out/survival
mkdir -p "$out"

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DWIPER_WERROR=ON ${CCACHE:+-DCMAKE_CXX_COMPILER_LAUNCHER=ccache} >/dev/null
fi
cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target faults_survival >/dev/null
tool=$build/tests/faults/faults_survival

runs=$out/runs.csv
"$tool" scenarios/wiper_chapter7_closed_loop.yaml --label wiper_feedback \
  --rates "$rates" --seeds "$seeds" --impacts "$impacts" >"$runs"
"$tool" scenarios/wiper_period_one_open_loop.yaml --label sinusoidal \
  --rates "$rates" --seeds "$seeds" --impacts "$impacts" | tail -n +2 >>"$runs"
# Physics: the sinusoid of scenarios/wiper_period_one_physics.yaml, fewer impacts (it steps Bullet at 1 kHz).
"$tool" scenarios/wiper_period_one_physics.yaml --label sinusoidal-physics \
  --rates "${PHYSICS_RATES:-0,0.05,0.1}" --seeds "${PHYSICS_SEEDS:-3}" --impacts "${PHYSICS_IMPACTS:-200}" \
  | tail -n +2 >>"$runs"

# Per label and rate: runs, runs lost, the fraction that survived, and the
# impacts before the loss (mean and minimum; a survivor counts as --impacts).
awk -F, 'NR > 1 {
    key = $1 "," $2; n[key]++; sum[key] += $5
    if ($4 != "completed") lost[key]++
    if (!(key in low) || $5 < low[key]) low[key] = $5
  }
  END {
    print "label,miss_probability,runs,lost,survived_fraction,mean_impacts,min_impacts"
    for (key in n) printf "%s,%d,%d,%.3f,%.1f,%d\n", key, n[key], lost[key], 1 - lost[key] / n[key], sum[key] / n[key], low[key]
  }' "$runs" | (read -r header; echo "$header"; sort -t, -k1,1 -k2,2g) >"$out/summary.csv"
cat "$out/summary.csv"

for label in wiper_feedback sinusoidal sinusoidal-physics; do
  awk -F, -v l="$label" '$1 == l { print $2 * 100, $5, $6 }' "$out/summary.csv" >"$out/$label.dat"
done
gnuplot <<GNUPLOT
set terminal pngcairo size 900,700 font ",11"
set output "docs/reliability-survival.png"
set multiplot layout 2,1 title "Closed-loop survival against missed impacts ($seeds seeds per rate, runs capped at $impacts impacts)"
set grid
set key bottom left
set xlabel "missed-impact probability [%]"
set ylabel "runs that kept the puck"
set yrange [0:1.05]
plot "$out/wiper_feedback.dat" using 1:2 with linespoints pt 7 title "wiper\\\\_feedback (Chapter 7, map)", \
     "$out/sinusoidal.dat" using 1:2 with linespoints pt 5 title "sinusoidal (open loop, map)", \
     "$out/sinusoidal-physics.dat" using 1:2 with points pt 9 ps 1.5 title "sinusoidal (physics, 200 impacts)"
set ylabel "mean impacts before loss"
set yrange [0:*]
plot "$out/wiper_feedback.dat" using 1:3 with linespoints pt 7 title "wiper\\\\_feedback (map)", \
     "$out/sinusoidal.dat" using 1:3 with linespoints pt 5 title "sinusoidal (map)", \
     "$out/sinusoidal-physics.dat" using 1:3 with points pt 9 ps 1.5 title "sinusoidal (physics)"
unset multiplot
GNUPLOT
echo "survival: $out/summary.csv, docs/reliability-survival.png"
