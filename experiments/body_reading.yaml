# the other reading of Table I's "robot front height 7.5 cm" (models/amos2/README.md): the
# same robot in a lower stance whose front stands 7.5 cm high (belly clearance 4 mm), against
# the nominal stance's 11.9 cm; at the robustness study's heights and randomisation. the
# stance comes from the motor mapping (femur 15 deg higher, tibia 24 deg less bent), so in
# swing and stance alike the legs keep their Table I lengths and servos.
name: body_reading
scenario: ../scenarios/step_13cm.yaml
heights: [0.11, 0.13]
vary:
  variant:
    - name: front_7.5cm
      set: [controller.motors.ctr.mid_deg=60, controller.motors.fti.mid_deg=-86]
trials: 20
seed: 2012
randomize:
  start_distance_m: 0.03
  lateral_offset_m: 0.03
  yaw_deg: 3.0
  cpg_phase: true
  sensor_noise: 0.02
