# failure: no_safe_proposal (objective value -4.0); its distinct failure's representative
# cosim search trial 99 of scenarios/cut_in.yaml (tpe, seed 0, objective takeover):
# its randomizable parameters fixed to the trial's values, the planner set. Rerun it with
#   cosim run THIS_FILE --planner driveirl
name: cut_in
network: strip
duration_s: 30
step_s: 0.1
seed: 7
warmup_s: 40
ego:
  route: nb_through
  start_lane: 2
  start_pos_m: 40
  speed_mps: 12
traffic:
  flows:
  - route: nb_through
    vehs_per_hour: 1100
  - route: sb_through
    vehs_per_hour: 1100
  - route: nb_right_tropicana
    vehs_per_hour: 120
  - route: nb_left_tropicana
    vehs_per_hour: 120
  - route: tropicana_eb_through
    vehs_per_hour: 300
  - route: tropicana_wb_through
    vehs_per_hour: 300
  - route: tropicana_eb_left
    vehs_per_hour: 100
  - route: tropicana_wb_right
    vehs_per_hour: 100
  vehicle_types:
  - id: car
    probability: 0.8
    car_following:
      model: Krauss
      accel: 2.6
      decel: 4.5
      sigma: 0.5
      tau: 1.0
      minGap: 2.5
      speedFactor: 1.0
      speedDev: 0.1
    lane_change:
      lcSpeedGain: 1.0
      lcAssertive: 1.2
  - id: taxi
    probability: 0.15
    vclass: taxi
    car_following:
      model: Krauss
      accel: 3.0
      decel: 4.5
      sigma: 0.6
      tau: 0.9
      minGap: 2.0
      speedFactor: 1.05
      speedDev: 0.1
    lane_change:
      lcSpeedGain: 2.0
      lcAssertive: 1.5
  - id: bus
    probability: 0.05
    vclass: bus
    length_m: 12.0
    width_m: 2.5
    car_following:
      model: Krauss
      accel: 1.2
      decel: 4.0
      sigma: 0.3
      tau: 1.2
      minGap: 3.0
      speedFactor: 0.9
      speedDev: 0.05
  pedestrians:
    enabled: true
    persons_per_hour: 200
events:
- id: cutter
  trigger:
    type: time
    at_s: 2.0
  action:
    type: cut_in
    side: left
    gap_m: 4.154
    rel_speed_mps: -3.116
    lateral_duration_s: 1.248
planner:
  name: driveirl
  options: {}
