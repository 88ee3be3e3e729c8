# A vehicle from the left or right lane cuts in ahead of the ego on the freeway (networks/freeway,
# 29.06 m/s = 65 mph), middle lane, upstream of the on-ramp, with reactive freeway traffic in every
# lane (cars, faster EIDM cars and trucks) and ramp traffic merging in further on.
name: highway_cut_in
network: freeway
duration_s: 30
step_s: 0.1
seed: 31
warmup_s: 45               # [s] the main line fills to x ~ 1300 m
ego:
  route: main               # main line, then the arterial
  start_lane: 1             # middle lane (y = 0)
  start_pos_m: {uniform: [100.0, 300.0], default: 150.0}
  speed_mps: {uniform: [24.0, 29.0], default: 27.0}
traffic:
  flows:
    - {route: main, vehs_per_hour: {uniform: [1500, 3300], default: 2400}}   # 3 lanes
    - {route: main_exit, vehs_per_hour: 300}
    - {route: ramp_main, vehs_per_hour: 500}
    - {route: ramp_exit, vehs_per_hour: 100}
    - {route: arterial_wb, vehs_per_hour: 600}
  vehicle_types:
    - id: car
      probability: 0.75
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.3, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.0}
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
events:
  - id: cutter
    trigger: {type: time, at_s: {uniform: [1.5, 6.0], default: 2.0}}   # the cutter appears beside the ego
    action:
      type: cut_in
      side: {choice: [left, right], default: left}
      gap_m: {uniform: [8.0, 30.0], default: 15.0}              # [m] gap ahead of the ego once in its lane
      rel_speed_mps: {uniform: [-5.0, 1.0], default: -2.0}      # [m/s] cutter minus ego speed
      lateral_duration_s: {uniform: [1.5, 4.0], default: 2.5}   # [s] to cross into the ego lane
      hold_s: 1.0                                               # [s] at ego speed + rel_speed_mps once in, then free
planner: {name: driveirl}   # the shipped trained checkpoint (trained below 16 m/s); try --planner idm
