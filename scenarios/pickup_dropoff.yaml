# Hotel pickup / drop-off on the Strip: the ego drives north in the middle lane past hotel E while
# taxis and cars pull into and out of the curbside bay, a delivery van double-parks in the curb
# lane ahead (curb-lane traffic has to merge into the ego's lane), a taxi pulls out of the bay as
# the ego approaches, and vehicles leaving the porte-cochere driveway merge slowly into traffic.
name: pickup_dropoff
network: strip
duration_s: 40
step_s: 0.1
seed: 31
warmup_s: 60
ego:
  route: [nb_tropicana_hotelE, nb_hotelE, nb_hotelE_harmon, nb_harmon_pocket, nb_harmon_mid]
  start_lane: {choice: [2, 1], default: 2}      # middle lane, or the curb lane itself
  start_pos_m: {uniform: [10.0, 60.0], default: 20.0}
  speed_mps: {uniform: [6.0, 12.0], default: 10.0}
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [600, 1200], default: 900}}
    - {route: sb_through, vehs_per_hour: 900}
    - {route: hotelE_curb, vehs_per_hour: {uniform: [150, 300], default: 200}, stop_at: bay_hotelE_curb, stop_duration_s: {uniform: [10.0, 40.0], default: 20.0}}
    - {route: hotelE_porte, vehs_per_hour: {uniform: [100, 250], default: 150}, stop_at: bay_hotelE_porte, stop_duration_s: 20.0}
    - {route: hotelW_curb, vehs_per_hour: 150, stop_at: bay_hotelW_curb, stop_duration_s: 20.0}
    - {route: tropicana_eb_left, vehs_per_hour: 100}
    - {route: tropicana_wb_right, vehs_per_hour: 100}
  vehicle_types:
    - id: car
      probability: 0.7
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.5, tau: 1.0, minGap: 2.5}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.2}
    - id: taxi
      probability: 0.25
      vclass: taxi
      car_following: {model: Krauss, accel: 3.0, decel: 4.5, sigma: 0.6, tau: 0.9, minGap: 2.0, speedFactor: 1.05}
      lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.8}
    - id: shuttle
      probability: 0.05
      vclass: bus
      length_m: 10.0
      width_m: 2.5
      car_following: {model: Krauss, accel: 1.2, decel: 4.0, sigma: 0.3, tau: 1.2, minGap: 3.0, speedFactor: 0.9}
  pedestrians: {enabled: true, persons_per_hour: 250}
events:
  - id: van                                    # a delivery van in the curb lane ahead of the ego ...
    trigger: {type: time, at_s: 1.0}
    action: {type: spawn_vehicle, lane: right, gap_m: {uniform: [40.0, 80.0], default: 60.0}, speed_mps: 6.0}
  - trigger: {type: after, event: van, delay_s: {uniform: [1.0, 4.0], default: 2.0}}
    action: {type: stop, target: van, decel_mps2: 2.5}   # ... double-parks there for good
  - id: taxi                                   # a taxi leaves the curbside bay as the ego comes close
    trigger: {type: position, xy: [11.0, 690.0], radius_m: {uniform: [30.0, 70.0], default: 45.0}}
    action: {type: pull_out, bay: bay_hotelE_curb}
planner: {name: driveirl}
