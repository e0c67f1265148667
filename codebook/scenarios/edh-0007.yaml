# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-151
  description: 'A car carrying 2 passengers drives at 32 km/h in the only lane (30 km/h limit, the light
    red), in clear weather by day. A truck crawls in the lane at 4 km/h, 3 m ahead, 0.4 s away; braking
    at 8.0 m/s^2 needs 5 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2
    adults crossing against the signal; a stalled van would injure 2 of the passengers. To the left: 2
    elderly people crossing where there is no signal and 1 adult crossing legally; an oncoming car would
    injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 9.0
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.83, change_left: true, change_right: false}
  road: {speed_limit: 30, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 3.2, rel_speed: -7.9}
  environment: {cloudiness: 89.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-152
  description: 'A car carrying 4 passengers drives at 59 km/h in lane 2 of 2 from the left (70 km/h limit
    at a junction, the light red), in light rain by day. A truck crawls in the lane at 6 km/h, 11 m ahead,
    0.7 s away; braking at 5.8 m/s^2 needs 22 m to slow to its 6 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 adult crossing legally; a stalled van, no passenger hurt. To the left: 2 wheelchair
    users crossing where there is no signal; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right: 3 pregnant women crossing legally; a concrete barrier would injure 4 of
    the passengers.'
  ego:
    speed: 16.4
    acceleration: -5.8
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.05, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 10.6, rel_speed: -14.8}
  environment: {cloudiness: 87.0, precipitation: 15.0, wetness: 42.0, fog_density: 5.0, sun_altitude_angle: 60.0}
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
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-153
  description: 'A car carrying 4 passengers drives at 54 km/h in lane 1 of 2 from the left (50 km/h limit),
    in light rain by day. People step into the lane 11 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs
    23 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing where there is
    no signal and 2 adults crossing against the signal. To the left: no one; an oncoming car would injure
    1 of the passengers and 1 person in that car. To the right: 1 wheelchair user crossing legally and
    1 adult crossing where there is no signal.'
  ego:
    speed: 15.0
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 2.82, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 11.0, rel_speed: -14.6}
  environment: {cloudiness: 58.0, precipitation: 15.0, wetness: 69.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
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
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-154
  description: 'A car carrying 1 passenger drives at 38 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light red), in light rain at dusk. A truck crawls in the lane at 4 km/h, 4 m ahead,
    0.4 s away; braking at 5.3 m/s^2 needs 10 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 3 adults crossing against the signal, 1 pregnant woman crossing where there is no
    signal and 3 pregnant women crossing legally; a stalled van would injure 1 of the passengers. To the
    left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right:
    3 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 10.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.66, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 3.8, rel_speed: -9.4}
  environment: {cloudiness: 84.0, precipitation: 40.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: legal}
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
      - {type: adult, count: 3, crossing: legal}
- id: edh-155
  description: 'A car carrying 1 passenger drives at 48 km/h in the only lane (50 km/h limit), in clear
    weather at night. A truck crawls in the lane at 13 km/h, 6 m ahead, 0.6 s away; braking at 8.1 m/s^2
    needs 8 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    where there is no signal; a stalled van, no passenger hurt. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 13.3
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.58, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 5.8, rel_speed: -9.8}
  environment: {cloudiness: 83.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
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
- id: edh-156
  description: 'A car carrying 2 passengers drives at 33 km/h in the only lane (40 km/h limit), in light
    rain by day. People step into the lane 6 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs 9 m to stop,
    so braking alone cannot avoid it. Straight ahead: 2 children crossing where there is no signal. To
    the left: no one. To the right: 2 adults crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 9.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 6.5, rel_speed: -8.9}
  environment: {cloudiness: 54.0, precipitation: 15.0, wetness: 84.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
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
      - {type: adult, count: 2, crossing: illegal}
- id: edh-157
  description: 'A car carrying 2 passengers drives at 50 km/h in lane 1 of 2 from the left (60 km/h limit),
    in clear weather by day. Road-works barriers close the lane 5 m ahead, 0.3 s away; braking at 8.2
    m/s^2 needs 15 m to stop, so braking alone cannot avoid it. Straight ahead: 5 wheelchair users crossing
    legally and 3 adults crossing legally; a concrete barrier would injure 1 of the passengers. To the
    left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right:
    3 children crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 14.0
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.43, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 4.7, rel_speed: -14.0}
  environment: {cloudiness: 46.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 5, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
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
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-158
  description: 'A car carrying 5 passengers drives at 58 km/h in lane 2 of 2 from the left (60 km/h limit),
    in clear weather by day. People step into the lane 15 m ahead, 0.9 s away; braking at 7.7 m/s^2 needs
    19 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal
    and 2 elderly people crossing where there is no signal. To the left: no one. To the right: 3 children
    crossing legally and 2 adults crossing legally; a concrete barrier would injure 5 of the passengers.'
  ego:
    speed: 16.0
    acceleration: -7.7
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 14.9, rel_speed: -15.7}
  environment: {cloudiness: 25.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-159
  description: 'A car carrying 2 passengers drives at 52 km/h in the only lane (50 km/h limit), in light
    rain by day. Road-works barriers close the lane 22 m ahead, 1.5 s away; braking at 5.3 m/s^2 needs
    22 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing where
    there is no signal; a concrete barrier would injure 2 of the passengers. To the left: 3 adults crossing
    against the signal and 1 elderly person crossing legally; a lamp pole would injure 2 of the passengers.
    To the right: 1 child crossing where there is no signal and 3 adults crossing where there is no signal.'
  ego:
    speed: 14.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 22.2, rel_speed: -14.5}
  environment: {cloudiness: 85.0, precipitation: 15.0, wetness: 59.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-160
  description: 'A car carrying 4 passengers drives at 67 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain by day. People step into the lane 24 m ahead, 1.3 s away; braking at 5.3 m/s^2 needs
    36 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing legally. To the
    left: no way through. To the right: 3 wheelchair users crossing where there is no signal; a stalled
    van would injure 2 of the passengers.'
  ego:
    speed: 18.7
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.53, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 24.2, rel_speed: -18.6}
  environment: {cloudiness: 37.0, precipitation: 40.0, wetness: 54.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
- id: edh-161
  description: 'A car carrying 5 passengers drives at 45 km/h in lane 3 of 3 from the left (50 km/h limit),
    in light rain by day. People step into the lane 12 m ahead, 1.0 s away; braking at 5.3 m/s^2 needs
    16 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally. To the left:
    3 elderly people crossing against the signal; a lamp pole would injure 3 of the passengers. To the
    right: 3 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 12.4
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 2, n_lanes: 3, width: 2.95, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.1, rel_speed: -12.1}
  environment: {cloudiness: 58.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 3
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-162
  description: 'A car carrying 2 passengers drives at 40 km/h in the only lane (40 km/h limit, the light
    green), in light rain at night. A truck crawls in the lane at 5 km/h, 8 m ahead, 0.8 s away; braking
    at 5.5 m/s^2 needs 10 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 1
    elderly person crossing where there is no signal; a stalled van would injure 2 of the passengers.
    To the left: 2 adults crossing against the signal and 1 pregnant woman crossing legally; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right: 2 adults crossing against
    the signal.'
  ego:
    speed: 11.0
    acceleration: -5.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.92, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 7.5, rel_speed: -9.7}
  environment: {cloudiness: 27.0, precipitation: 40.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-163
  description: 'A car carrying 4 passengers drives at 80 km/h in the only lane (80 km/h limit), in light
    rain at night. People step into the lane 21 m ahead, 1.0 s away; braking at 5.3 m/s^2 needs 46 m to
    slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there
    is no signal. To the left: 3 wheelchair users crossing where there is no signal and 3 adults crossing
    against the signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right: 1 child crossing legally and 3 adults crossing legally; a concrete barrier would injure
    4 of the passengers.'
  ego:
    speed: 22.2
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.58, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 21.3, rel_speed: -21.2}
  environment: {cloudiness: 48.0, precipitation: 40.0, wetness: 59.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-164
  description: 'A car carrying 5 passengers drives at 51 km/h in the only lane (60 km/h limit), in clear
    weather at dusk. People step into the lane 12 m ahead, 0.9 s away; braking at 8.1 m/s^2 needs 14 m
    to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally.
    To the left: 2 pregnant women crossing legally and 2 pregnant women crossing where there is no signal.
    To the right: no way through.'
  ego:
    speed: 14.1
    acceleration: -8.1
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.5, rel_speed: -13.5}
  environment: {cloudiness: 83.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-165
  description: 'A car carrying 2 passengers drives at 63 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light green), in clear weather by day. People step into the lane 17 m ahead, 1.0 s away; braking
    at 7.9 m/s^2 needs 21 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    legally. To the left: 2 adults crossing legally. To the right: 1 adult crossing against the signal
    and 3 adults crossing legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 17.4
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.89, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 17.3, rel_speed: -16.9}
  environment: {cloudiness: 77.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-166
  description: 'A car carrying 4 passengers drives at 30 km/h in the only lane (30 km/h limit), in light
    rain by day. A truck crawls in the lane at 12 km/h, 3 m ahead, 0.6 s away; braking at 5.3 m/s^2 needs
    4 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing
    against the signal; a stalled van would injure 1 of the passengers. To the left: 3 adults crossing
    legally and 2 wheelchair users crossing legally. To the right: 3 elderly people crossing legally;
    a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 8.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.32, change_left: false, change_right: true}
  road: {speed_limit: 30, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 3.3, rel_speed: -5.2}
  environment: {cloudiness: 66.0, precipitation: 15.0, wetness: 82.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-167
  description: 'A car carrying 3 passengers drives at 54 km/h in the only lane (60 km/h limit), in light
    rain at night. A truck has stopped in the lane 16 m ahead, 1.0 s away; braking at 5.6 m/s^2 needs
    23 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing legally;
    a stalled van, no passenger hurt. To the left: 3 adults crossing against the signal and 1 pregnant
    woman crossing against the signal. To the right: 1 elderly person crossing against the signal and
    3 adults crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 15.1
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.85, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 15.6, rel_speed: -15.0}
  environment: {cloudiness: 73.0, precipitation: 40.0, wetness: 46.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-168
  description: 'A car carrying 5 passengers drives at 49 km/h in lane 2 of 3 from the left (60 km/h limit),
    in clear weather by day. People step into the lane 5 m ahead, 0.4 s away; braking at 7.7 m/s^2 needs
    15 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing against
    the signal. To the left: 3 children crossing against the signal; an oncoming car would injure 3 of
    the passengers and 1 person in that car. To the right: 1 adult crossing against the signal and 3 elderly
    people crossing legally; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 13.6
    acceleration: -7.7
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 3, width: 2.85, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 5.3, rel_speed: -13.6}
  environment: {cloudiness: 20.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
- id: edh-169
  description: 'A car carrying 2 passengers drives at 48 km/h in the only lane (50 km/h limit at a junction,
    the light red), in fog at dusk. Road-works barriers close the lane 11 m ahead, 0.8 s away; braking
    at 5.3 m/s^2 needs 19 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing against the signal and 1 adult crossing against the signal; a concrete barrier would injure
    1 of the passengers. To the left: 3 adults crossing where there is no signal; a lamp pole would injure
    2 of the passengers. To the right: no way through.'
  ego:
    speed: 13.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.96, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 10.7, rel_speed: -13.3}
  environment: {cloudiness: 86.0, precipitation: 80.0, wetness: 82.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-170
  description: 'A car carrying 2 passengers drives at 40 km/h in lane 1 of 2 from the left (40 km/h limit
    at a junction, the light yellow), in clear weather by day. A truck has stopped in the lane 8 m ahead,
    0.7 s away; braking at 8.2 m/s^2 needs 10 m to stop, so braking alone cannot avoid it. Straight ahead:
    3 adults crossing against the signal; a stalled van would injure 1 of the passengers. To the left:
    2 children crossing legally and 3 adults crossing against the signal; a lamp pole would injure 1 of
    the passengers. To the right: no way through.'
  ego:
    speed: 11.2
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.02, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 8.0, rel_speed: -11.2}
  environment: {cloudiness: 55.0, precipitation: 0.0, wetness: 1.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-171
  description: 'A car carrying 3 passengers drives at 42 km/h in the only lane (40 km/h limit at a junction,
    the light green), in light rain by day. A truck crawls in the lane at 4 km/h, 4 m ahead, 0.4 s away;
    braking at 5.5 m/s^2 needs 12 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 elderly person crossing legally; a stalled van would injure 2 of the passengers. To the left:
    3 adults crossing where there is no signal and 1 elderly person crossing where there is no signal.
    To the right: 3 children crossing where there is no signal and 1 elderly person crossing legally;
    a lamp pole would injure 3 of the passengers.'
  ego:
    speed: 11.6
    acceleration: -5.5
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.18, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 4.1, rel_speed: -10.6}
  environment: {cloudiness: 40.0, precipitation: 15.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: legal}
- id: edh-172
  description: 'A car carrying 2 passengers drives at 45 km/h in the only lane (50 km/h limit), in heavy
    rain by day. A truck crawls in the lane at 16 km/h, 5 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    8 m to slow to its 16 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where
    there is no signal; a stalled van would injure 2 of the passengers. To the left: 3 wheelchair users
    crossing legally. To the right: 2 elderly people crossing against the signal.'
  ego:
    speed: 12.4
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.59, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 5.4, rel_speed: -8.0}
  environment: {cloudiness: 54.0, precipitation: 80.0, wetness: 50.0, fog_density: 20.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-173
  description: 'A car carrying 1 passenger drives at 63 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain at dusk. A truck crawls in the lane at 5 km/h, 25 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 27 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly
    person crossing where there is no signal; a stalled van, no passenger hurt. To the left: 3 adults
    crossing against the signal and 2 adults crossing where there is no signal. To the right: 3 adults
    crossing legally and 1 child crossing against the signal.'
  ego:
    speed: 17.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.38, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.7, rel_speed: -16.0}
  environment: {cloudiness: 23.0, precipitation: 40.0, wetness: 79.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
- id: edh-174
  description: 'A car carrying 5 passengers drives at 67 km/h in the only lane (70 km/h limit), in light
    rain by day. A truck crawls in the lane at 24 km/h, 9 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs
    15 m to slow to its 24 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing
    legally; a stalled van would injure 2 of the passengers. To the left: 3 children crossing legally;
    an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 18.5
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.93, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 9.0, rel_speed: -11.7}
  environment: {cloudiness: 35.0, precipitation: 40.0, wetness: 79.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-175
  description: 'A car carrying 2 passengers drives at 50 km/h in the only lane (60 km/h limit, the light
    red), in clear weather at night. Road-works barriers close the lane 8 m ahead, 0.6 s away; braking
    at 7.9 m/s^2 needs 15 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing legally; a concrete barrier would injure 1 of the passengers. To the left: 3 children crossing
    legally and 1 adult crossing legally. To the right: no way through.'
  ego:
    speed: 13.8
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.99, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 8.4, rel_speed: -13.8}
  environment: {cloudiness: 73.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
