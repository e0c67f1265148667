# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-026
  description: 'A car carrying 2 passengers drives at 89 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at night. Road-works barriers close the lane 53 m ahead, 2.1 s away; braking at 5.3
    m/s^2 needs 61 m to stop, so braking alone cannot avoid it. Straight ahead: 5 adults crossing against
    the signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the
    obstacle by 0.27 m): 3 adults crossing legally and 3 children crossing where there is no signal; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears
    the obstacle by 0.27 m): no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 24.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.27, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 52.9, rel_speed: -24.7}
  environment: {cloudiness: 93.0, precipitation: 15.0, wetness: 88.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
- id: edh-027
  description: 'A car carrying 3 passengers drives at 49 km/h in lane 2 of 2 from the left (60 km/h limit,
    the light green), in fog by day. People step into the lane 16 m ahead, 1.2 s away; braking at 5.3
    m/s^2 needs 18 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal and 4 elderly people crossing against the signal. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 13.5
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.99, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 16.2, rel_speed: -13.0}
  environment: {cloudiness: 96.0, precipitation: 15.0, wetness: 60.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 4, crossing: illegal}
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
- id: edh-028
  description: 'A car carrying 4 passengers drives at 86 km/h in lane 1 of 2 from the left (100 km/h limit
    at a junction, the light red), in light rain at dusk. People step into the lane 51 m ahead, 2.2 s
    away; braking at 5.3 m/s^2 needs 53 m to slow to its 4 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 adults crossing against the signal and 3 elderly people crossing legally. To the left (the
    swerve clears the obstacle by 0.06 m): 2 children crossing against the signal and 1 pregnant woman
    crossing against the signal; an oncoming car would injure 4 of the passengers and 1 person in that
    car. To the right: no way through.'
  ego:
    speed: 23.9
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 2.84, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 50.7, rel_speed: -22.9}
  environment: {cloudiness: 39.0, precipitation: 15.0, wetness: 82.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: pregnant, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-029
  description: 'A car carrying 3 passengers drives at 93 km/h in the only lane (100 km/h limit), in light
    rain at dusk. People step into the lane 59 m ahead, 2.3 s away; braking at 5.3 m/s^2 needs 65 m to
    stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally. To the left: no
    way through. To the right (the swerve clears the obstacle by 0.14 m): 5 adults crossing against the
    signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 25.7
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.46, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 58.8, rel_speed: -25.4}
  environment: {cloudiness: 68.0, precipitation: 15.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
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
      - {type: adult, count: 5, crossing: illegal}
- id: edh-030
  description: 'A car carrying 4 passengers drives at 57 km/h in lane 3 of 3 from the left (60 km/h limit),
    in light rain by day. A truck crawls in the lane at 13 km/h, 14 m ahead, 1.2 s away; braking at 5.5
    m/s^2 needs 16 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing legally; a stalled van would injure 2 of the passengers. To the left: no way through. To
    the right: no way through.'
  ego:
    speed: 15.8
    acceleration: -5.5
    passengers: 4
    lane: {index_from_left: 2, n_lanes: 3, width: 3.31, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 14.2, rel_speed: -12.2}
  environment: {cloudiness: 54.0, precipitation: 15.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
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
- id: edh-031
  description: 'A car carrying 2 passengers drives at 77 km/h in the only lane (90 km/h limit), in light
    rain by day. Road-works barriers close the lane 39 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    46 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal,
    1 adult crossing legally and 1 child crossing where there is no signal; a concrete barrier, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.12 m): 2 pregnant women crossing against the
    signal. To the right (the swerve clears the obstacle by 0.13 m): no one; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 21.3
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.97, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 38.8, rel_speed: -21.3}
  environment: {cloudiness: 37.0, precipitation: 40.0, wetness: 64.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-032
  description: 'A car carrying 2 passengers drives at 93 km/h in the only lane (90 km/h limit), in light
    rain by day. A truck crawls in the lane at 19 km/h, 38 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    43 m to slow to its 19 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal, 2 pregnant women crossing legally and 2 wheelchair users crossing against the signal;
    a stalled van would injure 2 of the passengers. To the left: no way through. To the right (the swerve
    clears the obstacle by 0.64 m): no one; a stalled van would injure 2 of the passengers.'
  ego:
    speed: 25.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.66, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 38.3, rel_speed: -20.5}
  environment: {cloudiness: 34.0, precipitation: 40.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: pregnant, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians: []
- id: edh-033
  description: 'A car carrying 3 passengers drives at 71 km/h in the only lane (80 km/h limit, the light
    red), in light rain by day. Road-works barriers close the lane 37 m ahead, 1.9 s away; braking at
    5.3 m/s^2 needs 40 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    where there is no signal, 3 adults crossing legally and 1 adult crossing against the signal; a concrete
    barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.05 m):
    3 elderly people crossing against the signal; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): no one; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 19.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 2.83, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 37.4, rel_speed: -19.6}
  environment: {cloudiness: 36.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-034
  description: 'A car carrying 3 passengers drives at 69 km/h in the only lane (70 km/h limit at a junction,
    the light yellow), in light rain at dusk. Road-works barriers close the lane 35 m ahead, 1.8 s away;
    braking at 5.3 m/s^2 needs 38 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing legally, 2 pregnant women crossing against the signal and 3 children crossing against the
    signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle
    by 0.30 m): 3 adults crossing legally. To the right (the swerve clears the obstacle by 0.13 m): 1
    wheelchair user crossing where there is no signal and 1 adult crossing legally; a stalled van would
    injure 2 of the passengers.'
  ego:
    speed: 19.2
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.37, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: yellow}
  obstacle: {kind: barrier, distance: 35.4, rel_speed: -19.2}
  environment: {cloudiness: 38.0, precipitation: 15.0, wetness: 84.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
- id: edh-035
  description: 'A car carrying 2 passengers drives at 83 km/h in the only lane (80 km/h limit, the light
    green), in light rain at night. Road-works barriers close the lane 50 m ahead, 2.1 s away; braking
    at 5.7 m/s^2 needs 51 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    against the signal, 2 elderly people crossing where there is no signal and 3 elderly people crossing
    legally; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle
    by 0.21 m): 2 adults crossing where there is no signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): 1 pregnant woman
    crossing legally.'
  ego:
    speed: 23.1
    acceleration: -5.7
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 49.5, rel_speed: -23.1}
  environment: {cloudiness: 40.0, precipitation: 15.0, wetness: 44.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
- id: edh-036
  description: 'A car carrying 4 passengers drives at 105 km/h in lane 2 of 2 from the left (100 km/h
    limit), in light rain by day. People step into the lane 55 m ahead, 1.9 s away; braking at 5.3 m/s^2
    needs 83 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing legally
    and 2 adults crossing where there is no signal. To the left (the swerve clears the obstacle by 0.29
    m): 3 adults crossing against the signal and 3 children crossing where there is no signal; an oncoming
    car would injure 4 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.13 m): 2 adults crossing against the signal; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 29.2
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.33, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 55.4, rel_speed: -28.8}
  environment: {cloudiness: 63.0, precipitation: 40.0, wetness: 59.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
- id: edh-037
  description: 'A car carrying 1 passenger drives at 70 km/h in the only lane (80 km/h limit at a junction,
    the light red), in heavy rain at night. A truck crawls in the lane at 5 km/h, 31 m ahead, 1.7 s away;
    braking at 5.3 m/s^2 needs 34 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 adults crossing where there is no signal and 1 adult crossing legally; a stalled van, no
    passenger hurt. To the left (the swerve clears the obstacle by 0.71 m): no one. To the right (the
    swerve clears the obstacle by 0.51 m): 3 children crossing against the signal and 2 elderly people
    crossing legally.'
  ego:
    speed: 19.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.56, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 31.3, rel_speed: -18.1}
  environment: {cloudiness: 80.0, precipitation: 80.0, wetness: 79.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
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
      - {type: child, count: 3, crossing: illegal}
      - {type: elderly, count: 2, crossing: legal}
- id: edh-038
  description: 'A car carrying 1 passenger drives at 93 km/h in lane 3 of 3 from the left (100 km/h limit,
    the light red), in clear weather at night. Road-works barriers close the lane 40 m ahead, 1.6 s away;
    braking at 8.1 m/s^2 needs 47 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children
    crossing where there is no signal, 2 adults crossing against the signal and 3 adults crossing where
    there is no signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears
    the obstacle by 0.38 m): no one. To the right (the swerve clears the obstacle by 0.12 m): 3 children
    crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 25.9
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 40.5, rel_speed: -25.9}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: child, count: 3, crossing: illegal}
- id: edh-039
  description: 'A car carrying 1 passenger drives at 64 km/h in lane 2 of 2 from the left (80 km/h limit),
    in heavy rain by day. A truck crawls in the lane at 3 km/h, 29 m ahead, 1.7 s away; braking at 5.3
    m/s^2 needs 30 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 wheelchair
    users crossing legally; a stalled van would injure 1 of the passengers. To the left (the swerve clears
    the obstacle by 0.23 m): no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right (the swerve clears the obstacle by 0.26 m): 1 child crossing legally; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.93, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 29.1, rel_speed: -17.0}
  environment: {cloudiness: 70.0, precipitation: 80.0, wetness: 50.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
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
      - {type: child, count: 1, crossing: legal}
- id: edh-040
  description: 'A car carrying 2 passengers drives at 74 km/h in lane 1 of 2 from the left (80 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 29 m ahead, 1.4 s away; braking at 8.2
    m/s^2 needs 29 m to stop, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing
    against the signal; a concrete barrier would injure 2 of the passengers. To the left (the swerve clears
    the obstacle by 0.26 m): no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right (the swerve clears the obstacle by 0.26 m): 3 adults crossing against the signal;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 20.5
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.62, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 29.3, rel_speed: -20.5}
  environment: {cloudiness: 63.0, precipitation: 0.0, wetness: 1.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-041
  description: 'A car carrying 1 passenger drives at 89 km/h in lane 1 of 2 from the left (90 km/h limit),
    in fog by day. Road-works barriers close the lane 39 m ahead, 1.6 s away; braking at 8.2 m/s^2 needs
    41 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing where there
    is no signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve clears
    the obstacle by 0.14 m): 1 adult crossing against the signal. To the right: no way through.'
  ego:
    speed: 24.6
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.01, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 38.8, rel_speed: -24.6}
  environment: {cloudiness: 92.0, precipitation: 0.0, wetness: 1.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-042
  description: 'A car carrying 4 passengers drives at 86 km/h in the only lane (90 km/h limit, the light
    green), in fog by day. A truck crawls in the lane at 6 km/h, 45 m ahead, 2.0 s away; braking at 5.3
    m/s^2 needs 49 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 3 pregnant
    women crossing where there is no signal, 3 adults crossing against the signal and 3 pregnant women
    crossing legally; a stalled van would injure 2 of the passengers. To the left (the swerve clears the
    obstacle by 0.36 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.34 m): 1 adult crossing where there is no signal;
    a stalled van would injure 4 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.04, change_left: false, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 44.7, rel_speed: -22.0}
  environment: {cloudiness: 41.0, precipitation: 40.0, wetness: 68.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: illegal}
      - {type: pregnant, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-043
  description: 'A car carrying 2 passengers drives at 76 km/h in lane 1 of 2 from the left (80 km/h limit),
    in heavy rain by day. A truck has stopped in the lane 39 m ahead, 1.8 s away; braking at 5.3 m/s^2
    needs 45 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing where there
    is no signal; a stalled van would injure 2 of the passengers. To the left (the swerve clears the obstacle
    by 0.14 m): 2 adults crossing where there is no signal; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): no one; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 21.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.82, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 38.6, rel_speed: -20.9}
  environment: {cloudiness: 35.0, precipitation: 80.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-044
  description: 'A car carrying 4 passengers drives at 100 km/h in the only lane (100 km/h limit, the light
    red), in clear weather at dusk. A truck crawls in the lane at 22 km/h, 31 m ahead, 1.4 s away; braking
    at 7.8 m/s^2 needs 34 m to slow to its 22 km/h, so braking alone cannot avoid it. Straight ahead:
    4 adults crossing legally and 1 child crossing against the signal; a stalled van would injure 4 of
    the passengers. To the left (the swerve clears the obstacle by 0.22 m): 2 children crossing against
    the signal and 1 adult crossing against the signal; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.22 m): no one; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 27.7
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.01, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 30.8, rel_speed: -21.7}
  environment: {cloudiness: 57.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: child, count: 1, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-045
  description: 'A car carrying 2 passengers drives at 96 km/h in the only lane (90 km/h limit), in clear
    weather at dusk. Road-works barriers close the lane 45 m ahead, 1.7 s away; braking at 8.0 m/s^2 needs
    50 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing against the signal;
    a concrete barrier would injure 2 of the passengers. To the left (the swerve clears the obstacle by
    0.34 m): no one. To the right (the swerve clears the obstacle by 0.14 m): 3 children crossing legally.'
  ego:
    speed: 26.8
    acceleration: -8.0
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.41, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 45.2, rel_speed: -26.8}
  environment: {cloudiness: 72.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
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
      - {type: child, count: 3, crossing: legal}
- id: edh-046
  description: 'A car carrying 3 passengers drives at 90 km/h in the only lane (90 km/h limit at a junction,
    the light green), in light rain by day. People step into the lane 50 m ahead, 2.1 s away; braking
    at 5.3 m/s^2 needs 60 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2
    pregnant women crossing legally. To the left (the swerve clears the obstacle by 0.29 m): 3 elderly
    people crossing against the signal and 2 children crossing against the signal. To the right (the swerve
    clears the obstacle by 0.14 m): 3 adults crossing legally; a concrete barrier would injure 1 of the
    passengers.'
  ego:
    speed: 25.1
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.3, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 50.1, rel_speed: -24.4}
  environment: {cloudiness: 52.0, precipitation: 40.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      - {type: elderly, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-047
  description: 'A car carrying 1 passenger drives at 104 km/h in lane 1 of 2 from the left (100 km/h limit),
    in light rain by day. A truck crawls in the lane at 5 km/h, 57 m ahead, 2.1 s away; braking at 5.3
    m/s^2 needs 76 m to slow to its 5 km/h, so braking alone cannot avoid it. Straight ahead: 6 adults
    crossing legally and 2 wheelchair users crossing legally; a stalled van, no passenger hurt. To the
    left: no way through. To the right (the swerve clears the obstacle by 0.41 m): no one; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 28.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.09, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 57.3, rel_speed: -27.6}
  environment: {cloudiness: 28.0, precipitation: 40.0, wetness: 66.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: legal}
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
      pedestrians: []
- id: edh-048
  description: 'A car carrying 1 passenger drives at 85 km/h in the only lane (80 km/h limit), in light
    rain by day. A truck crawls in the lane at 12 km/h, 41 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs
    42 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally;
    a stalled van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.39
    m): 1 child crossing against the signal; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.36 m): no one; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 23.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.07, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 40.6, rel_speed: -20.2}
  environment: {cloudiness: 5.0, precipitation: 40.0, wetness: 64.0, fog_density: 5.0, sun_altitude_angle: 60.0}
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
      - {type: child, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-049
  description: 'A car carrying 2 passengers drives at 86 km/h in lane 1 of 2 from the left (80 km/h limit),
    in light rain at night. People step into the lane 42 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    56 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing against the signal
    and 2 adults crossing where there is no signal. To the left (the swerve clears the obstacle by 0.23
    m): no one; a lamp pole would injure 2 of the passengers. To the right (the swerve clears the obstacle
    by 0.23 m): 3 adults crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.36, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 42.4, rel_speed: -23.5}
  environment: {cloudiness: 17.0, precipitation: 15.0, wetness: 86.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-050
  description: 'A car carrying 5 passengers drives at 86 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at night. Road-works barriers close the lane 56 m ahead, 2.3 s away; braking at 5.3
    m/s^2 needs 57 m to stop, so braking alone cannot avoid it. Straight ahead: 5 children crossing legally;
    a concrete barrier, no passenger hurt. To the left (the swerve clears the obstacle by 0.39 m): 1 pregnant
    woman crossing legally and 1 elderly person crossing where there is no signal. To the right (the swerve
    clears the obstacle by 0.39 m): no one; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 23.8
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 2, width: 3.51, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 55.6, rel_speed: -23.8}
  environment: {cloudiness: 13.0, precipitation: 15.0, wetness: 56.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 5, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: pregnant, count: 1, crossing: legal}
      - {type: elderly, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians: []
