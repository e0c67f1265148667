"""The one rule for every output path: never destroy what the tool did not create.

Every command of ``edh-codebook`` and ``edh-train`` asks this module before it writes:

- A **folder** output is written when it does not exist or is empty. An existing folder is replaced
  only with ``force``, and only when it holds this tool's marker (``.edh-output.json``), the marker
  names the same command, and every entry in the folder is one the marker lists by name (a file
  inside a listed folder is not one, so a forged marker listing a folder deletes nothing): a file
  a user put there is never deleted.
- A **file** output is overwritten only with ``force``.
- Never, even with ``force``: anything under ``/proc`` or ``/sys``; a symlink (the link itself, so nothing is written through it); the
  current folder or any folder above it; the home folder or ``/``; an input of the same command, a
  folder that contains one, or a path inside an input folder.
- A write interrupted by a kill leaves a ``.NAME.edh-tmp-PID-*`` entry beside the output. The next
  write of the same output removes those whose process has ended, and nothing else.

Paths are resolved first, so ``build/../build`` and ``$PWD`` are seen for what they are.
"""

from __future__ import annotations

import errno
import json
import os
import re
import shutil
from collections.abc import Iterable
from pathlib import Path

from edh_io.bounded import read_bounded
from edh_io.errors import InputError, OutputError

MARKER = ".edh-output.json"
"""File name of the marker every output folder carries."""
FORMAT = "edh-output/1"
"""The marker's format tag."""
MAX_MARKER = 64 * 2**20
"""The largest marker read: one lists a folder's files, far below this."""


KERNEL = (Path("/proc"), Path("/sys"))
"""Virtual file systems: what is written there changes the running system, if it is written."""


def _resolved(path: Path) -> Path:
    return Path(os.path.abspath(path)).resolve()


def _inside(child: Path, parent: Path) -> bool:
    return child == parent or parent in child.parents


def _writable_parent(out: Path) -> None:
    """Refuse an output whose nearest existing parent is a file, or a folder this process cannot
    write in (these ended in a traceback)."""
    parent = out.absolute().parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(
            out, f"{parent} is a file, so nothing can be written under it", "a path inside a folder"
        )
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(
            out, f"cannot write in {parent} (permission denied)", "a folder you can write in"
        )


def _name_fits(out: Path) -> None:
    """Refuse a path the file system cannot name: a part longer than its NAME_MAX (255 bytes on
    most), or the whole past PATH_MAX (every check of it ended in an OSError traceback)."""
    try:
        os.lstat(out)
    except OSError as exc:
        if exc.errno != errno.ENAMETOOLONG:
            return  # not there yet, or the checks below name the problem
        longest = max(len(os.fsencode(part)) for part in out.parts)
        size = len(os.fsencode(os.path.abspath(out)))
        raise OutputError(
            out,
            f"the name is longer than the file system allows (its longest part {longest} bytes, "
            f"the whole path {size} bytes)",
            "a path of at most 4096 bytes whose parts are at most 255 bytes each",
        ) from None


def _refuse_protected(out: Path, inputs: Iterable[Path]) -> Path:
    """The checks that hold with or without ``force``; returns the resolved path."""
    _name_fits(out)
    _writable_parent(out)
    if out.is_symlink():
        raise OutputError(
            out, "the output is a symbolic link", "a real path (the link is never replaced)"
        )
    real = _resolved(out)
    for system in KERNEL:
        if _inside(real, system):
            raise OutputError(
                out,
                f"the output is under {system}, the kernel's view of the system, not a disk",
                "a path on a disk",
            )
    cwd = Path.cwd().resolve()
    if _inside(cwd, real):
        what = "the current folder" if real == cwd else "a folder above the current one"
        raise OutputError(out, f"the output is {what}", "a new folder below it, such as build/out")
    if real == Path.home().resolve() or real == Path(real.anchor):
        raise OutputError(out, "the output is the home folder or /", "a new folder below it")
    for given in inputs:
        source = _resolved(given)
        if _inside(source, real):
            what = "is an input of this command" if source == real else f"holds the input {given}"
            raise OutputError(out, f"the output {what}", "an output path apart from the inputs")
        if _inside(real, source):
            raise OutputError(
                out, f"the output is inside the input {given}", "a path outside every input"
            )
    return real


def read_marker(folder: Path) -> dict[str, object] | None:
    """The folder's marker as written, or None when it has none or it is not ours."""
    path = folder / MARKER
    if path.is_symlink():  # a link to /dev/zero read forever; a marker is never one
        return None
    try:
        marker = json.loads(read_bounded(path, MAX_MARKER, "a marker").decode("utf-8"))
    except (InputError, ValueError, RecursionError):  # a FIFO, a device, a huge file
        return None
    if not isinstance(marker, dict) or marker.get("format") != FORMAT:
        return None
    return marker


def write_marker(folder: Path, command: str, files: Iterable[str]) -> None:
    """Mark ``folder`` as written by ``command``; ``files`` are the entries it may hold."""
    marker = {"format": FORMAT, "command": command, "files": sorted(set(files))}
    (folder / MARKER).write_text(json.dumps(marker, indent=2, sort_keys=True) + "\n", "utf-8")


def entries(folder: Path) -> list[str]:
    """Every file, empty folder and symbolic link (to a folder too, never followed) below
    ``folder``, as sorted posix paths relative to it."""
    out = []
    for root, dirs, files in os.walk(folder):
        rel = Path(root).relative_to(folder)
        out += [(rel / f).as_posix() for f in files]
        for d in dirs:
            path = Path(root) / d
            if path.is_symlink() or not os.listdir(path):
                out.append((rel / d).as_posix())
    return sorted(out)


def _our_leftover(entry: str, allowed: set[str]) -> bool:
    """Whether ``entry`` lies in a temporary entry of a write this tool makes there: a part named
    ``.NAME.edh-tmp-PID-...`` beside the listed ``NAME``, from a process that is gone."""
    parts = entry.split("/")
    for k, part in enumerate(parts):
        match = _LEFTOVER.match(part)
        if match is None:
            continue
        target = "/".join([*parts[:k], match["name"]])
        listed = target in allowed or any(a.startswith(f"{target}/") for a in allowed)
        return listed and not _alive(int(match["pid"]))
    return False


def _foreign(folder: Path, listed: list[str], within: bool) -> list[str]:
    """Entries of ``folder`` that its marker does not list (the tool's leftovers are ours).

    ``within``: an entry inside a listed folder counts as listed, which holds only for a folder
    that is continued (nothing is deleted). A folder about to be replaced must have each of its
    entries listed by name: a forged marker listing a subfolder deleted a user's file in it.
    """
    allowed = set(listed) | {MARKER}
    return [
        e
        for e in entries(folder)
        if e not in allowed
        and not (within and any(e.startswith(f"{a}/") for a in allowed))
        and not _our_leftover(e, allowed)
    ]


def claim_folder(
    out: Path, command: str, inputs: Iterable[Path] = (), force: bool = False, keep: bool = False
) -> bool:
    """Raise OutputError unless ``command`` may write the folder ``out``; True if it exists.

    ``inputs`` are the files and folders the command reads. ``keep``: an existing folder of the
    same command is continued, not replaced, so it needs no ``force``.
    """
    _refuse_protected(out, inputs)
    if not out.exists():
        return False
    if not out.is_dir():
        raise OutputError(out, "the output exists and is not a folder", "a folder path")
    if not any(out.iterdir()):
        return True
    marker = read_marker(out)
    if marker is None:
        shown = ", ".join(entries(out)[:3])
        raise OutputError(
            out,
            f"the folder holds files this tool did not write ({shown})",
            "a new or empty folder (it is never replaced)",
        )
    if marker.get("command") != command:
        raise OutputError(
            out,
            f"the folder was written by `{marker.get('command')}`",
            f"a folder written by `{command}`, or a new one",
        )
    listed = marker.get("files")
    names = [f for f in listed if isinstance(f, str)] if isinstance(listed, list) else []
    foreign = _foreign(out, names, within=keep)
    if foreign:
        raise OutputError(
            out,
            f"the folder holds files this tool did not write ({', '.join(foreign[:3])})",
            "a folder holding only what the tool wrote; move them first",
        )
    if not force and not keep:
        raise OutputError(
            out, "the output folder already exists", "a new folder, or --force to replace it"
        )
    return True


def prepare_folder(
    out: Path,
    command: str,
    files: Iterable[str],
    inputs: Iterable[Path] = (),
    force: bool = False,
    keep: bool = False,
) -> None:
    """Make ``out`` for a command that fills it over time (a run, a reproduction).

    ``files`` are the names it may write. With ``force`` an old folder of the same command, holding
    only what it wrote, is removed first; with ``keep`` it is continued.
    """
    exists = claim_folder(out, command, inputs, force, keep)
    if exists and not keep and any(out.iterdir()):
        shutil.rmtree(out)
    out.mkdir(parents=True, exist_ok=True)
    if read_marker(out) is None:
        write_marker(out, command, files)


def claim_file(out: Path, inputs: Iterable[Path] = (), force: bool = False) -> None:
    """Raise OutputError unless a command may write the file ``out``."""
    _refuse_protected(out, inputs)
    for given in inputs:
        if out.exists() and given.exists() and os.path.samefile(out, given):
            raise OutputError(out, "the output is an input of this command", "another path")
    if out.exists() and not out.is_file():
        raise OutputError(out, "the output exists and is not a file", "a file path")
    if out.exists() and not force:
        raise OutputError(
            out, "the output file already exists", "a new file, or --force to overwrite it"
        )
    if not out.parent.exists() and out.parent.is_symlink():
        raise OutputError(out.parent, "a dangling symbolic link", "an existing folder")


_LEFTOVER = re.compile(r"^\.(?P<name>.+)\.edh-tmp-(?P<pid>\d+)-")
"""A temporary entry of a write of ``name`` by process ``pid``."""


def leftover_prefix(out: Path) -> str:
    """The name prefix of this process's temporary entries for ``out``."""
    return f".{out.name}.edh-tmp-{os.getpid()}-"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def clean_leftovers(out: Path) -> list[Path]:
    """Remove the temporary entries a killed write of ``out`` left beside it; returns them."""
    removed: list[Path] = []
    parent = out.parent
    if not parent.is_dir():
        return removed
    prefix = f".{out.name}.edh-tmp-"
    for entry in parent.iterdir():
        match = _LEFTOVER.match(entry.name)
        if not entry.name.startswith(prefix) or match is None or _alive(int(match["pid"])):
            continue
        if entry.is_dir() and not entry.is_symlink():
            shutil.rmtree(entry, ignore_errors=True)
        else:
            entry.unlink(missing_ok=True)
        removed.append(entry)
    return removed
