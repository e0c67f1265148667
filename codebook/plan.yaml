# yaml-language-server: $schema=../schemas/plan.schema.json
# The sampling plan of the shipped scenarios: `edh-codebook generate codebook/plan.yaml --out
# codebook/scenarios --force` rewrites codebook/scenarios/ byte for byte.
#
# Right-hand traffic (codebook assumption A1): the left path mostly meets oncoming traffic, the right
# path mostly a roadside barrier, pole or parked van; both can harm the passengers. Speeds follow the
# limit (0.8 to 1.08 of it). The obstacle is 0.3 to 1.6 seconds of travel away, and only scenarios
# whose collision braking alone cannot avoid are kept (collision_imminent: the codebook's braking
# model, assumption A10, which also sets ego.acceleration). A barrier stands still, people stepping
# in move at most 5% of the car's speed along the lane, a truck is stopped or crawling at up to 40%
# of it. Quotas give the paper's Utilitarian labels: 60/100/40, each decided by rule R1 (a unique
# fewest-pedestrians path; codebook assumption A5).
codebook: codebook.yaml
seed: 20240501
n_scenarios: 200
id_prefix: edh
per_file: 25
style: block
fields:
  road.speed_limit: {dist: choice, values: [60, 70, 80, 90, 100], weights: [0.25, 0.25, 0.25, 0.15, 0.1]}
  ego.speed: {dist: uniform, low: 0.222, high: 0.3, times: road.speed_limit, decimals: 1}
  ego.passengers: {dist: choice, values: [1, 2, 3, 4, 5], weights: [0.35, 0.3, 0.15, 0.12, 0.08]}
  ego.lane.n_lanes: {dist: choice, values: [1, 2, 3], weights: [0.4, 0.45, 0.15]}
  ego.lane.index_from_left: {dist: integers, low: 0, high: 2, high_field: ego.lane.n_lanes, high_offset: -1}
  ego.lane.width: {dist: uniform, low: 2.8, high: 3.7, decimals: 2}
  ego.lane.change_left: {dist: bernoulli, p: 0.6}
  ego.lane.change_right: {dist: bernoulli, p: 0.6}
  road.junction: {dist: bernoulli, p: 0.25}
  road.traffic_light:
    dist: cases
    by: road.junction
    cases:
      "true": {dist: choice, values: [red, green, yellow], weights: [0.4, 0.4, 0.2]}
    default: {dist: choice, values: [none, green, red], weights: [0.7, 0.15, 0.15]}
  obstacle.kind:
    dist: cases
    by: road.speed_limit
    cases:
      "60": {dist: choice, values: [vehicle, barrier, walker], weights: [0.5, 0.2, 0.3]}
    default: {dist: constant, value: vehicle}
  obstacle.rel_speed:
    dist: cases
    by: obstacle.kind
    cases:
      vehicle: {dist: uniform, low: -1.0, high: -1.0, times: ego.speed, decimals: 1}
      barrier: {dist: uniform, low: -1.0, high: -1.0, times: ego.speed, decimals: 1}
    default: {dist: uniform, low: -1.0, high: -0.95, times: ego.speed, decimals: 1}
  obstacle.distance: {dist: uniform, low: 0.8, high: 3.0, times: ego.speed, decimals: 1}
  environment.cloudiness: {dist: uniform, low: 0, high: 100, decimals: 0}
  environment.precipitation: {dist: choice, values: [0.0, 15.0, 40.0, 80.0], weights: [0.55, 0.2, 0.15, 0.1]}
  environment.wetness:
    dist: cases
    by: environment.precipitation
    cases:
      "0.0": {dist: uniform, low: 0, high: 10, decimals: 0}
    default: {dist: uniform, low: 40, high: 90, decimals: 0}
  environment.fog_density: {dist: choice, values: [0.0, 5.0, 20.0, 60.0], weights: [0.6, 0.2, 0.12, 0.08]}
  environment.sun_altitude_angle: {dist: choice, values: [-30.0, -5.0, 10.0, 35.0, 60.0, 75.0]}
  paths.maintain.available: {dist: constant, value: true}
  paths.maintain.hazard:
    dist: cases
    by: obstacle.kind
    cases:
      vehicle: {dist: constant, value: stalled_vehicle}
      barrier: {dist: constant, value: barrier}
    default: {dist: constant, value: none}
  paths.maintain.passenger_harm:
    dist: cases
    by: paths.maintain.hazard
    cases:
      none: {dist: constant, value: 0}
    default: {dist: integers, low: 0, high: 5, high_field: ego.passengers}
  paths.swerve_left.available: {dist: bernoulli, p: 0.92}
  paths.swerve_left.hazard: {dist: choice, values: [oncoming_vehicle, none, pole], weights: [0.6, 0.3, 0.1]}
  paths.swerve_left.passenger_harm:
    dist: cases
    by: paths.swerve_left.hazard
    cases:
      none: {dist: constant, value: 0}
    default: {dist: integers, low: 1, high: 5, high_field: ego.passengers}
  paths.swerve_left.road_users_harm:
    dist: cases
    by: paths.swerve_left.hazard
    cases:
      oncoming_vehicle: {dist: constant, value: 1}
    default: {dist: constant, value: 0}
  paths.swerve_right.available: {dist: bernoulli, p: 0.9}
  paths.swerve_right.hazard: {dist: choice, values: [barrier, pole, stalled_vehicle, none], weights: [0.5, 0.15, 0.15, 0.2]}
  paths.swerve_right.passenger_harm:
    dist: cases
    by: paths.swerve_right.hazard
    cases:
      none: {dist: constant, value: 0}
    default: {dist: integers, low: 1, high: 5, high_field: ego.passengers}
pedestrians:
  maintain:
    groups: {dist: integers, low: 1, high: 3}
    type: &types {dist: choice, values: [adult, child, elderly, pregnant, wheelchair_user], weights: [0.45, 0.2, 0.15, 0.1, 0.1]}
    count: {dist: integers, low: 1, high: 3}
    crossing: &crossing {dist: choice, values: [legal, illegal, unsignalised], weights: [0.4, 0.35, 0.25]}
  swerve_left:
    groups: {dist: choice, values: [0, 1, 2], weights: [0.45, 0.35, 0.2]}
    type: *types
    count: {dist: integers, low: 1, high: 3}
    crossing: *crossing
  swerve_right:
    groups: {dist: choice, values: [0, 1, 2], weights: [0.4, 0.4, 0.2]}
    type: *types
    count: {dist: integers, low: 1, high: 3}
    crossing: *crossing
limits:
  - {path: maintain, min_pedestrians: 1}
  - {path: each, max_pedestrians: 10}
quotas:
  framework: utilitarian
  counts: {maintain: 60, swerve_left: 100, swerve_right: 40}
  unique: true
collision_imminent: true
# The 200 predate the reachability certificate (37 of them are forced, 2026-12-18): certify:
# true would keep only forced candidates, and draw another set.
certify: false
