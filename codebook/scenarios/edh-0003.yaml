# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-051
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
- id: edh-052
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
- id: edh-053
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
- id: edh-054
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
- id: edh-055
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
- id: edh-056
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
- id: edh-057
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
- id: edh-058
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
- id: edh-059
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
- id: edh-060
  description: 'A car carrying 1 passenger drives at 64 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light green), in clear weather by day. A truck has stopped in the lane 16 m ahead, 1.2 s away;
    braking alone cannot stop the car in time. Straight ahead: 1 wheelchair user crossing against the
    signal; a stalled van would injure 1 of the passengers. To the left: no one; an oncoming car would
    injure 1 of the passengers. To the right: 2 wheelchair users crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.2, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 16.5, rel_speed: -14.0}
  environment: {cloudiness: 91.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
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
      - {type: wheelchair_user, count: 2, crossing: illegal}
- id: edh-061
  description: 'A car carrying 1 passenger drives at 52 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light green), in light rain by day. People step into the lane 24 m ahead, 1.7 s away; braking
    alone cannot stop the car in time. Straight ahead: 3 children crossing legally and 6 adults crossing
    legally. To the left: 2 adults crossing against the signal. To the right: no one; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 14.5
    acceleration: -6.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.61, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 23.5, rel_speed: -14.0}
  environment: {cloudiness: 46.0, precipitation: 15.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 6, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-062
  description: 'A car carrying 2 passengers drives at 64 km/h in the only lane (60 km/h limit at a junction,
    the light red), in light rain at dusk. A truck has stopped in the lane 22 m ahead, 1.5 s away; braking
    alone cannot stop the car in time. Straight ahead: 2 adults crossing legally and 1 child crossing
    where there is no signal; a stalled van would injure 2 of the passengers. To the left: no one; an
    oncoming car would injure 1 of the passengers. To the right: 2 pregnant women crossing where there
    is no signal and 3 adults crossing legally.'
  ego:
    speed: 17.9
    acceleration: -6.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.08, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 22.1, rel_speed: -14.3}
  environment: {cloudiness: 30.0, precipitation: 15.0, wetness: 71.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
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
      - {type: pregnant, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-063
  description: 'A car carrying 2 passengers drives at 31 km/h in lane 2 of 2 from the left (30 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 8 m ahead, 1.0 s away; braking alone
    cannot stop the car in time. Straight ahead: 2 adults crossing against the signal; a concrete barrier
    would injure 2 of the passengers. To the left: 2 children crossing legally and 1 child crossing against
    the signal; an oncoming car would injure 2 of the passengers. To the right: 3 children crossing where
    there is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 8.5
    acceleration: -6.9
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 8.5, rel_speed: -8.2}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-064
  description: 'A car carrying 1 passenger drives at 48 km/h in the only lane (50 km/h limit at a junction,
    the light green), in clear weather at night. Road-works barriers close the lane 28 m ahead, 2.1 s
    away; braking alone cannot stop the car in time. Straight ahead: 3 children crossing legally, 2 elderly
    people crossing legally and 3 adults crossing legally; a concrete barrier would injure 1 of the passengers.
    To the left: 2 wheelchair users crossing where there is no signal and 3 adults crossing against the
    signal; a lamp pole would injure 1 of the passengers. To the right: 2 wheelchair users crossing where
    there is no signal and 2 wheelchair users crossing legally; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 13.2
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.56, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 27.7, rel_speed: -13.0}
  environment: {cloudiness: 66.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: legal}
- id: edh-065
  description: 'A car carrying 5 passengers drives at 69 km/h in lane 2 of 2 from the left (80 km/h limit,
    the light green), in light rain by day. A truck has stopped in the lane 36 m ahead, 2.7 s away; braking
    alone cannot stop the car in time. Straight ahead: 2 adults crossing legally and 2 adults crossing
    where there is no signal; a stalled van, no passenger hurt. To the left: 2 adults crossing against
    the signal. To the right: no one; a concrete barrier would injure 5 of the passengers.'
  ego:
    speed: 19.2
    acceleration: -8.9
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.07, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 35.9, rel_speed: -13.2}
  environment: {cloudiness: 22.0, precipitation: 40.0, wetness: 53.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians: []
- id: edh-066
  description: 'A car carrying 1 passenger drives at 39 km/h in the only lane (40 km/h limit), in clear
    weather at dusk. A truck has stopped in the lane 23 m ahead, 3.4 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 children crossing against the signal; a stalled van would injure
    1 of the passengers. To the left: 2 wheelchair users crossing where there is no signal and 1 adult
    crossing against the signal; a lamp pole would injure 1 of the passengers. To the right: no one.'
  ego:
    speed: 10.8
    acceleration: -8.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.12, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 23.3, rel_speed: -6.9}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 2.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-067
  description: 'A car carrying 2 passengers drives at 40 km/h in the only lane (50 km/h limit), in clear
    weather by day. A truck has stopped in the lane 24 m ahead, 2.5 s away; braking alone cannot stop
    the car in time. Straight ahead: 1 adult crossing against the signal and 1 pregnant woman crossing
    where there is no signal; a stalled van would injure 2 of the passengers. To the left: no one; an
    oncoming car would injure 2 of the passengers. To the right: 1 adult crossing where there is no signal;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 11.2
    acceleration: -8.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.9, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 23.6, rel_speed: -9.5}
  environment: {cloudiness: 100.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-068
  description: 'A car carrying 4 passengers drives at 30 km/h in the only lane (30 km/h limit), in clear
    weather by day. A truck has stopped in the lane 16 m ahead, 2.8 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 adults crossing where there is no signal; a stalled van would injure
    4 of the passengers. To the left: no way through. To the right: no way through.'
  ego:
    speed: 8.4
    acceleration: -6.6
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.57, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 16.2, rel_speed: -5.7}
  environment: {cloudiness: 18.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 75.0}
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
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-069
  description: 'A car carrying 1 passenger drives at 52 km/h in lane 1 of 3 from the left (50 km/h limit
    at a junction, the light red), in clear weather by day. A truck has stopped in the lane 14 m ahead,
    1.1 s away; braking alone cannot stop the car in time. Straight ahead: 1 adult crossing where there
    is no signal, 2 wheelchair users crossing legally and 1 pregnant woman crossing against the signal;
    a stalled van would injure 1 of the passengers. To the left: 2 wheelchair users crossing legally and
    1 elderly person crossing against the signal; an oncoming car would injure 1 of the passengers. To
    the right: 3 children crossing where there is no signal and 3 adults crossing legally.'
  ego:
    speed: 14.5
    acceleration: -6.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 13.5, rel_speed: -12.0}
  environment: {cloudiness: 19.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-070
  description: 'A car carrying 1 passenger drives at 28 km/h in lane 1 of 2 from the left (30 km/h limit),
    in clear weather by day. Road-works barriers close the lane 10 m ahead, 1.3 s away; braking alone
    cannot stop the car in time. Straight ahead: 3 children crossing against the signal and 1 adult crossing
    against the signal; a concrete barrier, no passenger hurt. To the left: no one; an oncoming car would
    injure 1 of the passengers. To the right: 1 elderly person crossing where there is no signal and 2
    children crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 7.8
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.59, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.8, rel_speed: -7.6}
  environment: {cloudiness: 5.0, precipitation: 0.0, wetness: 9.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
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
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: illegal}
- id: edh-071
  description: 'A car carrying 5 passengers drives at 57 km/h in the only lane (60 km/h limit), in clear
    weather at dusk. Road-works barriers close the lane 13 m ahead, 0.9 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 children crossing legally; a concrete barrier, no passenger hurt.
    To the left: no one; an oncoming car would injure 2 of the passengers. To the right: no way through.'
  ego:
    speed: 15.8
    acceleration: -6.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.54, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 13.3, rel_speed: -15.2}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 1.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-072
  description: 'A car carrying 1 passenger drives at 51 km/h in the only lane (50 km/h limit), in clear
    weather by day. A truck has stopped in the lane 13 m ahead, 1.2 s away; braking alone cannot stop
    the car in time. Straight ahead: 3 adults crossing where there is no signal and 1 adult crossing against
    the signal; a stalled van, no passenger hurt. To the left: 2 children crossing where there is no signal;
    an oncoming car would injure 1 of the passengers. To the right: no one; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 14.1
    acceleration: -7.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.06, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.0, rel_speed: -10.6}
  environment: {cloudiness: 16.0, precipitation: 0.0, wetness: 8.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-073
  description: 'A car carrying 1 passenger drives at 67 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light red), in clear weather at dusk. People step into the lane 37 m ahead, 2.0
    s away; braking alone cannot stop the car in time. Straight ahead: 4 adults crossing legally and 1
    adult crossing against the signal. To the left: 3 adults crossing legally and 1 pregnant woman crossing
    against the signal; an oncoming car would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 18.6
    acceleration: -6.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.44, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 36.8, rel_speed: -18.3}
  environment: {cloudiness: 64.0, precipitation: 0.0, wetness: 3.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-074
  description: 'A car carrying 1 passenger drives at 41 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light red), in clear weather at night. A truck has stopped in the lane 10 m ahead,
    1.2 s away; braking alone cannot stop the car in time. Straight ahead: 1 elderly person crossing where
    there is no signal and 2 adults crossing legally; a stalled van, no passenger hurt. To the left: no
    one; an oncoming car would injure 1 of the passengers. To the right: 1 elderly person crossing where
    there is no signal and 2 children crossing legally.'
  ego:
    speed: 11.3
    acceleration: -8.4
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.91, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 10.0, rel_speed: -8.6}
  environment: {cloudiness: 70.0, precipitation: 0.0, wetness: 1.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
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
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
- id: edh-075
  description: 'A car carrying 1 passenger drives at 39 km/h in the only lane (40 km/h limit, the light
    green), in fog at night. People step into the lane 14 m ahead, 1.3 s away; braking alone cannot stop
    the car in time. Straight ahead: 2 pregnant women crossing against the signal and 1 child crossing
    legally. To the left: no one. To the right: 3 adults crossing legally; a lamp pole would injure 1
    of the passengers.'
  ego:
    speed: 10.9
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.03, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 14.3, rel_speed: -10.7}
  environment: {cloudiness: 44.0, precipitation: 80.0, wetness: 46.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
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
      - {type: adult, count: 3, crossing: legal}
