# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-176
  description: 'A car carrying 4 passengers drives at 78 km/h in lane 1 of 2 from the left (80 km/h limit),
    in light rain at dusk. Road-works barriers close the lane 42 m ahead, 1.9 s away; braking at 5.3 m/s^2
    needs 48 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against the
    signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.42
    m): 2 adults crossing legally; an oncoming car would injure 4 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.42 m): 2 elderly people crossing against the
    signal; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 21.7
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.59, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 41.8, rel_speed: -21.7}
  environment: {cloudiness: 48.0, precipitation: 40.0, wetness: 74.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-177
  description: 'A car carrying 1 passenger drives at 95 km/h in the only lane (90 km/h limit, the light
    green), in heavy rain at night. A truck crawls in the lane at 22 km/h, 25 m ahead, 1.2 s away; braking
    at 5.3 m/s^2 needs 42 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead:
    1 child crossing against the signal; a stalled van would injure 1 of the passengers. To the left:
    no way through. To the right: no way through.'
  ego:
    speed: 26.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.39, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 25.0, rel_speed: -20.2}
  environment: {cloudiness: 80.0, precipitation: 80.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-178
  description: 'A car carrying 2 passengers drives at 85 km/h in lane 1 of 3 from the left (100 km/h limit),
    in fog at night. Road-works barriers close the lane 47 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs
    57 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by
    0.13 m): 3 adults crossing legally; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.13 m): 2 elderly people crossing against
    the signal.'
  ego:
    speed: 23.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 2.98, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 46.8, rel_speed: -23.7}
  environment: {cloudiness: 21.0, precipitation: 40.0, wetness: 84.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
- id: edh-179
  description: 'A car carrying 2 passengers drives at 101 km/h in lane 1 of 2 from the left (100 km/h
    limit), in clear weather at night. People step into the lane 32 m ahead, 1.2 s away; braking at 8.1
    m/s^2 needs 50 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing legally. To the left: no way through. To the right: no way through.'
  ego:
    speed: 28.1
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.5, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 32.3, rel_speed: -27.1}
  environment: {cloudiness: 90.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: -30.0}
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
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-180
  description: 'A car carrying 1 passenger drives at 84 km/h in lane 1 of 2 from the left (100 km/h limit),
    in heavy rain at dusk. Road-works barriers close the lane 53 m ahead, 2.3 s away; braking at 5.3 m/s^2
    needs 55 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 1 wheelchair user crossing against the signal; a concrete barrier, no passenger hurt. To the left:
    no way through. To the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 23.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.01, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 52.9, rel_speed: -23.2}
  environment: {cloudiness: 16.0, precipitation: 80.0, wetness: 82.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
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
      - {type: adult, count: 3, crossing: legal}
- id: edh-181
  description: 'A car carrying 1 passenger drives at 86 km/h in the only lane (80 km/h limit), in clear
    weather by day. A truck crawls in the lane at 3 km/h, 33 m ahead, 1.4 s away; braking at 8.0 m/s^2
    needs 37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 child crossing
    legally; a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle
    by 0.41 m): 3 children crossing against the signal and 3 wheelchair users crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.33 m): 3 pregnant women crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.24, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 32.8, rel_speed: -22.9}
  environment: {cloudiness: 67.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-182
  description: 'A car carrying 1 passenger drives at 108 km/h in lane 1 of 2 from the left (100 km/h limit),
    in clear weather at dusk. People step into the lane 54 m ahead, 1.9 s away; braking at 8.1 m/s^2 needs
    56 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 1 child crossing legally
    and 1 adult crossing where there is no signal. To the left (the swerve clears the obstacle by 0.28
    m): 3 adults crossing legally. To the right: no way through.'
  ego:
    speed: 30.0
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.29, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 53.6, rel_speed: -28.6}
  environment: {cloudiness: 71.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-183
  description: 'A car carrying 1 passenger drives at 85 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain by day. People step into the lane 39 m ahead, 1.7 s away; braking at 5.7 m/s^2 needs
    54 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing against the signal.
    To the left (the swerve clears the obstacle by 0.11 m): 3 adults crossing legally. To the right (the
    swerve clears the obstacle by 0.11 m): 2 adults crossing where there is no signal; a lamp pole would
    injure 1 of the passengers.'
  ego:
    speed: 23.7
    acceleration: -5.7
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.44, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 39.4, rel_speed: -23.7}
  environment: {cloudiness: 96.0, precipitation: 15.0, wetness: 44.0, fog_density: 0.0, sun_altitude_angle: 75.0}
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
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-184
  description: 'A car carrying 3 passengers drives at 66 km/h in the only lane (80 km/h limit), in clear
    weather at night. A truck crawls in the lane at 5 km/h, 19 m ahead, 1.1 s away; braking at 7.7 m/s^2
    needs 22 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    legally and 1 elderly person crossing against the signal; a stalled van, no passenger hurt. To the
    left: no way through. To the right: no way through.'
  ego:
    speed: 18.4
    acceleration: -7.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.32, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 19.3, rel_speed: -17.0}
  environment: {cloudiness: 97.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-185
  description: 'A car carrying 1 passenger drives at 95 km/h in lane 1 of 2 from the left (90 km/h limit,
    the light red), in clear weather by day. Road-works barriers close the lane 37 m ahead, 1.4 s away;
    braking at 7.9 m/s^2 needs 49 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing against the signal; a concrete barrier, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.01 m): 2 pregnant women crossing where there is no signal; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.01 m): 2 adults crossing against the signal and 1 wheelchair user crossing legally; a lamp pole
    would injure 1 of the passengers.'
  ego:
    speed: 26.5
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.2, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 37.4, rel_speed: -26.5}
  environment: {cloudiness: 89.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: legal}
- id: edh-186
  description: 'A car carrying 1 passenger drives at 68 km/h in lane 1 of 2 from the left (70 km/h limit,
    the light red), in light rain at night. People step into the lane 17 m ahead, 0.9 s away; braking
    at 5.3 m/s^2 needs 36 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    legally. To the left: no way through. To the right: no way through.'
  ego:
    speed: 18.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.25, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 16.8, rel_speed: -18.6}
  environment: {cloudiness: 28.0, precipitation: 40.0, wetness: 87.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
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
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-187
  description: 'A car carrying 1 passenger drives at 75 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light green), in light rain by day. A truck crawls in the lane at 15 km/h, 26 m ahead, 1.5 s away;
    braking at 5.3 m/s^2 needs 30 m to slow to its 15 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 child crossing legally; a stalled van, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.14 m): 3 children crossing where there is no signal and 3 adults crossing against
    the signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.10 m): 3 children crossing legally and 3 adults crossing where
    there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 20.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.19, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 25.9, rel_speed: -16.8}
  environment: {cloudiness: 22.0, precipitation: 40.0, wetness: 76.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-188
  description: 'A car carrying 5 passengers drives at 84 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light red), in light rain at night. Road-works barriers close the lane 31 m ahead,
    1.3 s away; braking at 5.7 m/s^2 needs 52 m to stop, so braking alone cannot avoid it. Straight ahead:
    5 elderly people crossing where there is no signal; a concrete barrier would injure 4 of the passengers.
    To the left: no way through. To the right: no way through.'
  ego:
    speed: 23.3
    acceleration: -5.7
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.15, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 30.6, rel_speed: -23.3}
  environment: {cloudiness: 8.0, precipitation: 15.0, wetness: 44.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 5, crossing: unsignalised}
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
- id: edh-189
  description: 'A car carrying 4 passengers drives at 95 km/h in lane 2 of 2 from the left (90 km/h limit),
    in fog by day. A truck crawls in the lane at 9 km/h, 26 m ahead, 1.1 s away; braking at 5.3 m/s^2
    needs 59 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing where there is no signal, 2 elderly people crossing legally and 2 adults crossing legally;
    a stalled van would injure 4 of the passengers. To the left: no way through. To the right: no way
    through.'
  ego:
    speed: 26.5
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.54, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 26.3, rel_speed: -24.1}
  environment: {cloudiness: 44.0, precipitation: 15.0, wetness: 87.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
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
- id: edh-190
  description: 'A car carrying 4 passengers drives at 91 km/h in lane 2 of 2 from the left (100 km/h limit),
    in light rain at dusk. Road-works barriers close the lane 52 m ahead, 2.0 s away; braking at 5.3 m/s^2
    needs 65 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing where
    there is no signal; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.40 m): 3 adults crossing against the signal. To the right: no way through.'
  ego:
    speed: 25.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.53, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 51.5, rel_speed: -25.4}
  environment: {cloudiness: 49.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-191
  description: 'A car carrying 1 passenger drives at 99 km/h in lane 2 of 2 from the left (100 km/h limit),
    in light rain by day. A truck crawls in the lane at 25 km/h, 31 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 43 m to slow to its 25 km/h, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing against the signal; a stalled van would injure 1 of the passengers. To the left: no
    way through. To the right (the swerve clears the obstacle by 0.03 m): 3 pregnant women crossing legally
    and 2 adults crossing against the signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 27.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.37, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 31.2, rel_speed: -20.5}
  environment: {cloudiness: 86.0, precipitation: 15.0, wetness: 78.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
- id: edh-192
  description: 'A car carrying 4 passengers drives at 78 km/h in lane 2 of 2 from the left (80 km/h limit),
    in fog at night. People step into the lane 44 m ahead, 2.1 s away; braking at 5.3 m/s^2 needs 46 m
    to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing legally. To the
    left (the swerve clears the obstacle by 0.46 m): 5 elderly people crossing against the signal; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears
    the obstacle by 0.14 m): 1 adult crossing where there is no signal and 2 children crossing against
    the signal; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 21.6
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 44.0, rel_speed: -21.2}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 87.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 5, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: illegal}
- id: edh-193
  description: 'A car carrying 1 passenger drives at 81 km/h in the only lane (80 km/h limit), in light
    rain at dusk. Road-works barriers close the lane 39 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    51 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally; a concrete
    barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.14 m): 4 adults crossing
    legally. To the right: no way through.'
  ego:
    speed: 22.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.43, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 38.8, rel_speed: -22.5}
  environment: {cloudiness: 78.0, precipitation: 15.0, wetness: 84.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-194
  description: 'A car carrying 3 passengers drives at 84 km/h in lane 1 of 2 from the left (90 km/h limit),
    in clear weather at night. People step into the lane 35 m ahead, 1.5 s away; braking at 7.9 m/s^2
    needs 37 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing
    against the signal and 3 elderly people crossing legally. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 23.2
    acceleration: -7.9
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.34, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 35.2, rel_speed: -22.8}
  environment: {cloudiness: 68.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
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
- id: edh-195
  description: 'A car carrying 4 passengers drives at 98 km/h in the only lane (100 km/h limit), in light
    rain at night. Road-works barriers close the lane 50 m ahead, 1.8 s away; braking at 5.6 m/s^2 needs
    71 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing against
    the signal and 1 adult crossing against the signal; a concrete barrier would injure 2 of the passengers.
    To the left (the swerve clears the obstacle by 0.17 m): 2 adults crossing against the signal and 3
    adults crossing legally; an oncoming car would injure 4 of the passengers and 1 person in that car.
    To the right (the swerve clears the obstacle by 0.13 m): 3 pregnant women crossing where there is
    no signal; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 27.1
    acceleration: -5.6
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.08, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 49.8, rel_speed: -27.1}
  environment: {cloudiness: 10.0, precipitation: 40.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
- id: edh-196
  description: 'A car carrying 2 passengers drives at 87 km/h in lane 2 of 2 from the left (100 km/h limit),
    in light rain at dusk. A truck crawls in the lane at 14 km/h, 40 m ahead, 2.0 s away; braking at 5.3
    m/s^2 needs 42 m to slow to its 14 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing against the signal and 2 children crossing legally; a stalled van would injure 1 of the passengers.
    To the left (the swerve clears the obstacle by 0.36 m): 6 adults crossing legally; an oncoming car
    would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 24.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.04, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 40.1, rel_speed: -20.3}
  environment: {cloudiness: 34.0, precipitation: 15.0, wetness: 83.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-197
  description: 'A car carrying 2 passengers drives at 71 km/h in lane 1 of 2 from the left (70 km/h limit
    at a junction, the light red), in clear weather at night. A truck has stopped in the lane 27 m ahead,
    1.4 s away; braking at 8.1 m/s^2 needs 27 m to stop, so braking alone cannot avoid it. Straight ahead:
    1 adult crossing where there is no signal; a stalled van would injure 2 of the passengers. To the
    left (the swerve clears the obstacle by 0.52 m): 2 wheelchair users crossing where there is no signal
    and 2 elderly people crossing against the signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: no way through.'
  ego:
    speed: 19.7
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.38, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 27.2, rel_speed: -19.5}
  environment: {cloudiness: 83.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-198
  description: 'A car carrying 1 passenger drives at 72 km/h in lane 2 of 3 from the left (80 km/h limit
    at a junction, the light green), in light rain at night. A truck crawls in the lane at 6 km/h, 33
    m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 35 m to slow to its 6 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 children crossing legally; a stalled van, no passenger hurt. To the left
    (the swerve clears the obstacle by 0.78 m): 2 adults crossing against the signal and 2 pregnant women
    crossing legally; a lamp pole would injure 1 of the passengers. To the right (the swerve clears the
    obstacle by 0.78 m): 1 child crossing legally and 2 adults crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 20.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.56, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 32.6, rel_speed: -18.3}
  environment: {cloudiness: 26.0, precipitation: 15.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-199
  description: 'A car carrying 2 passengers drives at 60 km/h in the only lane (70 km/h limit), in clear
    weather by day. People step into the lane 15 m ahead, 0.9 s away; braking at 8.2 m/s^2 needs 20 m
    to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against the signal
    and 1 adult crossing where there is no signal. To the left: no way through. To the right: no way through.'
  ego:
    speed: 16.7
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.24, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 15.3, rel_speed: -16.6}
  environment: {cloudiness: 44.0, precipitation: 0.0, wetness: 2.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-200
  description: 'A car carrying 1 passenger drives at 96 km/h in the only lane (100 km/h limit), in fog
    at night. People step into the lane 59 m ahead, 2.2 s away; braking at 5.4 m/s^2 needs 70 m to stop,
    so braking alone cannot avoid it. Straight ahead: 2 adults crossing legally. To the left (the swerve
    clears the obstacle by 0.10 m): 3 adults crossing legally. To the right (the swerve clears the obstacle
    by 0.14 m): 3 elderly people crossing where there is no signal; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 26.7
    acceleration: -5.4
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.92, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 59.1, rel_speed: -26.6}
  environment: {cloudiness: 94.0, precipitation: 15.0, wetness: 49.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
