"""edh_io: the output rule and atomic writes that every command of both tools goes through.

It takes an output path, the command's inputs and ``--force``, and gives a refusal
(:class:`OutputError`, rendered ``error: PATH: ...; expected ...``) or a safe place to write.
It imports neither ``edh_data`` nor ``edh_train``, so the trainer stays independent of the data tool.
"""

from edh_io.atomic import atomic_file, atomic_folder, replace_bytes, writing
from edh_io.bounded import read_bounded
from edh_io.errors import InputError, OutputError, ToolError, name_too_long
from edh_io.outputs import (
    MARKER,
    claim_file,
    claim_folder,
    clean_leftovers,
    prepare_folder,
    read_marker,
)
from edh_io.verify import verified

__all__ = [
    "MARKER",
    "InputError",
    "OutputError",
    "ToolError",
    "atomic_file",
    "atomic_folder",
    "claim_file",
    "claim_folder",
    "clean_leftovers",
    "name_too_long",
    "prepare_folder",
    "read_bounded",
    "read_marker",
    "replace_bytes",
    "verified",
    "writing",
]
