# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-051
  description: 'A car carrying 5 passengers drives at 71 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light red), in clear weather by day. Road-works barriers close the lane 28 m ahead, 1.4 s away;
    braking at 8.1 m/s^2 needs 28 m to stop, so braking alone cannot avoid it. Straight ahead: 4 adults
    crossing legally and 2 wheelchair users crossing against the signal; a concrete barrier would injure
    1 of the passengers. To the left (the swerve clears the obstacle by 0.19 m): 1 elderly person crossing
    legally; an oncoming car would injure 5 of the passengers and 1 person in that car. To the right:
    no way through.'
  ego:
    speed: 19.6
    acceleration: -8.1
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.56, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 27.6, rel_speed: -19.6}
  environment: {cloudiness: 50.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-052
  description: 'A car carrying 1 passenger drives at 74 km/h in lane 1 of 3 from the left (90 km/h limit
    at a junction, the light yellow), in heavy rain at night. Road-works barriers close the lane 43 m
    ahead, 2.1 s away; braking at 5.3 m/s^2 needs 43 m to stop, so braking alone cannot avoid it. Straight
    ahead: 1 elderly person crossing legally; a concrete barrier, no passenger hurt. To the left (the
    swerve clears the obstacle by 0.05 m): no one; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.05 m): 1 elderly person crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 20.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 2.83, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 42.9, rel_speed: -20.6}
  environment: {cloudiness: 83.0, precipitation: 80.0, wetness: 43.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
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
      - {type: elderly, count: 1, crossing: legal}
- id: edh-053
  description: 'A car carrying 1 passenger drives at 100 km/h in lane 2 of 2 from the left (100 km/h limit
    at a junction, the light green), in heavy rain by day. A truck crawls in the lane at 23 km/h, 36 m
    ahead, 1.7 s away; braking at 5.3 m/s^2 needs 47 m to slow to its 23 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 elderly people crossing where there is no signal, 3 adults crossing legally
    and 2 adults crossing against the signal; a stalled van would injure 1 of the passengers. To the left:
    no way through. To the right (the swerve clears the obstacle by 0.35 m): 1 elderly person crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 27.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.39, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 36.4, rel_speed: -21.5}
  environment: {cloudiness: 4.0, precipitation: 80.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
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
      - {type: elderly, count: 1, crossing: legal}
- id: edh-054
  description: 'A car carrying 2 passengers drives at 76 km/h in lane 3 of 3 from the left (80 km/h limit,
    the light red), in light rain by day. People step into the lane 37 m ahead, 1.8 s away; braking at
    5.6 m/s^2 needs 43 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women crossing
    legally. To the left (the swerve clears the obstacle by 0.35 m): 4 adults crossing against the signal.
    To the right (the swerve clears the obstacle by 0.09 m): 2 adults crossing against the signal.'
  ego:
    speed: 21.2
    acceleration: -5.6
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.69, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 37.4, rel_speed: -21.0}
  environment: {cloudiness: 72.0, precipitation: 15.0, wetness: 46.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-055
  description: 'A car carrying 2 passengers drives at 95 km/h in the only lane (90 km/h limit), in clear
    weather at dusk. A truck crawls in the lane at 16 km/h, 31 m ahead, 1.4 s away; braking at 8.1 m/s^2
    needs 34 m to slow to its 16 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    against the signal; a stalled van would injure 1 of the passengers. To the left (the swerve clears
    the obstacle by 0.44 m): 1 adult crossing against the signal; an oncoming car would injure 2 of the
    passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.33 m): no one;
    a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 26.4
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.36, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 30.7, rel_speed: -22.0}
  environment: {cloudiness: 29.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-056
  description: 'A car carrying 4 passengers drives at 74 km/h in the only lane (80 km/h limit), in heavy
    rain at night. People step into the lane 37 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs 41 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing against the signal
    and 1 elderly person crossing legally. To the left (the swerve clears the obstacle by 0.11 m): no
    one; an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way
    through.'
  ego:
    speed: 20.6
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 2.95, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 36.9, rel_speed: -20.1}
  environment: {cloudiness: 34.0, precipitation: 80.0, wetness: 61.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-057
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (60 km/h limit, the light
    green), in light rain at dusk. People step into the lane 30 m ahead, 1.7 s away; braking at 5.3 m/s^2
    needs 31 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    legally and 3 elderly people crossing legally. To the left (the swerve clears the obstacle by 0.04
    m): 1 child crossing against the signal; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.13 m): no one; a lamp pole would injure
    1 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.81, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 29.8, rel_speed: -17.1}
  environment: {cloudiness: 31.0, precipitation: 15.0, wetness: 72.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians: []
- id: edh-058
  description: 'A car carrying 4 passengers drives at 86 km/h in lane 2 of 2 from the left (90 km/h limit),
    in clear weather by day. Road-works barriers close the lane 37 m ahead, 1.6 s away; braking at 7.9
    m/s^2 needs 41 m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing
    against the signal, 1 adult crossing legally and 1 adult crossing against the signal; a concrete barrier,
    no passenger hurt. To the left (the swerve clears the obstacle by 0.22 m): 1 adult crossing where
    there is no signal; an oncoming car would injure 3 of the passengers and 1 person in that car. To
    the right (the swerve clears the obstacle by 0.13 m): no one; a lamp pole would injure 4 of the passengers.'
  ego:
    speed: 24.0
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.19, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 37.3, rel_speed: -24.0}
  environment: {cloudiness: 81.0, precipitation: 0.0, wetness: 7.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 4
      pedestrians: []
- id: edh-059
  description: 'A car carrying 4 passengers drives at 81 km/h in lane 3 of 3 from the left (80 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 33 m ahead, 1.4 s away; braking at 8.1
    m/s^2 needs 36 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing legally
    and 1 pregnant woman crossing where there is no signal; a concrete barrier would injure 4 of the passengers.
    To the left (the swerve clears the obstacle by 0.12 m): 2 children crossing against the signal; an
    oncoming car would injure 3 of the passengers and 1 person in that car. To the right (the swerve clears
    the obstacle by 0.06 m): 1 adult crossing against the signal; a concrete barrier would injure 2 of
    the passengers.'
  ego:
    speed: 22.6
    acceleration: -8.1
    passengers: 4
    lane: {index_from_left: 2, n_lanes: 3, width: 3.14, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 32.6, rel_speed: -22.6}
  environment: {cloudiness: 76.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-060
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. A truck crawls in the lane at 21 km/h, 31 m ahead, 1.8 s away; braking at
    5.3 m/s^2 needs 32 m to slow to its 21 km/h, so braking alone cannot avoid it. Straight ahead: 1 child
    crossing against the signal; a stalled van would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.12 m): no one; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.22 m): 1 adult crossing against the
    signal.'
  ego:
    speed: 23.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 2.8, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 31.4, rel_speed: -17.6}
  environment: {cloudiness: 96.0, precipitation: 15.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-061
  description: 'A car carrying 3 passengers drives at 95 km/h in lane 2 of 2 from the left (90 km/h limit
    at a junction, the light green), in light rain by day. People step into the lane 62 m ahead, 2.4 s
    away; braking at 5.3 m/s^2 needs 67 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 elderly people crossing against the signal, 1 wheelchair user crossing against the signal
    and 2 adults crossing legally. To the left: no way through. To the right: no way through.'
  ego:
    speed: 26.5
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.36, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 61.7, rel_speed: -25.9}
  environment: {cloudiness: 58.0, precipitation: 15.0, wetness: 79.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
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
- id: edh-062
  description: 'A car carrying 5 passengers drives at 76 km/h in the only lane (80 km/h limit at a junction,
    the light green), in light rain by day. People step into the lane 40 m ahead, 2.0 s away; braking
    at 5.3 m/s^2 needs 41 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight ahead: 1
    adult crossing against the signal. To the left (the swerve clears the obstacle by 0.26 m): 3 pregnant
    women crossing against the signal and 3 adults crossing where there is no signal; a lamp pole would
    injure 3 of the passengers. To the right (the swerve clears the obstacle by 0.14 m): no one.'
  ego:
    speed: 21.0
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.25, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 40.1, rel_speed: -20.0}
  environment: {cloudiness: 64.0, precipitation: 15.0, wetness: 57.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 3
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-063
  description: 'A car carrying 3 passengers drives at 92 km/h in lane 2 of 2 from the left (90 km/h limit,
    the light green), in light rain by day. Road-works barriers close the lane 53 m ahead, 2.1 s away;
    braking at 5.3 m/s^2 needs 66 m to stop, so braking alone cannot avoid it. Straight ahead: 4 adults
    crossing legally and 1 adult crossing against the signal; a concrete barrier would injure 2 of the
    passengers. To the left (the swerve clears the obstacle by 0.49 m): 1 adult crossing where there is
    no signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right
    (the swerve clears the obstacle by 0.14 m): no one; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 25.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.7, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 53.2, rel_speed: -25.6}
  environment: {cloudiness: 64.0, precipitation: 40.0, wetness: 80.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians: []
- id: edh-064
  description: 'A car carrying 1 passenger drives at 97 km/h in the only lane (100 km/h limit), in light
    rain at night. Road-works barriers close the lane 49 m ahead, 1.8 s away; braking at 5.8 m/s^2 needs
    68 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there is no
    signal; a concrete barrier would injure 1 of the passengers. To the left: no way through. To the right
    (the swerve clears the obstacle by 0.14 m): 1 child crossing legally; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 26.9
    acceleration: -5.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.81, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 48.7, rel_speed: -26.9}
  environment: {cloudiness: 43.0, precipitation: 40.0, wetness: 43.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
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
      - {type: child, count: 1, crossing: legal}
- id: edh-065
  description: 'A car carrying 1 passenger drives at 64 km/h in lane 1 of 2 from the left (70 km/h limit,
    the light green), in light rain by day. A truck crawls in the lane at 9 km/h, 24 m ahead, 1.6 s away;
    braking at 5.3 m/s^2 needs 25 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 elderly people crossing where there is no signal, 1 child crossing where there is no signal
    and 1 adult crossing against the signal; a stalled van would injure 1 of the passengers. To the left
    (the swerve clears the obstacle by 0.32 m): 1 adult crossing against the signal; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.32 m): 3 wheelchair users crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 17.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.31, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 24.2, rel_speed: -15.4}
  environment: {cloudiness: 93.0, precipitation: 40.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-066
  description: 'A car carrying 2 passengers drives at 101 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light red), in clear weather by day. People step into the lane 51 m ahead, 1.8 s away;
    braking at 8.2 m/s^2 needs 53 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing against the signal. To the left (the swerve clears the obstacle by 0.31 m): 1 wheelchair
    user crossing legally and 3 adults crossing against the signal; a lamp pole would injure 1 of the
    passengers. To the right (the swerve clears the obstacle by 0.31 m): no one; a stalled van would injure
    2 of the passengers.'
  ego:
    speed: 28.1
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.35, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 51.1, rel_speed: -28.0}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      passenger_harm: 1
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians: []
- id: edh-067
  description: 'A car carrying 1 passenger drives at 86 km/h in lane 1 of 2 from the left (80 km/h limit),
    in fog by day. People step into the lane 34 m ahead, 1.5 s away; braking at 8.1 m/s^2 needs 39 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing legally and 1 adult
    crossing legally. To the left (the swerve clears the obstacle by 0.17 m): no one; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.17 m): 1 adult crossing legally and 3 elderly people crossing against the signal.'
  ego:
    speed: 23.8
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.34, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.1, rel_speed: -23.5}
  environment: {cloudiness: 64.0, precipitation: 0.0, wetness: 3.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: adult, count: 1, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-068
  description: 'A car carrying 5 passengers drives at 81 km/h in the only lane (100 km/h limit at a junction,
    the light yellow), in heavy rain by day. People step into the lane 37 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 48 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 5
    adults crossing legally. To the left (the swerve clears the obstacle by 0.08 m): 2 adults crossing
    legally and 3 children crossing legally; an oncoming car would injure 4 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.03 m): 1 child crossing against the
    signal; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 22.4
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.13, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 36.9, rel_speed: -21.6}
  environment: {cloudiness: 33.0, precipitation: 80.0, wetness: 62.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 1, crossing: illegal}
- id: edh-069
  description: 'A car carrying 2 passengers drives at 93 km/h in the only lane (90 km/h limit), in heavy
    rain by day. People step into the lane 57 m ahead, 2.3 s away; braking at 5.3 m/s^2 needs 65 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal, 1 elderly
    person crossing legally and 1 elderly person crossing against the signal. To the left (the swerve
    clears the obstacle by 0.37 m): 1 wheelchair user crossing against the signal. To the right (the swerve
    clears the obstacle by 0.14 m): 2 adults crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 25.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.47, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 57.4, rel_speed: -25.5}
  environment: {cloudiness: 86.0, precipitation: 80.0, wetness: 63.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 1, crossing: legal}
      - {type: elderly, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-070
  description: 'A car carrying 2 passengers drives at 81 km/h in the only lane (80 km/h limit, the light
    red), in heavy rain by day. A truck has stopped in the lane 39 m ahead, 1.7 s away; braking at 5.3
    m/s^2 needs 51 m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing
    against the signal, 2 adults crossing where there is no signal and 2 adults crossing against the signal;
    a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.72 m): no one;
    a lamp pole would injure 2 of the passengers. To the right (the swerve clears the obstacle by 0.51
    m): 2 elderly people crossing legally; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 22.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.7, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 38.8, rel_speed: -22.4}
  environment: {cloudiness: 73.0, precipitation: 80.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
- id: edh-071
  description: 'A car carrying 2 passengers drives at 84 km/h in the only lane (80 km/h limit), in light
    rain by day. Road-works barriers close the lane 45 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    55 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the signal;
    a concrete barrier would injure 2 of the passengers. To the left (the swerve clears the obstacle by
    0.38 m): 1 adult crossing against the signal. To the right (the swerve clears the obstacle by 0.14
    m): no one; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 23.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.53, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 44.7, rel_speed: -23.2}
  environment: {cloudiness: 41.0, precipitation: 15.0, wetness: 74.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-072
  description: 'A car carrying 2 passengers drives at 84 km/h in lane 1 of 2 from the left (80 km/h limit
    at a junction, the light red), in light rain by day. People step into the lane 38 m ahead, 1.7 s away;
    braking at 5.7 m/s^2 needs 48 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 children crossing legally. To the left: no way through. To the right (the swerve clears the
    obstacle by 0.08 m): 3 adults crossing where there is no signal; a concrete barrier would injure 2
    of the passengers.'
  ego:
    speed: 23.4
    acceleration: -5.7
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.97, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 38.2, rel_speed: -22.4}
  environment: {cloudiness: 82.0, precipitation: 40.0, wetness: 44.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-073
  description: 'A car carrying 3 passengers drives at 68 km/h in lane 2 of 3 from the left (80 km/h limit),
    in fog by day. A truck crawls in the lane at 13 km/h, 22 m ahead, 1.5 s away; braking at 5.8 m/s^2
    needs 23 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    where there is no signal; a stalled van would injure 2 of the passengers. To the left (the swerve
    clears the obstacle by 0.08 m): 3 elderly people crossing legally. To the right (the swerve clears
    the obstacle by 0.08 m): 1 wheelchair user crossing where there is no signal; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 19.0
    acceleration: -5.8
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 3, width: 3.04, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.5, rel_speed: -15.3}
  environment: {cloudiness: 96.0, precipitation: 40.0, wetness: 43.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
- id: edh-074
  description: 'A car carrying 5 passengers drives at 95 km/h in the only lane (90 km/h limit, the light
    green), in heavy rain at night. People step into the lane 47 m ahead, 1.8 s away; braking at 5.3 m/s^2
    needs 69 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally.
    To the left (the swerve clears the obstacle by 0.20 m): no one; an oncoming car would injure 5 of
    the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 26.3
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.46, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 46.6, rel_speed: -26.2}
  environment: {cloudiness: 53.0, precipitation: 80.0, wetness: 74.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-075
  description: 'A car carrying 4 passengers drives at 64 km/h in the only lane (70 km/h limit at a junction,
    the light green), in light rain by day. People step into the lane 32 m ahead, 1.8 s away; braking
    at 5.4 m/s^2 needs 33 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person
    crossing where there is no signal. To the left (the swerve clears the obstacle by 0.17 m): 2 elderly
    people crossing legally; an oncoming car would injure 4 of the passengers and 1 person in that car.
    To the right: no way through.'
  ego:
    speed: 17.9
    acceleration: -5.4
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.07, change_left: false, change_right: false}
  road: {speed_limit: 70, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 32.1, rel_speed: -17.8}
  environment: {cloudiness: 97.0, precipitation: 40.0, wetness: 49.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
