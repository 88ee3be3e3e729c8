# The long drive: the whole corridor and back on `strip_loop` (northbound in the median-side lane
# 3 through all four signals, the north turnaround, southbound in lane 3 through all four signals
# again: 5.3 km, 8 signalized intersections, the mid-block crosswalk twice, both hotel
# frontages). The simulated counterpart of the paper's 8.5-mile real-world drive, with moderate
# reactive traffic on every movement, pickups/drop-offs and pedestrians. Lane 3 feeds the
# left-turn pockets, so the ego follows left turners that slow down and leave its lane.
#
# Loop times measured at the defaults (seed 17): the SUMO expert 548 s (strip_loop; 474 s for
# strip_loop_sb), IDM 449 s. duration_s = 720 leaves margin for slower planners; a planner that
# completes the loop ends the run with end reason `route_end`.
name: strip_route
network: strip
duration_s: 720
step_s: 0.1
seed: 17
warmup_s: 200               # [s] fills the corridor (a car needs ~170 s end to end)
ego:
  # strip_loop: nb_through + uturn_north + sb_through; strip_loop_sb: sb_through + uturn_south +
  # nb_through (networks/strip/network.yaml)
  route: {choice: [strip_loop, strip_loop_sb], default: strip_loop}
  start_lane: 3              # the lane that reaches the turnaround without a lane change
  start_pos_m: {uniform: [20, 100], default: 40}   # [m] on the first edge (nb_south / sb_north)
  speed_mps: {uniform: [6, 14], default: 10}
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [700, 1100], default: 900}}
    - {route: sb_through, vehs_per_hour: {uniform: [700, 1100], default: 900}}
    - {route: nb_right_tropicana, vehs_per_hour: 60}
    - {route: nb_left_tropicana, vehs_per_hour: 50}
    - {route: sb_right_tropicana, vehs_per_hour: 60}
    - {route: sb_left_tropicana, vehs_per_hour: 50}
    - {route: nb_right_harmon, vehs_per_hour: 60}
    - {route: nb_left_harmon, vehs_per_hour: 50}
    - {route: sb_right_harmon, vehs_per_hour: 60}
    - {route: sb_left_harmon, vehs_per_hour: 50}
    - {route: nb_right_flamingo, vehs_per_hour: 60}
    - {route: nb_left_flamingo, vehs_per_hour: 50}
    - {route: sb_right_flamingo, vehs_per_hour: 60}
    - {route: sb_left_flamingo, vehs_per_hour: 50}
    - {route: nb_right_sands, vehs_per_hour: 60}
    - {route: nb_left_sands, vehs_per_hour: 50}
    - {route: sb_right_sands, vehs_per_hour: 60}
    - {route: sb_left_sands, vehs_per_hour: 50}
    - {route: tropicana_eb_through, vehs_per_hour: 200}
    - {route: tropicana_eb_left, vehs_per_hour: 50}
    - {route: tropicana_eb_right, vehs_per_hour: 50}
    - {route: tropicana_wb_through, vehs_per_hour: 200}
    - {route: tropicana_wb_left, vehs_per_hour: 50}
    - {route: tropicana_wb_right, vehs_per_hour: 50}
    - {route: harmon_eb_through, vehs_per_hour: 200}
    - {route: harmon_eb_left, vehs_per_hour: 50}
    - {route: harmon_eb_right, vehs_per_hour: 50}
    - {route: harmon_wb_through, vehs_per_hour: 200}
    - {route: harmon_wb_left, vehs_per_hour: 50}
    - {route: harmon_wb_right, vehs_per_hour: 50}
    - {route: flamingo_eb_through, vehs_per_hour: 200}
    - {route: flamingo_eb_left, vehs_per_hour: 50}
    - {route: flamingo_eb_right, vehs_per_hour: 50}
    - {route: flamingo_wb_through, vehs_per_hour: 200}
    - {route: flamingo_wb_left, vehs_per_hour: 50}
    - {route: flamingo_wb_right, vehs_per_hour: 50}
    - {route: sands_eb_through, vehs_per_hour: 200}
    - {route: sands_eb_left, vehs_per_hour: 50}
    - {route: sands_eb_right, vehs_per_hour: 50}
    - {route: sands_wb_through, vehs_per_hour: 200}
    - {route: sands_wb_left, vehs_per_hour: 50}
    - {route: sands_wb_right, vehs_per_hour: 50}
    - {route: hotelE_curb, vehs_per_hour: 60, stop_at: bay_hotelE_curb, stop_duration_s: 30}
    - {route: hotelW_curb, vehs_per_hour: 60, stop_at: bay_hotelW_curb, stop_duration_s: 30}
    - {route: hotelE_porte, vehs_per_hour: 40, stop_at: bay_hotelE_porte, stop_duration_s: 45}
    - {route: hotelW_porte, vehs_per_hour: 40, stop_at: bay_hotelW_porte, stop_duration_s: 45}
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
  pedestrians: {enabled: true, persons_per_hour: {uniform: [100, 250], default: 150}}
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
