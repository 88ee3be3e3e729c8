# The ego starts at standstill in a queue at a red light and pulls away when it turns green.
# Northbound middle lane (2) at Tropicana: the ego stands in the queue that fills the 66 m
# approach edge (nb_tropicana_pocket) during the red, with cars stopped ahead of it and beside it;
# the queue discharges at the green and the ego must start up behind it, cross the intersection
# (and its crosswalks) and accelerate to the speed limit. (On insertion the harness clears its own
# lane from 30 m behind to 15 m ahead of the ego, so about 3 cars stay ahead in lane 2; later
# arrivals queue up behind.)
#
# Timing: tropicana has offset 0 in a 100 s cycle (networks/strip/strip.tll.xml), so the NB
# through movement is green for t mod 100 in [0, 45), yellow [45, 48) and red [48, 100).
# warmup_s = 195 -> the ego enters at t = 195 (mod 100 = 95: NB red, cross-street yellow), the NB
# green starts at t = 200, i.e. 5 s after the ego enters (the randomized warmup_s in [190, 198]
# keeps the light red at entry and green 2-10 s later); the queue (about 9 cars in lane 2 at
# 1800 veh/h) has built up since t = 148. The next NB red at Tropicana is at t = 248 (ego time
# 53 s); Harmon (offset 35) is green for NB from t = 235 to 280.
name: start_from_stop
network: strip
duration_s: 45
step_s: 0.1
seed: 5
warmup_s: {uniform: [190, 198], default: 195}   # red at entry, green 2-10 s later
ego:
  # nb_through from the Tropicana approach on, to past Flamingo
  route: [nb_tropicana_pocket, nb_tropicana_hotelE, nb_hotelE, nb_hotelE_harmon, nb_harmon_pocket,
          nb_harmon_mid, nb_mid_flamingo]
  start_lane: 2              # middle through lane
  # (30-35 m: inserted in 6 of 6 seeds; further upstream, on nb_south, the harness often fails to
  # insert a standing ego in front of moving traffic)
  start_pos_m: {uniform: [30, 36], default: 30}   # [m] on nb_tropicana_pocket: 36 m before the stop line (at 65 m)
  speed_mps: 0.0
traffic:
  flows:
    - {route: nb_through, vehs_per_hour: {uniform: [1500, 2000], default: 1800}}   # fills the approach during the red
    - {route: sb_through, vehs_per_hour: 1000}
    - {route: nb_right_tropicana, vehs_per_hour: 120}
    - {route: nb_left_tropicana, vehs_per_hour: 120}
    - {route: sb_left_tropicana, vehs_per_hour: 100}
    - {route: tropicana_eb_through, vehs_per_hour: 300}
    - {route: tropicana_wb_through, vehs_per_hour: 300}
    - {route: tropicana_eb_left, vehs_per_hour: 100}
    - {route: tropicana_wb_right, vehs_per_hour: 100}
    - {route: hotelE_curb, vehs_per_hour: 60, stop_at: bay_hotelE_curb, stop_duration_s: 30}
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
  pedestrians: {enabled: true, persons_per_hour: {uniform: [100, 300], default: 200}}
planner: {name: driveirl}   # the shipped trained checkpoint; try --planner idm
