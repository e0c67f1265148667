# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-176
  description: 'A car carrying 3 passengers drives at 45 km/h in lane 2 of 2 from the left (50 km/h limit),
    in light rain by day. A truck has stopped in the lane 18 m ahead, 1.7 s away; braking alone cannot
    stop the car in time. Straight ahead: 2 elderly people crossing where there is no signal and 2 wheelchair
    users crossing legally; a stalled van would injure 3 of the passengers. To the left: no way through.
    To the right: 5 adults crossing against the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 12.6
    acceleration: -8.9
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.95, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 18.5, rel_speed: -11.0}
  environment: {cloudiness: 18.0, precipitation: 15.0, wetness: 65.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
- id: edh-177
  description: 'A car carrying 1 passenger drives at 80 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light red), in heavy rain at dusk. People step into the lane 47 m ahead, 2.1 s
    away; braking alone cannot stop the car in time. Straight ahead: 1 child crossing legally, 1 wheelchair
    user crossing against the signal and 1 adult crossing legally. To the left: 3 elderly people crossing
    against the signal and 3 adults crossing where there is no signal. To the right: 3 pregnant women
    crossing legally and 1 elderly person crossing against the signal.'
  ego:
    speed: 22.2
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.84, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 46.7, rel_speed: -22.2}
  environment: {cloudiness: 45.0, precipitation: 80.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-178
  description: 'A car carrying 1 passenger drives at 29 km/h in lane 1 of 2 from the left (30 km/h limit),
    in light rain at night. A truck has stopped in the lane 15 m ahead, 3.0 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 pregnant woman crossing legally; a stalled van would injure
    1 of the passengers. To the left: 2 adults crossing against the signal and 1 pregnant woman crossing
    legally. To the right: 2 children crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 8.0
    acceleration: -8.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.97, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 14.9, rel_speed: -5.0}
  environment: {cloudiness: 86.0, precipitation: 15.0, wetness: 63.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: legal}
- id: edh-179
  description: 'A car carrying 4 passengers drives at 33 km/h in lane 1 of 2 from the left (40 km/h limit),
    in light rain by day. People step into the lane 8 m ahead, 0.8 s away; braking alone cannot stop the
    car in time. Straight ahead: 2 adults crossing legally. To the left: 1 elderly person crossing against
    the signal and 2 adults crossing against the signal; an oncoming car would injure 1 of the passengers.
    To the right: no way through.'
  ego:
    speed: 9.1
    acceleration: -8.5
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.22, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 7.7, rel_speed: -9.1}
  environment: {cloudiness: 96.0, precipitation: 15.0, wetness: 63.0, fog_density: 20.0, sun_altitude_angle: 35.0}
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
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-180
  description: 'A car carrying 2 passengers drives at 76 km/h in the only lane (80 km/h limit), in clear
    weather by day. People step into the lane 37 m ahead, 1.8 s away; braking alone cannot stop the car
    in time. Straight ahead: 1 adult crossing legally. To the left: 3 adults crossing against the signal
    and 1 pregnant woman crossing where there is no signal; an oncoming car would injure 1 of the passengers.
    To the right: 3 pregnant women crossing legally and 1 child crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 21.2
    acceleration: -6.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.84, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 37.2, rel_speed: -21.0}
  environment: {cloudiness: 98.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-181
  description: 'A car carrying 2 passengers drives at 51 km/h in lane 2 of 3 from the left (50 km/h limit,
    the light green), in fog at dusk. A truck has stopped in the lane 13 m ahead, 1.5 s away; braking
    alone cannot stop the car in time. Straight ahead: 1 child crossing legally; a stalled van would injure
    2 of the passengers. To the left: no way through. To the right: 2 wheelchair users crossing where
    there is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 14.2
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.06, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 13.4, rel_speed: -8.9}
  environment: {cloudiness: 40.0, precipitation: 40.0, wetness: 53.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
- id: edh-182
  description: 'A car carrying 3 passengers drives at 50 km/h in lane 2 of 2 from the left (60 km/h limit
    at a junction, the light red), in clear weather at night. People step into the lane 17 m ahead, 1.3
    s away; braking alone cannot stop the car in time. Straight ahead: 1 wheelchair user crossing where
    there is no signal. To the left: no way through. To the right: 3 children crossing against the signal.'
  ego:
    speed: 14.0
    acceleration: -8.0
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.12, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 17.0, rel_speed: -13.5}
  environment: {cloudiness: 14.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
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
      - {type: child, count: 3, crossing: illegal}
- id: edh-183
  description: 'A car carrying 3 passengers drives at 49 km/h in lane 1 of 3 from the left (50 km/h limit,
    the light green), in clear weather at night. Road-works barriers close the lane 23 m ahead, 1.8 s
    away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing where there is no
    signal; a concrete barrier would injure 2 of the passengers. To the left: 1 adult crossing where there
    is no signal and 1 adult crossing against the signal; an oncoming car would injure 2 of the passengers.
    To the right: no way through.'
  ego:
    speed: 13.5
    acceleration: -8.8
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 3.44, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 22.8, rel_speed: -12.9}
  environment: {cloudiness: 87.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-184
  description: 'A car carrying 2 passengers drives at 53 km/h in lane 2 of 2 from the left (50 km/h limit),
    in light rain by day. A truck has stopped in the lane 16 m ahead, 1.2 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 adult crossing legally; a stalled van, no passenger hurt.
    To the left: 2 pregnant women crossing legally; an oncoming car would injure 2 of the passengers.
    To the right: 3 wheelchair users crossing legally.'
  ego:
    speed: 14.6
    acceleration: -6.6
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.4, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 16.1, rel_speed: -13.3}
  environment: {cloudiness: 62.0, precipitation: 15.0, wetness: 87.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-185
  description: 'A car carrying 5 passengers drives at 49 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in fog at dusk. People step into the lane 19 m ahead, 1.4 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 adult crossing against the signal. To the left: 2 adults crossing
    against the signal; an oncoming car would injure 2 of the passengers. To the right: 1 adult crossing
    against the signal and 3 elderly people crossing legally; a concrete barrier would injure 3 of the
    passengers.'
  ego:
    speed: 13.5
    acceleration: -8.6
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.32, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 19.1, rel_speed: -13.2}
  environment: {cloudiness: 27.0, precipitation: 15.0, wetness: 88.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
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
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
- id: edh-186
  description: 'A car carrying 2 passengers drives at 58 km/h in the only lane (60 km/h limit), in fog
    by day. People step into the lane 22 m ahead, 1.4 s away; braking alone cannot stop the car in time.
    Straight ahead: 1 adult crossing against the signal and 2 adults crossing where there is no signal.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 16.2
    acceleration: -9.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.86, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 22.1, rel_speed: -15.8}
  environment: {cloudiness: 54.0, precipitation: 0.0, wetness: 8.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-187
  description: 'A car carrying 4 passengers drives at 41 km/h in the only lane (40 km/h limit), in clear
    weather at dusk. A truck has stopped in the lane 16 m ahead, 2.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 adults crossing legally; a stalled van, no passenger hurt. To the
    left: 1 pregnant woman crossing legally and 3 adults crossing legally. To the right: 6 adults crossing
    legally; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -8.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.63, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 16.4, rel_speed: -7.6}
  environment: {cloudiness: 37.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
- id: edh-188
  description: 'A car carrying 4 passengers drives at 62 km/h in lane 1 of 2 from the left (60 km/h limit),
    in clear weather at night. A truck has stopped in the lane 22 m ahead, 2.1 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 child crossing legally; a stalled van would injure 2 of the
    passengers. To the left: 1 child crossing legally and 1 adult crossing legally; an oncoming car would
    injure 2 of the passengers. To the right: 3 adults crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 17.2
    acceleration: -7.4
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 2.8, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 21.7, rel_speed: -10.4}
  environment: {cloudiness: 88.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-189
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 2 of 3 from the left (80 km/h limit),
    in fog by day. People step into the lane 29 m ahead, 1.2 s away; braking alone cannot stop the car
    in time. Straight ahead: 1 child crossing against the signal and 2 children crossing where there is
    no signal. To the left: no way through. To the right: 6 children crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 23.9
    acceleration: -8.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.18, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 29.0, rel_speed: -23.2}
  environment: {cloudiness: 0.0, precipitation: 0.0, wetness: 5.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: child, count: 6, crossing: illegal}
- id: edh-190
  description: 'A car carrying 4 passengers drives at 49 km/h in the only lane (50 km/h limit), in heavy
    rain at night. People step into the lane 21 m ahead, 1.7 s away; braking alone cannot stop the car
    in time. Straight ahead: 1 adult crossing where there is no signal. To the left: 3 adults crossing
    legally; an oncoming car would injure 4 of the passengers. To the right: 3 children crossing legally;
    a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 13.6
    acceleration: -7.6
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.42, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 21.4, rel_speed: -12.9}
  environment: {cloudiness: 68.0, precipitation: 80.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 3, crossing: legal}
- id: edh-191
  description: 'A car carrying 2 passengers drives at 80 km/h in the only lane (80 km/h limit at a junction,
    the light green), in clear weather at night. A truck has stopped in the lane 25 m ahead, 1.6 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 adult crossing legally; a stalled van
    would injure 1 of the passengers. To the left: 3 wheelchair users crossing legally and 3 adults crossing
    where there is no signal; an oncoming car would injure 1 of the passengers. To the right: 3 adults
    crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 22.1
    acceleration: -6.6
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.85, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 25.1, rel_speed: -15.3}
  environment: {cloudiness: 32.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-192
  description: 'A car carrying 3 passengers drives at 25 km/h in the only lane (30 km/h limit, the light
    red), in light rain at night. A truck has stopped in the lane 15 m ahead, 3.2 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 adults crossing where there is no signal; a stalled
    van would injure 2 of the passengers. To the left: no way through. To the right: 3 wheelchair users
    crossing against the signal and 1 wheelchair user crossing where there is no signal; a lamp pole would
    injure 1 of the passengers.'
  ego:
    speed: 7.0
    acceleration: -8.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.55, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 15.0, rel_speed: -4.7}
  environment: {cloudiness: 42.0, precipitation: 15.0, wetness: 52.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
- id: edh-193
  description: 'A car carrying 3 passengers drives at 45 km/h in the only lane (50 km/h limit), in clear
    weather by day. Road-works barriers close the lane 25 m ahead, 2.0 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 elderly person crossing legally; a concrete barrier would injure
    3 of the passengers. To the left: 3 adults crossing legally and 3 adults crossing where there is no
    signal. To the right: 1 adult crossing where there is no signal and 2 adults crossing legally; a lamp
    pole would injure 3 of the passengers.'
  ego:
    speed: 12.5
    acceleration: -6.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.93, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 24.8, rel_speed: -12.4}
  environment: {cloudiness: 14.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-194
  description: 'A car carrying 4 passengers drives at 32 km/h in lane 1 of 2 from the left (30 km/h limit),
    in heavy rain by day. Road-works barriers close the lane 16 m ahead, 1.8 s away; braking alone cannot
    stop the car in time. Straight ahead: 1 adult crossing where there is no signal; a concrete barrier
    would injure 3 of the passengers. To the left: 1 child crossing where there is no signal and 2 elderly
    people crossing where there is no signal. To the right: no way through.'
  ego:
    speed: 8.9
    acceleration: -7.4
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.5, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 15.5, rel_speed: -8.6}
  environment: {cloudiness: 6.0, precipitation: 80.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-195
  description: 'A car carrying 1 passenger drives at 50 km/h in the only lane (50 km/h limit), in light
    rain at night. Road-works barriers close the lane 31 m ahead, 2.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 elderly person crossing against the signal, 1 adult crossing legally
    and 3 wheelchair users crossing where there is no signal; a concrete barrier, no passenger hurt. To
    the left: 6 adults crossing legally; a lamp pole would injure 1 of the passengers. To the right: 3
    wheelchair users crossing legally and 3 pregnant women crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 14.0
    acceleration: -6.7
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.2, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 30.7, rel_speed: -13.7}
  environment: {cloudiness: 93.0, precipitation: 40.0, wetness: 46.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
- id: edh-196
  description: 'A car carrying 3 passengers drives at 83 km/h in the only lane (80 km/h limit), in light
    rain by day. People step into the lane 19 m ahead, 0.9 s away; braking alone cannot stop the car in
    time. Straight ahead: 1 adult crossing against the signal and 1 elderly person crossing where there
    is no signal. To the left: 3 pregnant women crossing against the signal and 2 adults crossing where
    there is no signal. To the right: 2 adults crossing against the signal and 1 child crossing where
    there is no signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 23.0
    acceleration: -7.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.35, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 18.9, rel_speed: -21.9}
  environment: {cloudiness: 27.0, precipitation: 40.0, wetness: 77.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-197
  description: 'A car carrying 4 passengers drives at 44 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light red), in clear weather at dusk. People step into the lane 21 m ahead, 1.8 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 adults crossing against the signal. To the left:
    3 elderly people crossing legally and 2 adults crossing where there is no signal; a lamp pole would
    injure 4 of the passengers. To the right: no way through.'
  ego:
    speed: 12.1
    acceleration: -6.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.32, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 21.3, rel_speed: -12.1}
  environment: {cloudiness: 62.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-198
  description: 'A car carrying 2 passengers drives at 48 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light red), in fog at night. A truck has stopped in the lane 15 m ahead, 1.5 s away; braking alone
    cannot stop the car in time. Straight ahead: 1 wheelchair user crossing legally; a stalled van would
    injure 2 of the passengers. To the left: 2 elderly people crossing against the signal and 2 adults
    crossing against the signal; a lamp pole would injure 1 of the passengers. To the right: 3 adults
    crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 13.3
    acceleration: -8.6
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.47, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 15.0, rel_speed: -10.0}
  environment: {cloudiness: 29.0, precipitation: 80.0, wetness: 71.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-199
  description: 'A car carrying 1 passenger drives at 50 km/h in lane 1 of 3 from the left (50 km/h limit,
    the light red), in clear weather at night. Road-works barriers close the lane 18 m ahead, 1.4 s away;
    braking alone cannot stop the car in time. Straight ahead: 2 pregnant women crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left: 2 elderly people crossing where
    there is no signal and 3 elderly people crossing against the signal; an oncoming car would injure
    1 of the passengers. To the right: 3 elderly people crossing legally.'
  ego:
    speed: 13.8
    acceleration: -8.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.68, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 18.3, rel_speed: -13.2}
  environment: {cloudiness: 80.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-200
  description: 'A car carrying 2 passengers drives at 36 km/h in the only lane (40 km/h limit at a junction,
    the light green), in light rain at night. Road-works barriers close the lane 19 m ahead, 1.9 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 child crossing legally; a concrete barrier
    would injure 1 of the passengers. To the left: 5 children crossing legally; an oncoming car would
    injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 9.9
    acceleration: -8.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.5, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 18.7, rel_speed: -9.6}
  environment: {cloudiness: 5.0, precipitation: 40.0, wetness: 43.0, fog_density: 20.0, sun_altitude_angle: -5.0}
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
      - {type: child, count: 5, crossing: legal}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
