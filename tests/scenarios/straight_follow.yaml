# Fast test scenario: the straight road, light traffic, a lead that brakes hard.
name: straight_follow
network: straight
duration_s: 20
step_s: 0.1
seed: 3
warmup_s: 5
ego:
  route: main
  start_lane: 1
  start_pos_m: 60
  speed_mps: 10
traffic:
  flows:
    - {route: main, vehs_per_hour: 900}
events:
  - {id: lead, action: {type: spawn_vehicle, gap_m: 20}}
  - {trigger: {type: time, at_s: 6}, action: {type: brake, target: lead, decel_mps2: 5.0}}
planner: {name: idm}
