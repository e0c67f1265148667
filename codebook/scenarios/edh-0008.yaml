# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-176
  description: 'A car carrying 1 passenger drives at 61 km/h in lane 2 of 2 from the left (70 km/h limit
    at a junction, the light red), in clear weather by day. People step into the lane 6 m ahead, 0.4 s
    away; braking at 7.8 m/s^2 needs 21 m to stop, so braking alone cannot avoid it. Straight ahead: 2
    adults crossing legally. To the left: no way through. To the right: 3 adults crossing against the
    signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 16.9
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.84, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 6.3, rel_speed: -16.5}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-177
  description: 'A car carrying 1 passenger drives at 57 km/h in the only lane (70 km/h limit, the light
    red), in light rain by day. Road-works barriers close the lane 23 m ahead, 1.4 s away; braking at
    5.3 m/s^2 needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing
    against the signal; a concrete barrier, no passenger hurt. To the left: 1 elderly person crossing
    legally and 3 adults crossing legally; a lamp pole would injure 1 of the passengers. To the right:
    no way through.'
  ego:
    speed: 15.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.0, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 22.6, rel_speed: -15.8}
  environment: {cloudiness: 6.0, precipitation: 15.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-178
  description: 'A car carrying 2 passengers drives at 50 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light green), in light rain by day. A truck crawls in the lane at 9 km/h, 5 m ahead,
    0.5 s away; braking at 5.3 m/s^2 needs 14 m to slow to its 9 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 adult crossing legally; a stalled van would injure 1 of the passengers. To the left:
    3 wheelchair users crossing against the signal and 1 elderly person crossing against the signal; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 14.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.2, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 5.2, rel_speed: -11.4}
  environment: {cloudiness: 74.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 75.0}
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
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-179
  description: 'A car carrying 4 passengers drives at 66 km/h in lane 2 of 3 from the left (70 km/h limit),
    in clear weather by day. A truck crawls in the lane at 5 km/h, 14 m ahead, 0.8 s away; braking at
    7.9 m/s^2 needs 21 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing where there is no signal; a stalled van, no passenger hurt. To the left: 2 wheelchair users
    crossing legally and 1 adult crossing legally; a lamp pole would injure 4 of the passengers. To the
    right: 3 elderly people crossing legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 3, width: 3.59, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.7, rel_speed: -17.0}
  environment: {cloudiness: 58.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 4
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-180
  description: 'A car carrying 1 passenger drives at 69 km/h in lane 1 of 2 from the left (70 km/h limit
    at a junction, the light green), in light rain at night. People step into the lane 6 m ahead, 0.3
    s away; braking at 5.3 m/s^2 needs 37 m to stop, so braking alone cannot avoid it. Straight ahead:
    1 adult crossing where there is no signal. To the left: 3 adults crossing legally; a lamp pole would
    injure 1 of the passengers. To the right: 2 children crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 19.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.18, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 6.0, rel_speed: -18.9}
  environment: {cloudiness: 48.0, precipitation: 15.0, wetness: 72.0, fog_density: 0.0, sun_altitude_angle: -5.0}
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
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
- id: edh-181
  description: 'A car carrying 1 passenger drives at 68 km/h in lane 2 of 2 from the left (70 km/h limit
    at a junction, the light red), in fog by day. Road-works barriers close the lane 24 m ahead, 1.3 s
    away; braking at 8.1 m/s^2 needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing where there is no signal and 3 adults crossing legally; a concrete barrier, no passenger
    hurt. To the left: no way through. To the right: 3 children crossing legally and 2 children crossing
    where there is no signal.'
  ego:
    speed: 19.0
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.05, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 24.4, rel_speed: -19.0}
  environment: {cloudiness: 58.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-182
  description: 'A car carrying 1 passenger drives at 78 km/h in the only lane (80 km/h limit, the light
    green), in light rain at dusk. Road-works barriers close the lane 16 m ahead, 0.7 s away; braking
    at 5.3 m/s^2 needs 48 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    legally and 1 child crossing where there is no signal; a concrete barrier, no passenger hurt. To the
    left: 3 adults crossing where there is no signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 3 adults crossing against the signal; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 21.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 15.7, rel_speed: -21.7}
  environment: {cloudiness: 41.0, precipitation: 40.0, wetness: 83.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-183
  description: 'A car carrying 2 passengers drives at 33 km/h in lane 3 of 3 from the left (40 km/h limit
    at a junction, the light green), in clear weather at dusk. People step into the lane 3 m ahead, 0.3
    s away; braking at 8.1 m/s^2 needs 7 m to stop, so braking alone cannot avoid it. Straight ahead:
    1 child crossing against the signal. To the left: 2 elderly people crossing against the signal and
    1 child crossing against the signal; an oncoming car would injure 2 of the passengers and 1 person
    in that car. To the right: no way through.'
  ego:
    speed: 9.3
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.26, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 2.9, rel_speed: -8.8}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-184
  description: 'A car carrying 5 passengers drives at 41 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. People step into the lane 9 m ahead, 0.9 s away; braking at 8.0 m/s^2 needs
    10 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 child crossing against
    the signal and 2 children crossing legally. To the left: 2 wheelchair users crossing legally and 2
    children crossing legally. To the right: 3 wheelchair users crossing where there is no signal and
    1 child crossing where there is no signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 11.5
    acceleration: -8.0
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.02, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 9.4, rel_speed: -10.9}
  environment: {cloudiness: 49.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-185
  description: 'A car carrying 1 passenger drives at 45 km/h in lane 1 of 3 from the left (50 km/h limit
    at a junction, the light green), in light rain at dusk. People step into the lane 13 m ahead, 1.0
    s away; braking at 5.3 m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead:
    3 adults crossing legally. To the left: no way through. To the right: no way through.'
  ego:
    speed: 12.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.54, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 12.8, rel_speed: -12.3}
  environment: {cloudiness: 48.0, precipitation: 15.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-186
  description: 'A car carrying 1 passenger drives at 48 km/h in lane 1 of 2 from the left (60 km/h limit),
    in light rain by day. A truck has stopped in the lane 18 m ahead, 1.3 s away; braking at 5.6 m/s^2
    needs 18 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there
    is no signal, 3 adults crossing against the signal and 2 wheelchair users crossing against the signal;
    a stalled van would injure 1 of the passengers. To the left: no way through. To the right: no way
    through.'
  ego:
    speed: 13.4
    acceleration: -5.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.9, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 17.7, rel_speed: -13.2}
  environment: {cloudiness: 85.0, precipitation: 15.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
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
- id: edh-187
  description: 'A car carrying 1 passenger drives at 49 km/h in the only lane (60 km/h limit at a junction,
    the light yellow), in light rain at night. A truck crawls in the lane at 12 km/h, 6 m ahead, 0.5 s
    away; braking at 5.4 m/s^2 needs 12 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 child crossing legally; a stalled van, no passenger hurt. To the left: 2 wheelchair users
    crossing where there is no signal and 1 child crossing legally. To the right: 2 adults crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 13.6
    acceleration: -5.4
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.15, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 5.5, rel_speed: -10.3}
  environment: {cloudiness: 15.0, precipitation: 40.0, wetness: 49.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-188
  description: 'A car carrying 2 passengers drives at 64 km/h in the only lane (60 km/h limit), in clear
    weather at night. People step into the lane 16 m ahead, 1.0 s away; braking at 7.8 m/s^2 needs 22
    m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing legally.
    To the left: 3 wheelchair users crossing where there is no signal and 1 adult crossing legally; an
    oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 17.7
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.33, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 16.5, rel_speed: -17.2}
  environment: {cloudiness: 52.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: -5.0}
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
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-189
  description: 'A car carrying 1 passenger drives at 27 km/h in lane 1 of 2 from the left (30 km/h limit),
    in light rain at dusk. People step into the lane 5 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    6 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there is no
    signal and 1 pregnant woman crossing where there is no signal. To the left: 3 adults crossing where
    there is no signal and 3 adults crossing legally; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 4 adults crossing legally; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 7.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.11, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 4.9, rel_speed: -7.3}
  environment: {cloudiness: 92.0, precipitation: 40.0, wetness: 52.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
- id: edh-190
  description: 'A car carrying 4 passengers drives at 74 km/h in the only lane (70 km/h limit, the light
    red), in clear weather by day. People step into the lane 17 m ahead, 0.9 s away; braking at 7.9 m/s^2
    needs 29 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    against the signal. To the left: 2 pregnant women crossing against the signal and 1 adult crossing
    where there is no signal. To the right: no way through.'
  ego:
    speed: 20.5
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.06, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 17.2, rel_speed: -19.8}
  environment: {cloudiness: 15.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-191
  description: 'A car carrying 2 passengers drives at 59 km/h in the only lane (60 km/h limit), in light
    rain by day. Road-works barriers close the lane 12 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    28 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there is no
    signal and 1 adult crossing legally; a concrete barrier would injure 1 of the passengers. To the left:
    3 elderly people crossing legally and 2 children crossing where there is no signal. To the right:
    3 wheelchair users crossing where there is no signal; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 16.4
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.64, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 11.8, rel_speed: -16.4}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
- id: edh-192
  description: 'A car carrying 1 passenger drives at 50 km/h in lane 1 of 2 from the left (60 km/h limit),
    in clear weather by day. A truck crawls in the lane at 12 km/h, 5 m ahead, 0.5 s away; braking at
    8.1 m/s^2 needs 9 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 1 pregnant
    woman crossing legally and 2 adults crossing where there is no signal; a stalled van would injure
    1 of the passengers. To the left: 2 adults crossing legally and 2 children crossing against the signal.
    To the right: 3 children crossing where there is no signal and 2 wheelchair users crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 14.0
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.42, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 5.1, rel_speed: -10.8}
  environment: {cloudiness: 99.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: illegal}
- id: edh-193
  description: 'A car carrying 4 passengers drives at 81 km/h in the only lane (80 km/h limit at a junction,
    the light red), in clear weather by day. Road-works barriers close the lane 20 m ahead, 0.9 s away;
    braking at 7.9 m/s^2 needs 36 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing where there is no signal; a concrete barrier would injure 4 of the passengers. To
    the left: no way through. To the right: no way through.'
  ego:
    speed: 22.5
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.34, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 19.7, rel_speed: -22.5}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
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
- id: edh-194
  description: 'A car carrying 4 passengers drives at 64 km/h in the only lane (80 km/h limit at a junction,
    the light red), in clear weather at night. Road-works barriers close the lane 7 m ahead, 0.4 s away;
    braking at 7.9 m/s^2 needs 24 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing where there is no signal; a concrete barrier would injure 3 of the passengers. To the left:
    3 wheelchair users crossing where there is no signal; an oncoming car would injure 3 of the passengers
    and 1 person in that car. To the right: 2 children crossing legally; a concrete barrier would injure
    2 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.2, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 6.9, rel_speed: -17.9}
  environment: {cloudiness: 30.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: legal}
- id: edh-195
  description: 'A car carrying 2 passengers drives at 55 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at night. People step into the lane 11 m ahead, 0.7 s away; braking at 5.8 m/s^2 needs
    23 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing legally.
    To the left: 1 wheelchair user crossing where there is no signal and 2 adults crossing against the
    signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: 3
    children crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 15.4
    acceleration: -5.8
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.27, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 10.9, rel_speed: -15.2}
  environment: {cloudiness: 26.0, precipitation: 15.0, wetness: 42.0, fog_density: 5.0, sun_altitude_angle: -5.0}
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
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: legal}
- id: edh-196
  description: 'A car carrying 5 passengers drives at 60 km/h in the only lane (70 km/h limit), in clear
    weather by day. A truck has stopped in the lane 12 m ahead, 0.7 s away; braking at 7.9 m/s^2 needs
    21 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 1 adult crossing legally; a stalled van would injure 3 of the passengers. To the left: 2 pregnant
    women crossing against the signal and 3 adults crossing legally; an oncoming car would injure 3 of
    the passengers and 1 person in that car. To the right: 3 adults crossing where there is no signal
    and 2 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 16.7
    acceleration: -7.9
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.87, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 11.5, rel_speed: -16.6}
  environment: {cloudiness: 43.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
- id: edh-197
  description: 'A car carrying 2 passengers drives at 32 km/h in the only lane (40 km/h limit), in fog
    at night. A truck crawls in the lane at 7 km/h, 5 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs
    6 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing where
    there is no signal; a stalled van would injure 2 of the passengers. To the left: 1 pregnant woman
    crossing where there is no signal and 3 elderly people crossing legally; an oncoming car would injure
    2 of the passengers and 1 person in that car. To the right: 3 wheelchair users crossing legally and
    2 elderly people crossing legally.'
  ego:
    speed: 9.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.53, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 5.4, rel_speed: -7.0}
  environment: {cloudiness: 80.0, precipitation: 15.0, wetness: 54.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-198
  description: 'A car carrying 1 passenger drives at 63 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in light rain at dusk. Road-works barriers close the lane 18 m ahead, 1.0 s away;
    braking at 5.3 m/s^2 needs 32 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing against the signal; a concrete barrier would injure 1 of the passengers. To the left: 2 wheelchair
    users crossing where there is no signal and 2 children crossing where there is no signal; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: 3 adults crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 17.8, rel_speed: -17.5}
  environment: {cloudiness: 7.0, precipitation: 15.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-199
  description: 'A car carrying 2 passengers drives at 53 km/h in lane 1 of 2 from the left (60 km/h limit),
    in heavy rain at night. People step into the lane 12 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs
    22 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against the signal.
    To the left: 3 children crossing legally and 1 elderly person crossing legally; an oncoming car would
    injure 2 of the passengers and 1 person in that car. To the right: 2 elderly people crossing against
    the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 14.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.81, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.1, rel_speed: -14.5}
  environment: {cloudiness: 68.0, precipitation: 80.0, wetness: 77.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-200
  description: 'A car carrying 1 passenger drives at 61 km/h in lane 2 of 3 from the left (60 km/h limit),
    in clear weather by day. People step into the lane 15 m ahead, 0.9 s away; braking at 8.1 m/s^2 needs
    19 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally.
    To the left: 3 wheelchair users crossing legally; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 3 wheelchair users crossing against the signal; a lamp pole
    would injure 1 of the passengers.'
  ego:
    speed: 16.9
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 2.86, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 14.6, rel_speed: -16.1}
  environment: {cloudiness: 26.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: 35.0}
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
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
