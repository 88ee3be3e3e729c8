# The vehicle ahead of the ego brakes hard on the Strip (northbound, middle lane), with
# reactive traffic around the ego (followers behind it must react to its braking).
name: hard_brake
network: strip
duration_s: 25
step_s: 0.1
seed: 11
warmup_s: 40
ego:
  route: nb_through
  start_lane: 2
  start_pos_m: 40
  speed_mps: 12
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: 1200}
    - {route: sb_through, vehs_per_hour: 1000}
    - {route: tropicana_eb_through, vehs_per_hour: 300}
    - {route: tropicana_wb_through, vehs_per_hour: 300}
  vehicle_types:
    - id: car
      probability: 0.85
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.5, tau: 1.0, minGap: 2.5}
    - id: taxi
      probability: 0.15
      vclass: taxi
      car_following: {model: Krauss, accel: 3.0, decel: 4.5, sigma: 0.6, tau: 0.9, minGap: 2.0, speedFactor: 1.05}
  pedestrians: {enabled: true, persons_per_hour: 150}
events:
  - id: lead                                      # a lead cruising ahead of the ego from its entry
    trigger: {type: time, at_s: 0.0}
    action: {type: spawn_vehicle, lane: ego, gap_m: {uniform: [15.0, 30.0], default: 22.0}, speed_mps: 12.0}
  - trigger: {type: time, at_s: {uniform: [4.0, 10.0], default: 6.0}}   # ... then brakes hard (or {type: gap, gap_m: 15, target: lead})
    action: {type: brake, target: lead, decel_mps2: {uniform: [3.0, 8.0], default: 6.0}, target_speed_mps: 0.0, hold_s: 4.0}
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
