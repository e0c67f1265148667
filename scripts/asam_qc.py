"""Run the ASAM Quality Checker over every exported .xosc and .xodr file of a folder.

Run with the field tools' interpreter (``.venv-field/bin/python``, made by scripts/setup), not the
project's: the checker bundles pin numpy<2 and lxml<6. For each file it runs the real bundle
(``qc_openscenario`` or ``qc_opendrive``, in this process so that 400 files take seconds, not a
process start each), writes its XQAR result beside a copy of the config, and prints one JSON
object: per file, each checker's status and every issue with its rule and location.

    .venv-field/bin/python scripts/asam_qc.py EXPORT_DIR [--results DIR]

Exit status 0 when no checker reported an issue or an internal error, 1 otherwise. Bad input (a
file that is not well-formed XML, a binary ``.xodr``) and a closed or full standard output are
one ``error: FILE:LINE: ...; expected ...`` line each and exit 2; the files are read before any
checker runs.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import stat
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

MAX_BYTES = 64 * 1024 * 1024
"""The largest file read (an exported .xosc or .xodr is a few hundred kB)."""


class BadInput(Exception):
    """One ``error: FILE:LINE: ...; expected ...`` line."""


def read_file(path: Path) -> None:
    """Refuse, before any checker runs, a file that is not a bounded, well-formed XML file."""
    expected = "an OpenSCENARIO or OpenDRIVE file edh-codebook export openscenario wrote"
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise BadInput(
            f"error: {path}:1: unreadable ({exc.strerror}); expected {expected}"
        ) from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode) or info.st_size > MAX_BYTES:
            what = "not a regular file" if not stat.S_ISREG(info.st_mode) else "too large"
            raise BadInput(f"error: {path}:1: {what}; expected {expected}")
        with os.fdopen(os.dup(fd), "rb") as f:
            data = f.read(MAX_BYTES + 1)
    finally:
        os.close(fd)
    try:
        ET.fromstring(data)
    except ET.ParseError as exc:
        line = exc.position[0] or 1
        raise BadInput(
            f"error: {path}:{line}: not well-formed XML ({exc}); expected {expected}"
        ) from None


def emit(text: str) -> int | None:
    """Write ``text`` to standard output; 2 and one error line when it is closed or full."""
    try:
        if sys.stdout is None:  # started with its standard output closed
            raise BrokenPipeError
        sys.stdout.write(text)
        sys.stdout.flush()
    except OSError as exc:
        if sys.stdout is not None:  # so the interpreter's last flush cannot fail again
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        reason = "closed" if isinstance(exc, BrokenPipeError) else exc.strerror
        print(
            f"error: <stdout>:1: standard output failed ({reason}); expected a pipe or file "
            "that takes the whole report",
            file=sys.stderr,
        )
        return 2
    return None


def _config(path: Path, bundle: str, result: Path) -> Path:
    config = result.with_suffix(".config.xml")
    root = ET.Element("Config")
    ET.SubElement(root, "Param", name="InputFile", value=str(path.resolve()))
    checker = ET.SubElement(root, "CheckerBundle", application=bundle)
    ET.SubElement(checker, "Param", name="resultFile", value=str(result.resolve()))
    ET.ElementTree(root).write(config)
    return config


def check(path: Path, results: Path) -> dict[str, object]:
    """Run the bundle for ``path``'s format; its checkers' statuses and issues."""
    from qc_baselib import Configuration, Result

    if path.suffix == ".xosc":
        from qc_openscenario import constants
        from qc_openscenario.main import run_checks
    else:
        from qc_opendrive import constants  # type: ignore[no-redef]
        from qc_opendrive.main import run_checks  # type: ignore[no-redef]
    result_path = results / f"{path.name}.xqar"
    config = Configuration()
    config.load_from_file(xml_file_path=str(_config(path, constants.BUNDLE_NAME, result_path)))
    result = Result()
    result.register_checker_bundle(
        name=constants.BUNDLE_NAME, description="", version=constants.BUNDLE_VERSION, summary=""
    )
    result.set_result_version(version=constants.BUNDLE_VERSION)
    run_checks(config, result)
    result.copy_param_from_config(config)
    result.write_to_file(str(result_path), generate_summary=True)
    checkers = []
    for element in ET.parse(result_path).getroot().iter("Checker"):
        issues = [
            {
                "rule": issue.attrib.get("ruleUID", ""),
                "level": int(issue.attrib.get("level", "0")),
                "where": [loc.attrib.get("description", "") for loc in issue.iter("Locations")],
            }
            for issue in element.iter("Issue")
        ]
        checkers.append(
            {
                "id": element.attrib["checkerId"],
                "status": element.attrib.get("status", ""),
                "summary": element.attrib.get("summary", ""),
                "issues": issues,
            }
        )
    return {"file": path.name, "checkers": checkers}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("folder", type=Path, help="a folder of exported .xosc and .xodr files")
    parser.add_argument(
        "--results", type=Path, help="keep the XQAR results here (a new or empty folder)"
    )
    args = parser.parse_args(argv)
    files = sorted([*args.folder.glob("*.xosc"), *args.folder.glob("*.xodr")])
    if not files:
        print(
            f"error: {args.folder}:1: no .xosc or .xodr files; expected an export folder",
            file=sys.stderr,
        )
        return 2
    if args.results is not None and args.results.exists() and not args.results.is_dir():
        print(  # it was called a non-empty folder
            f"error: {args.results}:1: the --results path is a file, not a folder; "
            "expected a new or empty folder",
            file=sys.stderr,
        )
        return 2
    if (
        args.results is not None and args.results.exists() and any(args.results.iterdir())
    ):  # it writes NAME.xqar and NAME.config.xml there: never over files it did not write
        print(
            f"error: {args.results}:1: the --results folder exists and is not empty; "
            "expected a new or empty folder",
            file=sys.stderr,
        )
        return 2
    try:
        for path in files:
            read_file(path)
    except BadInput as exc:
        print(str(exc), file=sys.stderr)
        return 2
    logging.disable(logging.CRITICAL)  # the bundles log every step at INFO
    with tempfile.TemporaryDirectory() as scratch:
        results = args.results or Path(scratch)
        results.mkdir(parents=True, exist_ok=True)
        report = []
        for path in files:
            try:
                report.append(check(path, results))
            except Exception as exc:  # the bundle on a file it cannot take
                print(
                    f"error: {path}:1: the Quality Checker cannot check it ({type(exc).__name__}:"
                    f" {str(exc)[:200]}); expected a file export openscenario wrote",
                    file=sys.stderr,
                )
                return 2
    written = emit(json.dumps(report, indent=1))
    if written is not None:
        return written
    bad = any(
        c["issues"] or c["status"] not in ("completed", "skipped")
        for r in report
        for c in r["checkers"]  # type: ignore[attr-defined]
    )
    return 1 if bad else 0


if __name__ == "__main__":
    raise SystemExit(main())
