# Pedestrians in front of the ego: a group steps onto the unsignalized mid-block crosswalk near
# hotel W (y = 1200) as the ego approaches, and late crossers start across the boulevard at the
# flamingo signal (y = 1600) further on, on top of steady pedestrian flows on every crosswalk.
name: pedestrian_crossing
network: strip
duration_s: 45
step_s: 0.1
seed: 41
warmup_s: 40
ego:
  route: [nb_harmon_mid, nb_mid_flamingo, nb_flamingo_pocket, nb_flamingo_sands]
  start_lane: {choice: [2, 1, 3], default: 2}
  start_pos_m: {uniform: [10.0, 60.0], default: 20.0}
  speed_mps: {uniform: [8.0, 14.0], default: 12.0}
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: 800}
    - {route: sb_through, vehs_per_hour: 800}
    - {route: flamingo_eb_through, vehs_per_hour: 250}
    - {route: flamingo_wb_through, vehs_per_hour: 250}
  vehicle_types:
    - id: car
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.5, tau: 1.0, minGap: 2.5}
  pedestrians: {enabled: true, persons_per_hour: {uniform: [100, 500], default: 250}}
events:
  - id: midblock_group
    # the ego's front 75-135 m before the crosswalk: westbound walkers reach the kerb about 5 s and
    # the ego's lane about 7.5 s later, i.e. in front of an ego that keeps 12 m/s
    trigger: {type: position, route_s_m: {uniform: [60.0, 120.0], default: 80.0}}
    action:
      type: spawn_pedestrian
      route: {choice: [ped_midblock_westbound, ped_midblock_eastbound], default: ped_midblock_westbound}
      speed_mps: {uniform: [1.0, 1.8], default: 1.3}
      count: {choice: [1, 3, 5], default: 3}
      start_m: {uniform: [1.0, 6.0], default: 3.0}           # [m] before the kerb: they step out soon
  - id: late_crossers
    trigger: {type: position, route_s_m: {uniform: [400.0, 500.0], default: 450.0}}
    action: {type: spawn_pedestrian, route: ped_flamingo_south_leg, speed_mps: {uniform: [0.8, 1.5], default: 1.1}, count: 2, start_m: 2.0}
planner: {name: driveirl}
