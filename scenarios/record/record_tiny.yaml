# Tiny recording for tests: two short runs (a through drive with a hard brake, a right turn).
# Base scenario of every recorded run (merged with each family's ego / events / flows).
seed: 2026
stride_s: 0.5                # [s] window stride used for the index's window / tag counts
workers: 2
out: results/cache/demos/sumo_expert_tiny
bay_stop_s: [20.0, 60.0]     # [s] dwell of pickup/drop-off vehicles in the hotel bays
base:
  network: strip
  duration_s: 25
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

density: 0.7
families:
  - name: tiny_brake
    runs: 1
    ego: {route: nb_through, start_lane: 2, start_pos_m: 40, speed_mps: 12}
    events:
      - {id: lead, action: {type: spawn_vehicle, gap_m: 22.0, speed_mps: 12.0}}
      - {trigger: {type: time, at_s: 6.0}, action: {type: brake, target: lead, decel_mps2: 5.0}}
  - {name: tiny_right, runs: 1, ego: {route: nb_right_harmon, start_lane: 1, start_pos_m: 60, speed_mps: 10}}
