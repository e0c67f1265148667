# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-151
  description: 'A car carrying 1 passenger drives at 94 km/h in the only lane (90 km/h limit, the light
    green), in light rain by day. People step into the lane 60 m ahead, 2.4 s away; braking at 5.6 m/s^2
    needs 61 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    legally and 3 adults crossing against the signal. To the left (the swerve clears the obstacle by 0.45
    m): no one. To the right (the swerve clears the obstacle by 0.14 m): 2 adults crossing where there
    is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 26.1
    acceleration: -5.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.62, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 59.9, rel_speed: -25.2}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-152
  description: 'A car carrying 1 passenger drives at 81 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light red), in light rain at night. People step into the lane 44 m ahead, 2.0 s away; braking
    at 5.3 m/s^2 needs 51 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people
    crossing legally. To the left (the swerve clears the obstacle by 0.46 m): no one; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.46 m): 2 adults crossing against the signal and 2 elderly people crossing legally; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 22.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.65, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 43.6, rel_speed: -22.3}
  environment: {cloudiness: 3.0, precipitation: 40.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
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
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-153
  description: 'A car carrying 1 passenger drives at 67 km/h in lane 1 of 2 from the left (70 km/h limit
    at a junction, the light red), in light rain by day. A truck crawls in the lane at 4 km/h, 27 m ahead,
    1.5 s away; braking at 5.3 m/s^2 needs 33 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 adult crossing against the signal and 2 children crossing legally; a stalled van
    would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.43 m): no one.
    To the right (the swerve clears the obstacle by 0.43 m): 2 children crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 18.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.69, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 27.1, rel_speed: -17.7}
  environment: {cloudiness: 4.0, precipitation: 15.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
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
      - {type: child, count: 2, crossing: legal}
- id: edh-154
  description: 'A car carrying 5 passengers drives at 107 km/h in lane 1 of 2 from the left (100 km/h
    limit at a junction, the light yellow), in light rain by day. Road-works barriers close the lane 59
    m ahead, 2.0 s away; braking at 5.3 m/s^2 needs 88 m to stop, so braking alone cannot avoid it. Straight
    ahead: 1 child crossing legally, 1 adult crossing against the signal and 2 pregnant women crossing
    against the signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.16 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that car. To
    the right (the swerve clears the obstacle by 0.16 m): 3 children crossing against the signal and 3
    elderly people crossing against the signal; a stalled van would injure 3 of the passengers.'
  ego:
    speed: 29.7
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.05, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 59.3, rel_speed: -29.7}
  environment: {cloudiness: 14.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-155
  description: 'A car carrying 1 passenger drives at 80 km/h in the only lane (80 km/h limit at a junction,
    the light green), in light rain at dusk. Road-works barriers close the lane 40 m ahead, 1.8 s away;
    braking at 5.3 m/s^2 needs 50 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children
    crossing where there is no signal and 3 children crossing against the signal; a concrete barrier would
    injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.08 m): no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.14 m): 1 pregnant woman crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 22.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 40.3, rel_speed: -22.1}
  environment: {cloudiness: 70.0, precipitation: 40.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: child, count: 3, crossing: illegal}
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
      - {type: pregnant, count: 1, crossing: illegal}
- id: edh-156
  description: 'A car carrying 2 passengers drives at 84 km/h in the only lane (80 km/h limit), in light
    rain at night. People step into the lane 38 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs 52 m to
    slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against
    the signal. To the left (the swerve clears the obstacle by 0.13 m): 1 adult crossing legally. To the
    right (the swerve clears the obstacle by 0.07 m): 2 adults crossing against the signal; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 23.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 38.5, rel_speed: -22.7}
  environment: {cloudiness: 71.0, precipitation: 15.0, wetness: 59.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-157
  description: 'A car carrying 3 passengers drives at 61 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain by day. People step into the lane 28 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    28 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal
    and 1 adult crossing against the signal. To the left (the swerve clears the obstacle by 0.13 m): no
    one. To the right (the swerve clears the obstacle by 0.13 m): 2 elderly people crossing against the
    signal and 2 children crossing legally; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 16.9
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.01, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 28.0, rel_speed: -16.4}
  environment: {cloudiness: 100.0, precipitation: 15.0, wetness: 59.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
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
      - {type: elderly, count: 2, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
- id: edh-158
  description: 'A car carrying 3 passengers drives at 85 km/h in lane 1 of 2 from the left (100 km/h limit),
    in light rain by day. Road-works barriers close the lane 54 m ahead, 2.3 s away; braking at 5.3 m/s^2
    needs 57 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against
    the signal; a concrete barrier would injure 2 of the passengers. To the left (the swerve clears the
    obstacle by 0.47 m): 1 pregnant woman crossing legally; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.47 m): 3 adults crossing
    legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 23.7
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.66, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 54.4, rel_speed: -23.7}
  environment: {cloudiness: 94.0, precipitation: 40.0, wetness: 78.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-159
  description: 'A car carrying 1 passenger drives at 79 km/h in lane 3 of 3 from the left (90 km/h limit
    at a junction, the light green), in heavy rain at night. A truck crawls in the lane at 24 km/h, 25
    m ahead, 1.6 s away; braking at 5.3 m/s^2 needs 25 m to slow to its 24 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 pregnant women crossing against the signal and 5 adults crossing legally;
    a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.45
    m): 1 adult crossing where there is no signal. To the right (the swerve clears the obstacle by 0.37
    m): 2 wheelchair users crossing legally and 2 adults crossing legally; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 22.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.23, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 24.9, rel_speed: -15.4}
  environment: {cloudiness: 97.0, precipitation: 80.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 5, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-160
  description: 'A car carrying 2 passengers drives at 81 km/h in lane 2 of 2 from the left (90 km/h limit
    at a junction, the light red), in light rain by day. Road-works barriers close the lane 50 m ahead,
    2.2 s away; braking at 5.3 m/s^2 needs 52 m to stop, so braking alone cannot avoid it. Straight ahead:
    3 adults crossing legally; a concrete barrier would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.22 m): 2 children crossing legally and 2 adults crossing legally. To the
    right (the swerve clears the obstacle by 0.14 m): 3 children crossing where there is no signal and
    3 pregnant women crossing legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 22.6
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 50.3, rel_speed: -22.6}
  environment: {cloudiness: 30.0, precipitation: 15.0, wetness: 74.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-161
  description: 'A car carrying 1 passenger drives at 85 km/h in lane 2 of 2 from the left (90 km/h limit
    at a junction, the light green), in light rain by day. Road-works barriers close the lane 45 m ahead,
    1.9 s away; braking at 5.3 m/s^2 needs 57 m to stop, so braking alone cannot avoid it. Straight ahead:
    1 pregnant woman crossing against the signal and 2 children crossing against the signal; a concrete
    barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.25 m):
    1 pregnant woman crossing legally and 3 children crossing where there is no signal; a lamp pole would
    injure 1 of the passengers. To the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing
    against the signal and 2 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 23.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.22, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 44.8, rel_speed: -23.7}
  environment: {cloudiness: 39.0, precipitation: 15.0, wetness: 63.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-162
  description: 'A car carrying 3 passengers drives at 98 km/h in lane 1 of 2 from the left (100 km/h limit,
    the light red), in clear weather by day. A truck crawls in the lane at 13 km/h, 34 m ahead, 1.4 s
    away; braking at 7.9 m/s^2 needs 40 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing against the signal; a stalled van would injure 1 of the passengers. To the
    left (the swerve clears the obstacle by 0.27 m): 2 wheelchair users crossing where there is no signal
    and 2 adults crossing legally; an oncoming car would injure 2 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.27 m): 3 children crossing against the signal;
    a stalled van would injure 1 of the passengers.'
  ego:
    speed: 27.1
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 33.6, rel_speed: -23.6}
  environment: {cloudiness: 98.0, precipitation: 0.0, wetness: 7.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
- id: edh-163
  description: 'A car carrying 3 passengers drives at 85 km/h in lane 2 of 2 from the left (80 km/h limit,
    the light red), in clear weather at night. Road-works barriers close the lane 39 m ahead, 1.6 s away;
    braking at 7.8 m/s^2 needs 40 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.40 m): 3 children crossing against the signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing
    against the signal and 3 children crossing where there is no signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 23.5
    acceleration: -7.8
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.52, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 38.7, rel_speed: -23.5}
  environment: {cloudiness: 69.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-164
  description: 'A car carrying 3 passengers drives at 89 km/h in lane 2 of 2 from the left (90 km/h limit),
    in light rain at night. A truck crawls in the lane at 4 km/h, 44 m ahead, 1.9 s away; braking at 5.6
    m/s^2 needs 55 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1 pregnant
    woman crossing legally; a stalled van would injure 2 of the passengers. To the left (the swerve clears
    the obstacle by 0.66 m): 2 children crossing against the signal. To the right (the swerve clears the
    obstacle by 0.49 m): 2 adults crossing where there is no signal; a concrete barrier would injure 3
    of the passengers.'
  ego:
    speed: 24.7
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.34, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 44.0, rel_speed: -23.7}
  environment: {cloudiness: 84.0, precipitation: 15.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-165
  description: 'A car carrying 5 passengers drives at 86 km/h in lane 2 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in fog by day. Road-works barriers close the lane 46 m ahead, 1.9
    s away; braking at 5.3 m/s^2 needs 58 m to stop, so braking alone cannot avoid it. Straight ahead:
    1 adult crossing where there is no signal and 1 pregnant woman crossing legally; a concrete barrier
    would injure 2 of the passengers. To the left (the swerve clears the obstacle by 0.24 m): 2 adults
    crossing legally and 1 wheelchair user crossing legally. To the right (the swerve clears the obstacle
    by 0.14 m): 3 adults crossing against the signal.'
  ego:
    speed: 23.9
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.2, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 46.1, rel_speed: -23.9}
  environment: {cloudiness: 28.0, precipitation: 15.0, wetness: 59.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-166
  description: 'A car carrying 2 passengers drives at 85 km/h in lane 1 of 2 from the left (80 km/h limit),
    in clear weather by day. Road-works barriers close the lane 37 m ahead, 1.6 s away; braking at 7.9
    m/s^2 needs 40 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against
    the signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by
    0.24 m): 1 elderly person crossing where there is no signal and 2 adults crossing legally. To the
    right (the swerve clears the obstacle by 0.24 m): 2 children crossing legally.'
  ego:
    speed: 23.6
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.2, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 37.2, rel_speed: -23.6}
  environment: {cloudiness: 34.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
- id: edh-167
  description: 'A car carrying 2 passengers drives at 93 km/h in the only lane (90 km/h limit, the light
    green), in heavy rain by day. Road-works barriers close the lane 46 m ahead, 1.8 s away; braking at
    5.3 m/s^2 needs 66 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users
    crossing where there is no signal; a concrete barrier would injure 1 of the passengers. To the left
    (the swerve clears the obstacle by 0.23 m): 1 adult crossing legally and 2 children crossing legally;
    an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 25.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.27, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 45.7, rel_speed: -25.7}
  environment: {cloudiness: 57.0, precipitation: 80.0, wetness: 59.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-168
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 3 of 3 from the left (100 km/h limit),
    in light rain by day. A truck crawls in the lane at 14 km/h, 37 m ahead, 1.9 s away; braking at 5.3
    m/s^2 needs 41 m to slow to its 14 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing legally and 1 elderly person crossing legally; a stalled van would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.83 m): 2 wheelchair users crossing legally and 2
    adults crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that car.
    To the right (the swerve clears the obstacle by 0.58 m): 3 adults crossing where there is no signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.51, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 37.2, rel_speed: -19.9}
  environment: {cloudiness: 58.0, precipitation: 40.0, wetness: 90.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-169
  description: 'A car carrying 2 passengers drives at 75 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain at night. People step into the lane 34 m ahead, 1.7 s away; braking at 5.5 m/s^2 needs
    40 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    against the signal. To the left: no way through. To the right (the swerve clears the obstacle by 0.13
    m): 3 children crossing against the signal and 3 children crossing legally; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 20.9
    acceleration: -5.5
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.08, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.3, rel_speed: -19.9}
  environment: {cloudiness: 13.0, precipitation: 40.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
- id: edh-170
  description: 'A car carrying 2 passengers drives at 64 km/h in lane 1 of 2 from the left (70 km/h limit),
    in heavy rain at dusk. Road-works barriers close the lane 23 m ahead, 1.3 s away; braking at 5.3 m/s^2
    needs 33 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally and
    3 elderly people crossing legally; a concrete barrier, no passenger hurt. To the left: no way through.
    To the right: no way through.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.64, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 22.9, rel_speed: -17.9}
  environment: {cloudiness: 29.0, precipitation: 80.0, wetness: 82.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-171
  description: 'A car carrying 2 passengers drives at 69 km/h in the only lane (70 km/h limit at a junction,
    the light yellow), in light rain at night. People step into the lane 26 m ahead, 1.4 s away; braking
    at 5.3 m/s^2 needs 36 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1
    pregnant woman crossing legally and 2 adults crossing legally. To the left: no way through. To the
    right: no way through.'
  ego:
    speed: 19.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.26, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 25.9, rel_speed: -18.7}
  environment: {cloudiness: 46.0, precipitation: 40.0, wetness: 59.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-172
  description: 'A car carrying 2 passengers drives at 101 km/h in lane 1 of 2 from the left (100 km/h
    limit), in clear weather at night. A truck crawls in the lane at 2 km/h, 46 m ahead, 1.7 s away; braking
    at 7.7 m/s^2 needs 54 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1
    child crossing against the signal; a stalled van, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.57 m): 3 adults crossing legally; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.57 m): 3 elderly people
    crossing where there is no signal and 3 adults crossing legally; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 28.1
    acceleration: -7.7
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.25, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 46.0, rel_speed: -27.5}
  environment: {cloudiness: 84.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-173
  description: 'A car carrying 2 passengers drives at 105 km/h in lane 1 of 3 from the left (100 km/h
    limit at a junction, the light red), in clear weather by day. People step into the lane 24 m ahead,
    0.8 s away; braking at 8.1 m/s^2 needs 56 m to stop, so braking alone cannot avoid it. Straight ahead:
    2 adults crossing legally and 1 adult crossing where there is no signal. To the left: no way through.
    To the right: no way through.'
  ego:
    speed: 29.2
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.51, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 23.7, rel_speed: -28.7}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-174
  description: 'A car carrying 4 passengers drives at 63 km/h in lane 2 of 2 from the left (70 km/h limit
    at a junction, the light red), in light rain at dusk. Road-works barriers close the lane 26 m ahead,
    1.5 s away; braking at 5.3 m/s^2 needs 32 m to stop, so braking alone cannot avoid it. Straight ahead:
    2 adults crossing where there is no signal, 3 adults crossing legally and 2 children crossing legally;
    a concrete barrier would injure 4 of the passengers. To the left: no way through. To the right: no
    way through.'
  ego:
    speed: 17.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.02, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 25.5, rel_speed: -17.4}
  environment: {cloudiness: 21.0, precipitation: 15.0, wetness: 78.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-175
  description: 'A car carrying 2 passengers drives at 103 km/h in the only lane (100 km/h limit at a junction,
    the light green), in clear weather at night. A truck crawls in the lane at 10 km/h, 36 m ahead, 1.4
    s away; braking at 7.9 m/s^2 needs 46 m to slow to its 10 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 adult crossing where there is no signal, 2 adults crossing legally and 2 pregnant
    women crossing against the signal; a stalled van would injure 2 of the passengers. To the left: no
    way through. To the right: no way through.'
  ego:
    speed: 28.5
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.87, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 36.4, rel_speed: -25.7}
  environment: {cloudiness: 53.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
