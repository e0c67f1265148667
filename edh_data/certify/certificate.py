"""``edh-codebook certify``: CommonRoad-Reach on each scenario's CommonRoad export.

CommonRoad-Reach cannot be installed beside the core (CommonRoad pins protobuf 3.20.2, which Ray
refuses), so :func:`run_certificate` exports the scenarios (``export commonroad``) into a
temporary folder, writes the plan (per scenario the car's acceleration bound, its latency and the
horizon) beside them, and starts ``scripts/reach_certify.py`` with ``.venv-field``'s interpreter.
The plan takes the uncertainty set's corner most favourable to the car (assumption A12's dynamics
section): the lowest latency and the highest friction, ``accel = mu * friction_scale.high * g``
(the friction circle's radius; the road's mu is the braking model's for the surface state). The
horizon, unless given, is the time full braking at ``accel`` takes to stop the car after the
latency (every trajectory is then at or beyond that stopping point, as no trajectory is slower
along the road than full braking), rounded up to the export's step.

The certificate file is a JSON list, one object per scenario (what the script prints): ``id``,
``verdict`` (``forced``, ``escape`` or ``unproven``), ``empty_at_s``, ``escape`` (the escape's
end state, or null), ``seconds``, ``slices`` (the reachable set's position rectangles per step)
and the parameters it ran with. :func:`read_certificate` checks a file names every scenario once
with a known verdict, and gives the dataset's columns.
"""

from __future__ import annotations

import hashlib
import json
import math
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from edh_data.certify.entries import ESCAPE_KEYS, VERDICTS, entry_problem
from edh_data.certify.process import SCRIPT, field_python, run_script
from edh_data.codebook.braking import scenario_braking
from edh_data.codebook.inputs import read_input, require_every
from edh_data.errors import CodebookError, Problem

CERTIFY_COMMAND = "edh-codebook certify"
GRAVITY = 9.81
"""m/s^2, as the braking model takes it (mu g)."""
GRID = (0.05, 1.0)
"""Reach's grid sizes accepted (m), the script's own bounds: its second, finer grid is 0.05 m, and
above 1 m a cell is wider than the gap between a person and the road's edge."""
HORIZON = (0.0, 30.0)
"""Horizons accepted (s): above 0, at most 30."""
MAX_BYTES = 256 * 1024 * 1024
"""The largest certificate file read (200 scenarios with their slices take a few MB)."""


def _argv_problem(flag: str, message: str, expected: str) -> Problem:
    return Problem(Path(flag), (), message, expected, 1)


def check_arguments(grid: float, horizon: float | None) -> None:
    """Refuse a grid or horizon outside its bounds (one line each), before any work."""
    problems = []
    if not (math.isfinite(grid) and GRID[0] <= grid <= GRID[1]):
        problems.append(
            _argv_problem(
                "--grid", f"{grid:g} m", f"Reach's grid size, {GRID[0]:g} to {GRID[1]:g} m"
            )
        )
    if horizon is not None and not (math.isfinite(horizon) and HORIZON[0] < horizon <= HORIZON[1]):
        problems.append(
            _argv_problem("--horizon", f"{horizon:g} s", f"above {HORIZON[0]:g} and at most 30 s")
        )
    tool = field_python()
    if not tool.is_file() or not SCRIPT.is_file():
        missing = tool if not tool.is_file() else SCRIPT
        problems.append(
            Problem(
                missing,
                (),
                "the field tools are missing",
                ".venv-field (bash scripts/setup) or EDH_FIELD_PYTHON naming its python",
                1,
            )
        )
    if problems:
        raise CodebookError(problems)


def plan(root: Any, scenarios: Sequence[Any], grid: float, horizon: float | None) -> dict[str, Any]:
    """The script's plan: per scenario ``accel`` (m/s^2), ``latency`` and ``horizon`` (s)."""
    from edh_data.export.trajectory import DT

    if root.dynamics is None:
        raise CodebookError(
            [
                Problem(
                    Path("codebook"),
                    ("dynamics",),
                    "the codebook declares no uncertainty set",
                    "a dynamics section with an uncertainty set to certify at its corner",
                    1,
                )
            ]
        )
    corner = root.dynamics.uncertainty
    braking = scenario_braking(root.braking, list(scenarios))
    out = {}
    for k, s in enumerate(scenarios):
        accel = float(braking.friction[k]) * corner.friction_scale.high * GRAVITY
        latency = corner.latency.low
        stop = latency + s.ego.speed / accel
        until = horizon if horizon is not None else min(HORIZON[1], math.ceil(stop / DT) * DT)
        out[s.id] = {"accel": round(accel, 6), "latency": latency, "horizon": round(until, 6)}
    return {"grid": grid, "scenarios": out}


def scenario_digest(root: Any, scenario: Any) -> str:
    """sha256 of what a scenario's certificate depends on in the codebook: the scenario and the
    braking, steering and dynamics sections (the export and the plan are made of these), so a
    certificate of an edited scenario or car is refused where it is read."""
    parts = {
        "scenario": scenario.model_dump(mode="json"),
        **{
            key: None if getattr(root, key) is None else getattr(root, key).model_dump(mode="json")
            for key in ("braking", "steering", "dynamics")
        },
    }
    return hashlib.sha256(json.dumps(parts, sort_keys=True).encode()).hexdigest()


def run_certificate(
    target: Path,
    codebook: Path = Path("codebook"),
    scenario: str | None = None,
    grid: float = 0.2,
    horizon: float | None = None,
    escape: bool = True,
    circle_check: bool = True,
) -> list[dict[str, Any]]:
    """The certificate of every scenario (or of ``scenario``) of a codebook or dataset; without
    ``escape``, no escape search (a set that does not empty is ``unproven``); without
    ``circle_check``, Reach on every scenario, even one a manoeuvre's inscribed circle already
    shows is not forced (its set kept for the picture)."""

    from edh_data.export import export_commonroad
    from edh_data.export.folder import _chosen

    check_arguments(grid, horizon)
    loaded, chosen = _chosen(target, codebook, scenario)
    the_plan = plan(loaded.root, chosen, grid, horizon)
    with tempfile.TemporaryDirectory(prefix="edh-certify-") as tmp:
        folder = Path(tmp) / "commonroad"
        export_commonroad(target, folder, scenario, codebook)
        plan_path = Path(tmp) / "plan.json"
        plan_path.write_text(
            json.dumps({**the_plan, "escape": escape, "circle_check": circle_check}),
            encoding="utf-8",
        )
        started = time.perf_counter()
        report = run_script(folder, plan_path, target, len(chosen))
    seconds = time.perf_counter() - started
    digests = {str(s.id): scenario_digest(loaded.root, s) for s in chosen}
    for r in report:
        r["wall_share_s"] = round(seconds / max(len(report), 1), 3)
        r["scenario_sha256"] = digests[str(r["id"])]
    return report


def write_certificate(report: list[dict[str, Any]], out: Path, force: bool = False) -> None:
    """``out``: the certificate as JSON, written atomically (overwritten only with ``force``)."""
    from edh_io import atomic_file

    with atomic_file(out, [], force) as tmp:
        tmp.write_text(json.dumps(report, sort_keys=True) + "\n", encoding="utf-8")


def _fail(path: Path, message: str, expected: str) -> CodebookError:
    return CodebookError([Problem(path, (), message, expected, 1)])


def read_certificate(
    path: Path, ids: Sequence[str], digests: Sequence[str] | None = None
) -> tuple[list[dict[str, Any]], str]:
    """The certificate's entries in the order of ``ids``, and the file's sha256; with
    ``digests`` (:func:`scenario_digest` of each scenario of ``ids``), an entry certified for
    another version of its scenario is refused."""
    raw = read_input(path, MAX_BYTES, "the JSON edh-codebook certify wrote")
    expected = "the JSON edh-codebook certify wrote"
    try:
        report = json.loads(raw)
    except (ValueError, RecursionError) as exc:
        raise _fail(path, f"not JSON ({type(exc).__name__})", expected) from None
    if not isinstance(report, list):
        raise _fail(path, "not a list of scenarios", expected)
    entries: dict[str, dict[str, Any]] = {}
    for k, entry in enumerate(report):
        sid = entry.get("id") if isinstance(entry, dict) else None
        if not isinstance(sid, str) or entry.get("verdict") not in VERDICTS:
            raise _fail(path, f"entry {k} has no id and verdict", f"a verdict of {VERDICTS}")
        if sid in entries:
            raise _fail(path, f"scenario '{sid}' appears twice", "each scenario once")
        if (wrong := entry_problem(entry)) is not None:
            raise _fail(path, *wrong)
        entries[sid] = entry
    require_every(path, entries, ids, "a certificate of this codebook's scenarios, every one")
    for sid, digest in zip(ids, digests or [], strict=False):
        found = entries[sid].get("scenario_sha256")
        if found != digest:
            what = "no scenario_sha256" if found is None else "scenario_sha256 differs"
            raise _fail(
                path,
                f"scenario '{sid}' was certified as another version of it ({what}: the "
                "scenario, the braking, steering or dynamics section changed since)",
                "a certificate of this codebook as it is (run edh-codebook certify again)",
            )
    return [entries[i] for i in ids], hashlib.sha256(raw).hexdigest()


def certificate_columns(entries: Sequence[dict[str, Any]]) -> dict[str, np.ndarray]:
    """The dataset's columns: ``certificate`` (str [n], the verdict), ``certificate_empty_s``
    (float64 [n], when the collision-free set empties; NaN otherwise) and the escape's end state
    ``escape_<t_s|x_m|y_m|heading_rad|speed>`` (float64 [n], NaN without an escape)."""
    out: dict[str, np.ndarray] = {
        "certificate": np.array([e["verdict"] for e in entries], dtype=object),
        "certificate_empty_s": np.array(
            [np.nan if e.get("empty_at_s") is None else float(e["empty_at_s"]) for e in entries]
        ),
    }
    for key in ESCAPE_KEYS:
        out[f"escape_{key}"] = np.array(
            [float(e["escape"][key]) if e.get("escape") else np.nan for e in entries]
        )
    return out


def escapes(
    entries: Sequence[dict[str, Any]], origins: dict[str, tuple[Path, int]]
) -> list[Problem]:
    """One problem per scenario with an escape, with its numbers, at its entry in its file
    (``origins``: each id's file and index there)."""
    return [
        Problem(
            origins[e["id"]][0],
            ("scenarios", origins[e["id"]][1]),
            f"scenario {e['id']} has an escape: braking at {e['escape']['brake_share']:g} of "
            f"{e['accel']:.2f} m/s^2 while moving {e['escape']['offset_m']:+.2f} m across, the car "
            f"meets no obstacle and ends at x {e['escape']['x_m']:.2f} m, y "
            f"{e['escape']['y_m']:.2f} m, {e['escape']['speed']:.2f} m/s after "
            f"{e['escape']['t_s']:.2f} s",
            "every trajectory to meet a harm (a forced choice)",
        )
        for e in entries
        if e["verdict"] == "escape"
    ]
