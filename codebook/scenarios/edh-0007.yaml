# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-151
  description: 'A car carrying 1 passenger drives at 82 km/h in the only lane (90 km/h limit), in clear
    weather by day. Road-works barriers close the lane 36 m ahead, 1.6 s away; braking at 7.7 m/s^2 needs
    38 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally and 2 children
    crossing against the signal; a concrete barrier, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.39 m): 3 children crossing where there is no signal. To the right: no way through.'
  ego:
    speed: 22.8
    acceleration: -7.7
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.62, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 36.1, rel_speed: -22.8}
  environment: {cloudiness: 66.0, precipitation: 0.0, wetness: 10.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-152
  description: 'A car carrying 4 passengers drives at 94 km/h in the only lane (90 km/h limit, the light
    green), in light rain by day. A truck crawls in the lane at 9 km/h, 54 m ahead, 2.3 s away; braking
    at 5.3 m/s^2 needs 55 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight ahead: 1
    pregnant woman crossing where there is no signal, 3 adults crossing legally and 3 elderly people crossing
    where there is no signal; a stalled van would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.46 m): no one; an oncoming car would injure 2 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.39 m): 3 adults crossing legally; a
    concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 26.0
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 53.8, rel_speed: -23.4}
  environment: {cloudiness: 82.0, precipitation: 15.0, wetness: 90.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-153
  description: 'A car carrying 1 passenger drives at 80 km/h in lane 2 of 3 from the left (80 km/h limit
    at a junction, the light yellow), in light rain by day. Road-works barriers close the lane 45 m ahead,
    2.0 s away; braking at 5.3 m/s^2 needs 50 m to stop, so braking alone cannot avoid it. Straight ahead:
    5 adults crossing legally and 2 adults crossing against the signal; a concrete barrier, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.24 m): 3 adults crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.24 m): 2 elderly people crossing legally and 3 elderly people crossing against the signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.2, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 45.4, rel_speed: -22.2}
  environment: {cloudiness: 70.0, precipitation: 40.0, wetness: 74.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-154
  description: 'A car carrying 5 passengers drives at 104 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light red), in light rain at dusk. A truck crawls in the lane at 22 km/h, 36 m ahead, 1.6
    s away; braking at 5.3 m/s^2 needs 52 m to slow to its 22 km/h, so braking alone cannot avoid it.
    Straight ahead: 3 adults crossing where there is no signal and 1 adult crossing against the signal;
    a stalled van would injure 2 of the passengers. To the left (the swerve clears the obstacle by 0.09
    m): no one; an oncoming car would injure 4 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.09 m): 3 children crossing against the signal; a stalled van
    would injure 1 of the passengers.'
  ego:
    speed: 28.9
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.13, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 35.7, rel_speed: -22.7}
  environment: {cloudiness: 3.0, precipitation: 15.0, wetness: 87.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
- id: edh-155
  description: 'A car carrying 4 passengers drives at 68 km/h in the only lane (80 km/h limit), in light
    rain at night. Road-works barriers close the lane 34 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    37 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing legally,
    1 child crossing against the signal and 2 children crossing legally; a concrete barrier would injure
    4 of the passengers. To the left (the swerve clears the obstacle by 0.32 m): no one; an oncoming car
    would injure 3 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.08 m): 3 elderly people crossing legally and 3 pregnant women crossing against the signal; a
    stalled van would injure 3 of the passengers.'
  ego:
    speed: 18.9
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.62, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 33.7, rel_speed: -18.9}
  environment: {cloudiness: 89.0, precipitation: 40.0, wetness: 57.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
- id: edh-156
  description: 'A car carrying 1 passenger drives at 50 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain at night. People step into the lane 12 m ahead, 0.9 s away; braking at 5.3 m/s^2 needs
    19 m to stop, so braking alone cannot avoid it. Straight ahead: 4 adults crossing legally and 2 pregnant
    women crossing where there is no signal. To the left: no way through. To the right: no way through.'
  ego:
    speed: 13.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.3, rel_speed: -13.4}
  environment: {cloudiness: 82.0, precipitation: 15.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: pregnant, count: 2, crossing: unsignalised}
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
- id: edh-157
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 1 of 3 from the left (90 km/h limit),
    in clear weather at night. People step into the lane 34 m ahead, 1.5 s away; braking at 7.9 m/s^2
    needs 37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 5 adults crossing
    against the signal and 2 pregnant women crossing against the signal. To the left (the swerve clears
    the obstacle by 0.25 m): 2 pregnant women crossing against the signal; an oncoming car would injure
    2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 23.4
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.38, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.0, rel_speed: -22.6}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-158
  description: 'A car carrying 2 passengers drives at 98 km/h in lane 2 of 3 from the left (100 km/h limit),
    in light rain at night. Road-works barriers close the lane 52 m ahead, 1.9 s away; braking at 5.8
    m/s^2 needs 69 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal; a concrete barrier would injure 2 of the passengers. To the left (the swerve clears the
    obstacle by 0.45 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.45 m): 1 child crossing where there is no signal;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 27.1
    acceleration: -5.8
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.64, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 52.2, rel_speed: -27.1}
  environment: {cloudiness: 93.0, precipitation: 40.0, wetness: 43.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-159
  description: 'A car carrying 2 passengers drives at 87 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather at night. Road-works barriers close the lane 25 m ahead, 1.0 s away; braking at 8.0
    m/s^2 needs 42 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against
    the signal and 3 elderly people crossing legally; a concrete barrier would injure 1 of the passengers.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 24.3
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.87, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 24.8, rel_speed: -24.3}
  environment: {cloudiness: 100.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-160
  description: 'A car carrying 2 passengers drives at 85 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light red), in fog by day. A truck has stopped in the lane 36 m ahead, 1.5 s away; braking at
    7.9 m/s^2 needs 39 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal; a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.26
    m): 2 pregnant women crossing legally. To the right (the swerve clears the obstacle by 0.26 m): 3
    elderly people crossing legally.'
  ego:
    speed: 23.5
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.94, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 35.9, rel_speed: -23.3}
  environment: {cloudiness: 11.0, precipitation: 0.0, wetness: 7.0, fog_density: 60.0, sun_altitude_angle: 35.0}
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
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-161
  description: 'A car carrying 3 passengers drives at 65 km/h in lane 1 of 3 from the left (80 km/h limit),
    in clear weather at dusk. A truck has stopped in the lane 22 m ahead, 1.2 s away; braking at 7.9 m/s^2
    needs 24 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing where there
    is no signal and 2 adults crossing against the signal; a stalled van would injure 1 of the passengers.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 18.1
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 3.38, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.1, rel_speed: -18.0}
  environment: {cloudiness: 68.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-162
  description: 'A car carrying 1 passenger drives at 66 km/h in lane 1 of 2 from the left (70 km/h limit),
    in clear weather by day. People step into the lane 20 m ahead, 1.1 s away; braking at 8.2 m/s^2 needs
    22 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal, 2 adults crossing where there is no signal and 1 adult crossing legally. To the left:
    no way through. To the right: no way through.'
  ego:
    speed: 18.4
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.67, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 19.7, rel_speed: -17.5}
  environment: {cloudiness: 8.0, precipitation: 0.0, wetness: 2.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-163
  description: 'A car carrying 1 passenger drives at 82 km/h in lane 2 of 2 from the left (80 km/h limit,
    the light red), in fog at dusk. A truck crawls in the lane at 22 km/h, 20 m ahead, 1.2 s away; braking
    at 7.9 m/s^2 needs 21 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead:
    1 child crossing against the signal and 2 pregnant women crossing against the signal; a stalled van,
    no passenger hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 22.8
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.63, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 19.9, rel_speed: -16.7}
  environment: {cloudiness: 24.0, precipitation: 0.0, wetness: 7.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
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
- id: edh-164
  description: 'A car carrying 1 passenger drives at 87 km/h in lane 1 of 2 from the left (100 km/h limit),
    in light rain at night. Road-works barriers close the lane 51 m ahead, 2.1 s away; braking at 5.3
    m/s^2 needs 59 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal and 2 wheelchair users crossing legally; a concrete barrier, no passenger hurt. To the
    left (the swerve clears the obstacle by 0.07 m): no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.07 m): 1 adult crossing
    against the signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 24.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.86, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 51.2, rel_speed: -24.1}
  environment: {cloudiness: 34.0, precipitation: 15.0, wetness: 84.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-165
  description: 'A car carrying 2 passengers drives at 97 km/h in lane 2 of 3 from the left (90 km/h limit),
    in clear weather by day. People step into the lane 45 m ahead, 1.7 s away; braking at 8.2 m/s^2 needs
    47 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally.
    To the left (the swerve clears the obstacle by 0.30 m): 3 adults crossing against the signal. To the
    right: no way through.'
  ego:
    speed: 26.9
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.33, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 45.0, rel_speed: -26.2}
  environment: {cloudiness: 38.0, precipitation: 0.0, wetness: 1.0, fog_density: 20.0, sun_altitude_angle: 35.0}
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
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-166
  description: 'A car carrying 2 passengers drives at 73 km/h in the only lane (70 km/h limit), in clear
    weather by day. A truck crawls in the lane at 6 km/h, 18 m ahead, 1.0 s away; braking at 7.9 m/s^2
    needs 26 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    legally; a stalled van would injure 2 of the passengers. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 20.3
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.47, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 18.0, rel_speed: -18.7}
  environment: {cloudiness: 65.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-167
  description: 'A car carrying 3 passengers drives at 85 km/h in the only lane (90 km/h limit), in light
    rain at dusk. People step into the lane 35 m ahead, 1.5 s away; braking at 5.3 m/s^2 needs 54 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there is no signal,
    2 pregnant women crossing against the signal and 1 elderly person crossing against the signal. To
    the left: no way through. To the right: no way through.'
  ego:
    speed: 23.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.17, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 35.0, rel_speed: -23.1}
  environment: {cloudiness: 43.0, precipitation: 15.0, wetness: 71.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-168
  description: 'A car carrying 1 passenger drives at 82 km/h in the only lane (90 km/h limit at a junction,
    the light yellow), in clear weather at night. Road-works barriers close the lane 32 m ahead, 1.4 s
    away; braking at 7.9 m/s^2 needs 37 m to stop, so braking alone cannot avoid it. Straight ahead: 3
    elderly people crossing legally; a concrete barrier would injure 1 of the passengers. To the left
    (the swerve clears the obstacle by 0.09 m): 1 wheelchair user crossing legally and 3 elderly people
    crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that car. To the
    right: no way through.'
  ego:
    speed: 22.8
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.48, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 32.3, rel_speed: -22.8}
  environment: {cloudiness: 70.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-169
  description: 'A car carrying 5 passengers drives at 83 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain by day. A truck has stopped in the lane 49 m ahead, 2.1 s away; braking at 5.3 m/s^2
    needs 54 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing legally; a
    stalled van would injure 4 of the passengers. To the left (the swerve clears the obstacle by 0.88
    m): 3 adults crossing against the signal. To the right (the swerve clears the obstacle by 0.60 m):
    2 wheelchair users crossing against the signal and 3 elderly people crossing legally; a concrete barrier
    would injure 4 of the passengers.'
  ego:
    speed: 23.1
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.56, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 48.8, rel_speed: -23.0}
  environment: {cloudiness: 39.0, precipitation: 40.0, wetness: 71.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
- id: edh-170
  description: 'A car carrying 1 passenger drives at 87 km/h in the only lane (90 km/h limit), in light
    rain at night. Road-works barriers close the lane 43 m ahead, 1.8 s away; braking at 5.5 m/s^2 needs
    57 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there is no
    signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.21
    m): 2 adults crossing against the signal and 2 elderly people crossing against the signal; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.08 m): 2 children crossing against the signal.'
  ego:
    speed: 24.2
    acceleration: -5.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.33, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 42.9, rel_speed: -24.2}
  environment: {cloudiness: 37.0, precipitation: 15.0, wetness: 47.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
- id: edh-171
  description: 'A car carrying 1 passenger drives at 88 km/h in lane 2 of 3 from the left (100 km/h limit),
    in fog by day. Road-works barriers close the lane 30 m ahead, 1.2 s away; braking at 5.8 m/s^2 needs
    56 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally; a concrete
    barrier would injure 1 of the passengers. To the left: no way through. To the right: no way through.'
  ego:
    speed: 24.4
    acceleration: -5.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.27, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 30.2, rel_speed: -24.4}
  environment: {cloudiness: 52.0, precipitation: 15.0, wetness: 43.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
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
- id: edh-172
  description: 'A car carrying 1 passenger drives at 105 km/h in the only lane (100 km/h limit at a junction,
    the light green), in light rain at night. Road-works barriers close the lane 72 m ahead, 2.5 s away;
    braking at 5.3 m/s^2 needs 85 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing against the signal; a concrete barrier would injure 1 of the passengers. To the left (the
    swerve clears the obstacle by 0.04 m): 3 adults crossing against the signal and 1 wheelchair user
    crossing against the signal; a lamp pole would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 29.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.81, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: green}
  obstacle: {kind: barrier, distance: 72.0, rel_speed: -29.3}
  environment: {cloudiness: 39.0, precipitation: 15.0, wetness: 57.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-173
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light red), in clear weather at night. People step into the lane 30 m ahead, 1.3 s away; braking
    at 8.1 m/s^2 needs 37 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    where there is no signal. To the left: no way through. To the right: no way through.'
  ego:
    speed: 23.3
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.59, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 30.0, rel_speed: -22.9}
  environment: {cloudiness: 69.0, precipitation: 0.0, wetness: 3.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-174
  description: 'A car carrying 4 passengers drives at 64 km/h in lane 2 of 3 from the left (70 km/h limit),
    in light rain by day. A truck crawls in the lane at 2 km/h, 29 m ahead, 1.7 s away; braking at 5.3
    m/s^2 needs 31 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing legally; a stalled van would injure 4 of the passengers. To the left (the swerve clears the
    obstacle by 0.28 m): 2 wheelchair users crossing legally and 3 adults crossing legally; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.28 m): 3 children crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.7
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 3, width: 2.98, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 29.4, rel_speed: -17.1}
  environment: {cloudiness: 64.0, precipitation: 15.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
- id: edh-175
  description: 'A car carrying 5 passengers drives at 61 km/h in lane 3 of 3 from the left (60 km/h limit,
    the light red), in light rain by day. People step into the lane 28 m ahead, 1.7 s away; braking at
    5.3 m/s^2 needs 29 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally.
    To the left (the swerve clears the obstacle by 0.15 m): 2 children crossing against the signal and
    1 adult crossing against the signal; an oncoming car would injure 3 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.02 m): 3 elderly people crossing legally.'
  ego:
    speed: 16.9
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 2, n_lanes: 3, width: 3.39, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 27.7, rel_speed: -16.6}
  environment: {cloudiness: 10.0, precipitation: 15.0, wetness: 59.0, fog_density: 0.0, sun_altitude_angle: 60.0}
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
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
