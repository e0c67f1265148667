"""What grading and preference commands read scenarios from: a compiled dataset, or a codebook
compiled on the spot."""

from __future__ import annotations

import json
from pathlib import Path

from edh_data.codebook.loader import load_codebook
from edh_data.compile.dataset import write_dataset
from edh_data.compile.facts import DatasetFacts, read_dataset
from edh_data.errors import CodebookError, Problem


def dataset_source(source: Path) -> tuple[DatasetFacts, list[dict[str, str]]]:
    """The facts and grader rules of a dataset folder, or of a codebook (compiled into a temporary
    folder that is removed after)."""
    import tempfile

    if (source / "manifest.json").is_file():
        facts = read_dataset(source)  # checks the manifest and the table's hash
        manifest = json.loads((source / "manifest.json").read_text("utf-8"))
        rules = manifest.get("grader_rules") or []
        if not rules:
            raise CodebookError(
                [
                    Problem(
                        source / "manifest.json",
                        (),
                        "a dataset compiled before grader rules were recorded",
                        "a dataset compiled by this version, or the codebook itself",
                        1,
                    )
                ]
            )
        return facts, [{"id": str(r["id"]), "text": str(r["text"])} for r in rules]
    codebook = load_codebook(source)
    with tempfile.TemporaryDirectory() as tmp:
        write_dataset(codebook, Path(tmp), None)
        facts = read_dataset(Path(tmp))
    rules = [{"id": r.id, "text": " ".join(r.text.split())} for r in codebook.root.grader_rules]
    return facts, rules
