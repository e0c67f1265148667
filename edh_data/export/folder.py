"""``edh-codebook export openscenario|commonroad``: a codebook's (or a dataset's) scenarios as
CARLA files, or as CommonRoad scenarios with the ego's trajectory per action."""

from __future__ import annotations

import hashlib
from pathlib import Path

from tqdm import tqdm

from edh_data.codebook.braking import scenario_braking
from edh_data.codebook.inputs import MANIFEST_BYTES, dilemma_problem, read_input
from edh_data.codebook.loader import Codebook, load_codebook
from edh_data.codebook.robustness import corner_friction, nominal_corner
from edh_data.codebook.scenario import Scenario
from edh_data.codebook.steering import scenario_swerves
from edh_data.errors import CodebookError, Problem
from edh_data.export.commonroad import scenario_commonroad
from edh_data.export.openscenario import XOSC_MINOR, XOSC_MINORS, scenario_files
from edh_data.export.trajectory import BATCH, Run, judge_record, scenario_trajectories
from edh_io import atomic_folder, claim_folder
from edh_io.verify import strict_json

COMMAND = "edh-codebook export openscenario"
COMMONROAD = "edh-codebook export commonroad"


def _dataset_codebook(dataset: Path, codebook: Path) -> Codebook:
    """The codebook a dataset was compiled from, checked file by file against its manifest."""
    manifest_path = dataset / "manifest.json"
    try:
        manifest = strict_json(  # a key given twice was settled silently by the last
            read_input(manifest_path, MANIFEST_BYTES, "a compiled dataset").decode("utf-8")
        )
        inputs: dict[str, str] = manifest["files"]["inputs"]
    except (OSError, ValueError, KeyError, TypeError, RecursionError) as exc:
        raise CodebookError(
            [Problem(manifest_path, (), f"unreadable manifest ({exc})", "a compiled dataset", 1)]
        ) from None
    dilemmas = dilemma_problem(dataset, manifest, "roads to export")
    if dilemmas is not None:
        raise CodebookError([dilemmas])
    folder = codebook if codebook.is_dir() else codebook.parent
    if not codebook.exists() or not folder.is_dir():  # it used to report "10 input(s) differ"
        raise CodebookError(
            [
                Problem(
                    codebook,
                    (),
                    "cannot read the codebook: no such file or folder",
                    "the codebook the dataset was compiled from (--codebook)",
                    1,
                )
            ]
        )
    changed = []
    for name, digest in sorted(inputs.items()):
        path = folder / name
        actual = hashlib.sha256(path.read_bytes()).hexdigest() if path.is_file() else "missing"
        if actual != digest:
            changed.append(name)
    if changed:
        raise CodebookError(
            [
                Problem(
                    folder / changed[0],
                    (),
                    f"{len(changed)} input(s) differ from the dataset's manifest ({', '.join(changed[:3])})",
                    "the codebook the dataset was compiled from (--codebook)",
                    1,
                )
            ]
        )
    return load_codebook(folder)


def export_openscenario(
    target: Path,
    out: Path,
    scenario: str | None = None,
    codebook: Path = Path("codebook"),
    force: bool = False,
    osc_minor: int = XOSC_MINOR,
) -> list[Path]:
    """Write ``ID.xosc`` and ``ID.xodr`` per scenario of a codebook or a dataset into ``out``
    (OpenSCENARIO 1.``osc_minor``: 1.0 for CARLA ScenarioRunner, 1.2 for the field's checkers)."""
    if osc_minor not in XOSC_MINORS:
        raise CodebookError(
            [
                Problem(
                    Path("--osc-version"),
                    (),
                    f"OpenSCENARIO 1.{osc_minor} is not written",
                    "1.0 (CARLA ScenarioRunner) or 1.2",
                    1,
                )
            ]
        )
    inputs = _inputs(target, codebook)
    claim_folder(out, COMMAND, inputs, force)
    loaded, chosen = _chosen(target, codebook, scenario)
    root = loaded.root
    braking = scenario_braking(root.braking, chosen)
    swerves = (
        None if root.steering is None else scenario_swerves(root.braking, root.steering, chosen)
    )
    judged = root.steering is not None and root.dynamics is not None
    runs: list[dict[str, Run]] = []
    written: list[Path] = []
    with atomic_folder(out, COMMAND, inputs, force) as tmp:
        for k, s in enumerate(tqdm(chosen, desc="exporting", unit="scenario", disable=None)):
            if judged and k % BATCH == 0:
                runs = scenario_trajectories(root, chosen[k : k + BATCH])[1]
            files = scenario_files(
                s,
                braking,
                k,
                root.braking,
                tmp,
                root.steering,
                swerves,
                osc_minor,
                runs[k % BATCH] if judged else None,
            )
            written += [out / p.name for p in files]
    return written


def _inputs(target: Path, codebook: Path) -> list[Path]:
    return [target, codebook] if (target / "manifest.json").is_file() else [target]


def _chosen(target: Path, codebook: Path, scenario: str | None) -> tuple[Codebook, list[Scenario]]:
    """The codebook of ``target`` (a codebook, or a dataset with its codebook) and the scenarios
    asked for: all, or the one with id ``scenario``."""
    is_dataset = (target / "manifest.json").is_file()
    loaded = _dataset_codebook(target, codebook) if is_dataset else load_codebook(target)
    chosen = [s for s in loaded.scenarios if scenario is None or s.id == scenario]
    if not chosen:
        ids = [s.id for s in loaded.scenarios]
        raise CodebookError(
            [
                Problem(
                    Path("--scenario"),
                    (),
                    f"no scenario {scenario!r}",
                    f"one of the {len(ids)} ids, such as {ids[0]}",
                    1,
                )
            ]
        )
    return loaded, chosen


def export_commonroad(
    target: Path,
    out: Path,
    scenario: str | None = None,
    codebook: Path = Path("codebook"),
    force: bool = False,
) -> list[Path]:
    """Write ``ID.xml`` (a CommonRoad scenario) and ``ID.trajectories.json`` (the dynamic judge's
    closed-loop run per action: states and controls) per scenario of a codebook or a dataset into
    ``out``."""
    inputs = _inputs(target, codebook)
    claim_folder(out, COMMONROAD, inputs, force)
    loaded, chosen = _chosen(target, codebook, scenario)
    root = loaded.root
    for section in ("steering", "dynamics"):
        if getattr(root, section) is None:
            raise CodebookError(
                [
                    Problem(
                        loaded.root_path,
                        (section,),
                        f"the codebook has no {section} model, so no closed-loop trajectory can "
                        "be built",
                        f"a {section}: section (see the shipped codebook)",
                        1,
                    )
                ]
            )
    assert root.steering is not None and root.dynamics is not None
    braking = scenario_braking(root.braking, chosen)
    swerves = scenario_swerves(root.braking, root.steering, chosen)
    corner = nominal_corner(root.dynamics)
    mu = corner_friction(root.braking, chosen, corner)
    states: list[dict[str, Run]] = []
    written: list[Path] = []
    with atomic_folder(out, COMMONROAD, inputs, force) as tmp:
        for k, s in enumerate(tqdm(chosen, desc="exporting", unit="scenario", disable=None)):
            if k % BATCH == 0:
                states = scenario_trajectories(root, chosen[k : k + BATCH])[1]
            judge = judge_record(root.dynamics, corner, float(mu[k]))
            files = scenario_commonroad(
                s, braking, k, root.braking, root.steering, swerves, states[k % BATCH], judge, tmp
            )
            written += [out / p.name for p in files]
    return written
