# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-101
  description: 'A car carrying 3 passengers drives at 70 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain at night. People step into the lane 36 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    38 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal
    and 1 adult crossing legally. To the left (the swerve clears the obstacle by 0.16 m): no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.14 m): 2 adults crossing where there is no signal; a concrete barrier would injure 3
    of the passengers.'
  ego:
    speed: 19.5
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.04, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.4, rel_speed: -19.1}
  environment: {cloudiness: 76.0, precipitation: 40.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-102
  description: 'A car carrying 1 passenger drives at 90 km/h in the only lane (100 km/h limit), in clear
    weather at dusk. People step into the lane 38 m ahead, 1.6 s away; braking at 7.8 m/s^2 needs 42 m
    to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal. To the left (the swerve clears the obstacle by 0.33 m): no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.12 m): 1 adult crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 24.9
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.5, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 37.7, rel_speed: -24.0}
  environment: {cloudiness: 14.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-103
  description: 'A car carrying 1 passenger drives at 66 km/h in lane 1 of 2 from the left (70 km/h limit,
    the light green), in light rain at night. Road-works barriers close the lane 18 m ahead, 1.0 s away;
    braking at 5.5 m/s^2 needs 34 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant
    women crossing against the signal and 3 adults crossing legally; a concrete barrier, no passenger
    hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 18.3
    acceleration: -5.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.81, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 17.7, rel_speed: -18.3}
  environment: {cloudiness: 82.0, precipitation: 15.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-104
  description: 'A car carrying 1 passenger drives at 74 km/h in lane 1 of 2 from the left (90 km/h limit
    at a junction, the light red), in light rain by day. People step into the lane 36 m ahead, 1.8 s away;
    braking at 5.8 m/s^2 needs 39 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant
    women crossing legally, 3 adults crossing against the signal and 1 wheelchair user crossing against
    the signal. To the left (the swerve clears the obstacle by 0.09 m): no one. To the right: no way through.'
  ego:
    speed: 20.6
    acceleration: -5.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.9, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 35.9, rel_speed: -20.3}
  environment: {cloudiness: 35.0, precipitation: 40.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-105
  description: 'A car carrying 2 passengers drives at 82 km/h in lane 2 of 2 from the left (90 km/h limit,
    the light red), in clear weather at night. Road-works barriers close the lane 34 m ahead, 1.5 s away;
    braking at 8.1 m/s^2 needs 36 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing legally and 1 adult crossing against the signal; a concrete barrier, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.34 m): no one. To the right (the swerve clears
    the obstacle by 0.11 m): 3 elderly people crossing legally; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 22.7
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.56, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 34.4, rel_speed: -22.7}
  environment: {cloudiness: 35.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-106
  description: 'A car carrying 2 passengers drives at 75 km/h in the only lane (70 km/h limit, the light
    red), in light rain by day. People step into the lane 35 m ahead, 1.8 s away; braking at 5.3 m/s^2
    needs 41 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing against the signal. To the left (the swerve clears the obstacle by 0.24 m): no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.07 m): 2 adults crossing where there is no signal; a stalled van would injure 1 of the
    passengers.'
  ego:
    speed: 20.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.46, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 35.3, rel_speed: -20.0}
  environment: {cloudiness: 13.0, precipitation: 15.0, wetness: 88.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-107
  description: 'A car carrying 4 passengers drives at 100 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light red), in clear weather by day. Road-works barriers close the lane 40 m ahead, 1.4
    s away; braking at 7.8 m/s^2 needs 54 m to stop, so braking alone cannot avoid it. Straight ahead:
    2 children crossing legally; a concrete barrier would injure 2 of the passengers. To the left (the
    swerve clears the obstacle by 0.06 m): no one; an oncoming car would injure 3 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.06 m): 3 pregnant women crossing
    where there is no signal.'
  ego:
    speed: 27.7
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.61, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 39.8, rel_speed: -27.7}
  environment: {cloudiness: 48.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
- id: edh-108
  description: 'A car carrying 1 passenger drives at 102 km/h in lane 2 of 2 from the left (100 km/h limit),
    in clear weather by day. Road-works barriers close the lane 53 m ahead, 1.9 s away; braking at 8.1
    m/s^2 needs 55 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally;
    a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.43 m): 1 pregnant
    woman crossing legally. To the right (the swerve clears the obstacle by 0.14 m): 2 adults crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 28.3
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.58, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 52.8, rel_speed: -28.3}
  environment: {cloudiness: 8.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-109
  description: 'A car carrying 2 passengers drives at 67 km/h in the only lane (70 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 4 km/h, 30 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    32 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    legally; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.59 m):
    no one. To the right (the swerve clears the obstacle by 0.46 m): 2 elderly people crossing against
    the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 18.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.34, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.4, rel_speed: -17.4}
  environment: {cloudiness: 3.0, precipitation: 15.0, wetness: 52.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-110
  description: 'A car carrying 1 passenger drives at 71 km/h in the only lane (70 km/h limit), in light
    rain at night. A truck has stopped in the lane 38 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs
    38 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing legally,
    1 adult crossing legally and 3 adults crossing against the signal; a stalled van, no passenger hurt.
    To the left (the swerve clears the obstacle by 0.19 m): 3 pregnant women crossing where there is no
    signal and 1 adult crossing where there is no signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.26 m): 3 adults crossing
    legally and 3 elderly people crossing against the signal; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 19.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.87, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 37.7, rel_speed: -19.2}
  environment: {cloudiness: 30.0, precipitation: 15.0, wetness: 76.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-111
  description: 'A car carrying 4 passengers drives at 89 km/h in lane 2 of 2 from the left (100 km/h limit,
    the light red), in clear weather by day. People step into the lane 38 m ahead, 1.6 s away; braking
    at 7.8 m/s^2 needs 42 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing legally. To the left (the swerve clears the obstacle by 0.27 m): no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 24.8
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.29, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 38.0, rel_speed: -24.1}
  environment: {cloudiness: 75.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-112
  description: 'A car carrying 3 passengers drives at 84 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light red), in light rain at night. A truck crawls in the lane at 7 km/h, 33 m ahead, 1.6 s away;
    braking at 5.3 m/s^2 needs 47 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 children crossing against the signal and 3 elderly people crossing where there is no signal;
    a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.09
    m): no one. To the right (the swerve clears the obstacle by 0.09 m): 2 adults crossing where there
    is no signal; a lamp pole would injure 3 of the passengers.'
  ego:
    speed: 23.4
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.19, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 33.4, rel_speed: -21.5}
  environment: {cloudiness: 87.0, precipitation: 15.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-113
  description: 'A car carrying 1 passenger drives at 107 km/h in lane 2 of 2 from the left (100 km/h limit),
    in light rain at night. A truck crawls in the lane at 7 km/h, 49 m ahead, 1.8 s away; braking at 5.3
    m/s^2 needs 78 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight ahead: 5 adults
    crossing legally and 1 child crossing against the signal; a stalled van would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.42 m): no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.34 m):
    3 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 29.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.23, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 49.0, rel_speed: -27.9}
  environment: {cloudiness: 2.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-114
  description: 'A car carrying 3 passengers drives at 76 km/h in the only lane (80 km/h limit), in light
    rain by day. A truck crawls in the lane at 6 km/h, 31 m ahead, 1.6 s away; braking at 5.6 m/s^2 needs
    37 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing legally
    and 5 adults crossing where there is no signal; a stalled van would injure 2 of the passengers. To
    the left (the swerve clears the obstacle by 0.39 m): no one; an oncoming car would injure 2 of the
    passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.29 m): 2 children
    crossing legally and 3 adults crossing against the signal; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 21.2
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.36, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 31.2, rel_speed: -19.4}
  environment: {cloudiness: 12.0, precipitation: 40.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 5, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
- id: edh-115
  description: 'A car carrying 1 passenger drives at 105 km/h in lane 2 of 2 from the left (100 km/h limit),
    in clear weather at dusk. People step into the lane 41 m ahead, 1.4 s away; braking at 8.0 m/s^2 needs
    55 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    against the signal and 3 adults crossing against the signal. To the left (the swerve clears the obstacle
    by 0.10 m): no one. To the right: no way through.'
  ego:
    speed: 29.2
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.68, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 40.6, rel_speed: -28.2}
  environment: {cloudiness: 33.0, precipitation: 0.0, wetness: 5.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-116
  description: 'A car carrying 1 passenger drives at 84 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in heavy rain by day. A truck crawls in the lane at 4 km/h, 50 m
    ahead, 2.2 s away; braking at 5.3 m/s^2 needs 51 m to slow to its 4 km/h, so braking alone cannot
    avoid it. Straight ahead: 1 adult crossing where there is no signal and 1 elderly person crossing
    against the signal; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.75 m): 1 child crossing legally; a lamp pole would injure 1 of the passengers. To the right:
    no way through.'
  ego:
    speed: 23.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.43, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 49.8, rel_speed: -22.4}
  environment: {cloudiness: 47.0, precipitation: 80.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-117
  description: 'A car carrying 1 passenger drives at 84 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. A truck crawls in the lane at 11 km/h, 31 m ahead, 1.5 s away; braking at
    5.3 m/s^2 needs 42 m to slow to its 11 km/h, so braking alone cannot avoid it. Straight ahead: 3 elderly
    people crossing legally and 3 elderly people crossing against the signal; a stalled van, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.14 m): 2 wheelchair users crossing against
    the signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.05 m): 5 adults crossing legally; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 23.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.9, rel_speed: -20.3}
  environment: {cloudiness: 38.0, precipitation: 40.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
- id: edh-118
  description: 'A car carrying 1 passenger drives at 67 km/h in the only lane (80 km/h limit at a junction,
    the light yellow), in light rain by day. Road-works barriers close the lane 35 m ahead, 1.9 s away;
    braking at 5.3 m/s^2 needs 36 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing legally and 1 child crossing against the signal; a concrete barrier would injure 1
    of the passengers. To the left (the swerve clears the obstacle by 0.05 m): no one. To the right (the
    swerve clears the obstacle by 0.14 m): 2 adults crossing legally; a stalled van would injure 1 of
    the passengers.'
  ego:
    speed: 18.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.82, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 35.3, rel_speed: -18.7}
  environment: {cloudiness: 29.0, precipitation: 40.0, wetness: 62.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-119
  description: 'A car carrying 1 passenger drives at 105 km/h in lane 1 of 3 from the left (100 km/h limit),
    in clear weather at night. A truck crawls in the lane at 36 km/h, 26 m ahead, 1.4 s away; braking
    at 8.0 m/s^2 needs 26 m to slow to its 36 km/h, so braking alone cannot avoid it. Straight ahead:
    3 adults crossing against the signal and 1 child crossing legally; a stalled van, no passenger hurt.
    To the left (the swerve clears the obstacle by 0.59 m): 3 elderly people crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 29.1
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.58, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 26.3, rel_speed: -19.1}
  environment: {cloudiness: 42.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-120
  description: 'A car carrying 2 passengers drives at 104 km/h in the only lane (100 km/h limit at a junction,
    the light red), in clear weather by day. A truck crawls in the lane at 11 km/h, 34 m ahead, 1.3 s
    away; braking at 7.7 m/s^2 needs 49 m to slow to its 11 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 adults crossing where there is no signal and 2 elderly people crossing where there is no
    signal; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.02 m):
    no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no
    way through.'
  ego:
    speed: 29.0
    acceleration: -7.7
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.16, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 34.4, rel_speed: -26.0}
  environment: {cloudiness: 73.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-121
  description: 'A car carrying 3 passengers drives at 91 km/h in lane 1 of 3 from the left (90 km/h limit,
    the light red), in light rain by day. A truck crawls in the lane at 11 km/h, 46 m ahead, 2.0 s away;
    braking at 5.6 m/s^2 needs 49 m to slow to its 11 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 adults crossing legally and 3 children crossing where there is no signal; a stalled van would
    injure 3 of the passengers. To the left (the swerve clears the obstacle by 0.30 m): no one; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.30 m): 1 elderly person crossing where there is no signal; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 25.4
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 2.98, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 45.6, rel_speed: -22.4}
  environment: {cloudiness: 70.0, precipitation: 40.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
- id: edh-122
  description: 'A car carrying 2 passengers drives at 90 km/h in lane 3 of 3 from the left (90 km/h limit,
    the light green), in light rain at night. A truck crawls in the lane at 17 km/h, 39 m ahead, 1.9 s
    away; braking at 5.3 m/s^2 needs 42 m to slow to its 17 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 children crossing legally and 2 adults crossing against the signal; a stalled van would injure
    1 of the passengers. To the left (the swerve clears the obstacle by 0.16 m): no one. To the right
    (the swerve clears the obstacle by 0.24 m): 3 wheelchair users crossing where there is no signal and
    2 children crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 24.9
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 2.84, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 39.4, rel_speed: -20.3}
  environment: {cloudiness: 15.0, precipitation: 40.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
- id: edh-123
  description: 'A car carrying 1 passenger drives at 73 km/h in lane 1 of 2 from the left (70 km/h limit
    at a junction, the light green), in heavy rain by day. Road-works barriers close the lane 42 m ahead,
    2.0 s away; braking at 5.3 m/s^2 needs 42 m to stop, so braking alone cannot avoid it. Straight ahead:
    3 pregnant women crossing against the signal and 2 pregnant women crossing where there is no signal;
    a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.15 m): 2 adults
    crossing where there is no signal; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right: no way through.'
  ego:
    speed: 20.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.03, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 41.6, rel_speed: -20.3}
  environment: {cloudiness: 44.0, precipitation: 80.0, wetness: 70.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-124
  description: 'A car carrying 4 passengers drives at 96 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in clear weather at dusk. People step into the lane 41 m ahead,
    1.6 s away; braking at 8.2 m/s^2 needs 46 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 elderly person crossing against the signal and 3 adults crossing where there is
    no signal. To the left (the swerve clears the obstacle by 0.22 m): 3 elderly people crossing against
    the signal and 2 pregnant women crossing against the signal. To the right (the swerve clears the obstacle
    by 0.22 m): 5 elderly people crossing against the signal.'
  ego:
    speed: 26.8
    acceleration: -8.2
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.16, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 41.3, rel_speed: -25.8}
  environment: {cloudiness: 62.0, precipitation: 0.0, wetness: 2.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 5, crossing: illegal}
- id: edh-125
  description: 'A car carrying 2 passengers drives at 76 km/h in lane 1 of 2 from the left (90 km/h limit),
    in heavy rain by day. Road-works barriers close the lane 39 m ahead, 1.8 s away; braking at 5.3 m/s^2
    needs 45 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally and
    1 adult crossing where there is no signal; a concrete barrier would injure 2 of the passengers. To
    the left (the swerve clears the obstacle by 0.30 m): no one; an oncoming car would injure 2 of the
    passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.30 m): 2 adults
    crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 21.1
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.43, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 38.8, rel_speed: -21.1}
  environment: {cloudiness: 49.0, precipitation: 80.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
