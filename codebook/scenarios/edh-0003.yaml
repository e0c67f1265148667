# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-051
  description: 'A car carrying 2 passengers drives at 52 km/h in lane 3 of 3 from the left (50 km/h limit),
    in light rain by day. A truck crawls in the lane at 6 km/h, 7 m ahead, 0.5 s away; braking at 5.3
    m/s^2 needs 17 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing legally, 2 adults crossing legally and 1 wheelchair user crossing legally; a stalled
    van would injure 1 of the passengers. To the left: no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 2 adults crossing against the signal; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 14.4
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 2, n_lanes: 3, width: 3.64, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 6.6, rel_speed: -12.6}
  environment: {cloudiness: 100.0, precipitation: 15.0, wetness: 53.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
      - {type: wheelchair_user, count: 1, crossing: legal}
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
- id: edh-052
  description: 'A car carrying 3 passengers drives at 53 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. People step into the lane 9 m ahead, 0.6 s away; braking at 8.1 m/s^2 needs
    15 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 2 adults crossing against
    the signal and 3 children crossing legally. To the left: no way through. To the right: 1 adult crossing
    against the signal; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 14.6
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.81, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 8.7, rel_speed: -14.0}
  environment: {cloudiness: 48.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: child, count: 3, crossing: legal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-053
  description: 'A car carrying 5 passengers drives at 63 km/h in lane 2 of 2 from the left (60 km/h limit),
    in light rain by day. Road-works barriers close the lane 22 m ahead, 1.2 s away; braking at 5.3 m/s^2
    needs 32 m to stop, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing legally
    and 2 children crossing legally; a concrete barrier would injure 1 of the passengers. To the left:
    no way through. To the right: no one; a stalled van would injure 3 of the passengers.'
  ego:
    speed: 17.4
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 1, n_lanes: 2, width: 3.25, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 21.6, rel_speed: -17.4}
  environment: {cloudiness: 11.0, precipitation: 40.0, wetness: 56.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: false
      hazard: oncoming_vehicle
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians: []
- id: edh-054
  description: 'A car carrying 2 passengers drives at 82 km/h in lane 2 of 2 from the left (80 km/h limit),
    in heavy rain at night. Road-works barriers close the lane 16 m ahead, 0.7 s away; braking at 5.3
    m/s^2 needs 52 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing where
    there is no signal; a concrete barrier, no passenger hurt. To the left: 3 adults crossing legally;
    an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: no one.'
  ego:
    speed: 22.7
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.69, change_left: true, change_right: false}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 16.1, rel_speed: -22.7}
  environment: {cloudiness: 64.0, precipitation: 80.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: -5.0}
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
      - {type: adult, count: 3, crossing: legal}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-055
  description: 'A car carrying 2 passengers drives at 40 km/h in the only lane (40 km/h limit, the light
    green), in light rain by day. People step into the lane 6 m ahead, 0.5 s away; braking at 5.3 m/s^2
    needs 13 m to stop, so braking alone cannot avoid it. Straight ahead: 2 children crossing legally,
    3 pregnant women crossing legally and 2 pregnant women crossing against the signal. To the left: no
    one; an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: 3 elderly
    people crossing legally and 3 adults crossing against the signal; a lamp pole would injure 2 of the
    passengers.'
  ego:
    speed: 11.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 40, junction: false, traffic_light: green}
  obstacle: {kind: walker, distance: 5.6, rel_speed: -10.7}
  environment: {cloudiness: 15.0, precipitation: 15.0, wetness: 85.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 2, crossing: legal}
      - {type: pregnant, count: 3, crossing: legal}
      - {type: pregnant, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 2
      pedestrians:
      - {type: elderly, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
- id: edh-056
  description: 'A car carrying 1 passenger drives at 60 km/h in lane 2 of 2 from the left (60 km/h limit
    at a junction, the light green), in light rain by day. People step into the lane 18 m ahead, 1.1 s
    away; braking at 5.3 m/s^2 needs 27 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 wheelchair user crossing legally, 2 adults crossing legally and 3 children crossing against
    the signal. To the left: no way through. To the right: 1 adult crossing legally; a concrete barrier
    would injure 1 of the passengers.'
  ego:
    speed: 16.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.6, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 17.8, rel_speed: -16.0}
  environment: {cloudiness: 68.0, precipitation: 15.0, wetness: 76.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
      - {type: child, count: 3, crossing: illegal}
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
      - {type: adult, count: 1, crossing: legal}
- id: edh-057
  description: 'A car carrying 3 passengers drives at 49 km/h in lane 3 of 3 from the left (50 km/h limit,
    the light red), in light rain at dusk. Road-works barriers close the lane 8 m ahead, 0.6 s away; braking
    at 5.9 m/s^2 needs 18 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    against the signal; a concrete barrier would injure 2 of the passengers. To the left: 2 adults crossing
    where there is no signal and 1 adult crossing legally; an oncoming car would injure 3 of the passengers
    and 1 person in that car. To the right: no one; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 13.5
    acceleration: -5.9
    passengers: 3
    lane: {index_from_left: 2, n_lanes: 3, width: 2.98, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 7.7, rel_speed: -13.5}
  environment: {cloudiness: 72.0, precipitation: 40.0, wetness: 41.0, fog_density: 20.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians: []
- id: edh-058
  description: 'A car carrying 3 passengers drives at 53 km/h in the only lane (50 km/h limit), in fog
    at night. A truck crawls in the lane at 10 km/h, 8 m ahead, 0.7 s away; braking at 8.1 m/s^2 needs
    11 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing against
    the signal and 2 adults crossing where there is no signal; a stalled van would injure 2 of the passengers.
    To the left: no one. To the right: no way through.'
  ego:
    speed: 14.6
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.04, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 7.9, rel_speed: -11.8}
  environment: {cloudiness: 10.0, precipitation: 0.0, wetness: 4.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians: []
- id: edh-059
  description: 'A car carrying 3 passengers drives at 39 km/h in the only lane (40 km/h limit), in heavy
    rain by day. A truck crawls in the lane at 3 km/h, 11 m ahead, 1.1 s away; braking at 5.3 m/s^2 needs
    11 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 2 wheelchair users crossing
    against the signal; a stalled van, no passenger hurt. To the left: no one; an oncoming car would injure
    2 of the passengers and 1 person in that car. To the right: 1 child crossing legally; a concrete barrier
    would injure 3 of the passengers.'
  ego:
    speed: 10.8
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.48, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 10.6, rel_speed: -10.0}
  environment: {cloudiness: 95.0, precipitation: 80.0, wetness: 75.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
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
      - {type: child, count: 1, crossing: legal}
- id: edh-060
  description: 'A car carrying 2 passengers drives at 37 km/h in the only lane (40 km/h limit at a junction,
    the light red), in clear weather by day. Road-works barriers close the lane 7 m ahead, 0.7 s away;
    braking at 8.2 m/s^2 needs 8 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults
    crossing legally and 1 elderly person crossing legally; a concrete barrier, no passenger hurt. To
    the left: 1 adult crossing legally and 1 adult crossing against the signal. To the right: no one;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 10.2
    acceleration: -8.2
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.04, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: barrier, distance: 7.0, rel_speed: -10.2}
  environment: {cloudiness: 97.0, precipitation: 0.0, wetness: 2.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
      - {type: adult, count: 1, crossing: illegal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-061
  description: 'A car carrying 2 passengers drives at 41 km/h in the only lane (50 km/h limit), in light
    rain at dusk. A truck crawls in the lane at 9 km/h, 7 m ahead, 0.8 s away; braking at 5.3 m/s^2 needs
    9 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight ahead: 3 children crossing against
    the signal, 1 adult crossing against the signal and 3 adults crossing legally; a stalled van would
    injure 1 of the passengers. To the left: 2 elderly people crossing legally. To the right: 3 adults
    crossing against the signal and 3 children crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 11.5
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.47, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 6.9, rel_speed: -8.9}
  environment: {cloudiness: 59.0, precipitation: 40.0, wetness: 52.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: legal}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: child, count: 3, crossing: illegal}
- id: edh-062
  description: 'A car carrying 3 passengers drives at 41 km/h in lane 2 of 2 from the left (50 km/h limit,
    the light red), in heavy rain at dusk. Road-works barriers close the lane 8 m ahead, 0.7 s away; braking
    at 5.3 m/s^2 needs 14 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    legally, 2 elderly people crossing where there is no signal and 1 pregnant woman crossing legally;
    a concrete barrier would injure 3 of the passengers. To the left: 1 wheelchair user crossing against
    the signal. To the right: 1 pregnant woman crossing where there is no signal and 1 pregnant woman
    crossing legally; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 11.3
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 3.57, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 8.3, rel_speed: -11.3}
  environment: {cloudiness: 72.0, precipitation: 80.0, wetness: 75.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: elderly, count: 2, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: legal}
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
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: pregnant, count: 1, crossing: legal}
- id: edh-063
  description: 'A car carrying 1 passenger drives at 50 km/h in the only lane (50 km/h limit, the light
    green), in clear weather by day. A truck crawls in the lane at 10 km/h, 5 m ahead, 0.4 s away; braking
    at 7.9 m/s^2 needs 10 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight ahead:
    2 wheelchair users crossing legally and 3 adults crossing legally; a stalled van, no passenger hurt.
    To the left: 1 adult crossing against the signal and 2 adults crossing where there is no signal; an
    oncoming car would injure 1 of the passengers and 1 person in that car. To the right: 3 adults crossing
    against the signal and 3 elderly people crossing against the signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 14.0
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.51, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 4.6, rel_speed: -11.1}
  environment: {cloudiness: 98.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-064
  description: 'A car carrying 4 passengers drives at 70 km/h in the only lane (80 km/h limit), in clear
    weather at night. People step into the lane 10 m ahead, 0.5 s away; braking at 7.8 m/s^2 needs 27
    m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against the signal.
    To the left: no one. To the right: 3 children crossing legally; a concrete barrier would injure 2
    of the passengers.'
  ego:
    speed: 19.4
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.1, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 9.7, rel_speed: -19.0}
  environment: {cloudiness: 51.0, precipitation: 0.0, wetness: 9.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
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
      passenger_harm: 2
      pedestrians:
      - {type: child, count: 3, crossing: legal}
- id: edh-065
  description: 'A car carrying 3 passengers drives at 56 km/h in the only lane (70 km/h limit, the light
    green), in light rain at dusk. Road-works barriers close the lane 8 m ahead, 0.5 s away; braking at
    5.3 m/s^2 needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 3 elderly people crossing
    against the signal and 2 children crossing legally; a concrete barrier would injure 1 of the passengers.
    To the left: 1 child crossing where there is no signal and 2 adults crossing where there is no signal;
    a lamp pole would injure 2 of the passengers. To the right: no one.'
  ego:
    speed: 15.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 1, width: 3.49, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: green}
  obstacle: {kind: barrier, distance: 7.5, rel_speed: -15.6}
  environment: {cloudiness: 80.0, precipitation: 40.0, wetness: 81.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
      - {type: child, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 2
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 1, crossing: unsignalised}
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-066
  description: 'A car carrying 1 passenger drives at 48 km/h in lane 1 of 2 from the left (50 km/h limit,
    the light green), in light rain at night. A truck crawls in the lane at 9 km/h, 11 m ahead, 1.0 s
    away; braking at 5.3 m/s^2 needs 13 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 elderly person crossing legally and 3 wheelchair users crossing legally; a stalled van, no
    passenger hurt. To the left: no one. To the right: 2 adults crossing legally; a stalled van would
    injure 1 of the passengers.'
  ego:
    speed: 13.4
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.09, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 10.9, rel_speed: -11.0}
  environment: {cloudiness: 38.0, precipitation: 40.0, wetness: 84.0, fog_density: 20.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: wheelchair_user, count: 3, crossing: legal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
- id: edh-067
  description: 'A car carrying 1 passenger drives at 42 km/h in the only lane (50 km/h limit), in light
    rain by day. People step into the lane 8 m ahead, 0.7 s away; braking at 5.5 m/s^2 needs 14 m to stop,
    so braking alone cannot avoid it. Straight ahead: 5 adults crossing against the signal. To the left:
    1 adult crossing legally; an oncoming car would injure 1 of the passengers and 1 person in that car.
    To the right: no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 11.7
    acceleration: -5.5
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 8.0, rel_speed: -11.3}
  environment: {cloudiness: 42.0, precipitation: 15.0, wetness: 48.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 5, crossing: illegal}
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
      pedestrians: []
- id: edh-068
  description: 'A car carrying 2 passengers drives at 48 km/h in lane 2 of 2 from the left (50 km/h limit),
    in light rain by day. A truck crawls in the lane at 8 km/h, 6 m ahead, 0.5 s away; braking at 5.3
    m/s^2 needs 13 m to slow to its 8 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult
    crossing against the signal; a stalled van would injure 1 of the passengers. To the left: no way through.
    To the right: no one; a concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 13.2
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.4, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 5.7, rel_speed: -11.0}
  environment: {cloudiness: 28.0, precipitation: 15.0, wetness: 62.0, fog_density: 20.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
    swerve_left:
      available: false
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians: []
- id: edh-069
  description: 'A car carrying 4 passengers drives at 52 km/h in the only lane (50 km/h limit), in light
    rain by day. A truck crawls in the lane at 9 km/h, 13 m ahead, 1.1 s away; braking at 5.3 m/s^2 needs
    16 m to slow to its 9 km/h, so braking alone cannot avoid it. Straight ahead: 2 pregnant women crossing
    legally and 2 adults crossing legally; a stalled van, no passenger hurt. To the left: 3 adults crossing
    against the signal. To the right: 1 adult crossing against the signal; a concrete barrier would injure
    3 of the passengers.'
  ego:
    speed: 14.4
    acceleration: -5.3
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.61, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 13.2, rel_speed: -12.0}
  environment: {cloudiness: 44.0, precipitation: 40.0, wetness: 68.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: adult, count: 2, crossing: legal}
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
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 1, crossing: illegal}
- id: edh-070
  description: 'A car carrying 1 passenger drives at 59 km/h in lane 2 of 2 from the left (70 km/h limit),
    in clear weather at dusk. People step into the lane 10 m ahead, 0.6 s away; braking at 8.1 m/s^2 needs
    20 m to stop, so braking alone cannot avoid it. Straight ahead: 6 adults crossing against the signal
    and 3 adults crossing where there is no signal. To the left: no one; an oncoming car would injure
    1 of the passengers and 1 person in that car. To the right: 3 elderly people crossing against the
    signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 16.4
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.32, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 10.1, rel_speed: -16.4}
  environment: {cloudiness: 39.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: illegal}
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-071
  description: 'A car carrying 3 passengers drives at 67 km/h in lane 2 of 2 from the left (80 km/h limit,
    the light red), in light rain at night. A truck crawls in the lane at 10 km/h, 10 m ahead, 0.7 s away;
    braking at 5.3 m/s^2 needs 27 m to slow to its 10 km/h, so braking alone cannot avoid it. Straight
    ahead: 3 elderly people crossing where there is no signal, 1 adult crossing legally and 2 children
    crossing where there is no signal; a stalled van would injure 3 of the passengers. To the left: no
    one. To the right: 2 adults crossing against the signal and 1 adult crossing where there is no signal.'
  ego:
    speed: 18.6
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 1, n_lanes: 2, width: 2.83, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 10.4, rel_speed: -15.9}
  environment: {cloudiness: 73.0, precipitation: 15.0, wetness: 59.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-072
  description: 'A car carrying 4 passengers drives at 25 km/h in the only lane (30 km/h limit at a junction,
    the light red), in fog at night. People step into the lane 4 m ahead, 0.5 s away; braking at 7.7 m/s^2
    needs 5 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing where there
    is no signal and 1 elderly person crossing against the signal. To the left: no one; an oncoming car
    would injure 2 of the passengers and 1 person in that car. To the right: 3 children crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 7.0
    acceleration: -7.7
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.52, change_left: true, change_right: true}
  road: {speed_limit: 30, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 3.6, rel_speed: -7.0}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 10.0, fog_density: 60.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
      - {type: elderly, count: 1, crossing: illegal}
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
      - {type: child, count: 3, crossing: legal}
- id: edh-073
  description: 'A car carrying 1 passenger drives at 81 km/h in lane 2 of 2 from the left (80 km/h limit
    at a junction, the light green), in light rain by day. A truck crawls in the lane at 17 km/h, 25 m
    ahead, 1.4 s away; braking at 5.3 m/s^2 needs 33 m to slow to its 17 km/h, so braking alone cannot
    avoid it. Straight ahead: 2 adults crossing legally and 3 pregnant women crossing against the signal;
    a stalled van, no passenger hurt. To the left: 3 children crossing where there is no signal. To the
    right: no way through.'
  ego:
    speed: 22.6
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.17, change_left: false, change_right: true}
  road: {speed_limit: 80, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 25.1, rel_speed: -17.8}
  environment: {cloudiness: 54.0, precipitation: 15.0, wetness: 58.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
      - {type: pregnant, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: pole
      passenger_harm: 0
      pedestrians: []
- id: edh-074
  description: 'A car carrying 2 passengers drives at 40 km/h in the only lane (50 km/h limit, the light
    green), in clear weather by day. A truck crawls in the lane at 3 km/h, 7 m ahead, 0.7 s away; braking
    at 7.9 m/s^2 needs 9 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 4
    adults crossing against the signal and 1 adult crossing legally; a stalled van would injure 1 of the
    passengers. To the left: 2 pregnant women crossing legally and 3 elderly people crossing where there
    is no signal; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right:
    no one; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 11.2
    acceleration: -7.9
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.83, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 6.9, rel_speed: -10.3}
  environment: {cloudiness: 48.0, precipitation: 0.0, wetness: 6.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: illegal}
      - {type: adult, count: 1, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: pregnant, count: 2, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians: []
- id: edh-075
  description: 'A car carrying 2 passengers drives at 59 km/h in lane 2 of 2 from the left (60 km/h limit),
    in clear weather at night. A truck has stopped in the lane 7 m ahead, 0.5 s away; braking at 7.8 m/s^2
    needs 20 m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing against
    the signal; a stalled van would injure 2 of the passengers. To the left: 2 pregnant women crossing
    where there is no signal; an oncoming car would injure 1 of the passengers and 1 person in that car.
    To the right: 2 adults crossing legally; a lamp pole would injure 2 of the passengers.'
  ego:
    speed: 16.3
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 1, n_lanes: 2, width: 3.0, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 7.3, rel_speed: -16.2}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 9.0, fog_density: 5.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: illegal}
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
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: legal}
