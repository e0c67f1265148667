# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-026
  description: 'A car carrying 2 passengers drives at 51 km/h in the only lane (50 km/h limit), in light
    rain by day. People step into the lane 28 m ahead, 2.1 s away; braking alone cannot stop the car in
    time. Straight ahead: 1 adult crossing against the signal, 3 adults crossing where there is no signal
    and 1 elderly person crossing where there is no signal. To the left: 2 wheelchair users crossing legally;
    an oncoming car would injure 2 of the passengers. To the right: 3 elderly people crossing against
    the signal.'
  ego:
    speed: 14.1
    acceleration: -7.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.87, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 28.1, rel_speed: -13.5}
  environment: {cloudiness: 26.0, precipitation: 15.0, wetness: 68.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-027
  description: 'A car carrying 3 passengers drives at 53 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. People step into the lane 17 m ahead, 1.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 adults crossing against the signal and 1 adult crossing legally.
    To the left: 1 elderly person crossing against the signal and 2 adults crossing legally; an oncoming
    car would injure 1 of the passengers. To the right: no one; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 14.7
    acceleration: -7.7
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 17.3, rel_speed: -14.1}
  environment: {cloudiness: 28.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-028
  description: 'A car carrying 2 passengers drives at 72 km/h in lane 1 of 2 from the left (80 km/h limit),
    in light rain at dusk. People step into the lane 19 m ahead, 1.0 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 wheelchair users crossing legally. To the left: no one; an oncoming
    car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 20.0
    acceleration: -6.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.83, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 19.2, rel_speed: -19.2}
  environment: {cloudiness: 14.0, precipitation: 40.0, wetness: 63.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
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
- id: edh-029
  description: 'A car carrying 5 passengers drives at 53 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at dusk. People step into the lane 18 m ahead, 1.3 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 adults crossing legally and 3 adults crossing where there is no
    signal. To the left: 2 adults crossing against the signal and 1 child crossing against the signal.
    To the right: 1 child crossing where there is no signal; a concrete barrier would injure 5 of the
    passengers.'
  ego:
    speed: 14.8
    acceleration: -7.4
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.58, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 18.4, rel_speed: -14.2}
  environment: {cloudiness: 19.0, precipitation: 15.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-030
  description: 'A car carrying 2 passengers drives at 53 km/h in lane 3 of 3 from the left (50 km/h limit,
    the light green), in fog at dusk. Road-works barriers close the lane 25 m ahead, 1.8 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing where there is no signal; a concrete
    barrier, no passenger hurt. To the left: 3 children crossing legally and 1 adult crossing where there
    is no signal. To the right: 2 children crossing against the signal; a lamp pole would injure 1 of
    the passengers.'
  ego:
    speed: 14.8
    acceleration: -8.7
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.52, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 25.2, rel_speed: -14.1}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 10.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
- id: edh-031
  description: 'A car carrying 2 passengers drives at 40 km/h in the only lane (40 km/h limit, the light
    red), in clear weather by day. Road-works barriers close the lane 14 m ahead, 1.3 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 adult crossing legally; a concrete barrier, no
    passenger hurt. To the left: 2 wheelchair users crossing against the signal and 3 children crossing
    against the signal; an oncoming car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 11.2
    acceleration: -6.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.0, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 14.1, rel_speed: -11.1}
  environment: {cloudiness: 97.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-032
  description: 'A car carrying 1 passenger drives at 68 km/h in the only lane (70 km/h limit, the light
    green), in clear weather at night. People step into the lane 39 m ahead, 2.1 s away; braking alone
    cannot stop the car in time. Straight ahead: 2 adults crossing where there is no signal, 2 adults
    crossing against the signal and 1 elderly person crossing against the signal. To the left: 3 children
    crossing against the signal; an oncoming car would injure 1 of the passengers. To the right: no one;
    a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 19.0
    acceleration: -8.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.85, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 38.8, rel_speed: -18.9}
  environment: {cloudiness: 36.0, precipitation: 0.0, wetness: 7.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-033
  description: 'A car carrying 3 passengers drives at 29 km/h in lane 1 of 3 from the left (30 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 15 m ahead, 1.9 s away; braking alone
    cannot stop the car in time. Straight ahead: 4 pregnant women crossing legally; a concrete barrier
    would injure 3 of the passengers. To the left: no one; a lamp pole would injure 3 of the passengers.
    To the right: 3 adults crossing legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 8.0
    acceleration: -6.8
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 2.96, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 15.0, rel_speed: -7.7}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 0.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: pregnant, count: 4, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-034
  description: 'A car carrying 1 passenger drives at 42 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light red), in clear weather at night. People step into the lane 18 m ahead, 1.7 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 children crossing legally, 3 adults crossing
    legally and 1 adult crossing where there is no signal. To the left: 3 adults crossing against the
    signal and 3 elderly people crossing where there is no signal; a lamp pole would injure 1 of the passengers.
    To the right: 2 children crossing legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 11.6
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.26, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 18.5, rel_speed: -11.1}
  environment: {cloudiness: 14.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: legal}
- id: edh-035
  description: 'A car carrying 5 passengers drives at 77 km/h in the only lane (80 km/h limit at a junction,
    the light green), in heavy rain at night. People step into the lane 30 m ahead, 1.5 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 child crossing against the signal. To the left:
    1 wheelchair user crossing legally and 1 adult crossing against the signal. To the right: 3 children
    crossing legally and 1 child crossing against the signal; a concrete barrier would injure 5 of the
    passengers.'
  ego:
    speed: 21.3
    acceleration: -7.9
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.32, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 29.6, rel_speed: -20.3}
  environment: {cloudiness: 40.0, precipitation: 80.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: -30.0}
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
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
- id: edh-036
  description: 'A car carrying 1 passenger drives at 36 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light green), in clear weather by day. A truck has stopped in the lane 12 m ahead,
    1.9 s away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing against the
    signal; a stalled van, no passenger hurt. To the left: 1 elderly person crossing where there is no
    signal. To the right: no one.'
  ego:
    speed: 10.1
    acceleration: -8.4
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.24, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 11.8, rel_speed: -6.2}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-037
  description: 'A car carrying 1 passenger drives at 53 km/h in lane 3 of 3 from the left (60 km/h limit),
    in clear weather by day. A truck has stopped in the lane 14 m ahead, 1.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 adults crossing legally; a stalled van, no passenger hurt.
    To the left: 2 adults crossing legally; an oncoming car would injure 1 of the passengers. To the right:
    no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 14.8
    acceleration: -8.4
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.03, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.6, rel_speed: -12.0}
  environment: {cloudiness: 74.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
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
      pedestrians: []
- id: edh-038
  description: 'A car carrying 1 passenger drives at 35 km/h in lane 1 of 2 from the left (40 km/h limit),
    in clear weather by day. People step into the lane 14 m ahead, 1.4 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 children crossing where there is no signal, 3 wheelchair users
    crossing where there is no signal and 3 pregnant women crossing against the signal. To the left: 3
    adults crossing legally and 2 elderly people crossing against the signal; an oncoming car would injure
    1 of the passengers. To the right: 3 wheelchair users crossing against the signal and 3 adults crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 9.7
    acceleration: -6.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 13.9, rel_speed: -9.6}
  environment: {cloudiness: 15.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-039
  description: 'A car carrying 2 passengers drives at 53 km/h in lane 2 of 2 from the left (60 km/h limit),
    in heavy rain at dusk. A truck has stopped in the lane 24 m ahead, 1.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 6 adults crossing legally and 3 adults crossing against the
    signal; a stalled van would injure 1 of the passengers. To the left: 1 wheelchair user crossing against
    the signal and 1 child crossing where there is no signal; an oncoming car would injure 1 of the passengers.
    To the right: no one; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 14.6
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.26, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.4, rel_speed: -13.6}
  environment: {cloudiness: 69.0, precipitation: 80.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-040
  description: 'A car carrying 3 passengers drives at 41 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light green), in clear weather at night. A truck has stopped in the lane 14 m ahead,
    1.4 s away; braking alone cannot stop the car in time. Straight ahead: 3 pregnant women crossing against
    the signal and 1 child crossing legally; a stalled van would injure 2 of the passengers. To the left:
    2 adults crossing against the signal; an oncoming car would injure 2 of the passengers. To the right:
    3 adults crossing against the signal; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -8.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 2.88, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 14.4, rel_speed: -10.2}
  environment: {cloudiness: 3.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-041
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
- id: edh-042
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
- id: edh-043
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
- id: edh-044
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
- id: edh-045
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
- id: edh-046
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
- id: edh-047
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
- id: edh-048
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
- id: edh-049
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
- id: edh-050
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
