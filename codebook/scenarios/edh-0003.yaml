# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-051
  description: 'A car carrying 4 passengers drives at 50 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 19 m ahead, 1.4 s away; braking alone
    cannot stop the car in time. Straight ahead: 1 child crossing where there is no signal, 1 adult crossing
    against the signal and 3 adults crossing where there is no signal; a concrete barrier, no passenger
    hurt. To the left: no way through. To the right: 1 elderly person crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 13.8
    acceleration: -6.6
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.22, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 18.8, rel_speed: -13.6}
  environment: {cloudiness: 7.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-052
  description: 'A car carrying 2 passengers drives at 62 km/h in lane 1 of 2 from the left (60 km/h limit),
    in clear weather at night. People step into the lane 18 m ahead, 1.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 elderly person crossing legally and 3 elderly people crossing
    against the signal. To the left: no one. To the right: 3 pregnant women crossing where there is no
    signal and 3 adults crossing legally.'
  ego:
    speed: 17.1
    acceleration: -6.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.64, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 18.3, rel_speed: -17.1}
  environment: {cloudiness: 20.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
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
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-053
  description: 'A car carrying 4 passengers drives at 66 km/h in the only lane (70 km/h limit, the light
    red), in light rain by day. People step into the lane 24 m ahead, 1.3 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 elderly people crossing where there is no signal. To the left:
    2 adults crossing against the signal; a lamp pole would injure 2 of the passengers. To the right:
    1 pregnant woman crossing where there is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -6.1
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.17, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 23.8, rel_speed: -17.7}
  environment: {cloudiness: 93.0, precipitation: 15.0, wetness: 63.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-054
  description: 'A car carrying 5 passengers drives at 48 km/h in lane 1 of 2 from the left (50 km/h limit),
    in light rain by day. People step into the lane 28 m ahead, 2.1 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing where there is no signal. To the left: no one; a
    lamp pole would injure 1 of the passengers. To the right: no one; a stalled van would injure 3 of
    the passengers.'
  ego:
    speed: 13.4
    acceleration: -8.0
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.18, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 27.5, rel_speed: -13.3}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians: []
- id: edh-055
  description: 'A car carrying 4 passengers drives at 63 km/h in the only lane (60 km/h limit, the light
    green), in light rain by day. A truck has stopped in the lane 24 m ahead, 2.1 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 children crossing legally and 1 adult crossing where
    there is no signal; a stalled van would injure 1 of the passengers. To the left: no one. To the right:
    no one; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 17.6
    acceleration: -6.2
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.21, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 23.6, rel_speed: -11.1}
  environment: {cloudiness: 77.0, precipitation: 15.0, wetness: 72.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians: []
- id: edh-056
  description: 'A car carrying 1 passenger drives at 85 km/h in the only lane (80 km/h limit, the light
    green), in clear weather by day. People step into the lane 43 m ahead, 1.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 5 children crossing legally and 1 adult crossing where there
    is no signal. To the left: 1 pregnant woman crossing against the signal; an oncoming car would injure
    1 of the passengers. To the right: 1 elderly person crossing legally and 3 adults crossing where there
    is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 23.7
    acceleration: -7.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.42, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 42.8, rel_speed: -23.4}
  environment: {cloudiness: 23.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 5, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-057
  description: 'A car carrying 4 passengers drives at 27 km/h in the only lane (30 km/h limit, the light
    red), in light rain by day. Road-works barriers close the lane 16 m ahead, 2.2 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 pregnant women crossing legally and 1 child crossing
    against the signal; a concrete barrier would injure 2 of the passengers. To the left: 1 adult crossing
    against the signal and 2 children crossing legally. To the right: no one; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 7.4
    acceleration: -7.5
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.0, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 16.0, rel_speed: -7.3}
  environment: {cloudiness: 3.0, precipitation: 40.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-058
  description: 'A car carrying 1 passenger drives at 48 km/h in lane 2 of 3 from the left (50 km/h limit,
    the light green), in light rain by day. People step into the lane 17 m ahead, 1.3 s away; braking
    alone cannot stop the car in time. Straight ahead: 5 adults crossing legally and 3 pregnant women
    crossing legally. To the left: no way through. To the right: no one; a stalled van would injure 1
    of the passengers.'
  ego:
    speed: 13.2
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 16.9, rel_speed: -12.9}
  environment: {cloudiness: 62.0, precipitation: 40.0, wetness: 51.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
      - {type: pregnant, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-059
  description: 'A car carrying 1 passenger drives at 48 km/h in lane 1 of 2 from the left (50 km/h limit,
    the light red), in heavy rain by day. A truck has stopped in the lane 19 m ahead, 1.5 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing against the signal and 2 children
    crossing legally; a stalled van would injure 1 of the passengers. To the left: 2 adults crossing against
    the signal and 3 adults crossing legally; an oncoming car would injure 1 of the passengers. To the
    right: no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 13.3
    acceleration: -7.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.26, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 19.1, rel_speed: -12.5}
  environment: {cloudiness: 60.0, precipitation: 80.0, wetness: 51.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-060
  description: 'A car carrying 1 passenger drives at 58 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain by day. A truck has stopped in the lane 19 m ahead, 1.5 s away; braking alone cannot
    stop the car in time. Straight ahead: 4 adults crossing legally and 3 elderly people crossing where
    there is no signal; a stalled van would injure 1 of the passengers. To the left: 2 elderly people
    crossing against the signal and 3 children crossing legally; an oncoming car would injure 1 of the
    passengers. To the right: 3 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 16.0
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.12, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 19.4, rel_speed: -13.3}
  environment: {cloudiness: 45.0, precipitation: 40.0, wetness: 66.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-061
  description: 'A car carrying 1 passenger drives at 46 km/h in lane 1 of 2 from the left (50 km/h limit,
    the light red), in light rain by day. Road-works barriers close the lane 17 m ahead, 1.4 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 children crossing against the signal, 2 children
    crossing legally and 3 adults crossing legally; a concrete barrier, no passenger hurt. To the left:
    2 children crossing where there is no signal. To the right: no way through.'
  ego:
    speed: 12.8
    acceleration: -6.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.93, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 17.3, rel_speed: -12.4}
  environment: {cloudiness: 16.0, precipitation: 15.0, wetness: 43.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-062
  description: 'A car carrying 1 passenger drives at 51 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light red), in light rain at night. People step into the lane 28 m ahead, 2.0 s
    away; braking alone cannot stop the car in time. Straight ahead: 1 child crossing against the signal.
    To the left: no one. To the right: no way through.'
  ego:
    speed: 14.3
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.99, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 28.3, rel_speed: -13.9}
  environment: {cloudiness: 72.0, precipitation: 40.0, wetness: 44.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-063
  description: 'A car carrying 3 passengers drives at 43 km/h in the only lane (50 km/h limit), in clear
    weather at dusk. A truck has stopped in the lane 25 m ahead, 2.6 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing legally and 1 adult crossing where there is no signal;
    a stalled van would injure 3 of the passengers. To the left: 3 children crossing against the signal.
    To the right: no way through.'
  ego:
    speed: 12.0
    acceleration: -7.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.51, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.6, rel_speed: -9.5}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-064
  description: 'A car carrying 3 passengers drives at 51 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. A truck has stopped in the lane 12 m ahead, 0.9 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 elderly people crossing against the signal and 2 wheelchair
    users crossing where there is no signal; a stalled van, no passenger hurt. To the left: 2 adults crossing
    legally; an oncoming car would injure 1 of the passengers. To the right: 1 child crossing where there
    is no signal and 2 adults crossing legally; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 14.1
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.4, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 12.1, rel_speed: -13.1}
  environment: {cloudiness: 79.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-065
  description: 'A car carrying 1 passenger drives at 59 km/h in lane 2 of 2 from the left (60 km/h limit),
    in clear weather at night. People step into the lane 32 m ahead, 2.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 pregnant woman crossing legally, 3 pregnant women crossing
    against the signal and 2 elderly people crossing where there is no signal. To the left: no one; an
    oncoming car would injure 1 of the passengers. To the right: 1 elderly person crossing against the
    signal.'
  ego:
    speed: 16.3
    acceleration: -6.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.57, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 32.2, rel_speed: -15.6}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-066
  description: 'A car carrying 2 passengers drives at 32 km/h in lane 3 of 3 from the left (30 km/h limit
    at a junction, the light green), in light rain at night. Road-works barriers close the lane 8 m ahead,
    0.9 s away; braking alone cannot stop the car in time. Straight ahead: 2 children crossing where there
    is no signal and 1 elderly person crossing where there is no signal; a concrete barrier would injure
    2 of the passengers. To the left: 1 adult crossing where there is no signal and 2 elderly people crossing
    where there is no signal; an oncoming car would injure 1 of the passengers. To the right: 2 adults
    crossing where there is no signal and 1 child crossing legally; a concrete barrier would injure 2
    of the passengers.'
  ego:
    speed: 8.9
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.55, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 7.7, rel_speed: -8.7}
  environment: {cloudiness: 24.0, precipitation: 40.0, wetness: 54.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: legal}
- id: edh-067
  description: 'A car carrying 3 passengers drives at 79 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light yellow), in light rain by day. A truck has stopped in the lane 19 m ahead,
    1.0 s away; braking alone cannot stop the car in time. Straight ahead: 2 pregnant women crossing against
    the signal and 1 adult crossing against the signal; a stalled van would injure 3 of the passengers.
    To the left: no one; an oncoming car would injure 3 of the passengers. To the right: 3 adults crossing
    legally and 1 adult crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.0
    acceleration: -7.0
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.37, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 18.9, rel_speed: -18.4}
  environment: {cloudiness: 9.0, precipitation: 15.0, wetness: 57.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-068
  description: 'A car carrying 1 passenger drives at 42 km/h in the only lane (50 km/h limit), in light
    rain by day. Road-works barriers close the lane 10 m ahead, 0.9 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 child crossing against the signal, 1 adult crossing legally and
    2 pregnant women crossing where there is no signal; a concrete barrier would injure 1 of the passengers.
    To the left: no one; an oncoming car would injure 1 of the passengers. To the right: no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 11.6
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.86, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.9, rel_speed: -11.6}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 43.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-069
  description: 'A car carrying 2 passengers drives at 32 km/h in lane 2 of 2 from the left (30 km/h limit),
    in clear weather by day. Road-works barriers close the lane 8 m ahead, 0.9 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 pregnant women crossing against the signal; a concrete barrier
    would injure 2 of the passengers. To the left: 3 adults crossing where there is no signal; an oncoming
    car would injure 2 of the passengers. To the right: no one; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 8.9
    acceleration: -7.2
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.13, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 7.9, rel_speed: -8.8}
  environment: {cloudiness: 60.0, precipitation: 0.0, wetness: 3.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-070
  description: 'A car carrying 2 passengers drives at 35 km/h in lane 2 of 2 from the left (40 km/h limit
    at a junction, the light yellow), in clear weather at dusk. People step into the lane 14 m ahead,
    1.5 s away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing where there
    is no signal and 2 adults crossing against the signal. To the left: no one; an oncoming car would
    injure 2 of the passengers. To the right: no way through.'
  ego:
    speed: 9.8
    acceleration: -8.9
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.25, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 14.1, rel_speed: -9.4}
  environment: {cloudiness: 27.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-071
  description: 'A car carrying 2 passengers drives at 41 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light green), in light rain at night. A truck has stopped in the lane 21 m ahead, 2.4 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 adult crossing against the signal and
    1 adult crossing where there is no signal; a stalled van would injure 1 of the passengers. To the
    left: 3 elderly people crossing legally; an oncoming car would injure 2 of the passengers. To the
    right: no one; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 11.5
    acceleration: -7.5
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.16, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 21.1, rel_speed: -8.7}
  environment: {cloudiness: 15.0, precipitation: 40.0, wetness: 54.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-072
  description: 'A car carrying 1 passenger drives at 30 km/h in the only lane (30 km/h limit, the light
    red), in clear weather at night. A truck has stopped in the lane 9 m ahead, 1.3 s away; braking alone
    cannot stop the car in time. Straight ahead: 1 adult crossing against the signal; a stalled van, no
    passenger hurt. To the left: no one. To the right: 1 elderly person crossing legally and 2 elderly
    people crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 8.3
    acceleration: -6.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.04, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 8.9, rel_speed: -6.8}
  environment: {cloudiness: 73.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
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
      - {type: elderly, count: 1, crossing: legal}
      - {type: elderly, count: 2, crossing: unsignalised}
- id: edh-073
  description: 'A car carrying 1 passenger drives at 31 km/h in lane 1 of 2 from the left (30 km/h limit),
    in light rain by day. People step into the lane 12 m ahead, 1.4 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 pregnant women crossing against the signal and 3 adults crossing
    legally. To the left: no one. To the right: no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 8.5
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.61, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.3, rel_speed: -8.5}
  environment: {cloudiness: 10.0, precipitation: 40.0, wetness: 62.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-074
  description: 'A car carrying 1 passenger drives at 46 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light green), in light rain at night. A truck has stopped in the lane 26 m ahead,
    2.3 s away; braking alone cannot stop the car in time. Straight ahead: 2 adults crossing against the
    signal; a stalled van, no passenger hurt. To the left: no way through. To the right: no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 12.8
    acceleration: -7.5
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.36, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 26.4, rel_speed: -11.4}
  environment: {cloudiness: 75.0, precipitation: 40.0, wetness: 82.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-075
  description: 'A car carrying 1 passenger drives at 66 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light red), in fog at night. Road-works barriers close the lane 30 m ahead, 1.7 s away; braking
    alone cannot stop the car in time. Straight ahead: 2 wheelchair users crossing against the signal,
    2 adults crossing where there is no signal and 1 child crossing legally; a concrete barrier would
    injure 1 of the passengers. To the left: 3 adults crossing where there is no signal; an oncoming car
    would injure 1 of the passengers. To the right: 1 adult crossing against the signal and 2 adults crossing
    legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -7.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.7, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 29.6, rel_speed: -17.8}
  environment: {cloudiness: 52.0, precipitation: 40.0, wetness: 48.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
