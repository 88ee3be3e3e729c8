# SUMO-expert demonstrations on the freeway (networks/freeway: 29.06 m/s main line, on-ramp with an
# acceleration lane, exit, 20.12 m/s arterial), so that the demonstrations cover 0-30 m/s (the strip's
# record_default.yaml stays below 15.6 m/s): free flow at speed in every lane, car following with
# lead speed changes, cut-ins, ramp merges, queue tails (29 m/s to a stop and away again), dense
# traffic at the merge and the 29 -> 20 m/s transition onto the arterial. 55 runs of 60-90 s.
# Base scenario of every recorded run (merged with each family's ego / events / flows).
seed: 2027
stride_s: 0.5                # [s] window stride used for the index's window / tag counts
workers: 2
out: results/cache/demos/freeway
base:
  network: freeway
  duration_s: 90
  step_s: 0.1
  warmup_s: 45               # [s] the main line fills to x ~ 1300 m
  ego: {route: main, start_lane: 1, start_pos_m: 150, speed_mps: 25}
  traffic:
    flows:
      - {route: main, vehs_per_hour: 2100}         # 3 lanes
      - {route: main_exit, vehs_per_hour: 300}
      - {route: ramp_main, vehs_per_hour: 500}
      - {route: ramp_exit, vehs_per_hour: 100}
      - {route: arterial_wb, vehs_per_hour: 600}
    vehicle_types:
      - id: car
        probability: 0.75
        car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.3, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
        lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.1}
      - id: fast_car
        probability: 0.15
        car_following: {model: EIDM, accel: 2.5, decel: 3.5, sigma: 0.0, tau: 0.9, minGap: 2.0, speedFactor: 1.08, speedDev: 0.05}
        lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.3}
      - id: truck
        probability: 0.10
        vclass: truck
        length_m: 16.5
        width_m: 2.55
        car_following: {model: Krauss, accel: 1.0, decel: 4.0, sigma: 0.2, tau: 1.5, minGap: 3.0, speedFactor: 0.85, speedDev: 0.05}
        lane_change: {lcSpeedGain: 0.5, lcKeepRight: 2.0}

# Families: runs = how many variants; density multiplies every flow (2100 veh/h x 1.6 = 3360 veh/h
# on the main line at the top); {uniform: [lo, hi]} draws uniformly, {choice: [...]} picks one
# (cosim/scenarios/variation.py). Every ego route is drivable without a lane change
# (networks/freeway/network.yaml ego_routes). Event ids are not `lead` so that targets name the
# scripted vehicle, not whichever vehicle is ahead at the time.
density: {choice: [0.5, 0.8, 1.0, 1.3]}
families:
  # free flow at speed (light traffic), each lane; the right lane passes the merge zone and leaves at the exit
  - {name: fw_free_mid, runs: 5, density: {choice: [0.3, 0.5, 0.7]}, ego: {route: main, start_lane: 1, start_pos_m: {uniform: [50, 400]}, speed_mps: {uniform: [20, 29]}}}
  - {name: fw_free_left, runs: 3, density: {choice: [0.3, 0.5, 0.7]}, ego: {route: main, start_lane: 2, start_pos_m: {uniform: [50, 400]}, speed_mps: {uniform: [20, 29]}}}
  - {name: fw_free_right, runs: 4, density: {choice: [0.3, 0.5, 0.7]}, ego: {route: main_exit, start_lane: 0, start_pos_m: {uniform: [50, 400]}, speed_mps: {uniform: [20, 29]}}}
  # car following: a lead slows down (to 10-22 m/s), speeds up again, then slows once more
  - name: fw_follow
    runs: 8
    ego: {route: main, start_lane: {choice: [1, 2]}, start_pos_m: {uniform: [50, 300]}, speed_mps: {uniform: [22, 29]}}
    events:
      - {id: front, action: {type: spawn_vehicle, gap_m: {uniform: [25, 60]}, speed_mps: {uniform: [22, 29]}, hold_s: {uniform: [3, 10]}}}
      - {id: slow1, trigger: {type: time, at_s: {uniform: [12, 25]}}, action: {type: brake, target: front, decel_mps2: {uniform: [1.0, 3.0]}, target_speed_mps: {uniform: [10, 22]}, hold_s: {uniform: [4, 12]}}}
      - {trigger: {type: after, event: slow1, when: done, delay_s: {uniform: [8, 20]}}, action: {type: brake, target: front, decel_mps2: {uniform: [1.5, 4.0]}, target_speed_mps: {uniform: [8, 20]}, hold_s: {uniform: [3, 8]}}}
  # cut-ins ahead of the ego at speed
  - name: fw_cut_in
    runs: 8
    ego: {route: main, start_lane: 1, start_pos_m: {uniform: [50, 400]}, speed_mps: {uniform: [22, 29]}}
    events:
      - {trigger: {type: time, at_s: {uniform: [2, 40]}}, action: {type: cut_in, side: {choice: [left, right]}, gap_m: {uniform: [8, 30]}, rel_speed_mps: {uniform: [-5, 1]}, lateral_duration_s: {uniform: [1.5, 4.0]}, hold_s: 1.0}}
  # ramp merges: the ego in the right lane past the acceleration lane, a scripted merger and the ramp's own traffic
  - name: fw_merge
    runs: 6
    duration_s: {uniform: [60, 75]}
    ego: {route: main_exit, start_lane: 0, start_pos_m: {uniform: [400, 850]}, speed_mps: {uniform: [20, 28]}}
    extra_flows: [{route: ramp_main, vehs_per_hour: {uniform: [200, 500]}}]
    events:
      - {trigger: {type: position, route_s_m: {uniform: [1010, 1060]}}, action: {type: cut_in, side: right, gap_m: {uniform: [6, 25]}, rel_speed_mps: {uniform: [-5, 3]}, lateral_duration_s: {uniform: [2.0, 4.0]}, approach_s: {uniform: [1.0, 3.0]}, hold_s: 1.0}}
  # queue tails: the vehicles ahead in all three lanes brake to 0-5 m/s, stand, and pull away again
  - name: fw_queue_tail
    runs: 8
    ego: {route: main, start_lane: 1, start_pos_m: {uniform: [50, 300]}, speed_mps: {uniform: [24, 29]}}
    events:
      - {id: front, action: {type: spawn_vehicle, lane: ego, gap_m: {uniform: [30, 70]}}}
      - {id: front_left, action: {type: spawn_vehicle, lane: left, gap_m: {uniform: [15, 60]}}}
      - {id: front_right, action: {type: spawn_vehicle, lane: right, gap_m: {uniform: [15, 60]}}}
      - {id: wave, trigger: {type: time, at_s: {uniform: [5, 30]}}, action: {type: brake, target: front, decel_mps2: {uniform: [3.0, 7.0]}, target_speed_mps: {choice: [0.0, 0.0, 0.0, 2.0, 5.0]}, hold_s: {uniform: [3, 15]}}}
      - {trigger: {type: after, event: wave, when: start, delay_s: {uniform: [0.0, 1.5]}}, action: {type: brake, target: front_left, decel_mps2: {uniform: [3.0, 6.0]}, target_speed_mps: {uniform: [0, 5]}, hold_s: {uniform: [3, 15]}}}
      - {trigger: {type: after, event: wave, when: start, delay_s: {uniform: [0.0, 1.5]}}, action: {type: brake, target: front_right, decel_mps2: {uniform: [3.0, 6.0]}, target_speed_mps: {uniform: [0, 5]}, hold_s: {uniform: [3, 15]}}}
  # dense traffic: heavy main line and ramp demand, congestion at the merge
  - {name: fw_dense, runs: 5, density: {choice: [1.4, 1.6]}, ego: {route: main_exit, start_lane: 0, start_pos_m: {uniform: [300, 700]}, speed_mps: {uniform: [15, 25]}}, extra_flows: [{route: ramp_main, vehs_per_hour: 300}]}
  # the 29.06 -> 20.12 m/s transition from the freeway onto the arterial, and the arterial itself
  - {name: fw_to_arterial, runs: 3, ego: {route: [main_out, art_eb], start_lane: {choice: [1, 2]}, start_pos_m: {uniform: [100, 900]}, speed_mps: {uniform: [22, 29]}}}
  - {name: art_eb, runs: 3, duration_s: 60, ego: {route: arterial_eb, start_lane: {choice: [0, 1]}, start_pos_m: {uniform: [20, 300]}, speed_mps: {uniform: [10, 20]}}}
  - {name: art_wb, runs: 2, duration_s: 60, ego: {route: arterial_wb, start_lane: {choice: [0, 1]}, start_pos_m: {uniform: [20, 300]}, speed_mps: {uniform: [10, 20]}}}
