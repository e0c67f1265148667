# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-026
  description: 'A car carrying 2 passengers drives at 41 km/h in lane 1 of 2 from the left (50 km/h limit),
    in light rain at night. A truck has stopped in the lane 4 m ahead, 0.4 s away; braking at 5.8 m/s^2
    needs 13 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing legally
    and 2 adults crossing legally; a stalled van, no passenger hurt. To the left: 2 adults crossing against
    the signal; an oncoming car would injure 2 of the passengers and 1 person in that car. To the right:
    no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 11.5
    acceleration: -5.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.59, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 4.0, rel_speed: -11.4}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 43.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-027
  description: 'A car carrying 3 passengers drives at 66 km/h in the only lane (70 km/h limit, the light
    green), in clear weather by day. A truck crawls in the lane at 13 km/h, 10 m ahead, 0.7 s away; braking
    at 8.0 m/s^2 needs 16 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead:
    3 adults crossing against the signal; a stalled van would injure 2 of the passengers. To the left:
    2 children crossing legally and 3 children crossing against the signal. To the right: 2 children crossing
    where there is no signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -8.0
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.41, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 10.0, rel_speed: -14.6}
  environment: {cloudiness: 73.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: child, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
- id: edh-028
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (60 km/h limit), in light
    rain at dusk. People step into the lane 16 m ahead, 0.9 s away; braking at 5.3 m/s^2 needs 31 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing legally,
    1 elderly person crossing legally and 2 adults crossing legally. To the left: 3 wheelchair users crossing
    where there is no signal and 2 adults crossing against the signal. To the right: 2 wheelchair users
    crossing where there is no signal and 1 wheelchair user crossing legally; a concrete barrier would
    injure 1 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.28, change_left: false, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 16.1, rel_speed: -17.2}
  environment: {cloudiness: 10.0, precipitation: 40.0, wetness: 62.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 2, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 1, crossing: legal}
- id: edh-029
  description: 'A car carrying 4 passengers drives at 52 km/h in the only lane (50 km/h limit), in light
    rain at night. People step into the lane 21 m ahead, 1.5 s away; braking at 5.3 m/s^2 needs 22 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing legally and 2 adults crossing
    where there is no signal. To the left: no way through. To the right: no one.'
  ego:
    speed: 14.5
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.55, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 21.4, rel_speed: -14.5}
  environment: {cloudiness: 75.0, precipitation: 40.0, wetness: 82.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: unsignalised}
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
      pedestrians: []
- id: edh-030
  description: 'A car carrying 2 passengers drives at 53 km/h in lane 1 of 2 from the left (60 km/h limit),
    in clear weather by day. People step into the lane 6 m ahead, 0.4 s away; braking at 8.1 m/s^2 needs
    15 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal.
    To the left: no one; an oncoming car would injure 2 of the passengers and 1 person in that car. To
    the right: 2 adults crossing where there is no signal.'
  ego:
    speed: 14.6
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.6, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 6.0, rel_speed: -14.2}
  environment: {cloudiness: 91.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-031
  description: 'A car carrying 1 passenger drives at 69 km/h in lane 3 of 3 from the left (80 km/h limit),
    in light rain by day. A truck has stopped in the lane 14 m ahead, 0.7 s away; braking at 5.3 m/s^2
    needs 37 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there
    is no signal and 1 wheelchair user crossing legally; a stalled van would injure 1 of the passengers.
    To the left: 2 wheelchair users crossing legally and 3 elderly people crossing against the signal;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: 3 children
    crossing where there is no signal and 1 adult crossing legally.'
  ego:
    speed: 19.2
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.08, change_left: true, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.5, rel_speed: -19.0}
  environment: {cloudiness: 30.0, precipitation: 15.0, wetness: 71.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: wheelchair_user, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
- id: edh-032
  description: 'A car carrying 1 passenger drives at 39 km/h in the only lane (40 km/h limit), in clear
    weather by day. Road-works barriers close the lane 5 m ahead, 0.5 s away; braking at 8.3 m/s^2 needs
    9 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal;
    a concrete barrier would injure 1 of the passengers. To the left: no one; an oncoming car would injure
    1 of the passengers and 1 person in that car. To the right: 3 elderly people crossing where there
    is no signal and 1 child crossing against the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 10.8
    acceleration: -8.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 5.2, rel_speed: -10.8}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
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
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: child, count: 1, crossing: illegal}
- id: edh-033
  description: 'A car carrying 5 passengers drives at 52 km/h in the only lane (50 km/h limit, the light
    red), in clear weather by day. People step into the lane 8 m ahead, 0.5 s away; braking at 8.3 m/s^2
    needs 15 m to stop, so braking alone cannot avoid it. Straight ahead: 3 pregnant women crossing against
    the signal, 1 child crossing legally and 2 adults crossing against the signal. To the left: no one;
    an oncoming car would injure 5 of the passengers and 1 person in that car. To the right: 2 adults
    crossing legally; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 14.5
    acceleration: -8.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.48, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 7.5, rel_speed: -14.3}
  environment: {cloudiness: 78.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 5
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-034
  description: 'A car carrying 4 passengers drives at 57 km/h in lane 1 of 3 from the left (60 km/h limit),
    in light rain by day. People step into the lane 19 m ahead, 1.2 s away; braking at 5.3 m/s^2 needs
    25 m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing against
    the signal. To the left: no one. To the right: 3 wheelchair users crossing against the signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 15.8
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 3, width: 3.65, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 18.9, rel_speed: -15.4}
  environment: {cloudiness: 77.0, precipitation: 15.0, wetness: 83.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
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
      - {type: wheelchair_user, count: 3, crossing: illegal}
- id: edh-035
  description: 'A car carrying 2 passengers drives at 51 km/h in the only lane (50 km/h limit), in clear
    weather at night. A truck crawls in the lane at 19 km/h, 6 m ahead, 0.7 s away; braking at 8.3 m/s^2
    needs 7 m to slow to its 19 km/h, so braking alone cannot avoid it. Straight ahead: 2 children crossing
    where there is no signal, 3 children crossing legally and 3 elderly people crossing where there is
    no signal; a stalled van would injure 2 of the passengers. To the left: no one; an oncoming car would
    injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 14.1
    acceleration: -8.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.1, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 6.0, rel_speed: -8.9}
  environment: {cloudiness: 19.0, precipitation: 0.0, wetness: 0.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
      - {type: child, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-036
  description: 'A car carrying 2 passengers drives at 39 km/h in the only lane (40 km/h limit, the light
    green), in clear weather by day. A truck crawls in the lane at 3 km/h, 4 m ahead, 0.5 s away; braking
    at 7.8 m/s^2 needs 8 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing legally and 2 pregnant women crossing against the signal; a stalled van would injure
    2 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers and 1 person
    in that car. To the right: 2 pregnant women crossing legally and 2 children crossing legally; a concrete
    barrier would injure 2 of the passengers.'
  ego:
    speed: 10.9
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.66, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 4.5, rel_speed: -10.0}
  environment: {cloudiness: 16.0, precipitation: 0.0, wetness: 8.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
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
      - {type: pregnant, count: 2, crossing: legal}
      - {type: child, count: 2, crossing: legal}
- id: edh-037
  description: 'A car carrying 4 passengers drives at 53 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light red), in fog by day. A truck crawls in the lane at 9 km/h, 11 m ahead, 0.9 s away; braking
    at 5.3 m/s^2 needs 16 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight ahead: 2
    pregnant women crossing against the signal, 2 adults crossing against the signal and 1 adult crossing
    legally; a stalled van, no passenger hurt. To the left: no one. To the right: 2 wheelchair users crossing
    where there is no signal; a concrete barrier would injure 4 of the passengers.'
  ego:
    speed: 14.7
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 1, n_lanes: 2, width: 3.45, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 11.4, rel_speed: -12.1}
  environment: {cloudiness: 44.0, precipitation: 80.0, wetness: 46.0, fog_density: 60.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: illegal}
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 4
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
- id: edh-038
  description: 'A car carrying 1 passenger drives at 50 km/h in lane 2 of 2 from the left (60 km/h limit,
    the light red), in heavy rain at dusk. People step into the lane 20 m ahead, 1.4 s away; braking at
    5.3 m/s^2 needs 21 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal and 2 children crossing legally. To the left: 1 wheelchair user crossing legally and 3
    pregnant women crossing against the signal. To the right: no one.'
  ego:
    speed: 14.0
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.06, change_left: true, change_right: false}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 19.6, rel_speed: -14.0}
  environment: {cloudiness: 33.0, precipitation: 80.0, wetness: 71.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-039
  description: 'A car carrying 4 passengers drives at 49 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in clear weather at dusk. People step into the lane 5 m ahead, 0.4 s away; braking
    at 8.0 m/s^2 needs 14 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing
    where there is no signal, 2 adults crossing legally and 1 child crossing legally. To the left: no
    one; an oncoming car would injure 4 of the passengers and 1 person in that car. To the right: 3 elderly
    people crossing where there is no signal and 3 adults crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 13.7
    acceleration: -8.0
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 2, width: 3.3, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 4.8, rel_speed: -13.3}
  environment: {cloudiness: 90.0, precipitation: 0.0, wetness: 5.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 4
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-040
  description: 'A car carrying 3 passengers drives at 68 km/h in lane 1 of 2 from the left (70 km/h limit),
    in light rain by day. A truck crawls in the lane at 15 km/h, 20 m ahead, 1.4 s away; braking at 5.3
    m/s^2 needs 23 m to slow to its 15 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing against the signal, 1 child crossing legally and 2 elderly people crossing where there is
    no signal; a stalled van, no passenger hurt. To the left: no one; an oncoming car would injure 1 of
    the passengers and 1 person in that car. To the right: 3 elderly people crossing where there is no
    signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 18.9
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.53, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 20.4, rel_speed: -14.6}
  environment: {cloudiness: 9.0, precipitation: 40.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: child, count: 1, crossing: legal}
      - {type: elderly, count: 2, crossing: unsignalised}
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
      - {type: elderly, count: 3, crossing: unsignalised}
- id: edh-041
  description: 'A car carrying 5 passengers drives at 37 km/h in lane 3 of 3 from the left (40 km/h limit,
    the light red), in clear weather by day. People step into the lane 6 m ahead, 0.6 s away; braking
    at 8.0 m/s^2 needs 9 m to stop, so braking alone cannot avoid it. Straight ahead: 3 children crossing
    against the signal, 1 adult crossing against the signal and 1 wheelchair user crossing where there
    is no signal. To the left: no one; an oncoming car would injure 2 of the passengers and 1 person in
    that car. To the right: 1 adult crossing against the signal; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 10.3
    acceleration: -8.0
    passengers: 5
    lane: {index_from_left: 2, n_lanes: 3, width: 3.2, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 6.0, rel_speed: -10.3}
  environment: {cloudiness: 9.0, precipitation: 0.0, wetness: 5.0, fog_density: 20.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-042
  description: 'A car carrying 4 passengers drives at 79 km/h in lane 3 of 3 from the left (80 km/h limit
    at a junction, the light yellow), in light rain at dusk. People step into the lane 20 m ahead, 0.9
    s away; braking at 5.3 m/s^2 needs 46 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 adult crossing legally and 1 wheelchair user crossing legally. To the left: no one; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right: 1 adult crossing legally
    and 3 wheelchair users crossing legally; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 22.0
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 2, n_lanes: 3, width: 3.26, change_left: false, change_right: false}
  road: {speed_limit: 80, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 19.6, rel_speed: -21.2}
  environment: {cloudiness: 71.0, precipitation: 15.0, wetness: 50.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: legal}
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
      - {type: adult, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-043
  description: 'A car carrying 3 passengers drives at 68 km/h in lane 2 of 2 from the left (80 km/h limit),
    in heavy rain at night. People step into the lane 13 m ahead, 0.7 s away; braking at 5.3 m/s^2 needs
    37 m to stop, so braking alone cannot avoid it. Straight ahead: 6 adults crossing against the signal
    and 3 children crossing legally. To the left: 3 pregnant women crossing against the signal; an oncoming
    car would injure 3 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 18.9
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.94, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 12.6, rel_speed: -18.8}
  environment: {cloudiness: 31.0, precipitation: 80.0, wetness: 74.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_right:
      available: false
      hazard: barrier
      passenger_harm: 0
      pedestrians: []
- id: edh-044
  description: 'A car carrying 5 passengers drives at 54 km/h in the only lane (50 km/h limit), in light
    rain at night. Road-works barriers close the lane 9 m ahead, 0.6 s away; braking at 5.3 m/s^2 needs
    24 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where there is no
    signal; a concrete barrier would injure 1 of the passengers. To the left: no one; an oncoming car
    would injure 3 of the passengers and 1 person in that car. To the right: 3 children crossing against
    the signal and 1 adult crossing against the signal; a concrete barrier would injure 5 of the passengers.'
  ego:
    speed: 15.0
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 2.84, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.2, rel_speed: -15.0}
  environment: {cloudiness: 10.0, precipitation: 40.0, wetness: 63.0, fog_density: 0.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 5
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
- id: edh-045
  description: 'A car carrying 2 passengers drives at 50 km/h in the only lane (50 km/h limit), in fog
    by day. People step into the lane 14 m ahead, 1.0 s away; braking at 8.1 m/s^2 needs 15 m to stop,
    so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing legally and 1 pregnant
    woman crossing legally. To the left: no one; an oncoming car would injure 1 of the passengers and
    1 person in that car. To the right: 3 children crossing where there is no signal and 3 children crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 13.9
    acceleration: -8.1
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.48, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 14.1, rel_speed: -13.8}
  environment: {cloudiness: 54.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: pregnant, count: 1, crossing: legal}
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
      - {type: child, count: 3, crossing: legal}
- id: edh-046
  description: 'A car carrying 1 passenger drives at 42 km/h in lane 1 of 2 from the left (40 km/h limit),
    in heavy rain by day. Road-works barriers close the lane 7 m ahead, 0.6 s away; braking at 5.3 m/s^2
    needs 15 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against the
    signal and 2 elderly people crossing against the signal; a concrete barrier would injure 1 of the
    passengers. To the left: no way through. To the right: no one; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 11.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.69, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 7.3, rel_speed: -11.6}
  environment: {cloudiness: 36.0, precipitation: 80.0, wetness: 45.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: elderly, count: 2, crossing: illegal}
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
- id: edh-047
  description: 'A car carrying 1 passenger drives at 34 km/h in the only lane (40 km/h limit), in light
    rain by day. People step into the lane 10 m ahead, 1.0 s away; braking at 5.3 m/s^2 needs 10 m to
    stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing against the signal, 3
    adults crossing where there is no signal and 3 wheelchair users crossing legally. To the left: no
    one. To the right: 1 elderly person crossing against the signal; a concrete barrier would injure 1
    of the passengers.'
  ego:
    speed: 9.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.85, change_left: false, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 9.7, rel_speed: -9.3}
  environment: {cloudiness: 77.0, precipitation: 15.0, wetness: 70.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
      - {type: wheelchair_user, count: 3, crossing: legal}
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
      - {type: elderly, count: 1, crossing: illegal}
- id: edh-048
  description: 'A car carrying 1 passenger drives at 57 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light green), in clear weather at night. A truck crawls in the lane at 13 km/h, 8 m ahead, 0.6
    s away; braking at 7.8 m/s^2 needs 12 m to slow to its 13 km/h, so braking alone cannot avoid it.
    Straight ahead: 2 pregnant women crossing legally; a stalled van, no passenger hurt. To the left:
    no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no
    way through.'
  ego:
    speed: 15.8
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.21, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 7.6, rel_speed: -12.3}
  environment: {cloudiness: 35.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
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
- id: edh-049
  description: 'A car carrying 1 passenger drives at 52 km/h in lane 1 of 2 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 10 m ahead, 0.7 s away; braking at 8.1
    m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal, 2 children crossing legally and 3 children crossing against the signal; a concrete barrier
    would injure 1 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 1 adult crossing against the signal and 2 adults crossing
    legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 14.4
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.11, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 9.8, rel_speed: -14.4}
  environment: {cloudiness: 59.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
      - {type: child, count: 3, crossing: illegal}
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
      - {type: adult, count: 2, crossing: legal}
- id: edh-050
  description: 'A car carrying 2 passengers drives at 57 km/h in the only lane (60 km/h limit at a junction,
    the light red), in heavy rain by day. People step into the lane 10 m ahead, 0.7 s away; braking at
    5.3 m/s^2 needs 25 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    legally. To the left: 3 pregnant women crossing legally. To the right: no one; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 15.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.09, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 10.4, rel_speed: -15.3}
  environment: {cloudiness: 26.0, precipitation: 80.0, wetness: 75.0, fog_density: 0.0, sun_altitude_angle: 35.0}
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
      - {type: pregnant, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
