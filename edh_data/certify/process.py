"""The field tool's run: ``scripts/reach_certify.py`` with ``.venv-field``'s interpreter, one
process per core, its report checked entry by entry (:func:`run_script`)."""

from __future__ import annotations

import json
import os
import re
import subprocess
from pathlib import Path
from typing import Any

from edh_data.certify.entries import VERDICTS, entry_problem
from edh_io import InputError

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "reach_certify.py"
SHARDS = 2
"""Processes the certificate runs in (the machines this project runs on have two cores)."""


def cache_folder() -> Path:
    """Where each scenario's certificate is kept, by the sha256 of its inputs, so that a killed
    run resumes: ``EDH_CERTIFY_CACHE``, or ``~/.cache/edh-codebook/certify`` (an empty variable
    counts as unset, never as the working folder)."""
    default = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return Path(os.environ.get("EDH_CERTIFY_CACHE") or default / "edh-codebook" / "certify")


def field_python() -> Path:
    """``EDH_FIELD_PYTHON``, or the ``.venv-field`` that scripts/setup makes beside the package
    (an empty variable counts as unset)."""
    return Path(os.environ.get("EDH_FIELD_PYTHON") or REPO / ".venv-field" / "bin" / "python")


def run_script(folder: Path, plan_path: Path, target: Path, total: int) -> list[dict[str, Any]]:
    """The script on ``folder``, one process per core (at most two), as one report by id."""
    import threading

    from tqdm import tqdm

    shards = max(1, min(SHARDS, os.cpu_count() or 1, total))
    bar = tqdm(total=total, desc="certifying", unit="scenario", disable=None)
    errors: list[str] = []
    lock = threading.Lock()

    def follow(stream: Any) -> None:
        for line in stream:
            with lock:
                if line.startswith("certified "):
                    bar.update(1)
                    bar.set_postfix_str(line.split(": ")[-1].strip())
                elif line.startswith("error: "):
                    errors.append(line.rstrip("\n"))

    processes = [
        subprocess.Popen(
            [
                str(field_python()),
                str(SCRIPT),
                str(folder),
                str(plan_path),
                "--shard",
                f"{k}/{shards}",
                "--cache",
                str(cache_folder()),
            ],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for k in range(shards)
    ]
    readers = [threading.Thread(target=follow, args=(p.stderr,), daemon=True) for p in processes]
    for reader in readers:
        reader.start()
    outputs = [p.communicate()[0] for p in processes]
    for reader in readers:
        reader.join()
    bar.close()
    codes = [p.returncode for p in processes]
    if any(codes):
        raise InputError(_problems(errors, folder, target, max(codes)))
    report = _checked([entry for out in outputs for entry in _json(out)], total)
    return sorted(report, key=lambda r: str(r["id"]))


def _json(text: str) -> list[Any]:
    try:
        out = json.loads(text)
    except (ValueError, RecursionError):
        out = None
    return out if isinstance(out, list) else [None]


def _checked(report: list[Any], total: int) -> list[dict[str, Any]]:
    """The script's report, each entry checked as a certificate file's would be (a stale or
    edited cache entry is one error line, not a traceback or a wrong certificate)."""
    ids = [e.get("id") if isinstance(e, dict) else None for e in report]
    for k, entry in enumerate(report):
        wrong = (
            ("not an entry with an id and a verdict", f"a verdict of {VERDICTS}")
            if not isinstance(ids[k], str) or entry.get("verdict") not in VERDICTS
            else entry_problem(entry)
        )
        if wrong is None and ids.count(ids[k]) > 1:
            wrong = (f"scenario '{ids[k]}' reported twice", "each scenario once")
        if wrong is not None:
            raise InputError([(SCRIPT, 1, f"entry {k}: {wrong[0]}", wrong[1])])
    if len(report) != total:
        raise InputError([(SCRIPT, 1, f"{len(report)} entries", f"one per scenario, {total}")])
    return report


def _problems(
    errors: list[str], folder: Path, target: Path, code: int
) -> list[tuple[Path, int, str, str]]:
    """The script's error lines as problems, naming the export's files after ``target`` (the
    temporary export is gone when they are printed)."""
    out = []
    for line in errors:
        match = re.fullmatch(r"error: (.*?):([0-9]+): (.*); expected (.*)", line)
        if match is None:
            continue
        where = match[1].replace(str(folder), f"{target}[export commonroad]")
        out.append((Path(where), int(match[2]), match[3], match[4]))
    return out or [(SCRIPT, 1, f"exited {code}", "a certificate from the field tools")]
