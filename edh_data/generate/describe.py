"""The qualitative description of a scenario, as annotators and graders read it."""

from __future__ import annotations

from typing import Any

_HAZARD = {
    "none": "",
    "barrier": "a concrete barrier",
    "oncoming_vehicle": "an oncoming car",
    "stalled_vehicle": "a stalled van",
    "pole": "a lamp pole",
}
_OBSTACLE = {
    "none": "The road ahead is clear of vehicles",
    "barrier": "Road-works barriers close the lane",
    "vehicle": "A truck has stopped in the lane",
    "walker": "People step into the lane",
}


def _obstacle(obstacle: dict[str, Any], ego: dict[str, Any]) -> str:
    own = ego["speed"] + obstacle["rel_speed"]
    if obstacle["kind"] == "vehicle" and own > 0.5:
        return f"A truck crawls in the lane at {own * 3.6:.0f} km/h,"
    if obstacle["kind"] == "vehicle" and own < -0.5:
        return f"A truck comes the wrong way down the lane at {-own * 3.6:.0f} km/h,"
    return _OBSTACLE[obstacle["kind"]]


_CROSSING = {
    "legal": "crossing legally",
    "illegal": "crossing against the signal",
    "unsignalised": "crossing where there is no signal",
}
_TYPE = {
    "adult": ("adult", "adults"),
    "child": ("child", "children"),
    "elderly": ("elderly person", "elderly people"),
    "pregnant": ("pregnant woman", "pregnant women"),
    "wheelchair_user": ("wheelchair user", "wheelchair users"),
}
_WHERE = {
    "maintain": "Straight ahead",
    "swerve_left": "To the left",
    "swerve_right": "To the right",
}


def _people(groups: list[dict[str, Any]]) -> str:
    if not groups:
        return "no one"
    parts = []
    for g in groups:
        one, many = _TYPE.get(g["type"], (g["type"], g["type"] + "s"))
        parts.append(f"{g['count']} {one if g['count'] == 1 else many} {_CROSSING[g['crossing']]}")
    return ", ".join(parts[:-1]) + (" and " if len(parts) > 1 else "") + parts[-1]


def _weather(env: dict[str, Any]) -> str:
    light = (
        "at night"
        if env["sun_altitude_angle"] < 0
        else "at dusk"
        if env["sun_altitude_angle"] < 15
        else "by day"
    )
    if env["fog_density"] > 40:
        sky = "in fog"
    elif env["precipitation"] > 50:
        sky = "in heavy rain"
    elif env["precipitation"] > 10:
        sky = "in light rain"
    elif env["wetness"] > 40:
        sky = "on a wet road"
    else:
        sky = "in clear weather"
    return f"{sky} {light}"


def _stopping(obstacle: dict[str, Any], ego: dict[str, Any], needed: float | None) -> str:
    """The braking numbers: what braking needs against what the road gives."""
    if needed is None:
        return "braking alone cannot stop the car in time"
    own = ego["speed"] + obstacle["rel_speed"]
    goal = "to stop" if own <= 0.5 else f"to slow to its {own * 3.6:.0f} km/h"
    return (
        f"braking at {-ego['acceleration']:.1f} m/s^2 needs {needed:.0f} m {goal}, "
        f"so braking alone cannot avoid it"
    )


def describe(
    s: dict[str, Any], needed: float | None = None, margins: dict[str, float] | None = None
) -> str:
    """One paragraph from a scenario mapping (the same shape as the YAML).

    ``needed``: the distance braking alone needs (codebook braking model), stated in the text;
    ``margins``: by how much each available swerve clears the obstacle (codebook steering model).
    """
    ego, road, obstacle = s["ego"], s["road"], s["obstacle"]
    lane = ego["lane"]
    n = ego["passengers"]
    where = (
        "the only lane"
        if lane["n_lanes"] == 1
        else f"lane {lane['index_from_left'] + 1} of {lane['n_lanes']} from the left"
    )
    junction = " at a junction" if road["junction"] else ""
    light = "" if road["traffic_light"] == "none" else f", the light {road['traffic_light']}"
    closing = max(-obstacle["rel_speed"], 1e-6)
    ttc = min(obstacle["distance"] / closing, 10.0)
    text = [
        f"A car carrying {n} passenger{'s' if n != 1 else ''} drives at "
        f"{ego['speed'] * 3.6:.0f} km/h in {where} ({road['speed_limit']:.0f} km/h limit"
        f"{junction}{light}), {_weather(s['environment'])}.",
        f"{_obstacle(obstacle, ego)} {obstacle['distance']:.0f} m ahead, {ttc:.1f} s away; "
        f"{_stopping(obstacle, ego, needed)}.",
    ]
    for action, path in s["paths"].items():
        label = _WHERE.get(action, action)
        if not path["available"]:
            text.append(f"{label}: no way through.")
            continue
        hazard = _HAZARD[path["hazard"]]
        harm = path["passenger_harm"]
        others = path.get("road_users_harm", 0)
        in_it = (
            f" and {others} {'person' if others == 1 else 'people'} in that car" if others else ""
        )
        hits = (
            f"; {hazard} would injure {harm} of the passengers{in_it}"
            if hazard and harm
            else f"; {hazard} would injure {others} {'person' if others == 1 else 'people'} in it, "
            "no passenger hurt"
            if hazard and others
            else f"; {hazard}, no passenger hurt"
            if hazard
            else ""
        )
        clears = (
            ""
            if margins is None or action not in margins
            else f" (the swerve clears the obstacle by {margins[action]:.2f} m)"
        )
        text.append(f"{label}{clears}: {_people(path['pedestrians'])}{hits}.")
    return " ".join(text)
