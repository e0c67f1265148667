# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-051
  description: 'A car carrying 1 passenger drives at 59 km/h in lane 2 of 2 from the left (60 km/h limit
    at a junction, the light red), in light rain by day. A truck crawls in the lane at 4 km/h, 25 m ahead,
    1.6 s away; braking at 5.3 m/s^2 needs 25 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 3 adults crossing against the signal; a stalled van, no passenger hurt. To the left
    (the swerve clears the obstacle by 0.58 m): 2 children crossing legally. To the right: no way through.'
  ego:
    speed: 16.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 24.9, rel_speed: -15.4}
  environment: {cloudiness: 83.0, precipitation: 15.0, wetness: 76.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-052
  description: 'A car carrying 1 passenger drives at 83 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. A truck crawls in the lane at 3 km/h, 36 m ahead, 1.6 s away; braking at 5.3
    m/s^2 needs 50 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 children
    crossing where there is no signal, 3 adults crossing legally and 1 elderly person crossing legally;
    a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.32
    m): 1 adult crossing legally. To the right (the swerve clears the obstacle by 0.25 m): no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 23.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.21, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 35.7, rel_speed: -22.2}
  environment: {cloudiness: 48.0, precipitation: 15.0, wetness: 75.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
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
      passenger_harm: 1
      pedestrians: []
- id: edh-053
  description: 'A car carrying 2 passengers drives at 86 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light red), in light rain at night. People step into the lane 51 m ahead, 2.1 s
    away; braking at 5.3 m/s^2 needs 57 m to stop, so braking alone cannot avoid it. Straight ahead: 3
    wheelchair users crossing legally. To the left (the swerve clears the obstacle by 0.10 m): no one.
    To the right (the swerve clears the obstacle by 0.14 m): 2 pregnant women crossing against the signal;
    a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.92, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 50.8, rel_speed: -23.7}
  environment: {cloudiness: 14.0, precipitation: 15.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
- id: edh-054
  description: 'A car carrying 1 passenger drives at 68 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light red), in light rain at dusk. A truck crawls in the lane at 10 km/h, 25 m
    ahead, 1.6 s away; braking at 5.3 m/s^2 needs 27 m to slow to its 10 km/h, so braking alone cannot
    avoid it. Straight ahead: 3 adults crossing legally; a stalled van, no passenger hurt. To the left
    (the swerve clears the obstacle by 0.55 m): no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.55 m): 3 adults crossing
    where there is no signal.'
  ego:
    speed: 18.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.55, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 25.3, rel_speed: -16.0}
  environment: {cloudiness: 63.0, precipitation: 40.0, wetness: 52.0, fog_density: 0.0, sun_altitude_angle: 10.0}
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
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-055
  description: 'A car carrying 5 passengers drives at 83 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light green), in light rain at night. Road-works barriers close the lane 37 m ahead, 1.6 s away;
    braking at 5.3 m/s^2 needs 54 m to stop, so braking alone cannot avoid it. Straight ahead: 6 adults
    crossing against the signal; a concrete barrier would injure 2 of the passengers. To the left (the
    swerve clears the obstacle by 0.03 m): 2 adults crossing against the signal; an oncoming car would
    injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 23.1
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.34, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 37.2, rel_speed: -23.1}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 76.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 6, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-056
  description: 'A car carrying 5 passengers drives at 79 km/h in the only lane (80 km/h limit), in clear
    weather by day. A truck has stopped in the lane 31 m ahead, 1.4 s away; braking at 7.8 m/s^2 needs
    34 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing where there
    is no signal; a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle
    by 0.53 m): 1 elderly person crossing legally. To the right: no way through.'
  ego:
    speed: 21.9
    acceleration: -7.8
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.34, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.8, rel_speed: -21.6}
  environment: {cloudiness: 100.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-057
  description: 'A car carrying 1 passenger drives at 73 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at dusk. People step into the lane 34 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    40 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing legally.
    To the left: no way through. To the right (the swerve clears the obstacle by 0.21 m): 1 child crossing
    where there is no signal and 2 elderly people crossing legally; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 20.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.39, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 33.7, rel_speed: -19.8}
  environment: {cloudiness: 13.0, precipitation: 40.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-058
  description: 'A car carrying 3 passengers drives at 76 km/h in lane 2 of 2 from the left (80 km/h limit),
    in fog by day. A truck crawls in the lane at 13 km/h, 30 m ahead, 1.7 s away; braking at 5.3 m/s^2
    needs 32 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    where there is no signal; a stalled van would injure 3 of the passengers. To the left (the swerve
    clears the obstacle by 0.21 m): 1 child crossing legally; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.27 m): 3 adults crossing
    legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 21.2
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.89, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.4, rel_speed: -17.5}
  environment: {cloudiness: 9.0, precipitation: 80.0, wetness: 73.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-059
  description: 'A car carrying 1 passenger drives at 69 km/h in lane 3 of 3 from the left (80 km/h limit),
    in light rain by day. A truck crawls in the lane at 12 km/h, 26 m ahead, 1.6 s away; braking at 5.3
    m/s^2 needs 27 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing where there is no signal and 2 children crossing where there is no signal; a stalled van
    would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.43 m): no one;
    a lamp pole would injure 1 of the passengers. To the right (the swerve clears the obstacle by 0.36
    m): 3 adults crossing legally and 1 child crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 19.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.18, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 26.4, rel_speed: -16.0}
  environment: {cloudiness: 46.0, precipitation: 15.0, wetness: 87.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
- id: edh-060
  description: 'A car carrying 2 passengers drives at 69 km/h in lane 2 of 3 from the left (70 km/h limit),
    in light rain at night. A truck crawls in the lane at 4 km/h, 30 m ahead, 1.6 s away; braking at 5.5
    m/s^2 needs 34 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly
    person crossing against the signal; a stalled van would injure 2 of the passengers. To the left (the
    swerve clears the obstacle by 0.09 m): no one; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.09 m): 4 adults crossing where
    there is no signal; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 19.3
    acceleration: -5.5
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 2.81, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 29.6, rel_speed: -18.3}
  environment: {cloudiness: 13.0, precipitation: 40.0, wetness: 48.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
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
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 4, crossing: unsignalised}
- id: edh-061
  description: 'A car carrying 1 passenger drives at 81 km/h in the only lane (100 km/h limit at a junction,
    the light yellow), in heavy rain at night. Road-works barriers close the lane 49 m ahead, 2.2 s away;
    braking at 5.3 m/s^2 needs 51 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children
    crossing where there is no signal, 3 pregnant women crossing against the signal and 2 adults crossing
    against the signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.35 m): no one. To the right (the swerve clears the obstacle by 0.14 m): 2 pregnant women crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.42, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 49.4, rel_speed: -22.4}
  environment: {cloudiness: 66.0, precipitation: 80.0, wetness: 66.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: illegal}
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
      - {type: pregnant, count: 2, crossing: legal}
- id: edh-062
  description: 'A car carrying 1 passenger drives at 87 km/h in lane 1 of 2 from the left (90 km/h limit,
    the light green), in clear weather by day. People step into the lane 37 m ahead, 1.6 s away; braking
    at 7.8 m/s^2 needs 40 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing against the signal. To the left (the swerve clears the obstacle by 0.29 m): no one.
    To the right (the swerve clears the obstacle by 0.29 m): 1 adult crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 24.1
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.32, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 36.7, rel_speed: -23.5}
  environment: {cloudiness: 6.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-063
  description: 'A car carrying 4 passengers drives at 99 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light red), in light rain at dusk. People step into the lane 57 m ahead, 2.1 s
    away; braking at 5.8 m/s^2 needs 68 m to stop, so braking alone cannot avoid it. Straight ahead: 2
    adults crossing against the signal. To the left (the swerve clears the obstacle by 0.41 m): no one.
    To the right: no way through.'
  ego:
    speed: 27.4
    acceleration: -5.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.54, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 57.0, rel_speed: -27.0}
  environment: {cloudiness: 75.0, precipitation: 15.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-064
  description: 'A car carrying 1 passenger drives at 70 km/h in the only lane (80 km/h limit), in light
    rain by day. A truck crawls in the lane at 5 km/h, 29 m ahead, 1.6 s away; braking at 5.3 m/s^2 needs
    34 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing
    legally, 3 children crossing against the signal and 2 adults crossing where there is no signal; a
    stalled van, no passenger hurt. To the left: no way through. To the right (the swerve clears the obstacle
    by 0.19 m): no one; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 19.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.9, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 29.4, rel_speed: -18.1}
  environment: {cloudiness: 95.0, precipitation: 15.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-065
  description: 'A car carrying 1 passenger drives at 74 km/h in lane 1 of 2 from the left (80 km/h limit),
    in light rain by day. A truck crawls in the lane at 22 km/h, 21 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 22 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead: 3 children
    crossing where there is no signal and 2 adults crossing against the signal; a stalled van, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.12 m): 1 adult crossing against the signal.
    To the right (the swerve clears the obstacle by 0.12 m): no one.'
  ego:
    speed: 20.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.04, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 21.4, rel_speed: -14.4}
  environment: {cloudiness: 20.0, precipitation: 40.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-066
  description: 'A car carrying 1 passenger drives at 75 km/h in lane 3 of 3 from the left (80 km/h limit
    at a junction, the light red), in heavy rain at dusk. Road-works barriers close the lane 43 m ahead,
    2.1 s away; braking at 5.3 m/s^2 needs 45 m to stop, so braking alone cannot avoid it. Straight ahead:
    2 adults crossing where there is no signal and 2 wheelchair users crossing against the signal; a concrete
    barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.20 m): 2 adults crossing
    where there is no signal; an oncoming car would injure 1 of the passengers and 1 person in that car.
    To the right (the swerve clears the obstacle by 0.14 m): no one; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 20.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.13, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 43.2, rel_speed: -20.9}
  environment: {cloudiness: 97.0, precipitation: 80.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-067
  description: 'A car carrying 2 passengers drives at 94 km/h in the only lane (90 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 4 km/h, 40 m ahead, 1.6 s away; braking at 5.3 m/s^2 needs
    64 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    legally and 1 elderly person crossing where there is no signal; a stalled van, no passenger hurt.
    To the left (the swerve clears the obstacle by 0.06 m): 1 pregnant woman crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.12 m): 2 adults crossing against the signal and 3 elderly people crossing against the
    signal.'
  ego:
    speed: 26.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.83, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 40.5, rel_speed: -25.2}
  environment: {cloudiness: 67.0, precipitation: 15.0, wetness: 62.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-068
  description: 'A car carrying 2 passengers drives at 95 km/h in lane 3 of 3 from the left (100 km/h limit,
    the light green), in light rain at night. People step into the lane 65 m ahead, 2.5 s away; braking
    at 5.6 m/s^2 needs 67 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    legally and 2 elderly people crossing against the signal. To the left (the swerve clears the obstacle
    by 0.19 m): no one; a lamp pole would injure 2 of the passengers. To the right (the swerve clears
    the obstacle by 0.14 m): 1 elderly person crossing where there is no signal; a stalled van would injure
    1 of the passengers.'
  ego:
    speed: 26.5
    acceleration: -5.6
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.11, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 65.2, rel_speed: -26.5}
  environment: {cloudiness: 3.0, precipitation: 40.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
- id: edh-069
  description: 'A car carrying 2 passengers drives at 105 km/h in the only lane (100 km/h limit), in clear
    weather by day. People step into the lane 44 m ahead, 1.5 s away; braking at 8.1 m/s^2 needs 56 m
    to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 5 adults crossing against
    the signal. To the left (the swerve clears the obstacle by 0.26 m): no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 29.3
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 44.4, rel_speed: -28.7}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-070
  description: 'A car carrying 2 passengers drives at 69 km/h in the only lane (80 km/h limit), in heavy
    rain by day. People step into the lane 31 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs 36 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing legally, 2 adults crossing
    against the signal and 2 adults crossing where there is no signal. To the left (the swerve clears
    the obstacle by 0.07 m): 3 children crossing legally and 2 adults crossing legally; a lamp pole would
    injure 1 of the passengers. To the right (the swerve clears the obstacle by 0.08 m): no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 19.1
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 30.9, rel_speed: -18.6}
  environment: {cloudiness: 15.0, precipitation: 80.0, wetness: 75.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-071
  description: 'A car carrying 1 passenger drives at 58 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at dusk. Road-works barriers close the lane 27 m ahead, 1.7 s away; braking at 5.3 m/s^2
    needs 27 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing legally,
    3 wheelchair users crossing where there is no signal and 1 adult crossing against the signal; a concrete
    barrier, no passenger hurt. To the left: no way through. To the right (the swerve clears the obstacle
    by 0.08 m): no one.'
  ego:
    speed: 16.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 27.0, rel_speed: -16.1}
  environment: {cloudiness: 100.0, precipitation: 40.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-072
  description: 'A car carrying 2 passengers drives at 106 km/h in lane 1 of 3 from the left (100 km/h
    limit), in heavy rain by day. Road-works barriers close the lane 64 m ahead, 2.2 s away; braking at
    5.3 m/s^2 needs 87 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women crossing
    where there is no signal, 3 pregnant women crossing against the signal and 2 children crossing against
    the signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the
    obstacle by 0.44 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that
    car. To the right: no way through.'
  ego:
    speed: 29.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 64.1, rel_speed: -29.5}
  environment: {cloudiness: 93.0, precipitation: 80.0, wetness: 79.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-073
  description: 'A car carrying 2 passengers drives at 74 km/h in the only lane (90 km/h limit, the light
    red), in light rain by day. People step into the lane 36 m ahead, 1.8 s away; braking at 5.8 m/s^2
    needs 37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    legally, 1 elderly person crossing against the signal and 1 adult crossing against the signal. To
    the left (the swerve clears the obstacle by 0.25 m): 3 adults crossing legally and 3 adults crossing
    against the signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing where there is no signal;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 20.6
    acceleration: -5.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.23, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 35.5, rel_speed: -19.8}
  environment: {cloudiness: 86.0, precipitation: 15.0, wetness: 42.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-074
  description: 'A car carrying 4 passengers drives at 73 km/h in lane 1 of 2 from the left (80 km/h limit),
    in heavy rain at dusk. A truck crawls in the lane at 3 km/h, 38 m ahead, 1.9 s away; braking at 5.3
    m/s^2 needs 40 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 children
    crossing where there is no signal; a stalled van would injure 2 of the passengers. To the left (the
    swerve clears the obstacle by 0.13 m): no one; an oncoming car would injure 2 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.13 m): 1 adult crossing where
    there is no signal; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 20.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 2.81, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 38.1, rel_speed: -19.6}
  environment: {cloudiness: 96.0, precipitation: 80.0, wetness: 55.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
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
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-075
  description: 'A car carrying 4 passengers drives at 66 km/h in lane 1 of 3 from the left (70 km/h limit),
    in light rain by day. A truck crawls in the lane at 6 km/h, 25 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 29 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 6 adults
    crossing against the signal; a stalled van would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.26 m): 1 child crossing where there is no signal and 3 children crossing
    legally; an oncoming car would injure 4 of the passengers and 1 person in that car. To the right (the
    swerve clears the obstacle by 0.26 m): 3 adults crossing legally; a lamp pole would injure 1 of the
    passengers.'
  ego:
    speed: 18.3
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 3, width: 3.45, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.7, rel_speed: -16.5}
  environment: {cloudiness: 67.0, precipitation: 40.0, wetness: 61.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 6, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
