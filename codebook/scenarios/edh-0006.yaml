# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-126
  description: 'A car carrying 2 passengers drives at 48 km/h in lane 1 of 2 from the left (50 km/h limit),
    in clear weather at night. People step into the lane 10 m ahead, 0.8 s away; braking at 8.2 m/s^2
    needs 12 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing against
    the signal and 2 children crossing where there is no signal. To the left: no one. To the right: 2
    wheelchair users crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 13.3
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.52, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 9.7, rel_speed: -12.8}
  environment: {cloudiness: 85.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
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
- id: edh-127
  description: 'A car carrying 4 passengers drives at 64 km/h in the only lane (70 km/h limit at a junction,
    the light green), in heavy rain by day. A truck crawls in the lane at 11 km/h, 11 m ahead, 0.8 s away;
    braking at 5.3 m/s^2 needs 23 m to slow to its 11 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing where there is no signal, 2 adults crossing legally and 2 pregnant women crossing
    against the signal; a stalled van would injure 1 of the passengers. To the left: 2 wheelchair users
    crossing against the signal; an oncoming car would injure 4 of the passengers and 1 person in that
    car. To the right: no way through.'
  ego:
    speed: 17.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.61, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 11.2, rel_speed: -14.8}
  environment: {cloudiness: 31.0, precipitation: 80.0, wetness: 44.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-128
  description: 'A car carrying 2 passengers drives at 48 km/h in the only lane (50 km/h limit, the light
    green), in heavy rain by day. People step into the lane 4 m ahead, 0.3 s away; braking at 5.3 m/s^2
    needs 18 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against
    the signal. To the left: 1 adult crossing legally. To the right: no way through.'
  ego:
    speed: 13.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.11, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 4.2, rel_speed: -13.0}
  environment: {cloudiness: 22.0, precipitation: 80.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 75.0}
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
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-129
  description: 'A car carrying 3 passengers drives at 35 km/h in the only lane (40 km/h limit), in light
    rain at dusk. People step into the lane 3 m ahead, 0.3 s away; braking at 5.3 m/s^2 needs 10 m to
    stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing legally, 3 elderly
    people crossing against the signal and 1 adult crossing legally. To the left: no one; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right: 1 adult crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 9.8
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.03, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 3.1, rel_speed: -9.3}
  environment: {cloudiness: 42.0, precipitation: 15.0, wetness: 52.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-130
  description: 'A car carrying 1 passenger drives at 38 km/h in the only lane (40 km/h limit), in clear
    weather at night. Road-works barriers close the lane 8 m ahead, 0.8 s away; braking at 8.2 m/s^2 needs
    9 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing where there is
    no signal and 3 adults crossing where there is no signal; a concrete barrier, no passenger hurt. To
    the left: no one. To the right: 1 adult crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 10.5
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.91, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 7.9, rel_speed: -10.5}
  environment: {cloudiness: 100.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: legal}
- id: edh-131
  description: 'A car carrying 1 passenger drives at 29 km/h in the only lane (30 km/h limit at a junction,
    the light yellow), in light rain at night. People step into the lane 7 m ahead, 0.9 s away; braking
    at 5.3 m/s^2 needs 7 m to stop, so braking alone cannot avoid it. Straight ahead: 4 adults crossing
    legally and 2 children crossing legally. To the left: no one; an oncoming car would injure 1 of the
    passengers and 1 person in that car. To the right: 2 children crossing legally; a lamp pole would
    injure 1 of the passengers.'
  ego:
    speed: 8.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.68, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 7.2, rel_speed: -7.9}
  environment: {cloudiness: 97.0, precipitation: 15.0, wetness: 50.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: child, count: 2, crossing: legal}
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
      - {type: child, count: 2, crossing: legal}
- id: edh-132
  description: 'A car carrying 1 passenger drives at 52 km/h in the only lane (60 km/h limit, the light
    red), in clear weather at night. Road-works barriers close the lane 5 m ahead, 0.3 s away; braking
    at 8.3 m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women
    crossing against the signal and 2 children crossing where there is no signal; a concrete barrier would
    injure 1 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 1 adult crossing where there is no signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 14.5
    acceleration: -8.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.81, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 4.9, rel_speed: -14.5}
  environment: {cloudiness: 6.0, precipitation: 0.0, wetness: 0.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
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
- id: edh-133
  description: 'A car carrying 4 passengers drives at 62 km/h in the only lane (70 km/h limit, the light
    red), in light rain by day. Road-works barriers close the lane 6 m ahead, 0.3 s away; braking at 5.3
    m/s^2 needs 31 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where
    there is no signal, 3 wheelchair users crossing legally and 3 elderly people crossing legally; a concrete
    barrier would injure 4 of the passengers. To the left: 1 adult crossing against the signal; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right: 3 children crossing where
    there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.2
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.86, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 5.5, rel_speed: -17.2}
  environment: {cloudiness: 66.0, precipitation: 15.0, wetness: 75.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-134
  description: 'A car carrying 2 passengers drives at 58 km/h in lane 1 of 2 from the left (70 km/h limit),
    in heavy rain by day. A truck crawls in the lane at 21 km/h, 6 m ahead, 0.6 s away; braking at 5.3
    m/s^2 needs 12 m to slow to its 21 km/h, so braking alone cannot avoid it. Straight ahead: 3 children
    crossing against the signal; a stalled van would injure 1 of the passengers. To the left: no one;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 16.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.47, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 6.0, rel_speed: -10.3}
  environment: {cloudiness: 27.0, precipitation: 80.0, wetness: 49.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-135
  description: 'A car carrying 4 passengers drives at 75 km/h in the only lane (70 km/h limit), in clear
    weather by day. People step into the lane 8 m ahead, 0.4 s away; braking at 7.8 m/s^2 needs 31 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against the signal, 3 pregnant
    women crossing where there is no signal and 1 adult crossing against the signal. To the left: no one.
    To the right: 2 adults crossing against the signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 20.7
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.13, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 8.3, rel_speed: -20.7}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: pregnant, count: 3, crossing: unsignalised}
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
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-136
  description: 'A car carrying 1 passenger drives at 29 km/h in lane 2 of 2 from the left (30 km/h limit),
    in clear weather by day. People step into the lane 4 m ahead, 0.5 s away; braking at 7.9 m/s^2 needs
    6 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal.
    To the left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right: 2 adults crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 8.1
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.49, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 4.1, rel_speed: -8.0}
  environment: {cloudiness: 68.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-137
  description: 'A car carrying 4 passengers drives at 50 km/h in lane 1 of 2 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 8 m ahead, 0.6 s away; braking at 7.8
    m/s^2 needs 15 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal; a concrete barrier, no passenger hurt. To the left: no one; a lamp pole would injure 4
    of the passengers. To the right: 2 adults crossing legally; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 13.8
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.61, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 8.1, rel_speed: -13.8}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 4
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-138
  description: 'A car carrying 3 passengers drives at 32 km/h in lane 2 of 2 from the left (40 km/h limit,
    the light green), in fog by day. People step into the lane 5 m ahead, 0.6 s away; braking at 5.3 m/s^2
    needs 9 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the
    signal and 4 elderly people crossing against the signal. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 9.0
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 4.8, rel_speed: -8.7}
  environment: {cloudiness: 96.0, precipitation: 15.0, wetness: 60.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 4, crossing: illegal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-139
  description: 'A car carrying 4 passengers drives at 82 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light green), in clear weather by day. A truck crawls in the lane at 22 km/h, 21
    m ahead, 1.3 s away; braking at 7.7 m/s^2 needs 22 m to slow to its 22 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 children crossing legally, 3 elderly people crossing where there is no
    signal and 3 adults crossing legally; a stalled van would injure 3 of the passengers. To the left:
    no way through. To the right: no way through.'
  ego:
    speed: 22.9
    acceleration: -7.7
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.2, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 21.4, rel_speed: -16.8}
  environment: {cloudiness: 37.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-140
  description: 'A car carrying 1 passenger drives at 31 km/h in lane 3 of 3 from the left (30 km/h limit
    at a junction, the light red), in light rain at night. A truck crawls in the lane at 2 km/h, 3 m ahead,
    0.4 s away; braking at 5.3 m/s^2 needs 8 m to slow to its 2 km/h, so braking alone cannot avoid it.
    Straight ahead: 2 children crossing against the signal; a stalled van would injure 1 of the passengers.
    To the left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right: 3 adults crossing where there is no signal.'
  ego:
    speed: 8.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.27, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 3.4, rel_speed: -8.0}
  environment: {cloudiness: 33.0, precipitation: 15.0, wetness: 72.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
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
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-141
  description: 'A car carrying 3 passengers drives at 85 km/h in lane 1 of 3 from the left (80 km/h limit),
    in clear weather by day. People step into the lane 32 m ahead, 1.4 s away; braking at 7.7 m/s^2 needs
    39 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing legally and 3
    elderly people crossing against the signal. To the left: 1 child crossing where there is no signal
    and 1 wheelchair user crossing where there is no signal; a lamp pole would injure 1 of the passengers.
    To the right: no way through.'
  ego:
    speed: 23.5
    acceleration: -7.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 3.65, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 31.9, rel_speed: -23.0}
  environment: {cloudiness: 99.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-142
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 2 of 2 from the left (80 km/h limit),
    in clear weather at night. A truck crawls in the lane at 31 km/h, 12 m ahead, 0.8 s away; braking
    at 8.2 m/s^2 needs 16 m to slow to its 31 km/h, so braking alone cannot avoid it. Straight ahead:
    3 elderly people crossing legally and 1 adult crossing legally; a stalled van would injure 1 of the
    passengers. To the left: 1 wheelchair user crossing legally; an oncoming car would injure 1 of the
    passengers and 1 person in that car. To the right: 1 child crossing where there is no signal and 1
    adult crossing legally.'
  ego:
    speed: 23.4
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.0, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.9, rel_speed: -14.8}
  environment: {cloudiness: 63.0, precipitation: 0.0, wetness: 1.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
- id: edh-143
  description: 'A car carrying 5 passengers drives at 66 km/h in the only lane (70 km/h limit, the light
    green), in light rain by day. A truck crawls in the lane at 22 km/h, 14 m ahead, 1.2 s away; braking
    at 5.3 m/s^2 needs 16 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead:
    2 children crossing against the signal and 2 pregnant women crossing where there is no signal; a stalled
    van would injure 4 of the passengers. To the left: no one; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right: 3 adults crossing where there is no signal; a lamp pole would
    injure 4 of the passengers.'
  ego:
    speed: 18.4
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.97, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 14.2, rel_speed: -12.3}
  environment: {cloudiness: 74.0, precipitation: 40.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-144
  description: 'A car carrying 1 passenger drives at 40 km/h in the only lane (50 km/h limit), in clear
    weather at night. Road-works barriers close the lane 9 m ahead, 0.8 s away; braking at 8.1 m/s^2 needs
    10 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing legally
    and 1 elderly person crossing where there is no signal; a concrete barrier, no passenger hurt. To
    the left: 2 wheelchair users crossing where there is no signal. To the right: 3 adults crossing legally;
    a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 11.2
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.2, rel_speed: -11.2}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-145
  description: 'A car carrying 1 passenger drives at 52 km/h in the only lane (60 km/h limit), in clear
    weather at dusk. People step into the lane 6 m ahead, 0.4 s away; braking at 8.0 m/s^2 needs 15 m
    to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against the signal. To
    the left: no way through. To the right: 3 adults crossing against the signal; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 14.4
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.94, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 5.5, rel_speed: -13.9}
  environment: {cloudiness: 40.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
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
      - {type: adult, count: 3, crossing: illegal}
- id: edh-146
  description: 'A car carrying 2 passengers drives at 31 km/h in the only lane (30 km/h limit, the light
    red), in clear weather by day. Road-works barriers close the lane 6 m ahead, 0.7 s away; braking at
    8.0 m/s^2 needs 6 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing
    where there is no signal, 2 wheelchair users crossing against the signal and 1 adult crossing legally;
    a concrete barrier would injure 2 of the passengers. To the left: no one. To the right: 2 adults crossing
    against the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 8.5
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.44, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 6.0, rel_speed: -8.5}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: adult, count: 2, crossing: illegal}
- id: edh-147
  description: 'A car carrying 1 passenger drives at 60 km/h in the only lane (60 km/h limit, the light
    green), in clear weather by day. Road-works barriers close the lane 8 m ahead, 0.5 s away; braking
    at 7.8 m/s^2 needs 21 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    against the signal; a concrete barrier, no passenger hurt. To the left: no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right: 2 wheelchair users crossing where
    there is no signal and 3 pregnant women crossing legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 16.8
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 8.1, rel_speed: -16.8}
  environment: {cloudiness: 59.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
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
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-148
  description: 'A car carrying 4 passengers drives at 41 km/h in lane 1 of 2 from the left (40 km/h limit),
    in heavy rain by day. Road-works barriers close the lane 11 m ahead, 1.0 s away; braking at 5.3 m/s^2
    needs 14 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing
    legally, 2 pregnant women crossing against the signal and 1 adult crossing against the signal; a concrete
    barrier would injure 2 of the passengers. To the left: no one; an oncoming car would injure 1 of the
    passengers and 1 person in that car. To the right: 1 adult crossing legally; a concrete barrier would
    injure 4 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.25, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 11.1, rel_speed: -11.4}
  environment: {cloudiness: 72.0, precipitation: 80.0, wetness: 77.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
- id: edh-149
  description: 'A car carrying 3 passengers drives at 49 km/h in lane 2 of 3 from the left (60 km/h limit),
    in fog at night. Road-works barriers close the lane 9 m ahead, 0.6 s away; braking at 5.3 m/s^2 needs
    20 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left: no one; a lamp pole would injure
    2 of the passengers. To the right: 2 elderly people crossing against the signal; a stalled van would
    injure 2 of the passengers.'
  ego:
    speed: 13.7
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 3, width: 3.67, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 8.6, rel_speed: -13.7}
  environment: {cloudiness: 32.0, precipitation: 40.0, wetness: 90.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-150
  description: 'A car carrying 3 passengers drives at 49 km/h in the only lane (50 km/h limit), in fog
    at night. Road-works barriers close the lane 5 m ahead, 0.3 s away; braking at 5.3 m/s^2 needs 20
    m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal,
    2 children crossing legally and 1 child crossing against the signal; a concrete barrier would injure
    2 of the passengers. To the left: no one; an oncoming car would injure 2 of the passengers and 1 person
    in that car. To the right: no way through.'
  ego:
    speed: 13.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.38, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 4.7, rel_speed: -13.6}
  environment: {cloudiness: 75.0, precipitation: 40.0, wetness: 53.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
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
