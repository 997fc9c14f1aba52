#!/usr/bin/env bash
# One command per thesis figure: the analytic reproduction and what the
# physics plant gives at the same point (docs/reproductions.md).
#
#   scripts/reproduce.sh FIGURE [OUT_DIR]    FIGURE: 4.3 4.4 4.5 6.5 6.6 6.8 7.1 or all
#   scripts/reproduce.sh acceleration        the positive-impact-acceleration hypothesis
#   scripts/reproduce.sh exact-loop          the ideal physics sweeps of 6.5 and 6.8 scored
#                                            against B~'s region and the exact planar model's
#
# Each figure's outputs (run directories, CSV, PNG, SVG) go to OUT_DIR/FIGURE
# (default out/reproduce). The physics sweeps of 6.5 and 6.8 take minutes;
# everything else takes seconds to a minute.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
wiper=${WIPER:-$root/build/wiper}
figure=${1:?usage: $0 FIGURE [OUT_DIR]  (4.3 4.4 4.5 6.5 6.6 6.8 7.1 acceleration exact-loop all)}
out=${2:-out/reproduce}
scenarios=$root/scenarios

# A run that ends with a lost puck (exit 3) is a result, not a failure.
run() { "$wiper" run "$@" || [ $? -eq 3 ]; }

# A physics sweep in ideal mode scored twice from the same cells: against B~'s
# region (DIR/NAME) and against the exact planar model's at each cell's own
# geometry and frequency (DIR/NAME-exact, sweep merge --analytic-model planar).
sweep_both_models() {
  local sweep=$1 dir=$2 name
  name=$(basename "$sweep" .yaml)
  "$wiper" sweep "$sweep" --out "$dir/$name" --jobs "$(nproc)"
  "$wiper" sweep merge "$sweep" --from "$dir/$name" --out "$dir/$name-exact" --analytic-model planar
}

# The same sweep with each cell run for 1000 impacts instead of 100 (a copy of
# the file with stop.impacts and stop.duration_s set, its base made absolute).
sweep_long_window() {
  local sweep=$1 dir=$2 name copy
  name=$(basename "$sweep" .yaml)
  copy=$dir/$name-1000.yaml
  mkdir -p "$dir"
  sed -e "s|^base: \.\./|base: $root/|" -e "s|^base: fig_|base: $root/sweeps/fig_|" \
    -e '/^  stop.impacts: /d' -e '/^  stop.duration_s: /d' \
    -e 's/^set:$/set:\n  stop.impacts: 1000\n  stop.duration_s: 2000/' \
    -e 's/^name: \(.*\)/name: \1-1000/' "$sweep" > "$copy"
  sweep_both_models "$copy" "$dir"
}

reproduce() {
  local dir=$out/$1
  mkdir -p "$dir"
  case $1 in
    4.3)  # Proposition 1: deadbeat from the third measured impact; the reference change at 7.
      run "$scenarios/ball_deadbeat_figure_4_3.yaml" --out "$dir/exact"
      run "$scenarios/ball_deadbeat_figure_4_3.yaml" --set plant.backend=physics --out "$dir/physics" ;;
    4.4)  # gamma_stat with e believed 0.7, truly 0.5.
      run "$scenarios/ball_deadbeat_figure_4_4.yaml" --out "$dir/exact"
      run "$scenarios/ball_deadbeat_figure_4_4.yaml" --set plant.backend=physics --out "$dir/physics" ;;
    4.5)  # blind laws under impact-time noise (analytic ball).
      "$wiper" control figure 4.5 --out "$dir" ;;
    6.5)  # the period-one stability regions, and the sinusoid on the physics plant.
      "$wiper" analytic region 6.5a --out "$dir/analytic-6.5a"
      "$wiper" analytic region 6.5b --out "$dir/analytic-6.5b"
      "$wiper" analytic region 6.5a --model planar --out "$dir/exact-6.5a-point"
      "$wiper" analytic region 6.5a --model planar --puck-radius-m 0.03 --pivot-separation-m 0.1 --out "$dir/exact-6.5a-machine"
      run "$scenarios/wiper_period_one_physics.yaml" --out "$dir/physics-period-one"
      if [ -f "$root/sweeps/fig_6_5_physics.yaml" ]; then
        "$wiper" sweep "$root/sweeps/fig_6_5_physics.yaml" --out "$dir/physics-sweep" --jobs "$(nproc)"
        "$wiper" sweep "$root/sweeps/fig_6_5_physics_lever.yaml" --out "$dir/physics-sweep-lever" --jobs "$(nproc)"
        # Ideal mode, machine and lever-exact geometry, against B~ and the exact model.
        sweep_both_models "$root/sweeps/fig_6_5_physics_ideal.yaml" "$dir"
        "$wiper" sweep merge "$root/sweeps/fig_6_5_physics_lever.yaml" --from "$dir/physics-sweep-lever" \
          --out "$dir/physics-sweep-lever-exact" --analytic-model planar
      fi ;;
    6.6)  # the square wedge's regions over e, and the (1, 1) and (2, 1) orbits swept on the map.
      "$wiper" analytic region 6.6 --out "$dir/analytic"
      "$wiper" sweep "$root/sweeps/fig_6_6_map.yaml" --out "$dir/map-sweep-1-1" --jobs "$(nproc)"
      "$wiper" sweep "$root/sweeps/fig_6_6_map_period_two.yaml" --out "$dir/map-sweep-2-1" --jobs "$(nproc)" ;;
    6.8)  # the (2, 1) period-two: its region swept, then the lab's point, on the map and on the physics.
      "$wiper" analytic region 6.8 --out "$dir/analytic"
      # The exact planar model's region over B~'s: a point puck on one pivot, then the machine's geometry.
      "$wiper" analytic region 6.8 --model planar --out "$dir/exact-point"
      "$wiper" analytic region 6.8 --model planar --puck-radius-m 0.03 --pivot-separation-m 0.1 --out "$dir/exact-machine"
      for sweep in fig_6_8_map fig_6_8_physics fig_6_8_physics_lever fig_6_8_spin_frictionless fig_6_8_spin_friction; do
        "$wiper" sweep "$root/sweeps/$sweep.yaml" --out "$dir/$sweep" --jobs "$(nproc)"
      done
      # Ideal mode, machine and lever-exact geometry, scored against the exact model too.
      sweep_both_models "$root/sweeps/fig_6_8_physics_ideal.yaml" "$dir"
      "$wiper" sweep merge "$root/sweeps/fig_6_8_physics_lever.yaml" --from "$dir/fig_6_8_physics_lever" \
        --out "$dir/fig_6_8_physics_lever-exact" --analytic-model planar
      run "$scenarios/wiper_period_two_open_loop.yaml" --out "$dir/map"
      # The machine's geometry (pivots 10 cm apart, a 3 cm puck) and the lever-exact one
      # (d = 2 r cos theta, where the map's lever arm is the disc's).
      run "$scenarios/wiper_period_two_open_loop.yaml" --set plant.backend=physics --set plant.physics_mode=ideal \
        --out "$dir/physics-ideal-d10cm"
      run "$scenarios/wiper_period_two_open_loop.yaml" --set plant.backend=physics --set plant.physics_mode=ideal \
        --set plant.pivot_separation_m=0.04388 --out "$dir/physics-ideal-lever-exact"
      for friction in 0 0.3; do
        run "$scenarios/wiper_period_two_open_loop.yaml" --set plant.backend=physics --set plant.pivot_separation_m=0.04388 \
          --set plant.arm_mass_kg=100 --set motors.torque_limit_nm=1000 --set plant.friction=$friction \
          --set 'output.write=[impacts,trajectory,summary,figures]' --out "$dir/physics-full-friction-$friction"
      done ;;
    7.1)  # Chapter 7's closed loop: on the map, and on the physics with e believed right.
      "$wiper" control figure 7.1 --out "$dir/map-figure"
      run "$scenarios/wiper_chapter7_closed_loop.yaml" --set plant.backend=physics --set plant.arm_mass_kg=4 \
        --set motors.torque_limit_nm=20 --out "$dir/physics-e-believed-0.7"
      # 4 kg arms recoil: the realised e is 0.663, the estimate the observer needs.
      run "$scenarios/wiper_chapter7_closed_loop.yaml" --set plant.backend=physics --set plant.arm_mass_kg=4 \
        --set motors.torque_limit_nm=20 --set controller.restitution_estimate=0.663 --out "$dir/physics-e-believed-0.663"
      # The same, with the impacts heard by accelerometers on the arms, as in the lab.
      run "$scenarios/wiper_chapter7_accelerometer.yaml" --out "$dir/physics-accelerometer" ;;
    acceleration)  # Chapter 4/7's hypothesis: positive impact acceleration in closed loop.
      for gamma in gamma_dyn 0 2.45 4.9 9.81; do
        for noise in 0 0.05; do
          for backend in exact physics; do
            run "$scenarios/ball_deadbeat_figure_4_3.yaml" --set plant.backend=$backend \
              --set controller.parameters.gamma_mps2=$gamma --set controller.parameters.noise_level=$noise \
              --set stop.impacts=200 --set 'reference.segments=[{from_impact: 1, position_ref_m: 0, velocity_ref_mps: 4.905}]' \
              --out "$dir/gamma-$gamma-noise-$noise-$backend"
          done
        done
      done
      # Wiper: Chapter 7's closed loop on either branch of (7.8), against impact-time jitter.
      "$wiper" sweep "$root/sweeps/wiper_impact_acceleration.yaml" --out "$dir/wiper-branches" --jobs "$(nproc)"
      # ...and on the physics plant (Fig. 7.1's setting), exact impact times.
      for sign in -1 1; do
        run "$scenarios/wiper_chapter7_closed_loop.yaml" --set plant.backend=physics --set plant.arm_mass_kg=4 \
          --set motors.torque_limit_nm=20 --set controller.restitution_estimate=0.663 \
          --set reference.preset=~ --set reference.half_period_s=~ \
          --set 'reference.segments=[{from_impact: 1, flight_times_s: [0.9090909090909091]}]' --set stop.impacts=300 \
          --set controller.parameters.impact_acceleration_sign=$sign --out "$dir/wiper-physics-sign$sign"
      done ;;
    exact-loop)  # item by item: the ideal physics against the exact planar model (docs/sweeps.md).
      for sweep in fig_6_5_physics_ideal fig_6_5_physics_lever fig_6_8_physics_ideal fig_6_8_physics_lever; do
        sweep_both_models "$root/sweeps/$sweep.yaml" "$dir"
        sweep_long_window "$root/sweeps/$sweep.yaml" "$dir/window-1000"
      done ;;
    *) echo "unknown figure $1 (4.3 4.4 4.5 6.5 6.6 6.8 7.1 acceleration exact-loop all)" >&2; exit 2 ;;
  esac
  echo "figure $1: $dir"
}

if [ "$figure" = all ]; then
  for f in 4.3 4.4 4.5 6.5 6.6 6.8 7.1 acceleration; do reproduce "$f"; done
else
  reproduce "$figure"
fi
