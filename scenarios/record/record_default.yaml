# Default SUMO-expert recording (~140 runs, >= 20,000 windows at 0.5 s stride).
# Base scenario of every recorded run (merged with each family's ego / events / flows).
seed: 2026
stride_s: 0.5                # [s] window stride used for the index's window / tag counts
workers: 2
out: results/cache/demos/sumo_expert
bay_stop_s: [20.0, 60.0]     # [s] dwell of pickup/drop-off vehicles in the hotel bays
base:
  network: strip
  duration_s: 90
  step_s: 0.1
  warmup_s: 40
  ego: {start_pos_m: 40, speed_mps: 10}
  traffic:
    flows:
      - {route: nb_through, vehs_per_hour: 1000}
      - {route: sb_through, vehs_per_hour: 1000}
      - {route: nb_right_tropicana, vehs_per_hour: 100}
      - {route: nb_left_tropicana, vehs_per_hour: 100}
      - {route: sb_left_flamingo, vehs_per_hour: 100}
      - {route: nb_left_harmon, vehs_per_hour: 80}
      - {route: tropicana_eb_through, vehs_per_hour: 300}
      - {route: tropicana_wb_through, vehs_per_hour: 300}
      - {route: harmon_eb_through, vehs_per_hour: 250}
      - {route: harmon_wb_through, vehs_per_hour: 250}
      - {route: flamingo_eb_through, vehs_per_hour: 250}
      - {route: flamingo_wb_through, vehs_per_hour: 250}
      - {route: tropicana_eb_left, vehs_per_hour: 80}
      - {route: tropicana_wb_right, vehs_per_hour: 80}
      - {route: hotelE_curb, vehs_per_hour: 90}      # pickup / drop-off at the curbside bays
      - {route: hotelW_curb, vehs_per_hour: 90}
      - {route: hotelE_porte, vehs_per_hour: 60}     # ... and in the porte-cocheres
      - {route: hotelW_porte, vehs_per_hour: 60}
    vehicle_types:
      - id: car
        probability: 0.8
        car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.5, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
        lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.2}
      - id: taxi
        probability: 0.15
        vclass: taxi
        car_following: {model: Krauss, accel: 3.0, decel: 4.5, sigma: 0.6, tau: 0.9, minGap: 2.0, speedFactor: 1.05, speedDev: 0.1}
        lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.5}
      - id: bus
        probability: 0.05
        vclass: bus
        length_m: 12.0
        width_m: 2.5
        car_following: {model: Krauss, accel: 1.2, decel: 4.0, sigma: 0.3, tau: 1.2, minGap: 3.0, speedFactor: 0.9, speedDev: 0.05}
    pedestrians: {enabled: true, persons_per_hour: 200}

# Families: runs = how many variants; density multiplies every flow; {uniform: [lo, hi]} draws
# uniformly, {choice: [...]} picks one (cosim/scenarios/variation.py); the ego start lane always reaches
# the route's end without a lane
# change (right turns from lane 1, lefts start on the pocket edge, lane 4).
density: {choice: [0.4, 0.7, 1.0, 1.3]}
families:
  - {name: nb_mid, runs: 14, ego: {route: nb_through, start_lane: 2, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}, pedestrians_per_hour: {uniform: [50, 300]}}
  - {name: nb_lane1, runs: 8, ego: {route: nb_through, start_lane: 1, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}, pedestrians_per_hour: {uniform: [50, 300]}}
  - {name: nb_lane3, runs: 8, ego: {route: nb_through, start_lane: 3, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}}
  - {name: sb_mid, runs: 14, ego: {route: sb_through, start_lane: 2, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}, pedestrians_per_hour: {uniform: [50, 300]}}
  - {name: sb_lane1, runs: 8, ego: {route: sb_through, start_lane: 1, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}}
  - {name: sb_lane3, runs: 6, ego: {route: sb_through, start_lane: 3, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}}
  - {name: right_turn, runs: 16, ego: {route: {choice: [nb_right_harmon, sb_right_flamingo, nb_right_tropicana, sb_right_sands, nb_right_flamingo, sb_right_harmon]}, start_lane: 1, start_pos_m: {uniform: [5, 120]}, speed_mps: {uniform: [0, 12]}}, pedestrians_per_hour: {uniform: [100, 400]}}
  - {name: left_turn, runs: 16, duration_s: 60, ego: {route: {choice: [[nb_harmon_pocket, harmon_west_out], [sb_flamingo_pocket, flamingo_east_out], [nb_tropicana_pocket, tropicana_west_out], [sb_sands_pocket, sands_east_out], [nb_flamingo_pocket, flamingo_west_out], [sb_harmon_pocket, harmon_east_out]]}, start_lane: 4, start_pos_m: {uniform: [2, 30]}, speed_mps: {uniform: [0, 8]}}, pedestrians_per_hour: {uniform: [100, 400]}}
  - {name: cross_turn, runs: 8, ego: {route: {choice: [harmon_wb_right, tropicana_wb_right]}, start_lane: 1, start_pos_m: {uniform: [20, 150]}, speed_mps: {uniform: [0, 12]}}}
  - {name: cross_left, runs: 4, ego: {route: harmon_eb_left, start_lane: 2, start_pos_m: {uniform: [20, 150]}, speed_mps: {uniform: [0, 12]}}}
  - {name: hotel_curb, runs: 10, ego: {route: {choice: [hotelE_curb, hotelW_curb]}, start_lane: 1, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}, extra_flows: [{route: hotelE_curb, vehs_per_hour: 200}, {route: hotelW_curb, vehs_per_hour: 200}]}
  - {name: hotel_porte, runs: 6, ego: {route: {choice: [hotelE_porte, hotelW_porte]}, start_lane: 1, start_pos_m: {uniform: [20, 200]}, speed_mps: {uniform: [0, 14]}}, extra_flows: [{route: hotelE_porte, vehs_per_hour: 150}, {route: hotelW_porte, vehs_per_hour: 150}]}
  - name: cut_in
    runs: 14
    ego: {route: {choice: [nb_through, sb_through]}, start_lane: 2, start_pos_m: {uniform: [20, 120]}, speed_mps: {uniform: [8, 14]}}
    events:
      - {trigger: {type: time, at_s: {uniform: [2, 50]}}, action: {type: cut_in, side: {choice: [left, right]}, gap_m: {uniform: [5, 15]}, rel_speed_mps: {uniform: [-4, 0.5]}, lateral_duration_s: {uniform: [1.5, 3.5]}}}
  - name: hard_brake
    runs: 14
    ego: {route: {choice: [nb_through, sb_through]}, start_lane: 2, start_pos_m: {uniform: [20, 120]}, speed_mps: {uniform: [8, 14]}}
    events:
      - {id: lead, action: {type: spawn_vehicle, gap_m: {uniform: [15, 35]}, speed_mps: {uniform: [8, 14]}}}
      - {trigger: {type: time, at_s: {uniform: [4, 50]}}, action: {type: brake, target: lead, decel_mps2: {uniform: [3, 8]}, target_speed_mps: {choice: [0.0, 0.0, 3.0]}, hold_s: {uniform: [2, 8]}}}
