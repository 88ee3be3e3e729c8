# Metadata of the freeway network (hand-written; the sources are written by make_sources.py)
name: freeway
description: '2.5 km 3-lane one-way freeway along +x at 29.06 m/s (65 mph) with an on-ramp and a 350 m acceleration
  lane at x = 1000, an exit at x = 2500, then a 2+2-lane arterial at 20.12 m/s (45 mph) to x = 3700'
net: freeway.net.xml
additional: []
coordinates:
  frame: x east, y north [m]; netconvert offset normalization disabled, so these are the source coordinates
  reference_line_y: 5.4          # left border of the eastbound carriageway (spreadType right)
  lane_width_m: 3.6
  lane_center_y: {0: -3.6, 1: 0.0, 2: 3.6}   # eastbound 3-lane edges (main_in, main_out)
  acceleration_lane_center_y: -7.2           # main_merge lane 0
  freeway_x: [0.0, 2500.0]
  arterial_x: [2500.0, 3700.0]
freeway:
  speed_limit_mps: 29.06
  edges: [main_in, main_merge, main_out]
  through_lane_indices: [0, 1, 2]     # on main_in and main_out; on main_merge they are 1, 2, 3
  middle_lane_index: 1
  on_ramp: {edge: ramp, speed_limit_mps: 20.12, joins: main_merge_0, gore_x_m: 1000.0, length_m: 554.6}
  acceleration_lane: {lane: main_merge_0, x_m: [1001.5, 1346.0], ends: true}
  exit: {edge: exit, speed_limit_mps: 20.12, from_lane: main_out_0, diverge_x_m: 2500.0, length_m: 554.7}
arterial:
  speed_limit_mps: 20.12
  eb_edges: [art_eb]       # continues freeway lanes 1 and 2 as its lanes 0 and 1
  wb_edges: [art_wb]       # the opposite carriageway (north of a 2 m median), ends at x = 2500
  lanes_per_direction: 2
intersections: []          # no signals and no at-grade intersections
routes:
  main: [main_in, main_merge, main_out, art_eb]       # the main line, then the arterial
  main_exit: [main_in, main_merge, main_out, exit]    # the main line, out at the exit
  ramp_main: [ramp, main_merge, main_out, art_eb]     # on-ramp -> main line (merges from the acceleration lane)
  ramp_exit: [ramp, main_merge, main_out, exit]
  arterial_eb: [art_eb]
  arterial_wb: [art_wb]
ego_routes:
- name: main
  route: main
  start_lane_index: 1      # the middle lane: y = 0 from x = 0 to 3700
  lanes: [main_in_1, main_merge_2, main_out_1, art_eb_0]
- name: main_left
  route: main
  start_lane_index: 2
  lanes: [main_in_2, main_merge_3, main_out_2, art_eb_1]
- name: main_right
  route: main_exit
  start_lane_index: 0      # the right lane past the acceleration lane, out at the exit
  lanes: [main_in_0, main_merge_1, main_out_0, exit_0]
- name: arterial_eb
  route: arterial_eb
  start_lane_index: 0
  lanes: [art_eb_0]
- name: arterial_wb
  route: arterial_wb
  start_lane_index: 1
  lanes: [art_wb_1]
