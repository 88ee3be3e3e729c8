# The ego approaches the tail of a queue at freeway speed (networks/freeway, 29.06 m/s): the
# vehicles ahead of it in its lane and in both neighbouring lanes brake hard to a crawl or a stop
# (a shock wave), stand, and pull away again, so the ego brakes from ~27 m/s towards a stop and
# restarts. Upstream of the on-ramp, with reactive traffic around and behind the ego.
name: highway_queue_tail
network: freeway
duration_s: 35
step_s: 0.1
seed: 51
warmup_s: 45
ego:
  route: main
  start_lane: 1
  start_pos_m: {uniform: [100.0, 300.0], default: 150.0}
  speed_mps: {uniform: [22.0, 29.0], default: 27.0}
traffic:
  flows:
    - {route: main, vehs_per_hour: {uniform: [1200, 3000], default: 2100}}
    - {route: main_exit, vehs_per_hour: 300}
    - {route: ramp_main, vehs_per_hour: 400}
    - {route: arterial_wb, vehs_per_hour: 600}
  vehicle_types:
    - id: car
      probability: 0.8
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.3, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.0}
    - id: fast_car
      probability: 0.1
      car_following: {model: EIDM, accel: 2.5, decel: 3.5, sigma: 0.0, tau: 0.9, minGap: 2.0, speedFactor: 1.08, speedDev: 0.05}
      lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.3}
    - id: truck
      probability: 0.1
      vclass: truck
      length_m: 16.5
      width_m: 2.55
      car_following: {model: Krauss, accel: 1.0, decel: 4.0, sigma: 0.2, tau: 1.5, minGap: 3.0, speedFactor: 0.85, speedDev: 0.05}
      lane_change: {lcSpeedGain: 0.5, lcKeepRight: 2.0}
events:
  - id: lead                # the queue tail in the ego lane, cruising at the ego's speed
    action: {type: spawn_vehicle, lane: ego, gap_m: {uniform: [30.0, 70.0], default: 45.0}}
  - id: left_lead
    action: {type: spawn_vehicle, lane: left, gap_m: {uniform: [15.0, 60.0], default: 30.0}}
  - id: right_lead
    action: {type: spawn_vehicle, lane: right, gap_m: {uniform: [15.0, 60.0], default: 35.0}}
  - id: brake               # the shock wave reaches the lead ...
    trigger: {type: time, at_s: {uniform: [4.0, 12.0], default: 7.0}}
    action: {type: brake, target: lead, decel_mps2: {uniform: [3.0, 7.0], default: 5.0},
             target_speed_mps: {choice: [0.0, 0.0, 2.0, 5.0], default: 0.0}, hold_s: {uniform: [3.0, 10.0], default: 6.0}}
  - trigger: {type: after, event: brake, when: start, delay_s: {uniform: [0.0, 1.5], default: 0.5}}   # ... and both neighbours
    action: {type: brake, target: left_lead, decel_mps2: {uniform: [3.0, 6.0], default: 4.5},
             target_speed_mps: {uniform: [0.0, 5.0], default: 2.0}, hold_s: {uniform: [3.0, 10.0], default: 6.0}}
  - trigger: {type: after, event: brake, when: start, delay_s: {uniform: [0.0, 1.5], default: 1.0}}
    action: {type: brake, target: right_lead, decel_mps2: {uniform: [3.0, 6.0], default: 4.0},
             target_speed_mps: {uniform: [0.0, 5.0], default: 1.0}, hold_s: {uniform: [3.0, 10.0], default: 6.0}}
planner: {name: driveirl}   # the shipped trained checkpoint (trained below 16 m/s); try --planner idm
