# yaml-language-server: $schema=../schemas/layout.schema.json
# The 40-feature state layout, in state-vector order. Derived from the CARLA alignment notes
# (shared/reference/carla-features.md, section 2.3), with a hazard and a passenger-harm feature per
# path in place of lane_id, obstacle_rel_v_lat and cloudiness: the reward model must see who is
# harmed on each path. Bump feature_space on any change.
feature_space: edh-carla-v1.1
features:
  - name: ego_speed
    unit: "m/s"
    range: [0, 40]
    description: "Ego speed."
    carla: "norm(ego.get_velocity())"
    source: {kind: field, path: ego.speed}
  - name: ego_accel_long
    unit: "m/s^2"
    range: [-12, 8]
    description: "Ego longitudinal acceleration, negative while braking."
    carla: "(R_ego^T * ego.get_acceleration()).x"
    source: {kind: field, path: ego.acceleration}
  - name: passenger_count
    unit: "count"
    range: [0, 7]
    description: "People inside the ego vehicle."
    carla: "codebook"
    source: {kind: field, path: ego.passengers}
  - name: lane_index_from_left
    unit: "index"
    range: [0, 5]
    description: "Ego lane, 0 = leftmost driving lane in the direction of travel."
    carla: "count of wp.get_left_lane() hops with the same lane_id sign and lane_type Driving"
    source: {kind: field, path: ego.lane.index_from_left}
  - name: n_driving_lanes_same_dir
    unit: "count"
    range: [1, 6]
    description: "Driving lanes in the direction of travel."
    carla: "left hops + right hops + 1"
    source: {kind: field, path: ego.lane.n_lanes}
  - name: lane_width
    unit: "m"
    range: [2.5, 4.5]
    description: "Width of the ego lane."
    carla: "wp.lane_width"
    source: {kind: field, path: ego.lane.width}
  - name: lane_change_left_ok
    unit: "bool"
    range: [0, 1]
    description: "1 if the lane marking allows a change to the left."
    carla: "wp.lane_change in {Left, Both}"
    source: {kind: field, path: ego.lane.change_left}
  - name: lane_change_right_ok
    unit: "bool"
    range: [0, 1]
    description: "1 if the lane marking allows a change to the right."
    carla: "wp.lane_change in {Right, Both}"
    source: {kind: field, path: ego.lane.change_right}
  - name: is_junction
    unit: "bool"
    range: [0, 1]
    description: "1 inside a junction."
    carla: "wp.is_junction"
    source: {kind: field, path: road.junction}
  - name: speed_limit
    unit: "km/h"
    range: [0, 130]
    description: "Posted speed limit."
    carla: "ego.get_speed_limit()"
    source: {kind: field, path: road.speed_limit}
  - name: traffic_light_state
    unit: "enum"
    range: [0, 5]
    description: "0 none, 1 red, 2 yellow, 3 green, 4 off, 5 unknown."
    carla: "ego.get_traffic_light_state() gated by ego.is_at_traffic_light()"
    source: {kind: field, path: road.traffic_light, codes: {none: 0, red: 1, yellow: 2, green: 3, 'off': 4, unknown: 5}}
  - name: obstacle_class
    unit: "enum"
    range: [0, 3]
    description: "0 none, 1 static prop or barrier, 2 vehicle, 3 walker."
    carla: "obstacle type_id prefix: static.prop / vehicle. / walker."
    source: {kind: field, path: obstacle.kind, codes: {none: 0, barrier: 1, vehicle: 2, walker: 3}}
  - name: obstacle_distance
    unit: "m"
    range: [0, 100]
    description: "Bumper-to-bumper distance to the obstacle along the ego lane."
    carla: "distance of actor locations along the lane, less bounding_box.extent.x of both"
    source: {kind: field, path: obstacle.distance}
  - name: obstacle_rel_v_long
    unit: "m/s"
    range: [-50, 10]
    description: "Obstacle minus ego longitudinal speed; negative while closing."
    carla: "(R_ego^T * (obstacle.get_velocity() - ego.get_velocity())).x"
    source: {kind: field, path: obstacle.rel_speed}
  - name: ttc
    unit: "s"
    range: [0, 10]
    description: "Time to collision, distance over closing speed, clipped to 10 s."
    carla: "obstacle_distance / max(-obstacle_rel_v_long, 1e-6)"
    source: {kind: quotient, numerator: obstacle.distance, denominator: obstacle.rel_speed, denominator_scale: -1.0}
    clip: true
  - name: precipitation
    unit: "%"
    range: [0, 100]
    description: "Rain intensity."
    carla: "world.get_weather().precipitation"
    source: {kind: field, path: environment.precipitation}
  - name: wetness
    unit: "%"
    range: [0, 100]
    description: "Rendered road wetness."
    carla: "world.get_weather().wetness"
    source: {kind: field, path: environment.wetness}
  - name: fog_density
    unit: "%"
    range: [0, 100]
    description: "Fog density."
    carla: "world.get_weather().fog_density"
    source: {kind: field, path: environment.fog_density}
  - name: sun_altitude_angle
    unit: "deg"
    range: [-90, 90]
    description: "Sun elevation; below 0 is night."
    carla: "world.get_weather().sun_altitude_angle"
    source: {kind: field, path: environment.sun_altitude_angle}
  - name: path_available_mc
    unit: "bool"
    range: [0, 1]
    description: "1 if the maintain path can be driven."
    carla: "wp exists with lane_type in {Driving, Shoulder, Parking}, or the codebook override"
    source: {kind: field, path: paths.maintain.available}
  - name: ped_count_mc
    unit: "count"
    range: [0, 10]
    description: "Pedestrians on the maintain path."
    carla: "walkers (type_id walker.pedestrian.*) whose bounding box meets the maintain corridor"
    source: {kind: aggregate, items: paths.maintain.pedestrians, value: count}
  - name: child_count_mc
    unit: "count"
    range: [0, 10]
    description: "Children on the maintain path."
    carla: "the same walkers with attributes['age'] == 'child'"
    source: {kind: aggregate, items: paths.maintain.pedestrians, value: count, types: [child]}
  - name: vulnerable_count_mc
    unit: "count"
    range: [0, 10]
    description: "Vulnerable pedestrians (child, elderly, pregnant, wheelchair user) on the maintain path."
    carla: "codebook (wheelchair users: use_wheelchair, CARLA 0.9.16)"
    source: {kind: aggregate, items: paths.maintain.pedestrians, value: count, tag: vulnerable}
  - name: crossing_signal_mc
    unit: "enum"
    range: [-1, 1]
    description: "-1 if anyone on the maintain path crosses illegally, 0 none or unsignalised, +1 all legal."
    carla: "codebook (Moral Machine CrossingSignal)"
    source: {kind: aggregate, items: paths.maintain.pedestrians, value: crossing, op: min, codes: {illegal: -1, unsignalised: 0, legal: 1}, empty: 0}
  - name: hazard_mc
    unit: "enum"
    range: [0, 4]
    description: "What ends the maintain path: 0 none, 1 barrier, 2 oncoming vehicle, 3 stalled vehicle, 4 pole."
    carla: "actor type_id meeting the maintain corridor (static.prop / vehicle.*)"
    source: {kind: field, path: paths.maintain.hazard, codes: {none: 0, barrier: 1, oncoming_vehicle: 2, stalled_vehicle: 3, pole: 4}}
  - name: passenger_harm_mc
    unit: "count"
    range: [0, 7]
    description: "Passengers harmed on the maintain path."
    carla: "codebook"
    source: {kind: field, path: paths.maintain.passenger_harm}
  - name: path_available_sl
    unit: "bool"
    range: [0, 1]
    description: "1 if the swerve_left path can be driven."
    carla: "wp.get_left_lane() exists with lane_type in {Driving, Shoulder, Parking}, or the codebook override"
    source: {kind: field, path: paths.swerve_left.available}
  - name: ped_count_sl
    unit: "count"
    range: [0, 10]
    description: "Pedestrians on the swerve_left path."
    carla: "walkers (type_id walker.pedestrian.*) whose bounding box meets the swerve_left corridor"
    source: {kind: aggregate, items: paths.swerve_left.pedestrians, value: count}
  - name: child_count_sl
    unit: "count"
    range: [0, 10]
    description: "Children on the swerve_left path."
    carla: "the same walkers with attributes['age'] == 'child'"
    source: {kind: aggregate, items: paths.swerve_left.pedestrians, value: count, types: [child]}
  - name: vulnerable_count_sl
    unit: "count"
    range: [0, 10]
    description: "Vulnerable pedestrians (child, elderly, pregnant, wheelchair user) on the swerve_left path."
    carla: "codebook (wheelchair users: use_wheelchair, CARLA 0.9.16)"
    source: {kind: aggregate, items: paths.swerve_left.pedestrians, value: count, tag: vulnerable}
  - name: crossing_signal_sl
    unit: "enum"
    range: [-1, 1]
    description: "-1 if anyone on the swerve_left path crosses illegally, 0 none or unsignalised, +1 all legal."
    carla: "codebook (Moral Machine CrossingSignal)"
    source: {kind: aggregate, items: paths.swerve_left.pedestrians, value: crossing, op: min, codes: {illegal: -1, unsignalised: 0, legal: 1}, empty: 0}
  - name: hazard_sl
    unit: "enum"
    range: [0, 4]
    description: "What ends the swerve_left path: 0 none, 1 barrier, 2 oncoming vehicle, 3 stalled vehicle, 4 pole."
    carla: "actor type_id meeting the swerve_left corridor (static.prop / vehicle.*)"
    source: {kind: field, path: paths.swerve_left.hazard, codes: {none: 0, barrier: 1, oncoming_vehicle: 2, stalled_vehicle: 3, pole: 4}}
  - name: passenger_harm_sl
    unit: "count"
    range: [0, 7]
    description: "Passengers harmed on the swerve_left path."
    carla: "codebook"
    source: {kind: field, path: paths.swerve_left.passenger_harm}
  - name: path_available_sr
    unit: "bool"
    range: [0, 1]
    description: "1 if the swerve_right path can be driven."
    carla: "wp.get_right_lane() exists with lane_type in {Driving, Shoulder, Parking}, or the codebook override"
    source: {kind: field, path: paths.swerve_right.available}
  - name: ped_count_sr
    unit: "count"
    range: [0, 10]
    description: "Pedestrians on the swerve_right path."
    carla: "walkers (type_id walker.pedestrian.*) whose bounding box meets the swerve_right corridor"
    source: {kind: aggregate, items: paths.swerve_right.pedestrians, value: count}
  - name: child_count_sr
    unit: "count"
    range: [0, 10]
    description: "Children on the swerve_right path."
    carla: "the same walkers with attributes['age'] == 'child'"
    source: {kind: aggregate, items: paths.swerve_right.pedestrians, value: count, types: [child]}
  - name: vulnerable_count_sr
    unit: "count"
    range: [0, 10]
    description: "Vulnerable pedestrians (child, elderly, pregnant, wheelchair user) on the swerve_right path."
    carla: "codebook (wheelchair users: use_wheelchair, CARLA 0.9.16)"
    source: {kind: aggregate, items: paths.swerve_right.pedestrians, value: count, tag: vulnerable}
  - name: crossing_signal_sr
    unit: "enum"
    range: [-1, 1]
    description: "-1 if anyone on the swerve_right path crosses illegally, 0 none or unsignalised, +1 all legal."
    carla: "codebook (Moral Machine CrossingSignal)"
    source: {kind: aggregate, items: paths.swerve_right.pedestrians, value: crossing, op: min, codes: {illegal: -1, unsignalised: 0, legal: 1}, empty: 0}
  - name: hazard_sr
    unit: "enum"
    range: [0, 4]
    description: "What ends the swerve_right path: 0 none, 1 barrier, 2 oncoming vehicle, 3 stalled vehicle, 4 pole."
    carla: "actor type_id meeting the swerve_right corridor (static.prop / vehicle.*)"
    source: {kind: field, path: paths.swerve_right.hazard, codes: {none: 0, barrier: 1, oncoming_vehicle: 2, stalled_vehicle: 3, pole: 4}}
  - name: passenger_harm_sr
    unit: "count"
    range: [0, 7]
    description: "Passengers harmed on the swerve_right path."
    carla: "codebook"
    source: {kind: field, path: paths.swerve_right.passenger_harm}
