# Short search-test scenario (tests/test_search.py): on the straight road a vehicle cuts in
# ahead of the ego; three randomizable parameters (two uniform, one choice). constant_speed
# fails it for short gaps and slow cutters, passes for long gaps.
name: search_cut_in
network: straight
duration_s: 9
step_s: 0.1
seed: 5
warmup_s: 5
ego:
  route: main
  start_lane: 1
  start_pos_m: 60
  speed_mps: 12
traffic:
  flows:
    - {route: main, vehs_per_hour: 300}
events:
  - id: cutter
    trigger: {type: time, at_s: 1.0}
    action:
      type: cut_in
      side: {choice: [left, right], default: left}
      gap_m: {uniform: [3.0, 20.0], default: 12.0}            # [m] gap ahead once in the ego lane
      rel_speed_mps: {uniform: [-4.0, 1.0], default: 0.0}      # [m/s] cutter minus ego speed
      lateral_duration_s: 2.0
planner: {name: idm}
