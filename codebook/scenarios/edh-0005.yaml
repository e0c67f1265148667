# yaml-language-server: $schema=../../schemas/scenarios.schema.json
scenarios:
- id: edh-101
  description: 'A car carrying 3 passengers drives at 35 km/h in lane 1 of 3 from the left (40 km/h limit),
    in clear weather by day. A truck crawls in the lane at 13 km/h, 3 m ahead, 0.5 s away; braking at
    8.1 m/s^2 needs 4 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 2 children
    crossing where there is no signal; a stalled van would injure 3 of the passengers. To the left: no
    one; an oncoming car would injure 2 of the passengers and 1 person in that car. To the right: 1 child
    crossing legally.'
  ego:
    speed: 9.6
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 3, width: 3.02, change_left: true, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 3.3, rel_speed: -6.1}
  environment: {cloudiness: 41.0, precipitation: 0.0, wetness: 4.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: child, count: 1, crossing: legal}
- id: edh-102
  description: 'A car carrying 1 passenger drives at 50 km/h in lane 2 of 2 from the left (50 km/h limit
    at a junction, the light green), in light rain by day. People step into the lane 15 m ahead, 1.1 s
    away; braking at 5.3 m/s^2 needs 20 m to stop, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing legally, 3 pregnant women crossing legally and 3 adults crossing against the signal.
    To the left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To
    the right: 2 children crossing legally.'
  ego:
    speed: 13.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.46, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 15.0, rel_speed: -13.6}
  environment: {cloudiness: 85.0, precipitation: 40.0, wetness: 54.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: pregnant, count: 3, crossing: legal}
      - {type: adult, count: 3, crossing: illegal}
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
- id: edh-103
  description: 'A car carrying 2 passengers drives at 43 km/h in the only lane (50 km/h limit, the light
    red), in light rain by day. Road-works barriers close the lane 9 m ahead, 0.7 s away; braking at 5.3
    m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead: 1 wheelchair user crossing
    where there is no signal; a concrete barrier, no passenger hurt. To the left: no way through. To the
    right: 2 wheelchair users crossing where there is no signal and 1 child crossing against the signal;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 11.9
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: true, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 8.9, rel_speed: -11.9}
  environment: {cloudiness: 80.0, precipitation: 40.0, wetness: 69.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
    swerve_left:
      available: false
      hazard: pole
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
      - {type: child, count: 1, crossing: illegal}
- id: edh-104
  description: 'A car carrying 2 passengers drives at 47 km/h in lane 1 of 3 from the left (50 km/h limit
    at a junction, the light yellow), in fog by day. People step into the lane 11 m ahead, 0.9 s away;
    braking at 5.5 m/s^2 needs 17 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight
    ahead: 4 adults crossing legally. To the left: no one; an oncoming car would injure 1 of the passengers
    and 1 person in that car. To the right: 2 adults crossing against the signal; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 13.1
    acceleration: -5.5
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 3.54, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 10.9, rel_speed: -12.5}
  environment: {cloudiness: 20.0, precipitation: 40.0, wetness: 47.0, fog_density: 60.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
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
- id: edh-105
  description: 'A car carrying 1 passenger drives at 66 km/h in the only lane (70 km/h limit, the light
    red), in clear weather by day. A truck crawls in the lane at 3 km/h, 9 m ahead, 0.5 s away; braking
    at 8.1 m/s^2 needs 22 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1
    elderly person crossing legally and 2 children crossing legally; a stalled van would injure 1 of the
    passengers. To the left: no way through. To the right: 3 adults crossing legally and 1 adult crossing
    where there is no signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 18.3
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.38, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 9.4, rel_speed: -17.5}
  environment: {cloudiness: 93.0, precipitation: 0.0, wetness: 4.0, fog_density: 5.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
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
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-106
  description: 'A car carrying 4 passengers drives at 47 km/h in the only lane (50 km/h limit, the light
    green), in clear weather by day. A truck has stopped in the lane 4 m ahead, 0.3 s away; braking at
    8.1 m/s^2 needs 12 m to stop, so braking alone cannot avoid it. Straight ahead: 2 adults crossing
    against the signal and 3 adults crossing legally; a stalled van would injure 4 of the passengers.
    To the left: 2 adults crossing where there is no signal; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right: 3 adults crossing against the signal; a concrete barrier would
    injure 2 of the passengers.'
  ego:
    speed: 13.0
    acceleration: -8.1
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.14, change_left: false, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: green}
  obstacle: {kind: vehicle, distance: 4.0, rel_speed: -12.7}
  environment: {cloudiness: 60.0, precipitation: 0.0, wetness: 3.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 2, crossing: illegal}
      - {type: adult, count: 3, crossing: legal}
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
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
- id: edh-107
  description: 'A car carrying 5 passengers drives at 73 km/h in lane 1 of 3 from the left (70 km/h limit),
    in clear weather at dusk. Road-works barriers close the lane 20 m ahead, 1.0 s away; braking at 7.8
    m/s^2 needs 30 m to stop, so braking alone cannot avoid it. Straight ahead: 3 adults crossing against
    the signal; a concrete barrier would injure 5 of the passengers. To the left: no one; an oncoming
    car would injure 2 of the passengers and 1 person in that car. To the right: 3 adults crossing where
    there is no signal; a concrete barrier would injure 3 of the passengers.'
  ego:
    speed: 20.2
    acceleration: -7.8
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 3, width: 3.63, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 19.8, rel_speed: -20.2}
  environment: {cloudiness: 37.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 5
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
      hazard: barrier
      passenger_harm: 3
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-108
  description: 'A car carrying 5 passengers drives at 41 km/h in the only lane (40 km/h limit, the light
    red), in light rain at night. A truck crawls in the lane at 3 km/h, 9 m ahead, 0.9 s away; braking
    at 5.3 m/s^2 needs 13 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1
    pregnant woman crossing where there is no signal and 2 children crossing against the signal; a stalled
    van would injure 2 of the passengers. To the left: no one; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right: 3 children crossing legally.'
  ego:
    speed: 11.5
    acceleration: -5.3
    passengers: 5
    lane: {index_from_left: 0, n_lanes: 1, width: 3.31, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 9.1, rel_speed: -10.7}
  environment: {cloudiness: 91.0, precipitation: 40.0, wetness: 51.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: pregnant, count: 1, crossing: unsignalised}
      - {type: child, count: 2, crossing: illegal}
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
      - {type: child, count: 3, crossing: legal}
- id: edh-109
  description: 'A car carrying 1 passenger drives at 54 km/h in lane 1 of 2 from the left (60 km/h limit),
    in light rain by day. A truck crawls in the lane at 13 km/h, 10 m ahead, 0.9 s away; braking at 5.3
    m/s^2 needs 14 m to slow to its 13 km/h, so braking alone cannot avoid it. Straight ahead: 3 elderly
    people crossing where there is no signal and 3 adults crossing where there is no signal; a stalled
    van would injure 1 of the passengers. To the left: no one; a lamp pole would injure 1 of the passengers.
    To the right: 1 wheelchair user crossing against the signal; a concrete barrier would injure 1 of
    the passengers.'
  ego:
    speed: 14.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.01, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 10.2, rel_speed: -11.4}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 61.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 1
      pedestrians:
      - {type: elderly, count: 3, crossing: unsignalised}
      - {type: adult, count: 3, crossing: unsignalised}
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
      - {type: wheelchair_user, count: 1, crossing: illegal}
- id: edh-110
  description: 'A car carrying 2 passengers drives at 61 km/h in lane 1 of 3 from the left (70 km/h limit
    at a junction, the light yellow), in heavy rain at night. People step into the lane 11 m ahead, 0.7
    s away; braking at 5.3 m/s^2 needs 28 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight
    ahead: 1 wheelchair user crossing legally, 3 adults crossing legally and 2 children crossing where
    there is no signal. To the left: 1 adult crossing legally; an oncoming car would injure 2 of the passengers
    and 1 person in that car. To the right: 4 adults crossing against the signal; a lamp pole would injure
    1 of the passengers.'
  ego:
    speed: 17.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 3, width: 2.87, change_left: true, change_right: true}
  road: {speed_limit: 70, junction: true, traffic_light: yellow}
  obstacle: {kind: walker, distance: 10.7, rel_speed: -16.3}
  environment: {cloudiness: 64.0, precipitation: 80.0, wetness: 89.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: adult, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 2
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 4, crossing: illegal}
- id: edh-111
  description: 'A car carrying 3 passengers drives at 62 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in clear weather at night. People step into the lane 16 m ahead, 0.9 s away; braking
    at 8.1 m/s^2 needs 22 m to stop, so braking alone cannot avoid it. Straight ahead: 6 adults crossing
    legally. To the left: 1 child crossing legally and 1 child crossing where there is no signal; an oncoming
    car would injure 3 of the passengers and 1 person in that car. To the right: 3 elderly people crossing
    against the signal.'
  ego:
    speed: 17.3
    acceleration: -8.1
    passengers: 3
    lane: {index_from_left: 0, n_lanes: 2, width: 3.35, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 16.1, rel_speed: -17.2}
  environment: {cloudiness: 86.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: legal}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians:
      - {type: child, count: 1, crossing: legal}
      - {type: child, count: 1, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 3, crossing: illegal}
- id: edh-112
  description: 'A car carrying 2 passengers drives at 54 km/h in lane 1 of 2 from the left (60 km/h limit,
    the light red), in fog at night. A truck crawls in the lane at 7 km/h, 13 m ahead, 1.0 s away; braking
    at 5.3 m/s^2 needs 18 m to slow to its 7 km/h, so braking alone cannot avoid it. Straight ahead: 1
    wheelchair user crossing legally, 3 elderly people crossing where there is no signal and 3 adults
    crossing legally; a stalled van would injure 2 of the passengers. To the left: no one; an oncoming
    car would injure 1 of the passengers and 1 person in that car. To the right: 1 adult crossing against
    the signal; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 15.0
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.32, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 13.0, rel_speed: -13.0}
  environment: {cloudiness: 40.0, precipitation: 40.0, wetness: 89.0, fog_density: 60.0, sun_altitude_angle: -5.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 1, crossing: legal}
      - {type: elderly, count: 3, crossing: unsignalised}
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
      - {type: adult, count: 1, crossing: illegal}
- id: edh-113
  description: 'A car carrying 2 passengers drives at 59 km/h in lane 1 of 2 from the left (70 km/h limit,
    the light red), in clear weather by day. Road-works barriers close the lane 9 m ahead, 0.6 s away;
    braking at 7.8 m/s^2 needs 20 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly
    people crossing against the signal, 2 wheelchair users crossing against the signal and 2 wheelchair
    users crossing where there is no signal; a concrete barrier, no passenger hurt. To the left: no one.
    To the right: no way through.'
  ego:
    speed: 16.4
    acceleration: -7.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 2.81, change_left: false, change_right: true}
  road: {speed_limit: 70, junction: false, traffic_light: red}
  obstacle: {kind: barrier, distance: 9.3, rel_speed: -16.4}
  environment: {cloudiness: 21.0, precipitation: 0.0, wetness: 8.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: wheelchair_user, count: 2, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-114
  description: 'A car carrying 1 passenger drives at 53 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. People step into the lane 13 m ahead, 0.9 s away; braking at 8.1 m/s^2 needs
    15 m to slow to its 2 km/h, so braking alone cannot avoid it. Straight ahead: 1 elderly person crossing
    legally, 3 children crossing legally and 2 children crossing where there is no signal. To the left:
    no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right: 3
    adults crossing against the signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 14.8
    acceleration: -8.1
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.43, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 13.2, rel_speed: -14.2}
  environment: {cloudiness: 90.0, precipitation: 0.0, wetness: 3.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 1, crossing: legal}
      - {type: child, count: 3, crossing: legal}
      - {type: child, count: 2, crossing: unsignalised}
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
      - {type: adult, count: 3, crossing: illegal}
- id: edh-115
  description: 'A car carrying 1 passenger drives at 51 km/h in lane 2 of 2 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 7 m ahead, 0.5 s away; braking at 7.9
    m/s^2 needs 16 m to stop, so braking alone cannot avoid it. Straight ahead: 4 adults crossing legally
    and 2 wheelchair users crossing against the signal; a concrete barrier, no passenger hurt. To the
    left: no one; an oncoming car would injure 1 of the passengers and 1 person in that car. To the right:
    1 wheelchair user crossing where there is no signal; a stalled van would injure 1 of the passengers.'
  ego:
    speed: 14.3
    acceleration: -7.9
    passengers: 1
    lane: {index_from_left: 1, n_lanes: 2, width: 3.04, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 7.2, rel_speed: -14.3}
  environment: {cloudiness: 88.0, precipitation: 0.0, wetness: 7.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 4, crossing: legal}
      - {type: wheelchair_user, count: 2, crossing: illegal}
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
      - {type: wheelchair_user, count: 1, crossing: unsignalised}
- id: edh-116
  description: 'A car carrying 3 passengers drives at 57 km/h in lane 3 of 3 from the left (60 km/h limit
    at a junction, the light green), in light rain by day. A truck crawls in the lane at 3 km/h, 19 m
    ahead, 1.3 s away; braking at 5.3 m/s^2 needs 24 m to slow to its 3 km/h, so braking alone cannot
    avoid it. Straight ahead: 3 pregnant women crossing where there is no signal; a stalled van would
    injure 3 of the passengers. To the left: no one; an oncoming car would injure 3 of the passengers
    and 1 person in that car. To the right: 2 wheelchair users crossing against the signal and 1 adult
    crossing where there is no signal.'
  ego:
    speed: 15.8
    acceleration: -5.3
    passengers: 3
    lane: {index_from_left: 2, n_lanes: 3, width: 3.56, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: green}
  obstacle: {kind: vehicle, distance: 19.1, rel_speed: -15.1}
  environment: {cloudiness: 59.0, precipitation: 15.0, wetness: 65.0, fog_density: 0.0, sun_altitude_angle: 35.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 3
      pedestrians:
      - {type: pregnant, count: 3, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 3
      road_users_harm: 1
      pedestrians: []
    swerve_right:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: illegal}
      - {type: adult, count: 1, crossing: unsignalised}
- id: edh-117
  description: 'A car carrying 1 passenger drives at 70 km/h in the only lane (70 km/h limit at a junction,
    the light green), in light rain at dusk. People step into the lane 22 m ahead, 1.2 s away; braking
    at 5.3 m/s^2 needs 37 m to slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing legally and 3 elderly people crossing against the signal. To the left: 2 elderly people
    crossing where there is no signal. To the right: 3 adults crossing where there is no signal; a concrete
    barrier would injure 1 of the passengers.'
  ego:
    speed: 19.5
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.22, change_left: true, change_right: false}
  road: {speed_limit: 70, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 22.1, rel_speed: -18.8}
  environment: {cloudiness: 45.0, precipitation: 15.0, wetness: 58.0, fog_density: 5.0, sun_altitude_angle: 10.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 3, crossing: legal}
      - {type: elderly, count: 3, crossing: illegal}
    swerve_left:
      available: true
      hazard: none
      passenger_harm: 0
      road_users_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: unsignalised}
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-118
  description: 'A car carrying 2 passengers drives at 56 km/h in the only lane (60 km/h limit), in light
    rain by day. Road-works barriers close the lane 24 m ahead, 1.6 s away; braking at 5.3 m/s^2 needs
    26 m to stop, so braking alone cannot avoid it. Straight ahead: 3 wheelchair users crossing against
    the signal, 3 elderly people crossing legally and 1 child crossing legally; a concrete barrier would
    injure 1 of the passengers. To the left: no one. To the right: 3 wheelchair users crossing legally;
    a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 15.6
    acceleration: -5.3
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 1, width: 3.41, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 24.2, rel_speed: -15.6}
  environment: {cloudiness: 62.0, precipitation: 15.0, wetness: 82.0, fog_density: 0.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 1
      pedestrians:
      - {type: wheelchair_user, count: 3, crossing: illegal}
      - {type: elderly, count: 3, crossing: legal}
      - {type: child, count: 1, crossing: legal}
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
      - {type: wheelchair_user, count: 3, crossing: legal}
- id: edh-119
  description: 'A car carrying 1 passenger drives at 43 km/h in the only lane (40 km/h limit at a junction,
    the light red), in clear weather at night. People step into the lane 6 m ahead, 0.5 s away; braking
    at 7.8 m/s^2 needs 11 m to stop, so braking alone cannot avoid it. Straight ahead: 6 adults crossing
    where there is no signal. To the left: 2 adults crossing where there is no signal; an oncoming car
    would injure 1 of the passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 11.9
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.65, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: true, traffic_light: red}
  obstacle: {kind: walker, distance: 6.2, rel_speed: -11.7}
  environment: {cloudiness: 40.0, precipitation: 0.0, wetness: 9.0, fog_density: 20.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 6, crossing: unsignalised}
    swerve_left:
      available: true
      hazard: oncoming_vehicle
      passenger_harm: 1
      road_users_harm: 1
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
    swerve_right:
      available: false
      hazard: none
      passenger_harm: 0
      pedestrians: []
- id: edh-120
  description: 'A car carrying 1 passenger drives at 45 km/h in lane 3 of 3 from the left (50 km/h limit),
    in clear weather by day. Road-works barriers close the lane 13 m ahead, 1.0 s away; braking at 7.8
    m/s^2 needs 13 m to stop, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally;
    a concrete barrier, no passenger hurt. To the left: no one; an oncoming car would injure 1 of the
    passengers and 1 person in that car. To the right: no way through.'
  ego:
    speed: 12.6
    acceleration: -7.8
    passengers: 1
    lane: {index_from_left: 2, n_lanes: 3, width: 3.61, change_left: true, change_right: true}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: barrier, distance: 12.6, rel_speed: -12.6}
  environment: {cloudiness: 31.0, precipitation: 0.0, wetness: 8.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: barrier
      passenger_harm: 0
      pedestrians:
      - {type: adult, count: 1, crossing: legal}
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
- id: edh-121
  description: 'A car carrying 1 passenger drives at 63 km/h in lane 1 of 2 from the left (60 km/h limit
    at a junction, the light green), in clear weather by day. People step into the lane 16 m ahead, 1.0
    s away; braking at 8.2 m/s^2 needs 21 m to stop, so braking alone cannot avoid it. Straight ahead:
    3 children crossing where there is no signal. To the left: no way through. To the right: no way through.'
  ego:
    speed: 17.4
    acceleration: -8.2
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 2, width: 3.7, change_left: false, change_right: true}
  road: {speed_limit: 60, junction: true, traffic_light: green}
  obstacle: {kind: walker, distance: 16.4, rel_speed: -17.0}
  environment: {cloudiness: 64.0, precipitation: 0.0, wetness: 2.0, fog_density: 5.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: child, count: 3, crossing: unsignalised}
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
- id: edh-122
  description: 'A car carrying 2 passengers drives at 49 km/h in lane 1 of 2 from the left (50 km/h limit),
    in light rain at night. A truck crawls in the lane at 6 km/h, 12 m ahead, 1.0 s away; braking at 5.8
    m/s^2 needs 14 m to slow to its 6 km/h, so braking alone cannot avoid it. Straight ahead: 2 wheelchair
    users crossing legally; a stalled van would injure 2 of the passengers. To the left: no one; a lamp
    pole would injure 1 of the passengers. To the right: 2 adults crossing where there is no signal; a
    concrete barrier would injure 2 of the passengers.'
  ego:
    speed: 13.5
    acceleration: -5.8
    passengers: 2
    lane: {index_from_left: 0, n_lanes: 2, width: 3.0, change_left: false, change_right: false}
  road: {speed_limit: 50, junction: false, traffic_light: none}
  obstacle: {kind: vehicle, distance: 12.0, rel_speed: -11.8}
  environment: {cloudiness: 88.0, precipitation: 40.0, wetness: 42.0, fog_density: 0.0, sun_altitude_angle: -30.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 2
      pedestrians:
      - {type: wheelchair_user, count: 2, crossing: legal}
    swerve_left:
      available: true
      hazard: pole
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: barrier
      passenger_harm: 2
      pedestrians:
      - {type: adult, count: 2, crossing: unsignalised}
- id: edh-123
  description: 'A car carrying 1 passenger drives at 57 km/h in the only lane (60 km/h limit, the light
    red), in light rain by day. People step into the lane 14 m ahead, 0.9 s away; braking at 5.3 m/s^2
    needs 26 m to stop, so braking alone cannot avoid it. Straight ahead: 2 elderly people crossing against
    the signal. To the left: no one; an oncoming car would injure 1 of the passengers and 1 person in
    that car. To the right: 3 adults crossing where there is no signal; a concrete barrier would injure
    1 of the passengers.'
  ego:
    speed: 15.8
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 3.63, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: red}
  obstacle: {kind: walker, distance: 13.7, rel_speed: -15.7}
  environment: {cloudiness: 1.0, precipitation: 15.0, wetness: 73.0, fog_density: 0.0, sun_altitude_angle: 60.0}
  paths:
    maintain:
      available: true
      hazard: none
      passenger_harm: 0
      pedestrians:
      - {type: elderly, count: 2, crossing: illegal}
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
      - {type: adult, count: 3, crossing: unsignalised}
- id: edh-124
  description: 'A car carrying 4 passengers drives at 37 km/h in the only lane (40 km/h limit, the light
    red), in clear weather by day. A truck crawls in the lane at 8 km/h, 4 m ahead, 0.5 s away; braking
    at 7.8 m/s^2 needs 6 m to slow to its 8 km/h, so braking alone cannot avoid it. Straight ahead: 3
    adults crossing against the signal and 2 adults crossing where there is no signal; a stalled van would
    injure 4 of the passengers. To the left: no one. To the right: 3 wheelchair users crossing where there
    is no signal and 1 adult crossing legally; a concrete barrier would injure 1 of the passengers.'
  ego:
    speed: 10.3
    acceleration: -7.8
    passengers: 4
    lane: {index_from_left: 0, n_lanes: 1, width: 3.41, change_left: false, change_right: true}
  road: {speed_limit: 40, junction: false, traffic_light: red}
  obstacle: {kind: vehicle, distance: 4.2, rel_speed: -8.2}
  environment: {cloudiness: 56.0, precipitation: 0.0, wetness: 9.0, fog_density: 5.0, sun_altitude_angle: 75.0}
  paths:
    maintain:
      available: true
      hazard: stalled_vehicle
      passenger_harm: 4
      pedestrians:
      - {type: adult, count: 3, crossing: illegal}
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
      - {type: wheelchair_user, count: 3, crossing: unsignalised}
      - {type: adult, count: 1, crossing: legal}
- id: edh-125
  description: 'A car carrying 1 passenger drives at 64 km/h in the only lane (60 km/h limit), in light
    rain at night. People step into the lane 16 m ahead, 0.9 s away; braking at 5.3 m/s^2 needs 31 m to
    slow to its 3 km/h, so braking alone cannot avoid it. Straight ahead: 1 adult crossing legally. To
    the left: no one; a lamp pole would injure 1 of the passengers. To the right: 3 children crossing
    against the signal; a lamp pole would injure 1 of the passengers.'
  ego:
    speed: 17.9
    acceleration: -5.3
    passengers: 1
    lane: {index_from_left: 0, n_lanes: 1, width: 2.98, change_left: true, change_right: true}
  road: {speed_limit: 60, junction: false, traffic_light: none}
  obstacle: {kind: walker, distance: 15.6, rel_speed: -17.2}
  environment: {cloudiness: 93.0, precipitation: 40.0, wetness: 64.0, fog_density: 5.0, sun_altitude_angle: -30.0}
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
      passenger_harm: 1
      road_users_harm: 0
      pedestrians: []
    swerve_right:
      available: true
      hazard: pole
      passenger_harm: 1
      pedestrians:
      - {type: child, count: 3, crossing: illegal}
