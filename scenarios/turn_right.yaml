# The ego turns right at a signalized intersection and yields to pedestrians on the crosswalk it
# crosses. It comes westbound on the Harmon cross street (east leg, curb lane 1) and turns right
# onto the northbound boulevard during the cross-street green, when the pedestrians who waited
# through the boulevard green cross the boulevard's north leg (crosswalk c1, the NB lanes the ego
# turns into). Cross traffic: the boulevard in both directions, Harmon through traffic both ways,
# the opposite cross-street left turn onto the NB lanes (permitted in the same phase), and right
# turners queued ahead of the ego.
#
# Why this turn: the harness spawns pedestrians on the walks across the boulevard
# (network.yaml pedestrian_routes), so a right turn *onto* the boulevard is the one that meets
# them. A boulevard right turn (e.g. nb_right_harmon) crosses the cross-street crosswalk, which
# nobody walks in this harness (see networks/strip/README.md).
#
# Timing (harmon offset 35, cycle 100 s, networks/strip/strip.tll.xml): the cross street is green
# and the boulevard crosswalks walk for t mod 100 in [98, 125), ped clearance until 130. The ego
# enters at warmup_s = 196 (t mod 100 = 96, all red), 83 m before the stop line at 6 m/s, behind
# the queue of the red. The green starts at t = 198, the queue discharges, and the ego reaches the
# crosswalk about 20 s after entering (t mod 100 = 15-20, measured with the expert and IDM) while
# pedestrians are still crossing.
name: turn_right
network: strip
duration_s: 35
step_s: 0.1
seed: 3
warmup_s: {uniform: [192, 200], default: 196}   # ego entry 6 s before .. at the cross-street green
ego:
  # harmon_east_in (lane 1) -> right -> nb_harmon_mid -> ... north; or the mirror image at the
  # same signal, harmon_west_in -> right -> sb_harmon_tropicana (crosswalk c4, SB lanes)
  route: {choice: [harmon_wb_right, harmon_eb_right], default: harmon_wb_right}
  start_lane: 1              # curb lane: through + right (lane 0 is the sidewalk)
  start_pos_m: {uniform: [130, 170], default: 150}   # [m] on the 232.9 m approach (150: 83 m before the stop line)
  speed_mps: {uniform: [3, 8], default: 6}   # slow enough to be inserted behind the queue
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [600, 1200], default: 900}}
    - {route: sb_through, vehs_per_hour: {uniform: [600, 1200], default: 900}}
    - {route: harmon_wb_through, vehs_per_hour: {uniform: [150, 300], default: 200}}
    - {route: harmon_eb_through, vehs_per_hour: {uniform: [150, 300], default: 300}}
    - {route: harmon_wb_right, vehs_per_hour: 60}     # right turners in the ego's lane
    - {route: harmon_eb_left, vehs_per_hour: 120}     # opposite left onto the NB lanes, same phase
    - {route: harmon_wb_left, vehs_per_hour: 80}
    - {route: nb_right_harmon, vehs_per_hour: 100}
    - {route: nb_left_harmon, vehs_per_hour: 80}
    - {route: sb_left_harmon, vehs_per_hour: 80}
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
  pedestrians: {enabled: true, persons_per_hour: {uniform: [300, 700], default: 500}}   # per walk across the boulevard
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
