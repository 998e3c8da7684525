# which module matters at which height: the paper sweep with each part of the reactive
# climbing control switched off in turn (5 controllers x 5 heights x 20 trials = 500 trials).
name: ablation
scenario: ../scenarios/step_13cm.yaml
heights: [0.09, 0.10, 0.11, 0.12, 0.13]
vary:
  variant:
    - {name: full}
    - {name: no_bjc, set: [controller.bjc.enabled=false]}
    - {name: no_searching, set: [controller.lrc.searching.enabled=false]}
    - {name: no_elevator, set: [controller.lrc.elevator.enabled=false]}
    - name: locomotion_only
      set: [controller.bjc.enabled=false, controller.lrc.searching.enabled=false,
            controller.lrc.elevator.enabled=false]
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
reference: references/goldschmidt2012.yaml
reference_cells: {variant: full}   # the paper measured the full controller only
