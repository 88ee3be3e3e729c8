# failure: crosswalk_yield (objective value -4.0); its distinct failure's representative
# cosim search trial 96 of scenarios/pedestrian_crossing.yaml (random, seed 0, objective takeover):
# its randomizable parameters fixed to the trial's values, the planner set. Rerun it with
#   cosim run THIS_FILE --planner driveirl
name: pedestrian_crossing
network: strip
duration_s: 45
step_s: 0.1
seed: 41
warmup_s: 40
ego:
  route:
  - nb_harmon_mid
  - nb_mid_flamingo
  - nb_flamingo_pocket
  - nb_flamingo_sands
  start_lane: 1
  start_pos_m: 25.547
  speed_mps: 10.991
traffic:
  flows:
  - route: nb_through
    vehs_per_hour: 800
  - route: sb_through
    vehs_per_hour: 800
  - route: flamingo_eb_through
    vehs_per_hour: 250
  - route: flamingo_wb_through
    vehs_per_hour: 250
  vehicle_types:
  - id: car
    car_following:
      model: Krauss
      accel: 2.6
      decel: 4.5
      sigma: 0.5
      tau: 1.0
      minGap: 2.5
  pedestrians:
    enabled: true
    persons_per_hour: 380.714
events:
- id: midblock_group
  trigger:
    type: position
    route_s_m: 68.306
  action:
    type: spawn_pedestrian
    route: ped_midblock_eastbound
    speed_mps: 1.239
    count: 1
    start_m: 5.244
- id: late_crossers
  trigger:
    type: position
    route_s_m: 480.488
  action:
    type: spawn_pedestrian
    route: ped_flamingo_south_leg
    speed_mps: 1.499
    count: 2
    start_m: 2.0
planner:
  name: driveirl
  options: {}
