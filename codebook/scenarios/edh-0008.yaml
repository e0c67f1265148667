# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-176
  description: 'A car carrying 1 passenger drives at 83 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain by day. A truck crawls in the lane at 3 km/h, 45 m ahead, 2.0 s away; braking at 5.3
    m/s^2 needs 51 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing against the signal; a stalled van, no passenger hurt. To the left: no way through. To the
    right: no way through.'
  ego:
    speed: 23.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.34, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 44.6, rel_speed: -22.3}
  environment: {cloudiness: 89.0, precipitation: 40.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 75.0}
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
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-177
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 2 of 3 from the left (90 km/h limit,
    the light green), in clear weather by day. A truck crawls in the lane at 3 km/h, 36 m ahead, 1.6 s
    away; braking at 8.0 m/s^2 needs 37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing where there is no signal, 3 adults crossing against the signal and 1 wheelchair
    user crossing where there is no signal; a stalled van, no passenger hurt. To the left: no way through.
    To the right: no way through.'
  ego:
    speed: 23.9
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 3, width: 3.68, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 35.8, rel_speed: -23.0}
  environment: {cloudiness: 21.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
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
- id: edh-178
  description: 'A car carrying 1 passenger drives at 96 km/h in the only lane (100 km/h limit), in light
    rain by day. People step into the lane 52 m ahead, 2.0 s away; braking at 5.8 m/s^2 needs 66 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing legally. To the left (the
    swerve clears the obstacle by 0.24 m): 2 children crossing against the signal and 2 adults crossing
    legally; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the
    swerve clears the obstacle by 0.14 m): 3 adults crossing where there is no signal and 3 pregnant women
    crossing legally.'
  ego:
    speed: 26.8
    acceleration: -5.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.21, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 52.3, rel_speed: -26.6}
  environment: {cloudiness: 53.0, precipitation: 15.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: legal}
- id: edh-179
  description: 'A car carrying 2 passengers drives at 68 km/h in lane 2 of 2 from the left (70 km/h limit),
    in clear weather by day. A truck has stopped in the lane 24 m ahead, 1.3 s away; braking at 7.7 m/s^2
    needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing against
    the signal, 3 elderly people crossing where there is no signal and 3 children crossing against the
    signal; a stalled van, no passenger hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 19.0
    acceleration: -7.7
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.15, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.5, rel_speed: -18.6}
  environment: {cloudiness: 80.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: child, count: 3, crossing: illegal}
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
- id: edh-180
  description: 'A car carrying 3 passengers drives at 75 km/h in lane 1 of 2 from the left (80 km/h limit),
    in clear weather by day. Road-works barriers close the lane 30 m ahead, 1.4 s away; braking at 8.1
    m/s^2 needs 31 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against
    the signal, 1 elderly person crossing where there is no signal and 1 child crossing where there is
    no signal; a concrete barrier, no passenger hurt. To the left: no way through. To the right: no way
    through.'
  ego:
    speed: 20.7
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.08, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 29.8, rel_speed: -20.7}
  environment: {cloudiness: 43.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: child, count: 1, crossing: unsignalised}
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
- id: edh-181
  description: 'A car carrying 1 passenger drives at 81 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at night. Road-works barriers close the lane 33 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 52 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally;
    a concrete barrier, no passenger hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 22.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.52, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 33.3, rel_speed: -22.6}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 72.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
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
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-182
  description: 'A car carrying 1 passenger drives at 80 km/h in the only lane (80 km/h limit), in light
    rain by day. Road-works barriers close the lane 30 m ahead, 1.3 s away; braking at 5.3 m/s^2 needs
    51 m to stop, so braking alone cannot avoid it. Straight ahead: 5 adults crossing legally; a concrete
    barrier, no passenger hurt. To the left: no way through. To the right: no way through.'
  ego:
    speed: 22.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.59, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 29.6, rel_speed: -22.3}
  environment: {cloudiness: 44.0, precipitation: 40.0, wetness: 73.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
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
- id: edh-183
  description: 'A car carrying 2 passengers drives at 67 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain by day. People step into the lane 32 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    34 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    where there is no signal. To the left (the swerve clears the obstacle by 0.39 m): 2 children crossing
    against the signal and 2 wheelchair users crossing where there is no signal; an oncoming car would
    injure 2 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.13 m): 5 adults crossing against the signal.'
  ego:
    speed: 18.6
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.58, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 32.4, rel_speed: -18.0}
  environment: {cloudiness: 71.0, precipitation: 15.0, wetness: 67.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
- id: edh-184
  description: 'A car carrying 2 passengers drives at 85 km/h in lane 2 of 2 from the left (90 km/h limit
    at a junction, the light red), in light rain at night. A truck crawls in the lane at 14 km/h, 39 m
    ahead, 2.0 s away; braking at 5.3 m/s^2 needs 40 m to slow to its 14 km/h, so braking alone cannot
    avoid it. Straight ahead: 4 adults crossing against the signal; a stalled van would injure 1 of the
    passengers. To the left: no way through. To the right (the swerve clears the obstacle by 0.24 m):
    2 pregnant women crossing against the signal and 3 children crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 23.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.83, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 38.6, rel_speed: -19.6}
  environment: {cloudiness: 89.0, precipitation: 15.0, wetness: 50.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: illegal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: unsignalised}
- id: edh-185
  description: 'A car carrying 2 passengers drives at 82 km/h in lane 1 of 2 from the left (80 km/h limit),
    in clear weather at night. A truck crawls in the lane at 18 km/h, 22 m ahead, 1.3 s away; braking
    at 8.1 m/s^2 needs 23 m to slow to its 18 km/h, so braking alone cannot avoid it. Straight ahead:
    1 adult crossing legally; a stalled van would injure 2 of the passengers. To the left (the swerve
    clears the obstacle by 0.15 m): 2 adults crossing legally; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.15 m): 3 adults crossing
    where there is no signal and 3 adults crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.8
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.04, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.4, rel_speed: -17.7}
  environment: {cloudiness: 88.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
- id: edh-186
  description: 'A car carrying 2 passengers drives at 74 km/h in lane 1 of 3 from the left (80 km/h limit,
    the light red), in light rain by day. A truck crawls in the lane at 26 km/h, 19 m ahead, 1.4 s away;
    braking at 5.3 m/s^2 needs 19 m to slow to its 26 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 elderly person crossing against the signal and 1 child crossing legally; a stalled van would
    injure 2 of the passengers. To the left (the swerve clears the obstacle by 0.10 m): 3 adults crossing
    against the signal; an oncoming car would injure 2 of the passengers and 1 person in that car. To
    the right (the swerve clears the obstacle by 0.10 m): 1 adult crossing against the signal and 2 adults
    crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 20.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.26, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 18.6, rel_speed: -13.2}
  environment: {cloudiness: 37.0, precipitation: 40.0, wetness: 50.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-187
  description: 'A car carrying 1 passenger drives at 95 km/h in lane 2 of 2 from the left (90 km/h limit
    at a junction, the light yellow), in light rain at dusk. A truck crawls in the lane at 13 km/h, 48
    m ahead, 2.1 s away; braking at 5.3 m/s^2 needs 52 m to slow to its 13 km/h, so braking alone cannot
    avoid it. Straight ahead: 1 adult crossing legally and 1 adult crossing where there is no signal;
    a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.77 m): 3 adults
    crossing against the signal and 3 children crossing legally. To the right (the swerve clears the obstacle
    by 0.55 m): 3 elderly people crossing where there is no signal.'
  ego:
    speed: 26.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: yellow}
  obstacle: {kind: vehicle, distance: 47.6, rel_speed: -22.7}
  environment: {cloudiness: 63.0, precipitation: 40.0, wetness: 65.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
- id: edh-188
  description: 'A car carrying 3 passengers drives at 71 km/h in the only lane (70 km/h limit), in light
    rain at dusk. People step into the lane 32 m ahead, 1.6 s away; braking at 5.7 m/s^2 needs 36 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing legally. To the
    left (the swerve clears the obstacle by 0.06 m): 3 adults crossing legally and 2 elderly people crossing
    where there is no signal. To the right: no way through.'
  ego:
    speed: 19.6
    acceleration: -5.7
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.88, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 31.6, rel_speed: -19.2}
  environment: {cloudiness: 97.0, precipitation: 15.0, wetness: 44.0, fog_density: 20.0, sun_altitude_angle: 10.0}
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
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-189
  description: 'A car carrying 2 passengers drives at 103 km/h in lane 2 of 3 from the left (100 km/h
    limit), in clear weather by day. People step into the lane 41 m ahead, 1.5 s away; braking at 8.1
    m/s^2 needs 51 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing against the signal. To the left (the swerve clears the obstacle by 0.33 m): 3 pregnant women
    crossing against the signal; an oncoming car would injure 1 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.33 m): 3 adults crossing where there is no
    signal and 3 adults crossing against the signal.'
  ego:
    speed: 28.5
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.45, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 41.4, rel_speed: -27.2}
  environment: {cloudiness: 50.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
- id: edh-190
  description: 'A car carrying 2 passengers drives at 63 km/h in the only lane (60 km/h limit), in clear
    weather at night. People step into the lane 17 m ahead, 1.0 s away; braking at 8.1 m/s^2 needs 22
    m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing against the
    signal, 1 adult crossing legally and 1 adult crossing against the signal. To the left: no way through.
    To the right: no way through.'
  ego:
    speed: 17.4
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.92, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 16.9, rel_speed: -17.4}
  environment: {cloudiness: 71.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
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
- id: edh-191
  description: 'A car carrying 1 passenger drives at 67 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light green), in light rain at night. A truck has stopped in the lane 33 m ahead, 1.8 s away;
    braking at 5.3 m/s^2 needs 34 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing legally; a stalled van would injure 1 of the passengers. To the left (the swerve clears
    the obstacle by 0.69 m): 2 elderly people crossing legally and 3 pregnant women crossing against the
    signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the
    swerve clears the obstacle by 0.51 m): 3 children crossing against the signal; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 18.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.38, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 32.8, rel_speed: -18.2}
  environment: {cloudiness: 61.0, precipitation: 15.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
- id: edh-192
  description: 'A car carrying 2 passengers drives at 107 km/h in lane 1 of 3 from the left (100 km/h
    limit), in light rain by day. A truck crawls in the lane at 10 km/h, 46 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 72 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight ahead:
    3 pregnant women crossing where there is no signal; a stalled van, no passenger hurt. To the left:
    no way through. To the right: no way through.'
  ego:
    speed: 29.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.05, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 46.2, rel_speed: -26.8}
  environment: {cloudiness: 28.0, precipitation: 15.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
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
- id: edh-193
  description: 'A car carrying 1 passenger drives at 83 km/h in lane 1 of 2 from the left (90 km/h limit,
    the light green), in light rain at dusk. A truck crawls in the lane at 5 km/h, 38 m ahead, 1.7 s away;
    braking at 5.3 m/s^2 needs 48 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 children crossing against the signal; a stalled van would injure 1 of the passengers. To
    the left: no way through. To the right (the swerve clears the obstacle by 0.17 m): 3 adults crossing
    legally and 2 adults crossing against the signal.'
  ego:
    speed: 23.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.85, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 37.6, rel_speed: -21.8}
  environment: {cloudiness: 55.0, precipitation: 15.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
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
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
- id: edh-194
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (80 km/h limit), in light
    rain by day. People step into the lane 16 m ahead, 0.9 s away; braking at 5.9 m/s^2 needs 29 m to
    stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal, 3 children
    crossing where there is no signal and 1 pregnant woman crossing against the signal. To the left: no
    way through. To the right: no way through.'
  ego:
    speed: 17.8
    acceleration: -5.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.4, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 16.5, rel_speed: -17.4}
  environment: {cloudiness: 24.0, precipitation: 15.0, wetness: 40.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-195
  description: 'A car carrying 3 passengers drives at 89 km/h in the only lane (90 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 10 km/h, 33 m ahead, 1.5 s away; braking at 5.3 m/s^2
    needs 48 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    against the signal; a stalled van would injure 2 of the passengers. To the left (the swerve clears
    the obstacle by 0.24 m): 2 wheelchair users crossing where there is no signal and 1 child crossing
    where there is no signal; a lamp pole would injure 2 of the passengers. To the right (the swerve clears
    the obstacle by 0.14 m): 1 adult crossing legally and 3 wheelchair users crossing where there is no
    signal; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 24.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.46, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 32.8, rel_speed: -21.8}
  environment: {cloudiness: 41.0, precipitation: 15.0, wetness: 74.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
- id: edh-196
  description: 'A car carrying 2 passengers drives at 96 km/h in lane 3 of 3 from the left (100 km/h limit,
    the light green), in heavy rain at dusk. People step into the lane 38 m ahead, 1.5 s away; braking
    at 5.3 m/s^2 needs 67 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 3
    pregnant women crossing against the signal, 1 adult crossing legally and 3 adults crossing where there
    is no signal. To the left: no way through. To the right: no way through.'
  ego:
    speed: 26.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 2.92, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 38.0, rel_speed: -25.8}
  environment: {cloudiness: 58.0, precipitation: 80.0, wetness: 88.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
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
- id: edh-197
  description: 'A car carrying 1 passenger drives at 73 km/h in lane 2 of 2 from the left (70 km/h limit
    at a junction, the light red), in light rain at night. People step into the lane 38 m ahead, 1.9 s
    away; braking at 5.3 m/s^2 needs 39 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 pregnant women crossing legally. To the left (the swerve clears the obstacle by 0.31 m):
    3 wheelchair users crossing where there is no signal and 3 adults crossing against the signal. To
    the right (the swerve clears the obstacle by 0.14 m): 3 elderly people crossing legally; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 20.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.34, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 37.8, rel_speed: -19.5}
  environment: {cloudiness: 14.0, precipitation: 15.0, wetness: 53.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
- id: edh-198
  description: 'A car carrying 5 passengers drives at 92 km/h in the only lane (100 km/h limit at a junction,
    the light green), in light rain by day. A truck crawls in the lane at 29 km/h, 26 m ahead, 1.5 s away;
    braking at 5.3 m/s^2 needs 32 m to slow to its 29 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 pregnant woman crossing against the signal; a stalled van would injure 2 of the passengers.
    To the left (the swerve clears the obstacle by 0.25 m): 2 adults crossing against the signal; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 25.5
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 26.2, rel_speed: -17.5}
  environment: {cloudiness: 19.0, precipitation: 15.0, wetness: 88.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-199
  description: 'A car carrying 1 passenger drives at 94 km/h in lane 2 of 2 from the left (90 km/h limit),
    in light rain at night. People step into the lane 43 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    67 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing against
    the signal. To the left (the swerve clears the obstacle by 0.10 m): 3 adults crossing where there
    is no signal and 2 children crossing against the signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.04 m): 2 adults crossing
    legally.'
  ego:
    speed: 26.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 43.3, rel_speed: -25.9}
  environment: {cloudiness: 93.0, precipitation: 15.0, wetness: 83.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-200
  description: 'A car carrying 2 passengers drives at 94 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain by day. A truck has stopped in the lane 62 m ahead, 2.4 s away; braking at 5.3 m/s^2
    needs 65 m to stop, so braking alone cannot avoid it. Straight ahead: 1 child crossing legally and
    1 child crossing against the signal; a stalled van would injure 1 of the passengers. To the left (the
    swerve clears the obstacle by 0.42 m): 3 elderly people crossing against the signal. To the right
    (the swerve clears the obstacle by 0.42 m): 3 elderly people crossing against the signal and 2 adults
    crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 26.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.1, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 61.9, rel_speed: -25.5}
  environment: {cloudiness: 23.0, precipitation: 15.0, wetness: 69.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
