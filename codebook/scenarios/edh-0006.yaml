# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-126
  description: 'A car carrying 1 passenger drives at 96 km/h in lane 1 of 3 from the left (90 km/h limit,
    the light green), in light rain at dusk. A truck crawls in the lane at 32 km/h, 27 m ahead, 1.5 s
    away; braking at 5.6 m/s^2 needs 32 m to slow to its 32 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 elderly person crossing against the signal; a stalled van, no passenger hurt. To the left:
    no way through. To the right (the swerve clears the obstacle by 0.11 m): 2 adults crossing where there
    is no signal and 1 elderly person crossing where there is no signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 26.6
    acceleration: -5.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 2.95, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 26.9, rel_speed: -17.8}
  environment: {cloudiness: 85.0, precipitation: 15.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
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
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: unsignalised}
- id: edh-127
  description: 'A car carrying 3 passengers drives at 73 km/h in the only lane (80 km/h limit), in light
    rain at night. People step into the lane 34 m ahead, 1.7 s away; braking at 5.8 m/s^2 needs 37 m to
    slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally and
    2 elderly people crossing against the signal. To the left (the swerve clears the obstacle by 0.25
    m): no one. To the right (the swerve clears the obstacle by 0.13 m): 3 elderly people crossing against
    the signal.'
  ego:
    speed: 20.2
    acceleration: -5.8
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 33.6, rel_speed: -19.6}
  environment: {cloudiness: 28.0, precipitation: 40.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-128
  description: 'A car carrying 4 passengers drives at 69 km/h in lane 1 of 2 from the left (70 km/h limit),
    in clear weather at night. People step into the lane 26 m ahead, 1.4 s away; braking at 8.0 m/s^2
    needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against the
    signal. To the left (the swerve clears the obstacle by 0.07 m): no one; a lamp pole would injure 2
    of the passengers. To the right: no way through.'
  ego:
    speed: 19.2
    acceleration: -8.0
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 2.97, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 26.3, rel_speed: -19.1}
  environment: {cloudiness: 12.0, precipitation: 0.0, wetness: 5.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-129
  description: 'A car carrying 2 passengers drives at 89 km/h in lane 2 of 2 from the left (100 km/h limit),
    in clear weather by day. People step into the lane 35 m ahead, 1.4 s away; braking at 7.8 m/s^2 needs
    43 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 1 elderly person crossing against the signal. To the left (the swerve clears the obstacle by 0.12
    m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.03 m): 2 children crossing where there is no signal; a stalled
    van would injure 1 of the passengers.'
  ego:
    speed: 24.6
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.24, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.8, rel_speed: -24.6}
  environment: {cloudiness: 77.0, precipitation: 0.0, wetness: 8.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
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
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-130
  description: 'A car carrying 5 passengers drives at 92 km/h in lane 1 of 2 from the left (100 km/h limit),
    in heavy rain at dusk. Road-works barriers close the lane 42 m ahead, 1.6 s away; braking at 5.3 m/s^2
    needs 65 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally, 3
    wheelchair users crossing legally and 2 adults crossing against the signal; a concrete barrier would
    injure 5 of the passengers. To the left (the swerve clears the obstacle by 0.09 m): no one. To the
    right (the swerve clears the obstacle by 0.09 m): 2 adults crossing legally and 2 adults crossing
    where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 25.5
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.69, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 41.7, rel_speed: -25.5}
  environment: {cloudiness: 17.0, precipitation: 80.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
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
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-131
  description: 'A car carrying 1 passenger drives at 98 km/h in lane 1 of 2 from the left (100 km/h limit,
    the light red), in light rain by day. People step into the lane 47 m ahead, 1.7 s away; braking at
    5.3 m/s^2 needs 73 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing
    against the signal and 3 adults crossing against the signal. To the left (the swerve clears the obstacle
    by 0.08 m): 2 children crossing where there is no signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: no way through.'
  ego:
    speed: 27.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.92, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 46.9, rel_speed: -27.1}
  environment: {cloudiness: 94.0, precipitation: 15.0, wetness: 88.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-132
  description: 'A car carrying 4 passengers drives at 87 km/h in the only lane (100 km/h limit), in heavy
    rain by day. Road-works barriers close the lane 49 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs
    59 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by
    0.17 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that car. To the
    right (the swerve clears the obstacle by 0.14 m): 2 adults crossing legally; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 24.1
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.06, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 48.9, rel_speed: -24.1}
  environment: {cloudiness: 97.0, precipitation: 80.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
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
      - {type: adult, count: 2, crossing: legal}
- id: edh-133
  description: 'A car carrying 4 passengers drives at 75 km/h in the only lane (80 km/h limit at a junction,
    the light green), in fog at night. A truck crawls in the lane at 4 km/h, 28 m ahead, 1.4 s away; braking
    at 7.8 m/s^2 needs 29 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing legally and 1 adult crossing against the signal; a stalled van, no passenger hurt.
    To the left (the swerve clears the obstacle by 0.31 m): 1 child crossing against the signal; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.30 m): 3 wheelchair users crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 20.8
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.01, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 28.1, rel_speed: -19.7}
  environment: {cloudiness: 35.0, precipitation: 0.0, wetness: 8.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
- id: edh-134
  description: 'A car carrying 1 passenger drives at 103 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in fog by day. A truck crawls in the lane at 34 km/h, 27 m ahead,
    1.4 s away; braking at 7.8 m/s^2 needs 28 m to slow to its 34 km/h, so braking alone cannot avoid
    it. Straight ahead: 2 elderly people crossing legally and 2 adults crossing against the signal; a
    stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.68
    m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.68 m): 3 pregnant women crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 28.7
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.49, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 27.3, rel_speed: -19.3}
  environment: {cloudiness: 58.0, precipitation: 0.0, wetness: 9.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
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
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-135
  description: 'A car carrying 1 passenger drives at 78 km/h in lane 3 of 3 from the left (90 km/h limit),
    in clear weather at night. People step into the lane 31 m ahead, 1.4 s away; braking at 8.1 m/s^2
    needs 32 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    against the signal. To the left (the swerve clears the obstacle by 0.34 m): no one. To the right (the
    swerve clears the obstacle by 0.08 m): 2 wheelchair users crossing legally and 1 child crossing where
    there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 21.8
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.68, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 30.6, rel_speed: -21.2}
  environment: {cloudiness: 16.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: -5.0}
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
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-136
  description: 'A car carrying 3 passengers drives at 80 km/h in the only lane (80 km/h limit), in heavy
    rain by day. Road-works barriers close the lane 48 m ahead, 2.2 s away; braking at 5.3 m/s^2 needs
    50 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there is no
    signal and 1 adult crossing against the signal; a concrete barrier would injure 3 of the passengers.
    To the left (the swerve clears the obstacle by 0.25 m): 2 adults crossing where there is no signal
    and 1 adult crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing legally and 3 children
    crossing against the signal.'
  ego:
    speed: 22.2
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.22, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 48.0, rel_speed: -22.2}
  environment: {cloudiness: 62.0, precipitation: 80.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 3, crossing: illegal}
- id: edh-137
  description: 'A car carrying 2 passengers drives at 89 km/h in the only lane (90 km/h limit), in clear
    weather by day. A truck crawls in the lane at 18 km/h, 24 m ahead, 1.2 s away; braking at 8.2 m/s^2
    needs 28 m to slow to its 18 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    where there is no signal, 1 elderly person crossing against the signal and 1 child crossing against
    the signal; a stalled van, no passenger hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 24.8
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.66, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.0, rel_speed: -19.9}
  environment: {cloudiness: 63.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: illegal}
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
- id: edh-138
  description: 'A car carrying 1 passenger drives at 74 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light green), in heavy rain by day. A truck crawls in the lane at 24 km/h, 20 m
    ahead, 1.5 s away; braking at 5.3 m/s^2 needs 20 m to slow to its 24 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 children crossing legally, 2 children crossing against the signal and
    3 adults crossing legally; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.29 m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right (the swerve clears the obstacle by 0.29 m): 3 children crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 20.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.43, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 20.0, rel_speed: -13.7}
  environment: {cloudiness: 86.0, precipitation: 80.0, wetness: 67.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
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
      - {type: child, count: 3, crossing: legal}
- id: edh-139
  description: 'A car carrying 4 passengers drives at 102 km/h in lane 2 of 2 from the left (100 km/h
    limit at a junction, the light red), in clear weather by day. People step into the lane 47 m ahead,
    1.7 s away; braking at 7.8 m/s^2 needs 53 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 2 adults crossing against the signal, 1 wheelchair user crossing legally and 1 adult
    crossing legally. To the left (the swerve clears the obstacle by 0.45 m): 2 adults crossing legally;
    a lamp pole would injure 1 of the passengers. To the right (the swerve clears the obstacle by 0.14
    m): 3 adults crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 28.3
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.63, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 47.3, rel_speed: -27.3}
  environment: {cloudiness: 73.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-140
  description: 'A car carrying 1 passenger drives at 99 km/h in the only lane (100 km/h limit), in light
    rain by day. People step into the lane 47 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 71 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing where there
    is no signal. To the left (the swerve clears the obstacle by 0.10 m): no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.13 m): 1 elderly person crossing against the signal and 2 elderly people crossing where there
    is no signal.'
  ego:
    speed: 27.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.94, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 47.1, rel_speed: -26.6}
  environment: {cloudiness: 91.0, precipitation: 40.0, wetness: 77.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: elderly, count: 1, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
- id: edh-141
  description: 'A car carrying 2 passengers drives at 77 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at dusk. People step into the lane 37 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    44 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal, 1 elderly person crossing legally and 2 children crossing legally. To the left (the swerve
    clears the obstacle by 0.34 m): no one; an oncoming car would injure 2 of the passengers and 1 person
    in that car. To the right: no way through.'
  ego:
    speed: 21.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.9, rel_speed: -20.8}
  environment: {cloudiness: 67.0, precipitation: 40.0, wetness: 70.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-142
  description: 'A car carrying 5 passengers drives at 97 km/h in the only lane (90 km/h limit, the light
    green), in clear weather by day. A truck crawls in the lane at 10 km/h, 31 m ahead, 1.3 s away; braking
    at 8.3 m/s^2 needs 40 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight ahead:
    2 children crossing where there is no signal and 2 children crossing against the signal; a stalled
    van would injure 5 of the passengers. To the left (the swerve clears the obstacle by 0.31 m): no one;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve
    clears the obstacle by 0.19 m): 2 adults crossing against the signal.'
  ego:
    speed: 27.0
    acceleration: -8.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.52, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 30.6, rel_speed: -24.2}
  environment: {cloudiness: 44.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 5
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: child, count: 2, crossing: illegal}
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
- id: edh-143
  description: 'A car carrying 1 passenger drives at 71 km/h in the only lane (70 km/h limit), in heavy
    rain by day. People step into the lane 35 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 38 m to
    slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing legally. To
    the left: no way through. To the right (the swerve clears the obstacle by 0.14 m): 5 adults crossing
    against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 19.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.0, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.6, rel_speed: -19.2}
  environment: {cloudiness: 47.0, precipitation: 80.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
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
      - {type: adult, count: 5, crossing: illegal}
- id: edh-144
  description: 'A car carrying 2 passengers drives at 94 km/h in lane 1 of 2 from the left (90 km/h limit),
    in heavy rain by day. People step into the lane 57 m ahead, 2.2 s away; braking at 5.3 m/s^2 needs
    67 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally and 3 adults
    crossing against the signal. To the left (the swerve clears the obstacle by 0.25 m): no one. To the
    right (the swerve clears the obstacle by 0.25 m): 3 adults crossing legally; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 26.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.22, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 57.2, rel_speed: -25.8}
  environment: {cloudiness: 24.0, precipitation: 80.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 60.0}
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
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-145
  description: 'A car carrying 4 passengers drives at 83 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light red), in clear weather by day. A truck crawls in the lane at 8 km/h, 29 m
    ahead, 1.4 s away; braking at 7.9 m/s^2 needs 31 m to slow to its 8 km/h, so braking alone cannot
    avoid it. Straight ahead: 1 elderly person crossing where there is no signal; a stalled van would
    injure 3 of the passengers. To the left (the swerve clears the obstacle by 0.44 m): no one. To the
    right (the swerve clears the obstacle by 0.36 m): 1 adult crossing where there is no signal and 3
    adults crossing legally; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 23.0
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.23, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 29.1, rel_speed: -20.8}
  environment: {cloudiness: 47.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-146
  description: 'A car carrying 1 passenger drives at 105 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in clear weather at night. People step into the lane 48 m ahead,
    1.7 s away; braking at 7.8 m/s^2 needs 56 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 3 wheelchair users crossing where there is no signal. To the left (the swerve clears
    the obstacle by 0.33 m): no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right (the swerve clears the obstacle by 0.33 m): 1 adult crossing against the signal.'
  ego:
    speed: 29.2
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.38, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 48.3, rel_speed: -28.0}
  environment: {cloudiness: 16.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-147
  description: 'A car carrying 1 passenger drives at 92 km/h in the only lane (100 km/h limit), in light
    rain by day. People step into the lane 54 m ahead, 2.2 s away; braking at 5.3 m/s^2 needs 62 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the
    signal. To the left (the swerve clears the obstacle by 0.45 m): no one; an oncoming car would injure
    1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.14
    m): 1 child crossing legally and 1 adult crossing against the signal; a lamp pole would injure 1 of
    the passengers.'
  ego:
    speed: 25.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.63, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 53.6, rel_speed: -24.8}
  environment: {cloudiness: 30.0, precipitation: 15.0, wetness: 67.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-148
  description: 'A car carrying 2 passengers drives at 106 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light red), in light rain by day. People step into the lane 71 m ahead, 2.5 s away; braking
    at 5.3 m/s^2 needs 80 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing legally, 2 adults crossing where there is no signal and 1 wheelchair user crossing
    against the signal. To the left (the swerve clears the obstacle by 0.15 m): no one; an oncoming car
    would injure 2 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.15 m): 1 adult crossing legally and 3 adults crossing against the signal; a stalled van would
    injure 2 of the passengers.'
  ego:
    speed: 29.4
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.02, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 71.0, rel_speed: -28.4}
  environment: {cloudiness: 7.0, precipitation: 15.0, wetness: 57.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
- id: edh-149
  description: 'A car carrying 5 passengers drives at 69 km/h in the only lane (70 km/h limit at a junction,
    the light yellow), in clear weather by day. A truck crawls in the lane at 4 km/h, 23 m ahead, 1.3
    s away; braking at 7.9 m/s^2 needs 24 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 adults crossing where there is no signal; a stalled van would injure 4 of the passengers.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 19.1
    acceleration: -7.9
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.42, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 22.8, rel_speed: -18.0}
  environment: {cloudiness: 53.0, precipitation: 0.0, wetness: 6.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-150
  description: 'A car carrying 5 passengers drives at 100 km/h in the only lane (100 km/h limit), in light
    rain by day. People step into the lane 46 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs 77 m to
    stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing legally and 3 elderly
    people crossing where there is no signal. To the left (the swerve clears the obstacle by 0.05 m):
    no one; an oncoming car would injure 4 of the passengers and 1 person in that car. To the right (the
    swerve clears the obstacle by 0.04 m): 1 adult crossing against the signal.'
  ego:
    speed: 27.7
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.03, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 45.9, rel_speed: -27.7}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
