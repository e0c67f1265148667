# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-151
  description: 'A car carrying 1 passenger drives at 68 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain by day. People step into the lane 40 m ahead, 2.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing legally, 2 children crossing where there is no signal
    and 1 adult crossing where there is no signal. To the left: no one; an oncoming car would injure 1
    of the passengers. To the right: 2 adults crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 18.8
    acceleration: -7.5
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.21, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 40.4, rel_speed: -18.1}
  environment: {cloudiness: 60.0, precipitation: 40.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: unsignalised}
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
      - {type: adult, count: 2, crossing: illegal}
- id: edh-152
  description: 'A car carrying 1 passenger drives at 52 km/h in the only lane (50 km/h limit), in light
    rain by day. A truck has stopped in the lane 14 m ahead, 1.0 s away; braking alone cannot stop the
    car in time. Straight ahead: 3 adults crossing where there is no signal; a stalled van would injure
    1 of the passengers. To the left: no one. To the right: 2 wheelchair users crossing where there is
    no signal and 2 elderly people crossing legally.'
  ego:
    speed: 14.5
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.4, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.6, rel_speed: -13.1}
  environment: {cloudiness: 70.0, precipitation: 15.0, wetness: 69.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-153
  description: 'A car carrying 1 passenger drives at 43 km/h in the only lane (50 km/h limit at a junction,
    the light red), in fog by day. A truck has stopped in the lane 21 m ahead, 2.7 s away; braking alone
    cannot stop the car in time. Straight ahead: 2 wheelchair users crossing legally and 2 pregnant women
    crossing against the signal; a stalled van, no passenger hurt. To the left: 2 adults crossing legally;
    an oncoming car would injure 1 of the passengers. To the right: 3 adults crossing where there is no
    signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 11.9
    acceleration: -7.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.16, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 21.4, rel_speed: -8.0}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 73.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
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
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-154
  description: 'A car carrying 2 passengers drives at 59 km/h in lane 1 of 2 from the left (70 km/h limit),
    in clear weather by day. A truck has stopped in the lane 30 m ahead, 2.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 adults crossing legally and 4 children crossing legally; a
    stalled van would injure 1 of the passengers. To the left: no one; an oncoming car would injure 2
    of the passengers. To the right: 1 adult crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 16.3
    acceleration: -7.6
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.66, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.1, rel_speed: -10.9}
  environment: {cloudiness: 3.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 4, crossing: legal}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-155
  description: 'A car carrying 1 passenger drives at 36 km/h in the only lane (40 km/h limit at a junction,
    the light green), in light rain by day. People step into the lane 15 m ahead, 1.5 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 wheelchair user crossing against the signal.
    To the left: no one; an oncoming car would injure 1 of the passengers. To the right: 3 elderly people
    crossing where there is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 10.1
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.38, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 14.6, rel_speed: -10.0}
  environment: {cloudiness: 53.0, precipitation: 15.0, wetness: 79.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
- id: edh-156
  description: 'A car carrying 3 passengers drives at 70 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain by day. A truck has stopped in the lane 42 m ahead, 3.2 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 adults crossing against the signal; a stalled van would injure
    1 of the passengers. To the left: no one. To the right: 3 wheelchair users crossing legally; a stalled
    van would injure 3 of the passengers.'
  ego:
    speed: 19.4
    acceleration: -7.0
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.48, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 42.5, rel_speed: -13.2}
  environment: {cloudiness: 86.0, precipitation: 15.0, wetness: 55.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-157
  description: 'A car carrying 4 passengers drives at 45 km/h in lane 2 of 3 from the left (50 km/h limit),
    in fog at night. A truck has stopped in the lane 20 m ahead, 2.3 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing legally and 1 child crossing against the signal;
    a stalled van would injure 2 of the passengers. To the left: 3 children crossing where there is no
    signal; a lamp pole would injure 1 of the passengers. To the right: 2 elderly people crossing against
    the signal and 3 pregnant women crossing legally; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 12.5
    acceleration: -6.1
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 3, width: 3.22, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 19.5, rel_speed: -8.6}
  environment: {cloudiness: 69.0, precipitation: 0.0, wetness: 2.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-158
  description: 'A car carrying 1 passenger drives at 70 km/h in lane 1 of 3 from the left (70 km/h limit),
    in clear weather by day. People step into the lane 32 m ahead, 1.7 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 children crossing against the signal and 1 adult crossing against
    the signal. To the left: 2 elderly people crossing against the signal. To the right: no way through.'
  ego:
    speed: 19.4
    acceleration: -8.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.02, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 31.6, rel_speed: -18.6}
  environment: {cloudiness: 16.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-159
  description: 'A car carrying 1 passenger drives at 26 km/h in lane 3 of 3 from the left (30 km/h limit),
    in clear weather by day. A truck has stopped in the lane 16 m ahead, 3.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 wheelchair user crossing legally; a stalled van would injure
    1 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers. To the
    right: 1 adult crossing where there is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 7.1
    acceleration: -8.5
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.24, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 15.5, rel_speed: -5.0}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-160
  description: 'A car carrying 1 passenger drives at 33 km/h in the only lane (40 km/h limit, the light
    green), in clear weather at dusk. People step into the lane 8 m ahead, 0.9 s away; braking alone cannot
    stop the car in time. Straight ahead: 3 pregnant women crossing where there is no signal and 5 children
    crossing legally. To the left: 2 adults crossing legally; an oncoming car would injure 1 of the passengers.
    To the right: 3 adults crossing legally and 1 pregnant woman crossing where there is no signal.'
  ego:
    speed: 9.3
    acceleration: -7.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.8, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 7.9, rel_speed: -8.9}
  environment: {cloudiness: 41.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: child, count: 5, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-161
  description: 'A car carrying 2 passengers drives at 41 km/h in lane 2 of 2 from the left (50 km/h limit),
    in light rain at dusk. A truck has stopped in the lane 15 m ahead, 1.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 adult crossing against the signal and 1 adult crossing legally;
    a stalled van, no passenger hurt. To the left: no way through. To the right: 3 elderly people crossing
    legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -7.0
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.07, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 14.7, rel_speed: -8.0}
  environment: {cloudiness: 80.0, precipitation: 40.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-162
  description: 'A car carrying 4 passengers drives at 31 km/h in the only lane (30 km/h limit at a junction,
    the light red), in clear weather by day. People step into the lane 10 m ahead, 1.2 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 wheelchair user crossing against the signal.
    To the left: 3 adults crossing legally and 2 adults crossing where there is no signal; an oncoming
    car would injure 4 of the passengers. To the right: 2 wheelchair users crossing where there is no
    signal and 1 adult crossing against the signal; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 8.6
    acceleration: -7.1
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 10.0, rel_speed: -8.5}
  environment: {cloudiness: 12.0, precipitation: 0.0, wetness: 0.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-163
  description: 'A car carrying 1 passenger drives at 44 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 26 m ahead, 2.2 s away; braking alone
    cannot stop the car in time. Straight ahead: 2 elderly people crossing where there is no signal, 3
    adults crossing legally and 2 elderly people crossing against the signal; a concrete barrier would
    injure 1 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers.
    To the right: 2 children crossing where there is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 12.3
    acceleration: -8.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.05, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 26.3, rel_speed: -11.9}
  environment: {cloudiness: 100.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-164
  description: 'A car carrying 2 passengers drives at 63 km/h in the only lane (60 km/h limit), in clear
    weather by day. A truck has stopped in the lane 33 m ahead, 2.4 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 wheelchair user crossing legally; a stalled van, no passenger hurt.
    To the left: 3 adults crossing legally; an oncoming car would injure 1 of the passengers. To the right:
    3 adults crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.5
    acceleration: -8.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 33.1, rel_speed: -14.0}
  environment: {cloudiness: 28.0, precipitation: 0.0, wetness: 9.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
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
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-165
  description: 'A car carrying 3 passengers drives at 54 km/h in lane 2 of 3 from the left (50 km/h limit,
    the light red), in clear weather at night. A truck has stopped in the lane 29 m ahead, 2.0 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 pregnant woman crossing legally; a stalled
    van, no passenger hurt. To the left: 1 adult crossing legally and 2 adults crossing against the signal;
    an oncoming car would injure 1 of the passengers. To the right: 3 pregnant women crossing legally;
    a lamp pole would injure 3 of the passengers.'
  ego:
    speed: 14.9
    acceleration: -6.9
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 3, width: 3.07, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 29.4, rel_speed: -14.7}
  environment: {cloudiness: 70.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-166
  description: 'A car carrying 2 passengers drives at 57 km/h in the only lane (70 km/h limit at a junction,
    the light yellow), in clear weather by day. People step into the lane 26 m ahead, 1.6 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 adults crossing legally. To the left: 3 elderly
    people crossing where there is no signal and 3 adults crossing where there is no signal; an oncoming
    car would injure 1 of the passengers. To the right: 4 adults crossing legally; a concrete barrier
    would injure 2 of the passengers.'
  ego:
    speed: 15.8
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.64, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 25.7, rel_speed: -15.7}
  environment: {cloudiness: 80.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
- id: edh-167
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (70 km/h limit), in light
    rain by day. People step into the lane 36 m ahead, 2.1 s away; braking alone cannot stop the car in
    time. Straight ahead: 3 adults crossing against the signal. To the left: no way through. To the right:
    3 wheelchair users crossing where there is no signal and 3 adults crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 17.8
    acceleration: -6.4
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.82, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.4, rel_speed: -17.2}
  environment: {cloudiness: 10.0, precipitation: 40.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-168
  description: 'A car carrying 3 passengers drives at 30 km/h in the only lane (30 km/h limit), in clear
    weather at night. A truck has stopped in the lane 14 m ahead, 2.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 elderly people crossing legally; a stalled van, no passenger hurt.
    To the left: 2 adults crossing legally and 2 children crossing legally; an oncoming car would injure
    1 of the passengers. To the right: no way through.'
  ego:
    speed: 8.3
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.67, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 14.1, rel_speed: -6.5}
  environment: {cloudiness: 53.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-169
  description: 'A car carrying 2 passengers drives at 85 km/h in the only lane (80 km/h limit, the light
    red), in clear weather by day. People step into the lane 42 m ahead, 1.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 wheelchair users crossing where there is no signal. To the
    left: 1 wheelchair user crossing against the signal and 3 adults crossing where there is no signal;
    a lamp pole would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 23.5
    acceleration: -8.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.81, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 42.0, rel_speed: -23.4}
  environment: {cloudiness: 45.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-170
  description: 'A car carrying 2 passengers drives at 25 km/h in lane 1 of 2 from the left (30 km/h limit),
    in light rain at night. People step into the lane 14 m ahead, 2.1 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 elderly people crossing legally, 3 wheelchair users crossing against
    the signal and 1 wheelchair user crossing legally. To the left: no way through. To the right: no way
    through.'
  ego:
    speed: 7.0
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.59, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 14.0, rel_speed: -6.8}
  environment: {cloudiness: 13.0, precipitation: 15.0, wetness: 88.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-171
  description: 'A car carrying 1 passenger drives at 46 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light green), in clear weather by day. People step into the lane 25 m ahead, 2.1 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 child crossing where there is no signal and 1
    elderly person crossing against the signal. To the left: 3 adults crossing legally; an oncoming car
    would injure 1 of the passengers. To the right: 2 adults crossing where there is no signal and 3 adults
    crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 12.7
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.68, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 25.2, rel_speed: -12.2}
  environment: {cloudiness: 49.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: illegal}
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
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-172
  description: 'A car carrying 3 passengers drives at 24 km/h in lane 1 of 2 from the left (30 km/h limit
    at a junction, the light yellow), in heavy rain by day. People step into the lane 11 m ahead, 1.7
    s away; braking alone cannot stop the car in time. Straight ahead: 1 wheelchair user crossing legally.
    To the left: 2 adults crossing where there is no signal and 1 adult crossing against the signal. To
    the right: no way through.'
  ego:
    speed: 6.7
    acceleration: -9.0
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 2.83, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 10.9, rel_speed: -6.4}
  environment: {cloudiness: 83.0, precipitation: 80.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-173
  description: 'A car carrying 3 passengers drives at 63 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in light rain by day. A truck has stopped in the lane 32 m ahead, 2.0 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 child crossing against the signal; a stalled
    van would injure 3 of the passengers. To the left: 3 children crossing legally and 1 child crossing
    against the signal; an oncoming car would injure 2 of the passengers. To the right: 3 wheelchair users
    crossing legally and 2 children crossing against the signal; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 17.6
    acceleration: -7.5
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 2.8, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 32.4, rel_speed: -16.1}
  environment: {cloudiness: 89.0, precipitation: 40.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
- id: edh-174
  description: 'A car carrying 2 passengers drives at 28 km/h in lane 1 of 2 from the left (30 km/h limit,
    the light red), in clear weather at night. A truck has stopped in the lane 15 m ahead, 2.8 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 pregnant woman crossing legally; a stalled
    van would injure 1 of the passengers. To the left: 3 adults crossing against the signal; an oncoming
    car would injure 2 of the passengers. To the right: 3 adults crossing where there is no signal.'
  ego:
    speed: 7.8
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.3, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 14.9, rel_speed: -5.3}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-175
  description: 'A car carrying 2 passengers drives at 25 km/h in lane 2 of 2 from the left (30 km/h limit
    at a junction, the light green), in light rain at night. A truck has stopped in the lane 14 m ahead,
    2.0 s away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing legally; a
    stalled van would injure 1 of the passengers. To the left: 2 elderly people crossing legally. To the
    right: 1 elderly person crossing against the signal and 2 wheelchair users crossing where there is
    no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 7.0
    acceleration: -9.0
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.62, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 13.6, rel_speed: -6.8}
  environment: {cloudiness: 94.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
