# Evening Strip density: heavy flows on every boulevard and cross-street movement, pickups and
# drop-offs at both hotels (curbside bays on the boulevard and the porte-cochere driveway loops),
# and many pedestrians on every crosswalk over the boulevard. The ego drives northbound in the
# middle lane through Tropicana and Harmon (and the hotel E frontage with its curb bay) in
# stop-and-go traffic. Tests car following in dense queues, merging bay vehicles and crossing
# pedestrians over several signal cycles.
#
# Demand is sized to stay below gridlock (networks/strip/README.md: one vehicle every 6 s on
# every route locks the signalized junctions): the boulevard carries about 1,600 veh/h per
# direction at Harmon, each cross street about 800 veh/h (both ways). Pedestrians are limited by
# the unsignalized mid-block crosswalk, where they have priority: 400/h per walk kept it occupied
# and the corridor locked after about 10 min. Checked with --time-to-teleport -1 (the harness's
# setting) for 600 s, also at the top of the ranges (1500 veh/h, 300 persons/h): 0 teleports, no
# vehicle stuck in a junction; the ego (IDM) covers ~990 m in the 150 s run.
name: dense_traffic
network: strip
duration_s: 150
step_s: 0.1
seed: 21
warmup_s: 300               # [s] fills the corridor (a car needs ~170 s end to end)
ego:
  route: nb_through
  start_lane: 2
  start_pos_m: {uniform: [20, 120], default: 40}
  speed_mps: {uniform: [4, 12], default: 8}
traffic:
  flows:
    # boulevard through
    - {route: nb_through, vehs_per_hour: {uniform: [1200, 1500], default: 1400}}
    - {route: sb_through, vehs_per_hour: {uniform: [1200, 1500], default: 1400}}
    # boulevard turns at every signal
    - {route: nb_right_tropicana, vehs_per_hour: 90}
    - {route: nb_left_tropicana, vehs_per_hour: 70}
    - {route: sb_right_tropicana, vehs_per_hour: 90}
    - {route: sb_left_tropicana, vehs_per_hour: 70}
    - {route: nb_right_harmon, vehs_per_hour: 90}
    - {route: nb_left_harmon, vehs_per_hour: 70}
    - {route: sb_right_harmon, vehs_per_hour: 90}
    - {route: sb_left_harmon, vehs_per_hour: 70}
    - {route: nb_right_flamingo, vehs_per_hour: 90}
    - {route: nb_left_flamingo, vehs_per_hour: 70}
    - {route: sb_right_flamingo, vehs_per_hour: 90}
    - {route: sb_left_flamingo, vehs_per_hour: 70}
    - {route: nb_right_sands, vehs_per_hour: 90}
    - {route: nb_left_sands, vehs_per_hour: 70}
    - {route: sb_right_sands, vehs_per_hour: 90}
    - {route: sb_left_sands, vehs_per_hour: 70}
    # cross streets: through and turns onto the boulevard
    - {route: tropicana_eb_through, vehs_per_hour: 250}
    - {route: tropicana_eb_left, vehs_per_hour: 70}
    - {route: tropicana_eb_right, vehs_per_hour: 70}
    - {route: tropicana_wb_through, vehs_per_hour: 250}
    - {route: tropicana_wb_left, vehs_per_hour: 70}
    - {route: tropicana_wb_right, vehs_per_hour: 70}
    - {route: harmon_eb_through, vehs_per_hour: 250}
    - {route: harmon_eb_left, vehs_per_hour: 70}
    - {route: harmon_eb_right, vehs_per_hour: 70}
    - {route: harmon_wb_through, vehs_per_hour: 250}
    - {route: harmon_wb_left, vehs_per_hour: 70}
    - {route: harmon_wb_right, vehs_per_hour: 70}
    - {route: flamingo_eb_through, vehs_per_hour: 250}
    - {route: flamingo_eb_left, vehs_per_hour: 70}
    - {route: flamingo_eb_right, vehs_per_hour: 70}
    - {route: flamingo_wb_through, vehs_per_hour: 250}
    - {route: flamingo_wb_left, vehs_per_hour: 70}
    - {route: flamingo_wb_right, vehs_per_hour: 70}
    - {route: sands_eb_through, vehs_per_hour: 250}
    - {route: sands_eb_left, vehs_per_hour: 70}
    - {route: sands_eb_right, vehs_per_hour: 70}
    - {route: sands_wb_through, vehs_per_hour: 250}
    - {route: sands_wb_left, vehs_per_hour: 70}
    - {route: sands_wb_right, vehs_per_hour: 70}
    # hotel pickups / drop-offs (each stops in its bay, then merges back)
    - {route: hotelE_curb, vehs_per_hour: 120, stop_at: bay_hotelE_curb, stop_duration_s: 40}
    - {route: hotelW_curb, vehs_per_hour: 120, stop_at: bay_hotelW_curb, stop_duration_s: 40}
    - {route: hotelE_porte, vehs_per_hour: 90, stop_at: bay_hotelE_porte, stop_duration_s: 60}
    - {route: hotelW_porte, vehs_per_hour: 90, stop_at: bay_hotelW_porte, stop_duration_s: 60}
  vehicle_types:
    - id: car
      probability: 0.75
      car_following: {model: Krauss, accel: 2.6, decel: 4.5, sigma: 0.5, tau: 1.0, minGap: 2.5, speedFactor: 1.0, speedDev: 0.1}
      lane_change: {lcSpeedGain: 1.0, lcAssertive: 1.2}
    - id: taxi
      probability: 0.18
      vclass: taxi
      car_following: {model: Krauss, accel: 3.0, decel: 4.5, sigma: 0.6, tau: 0.9, minGap: 2.0, speedFactor: 1.05, speedDev: 0.1}
      lane_change: {lcSpeedGain: 2.0, lcAssertive: 1.5}
    - id: bus
      probability: 0.07
      vclass: bus
      length_m: 12.0
      width_m: 2.5
      car_following: {model: Krauss, accel: 1.2, decel: 4.0, sigma: 0.3, tau: 1.2, minGap: 3.0, speedFactor: 0.9, speedDev: 0.05}
  pedestrians: {enabled: true, persons_per_hour: {uniform: [150, 300], default: 250}}   # per walk across the boulevard (10 walks)
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
