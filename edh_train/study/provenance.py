"""What ties a reproduction's results.json to the code and the inputs that made it."""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from edh_train.study.design import Condition


def provenance(
    out: Path,
    command: str,
    data: Path,
    seeds_of: Callable[[Condition], int],
    timesteps: int,
    overrides: dict[str, Any],
    cells: list[tuple[str, Condition, str | None]],
) -> dict[str, Any]:
    """What ties results.json to the code and inputs that made it.

    ``config_sha256`` hashes every run's resolved config.yaml (sorted by run folder), so two
    results.json files with the same hash came from the same configs; ``dataset_sha256`` is the
    compiled manifest's; ``commit`` is git's HEAD (``dirty`` when tracked files differ from it),
    or None outside a git checkout.
    """
    from edh_train.runs.provenance import git  # the runs import torch; the tables do not

    digest = hashlib.sha256()
    for key, cond, _ in sorted(cells, key=lambda cell: cell[0]):
        for s in range(seeds_of(cond)):
            config = out / "runs" / key / f"seed{s}" / "config.yaml"
            digest.update(f"{key}/seed{s}\n".encode() + config.read_bytes())
    status = git("status", "--porcelain", "--untracked-files=no")
    return {
        "command": command,
        "commit": git("rev-parse", "HEAD"),
        "dirty": None if status is None else bool(status),
        "config_sha256": digest.hexdigest(),
        "dataset_sha256": hashlib.sha256((data / "manifest.json").read_bytes()).hexdigest(),
        "overrides": overrides,
        "timesteps": timesteps,
    }
