# Stop-and-go waves in dense northbound traffic: the vehicle ahead of the ego brakes to a crawl or
# a stop, pulls away, and does it again, three times (chained with `after` triggers), while dense
# reactive traffic fills every lane around the ego (followers and neighbours react to its speed).
name: stop_and_go
network: strip
duration_s: 45
step_s: 0.1
seed: 21
warmup_s: 40
ego:
  route: nb_through
  start_lane: 2
  start_pos_m: {uniform: [30.0, 120.0], default: 40.0}
  speed_mps: {uniform: [6.0, 12.0], default: 10.0}
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [1400, 2000], default: 1700}}
    - {route: sb_through, vehs_per_hour: 1400}
    - {route: nb_right_tropicana, vehs_per_hour: 150}
    - {route: nb_left_tropicana, vehs_per_hour: 150}
    - {route: tropicana_eb_through, vehs_per_hour: 300}
    - {route: tropicana_wb_through, vehs_per_hour: 300}
  vehicle_types:
    - id: car
      probability: 0.85
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.6, tau: 1.0, minGap: 2.5, speedDev: 0.1}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.2}
    - id: taxi
      probability: 0.15
      vclass: taxi
      car_following: {model: Krauss, accel: 3.0, decel: 4.5, sigma: 0.7, tau: 0.9, minGap: 2.0, speedFactor: 1.05}
      lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.5}
  pedestrians: {enabled: true, persons_per_hour: 150}
events:
  - id: lead                                   # the wave maker, cruising ahead of the ego
    action: {type: spawn_vehicle, lane: ego, gap_m: {uniform: [12.0, 30.0], default: 20.0}, speed_mps: 10.0}
  - id: wave1
    trigger: {type: time, at_s: {uniform: [3.0, 8.0], default: 5.0}}
    action: {type: brake, target: lead, decel_mps2: {uniform: [2.0, 5.0], default: 3.5}, target_speed_mps: {uniform: [0.0, 3.0], default: 1.0}, hold_s: {uniform: [1.0, 4.0], default: 2.0}}
  - id: wave2
    trigger: {type: after, event: wave1, when: done, delay_s: {uniform: [4.0, 8.0], default: 6.0}}
    action: {type: brake, target: lead, decel_mps2: {uniform: [2.0, 5.0], default: 4.0}, target_speed_mps: 0.0, hold_s: {uniform: [1.0, 4.0], default: 3.0}}
  - id: wave3
    trigger: {type: after, event: wave2, when: done, delay_s: {uniform: [4.0, 8.0], default: 5.0}}
    action: {type: brake, target: lead, decel_mps2: {uniform: [2.0, 5.0], default: 3.0}, target_speed_mps: {uniform: [0.0, 3.0], default: 2.0}, hold_s: {uniform: [1.0, 4.0], default: 2.0}}
planner: {name: driveirl}
