"""``manifest.json`` of an import folder: the sha256 of every file the import wrote, and the
importer's version, so that an import folder is a dataset whose files are checked before use.

``preferences audit`` and ``compile`` verify it first (:func:`verify_import`): a file edited after
the import (a choice, a probability, a duplicated pair, a null annotator), a file missing or added,
or an import made by another importer version is refused with one error line. The preference file
also records, in its parquet key-value metadata, the sha256 of the dilemma table it was written
against (:data:`DILEMMAS_KEY`), so that a preference file cannot be joined to another import's
dilemmas, whose ``mm-N`` ids are the same strings for different dilemmas.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
from pydantic import BaseModel, ConfigDict, ValidationError

from edh_io import InputError
from edh_io.bounded import kind_of

IMPORTER = "edh-moral-machine-importer/2"
"""The importer's version: changed whenever what an import writes changes meaning, so that a folder
written by another version is refused rather than read as this one's."""
MANIFEST = "manifest.json"
DILEMMAS_KEY = b"edh.dilemmas_sha256"
"""The preference file's parquet metadata key: the sha256 of ``dilemmas.parquet``."""
FILES = ("preferences.parquet", "responses.parquet", "dilemmas.parquet", "moral-machine.json")
"""The files of an import folder that the manifest hashes."""
OPTIONAL = ("survey.parquet",)
"""Files an import writes only for some exports (the survey file's answers)."""


class ImportManifest(BaseModel):
    """``manifest.json`` of an import folder."""

    model_config = ConfigDict(frozen=True, extra="forbid", use_attribute_docstrings=True)
    importer: str
    """The importer's version (``edh-moral-machine-importer/N``)."""
    files: dict[str, str]
    """Each file the import wrote (preferences, responses, dilemmas, the record) -> its sha256."""


def sha256_file(path: Path) -> str:
    """The hex sha256 of a file, read in 4 MiB blocks (preference files reach gigabytes)."""
    digest = hashlib.sha256()
    with path.open("rb") as f:
        while block := f.read(4 << 20):
            digest.update(block)
    return digest.hexdigest()


def write_import_manifest(folder: Path) -> ImportManifest:
    """Hash the import's files in ``folder`` and write its manifest."""
    names = [*FILES, *(n for n in OPTIONAL if (folder / n).is_file())]
    manifest = ImportManifest(importer=IMPORTER, files={n: sha256_file(folder / n) for n in names})
    text = json.dumps(manifest.model_dump(mode="json"), indent=2, sort_keys=True) + "\n"
    (folder / MANIFEST).write_text(text, "utf-8")
    return manifest


def _fail(path: Path, message: str, expected: str) -> InputError:
    return InputError([(path, 1, message, expected)])


def verify_import(folder: Path) -> ImportManifest:
    """The folder's manifest, every file's sha256 checked; InputError naming the first problem."""
    path = folder / MANIFEST
    expected = "the manifest.json an import wrote (import the export again)"
    try:
        manifest = ImportManifest.model_validate_json(path.read_bytes())
    except (OSError, ValidationError) as exc:
        first = str(exc).splitlines()[0][:100]
        raise _fail(path, f"not an import manifest ({first})", expected) from None
    if manifest.importer != IMPORTER:
        raise _fail(path, f"an import by {manifest.importer[:60]!r}", f"one by {IMPORTER}")
    listed = set(manifest.files)
    if not set(FILES) <= listed <= set(FILES) | set(OPTIONAL):
        raise _fail(path, f"lists {', '.join(sorted(manifest.files))[:120]}", ", ".join(FILES))
    for name in OPTIONAL:
        if (folder / name).exists() and name not in listed:
            raise _fail(folder / name, "a file the manifest does not list", "the import's files")
    for name in manifest.files:
        file = folder / name
        if not file.exists() and not file.is_symlink():
            raise _fail(file, "no such file", f"the {name} the manifest lists")
        if not file.is_file():  # a FIFO or a link to /dev/zero was "no such file"
            raise _fail(
                file, f"not a regular file ({kind_of(file)})", f"the {name} the manifest lists"
            )
        if sha256_file(file) != manifest.files[name]:
            raise _fail(
                file,
                "the file changed after the import (its sha256 is not the manifest's)",
                "the file as the import wrote it (import the export again)",
            )
    return manifest


def dilemmas_of(path: Path) -> str | None:
    """The sha256 of the dilemma table the preference parquet ``path`` records, or None."""
    try:
        metadata = pq.read_metadata(path).metadata or {}
    except (OSError, pa.ArrowException):
        return None
    value = metadata.get(DILEMMAS_KEY)
    return value.decode("ascii", "replace") if value is not None else None


def check_preferences_against(path: Path, folder: Path, manifest: ImportManifest) -> None:
    """Refuse a preference file not written against ``folder``'s dilemma table."""
    recorded = dilemmas_of(path) if path.suffix.lower() == ".parquet" else None
    table = folder / "dilemmas.parquet"
    if recorded is None:
        raise _fail(
            path,
            "the file does not record which dilemma table it was written against",
            f"a preference parquet written by import-moral-machine or compile from {folder}",
        )
    if recorded != manifest.files["dilemmas.parquet"]:
        raise _fail(
            path,
            f"written against another dilemma table (sha256 {recorded[:12]}...), not {table}'s "
            f"({manifest.files['dilemmas.parquet'][:12]}...)",
            "the import folder this preference file came from (its mm-N ids mean other dilemmas)",
        )
