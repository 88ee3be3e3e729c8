# Tiny freeway recording for tests: two short runs (a queue tail: a lead braking from 27 m/s to a
# stop; a ramp vehicle merging in front of the ego in the right lane). See record_freeway.yaml.
seed: 2027
stride_s: 0.5                # [s] window stride used for the index's window / tag counts
workers: 2
out: results/cache/demos/freeway_tiny
base:
  network: freeway
  duration_s: 25
  step_s: 0.1
  warmup_s: 45
  ego: {route: main, start_lane: 1, start_pos_m: 150, speed_mps: 25}
  traffic:
    flows:
      - {route: main, vehs_per_hour: 2100}
      - {route: main_exit, vehs_per_hour: 300}
      - {route: ramp_main, vehs_per_hour: 500}
      - {route: arterial_wb, vehs_per_hour: 600}
    vehicle_types:
      - id: car
        probability: 0.85
        car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.3, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
      - id: truck
        probability: 0.15
        vclass: truck
        length_m: 16.5
        width_m: 2.55
        car_following: {model: Krauss, accel: 1.0, decel: 4.0, sigma: 0.2, tau: 1.5, minGap: 3.0, speedFactor: 0.85, speedDev: 0.05}
        lane_change: {lcSpeedGain: 0.5, lcKeepRight: 2.0}

density: 0.8
families:
  - name: tiny_fw_queue
    runs: 1
    ego: {route: main, start_lane: 1, start_pos_m: 150, speed_mps: 27}
    events:
      - {id: front, action: {type: spawn_vehicle, gap_m: 40.0}}
      - {trigger: {type: time, at_s: 5.0}, action: {type: brake, target: front, decel_mps2: 5.0, target_speed_mps: 0.0, hold_s: 5.0}}
  - name: tiny_fw_merge
    runs: 1
    ego: {route: main_exit, start_lane: 0, start_pos_m: 850, speed_mps: 25}
    events:
      - {trigger: {type: position, route_s_m: 1020.0}, action: {type: cut_in, side: right, gap_m: 12.0, rel_speed_mps: -2.0, approach_s: 2.0, hold_s: 1.0}}
