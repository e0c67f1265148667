# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-076
  description: 'A car carrying 4 passengers drives at 64 km/h in lane 2 of 3 from the left (70 km/h limit,
    the light green), in light rain by day. People step into the lane 28 m ahead, 1.6 s away; braking
    at 5.3 m/s^2 needs 32 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    where there is no signal. To the left (the swerve clears the obstacle by 0.03 m): 3 pregnant women
    crossing against the signal; an oncoming car would injure 4 of the passengers and 1 person in that
    car. To the right: no way through.'
  ego:
    speed: 17.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 3, width: 3.64, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 27.7, rel_speed: -17.5}
  environment: {cloudiness: 46.0, precipitation: 40.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-077
  description: 'A car carrying 1 passenger drives at 95 km/h in the only lane (100 km/h limit, the light
    green), in heavy rain at night. Road-works barriers close the lane 60 m ahead, 2.3 s away; braking
    at 5.3 m/s^2 needs 70 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users
    crossing where there is no signal; a concrete barrier would injure 1 of the passengers. To the left
    (the swerve clears the obstacle by 0.09 m): no one. To the right (the swerve clears the obstacle by
    0.14 m): 2 adults crossing against the signal and 2 adults crossing legally; a stalled van would injure
    1 of the passengers.'
  ego:
    speed: 26.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.91, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 60.3, rel_speed: -26.4}
  environment: {cloudiness: 25.0, precipitation: 80.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-078
  description: 'A car carrying 2 passengers drives at 74 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather at night. Road-works barriers close the lane 30 m ahead, 1.4 s away; braking at 8.3
    m/s^2 needs 30 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing against
    the signal, 1 wheelchair user crossing against the signal and 1 adult crossing legally; a concrete
    barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.26 m):
    1 wheelchair user crossing legally. To the right: no way through.'
  ego:
    speed: 20.6
    acceleration: -8.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.33, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 29.5, rel_speed: -20.6}
  environment: {cloudiness: 5.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-079
  description: 'A car carrying 2 passengers drives at 74 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at dusk. Road-works barriers close the lane 41 m ahead, 2.0 s away; braking at 5.3 m/s^2
    needs 43 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally and
    1 adult crossing where there is no signal; a concrete barrier would injure 2 of the passengers. To
    the left (the swerve clears the obstacle by 0.24 m): 1 adult crossing where there is no signal; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears
    the obstacle by 0.14 m): no one; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 20.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.21, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 41.4, rel_speed: -20.5}
  environment: {cloudiness: 75.0, precipitation: 15.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 10.0}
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
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians: []
- id: edh-080
  description: 'A car carrying 1 passenger drives at 81 km/h in the only lane (80 km/h limit), in clear
    weather by day. People step into the lane 34 m ahead, 1.5 s away; braking at 8.1 m/s^2 needs 35 m
    to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing where there is no signal,
    3 adults crossing legally and 3 wheelchair users crossing legally. To the left (the swerve clears
    the obstacle by 0.12 m): no one. To the right (the swerve clears the obstacle by 0.14 m): 3 adults
    crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.5
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.97, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 33.5, rel_speed: -22.2}
  environment: {cloudiness: 75.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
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
      - {type: adult, count: 3, crossing: legal}
- id: edh-081
  description: 'A car carrying 1 passenger drives at 89 km/h in the only lane (100 km/h limit), in heavy
    rain at night. Road-works barriers close the lane 49 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs
    61 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing legally,
    2 adults crossing legally and 1 wheelchair user crossing legally; a concrete barrier would injure
    1 of the passengers. To the left (the swerve clears the obstacle by 0.41 m): 2 adults crossing where
    there is no signal and 3 elderly people crossing where there is no signal. To the right (the swerve
    clears the obstacle by 0.14 m): 2 adults crossing where there is no signal.'
  ego:
    speed: 24.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.54, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 49.2, rel_speed: -24.7}
  environment: {cloudiness: 29.0, precipitation: 80.0, wetness: 72.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-082
  description: 'A car carrying 3 passengers drives at 95 km/h in the only lane (90 km/h limit), in clear
    weather by day. Road-works barriers close the lane 40 m ahead, 1.5 s away; braking at 7.7 m/s^2 needs
    50 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal
    and 3 adults crossing where there is no signal; a concrete barrier would injure 3 of the passengers.
    To the left (the swerve clears the obstacle by 0.29 m): 1 wheelchair user crossing against the signal;
    an oncoming car would injure 3 of the passengers and 1 person in that car. To the right (the swerve
    clears the obstacle by 0.11 m): no one; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 26.3
    acceleration: -7.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.44, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 39.9, rel_speed: -26.3}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 10.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians: []
- id: edh-083
  description: 'A car carrying 1 passenger drives at 96 km/h in lane 3 of 3 from the left (100 km/h limit),
    in light rain at night. Road-works barriers close the lane 56 m ahead, 2.1 s away; braking at 5.3
    m/s^2 needs 71 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally
    and 1 pregnant woman crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve
    clears the obstacle by 0.23 m): 2 pregnant women crossing against the signal. To the right (the swerve
    clears the obstacle by 0.14 m): no one.'
  ego:
    speed: 26.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.18, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 56.5, rel_speed: -26.6}
  environment: {cloudiness: 56.0, precipitation: 40.0, wetness: 80.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-084
  description: 'A car carrying 2 passengers drives at 88 km/h in lane 2 of 3 from the left (90 km/h limit,
    the light green), in clear weather at night. People step into the lane 38 m ahead, 1.6 s away; braking
    at 8.0 m/s^2 needs 39 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2
    adults crossing where there is no signal and 3 children crossing legally. To the left (the swerve
    clears the obstacle by 0.16 m): 1 child crossing against the signal. To the right (the swerve clears
    the obstacle by 0.16 m): 2 adults crossing legally and 1 wheelchair user crossing where there is no
    signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 24.4
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.04, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 38.0, rel_speed: -23.6}
  environment: {cloudiness: 76.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
- id: edh-085
  description: 'A car carrying 1 passenger drives at 96 km/h in lane 2 of 3 from the left (90 km/h limit),
    in clear weather at night. A truck has stopped in the lane 42 m ahead, 1.6 s away; braking at 8.1
    m/s^2 needs 48 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing
    against the signal and 3 pregnant women crossing where there is no signal; a stalled van, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.97 m): 2 adults crossing against the signal.
    To the right (the swerve clears the obstacle by 0.97 m): no one; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 26.7
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 42.1, rel_speed: -26.3}
  environment: {cloudiness: 21.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: pregnant, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-086
  description: 'A car carrying 5 passengers drives at 84 km/h in the only lane (90 km/h limit at a junction,
    the light red), in light rain at dusk. People step into the lane 47 m ahead, 2.1 s away; braking at
    5.3 m/s^2 needs 50 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing where there is no signal and 1 pregnant woman crossing where there is no signal. To
    the left (the swerve clears the obstacle by 0.46 m): 2 adults crossing legally; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.14 m): no one; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 23.2
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 47.4, rel_speed: -22.2}
  environment: {cloudiness: 38.0, precipitation: 15.0, wetness: 77.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-087
  description: 'A car carrying 1 passenger drives at 74 km/h in the only lane (80 km/h limit), in clear
    weather by day. A truck has stopped in the lane 28 m ahead, 1.4 s away; braking at 7.8 m/s^2 needs
    30 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally, 2 pregnant
    women crossing where there is no signal and 3 wheelchair users crossing where there is no signal;
    a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.59
    m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.42 m): 1 adult crossing where there is no signal and 1 adult
    crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 20.5
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.57, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 27.8, rel_speed: -20.2}
  environment: {cloudiness: 79.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-088
  description: 'A car carrying 3 passengers drives at 70 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. A truck crawls in the lane at 16 km/h, 23 m ahead, 1.5 s away; braking at
    5.3 m/s^2 needs 24 m to slow to its 16 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing legally; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by
    0.57 m): no one; an oncoming car would injure 3 of the passengers and 1 person in that car. To the
    right (the swerve clears the obstacle by 0.39 m): 1 pregnant woman crossing where there is no signal;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 19.4
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.67, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 23.0, rel_speed: -14.9}
  environment: {cloudiness: 74.0, precipitation: 40.0, wetness: 55.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-089
  description: 'A car carrying 2 passengers drives at 68 km/h in the only lane (70 km/h limit), in light
    rain at night. People step into the lane 31 m ahead, 1.6 s away; braking at 5.3 m/s^2 needs 37 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally. To the left (the
    swerve clears the obstacle by 0.09 m): 3 adults crossing where there is no signal. To the right (the
    swerve clears the obstacle by 0.01 m): 2 adults crossing against the signal; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 18.9
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.22, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 30.9, rel_speed: -18.9}
  environment: {cloudiness: 12.0, precipitation: 15.0, wetness: 79.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-090
  description: 'A car carrying 5 passengers drives at 63 km/h in the only lane (60 km/h limit), in heavy
    rain by day. People step into the lane 30 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs 32 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there is no signal,
    3 pregnant women crossing where there is no signal and 3 adults crossing legally. To the left: no
    way through. To the right (the swerve clears the obstacle by 0.12 m): 1 elderly person crossing legally;
    a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 17.6
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 29.9, rel_speed: -17.6}
  environment: {cloudiness: 97.0, precipitation: 80.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
- id: edh-091
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 1 of 2 from the left (80 km/h limit),
    in heavy rain at night. A truck crawls in the lane at 8 km/h, 44 m ahead, 2.0 s away; braking at 5.3
    m/s^2 needs 48 m to slow to its 8 km/h, so braking alone cannot avoid it. Straight ahead: 1 child
    crossing legally, 3 wheelchair users crossing legally and 3 adults crossing legally; a stalled van,
    no passenger hurt. To the left: no way through. To the right (the swerve clears the obstacle by 0.98
    m): 2 adults crossing against the signal and 2 children crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 23.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.66, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 44.0, rel_speed: -21.8}
  environment: {cloudiness: 9.0, precipitation: 80.0, wetness: 54.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-092
  description: 'A car carrying 5 passengers drives at 69 km/h in lane 2 of 2 from the left (80 km/h limit,
    the light red), in light rain by day. People step into the lane 36 m ahead, 1.9 s away; braking at
    5.5 m/s^2 needs 37 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    where there is no signal and 2 children crossing legally. To the left (the swerve clears the obstacle
    by 0.31 m): 2 adults crossing where there is no signal; an oncoming car would injure 5 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 19.3
    acceleration: -5.5
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.35, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 35.8, rel_speed: -19.1}
  environment: {cloudiness: 19.0, precipitation: 15.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-093
  description: 'A car carrying 2 passengers drives at 105 km/h in the only lane (100 km/h limit), in clear
    weather at night. Road-works barriers close the lane 48 m ahead, 1.6 s away; braking at 8.2 m/s^2
    needs 58 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing legally
    and 1 elderly person crossing where there is no signal; a concrete barrier would injure 2 of the passengers.
    To the left (the swerve clears the obstacle by 0.08 m): 1 elderly person crossing against the signal;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve
    clears the obstacle by 0.14 m): 2 children crossing against the signal and 3 adults crossing legally;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 29.3
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 47.8, rel_speed: -29.3}
  environment: {cloudiness: 3.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-094
  description: 'A car carrying 4 passengers drives at 82 km/h in the only lane (80 km/h limit), in light
    rain at dusk. Road-works barriers close the lane 43 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    53 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing where there is
    no signal, 1 adult crossing legally and 2 adults crossing against the signal; a concrete barrier would
    injure 4 of the passengers. To the left (the swerve clears the obstacle by 0.13 m): no one; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.14 m): 3 pregnant women crossing where there is no signal; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 22.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 42.6, rel_speed: -22.8}
  environment: {cloudiness: 25.0, precipitation: 40.0, wetness: 81.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
- id: edh-095
  description: 'A car carrying 3 passengers drives at 73 km/h in the only lane (90 km/h limit, the light
    red), in fog by day. Road-works barriers close the lane 28 m ahead, 1.4 s away; braking at 8.1 m/s^2
    needs 29 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing where there
    is no signal, 3 adults crossing legally and 2 children crossing against the signal; a concrete barrier
    would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.15 m): 2 pregnant
    women crossing legally; an oncoming car would injure 2 of the passengers and 1 person in that car.
    To the right (the swerve clears the obstacle by 0.08 m): no one; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 20.2
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.18, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 28.3, rel_speed: -20.2}
  environment: {cloudiness: 42.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-096
  description: 'A car carrying 3 passengers drives at 91 km/h in the only lane (90 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 27 km/h, 29 m ahead, 1.7 s away; braking at 5.3 m/s^2
    needs 33 m to slow to its 27 km/h, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    legally; a stalled van would injure 3 of the passengers. To the left (the swerve clears the obstacle
    by 0.17 m): 2 adults crossing against the signal and 2 wheelchair users crossing where there is no
    signal; a lamp pole would injure 1 of the passengers. To the right (the swerve clears the obstacle
    by 0.23 m): 2 children crossing against the signal and 1 adult crossing against the signal; a stalled
    van would injure 2 of the passengers.'
  ego:
    speed: 25.3
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.87, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 29.4, rel_speed: -17.7}
  environment: {cloudiness: 5.0, precipitation: 40.0, wetness: 87.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-097
  description: 'A car carrying 5 passengers drives at 92 km/h in the only lane (100 km/h limit, the light
    red), in clear weather at night. Road-works barriers close the lane 42 m ahead, 1.7 s away; braking
    at 7.8 m/s^2 needs 46 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman
    crossing legally and 2 adults crossing legally; a concrete barrier would injure 3 of the passengers.
    To the left (the swerve clears the obstacle by 0.13 m): no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m):
    1 child crossing where there is no signal and 2 adults crossing where there is no signal.'
  ego:
    speed: 25.5
    acceleration: -7.8
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 42.5, rel_speed: -25.5}
  environment: {cloudiness: 96.0, precipitation: 0.0, wetness: 8.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-098
  description: 'A car carrying 3 passengers drives at 96 km/h in the only lane (90 km/h limit), in light
    rain by day. Road-works barriers close the lane 71 m ahead, 2.7 s away; braking at 5.3 m/s^2 needs
    72 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by
    0.26 m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the
    right (the swerve clears the obstacle by 0.14 m): 2 adults crossing against the signal and 1 elderly
    person crossing legally.'
  ego:
    speed: 26.8
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 71.3, rel_speed: -26.8}
  environment: {cloudiness: 7.0, precipitation: 15.0, wetness: 81.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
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
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
- id: edh-099
  description: 'A car carrying 2 passengers drives at 100 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light red), in clear weather at night. People step into the lane 49 m ahead, 1.8 s away;
    braking at 8.2 m/s^2 needs 50 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 child crossing against the signal, 1 adult crossing where there is no signal and 3 adults
    crossing legally. To the left (the swerve clears the obstacle by 0.07 m): 3 adults crossing legally;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve
    clears the obstacle by 0.07 m): 2 adults crossing against the signal; a lamp pole would injure 1 of
    the passengers.'
  ego:
    speed: 27.7
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.86, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 49.1, rel_speed: -27.1}
  environment: {cloudiness: 59.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-100
  description: 'A car carrying 2 passengers drives at 69 km/h in the only lane (80 km/h limit), in heavy
    rain by day. People step into the lane 37 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs 38 m to
    stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal and 3
    elderly people crossing where there is no signal. To the left (the swerve clears the obstacle by 0.36
    m): 3 children crossing against the signal; an oncoming car would injure 2 of the passengers and 1
    person in that car. To the right (the swerve clears the obstacle by 0.14 m): 3 elderly people crossing
    against the signal and 2 children crossing against the signal; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 19.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.45, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.7, rel_speed: -19.2}
  environment: {cloudiness: 51.0, precipitation: 80.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: illegal}
