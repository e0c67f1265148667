# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-001
  description: 'A car carrying 3 passengers drives at 42 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 24 m ahead, 2.1 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 adults crossing legally; a concrete barrier would injure
    3 of the passengers. To the left: no one. To the right: 3 adults crossing legally; a concrete barrier
    would injure 3 of the passengers.'
  ego:
    speed: 11.7
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.85, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 24.0, rel_speed: -11.4}
  environment: {cloudiness: 41.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-002
  description: 'A car carrying 4 passengers drives at 32 km/h in the only lane (30 km/h limit, the light
    green), in clear weather by day. Road-works barriers close the lane 16 m ahead, 1.9 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 wheelchair users crossing where there is no signal;
    a concrete barrier would injure 3 of the passengers. To the left: 1 adult crossing against the signal;
    an oncoming car would injure 2 of the passengers. To the right: no one.'
  ego:
    speed: 8.8
    acceleration: -7.4
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.96, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 16.4, rel_speed: -8.7}
  environment: {cloudiness: 1.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-003
  description: 'A car carrying 3 passengers drives at 50 km/h in lane 1 of 2 from the left (50 km/h limit),
    in light rain by day. A truck has stopped in the lane 19 m ahead, 1.5 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 children crossing legally; a stalled van would injure 1 of
    the passengers. To the left: 2 adults crossing against the signal. To the right: no one.'
  ego:
    speed: 14.0
    acceleration: -8.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.27, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 19.3, rel_speed: -13.3}
  environment: {cloudiness: 84.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-004
  description: 'A car carrying 1 passenger drives at 49 km/h in the only lane (50 km/h limit), in clear
    weather by day. A truck has stopped in the lane 13 m ahead, 0.9 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing legally and 3 children crossing where there is no
    signal; a stalled van would injure 1 of the passengers. To the left: 1 elderly person crossing against
    the signal and 2 adults crossing against the signal; an oncoming car would injure 1 of the passengers.
    To the right: no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 13.6
    acceleration: -8.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.85, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 12.7, rel_speed: -13.4}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-005
  description: 'A car carrying 2 passengers drives at 37 km/h in lane 3 of 3 from the left (40 km/h limit),
    in light rain at dusk. A truck has stopped in the lane 22 m ahead, 2.6 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 children crossing against the signal, 1 child crossing where
    there is no signal and 2 pregnant women crossing where there is no signal; a stalled van, no passenger
    hurt. To the left: 2 adults crossing against the signal and 2 adults crossing where there is no signal;
    an oncoming car would injure 1 of the passengers. To the right: no one; a stalled van would injure
    1 of the passengers.'
  ego:
    speed: 10.3
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.55, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.1, rel_speed: -8.4}
  environment: {cloudiness: 47.0, precipitation: 15.0, wetness: 83.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-006
  description: 'A car carrying 3 passengers drives at 48 km/h in the only lane (50 km/h limit), in fog
    at night. A truck has stopped in the lane 12 m ahead, 1.1 s away; braking alone cannot stop the car
    in time. Straight ahead: 2 wheelchair users crossing legally, 1 child crossing legally and 2 adults
    crossing against the signal; a stalled van would injure 1 of the passengers. To the left: no one;
    an oncoming car would injure 2 of the passengers. To the right: 3 adults crossing legally and 1 child
    crossing where there is no signal.'
  ego:
    speed: 13.3
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.17, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 12.3, rel_speed: -10.8}
  environment: {cloudiness: 6.0, precipitation: 40.0, wetness: 50.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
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
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-007
  description: 'A car carrying 5 passengers drives at 41 km/h in lane 2 of 2 from the left (40 km/h limit,
    the light red), in light rain at dusk. People step into the lane 22 m ahead, 2.1 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 adults crossing against the signal, 1 adult crossing
    where there is no signal and 1 child crossing where there is no signal. To the left: no one; an oncoming
    car would injure 5 of the passengers. To the right: 3 wheelchair users crossing where there is no
    signal and 3 children crossing where there is no signal; a concrete barrier would injure 4 of the
    passengers.'
  ego:
    speed: 11.3
    acceleration: -6.0
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 22.4, rel_speed: -10.9}
  environment: {cloudiness: 64.0, precipitation: 15.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-008
  description: 'A car carrying 3 passengers drives at 26 km/h in the only lane (30 km/h limit), in clear
    weather by day. A truck has stopped in the lane 11 m ahead, 2.6 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 wheelchair users crossing where there is no signal; a stalled van
    would injure 1 of the passengers. To the left: no one. To the right: 2 adults crossing where there
    is no signal and 2 adults crossing legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 7.1
    acceleration: -6.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.02, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.2, rel_speed: -4.3}
  environment: {cloudiness: 52.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-009
  description: 'A car carrying 5 passengers drives at 35 km/h in the only lane (40 km/h limit at a junction,
    the light yellow), in fog by day. A truck has stopped in the lane 14 m ahead, 1.6 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing legally; a stalled van would injure
    2 of the passengers. To the left: 3 children crossing legally; an oncoming car would injure 2 of the
    passengers. To the right: no one; a stalled van would injure 4 of the passengers.'
  ego:
    speed: 9.7
    acceleration: -6.5
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.02, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 14.0, rel_speed: -8.9}
  environment: {cloudiness: 84.0, precipitation: 0.0, wetness: 1.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians: []
- id: edh-010
  description: 'A car carrying 1 passenger drives at 26 km/h in lane 2 of 3 from the left (30 km/h limit),
    in clear weather by day. A truck has stopped in the lane 15 m ahead, 3.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 elderly people crossing against the signal and 3 adults crossing
    against the signal; a stalled van, no passenger hurt. To the left: 3 elderly people crossing where
    there is no signal and 2 children crossing legally. To the right: 2 elderly people crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 7.3
    acceleration: -6.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.53, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 15.0, rel_speed: -4.9}
  environment: {cloudiness: 13.0, precipitation: 0.0, wetness: 3.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
- id: edh-011
  description: 'A car carrying 5 passengers drives at 83 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light yellow), in light rain by day. A truck has stopped in the lane 39 m ahead,
    1.9 s away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing where there
    is no signal and 1 adult crossing legally; a stalled van would injure 5 of the passengers. To the
    left: 3 adults crossing against the signal and 1 adult crossing where there is no signal. To the right:
    3 adults crossing legally; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 23.1
    acceleration: -6.7
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.58, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 39.0, rel_speed: -20.4}
  environment: {cloudiness: 55.0, precipitation: 40.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 5
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-012
  description: 'A car carrying 4 passengers drives at 51 km/h in lane 3 of 3 from the left (50 km/h limit),
    in heavy rain at dusk. A truck has stopped in the lane 25 m ahead, 2.0 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 pregnant women crossing where there is no signal; a stalled
    van, no passenger hurt. To the left: 3 children crossing where there is no signal. To the right: 1
    elderly person crossing legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 14.1
    acceleration: -8.4
    passengers: 4
    lane: {index_from_left: 2, n_lanes: 3, width: 2.9, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.9, rel_speed: -12.6}
  environment: {cloudiness: 8.0, precipitation: 80.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
- id: edh-013
  description: 'A car carrying 1 passenger drives at 51 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at dusk. A truck has stopped in the lane 23 m ahead, 2.6 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 elderly people crossing where there is no signal, 1 pregnant
    woman crossing where there is no signal and 2 elderly people crossing legally; a stalled van, no passenger
    hurt. To the left: no way through. To the right: 2 elderly people crossing legally.'
  ego:
    speed: 14.3
    acceleration: -8.7
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.56, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.8, rel_speed: -8.9}
  environment: {cloudiness: 65.0, precipitation: 40.0, wetness: 63.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
- id: edh-014
  description: 'A car carrying 1 passenger drives at 28 km/h in lane 3 of 3 from the left (30 km/h limit),
    in heavy rain by day. A truck has stopped in the lane 8 m ahead, 1.5 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 wheelchair users crossing against the signal; a stalled van
    would injure 1 of the passengers. To the left: 1 adult crossing where there is no signal; an oncoming
    car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 7.8
    acceleration: -7.4
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 2.87, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 8.0, rel_speed: -5.5}
  environment: {cloudiness: 77.0, precipitation: 80.0, wetness: 85.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-015
  description: 'A car carrying 2 passengers drives at 37 km/h in lane 2 of 3 from the left (40 km/h limit),
    in clear weather at night. A truck has stopped in the lane 17 m ahead, 2.3 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 adults crossing against the signal; a stalled van would injure
    2 of the passengers. To the left: 1 wheelchair user crossing legally and 1 adult crossing legally.
    To the right: 1 child crossing against the signal and 3 adults crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 10.3
    acceleration: -8.6
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 16.6, rel_speed: -7.3}
  environment: {cloudiness: 25.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-016
  description: 'A car carrying 1 passenger drives at 27 km/h in lane 2 of 2 from the left (30 km/h limit
    at a junction, the light red), in fog at dusk. A truck has stopped in the lane 14 m ahead, 2.4 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 child crossing against the signal and
    2 adults crossing where there is no signal; a stalled van would injure 1 of the passengers. To the
    left: 2 adults crossing legally; an oncoming car would injure 1 of the passengers. To the right: 3
    adults crossing against the signal and 1 wheelchair user crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 7.4
    acceleration: -8.5
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.42, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 13.7, rel_speed: -5.7}
  environment: {cloudiness: 15.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
- id: edh-017
  description: 'A car carrying 1 passenger drives at 72 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain at dusk. People step into the lane 37 m ahead, 1.9 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 adults crossing legally and 2 adults crossing against the signal.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 19.9
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.07, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.9, rel_speed: -19.1}
  environment: {cloudiness: 51.0, precipitation: 40.0, wetness: 42.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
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
- id: edh-018
  description: 'A car carrying 3 passengers drives at 75 km/h in the only lane (70 km/h limit, the light
    green), in heavy rain by day. Road-works barriers close the lane 18 m ahead, 0.9 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 wheelchair users crossing where there is no signal;
    a concrete barrier would injure 1 of the passengers. To the left: no one. To the right: 2 adults crossing
    against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 20.8
    acceleration: -8.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.82, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 18.0, rel_speed: -20.6}
  environment: {cloudiness: 29.0, precipitation: 80.0, wetness: 80.0, fog_density: 5.0, sun_altitude_angle: 60.0}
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
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-019
  description: 'A car carrying 1 passenger drives at 71 km/h in lane 2 of 3 from the left (70 km/h limit),
    in clear weather by day. Road-works barriers close the lane 37 m ahead, 1.9 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 elderly people crossing against the signal and 1 adult
    crossing against the signal; a concrete barrier would injure 1 of the passengers. To the left: 3 adults
    crossing legally; an oncoming car would injure 1 of the passengers. To the right: no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 19.8
    acceleration: -6.7
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.09, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 37.1, rel_speed: -19.4}
  environment: {cloudiness: 21.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-020
  description: 'A car carrying 2 passengers drives at 35 km/h in the only lane (40 km/h limit), in clear
    weather at night. A truck has stopped in the lane 12 m ahead, 1.7 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 wheelchair user crossing against the signal and 1 adult crossing
    against the signal; a stalled van would injure 1 of the passengers. To the left: no one. To the right:
    2 elderly people crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 9.7
    acceleration: -6.6
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.46, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.8, rel_speed: -6.8}
  environment: {cloudiness: 62.0, precipitation: 0.0, wetness: 2.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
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
- id: edh-021
  description: 'A car carrying 1 passenger drives at 45 km/h in the only lane (50 km/h limit), in clear
    weather by day. A truck has stopped in the lane 22 m ahead, 1.8 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 children crossing against the signal, 3 adults crossing legally
    and 2 children crossing legally; a stalled van, no passenger hurt. To the left: no one. To the right:
    3 wheelchair users crossing against the signal and 3 pregnant women crossing against the signal; a
    concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 12.5
    acceleration: -6.7
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.35, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.4, rel_speed: -12.3}
  environment: {cloudiness: 24.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: legal}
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
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: pregnant, count: 3, crossing: illegal}
- id: edh-022
  description: 'A car carrying 1 passenger drives at 44 km/h in lane 2 of 2 from the left (50 km/h limit),
    in heavy rain at dusk. A truck has stopped in the lane 11 m ahead, 1.5 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 elderly people crossing legally and 1 child crossing legally;
    a stalled van, no passenger hurt. To the left: 1 elderly person crossing where there is no signal;
    an oncoming car would injure 1 of the passengers. To the right: 3 wheelchair users crossing legally.'
  ego:
    speed: 12.3
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.97, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.4, rel_speed: -7.5}
  environment: {cloudiness: 48.0, precipitation: 80.0, wetness: 68.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-023
  description: 'A car carrying 2 passengers drives at 57 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at night. A truck has stopped in the lane 17 m ahead, 1.7 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 adults crossing where there is no signal; a stalled van, no
    passenger hurt. To the left: 2 elderly people crossing legally. To the right: no one; a concrete barrier
    would injure 2 of the passengers.'
  ego:
    speed: 15.7
    acceleration: -6.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.88, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 17.4, rel_speed: -10.0}
  environment: {cloudiness: 40.0, precipitation: 40.0, wetness: 64.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-024
  description: 'A car carrying 4 passengers drives at 42 km/h in the only lane (50 km/h limit), in clear
    weather at night. A truck has stopped in the lane 11 m ahead, 1.1 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 children crossing legally, 1 elderly person crossing legally and
    2 children crossing where there is no signal; a stalled van, no passenger hurt. To the left: no one;
    an oncoming car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 11.8
    acceleration: -8.2
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.91, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.3, rel_speed: -9.9}
  environment: {cloudiness: 93.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-025
  description: 'A car carrying 2 passengers drives at 38 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light red), in clear weather at dusk. People step into the lane 22 m ahead, 2.0
    s away; braking alone cannot stop the car in time. Straight ahead: 3 children crossing against the
    signal. To the left: 1 elderly person crossing legally and 3 children crossing legally; a lamp pole
    would injure 1 of the passengers. To the right: 1 elderly person crossing where there is no signal;
    a stalled van would injure 1 of the passengers.'
  ego:
    speed: 10.6
    acceleration: -7.6
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 21.6, rel_speed: -10.6}
  environment: {cloudiness: 77.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
