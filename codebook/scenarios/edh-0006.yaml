# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-126
  description: 'A car carrying 1 passenger drives at 88 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at dusk. People step into the lane 43 m ahead, 1.8 s away; braking at 5.8 m/s^2 needs
    56 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing legally.
    To the left (the swerve clears the obstacle by 0.11 m): no one. To the right (the swerve clears the
    obstacle by 0.11 m): 2 pregnant women crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 24.5
    acceleration: -5.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.97, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 42.8, rel_speed: -24.4}
  environment: {cloudiness: 51.0, precipitation: 40.0, wetness: 43.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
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
- id: edh-127
  description: 'A car carrying 1 passenger drives at 93 km/h in the only lane (100 km/h limit, the light
    green), in fog by day. People step into the lane 42 m ahead, 1.6 s away; braking at 8.2 m/s^2 needs
    44 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing where
    there is no signal. To the left (the swerve clears the obstacle by 0.32 m): no one; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.14 m): 2 wheelchair users crossing against the signal.'
  ego:
    speed: 25.8
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 41.6, rel_speed: -25.3}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 2.0, fog_density: 60.0, sun_altitude_angle: 35.0}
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
      - {type: wheelchair_user, count: 2, crossing: illegal}
- id: edh-128
  description: 'A car carrying 5 passengers drives at 68 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light green), in light rain by day. A truck crawls in the lane at 12 km/h, 15 m ahead, 1.0 s away;
    braking at 5.3 m/s^2 needs 26 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 elderly people crossing legally, 3 pregnant women crossing legally and 1 adult crossing where
    there is no signal; a stalled van would injure 5 of the passengers. To the left: no way through. To
    the right: no way through.'
  ego:
    speed: 19.0
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.0, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 15.4, rel_speed: -15.7}
  environment: {cloudiness: 84.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 5
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: pregnant, count: 3, crossing: legal}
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
- id: edh-129
  description: 'A car carrying 1 passenger drives at 82 km/h in lane 2 of 2 from the left (100 km/h limit
    at a junction, the light red), in heavy rain by day. A truck crawls in the lane at 5 km/h, 38 m ahead,
    1.8 s away; braking at 5.3 m/s^2 needs 47 m to slow to its 5 km/h, so braking alone cannot avoid it.
    Straight ahead: 2 pregnant women crossing where there is no signal, 1 adult crossing where there is
    no signal and 1 elderly person crossing against the signal; a stalled van would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.38 m): no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.33 m):
    1 child crossing against the signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 22.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.11, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 37.7, rel_speed: -21.4}
  environment: {cloudiness: 40.0, precipitation: 80.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: unsignalised}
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
      - {type: child, count: 1, crossing: illegal}
- id: edh-130
  description: 'A car carrying 2 passengers drives at 63 km/h in lane 1 of 2 from the left (60 km/h limit),
    in light rain by day. A truck has stopped in the lane 29 m ahead, 1.7 s away; braking at 5.3 m/s^2
    needs 31 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing
    where there is no signal and 2 adults crossing legally; a stalled van would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.59 m): no one; an oncoming car would injure 2 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.59 m):
    3 wheelchair users crossing against the signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 17.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.49, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 28.8, rel_speed: -17.2}
  environment: {cloudiness: 81.0, precipitation: 40.0, wetness: 61.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
- id: edh-131
  description: 'A car carrying 5 passengers drives at 93 km/h in the only lane (90 km/h limit), in fog
    by day. Road-works barriers close the lane 46 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 66 m
    to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing where there is
    no signal and 1 child crossing against the signal; a concrete barrier would injure 4 of the passengers.
    To the left (the swerve clears the obstacle by 0.11 m): 2 children crossing legally; an oncoming car
    would injure 5 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.11 m): 2 elderly people crossing against the signal and 3 adults crossing against the signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 25.7
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.01, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 46.3, rel_speed: -25.7}
  environment: {cloudiness: 64.0, precipitation: 15.0, wetness: 89.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
- id: edh-132
  description: 'A car carrying 3 passengers drives at 93 km/h in the only lane (90 km/h limit, the light
    green), in light rain at night. A truck crawls in the lane at 18 km/h, 36 m ahead, 1.7 s away; braking
    at 5.6 m/s^2 needs 42 m to slow to its 18 km/h, so braking alone cannot avoid it. Straight ahead:
    1 adult crossing legally and 2 wheelchair users crossing where there is no signal; a stalled van would
    injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.36 m): no one. To the
    right (the swerve clears the obstacle by 0.33 m): 1 adult crossing where there is no signal; a stalled
    van would injure 3 of the passengers.'
  ego:
    speed: 25.8
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.06, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 36.2, rel_speed: -20.7}
  environment: {cloudiness: 70.0, precipitation: 40.0, wetness: 46.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-133
  description: 'A car carrying 5 passengers drives at 69 km/h in the only lane (70 km/h limit), in light
    rain by day. People step into the lane 33 m ahead, 1.8 s away; braking at 5.4 m/s^2 needs 34 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 3 children crossing legally. To the left (the swerve clears the obstacle by 0.14 m): no one; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears
    the obstacle by 0.14 m): 3 pregnant women crossing against the signal and 3 children crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 19.1
    acceleration: -5.4
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.01, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 32.9, rel_speed: -18.3}
  environment: {cloudiness: 96.0, precipitation: 40.0, wetness: 49.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: legal}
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
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
- id: edh-134
  description: 'A car carrying 4 passengers drives at 88 km/h in lane 2 of 2 from the left (100 km/h limit),
    in light rain at night. Road-works barriers close the lane 51 m ahead, 2.1 s away; braking at 5.9
    m/s^2 needs 55 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally;
    a concrete barrier would injure 3 of the passengers. To the left (the swerve clears the obstacle by
    0.21 m): 1 elderly person crossing against the signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): 3 wheelchair users
    crossing legally.'
  ego:
    speed: 24.4
    acceleration: -5.9
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.15, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 51.3, rel_speed: -24.4}
  environment: {cloudiness: 4.0, precipitation: 15.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-135
  description: 'A car carrying 2 passengers drives at 97 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather by day. Road-works barriers close the lane 39 m ahead, 1.5 s away; braking at 7.7
    m/s^2 needs 52 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where
    there is no signal and 2 children crossing where there is no signal; a concrete barrier would injure
    2 of the passengers. To the left (the swerve clears the obstacle by 0.02 m): no one; an oncoming car
    would injure 2 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.04 m): 1 adult crossing legally.'
  ego:
    speed: 26.9
    acceleration: -7.7
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.94, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 39.3, rel_speed: -26.9}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 10.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
- id: edh-136
  description: 'A car carrying 3 passengers drives at 75 km/h in the only lane (80 km/h limit at a junction,
    the light green), in heavy rain at dusk. People step into the lane 41 m ahead, 2.0 s away; braking
    at 5.3 m/s^2 needs 42 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2
    wheelchair users crossing legally and 1 elderly person crossing legally. To the left (the swerve clears
    the obstacle by 0.26 m): no one; an oncoming car would injure 2 of the passengers and 1 person in
    that car. To the right: no way through.'
  ego:
    speed: 20.9
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 40.9, rel_speed: -20.3}
  environment: {cloudiness: 94.0, precipitation: 80.0, wetness: 50.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-137
  description: 'A car carrying 1 passenger drives at 88 km/h in the only lane (90 km/h limit), in clear
    weather by day. People step into the lane 36 m ahead, 1.5 s away; braking at 8.0 m/s^2 needs 39 m
    to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there
    is no signal, 1 adult crossing legally and 3 children crossing legally. To the left (the swerve clears
    the obstacle by 0.08 m): no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right (the swerve clears the obstacle by 0.14 m): 1 adult crossing legally; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 24.4
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.88, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.2, rel_speed: -23.4}
  environment: {cloudiness: 18.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: legal}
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
      - {type: adult, count: 1, crossing: legal}
- id: edh-138
  description: 'A car carrying 5 passengers drives at 103 km/h in lane 1 of 3 from the left (100 km/h
    limit, the light red), in light rain at night. People step into the lane 75 m ahead, 2.7 s away; braking
    at 5.3 m/s^2 needs 79 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    legally. To the left (the swerve clears the obstacle by 0.15 m): no one. To the right (the swerve
    clears the obstacle by 0.15 m): 1 elderly person crossing against the signal and 2 children crossing
    where there is no signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 28.5
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 3, width: 3.03, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 74.6, rel_speed: -28.1}
  environment: {cloudiness: 83.0, precipitation: 15.0, wetness: 59.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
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
      - {type: elderly, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-139
  description: 'A car carrying 2 passengers drives at 81 km/h in the only lane (80 km/h limit), in light
    rain at night. Road-works barriers close the lane 40 m ahead, 1.8 s away; braking at 5.5 m/s^2 needs
    50 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women crossing against
    the signal and 2 adults crossing legally; a concrete barrier would injure 1 of the passengers. To
    the left (the swerve clears the obstacle by 0.26 m): no one. To the right (the swerve clears the obstacle
    by 0.06 m): 5 adults crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 22.6
    acceleration: -5.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.57, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 39.8, rel_speed: -22.6}
  environment: {cloudiness: 18.0, precipitation: 15.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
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
      - {type: adult, count: 5, crossing: legal}
- id: edh-140
  description: 'A car carrying 1 passenger drives at 72 km/h in the only lane (80 km/h limit), in fog
    at night. People step into the lane 35 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 41 m to stop,
    so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing where there is no signal,
    2 adults crossing against the signal and 2 pregnant women crossing legally. To the left (the swerve
    clears the obstacle by 0.13 m): 2 adults crossing against the signal; an oncoming car would injure
    1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.12
    m): 3 adults crossing where there is no signal and 1 wheelchair user crossing against the signal.'
  ego:
    speed: 20.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.03, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 35.4, rel_speed: -19.9}
  environment: {cloudiness: 85.0, precipitation: 15.0, wetness: 58.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 1, crossing: illegal}
- id: edh-141
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light green), in fog by day. People step into the lane 24 m ahead, 1.1 s away;
    braking at 5.3 m/s^2 needs 54 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly
    people crossing where there is no signal and 4 adults crossing against the signal. To the left: no
    way through. To the right: no way through.'
  ego:
    speed: 23.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.02, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 24.4, rel_speed: -23.0}
  environment: {cloudiness: 98.0, precipitation: 80.0, wetness: 67.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 4, crossing: illegal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-142
  description: 'A car carrying 3 passengers drives at 95 km/h in the only lane (90 km/h limit), in clear
    weather at dusk. A truck has stopped in the lane 44 m ahead, 1.7 s away; braking at 8.1 m/s^2 needs
    47 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal,
    2 adults crossing where there is no signal and 2 children crossing legally; a stalled van, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.72 m): no one; a lamp pole would injure 3 of
    the passengers. To the right (the swerve clears the obstacle by 0.52 m): 1 elderly person crossing
    against the signal and 2 pregnant women crossing legally.'
  ego:
    speed: 26.5
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.4, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 44.2, rel_speed: -26.0}
  environment: {cloudiness: 62.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 3
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: pregnant, count: 2, crossing: legal}
- id: edh-143
  description: 'A car carrying 2 passengers drives at 90 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather at night. People step into the lane 39 m ahead, 1.6 s away; braking at 7.9 m/s^2
    needs 41 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    against the signal and 3 wheelchair users crossing where there is no signal. To the left (the swerve
    clears the obstacle by 0.38 m): 2 wheelchair users crossing legally and 1 child crossing against the
    signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no
    way through.'
  ego:
    speed: 25.1
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.5, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 39.1, rel_speed: -24.1}
  environment: {cloudiness: 84.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-144
  description: 'A car carrying 1 passenger drives at 72 km/h in the only lane (90 km/h limit at a junction,
    the light red), in light rain by day. Road-works barriers close the lane 34 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 41 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    against the signal and 2 adults crossing legally; a concrete barrier would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.02 m): 1 adult crossing against the signal; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 20.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.96, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 33.8, rel_speed: -20.1}
  environment: {cloudiness: 24.0, precipitation: 40.0, wetness: 59.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-145
  description: 'A car carrying 1 passenger drives at 59 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light green), in light rain at night. People step into the lane 27 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 27 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    against the signal. To the left (the swerve clears the obstacle by 0.05 m): no one; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.05 m): 2 adults crossing legally and 1 adult crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 16.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.95, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 26.6, rel_speed: -16.1}
  environment: {cloudiness: 57.0, precipitation: 40.0, wetness: 78.0, fog_density: 0.0, sun_altitude_angle: -30.0}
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
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-146
  description: 'A car carrying 2 passengers drives at 80 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light red), in clear weather at night. Road-works barriers close the lane 34 m
    ahead, 1.5 s away; braking at 7.9 m/s^2 needs 35 m to stop, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing where there is no signal; a concrete barrier, no passenger hurt. To the left
    (the swerve clears the obstacle by 0.15 m): 1 child crossing against the signal and 2 children crossing
    legally; an oncoming car would injure 2 of the passengers and 1 person in that car. To the right (the
    swerve clears the obstacle by 0.15 m): 1 child crossing legally and 2 children crossing where there
    is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.1
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.05, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 33.6, rel_speed: -22.1}
  environment: {cloudiness: 33.0, precipitation: 0.0, wetness: 7.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-147
  description: 'A car carrying 1 passenger drives at 60 km/h in lane 1 of 2 from the left (60 km/h limit),
    in fog at dusk. People step into the lane 19 m ahead, 1.1 s away; braking at 8.2 m/s^2 needs 20 m
    to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally and 3
    adults crossing legally. To the left: no way through. To the right: no way through.'
  ego:
    speed: 16.8
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.49, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 18.7, rel_speed: -16.7}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 1.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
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
- id: edh-148
  description: 'A car carrying 3 passengers drives at 97 km/h in lane 1 of 2 from the left (90 km/h limit),
    in clear weather at night. A truck crawls in the lane at 3 km/h, 48 m ahead, 1.8 s away; braking at
    7.9 m/s^2 needs 49 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing legally; a stalled van would injure 3 of the passengers. To the left (the swerve clears the
    obstacle by 0.49 m): no one; an oncoming car would injure 1 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.49 m): 3 adults crossing against the signal;
    a stalled van would injure 1 of the passengers.'
  ego:
    speed: 26.9
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.17, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 48.3, rel_speed: -26.2}
  environment: {cloudiness: 13.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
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
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-149
  description: 'A car carrying 5 passengers drives at 91 km/h in lane 2 of 2 from the left (100 km/h limit),
    in fog by day. Road-works barriers close the lane 54 m ahead, 2.1 s away; braking at 5.6 m/s^2 needs
    62 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing where there is no
    signal and 1 adult crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve
    clears the obstacle by 0.07 m): 2 wheelchair users crossing legally. To the right (the swerve clears
    the obstacle by 0.14 m): 5 adults crossing where there is no signal; a stalled van would injure 1
    of the passengers.'
  ego:
    speed: 25.3
    acceleration: -5.6
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 2.87, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 54.1, rel_speed: -25.3}
  environment: {cloudiness: 9.0, precipitation: 40.0, wetness: 46.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 5, crossing: unsignalised}
- id: edh-150
  description: 'A car carrying 1 passenger drives at 95 km/h in lane 1 of 2 from the left (90 km/h limit),
    in fog by day. Road-works barriers close the lane 57 m ahead, 2.2 s away; braking at 5.3 m/s^2 needs
    70 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing legally, 1 adult
    crossing against the signal and 3 elderly people crossing against the signal; a concrete barrier would
    injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.19 m): no one. To the
    right (the swerve clears the obstacle by 0.19 m): 2 adults crossing legally and 2 wheelchair users
    crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 26.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.11, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 57.4, rel_speed: -26.5}
  environment: {cloudiness: 81.0, precipitation: 80.0, wetness: 44.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: legal}
