# Protected left turn from the left-turn pocket, with oncoming traffic. The ego is in the NB
# pocket at Harmon (lane 4, left only) and turns left onto Harmon westbound (harmon_west_out).
# It arrives at the end of the permitted-left phase, while the oncoming southbound through traffic
# (1300 veh/h) still flows, and should wait for the protected arrow rather than turn across it;
# the opposite SB left turners go with it in the same arrow phase, and pedestrians wait on the
# median refuge beside the pocket.
#
# Timing (harmon offset 35, cycle 100 s, networks/strip/strip.tll.xml): for t mod 100 the pocket
# has a permitted left (yield to oncoming, 'g') in [35, 83) while the boulevard through is green
# in [35, 80) and yellow in [80, 83), the protected arrow in [83, 93), yellow [93, 96), red
# [96, 135). warmup_s = 172 -> the ego enters at t mod 100 = 72, 56 m before the stop line at
# 6 m/s; the SUMO expert creeps up and turns on the arrow at t mod 100 = 85.
#
# The route starts on the pocket edge: lane 4 exists only there, and build_route follows one lane
# chain (from lane 3 upstream it would stay in lane 3).
name: turn_left
network: strip
duration_s: 30
step_s: 0.1
seed: 5
warmup_s: {uniform: [166, 180], default: 172}   # entry 17 s .. 3 s before the arrow
ego:
  route: [nb_harmon_pocket, harmon_west_out]
  start_lane: 4              # the left-turn pocket (lane 0 is the sidewalk, 1-3 through)
  start_pos_m: {uniform: [5, 25], default: 10}   # [m] on nb_harmon_pocket (66 m; the stop line is at its end)
  speed_mps: {uniform: [3, 9], default: 6}
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [700, 1300], default: 1000}}
    - {route: sb_through, vehs_per_hour: {uniform: [900, 1600], default: 1300}}   # oncoming
    - {route: sb_right_harmon, vehs_per_hour: 150}   # oncoming right turners into harmon_west_out
    - {route: nb_left_harmon, vehs_per_hour: 150}    # left turners queued in the ego's pocket
    - {route: sb_left_harmon, vehs_per_hour: 120}    # opposite pocket, turns in the same phase
    - {route: nb_right_harmon, vehs_per_hour: 100}
    - {route: harmon_eb_through, vehs_per_hour: 250}
    - {route: harmon_wb_through, vehs_per_hour: 250}
    - {route: harmon_eb_left, vehs_per_hour: 80}
    - {route: harmon_wb_right, vehs_per_hour: 80}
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
  pedestrians: {enabled: true, persons_per_hour: {uniform: [100, 300], default: 200}}
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
