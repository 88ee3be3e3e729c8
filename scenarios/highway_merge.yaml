# Ramp traffic merges into the ego's lane: the ego drives the freeway's right lane (networks/freeway,
# 29.06 m/s) past the on-ramp at x = 1000 m, where the ramp (20.12 m/s) joins through a 350 m
# acceleration lane that ends at x = 1346 m. A scripted ramp vehicle appears in the acceleration
# lane beside or ahead of the ego and merges in front of it at a set gap and relative speed, while
# the ramp's background flow merges as reactive SUMO drivers do (also ahead of or beside the ego).
name: highway_merge
network: freeway
duration_s: 30
step_s: 0.1
seed: 41
warmup_s: 45
ego:
  route: main_exit          # main line right lane: main_in_0 -> main_merge_1 -> main_out_0 -> exit
  start_lane: 0
  start_pos_m: {uniform: [550.0, 800.0], default: 650.0}
  speed_mps: {uniform: [20.0, 28.0], default: 25.0}
traffic:
  flows:
    - {route: main, vehs_per_hour: {uniform: [1200, 3000], default: 2100}}
    - {route: main_exit, vehs_per_hour: 300}
    - {route: ramp_main, vehs_per_hour: {uniform: [300, 1000], default: 600}}
    - {route: ramp_exit, vehs_per_hour: 100}
    - {route: arterial_wb, vehs_per_hour: 600}
  vehicle_types:
    - id: car
      probability: 0.75
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.3, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.2}
    - id: fast_car
      probability: 0.15
      car_following: {model: EIDM, accel: 2.5, decel: 3.5, sigma: 0.0, tau: 0.9, minGap: 2.0, speedFactor: 1.08, speedDev: 0.05}
      lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.5}
    - id: truck
      probability: 0.10
      vclass: truck
      length_m: 16.5
      width_m: 2.55
      car_following: {model: Krauss, accel: 1.0, decel: 4.0, sigma: 0.2, tau: 1.5, minGap: 3.0, speedFactor: 0.85, speedDev: 0.05}
      lane_change: {lcSpeedGain: 0.5, lcKeepRight: 2.0}
events:
  - id: merger              # appears in the acceleration lane (right of the ego on main_merge) and merges in
    trigger: {type: position, route_s_m: {uniform: [1010.0, 1060.0], default: 1020.0}}   # [m] ego on main_merge
    action:
      type: cut_in
      side: right
      gap_m: {uniform: [6.0, 25.0], default: 12.0}              # [m] ahead of the ego once merged
      rel_speed_mps: {uniform: [-5.0, 3.0], default: -2.0}      # [m/s] merger minus ego speed (> 0: from beside)
      lateral_duration_s: {uniform: [2.0, 4.0], default: 3.0}
      approach_s: {uniform: [1.0, 3.0], default: 2.0}           # [s] in the acceleration lane before it changes
      hold_s: 1.0                                               # [s] at ego speed + rel_speed_mps once in, then free
planner: {name: driveirl}   # the shipped trained checkpoint (trained below 16 m/s); try --planner idm
