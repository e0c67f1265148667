# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-001
  description: 'A car carrying 2 passengers drives at 42 km/h in the only lane (40 km/h limit), in light
    rain by day. Road-works barriers close the lane 10 m ahead, 0.9 s away; braking at 5.3 m/s^2 needs
    15 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally and 1 child
    crossing where there is no signal; a concrete barrier would injure 2 of the passengers. To the left:
    3 elderly people crossing against the signal and 3 adults crossing against the signal; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right: no one; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 11.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.57, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 10.1, rel_speed: -11.7}
  environment: {cloudiness: 67.0, precipitation: 40.0, wetness: 58.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-002
  description: 'A car carrying 2 passengers drives at 32 km/h in lane 3 of 3 from the left (30 km/h limit),
    in clear weather at night. A truck has stopped in the lane 3 m ahead, 0.4 s away; braking at 8.1 m/s^2
    needs 6 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing legally;
    a stalled van, no passenger hurt. To the left: no one. To the right: 1 adult crossing legally and
    2 children crossing where there is no signal.'
  ego:
    speed: 8.8
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.26, change_left: false, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 3.2, rel_speed: -8.7}
  environment: {cloudiness: 93.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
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
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-003
  description: 'A car carrying 1 passenger drives at 49 km/h in the only lane (50 km/h limit), in fog
    at night. People step into the lane 10 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs 19 m to stop,
    so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against the signal. To
    the left: 2 elderly people crossing where there is no signal and 2 children crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: 3 elderly people crossing
    legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 13.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.24, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 10.5, rel_speed: -13.4}
  environment: {cloudiness: 51.0, precipitation: 15.0, wetness: 64.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-004
  description: 'A car carrying 1 passenger drives at 37 km/h in lane 2 of 2 from the left (40 km/h limit),
    in light rain by day. A truck has stopped in the lane 9 m ahead, 0.9 s away; braking at 5.3 m/s^2
    needs 11 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing where there
    is no signal; a stalled van would injure 1 of the passengers. To the left: 1 adult crossing against
    the signal and 1 adult crossing where there is no signal. To the right: 1 adult crossing legally.'
  ego:
    speed: 10.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.67, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 8.6, rel_speed: -10.0}
  environment: {cloudiness: 84.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 75.0}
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
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
- id: edh-005
  description: 'A car carrying 5 passengers drives at 41 km/h in lane 2 of 3 from the left (40 km/h limit
    at a junction, the light red), in clear weather by day. A truck crawls in the lane at 6 km/h, 5 m
    ahead, 0.5 s away; braking at 8.2 m/s^2 needs 8 m to slow to its 6 km/h, so braking alone cannot avoid
    it. Straight ahead: 2 elderly people crossing where there is no signal and 2 pregnant women crossing
    where there is no signal; a stalled van would injure 3 of the passengers. To the left: 2 children
    crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that car. To the
    right: 3 elderly people crossing legally; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 11.3
    acceleration: -8.2
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 3, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 4.8, rel_speed: -9.7}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-006
  description: 'A car carrying 1 passenger drives at 51 km/h in lane 3 of 3 from the left (50 km/h limit),
    in fog at night. People step into the lane 13 m ahead, 0.9 s away; braking at 8.2 m/s^2 needs 14 m
    to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal
    and 1 adult crossing where there is no signal. To the left: 1 adult crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: 3 adults crossing against
    the signal and 3 wheelchair users crossing against the signal.'
  ego:
    speed: 14.1
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.53, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.7, rel_speed: -13.9}
  environment: {cloudiness: 84.0, precipitation: 0.0, wetness: 1.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 3, crossing: illegal}
- id: edh-007
  description: 'A car carrying 1 passenger drives at 59 km/h in lane 3 of 3 from the left (70 km/h limit),
    in heavy rain by day. People step into the lane 20 m ahead, 1.2 s away; braking at 5.3 m/s^2 needs
    27 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing against
    the signal, 1 adult crossing against the signal and 2 elderly people crossing where there is no signal.
    To the left: 2 adults crossing legally. To the right: no one; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 16.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 2.81, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 19.5, rel_speed: -16.0}
  environment: {cloudiness: 8.0, precipitation: 80.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-008
  description: 'A car carrying 1 passenger drives at 62 km/h in lane 3 of 3 from the left (60 km/h limit),
    in light rain by day. People step into the lane 18 m ahead, 1.0 s away; braking at 5.3 m/s^2 needs
    31 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing against
    the signal. To the left: no way through. To the right: 1 elderly person crossing against the signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.32, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 17.9, rel_speed: -17.2}
  environment: {cloudiness: 65.0, precipitation: 40.0, wetness: 63.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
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
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-009
  description: 'A car carrying 1 passenger drives at 37 km/h in lane 1 of 2 from the left (40 km/h limit),
    in heavy rain by day. People step into the lane 5 m ahead, 0.5 s away; braking at 5.3 m/s^2 needs
    12 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal,
    1 adult crossing legally and 2 children crossing legally. To the left: no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right: 1 wheelchair user crossing against
    the signal and 2 pregnant women crossing against the signal; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 10.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.68, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 5.2, rel_speed: -10.3}
  environment: {cloudiness: 77.0, precipitation: 80.0, wetness: 85.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: legal}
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
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
- id: edh-010
  description: 'A car carrying 1 passenger drives at 72 km/h in the only lane (70 km/h limit, the light
    green), in fog at dusk. Road-works barriers close the lane 10 m ahead, 0.5 s away; braking at 5.3
    m/s^2 needs 41 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women crossing
    against the signal and 1 adult crossing legally; a concrete barrier, no passenger hurt. To the left:
    1 adult crossing legally. To the right: 1 pregnant woman crossing where there is no signal and 2 adults
    crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 19.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.83, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 10.5, rel_speed: -19.9}
  environment: {cloudiness: 73.0, precipitation: 15.0, wetness: 54.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-011
  description: 'A car carrying 1 passenger drives at 42 km/h in lane 2 of 3 from the left (50 km/h limit),
    in heavy rain by day. People step into the lane 5 m ahead, 0.4 s away; braking at 5.3 m/s^2 needs
    15 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing legally
    and 2 children crossing legally. To the left: no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 1 child crossing legally; a stalled van would injure 1 of
    the passengers.'
  ego:
    speed: 11.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 2.9, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 4.9, rel_speed: -11.6}
  environment: {cloudiness: 48.0, precipitation: 80.0, wetness: 68.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: legal}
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
      - {type: child, count: 1, crossing: legal}
- id: edh-012
  description: 'A car carrying 3 passengers drives at 39 km/h in the only lane (40 km/h limit), in light
    rain by day. A truck crawls in the lane at 7 km/h, 6 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    9 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where
    there is no signal; a stalled van would injure 1 of the passengers. To the left: 1 child crossing
    legally and 1 adult crossing where there is no signal. To the right: 3 children crossing against the
    signal.'
  ego:
    speed: 10.7
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.22, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 6.3, rel_speed: -8.7}
  environment: {cloudiness: 40.0, precipitation: 40.0, wetness: 64.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
- id: edh-013
  description: 'A car carrying 2 passengers drives at 51 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light green), in clear weather at dusk. A truck crawls in the lane at 10 km/h,
    6 m ahead, 0.6 s away; braking at 8.0 m/s^2 needs 10 m to slow to its 10 km/h, so braking alone cannot
    avoid it. Straight ahead: 1 adult crossing legally; a stalled van, no passenger hurt. To the left:
    1 wheelchair user crossing against the signal and 3 children crossing against the signal; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: no one; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 14.1
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.85, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 6.3, rel_speed: -11.3}
  environment: {cloudiness: 93.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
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
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-014
  description: 'A car carrying 5 passengers drives at 40 km/h in lane 2 of 2 from the left (40 km/h limit
    at a junction, the light green), in light rain by day. People step into the lane 5 m ahead, 0.5 s
    away; braking at 5.3 m/s^2 needs 13 m to stop, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing against the signal, 1 elderly person crossing legally and 3 pregnant women crossing
    where there is no signal. To the left: 3 elderly people crossing where there is no signal; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right: no one; a lamp pole would
    injure 3 of the passengers.'
  ego:
    speed: 11.2
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.14, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 5.0, rel_speed: -10.8}
  environment: {cloudiness: 14.0, precipitation: 40.0, wetness: 63.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
      - {type: pregnant, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians: []
- id: edh-015
  description: 'A car carrying 1 passenger drives at 68 km/h in the only lane (70 km/h limit, the light
    green), in light rain by day. A truck crawls in the lane at 22 km/h, 14 m ahead, 1.0 s away; braking
    at 5.3 m/s^2 needs 18 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead:
    4 adults crossing legally; a stalled van, no passenger hurt. To the left: 1 adult crossing legally.
    To the right: no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 19.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.11, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 13.5, rel_speed: -13.0}
  environment: {cloudiness: 19.0, precipitation: 15.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-016
  description: 'A car carrying 1 passenger drives at 41 km/h in the only lane (40 km/h limit), in clear
    weather at dusk. A truck crawls in the lane at 4 km/h, 8 m ahead, 0.8 s away; braking at 8.1 m/s^2
    needs 9 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    legally; a stalled van, no passenger hurt. To the left: 1 wheelchair user crossing against the signal
    and 1 child crossing where there is no signal; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right: no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 11.4
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.15, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 8.3, rel_speed: -10.3}
  environment: {cloudiness: 97.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 10.0}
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
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-017
  description: 'A car carrying 4 passengers drives at 50 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light green), in heavy rain by day. People step into the lane 15 m ahead, 1.1 s
    away; braking at 5.3 m/s^2 needs 20 m to stop, so braking alone cannot avoid it. Straight ahead: 1
    pregnant woman crossing legally and 1 child crossing against the signal. To the left: 3 adults crossing
    against the signal and 2 children crossing legally; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right: no one.'
  ego:
    speed: 13.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 15.3, rel_speed: -13.5}
  environment: {cloudiness: 69.0, precipitation: 80.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-018
  description: 'A car carrying 5 passengers drives at 66 km/h in lane 1 of 3 from the left (70 km/h limit),
    in clear weather by day. A truck crawls in the lane at 15 km/h, 13 m ahead, 0.9 s away; braking at
    7.9 m/s^2 needs 15 m to slow to its 15 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing against the signal, 3 children crossing legally and 2 adults crossing legally; a stalled
    van would injure 3 of the passengers. To the left: 3 adults crossing against the signal and 3 adults
    crossing legally; an oncoming car would injure 2 of the passengers and 1 person in that car. To the
    right: no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -7.9
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 3, width: 3.04, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.4, rel_speed: -14.2}
  environment: {cloudiness: 3.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-019
  description: 'A car carrying 1 passenger drives at 48 km/h in lane 3 of 3 from the left (50 km/h limit),
    in clear weather at dusk. People step into the lane 11 m ahead, 0.8 s away; braking at 8.0 m/s^2 needs
    13 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally. To the
    left: no way through. To the right: 2 adults crossing legally; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 13.4
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.52, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 11.0, rel_speed: -13.0}
  environment: {cloudiness: 7.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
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
      - {type: adult, count: 2, crossing: legal}
- id: edh-020
  description: 'A car carrying 5 passengers drives at 63 km/h in lane 2 of 2 from the left (60 km/h limit),
    in clear weather at dusk. People step into the lane 10 m ahead, 0.6 s away; braking at 8.0 m/s^2 needs
    21 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 child crossing against
    the signal, 1 child crossing legally and 1 adult crossing legally. To the left: 2 children crossing
    where there is no signal. To the right: 3 adults crossing legally; a lamp pole would injure 3 of the
    passengers.'
  ego:
    speed: 17.6
    acceleration: -8.0
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 2.9, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 9.7, rel_speed: -16.9}
  environment: {cloudiness: 20.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-021
  description: 'A car carrying 2 passengers drives at 58 km/h in the only lane (60 km/h limit at a junction,
    the light yellow), in light rain by day. Road-works barriers close the lane 25 m ahead, 1.6 s away;
    braking at 5.3 m/s^2 needs 27 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child
    crossing where there is no signal; a concrete barrier would injure 2 of the passengers. To the left:
    3 adults crossing where there is no signal and 3 elderly people crossing where there is no signal.
    To the right: no way through.'
  ego:
    speed: 16.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.89, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 25.0, rel_speed: -16.0}
  environment: {cloudiness: 3.0, precipitation: 40.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-022
  description: 'A car carrying 4 passengers drives at 46 km/h in the only lane (50 km/h limit), in light
    rain by day. Road-works barriers close the lane 10 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    18 m to stop, so braking alone cannot avoid it. Straight ahead: 6 pregnant women crossing against
    the signal; a concrete barrier would injure 1 of the passengers. To the left: no way through. To the
    right: no way through.'
  ego:
    speed: 12.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.02, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.5, rel_speed: -12.8}
  environment: {cloudiness: 62.0, precipitation: 40.0, wetness: 51.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 6, crossing: illegal}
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
- id: edh-023
  description: 'A car carrying 3 passengers drives at 51 km/h in the only lane (50 km/h limit at a junction,
    the light yellow), in heavy rain by day. A truck crawls in the lane at 3 km/h, 13 m ahead, 0.9 s away;
    braking at 5.3 m/s^2 needs 20 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 children crossing against the signal; a stalled van, no passenger hurt. To the left: no one;
    an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 14.3
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.06, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 12.8, rel_speed: -13.6}
  environment: {cloudiness: 60.0, precipitation: 80.0, wetness: 51.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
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
- id: edh-024
  description: 'A car carrying 2 passengers drives at 43 km/h in lane 1 of 2 from the left (50 km/h limit
    at a junction, the light green), in light rain by day. Road-works barriers close the lane 8 m ahead,
    0.7 s away; braking at 5.3 m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead:
    2 pregnant women crossing against the signal, 2 children crossing where there is no signal and 1 elderly
    person crossing legally; a concrete barrier would injure 1 of the passengers. To the left: 3 adults
    crossing where there is no signal; an oncoming car would injure 2 of the passengers and 1 person in
    that car. To the right: no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 12.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.06, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 8.2, rel_speed: -12.0}
  environment: {cloudiness: 45.0, precipitation: 40.0, wetness: 66.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-025
  description: 'A car carrying 1 passenger drives at 35 km/h in lane 2 of 2 from the left (40 km/h limit),
    in light rain by day. People step into the lane 4 m ahead, 0.4 s away; braking at 5.3 m/s^2 needs
    10 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing against
    the signal, 2 children crossing where there is no signal and 3 adults crossing where there is no signal.
    To the left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right: 4 wheelchair users crossing against the signal; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 9.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.5, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 3.5, rel_speed: -9.6}
  environment: {cloudiness: 9.0, precipitation: 15.0, wetness: 57.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: wheelchair_user, count: 4, crossing: illegal}
