#!/usr/bin/env bash
# runs the shipped studies and refreshes their committed results under experiments/results/:
# the paper sweep, the ablation, the limit search and the randomised sweep (with its compare).
# usage: scripts/studies.sh [paper|ablation|limit|randomised|robustness|engines|steps|terrain|figures|tuning|adaptive|hindlegs|extensions|gaits|trunk|footcontact|bjamp|passes|walks ...]
# (default: all but tuning, the probes that chose the bjc settings)
# expects a Release build in build/ (scripts/setup.sh makes one)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/amosclimb
results=experiments/results
mkdir -p "$results" out
studies=("$@")
((${#studies[@]})) || studies=(paper ablation limit randomised robustness engines steps terrain figures)

# keeps a study's tables and plot: summary.csv, summary.json and its png
keep() {
  local name=$1 dir=$2 png=${3:-success_rate.png}
  cp "$dir/summary.csv" "$results/${name}_summary.csv"
  cp "$dir/summary.json" "$results/${name}_summary.json"
  [[ -f $dir/$png ]] && cp "$dir/$png" "$results/${name}.png"
  return 0
}

sweep() {
  local name=$1
  rm -rf "out/$name"
  SECONDS=0
  "$bin" sweep "experiments/$name.yaml" --out "out/$name" | tee "out/$name.txt"
  echo "$name: ${SECONDS} s wall" | tee -a "out/$name.txt"
}

# a sweep of experiments/NAME.yaml into out/OUT with --set for each further argument
# (the same cells and seeds whatever is set: settings compare trial by trial)
sweep_with() {
  local name=$1 out=$2 args=()
  shift 2
  for s in "$@"; do args+=(--set "$s"); done
  rm -rf "out/$out"
  SECONDS=0
  "$bin" sweep "experiments/$name.yaml" "${args[@]}" --out "out/$out" | tee "out/$out.txt"
  echo "$out: ${SECONDS} s wall" | tee -a "out/$out.txt"
}

# each experiment given, once per entry of the array candidates ("NAME SET SET ..."), then a
# table pairing the candidates trial by trial (results/EXP.md and .csv)
sweep_candidates() {
  local exp c cname csets runs
  for exp in "$@"; do
    runs=()
    for c in "${candidates[@]}"; do
      read -r cname csets <<< "$c"
      # shellcheck disable=SC2086  # one --set per word
      sweep_with "$exp" "${exp}_$cname" $csets
      runs+=("$cname=out/${exp}_$cname")
    done
    /usr/bin/python3 scripts/paired_table.py "${runs[@]}" --csv "$results/$exp.csv" \
      | tee "$results/$exp.md"
  done
}

for study in "${studies[@]}"; do
  case $study in
    paper)
      sweep paper_sweep
      keep paper_sweep out/paper_sweep
      cp out/paper_sweep.txt "$results/paper_sweep_table.txt" ;;
    passes)
      # the paper sweep and the robustness study with 32 friction passes (the key's most),
      # beside the default 8 on the same seeds (docs/studies/friction_passes.md)
      [[ -f out/paper_sweep/summary.json ]] || sweep paper_sweep
      sweep_with paper_sweep paper_sweep_passes32 world.ode.friction_passes=32
      keep paper_sweep_passes32 out/paper_sweep_passes32
      "$bin" compare out/paper_sweep out/paper_sweep_passes32 \
        | tee "$results/paper_sweep_passes32_compare.txt"
      /usr/bin/python3 scripts/paired_table.py passes8=out/paper_sweep \
        passes32=out/paper_sweep_passes32 | tee "$results/paper_sweep_passes32_paired.md"
      sweep_with robustness robustness_passes32 world.ode.friction_passes=32
      keep robustness_passes32 out/robustness_passes32 ;;
    walks)
      # the flat walk's heading: both engines, three ode step sizes (docs/studies/walk_heading.md)
      sweep walk_heading
      keep walk_heading out/walk_heading
      /usr/bin/python3 scripts/walk_table.py out/walk_heading | tee "$results/walk_heading.md" ;;
    footcontact)
      # the feet's loads walking flat (which chose the comparator's loads), then the paper
      # sweep under the comparator beside the default threshold (docs/design/foot-contact.md)
      for seed in 1 2 3; do
        "$bin" run scenarios/walk_flat.yaml --seed "$seed" --set sensors.noise=0.02 \
          --trace "out/walk_flat_loads_$seed.csv"
      done
      /usr/bin/python3 scripts/foot_loads.py out/walk_flat_loads_{1,2,3}.csv \
        | tee "$results/foot_contact_loads.txt"
      [[ -f out/paper_sweep/summary.json ]] || sweep paper_sweep
      sweep foot_contact
      keep foot_contact out/foot_contact
      cp out/foot_contact.txt "$results/foot_contact_table.txt"
      "$bin" compare out/paper_sweep out/foot_contact | tee "$results/foot_contact_vs_threshold.txt" ;;
    adaptive)
      # the learning runs of the adaptive controller beside the reactive one on the same seeds
      sweep adaptive_learning
      sweep adaptive_reactive
      /usr/bin/python3 scripts/learning_curve.py out/adaptive_learning out/adaptive_reactive \
        --csv "$results/adaptive_learning_curve.csv" | tee "$results/adaptive_learning_curve.md" ;;
    hindlegs)
      # the hind-leg adjustment (docs/studies/hind_legs.md): every candidate setting on the
      # training set (flat ground, 9-12 cm), then the chosen setting and the adjustment off on
      # the held-out heights; each table pairs the settings trial by trial (the same starts)
      p=controller.params
      candidates=(
        "off $p.hind_legs=0"
        "ext15 $p.hind_ctr_deg=-15 $p.hind_fti_deg=12.5 $p.middle_tc_deg=0"
        "ext30 $p.hind_ctr_deg=-30 $p.hind_fti_deg=25 $p.middle_tc_deg=0"
        "ext45 $p.hind_ctr_deg=-45 $p.hind_fti_deg=40 $p.middle_tc_deg=0"
        "ext30_reach20 $p.hind_ctr_deg=-30 $p.hind_fti_deg=25 $p.middle_tc_deg=20"
        "ext45_reach20 $p.hind_ctr_deg=-45 $p.hind_fti_deg=40 $p.middle_tc_deg=20"
        "ext60_reach20 $p.hind_ctr_deg=-60 $p.hind_fti_deg=55 $p.middle_tc_deg=20"
        "ext45_reach35 $p.hind_ctr_deg=-45 $p.hind_fti_deg=40 $p.middle_tc_deg=35"
      )
      sweep_candidates hind_legs_walk hind_legs_training
      sweep_with hind_legs_held_out hind_legs_held_out_off "$p.hind_legs=0"
      sweep_with hind_legs_held_out hind_legs_held_out
      keep hind_legs_held_out out/hind_legs_held_out
      /usr/bin/python3 scripts/paired_table.py off=out/hind_legs_held_out_off \
        on=out/hind_legs_held_out --csv "$results/hind_legs_held_out.csv" \
        | tee "$results/hind_legs_held_out.md" ;;
    extensions)
      # the adaptive controller with its extensions on against the reactive one
      # (docs/studies/adaptive_extensions.md): limit, ablation, robustness at 13 cm
      rm -rf out/limit_adaptive
      "$bin" limit experiments/limit_adaptive.yaml --out out/limit_adaptive \
        | grep -v '^\[' | tee out/limit_adaptive.txt
      keep limit_adaptive out/limit_adaptive
      cp out/limit_adaptive/limit.json "$results/limit_adaptive.json"
      cp out/limit_adaptive.txt "$results/limit_adaptive_table.txt"
      sweep adaptive_ablation
      keep adaptive_ablation out/adaptive_ablation
      cp out/adaptive_ablation.txt "$results/adaptive_ablation_table.txt"
      "$bin" compare out/adaptive_ablation --by variant | tee "$results/adaptive_ablation_compare.txt"
      all_on=(controller.type=adaptive controller.params.initial_weight=2.0
              world.trunk_material.enabled=true)
      sweep_with robustness_review robustness_review_reactive
      sweep_with robustness_review robustness_review_adaptive "${all_on[@]}"
      "$bin" compare out/robustness_review_reactive out/robustness_review_adaptive \
        | tee "$results/robustness_review_compare.txt"
      for c in reactive adaptive; do
        keep "robustness_review_$c" "out/robustness_review_$c"
        cp "out/robustness_review_$c.txt" "$results/robustness_review_${c}_table.txt"
      done
      rm -rf out/robustness_13cm_adaptive
      "$bin" sweep experiments/robustness.yaml --heights 0.13 --out out/robustness_13cm_adaptive \
        $(printf -- '--set %s ' "${all_on[@]}") | tee out/robustness_13cm_adaptive.txt
      keep robustness_13cm_adaptive out/robustness_13cm_adaptive
      cp out/robustness_13cm_adaptive.txt "$results/robustness_13cm_adaptive_table.txt"
      "$bin" compare "$results/robustness_summary.json" out/robustness_13cm_adaptive/summary.json \
        | grep -v '^only in A' | tee "$results/robustness_13cm_compare.txt"
      sweep learning_extensions
      sweep learning_extensions_reactive
      /usr/bin/python3 scripts/learning_curve.py out/learning_extensions \
        out/learning_extensions_reactive --csv "$results/learning_extensions_curve.csv" \
        | tee "$results/learning_extensions_curve.md" ;;
    gaits)
      # climbing in the wave, tetrapod and tripod gaits; both controllers on the same seeds
      for controller in reactive adaptive; do
        sweep_with gaits "gaits_$controller" controller.type=$controller
        keep "gaits_$controller" "out/gaits_$controller"
        cp "out/gaits_$controller.txt" "$results/gaits_${controller}_table.txt"
        "$bin" compare "out/gaits_$controller" --by controller.gait \
          | tee "$results/gaits_${controller}_by_gait.txt"
      done
      "$bin" compare out/gaits_reactive out/gaits_adaptive | tee "$results/gaits_compare.txt" ;;
    trunk)
      # the switchable trunk underside with the adaptive controller
      sweep trunk_material
      keep trunk_material out/trunk_material
      cp out/trunk_material.txt "$results/trunk_material_table.txt"
      "$bin" compare out/trunk_material --by variant | tee "$results/trunk_material_by_variant.txt" ;;
    bjamp)
      # the backbone amplitude (docs/studies/backbone_amplitude.md): every candidate rise rate
      # on the training set (flat ground in three gaits, 9-12 cm), then the chosen setting on
      # and off on the held-out heights (14-17 cm); the tables pair the settings trial by trial
      p=controller.params
      candidates=(
        "off $p.bj_adapt=0"
        "rise0.5 $p.bj_rise_deg_s=0.5"
        "rise1 $p.bj_rise_deg_s=1"
        "rise2 $p.bj_rise_deg_s=2"
        "rise4 $p.bj_rise_deg_s=4"
      )
      sweep_candidates backbone_amplitude_walk backbone_amplitude_training
      sweep_with backbone_amplitude_held_out backbone_amplitude_held_out_off "$p.bj_adapt=0"
      sweep_with backbone_amplitude_held_out backbone_amplitude_held_out_on
      keep backbone_amplitude_held_out out/backbone_amplitude_held_out_on
      /usr/bin/python3 scripts/paired_table.py off=out/backbone_amplitude_held_out_off \
        on=out/backbone_amplitude_held_out_on --csv "$results/backbone_amplitude_held_out.csv" \
        | tee "$results/backbone_amplitude_held_out.md"
      /usr/bin/python3 scripts/bj_failures.py out/backbone_amplitude_held_out_on \
        | tee "$results/backbone_amplitude_failures.md" ;;
    ablation)
      sweep ablation
      keep ablation out/ablation
      cp out/ablation.txt "$results/ablation_table.txt" ;;
    limit)
      rm -rf out/limit
      "$bin" limit experiments/limit.yaml --out out/limit | tee out/limit.txt
      keep limit out/limit
      cp out/limit/limit.json "$results/limit.json"
      cp out/limit.txt "$results/limit_table.txt" ;;
    randomised)
      [[ -f out/paper_sweep/summary.json ]] || sweep paper_sweep
      sweep randomised
      keep randomised out/randomised
      "$bin" compare out/paper_sweep out/randomised | tee "$results/randomised_vs_nominal.txt" ;;
    robustness)
      sweep robustness
      keep robustness out/robustness
      /usr/bin/python3 build/share/amosclimb/scripts/plot_cells.py out/robustness "$results/robustness.png"
      cp out/robustness.txt "$results/robustness_table.txt"
      sweep robustness_step_friction
      keep robustness_step_friction out/robustness_step_friction
      cp out/robustness_step_friction.txt "$results/robustness_step_friction_table.txt"
      sweep body_reading
      keep body_reading out/body_reading
      cp out/body_reading.txt "$results/body_reading_table.txt" ;;
    engines)
      [[ -f out/paper_sweep/summary.json ]] || sweep paper_sweep
      sweep paper_sweep_mujoco
      keep paper_sweep_mujoco out/paper_sweep_mujoco
      cp out/paper_sweep_mujoco.txt "$results/paper_sweep_mujoco_table.txt"
      "$bin" compare out/paper_sweep out/paper_sweep_mujoco | tee "$results/ode_vs_mujoco.txt"
      sweep mujoco_sensitivity
      keep mujoco_sensitivity out/mujoco_sensitivity
      cp out/mujoco_sensitivity.txt "$results/mujoco_sensitivity_table.txt"
      sweep mujoco_noslip
      cp out/mujoco_noslip.txt "$results/mujoco_noslip_table.txt"
      sweep mujoco_sensitivity_coulomb
      cp out/mujoco_sensitivity_coulomb.txt "$results/mujoco_sensitivity_coulomb_table.txt"
      sweep mujoco_spring_mass
      cp out/mujoco_spring_mass.txt "$results/mujoco_spring_mass_table.txt" ;;
    terrain)
      sweep terrain
      keep terrain out/terrain
      /usr/bin/python3 build/share/amosclimb/scripts/plot_cells.py out/terrain "$results/terrain.png"
      cp out/terrain.txt "$results/terrain_table.txt"
      sweep terrain_mujoco
      keep terrain_mujoco out/terrain_mujoco
      cp out/terrain_mujoco.txt "$results/terrain_mujoco_table.txt"
      "$bin" compare out/terrain out/terrain_mujoco | tee "$results/terrain_ode_vs_mujoco.txt" ;;
    steps)
      # is each engine converged in its step? (README "Two engines")
      sweep step_convergence
      cp out/step_convergence/summary.csv "$results/step_convergence_summary.csv"
      cp out/step_convergence.txt "$results/step_convergence_table.txt"
      sweep mujoco_substep
      cp out/mujoco_substep.txt "$results/mujoco_substep_table.txt"
      sweep mujoco_substep_fine
      cp out/mujoco_substep_fine.txt "$results/mujoco_substep_fine_table.txt"
      # the 13 cm trials of the 2 ms cell again at 0.5 ms, from the same seeds and draws
      /usr/bin/python3 scripts/paired_rerun.py out/step_convergence h0.130_mujoco_2ms_ \
        --base world.mujoco.substep=0.002 --set world.mujoco.substep=0.0005 \
        | tee "$results/paired_substep_13cm.txt" ;;
    figures)
      # seed 1 of the 13 cm scenario: a frame at 45 s (middle legs on top) and its fig. 5 plot
      rm -rf out/figures && mkdir -p out/figures
      "$bin" render scenarios/step_13cm.yaml --seed 1 --out out/figures --size 640x360 --aa 2 \
        --fps 0.0222222 --duration 90
      cp out/figures/frame_000001.png experiments/figures/climb_13cm.png
      "$bin" run scenarios/step_13cm.yaml --seed 1 --trace out/figures/climb_13cm.csv
      /usr/bin/python3 scripts/plot_trace.py out/figures/climb_13cm.csv \
        experiments/figures/fig5_13cm.png ;;
    tuning)
      for f in experiments/tuning/bjc_*.yaml; do
        name=$(basename "$f" .yaml)
        rm -rf "out/tuning/$name"
        "$bin" sweep "$f" --out "out/tuning/$name" | tee "$results/tuning/${name}_table.txt"
      done ;;
    *) echo "studies.sh: unknown study '$study'" >&2; exit 2 ;;
  esac
done
