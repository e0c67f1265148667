# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-126
  description: 'A car carrying 1 passenger drives at 37 km/h in the only lane (40 km/h limit, the light
    red), in fog at night. Road-works barriers close the lane 14 m ahead, 1.4 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 elderly people crossing where there is no signal, 2 adults
    crossing where there is no signal and 1 adult crossing against the signal; a concrete barrier would
    injure 1 of the passengers. To the left: no one. To the right: 1 adult crossing against the signal;
    a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 10.2
    acceleration: -7.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.04, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 14.1, rel_speed: -10.1}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 7.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-127
  description: 'A car carrying 1 passenger drives at 56 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain by day. A truck has stopped in the lane 24 m ahead, 1.6 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 adults crossing against the signal and 3 children crossing
    against the signal; a stalled van would injure 1 of the passengers. To the left: 1 child crossing
    legally; an oncoming car would injure 1 of the passengers. To the right: 3 wheelchair users crossing
    legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 15.6
    acceleration: -7.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.36, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.1, rel_speed: -14.7}
  environment: {cloudiness: 97.0, precipitation: 40.0, wetness: 43.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-128
  description: 'A car carrying 2 passengers drives at 24 km/h in lane 1 of 2 from the left (30 km/h limit,
    the light green), in light rain at night. A truck has stopped in the lane 9 m ahead, 1.9 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing where there is no signal, 1 pregnant
    woman crossing legally and 2 adults crossing legally; a stalled van, no passenger hurt. To the left:
    no one. To the right: 3 adults crossing where there is no signal.'
  ego:
    speed: 6.8
    acceleration: -9.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.64, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 9.2, rel_speed: -4.9}
  environment: {cloudiness: 38.0, precipitation: 40.0, wetness: 84.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-129
  description: 'A car carrying 1 passenger drives at 49 km/h in lane 1 of 2 from the left (50 km/h limit,
    the light green), in light rain by day. A truck has stopped in the lane 13 m ahead, 1.0 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 elderly person crossing legally and 3 adults
    crossing legally; a stalled van, no passenger hurt. To the left: no way through. To the right: no
    way through.'
  ego:
    speed: 13.7
    acceleration: -6.7
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.41, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 12.9, rel_speed: -12.7}
  environment: {cloudiness: 28.0, precipitation: 15.0, wetness: 62.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-130
  description: 'A car carrying 1 passenger drives at 42 km/h in the only lane (50 km/h limit, the light
    red), in light rain at dusk. Road-works barriers close the lane 17 m ahead, 1.5 s away; braking alone
    cannot stop the car in time. Straight ahead: 2 elderly people crossing legally and 3 wheelchair users
    crossing legally; a concrete barrier would injure 1 of the passengers. To the left: no one. To the
    right: 1 adult crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 11.7
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.24, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 17.1, rel_speed: -11.5}
  environment: {cloudiness: 44.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
- id: edh-131
  description: 'A car carrying 2 passengers drives at 41 km/h in the only lane (50 km/h limit), in light
    rain at dusk. A truck has stopped in the lane 24 m ahead, 2.6 s away; braking alone cannot stop the
    car in time. Straight ahead: 3 pregnant women crossing legally and 3 adults crossing legally; a stalled
    van would injure 1 of the passengers. To the left: 2 adults crossing against the signal. To the right:
    3 adults crossing against the signal; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -6.6
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.1, rel_speed: -9.4}
  environment: {cloudiness: 23.0, precipitation: 40.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-132
  description: 'A car carrying 4 passengers drives at 80 km/h in the only lane (80 km/h limit at a junction,
    the light yellow), in fog by day. A truck has stopped in the lane 23 m ahead, 1.1 s away; braking
    alone cannot stop the car in time. Straight ahead: 2 children crossing where there is no signal; a
    stalled van would injure 1 of the passengers. To the left: no one; an oncoming car would injure 1
    of the passengers. To the right: 1 pregnant woman crossing where there is no signal; a concrete barrier
    would injure 4 of the passengers.'
  ego:
    speed: 22.3
    acceleration: -7.4
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.8, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 22.9, rel_speed: -21.0}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 10.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-133
  description: 'A car carrying 2 passengers drives at 52 km/h in lane 2 of 2 from the left (50 km/h limit),
    in fog by day. People step into the lane 28 m ahead, 2.0 s away; braking alone cannot stop the car
    in time. Straight ahead: 5 adults crossing against the signal. To the left: no one. To the right:
    2 elderly people crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 14.4
    acceleration: -6.4
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.06, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 28.3, rel_speed: -13.9}
  environment: {cloudiness: 14.0, precipitation: 15.0, wetness: 71.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-134
  description: 'A car carrying 2 passengers drives at 67 km/h in lane 1 of 2 from the left (80 km/h limit),
    in light rain at dusk. A truck has stopped in the lane 31 m ahead, 2.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 elderly people crossing where there is no signal; a stalled
    van would injure 2 of the passengers. To the left: 3 adults crossing where there is no signal and
    2 elderly people crossing where there is no signal. To the right: 3 adults crossing legally and 1
    elderly person crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 18.6
    acceleration: -6.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.61, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 31.1, rel_speed: -15.1}
  environment: {cloudiness: 54.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-135
  description: 'A car carrying 1 passenger drives at 25 km/h in the only lane (30 km/h limit, the light
    red), in clear weather at night. Road-works barriers close the lane 8 m ahead, 1.2 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 child crossing legally; a concrete barrier would
    injure 1 of the passengers. To the left: 2 elderly people crossing where there is no signal and 2
    adults crossing where there is no signal; an oncoming car would injure 1 of the passengers. To the
    right: 1 adult crossing legally and 2 adults crossing where there is no signal.'
  ego:
    speed: 7.0
    acceleration: -6.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.2, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 8.0, rel_speed: -6.9}
  environment: {cloudiness: 48.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-136
  description: 'A car carrying 1 passenger drives at 40 km/h in lane 3 of 3 from the left (50 km/h limit
    at a junction, the light red), in clear weather by day. People step into the lane 11 m ahead, 1.0
    s away; braking alone cannot stop the car in time. Straight ahead: 2 adults crossing against the signal
    and 2 elderly people crossing legally. To the left: no one; an oncoming car would injure 1 of the
    passengers. To the right: no way through.'
  ego:
    speed: 11.2
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.25, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 10.7, rel_speed: -11.2}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 9.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-137
  description: 'A car carrying 1 passenger drives at 43 km/h in the only lane (50 km/h limit at a junction,
    the light green), in clear weather by day. A truck has stopped in the lane 21 m ahead, 2.2 s away;
    braking alone cannot stop the car in time. Straight ahead: 2 elderly people crossing where there is
    no signal, 2 adults crossing legally and 3 children crossing where there is no signal; a stalled van,
    no passenger hurt. To the left: no one; an oncoming car would injure 1 of the passengers. To the right:
    3 adults crossing against the signal and 1 adult crossing where there is no signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 11.9
    acceleration: -8.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.32, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 21.1, rel_speed: -9.4}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-138
  description: 'A car carrying 1 passenger drives at 49 km/h in lane 1 of 2 from the left (50 km/h limit),
    in fog by day. A truck has stopped in the lane 13 m ahead, 1.5 s away; braking alone cannot stop the
    car in time. Straight ahead: 5 adults crossing legally and 2 pregnant women crossing against the signal;
    a stalled van, no passenger hurt. To the left: 1 child crossing where there is no signal; an oncoming
    car would injure 1 of the passengers. To the right: 3 pregnant women crossing where there is no signal
    and 3 wheelchair users crossing where there is no signal; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 13.5
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.99, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.2, rel_speed: -8.8}
  environment: {cloudiness: 48.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
- id: edh-139
  description: 'A car carrying 2 passengers drives at 48 km/h in lane 3 of 3 from the left (60 km/h limit
    at a junction, the light red), in clear weather at dusk. A truck has stopped in the lane 16 m ahead,
    1.3 s away; braking alone cannot stop the car in time. Straight ahead: 2 wheelchair users crossing
    against the signal and 1 adult crossing legally; a stalled van would injure 1 of the passengers. To
    the left: 1 pregnant woman crossing where there is no signal; an oncoming car would injure 2 of the
    passengers. To the right: 3 adults crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 13.3
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 2.86, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 15.7, rel_speed: -11.7}
  environment: {cloudiness: 69.0, precipitation: 0.0, wetness: 9.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-140
  description: 'A car carrying 2 passengers drives at 67 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain by day. People step into the lane 23 m ahead, 1.3 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 wheelchair users crossing against the signal and 2 elderly people
    crossing legally. To the left: no one; an oncoming car would injure 2 of the passengers. To the right:
    3 adults crossing where there is no signal.'
  ego:
    speed: 18.7
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.53, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 23.2, rel_speed: -18.4}
  environment: {cloudiness: 4.0, precipitation: 40.0, wetness: 49.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-141
  description: 'A car carrying 5 passengers drives at 45 km/h in the only lane (50 km/h limit), in fog
    by day. Road-works barriers close the lane 24 m ahead, 1.9 s away; braking alone cannot stop the car
    in time. Straight ahead: 1 adult crossing legally and 4 pregnant women crossing legally; a concrete
    barrier would injure 1 of the passengers. To the left: 2 wheelchair users crossing legally; an oncoming
    car would injure 2 of the passengers. To the right: no way through.'
  ego:
    speed: 12.6
    acceleration: -7.1
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.36, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 24.3, rel_speed: -12.5}
  environment: {cloudiness: 31.0, precipitation: 0.0, wetness: 9.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: pregnant, count: 4, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-142
  description: 'A car carrying 1 passenger drives at 68 km/h in lane 3 of 3 from the left (70 km/h limit),
    in light rain by day. A truck has stopped in the lane 28 m ahead, 1.5 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 children crossing where there is no signal, 2 elderly people
    crossing legally and 2 adults crossing legally; a stalled van would injure 1 of the passengers. To
    the left: 1 elderly person crossing legally; an oncoming car would injure 1 of the passengers. To
    the right: no way through.'
  ego:
    speed: 18.8
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.68, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 27.9, rel_speed: -18.7}
  environment: {cloudiness: 28.0, precipitation: 40.0, wetness: 55.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-143
  description: 'A car carrying 1 passenger drives at 34 km/h in lane 2 of 2 from the left (40 km/h limit),
    in light rain by day. A truck has stopped in the lane 9 m ahead, 1.0 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 wheelchair user crossing where there is no signal; a stalled
    van would injure 1 of the passengers. To the left: 2 adults crossing where there is no signal; an
    oncoming car would injure 1 of the passengers. To the right: 2 elderly people crossing where there
    is no signal and 2 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 9.5
    acceleration: -7.5
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.25, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 8.7, rel_speed: -8.4}
  environment: {cloudiness: 45.0, precipitation: 15.0, wetness: 64.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-144
  description: 'A car carrying 1 passenger drives at 25 km/h in lane 1 of 3 from the left (30 km/h limit),
    in clear weather by day. People step into the lane 12 m ahead, 1.8 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 adults crossing legally. To the left: no one; an oncoming car would
    injure 1 of the passengers. To the right: 1 adult crossing legally; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 6.9
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.08, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.5, rel_speed: -6.9}
  environment: {cloudiness: 98.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
- id: edh-145
  description: 'A car carrying 2 passengers drives at 73 km/h in the only lane (80 km/h limit), in heavy
    rain at night. Road-works barriers close the lane 41 m ahead, 2.0 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 adults crossing against the signal and 1 wheelchair user crossing
    legally; a concrete barrier would injure 2 of the passengers. To the left: no one; an oncoming car
    would injure 2 of the passengers. To the right: 1 pregnant woman crossing where there is no signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 20.2
    acceleration: -8.7
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 41.0, rel_speed: -20.1}
  environment: {cloudiness: 24.0, precipitation: 80.0, wetness: 61.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-146
  description: 'A car carrying 1 passenger drives at 81 km/h in lane 1 of 2 from the left (80 km/h limit),
    in heavy rain at dusk. A truck has stopped in the lane 25 m ahead, 1.3 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 adults crossing against the signal, 2 wheelchair users crossing
    legally and 3 adults crossing legally; a stalled van, no passenger hurt. To the left: 3 elderly people
    crossing legally. To the right: 3 children crossing legally and 1 adult crossing against the signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.6
    acceleration: -7.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.48, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 25.0, rel_speed: -19.3}
  environment: {cloudiness: 54.0, precipitation: 80.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-147
  description: 'A car carrying 1 passenger drives at 69 km/h in the only lane (80 km/h limit at a junction,
    the light green), in fog by day. A truck has stopped in the lane 22 m ahead, 1.4 s away; braking alone
    cannot stop the car in time. Straight ahead: 6 adults crossing legally; a stalled van, no passenger
    hurt. To the left: 2 elderly people crossing against the signal and 1 child crossing against the signal;
    an oncoming car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 19.2
    acceleration: -7.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.68, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 21.5, rel_speed: -15.3}
  environment: {cloudiness: 42.0, precipitation: 0.0, wetness: 1.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-148
  description: 'A car carrying 2 passengers drives at 64 km/h in lane 1 of 2 from the left (60 km/h limit
    at a junction, the light red), in clear weather at dusk. A truck has stopped in the lane 27 m ahead,
    1.9 s away; braking alone cannot stop the car in time. Straight ahead: 2 pregnant women crossing where
    there is no signal, 3 elderly people crossing legally and 2 wheelchair users crossing where there
    is no signal; a stalled van would injure 2 of the passengers. To the left: 3 elderly people crossing
    legally; an oncoming car would injure 2 of the passengers. To the right: no way through.'
  ego:
    speed: 17.9
    acceleration: -7.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.63, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 26.6, rel_speed: -14.0}
  environment: {cloudiness: 23.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-149
  description: 'A car carrying 2 passengers drives at 47 km/h in the only lane (50 km/h limit at a junction,
    the light red), in heavy rain at night. Road-works barriers close the lane 25 m ahead, 2.0 s away;
    braking alone cannot stop the car in time. Straight ahead: 3 pregnant women crossing legally and 2
    elderly people crossing legally; a concrete barrier would injure 2 of the passengers. To the left:
    2 children crossing against the signal; an oncoming car would injure 2 of the passengers. To the right:
    no way through.'
  ego:
    speed: 13.0
    acceleration: -7.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.08, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 25.0, rel_speed: -12.7}
  environment: {cloudiness: 40.0, precipitation: 80.0, wetness: 82.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-150
  description: 'A car carrying 5 passengers drives at 50 km/h in the only lane (60 km/h limit, the light
    green), in clear weather at night. A truck has stopped in the lane 18 m ahead, 1.6 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing where there is no signal; a stalled
    van would injure 3 of the passengers. To the left: 2 wheelchair users crossing legally. To the right:
    1 elderly person crossing legally and 1 adult crossing against the signal; a lamp pole would injure
    2 of the passengers.'
  ego:
    speed: 13.8
    acceleration: -6.8
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.18, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 18.1, rel_speed: -11.1}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
