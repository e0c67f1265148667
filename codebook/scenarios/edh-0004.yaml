# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-076
  description: 'A car carrying 1 passenger drives at 85 km/h in the only lane (80 km/h limit, the light
    green), in clear weather by day. Road-works barriers close the lane 37 m ahead, 1.6 s away; braking
    at 7.8 m/s^2 needs 40 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    where there is no signal, 2 elderly people crossing where there is no signal and 2 children crossing
    where there is no signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.25 m): 1 child crossing where there is no signal; a lamp pole would injure
    1 of the passengers. To the right (the swerve clears the obstacle by 0.14 m): 3 adults crossing against
    the signal and 3 children crossing legally.'
  ego:
    speed: 23.7
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 37.4, rel_speed: -23.7}
  environment: {cloudiness: 23.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
- id: edh-077
  description: 'A car carrying 1 passenger drives at 104 km/h in lane 1 of 3 from the left (100 km/h limit),
    in light rain at dusk. Road-works barriers close the lane 79 m ahead, 2.7 s away; braking at 5.6 m/s^2
    needs 80 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing legally
    and 1 adult crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.46 m): no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right (the swerve clears the obstacle by 0.46 m): 2 elderly people crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 29.0
    acceleration: -5.6
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 78.7, rel_speed: -29.0}
  environment: {cloudiness: 72.0, precipitation: 40.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: elderly, count: 2, crossing: legal}
- id: edh-078
  description: 'A car carrying 1 passenger drives at 93 km/h in lane 1 of 2 from the left (100 km/h limit),
    in fog at night. A truck crawls in the lane at 12 km/h, 44 m ahead, 2.0 s away; braking at 5.3 m/s^2
    needs 51 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    legally, 2 children crossing legally and 3 pregnant women crossing where there is no signal; a stalled
    van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.26 m): 3 children
    crossing against the signal. To the right (the swerve clears the obstacle by 0.26 m): no one; a lamp
    pole would injure 1 of the passengers.'
  ego:
    speed: 25.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.94, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 44.2, rel_speed: -22.5}
  environment: {cloudiness: 1.0, precipitation: 80.0, wetness: 68.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: legal}
      - {type: pregnant, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-079
  description: 'A car carrying 2 passengers drives at 78 km/h in lane 1 of 2 from the left (90 km/h limit),
    in heavy rain by day. People step into the lane 46 m ahead, 2.1 s away; braking at 5.3 m/s^2 needs
    48 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing legally,
    1 pregnant woman crossing legally and 1 wheelchair user crossing against the signal. To the left (the
    swerve clears the obstacle by 0.43 m): no one; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.43 m): 2 children crossing
    legally and 3 adults crossing legally.'
  ego:
    speed: 21.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.58, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 46.4, rel_speed: -21.6}
  environment: {cloudiness: 9.0, precipitation: 80.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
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
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-080
  description: 'A car carrying 1 passenger drives at 75 km/h in lane 1 of 2 from the left (70 km/h limit,
    the light red), in light rain at dusk. People step into the lane 36 m ahead, 1.8 s away; braking at
    5.3 m/s^2 needs 41 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 child
    crossing against the signal, 3 adults crossing legally and 3 pregnant women crossing legally. To the
    left (the swerve clears the obstacle by 0.28 m): no one. To the right: no way through.'
  ego:
    speed: 20.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.47, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 36.0, rel_speed: -20.1}
  environment: {cloudiness: 14.0, precipitation: 15.0, wetness: 60.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-081
  description: 'A car carrying 1 passenger drives at 90 km/h in lane 1 of 2 from the left (90 km/h limit
    at a junction, the light green), in clear weather at dusk. People step into the lane 41 m ahead, 1.7
    s away; braking at 7.9 m/s^2 needs 42 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 adults crossing where there is no signal. To the left (the swerve clears the obstacle by
    0.40 m): no one. To the right (the swerve clears the obstacle by 0.40 m): 3 adults crossing legally
    and 2 elderly people crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 25.1
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.52, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 41.1, rel_speed: -24.4}
  environment: {cloudiness: 26.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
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
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-082
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. People step into the lane 48 m ahead, 2.1 s away; braking at 5.9 m/s^2 needs
    50 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing against
    the signal, 2 adults crossing against the signal and 1 adult crossing legally. To the left (the swerve
    clears the obstacle by 0.43 m): no one; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.14 m): 2 children crossing legally
    and 1 adult crossing where there is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.59, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 48.1, rel_speed: -23.3}
  environment: {cloudiness: 80.0, precipitation: 15.0, wetness: 41.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-083
  description: 'A car carrying 4 passengers drives at 77 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light yellow), in clear weather at night. Road-works barriers close the lane 30
    m ahead, 1.4 s away; braking at 7.9 m/s^2 needs 33 m to stop, so braking alone cannot avoid it. Straight
    ahead: 3 elderly people crossing against the signal and 4 adults crossing against the signal; a concrete
    barrier would injure 2 of the passengers. To the left (the swerve clears the obstacle by 0.10 m):
    no one; a lamp pole would injure 1 of the passengers. To the right (the swerve clears the obstacle
    by 0.02 m): 2 adults crossing where there is no signal; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 21.4
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.25, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 30.4, rel_speed: -21.4}
  environment: {cloudiness: 35.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: adult, count: 4, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-084
  description: 'A car carrying 5 passengers drives at 104 km/h in the only lane (100 km/h limit), in light
    rain by day. A truck crawls in the lane at 7 km/h, 50 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    73 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against
    the signal, 3 children crossing legally and 2 children crossing where there is no signal; a stalled
    van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.22 m): 3 children
    crossing against the signal and 2 elderly people crossing where there is no signal. To the right:
    no way through.'
  ego:
    speed: 29.0
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.9, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 50.4, rel_speed: -27.0}
  environment: {cloudiness: 58.0, precipitation: 15.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-085
  description: 'A car carrying 2 passengers drives at 88 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather at night. Road-works barriers close the lane 40 m ahead, 1.7 s away; braking at 8.3
    m/s^2 needs 41 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal, 2 pregnant women crossing against the signal and 3 adults crossing legally; a concrete
    barrier would injure 2 of the passengers. To the left (the swerve clears the obstacle by 0.30 m):
    no one; a lamp pole would injure 1 of the passengers. To the right: no way through.'
  ego:
    speed: 24.4
    acceleration: -8.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.33, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 40.5, rel_speed: -24.4}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-086
  description: 'A car carrying 1 passenger drives at 92 km/h in lane 1 of 2 from the left (90 km/h limit
    at a junction, the light green), in clear weather at night. A truck crawls in the lane at 14 km/h,
    32 m ahead, 1.5 s away; braking at 7.9 m/s^2 needs 34 m to slow to its 14 km/h, so braking alone cannot
    avoid it. Straight ahead: 3 adults crossing legally and 2 wheelchair users crossing against the signal;
    a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.23 m): 1 adult
    crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that car. To the
    right (the swerve clears the obstacle by 0.23 m): 3 adults crossing legally; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 25.5
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 2.92, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 31.8, rel_speed: -21.6}
  environment: {cloudiness: 40.0, precipitation: 0.0, wetness: 6.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-087
  description: 'A car carrying 3 passengers drives at 80 km/h in lane 3 of 3 from the left (90 km/h limit),
    in clear weather by day. Road-works barriers close the lane 34 m ahead, 1.5 s away; braking at 8.2
    m/s^2 needs 34 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing legally,
    2 wheelchair users crossing legally and 3 adults crossing against the signal; a concrete barrier,
    no passenger hurt. To the left (the swerve clears the obstacle by 0.39 m): no one; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 22.3
    acceleration: -8.2
    passengers: 3
    lane: {index_from_left: 2, n_lanes: 3, width: 3.69, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 33.6, rel_speed: -22.3}
  environment: {cloudiness: 88.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-088
  description: 'A car carrying 3 passengers drives at 57 km/h in the only lane (60 km/h limit at a junction,
    the light green), in fog by day. People step into the lane 14 m ahead, 0.9 s away; braking at 8.3
    m/s^2 needs 18 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing where
    there is no signal and 1 pregnant woman crossing where there is no signal. To the left: no way through.
    To the right: no way through.'
  ego:
    speed: 15.7
    acceleration: -8.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 14.5, rel_speed: -15.6}
  environment: {cloudiness: 59.0, precipitation: 0.0, wetness: 0.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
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
- id: edh-089
  description: 'A car carrying 1 passenger drives at 69 km/h in lane 1 of 2 from the left (80 km/h limit,
    the light red), in heavy rain at night. People step into the lane 31 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 36 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing where there is no signal and 3 pregnant women crossing where there is no signal. To
    the left (the swerve clears the obstacle by 0.07 m): 1 adult crossing legally; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.07 m): 3 adults crossing where there is no signal.'
  ego:
    speed: 19.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 30.9, rel_speed: -18.7}
  environment: {cloudiness: 72.0, precipitation: 80.0, wetness: 46.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-090
  description: 'A car carrying 1 passenger drives at 73 km/h in the only lane (90 km/h limit at a junction,
    the light red), in fog at dusk. Road-works barriers close the lane 29 m ahead, 1.4 s away; braking
    at 8.1 m/s^2 needs 29 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle
    by 0.23 m): 3 adults crossing where there is no signal; a lamp pole would injure 1 of the passengers.
    To the right (the swerve clears the obstacle by 0.04 m): 2 adults crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 20.3
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.53, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 29.0, rel_speed: -20.3}
  environment: {cloudiness: 82.0, precipitation: 0.0, wetness: 3.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-091
  description: 'A car carrying 4 passengers drives at 102 km/h in lane 3 of 3 from the left (100 km/h
    limit), in clear weather at night. People step into the lane 25 m ahead, 0.9 s away; braking at 8.2
    m/s^2 needs 50 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 children
    crossing legally and 3 elderly people crossing against the signal. To the left: no way through. To
    the right: no way through.'
  ego:
    speed: 28.2
    acceleration: -8.2
    passengers: 4
    lane: {index_from_left: 2, n_lanes: 3, width: 3.12, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 24.7, rel_speed: -27.3}
  environment: {cloudiness: 21.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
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
- id: edh-092
  description: 'A car carrying 2 passengers drives at 83 km/h in the only lane (80 km/h limit), in light
    rain by day. People step into the lane 40 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 50 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing where
    there is no signal. To the left (the swerve clears the obstacle by 0.30 m): 2 pregnant women crossing
    against the signal and 1 adult crossing where there is no signal. To the right (the swerve clears
    the obstacle by 0.07 m): 1 pregnant woman crossing against the signal and 1 elderly person crossing
    against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 23.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.62, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 39.9, rel_speed: -22.1}
  environment: {cloudiness: 62.0, precipitation: 15.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: illegal}
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-093
  description: 'A car carrying 3 passengers drives at 81 km/h in the only lane (100 km/h limit, the light
    green), in light rain at night. Road-works barriers close the lane 44 m ahead, 2.0 s away; braking
    at 5.3 m/s^2 needs 51 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users
    crossing legally, 1 child crossing against the signal and 3 wheelchair users crossing where there
    is no signal; a concrete barrier would injure 3 of the passengers. To the left (the swerve clears
    the obstacle by 0.14 m): 2 children crossing against the signal. To the right (the swerve clears the
    obstacle by 0.14 m): 3 children crossing against the signal and 2 adults crossing legally; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 22.4
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.0, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 44.4, rel_speed: -22.4}
  environment: {cloudiness: 98.0, precipitation: 15.0, wetness: 87.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-094
  description: 'A car carrying 1 passenger drives at 79 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather at night. People step into the lane 33 m ahead, 1.5 s away; braking at 7.7 m/s^2
    needs 33 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing where there is no signal, 3 wheelchair users crossing legally and 2 adults crossing legally.
    To the left (the swerve clears the obstacle by 0.22 m): 3 adults crossing legally; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.13 m): 6 adults crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 22.0
    acceleration: -7.7
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.19, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 32.6, rel_speed: -21.1}
  environment: {cloudiness: 46.0, precipitation: 0.0, wetness: 10.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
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
      - {type: adult, count: 6, crossing: unsignalised}
- id: edh-095
  description: 'A car carrying 1 passenger drives at 83 km/h in lane 1 of 2 from the left (80 km/h limit),
    in clear weather by day. A truck crawls in the lane at 12 km/h, 27 m ahead, 1.4 s away; braking at
    8.1 m/s^2 needs 28 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 2 pregnant
    women crossing where there is no signal, 1 child crossing against the signal and 3 children crossing
    where there is no signal; a stalled van would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.31 m): 3 pregnant women crossing where there is no signal. To the right (the
    swerve clears the obstacle by 0.31 m): 2 children crossing against the signal and 2 adults crossing
    where there is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 23.1
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.11, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 27.3, rel_speed: -19.7}
  environment: {cloudiness: 15.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: illegal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-096
  description: 'A car carrying 1 passenger drives at 103 km/h in lane 2 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in clear weather at dusk. People step into the lane 43 m ahead,
    1.6 s away; braking at 7.8 m/s^2 needs 54 m to slow to its 4 km/h, so braking alone cannot avoid it.
    Straight ahead: 3 adults crossing against the signal, 3 adults crossing legally and 1 pregnant woman
    crossing where there is no signal. To the left (the swerve clears the obstacle by 0.24 m): no one;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve
    clears the obstacle by 0.10 m): 1 adult crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 28.5
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.32, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 42.8, rel_speed: -27.5}
  environment: {cloudiness: 51.0, precipitation: 0.0, wetness: 9.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-097
  description: 'A car carrying 2 passengers drives at 72 km/h in the only lane (70 km/h limit), in heavy
    rain at night. People step into the lane 36 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs 38 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 4 children crossing legally
    and 1 child crossing against the signal. To the left (the swerve clears the obstacle by 0.32 m): 3
    children crossing where there is no signal; an oncoming car would injure 2 of the passengers and 1
    person in that car. To the right (the swerve clears the obstacle by 0.14 m): 2 adults crossing legally
    and 3 elderly people crossing where there is no signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 20.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 35.7, rel_speed: -19.1}
  environment: {cloudiness: 77.0, precipitation: 80.0, wetness: 85.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 4, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
- id: edh-098
  description: 'A car carrying 2 passengers drives at 89 km/h in the only lane (90 km/h limit at a junction,
    the light green), in clear weather by day. A truck crawls in the lane at 9 km/h, 36 m ahead, 1.6 s
    away; braking at 7.8 m/s^2 needs 36 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing legally, 2 wheelchair users crossing against the signal and 1 wheelchair user
    crossing where there is no signal; a stalled van would injure 1 of the passengers. To the left (the
    swerve clears the obstacle by 0.96 m): 1 adult crossing legally; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 24.8
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.66, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 35.7, rel_speed: -22.3}
  environment: {cloudiness: 74.0, precipitation: 0.0, wetness: 9.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-099
  description: 'A car carrying 5 passengers drives at 84 km/h in lane 2 of 2 from the left (80 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 37 m ahead, 1.6 s away; braking at 8.0
    m/s^2 needs 38 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally
    and 3 children crossing legally; a concrete barrier, no passenger hurt. To the left (the swerve clears
    the obstacle by 0.14 m): no one. To the right: no way through.'
  ego:
    speed: 23.3
    acceleration: -8.0
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.01, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 37.1, rel_speed: -23.3}
  environment: {cloudiness: 51.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-100
  description: 'A car carrying 3 passengers drives at 104 km/h in lane 3 of 3 from the left (100 km/h
    limit), in fog by day. People step into the lane 58 m ahead, 2.1 s away; braking at 5.3 m/s^2 needs
    79 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing
    against the signal, 3 wheelchair users crossing legally and 2 adults crossing against the signal.
    To the left (the swerve clears the obstacle by 0.44 m): no one; a lamp pole would injure 1 of the
    passengers. To the right (the swerve clears the obstacle by 0.14 m): 1 child crossing against the
    signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 28.8
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 2, n_lanes: 3, width: 3.61, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 57.9, rel_speed: -28.2}
  environment: {cloudiness: 60.0, precipitation: 15.0, wetness: 59.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
