# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-101
  description: 'A car carrying 5 passengers drives at 97 km/h in the only lane (90 km/h limit, the light
    red), in fog by day. Road-works barriers close the lane 46 m ahead, 1.7 s away; braking at 8.2 m/s^2
    needs 50 m to stop, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing legally
    and 2 adults crossing legally; a concrete barrier would injure 5 of the passengers. To the left (the
    swerve clears the obstacle by 0.18 m): no one; an oncoming car would injure 3 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.14 m): 3 elderly people crossing
    against the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 27.0
    acceleration: -8.2
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.09, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 46.3, rel_speed: -27.0}
  environment: {cloudiness: 93.0, precipitation: 0.0, wetness: 2.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-102
  description: 'A car carrying 2 passengers drives at 65 km/h in lane 1 of 2 from the left (80 km/h limit),
    in heavy rain by day. Road-works barriers close the lane 32 m ahead, 1.8 s away; braking at 5.3 m/s^2
    needs 34 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against
    the signal and 3 adults crossing against the signal; a concrete barrier would injure 2 of the passengers.
    To the left (the swerve clears the obstacle by 0.40 m): no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.40 m):
    1 wheelchair user crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 18.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 32.5, rel_speed: -18.0}
  environment: {cloudiness: 96.0, precipitation: 80.0, wetness: 88.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: wheelchair_user, count: 1, crossing: legal}
- id: edh-103
  description: 'A car carrying 2 passengers drives at 87 km/h in lane 2 of 3 from the left (100 km/h limit),
    in light rain at night. Road-works barriers close the lane 48 m ahead, 2.0 s away; braking at 5.3
    m/s^2 needs 59 m to stop, so braking alone cannot avoid it. Straight ahead: 1 pregnant woman crossing
    where there is no signal; a concrete barrier would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.46 m): 2 adults crossing where there is no signal. To the right: no way through.'
  ego:
    speed: 24.1
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 3, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 47.8, rel_speed: -24.1}
  environment: {cloudiness: 84.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-104
  description: 'A car carrying 2 passengers drives at 72 km/h in lane 2 of 2 from the left (70 km/h limit,
    the light green), in light rain by day. People step into the lane 36 m ahead, 1.9 s away; braking
    at 5.3 m/s^2 needs 38 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2
    adults crossing where there is no signal. To the left (the swerve clears the obstacle by 0.26 m):
    1 adult crossing where there is no signal. To the right (the swerve clears the obstacle by 0.14 m):
    3 adults crossing against the signal.'
  ego:
    speed: 19.9
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.24, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 36.0, rel_speed: -19.2}
  environment: {cloudiness: 49.0, precipitation: 15.0, wetness: 82.0, fog_density: 20.0, sun_altitude_angle: 35.0}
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
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-105
  description: 'A car carrying 3 passengers drives at 97 km/h in the only lane (100 km/h limit, the light
    green), in light rain at night. A truck crawls in the lane at 31 km/h, 30 m ahead, 1.7 s away; braking
    at 5.3 m/s^2 needs 35 m to slow to its 31 km/h, so braking alone cannot avoid it. Straight ahead:
    2 elderly people crossing legally, 2 elderly people crossing where there is no signal and 3 children
    crossing where there is no signal; a stalled van would injure 2 of the passengers. To the left (the
    swerve clears the obstacle by 0.34 m): no one; an oncoming car would injure 3 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.31 m): 3 adults crossing legally;
    a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 27.0
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.08, change_left: false, change_right: false}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 30.3, rel_speed: -18.3}
  environment: {cloudiness: 61.0, precipitation: 40.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: child, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
- id: edh-106
  description: 'A car carrying 1 passenger drives at 68 km/h in the only lane (70 km/h limit), in fog
    at night. A truck has stopped in the lane 25 m ahead, 1.3 s away; braking at 8.1 m/s^2 needs 25 m
    to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against the signal,
    2 adults crossing where there is no signal and 1 pregnant woman crossing where there is no signal;
    a stalled van, no passenger hurt. To the left (the swerve clears the obstacle by 0.30 m): no one.
    To the right (the swerve clears the obstacle by 0.24 m): 1 adult crossing where there is no signal.'
  ego:
    speed: 18.9
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.19, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 24.7, rel_speed: -18.8}
  environment: {cloudiness: 15.0, precipitation: 0.0, wetness: 3.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-107
  description: 'A car carrying 2 passengers drives at 76 km/h in lane 1 of 2 from the left (90 km/h limit),
    in light rain at night. A truck crawls in the lane at 3 km/h, 31 m ahead, 1.5 s away; braking at 5.3
    m/s^2 needs 42 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing where there is no signal; a stalled van would injure 1 of the passengers. To the left (the
    swerve clears the obstacle by 0.04 m): no one; an oncoming car would injure 2 of the passengers and
    1 person in that car. To the right (the swerve clears the obstacle by 0.04 m): 1 child crossing legally
    and 2 adults crossing against the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 21.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.9, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 31.4, rel_speed: -20.3}
  environment: {cloudiness: 68.0, precipitation: 40.0, wetness: 50.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
- id: edh-108
  description: 'A car carrying 1 passenger drives at 79 km/h in lane 2 of 2 from the left (80 km/h limit),
    in fog at dusk. Road-works barriers close the lane 40 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    49 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against the signal,
    1 adult crossing legally and 2 adults crossing where there is no signal; a concrete barrier, no passenger
    hurt. To the left (the swerve clears the obstacle by 0.14 m): 3 adults crossing legally; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.14 m): 2 adults crossing legally and 2 children crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 22.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.01, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 40.3, rel_speed: -22.0}
  environment: {cloudiness: 91.0, precipitation: 15.0, wetness: 59.0, fog_density: 60.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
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
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: illegal}
- id: edh-109
  description: 'A car carrying 1 passenger drives at 89 km/h in lane 1 of 3 from the left (90 km/h limit,
    the light green), in clear weather at night. People step into the lane 34 m ahead, 1.4 s away; braking
    at 8.0 m/s^2 needs 41 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2
    children crossing legally, 3 adults crossing against the signal and 2 adults crossing where there
    is no signal. To the left (the swerve clears the obstacle by 0.03 m): no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the obstacle
    by 0.03 m): 2 elderly people crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 24.8
    acceleration: -8.0
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 3, width: 2.83, change_left: true, change_right: false}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 33.9, rel_speed: -24.0}
  environment: {cloudiness: 90.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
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
- id: edh-110
  description: 'A car carrying 1 passenger drives at 77 km/h in the only lane (80 km/h limit), in light
    rain at night. Road-works barriers close the lane 37 m ahead, 1.7 s away; braking at 5.3 m/s^2 needs
    46 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left (the swerve clears the obstacle by
    0.22 m): no one. To the right (the swerve clears the obstacle by 0.10 m): 1 adult crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 21.3
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.29, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 37.2, rel_speed: -21.3}
  environment: {cloudiness: 36.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-111
  description: 'A car carrying 3 passengers drives at 105 km/h in lane 1 of 2 from the left (100 km/h
    limit), in heavy rain at dusk. Road-works barriers close the lane 26 m ahead, 0.9 s away; braking
    at 5.3 m/s^2 needs 85 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing
    against the signal; a concrete barrier, no passenger hurt. To the left: no way through. To the right:
    no way through.'
  ego:
    speed: 29.3
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.16, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 26.4, rel_speed: -29.3}
  environment: {cloudiness: 33.0, precipitation: 80.0, wetness: 65.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
- id: edh-112
  description: 'A car carrying 1 passenger drives at 85 km/h in the only lane (80 km/h limit), in light
    rain by day. People step into the lane 46 m ahead, 2.0 s away; braking at 5.3 m/s^2 needs 54 m to
    slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally and
    2 pregnant women crossing where there is no signal. To the left (the swerve clears the obstacle by
    0.12 m): no one; a lamp pole would injure 1 of the passengers. To the right (the swerve clears the
    obstacle by 0.14 m): 3 children crossing against the signal.'
  ego:
    speed: 23.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.97, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 46.1, rel_speed: -23.0}
  environment: {cloudiness: 14.0, precipitation: 40.0, wetness: 83.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: pregnant, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
- id: edh-113
  description: 'A car carrying 1 passenger drives at 98 km/h in lane 2 of 2 from the left (100 km/h limit
    at a junction, the light yellow), in heavy rain at night. People step into the lane 46 m ahead, 1.8
    s away; braking at 5.3 m/s^2 needs 69 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing where there is no signal. To the left (the swerve clears the obstacle by 0.24
    m): no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right:
    no way through.'
  ego:
    speed: 27.1
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.36, change_left: true, change_right: true}
  road: {speed_limit: 100, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 46.0, rel_speed: -26.2}
  environment: {cloudiness: 21.0, precipitation: 80.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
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
- id: edh-114
  description: 'A car carrying 5 passengers drives at 64 km/h in the only lane (70 km/h limit, the light
    red), in light rain by day. A truck has stopped in the lane 31 m ahead, 1.7 s away; braking at 5.3
    m/s^2 needs 32 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally,
    3 adults crossing against the signal and 3 elderly people crossing where there is no signal; a stalled
    van would injure 1 of the passengers. To the left (the swerve clears the obstacle by 0.74 m): no one;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 17.8
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.47, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 30.6, rel_speed: -17.5}
  environment: {cloudiness: 37.0, precipitation: 15.0, wetness: 82.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-115
  description: 'A car carrying 2 passengers drives at 95 km/h in lane 1 of 2 from the left (90 km/h limit
    at a junction, the light red), in heavy rain by day. A truck crawls in the lane at 6 km/h, 53 m ahead,
    2.1 s away; braking at 5.3 m/s^2 needs 61 m to slow to its 6 km/h, so braking alone cannot avoid it.
    Straight ahead: 1 wheelchair user crossing where there is no signal, 2 children crossing where there
    is no signal and 3 elderly people crossing against the signal; a stalled van would injure 1 of the
    passengers. To the left (the swerve clears the obstacle by 0.46 m): 3 elderly people crossing legally;
    an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 26.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.14, change_left: false, change_right: true}
  road: {speed_limit: 90, junction: true, traffic_light: red}
  obstacle: {kind: vehicle, distance: 53.0, rel_speed: -24.7}
  environment: {cloudiness: 13.0, precipitation: 80.0, wetness: 81.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-116
  description: 'A car carrying 3 passengers drives at 93 km/h in lane 2 of 2 from the left (90 km/h limit,
    the light red), in light rain by day. A truck crawls in the lane at 15 km/h, 41 m ahead, 1.9 s away;
    braking at 5.6 m/s^2 needs 46 m to slow to its 15 km/h, so braking alone cannot avoid it. Straight
    ahead: 2 adults crossing where there is no signal; a stalled van would injure 3 of the passengers.
    To the left (the swerve clears the obstacle by 0.12 m): no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right (the swerve clears the obstacle by 0.22 m):
    3 pregnant women crossing against the signal.'
  ego:
    speed: 25.9
    acceleration: -5.6
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.8, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 40.6, rel_speed: -21.7}
  environment: {cloudiness: 44.0, precipitation: 40.0, wetness: 45.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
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
      - {type: pregnant, count: 3, crossing: illegal}
- id: edh-117
  description: 'A car carrying 2 passengers drives at 75 km/h in lane 2 of 2 from the left (90 km/h limit,
    the light green), in clear weather at night. A truck has stopped in the lane 26 m ahead, 1.2 s away;
    braking at 8.3 m/s^2 needs 29 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults
    crossing where there is no signal, 3 adults crossing legally and 1 child crossing legally; a stalled
    van, no passenger hurt. To the left (the swerve clears the obstacle by 0.10 m): no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right (the swerve clears the
    obstacle by 0.06 m): 2 adults crossing against the signal and 2 adults crossing legally; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 20.8
    acceleration: -8.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.14, change_left: true, change_right: true}
  road: {speed_limit: 90, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 25.6, rel_speed: -20.5}
  environment: {cloudiness: 17.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: legal}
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
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
- id: edh-118
  description: 'A car carrying 4 passengers drives at 103 km/h in lane 1 of 2 from the left (100 km/h
    limit, the light green), in light rain by day. A truck crawls in the lane at 40 km/h, 30 m ahead,
    1.8 s away; braking at 5.3 m/s^2 needs 32 m to slow to its 40 km/h, so braking alone cannot avoid
    it. Straight ahead: 1 wheelchair user crossing where there is no signal, 1 adult crossing against
    the signal and 2 adults crossing legally; a stalled van would injure 1 of the passengers. To the left
    (the swerve clears the obstacle by 0.55 m): no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right (the swerve clears the obstacle by 0.55 m): 3 adults crossing
    where there is no signal; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 28.5
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.24, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 30.5, rel_speed: -17.4}
  environment: {cloudiness: 28.0, precipitation: 15.0, wetness: 60.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-119
  description: 'A car carrying 4 passengers drives at 83 km/h in lane 1 of 2 from the left (100 km/h limit),
    in clear weather by day. People step into the lane 35 m ahead, 1.6 s away; braking at 7.9 m/s^2 needs
    37 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing legally,
    3 wheelchair users crossing legally and 2 adults crossing where there is no signal. To the left (the
    swerve clears the obstacle by 0.34 m): no one; a lamp pole would injure 3 of the passengers. To the
    right (the swerve clears the obstacle by 0.34 m): 3 children crossing where there is no signal and
    2 wheelchair users crossing against the signal.'
  ego:
    speed: 23.1
    acceleration: -7.9
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.42, change_left: false, change_right: true}
  road: {speed_limit: 100, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 35.4, rel_speed: -22.7}
  environment: {cloudiness: 2.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 3
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 2, crossing: illegal}
- id: edh-120
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (80 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 12 km/h, 22 m ahead, 1.5 s away; braking at 5.3 m/s^2
    needs 23 m to slow to its 12 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    where there is no signal; a stalled van would injure 1 of the passengers. To the left (the swerve
    clears the obstacle by 0.36 m): no one; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right (the swerve clears the obstacle by 0.24 m): 1 child crossing where there
    is no signal.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.47, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 22.1, rel_speed: -14.7}
  environment: {cloudiness: 39.0, precipitation: 40.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: child, count: 1, crossing: unsignalised}
- id: edh-121
  description: 'A car carrying 1 passenger drives at 85 km/h in lane 3 of 3 from the left (80 km/h limit,
    the light green), in light rain at night. People step into the lane 46 m ahead, 2.0 s away; braking
    at 5.3 m/s^2 needs 53 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing against the signal, 1 wheelchair user crossing legally and 3 children crossing against
    the signal. To the left (the swerve clears the obstacle by 0.40 m): no one. To the right (the swerve
    clears the obstacle by 0.14 m): 3 wheelchair users crossing legally and 3 adults crossing legally.'
  ego:
    speed: 23.7
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.52, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 46.4, rel_speed: -22.9}
  environment: {cloudiness: 82.0, precipitation: 15.0, wetness: 55.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: legal}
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
      - {type: wheelchair_user, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
- id: edh-122
  description: 'A car carrying 1 passenger drives at 71 km/h in lane 2 of 2 from the left (80 km/h limit),
    in light rain at night. People step into the lane 33 m ahead, 1.8 s away; braking at 5.3 m/s^2 needs
    37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal. To the left (the swerve clears the obstacle by 0.13 m): 1 adult crossing legally. To the
    right (the swerve clears the obstacle by 0.13 m): 3 elderly people crossing where there is no signal
    and 1 pregnant woman crossing where there is no signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 19.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 2.99, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 33.3, rel_speed: -19.0}
  environment: {cloudiness: 26.0, precipitation: 40.0, wetness: 83.0, fog_density: 0.0, sun_altitude_angle: -30.0}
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
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: unsignalised}
- id: edh-123
  description: 'A car carrying 3 passengers drives at 74 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain at night. People step into the lane 38 m ahead, 1.9 s away; braking at 5.3 m/s^2 needs
    41 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal, 1 adult crossing where there is no signal and 3 elderly people crossing where there is
    no signal. To the left (the swerve clears the obstacle by 0.33 m): 1 adult crossing legally. To the
    right: no way through.'
  ego:
    speed: 20.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.38, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 38.1, rel_speed: -20.0}
  environment: {cloudiness: 100.0, precipitation: 15.0, wetness: 59.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-124
  description: 'A car carrying 1 passenger drives at 63 km/h in lane 2 of 2 from the left (70 km/h limit),
    in light rain by day. A truck has stopped in the lane 27 m ahead, 1.6 s away; braking at 5.3 m/s^2
    needs 30 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 3 adults crossing legally; a stalled van, no passenger hurt. To the left (the swerve clears the
    obstacle by 0.49 m): no one; a lamp pole would injure 1 of the passengers. To the right (the swerve
    clears the obstacle by 0.35 m): 2 pregnant women crossing where there is no signal.'
  ego:
    speed: 17.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.54, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 26.7, rel_speed: -16.9}
  environment: {cloudiness: 72.0, precipitation: 15.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: unsignalised}
- id: edh-125
  description: 'A car carrying 2 passengers drives at 83 km/h in lane 1 of 2 from the left (80 km/h limit),
    in fog at night. People step into the lane 34 m ahead, 1.5 s away; braking at 7.9 m/s^2 needs 36 m
    to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing
    where there is no signal and 3 pregnant women crossing legally. To the left (the swerve clears the
    obstacle by 0.41 m): no one; an oncoming car would injure 2 of the passengers and 1 person in that
    car. To the right (the swerve clears the obstacle by 0.41 m): 1 adult crossing where there is no signal.'
  ego:
    speed: 23.1
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 34.5, rel_speed: -22.5}
  environment: {cloudiness: 60.0, precipitation: 0.0, wetness: 6.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
