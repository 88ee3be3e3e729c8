# Metadata of the straight test road (hand-written; the sources are straight.nod.xml / straight.edg.xml)
name: straight
description: 1 km straight road, 3 lanes one way along +x, no junctions but a priority node at x = 500
net: straight.net.xml
additional: []
coordinates:
  frame: x east, y north [m]; netconvert offset normalization disabled, so these are the source coordinates
  road_x: [0.0, 1000.0]
  lane_width_m: 3.2
  lane_center_y: {0: -3.2, 1: 0.0, 2: 3.2}
speed_limit_mps: 15.6
middle_lane_index: 1
routes:
  main: [road_0, road_1]
ego_routes:
- name: main
  route: main
  start_lane_index: 1
  lanes: [road_0_1, road_1_1]
