"""Never destroy what the tool did not create: no careless ``--out`` deletes or overwrites a
user's file.

Each case runs a real command in a temporary project folder and asserts that it exits 2 with an
``error:`` line, prints no traceback, and leaves every file that was there byte for byte.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from collections.abc import Iterator
from pathlib import Path

import pytest

from edh_data.cli import main as codebook_main
from edh_io import MARKER, clean_leftovers
from edh_train.cli import main as train_main
from tests.conftest import CODEBOOK, REPO, Run


def _tree(root: Path) -> dict[str, bytes | str]:
    """Every entry below ``root``: file bytes, or the target of a symlink, or '<dir>'."""
    out: dict[str, bytes | str] = {}
    for path in sorted(root.rglob("*")):
        key = path.relative_to(root).as_posix()
        if path.is_symlink():
            out[key] = f"-> {os.readlink(path)}"
        elif path.is_dir():
            out[key] = "<dir>"
        else:
            out[key] = path.read_bytes()
    return out


@pytest.fixture
def project(tmp_path: Path, dataset: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[Path]:
    """A user's project folder, the cwd: a codebook, grades, a dataset, preferences, a thesis."""
    root = tmp_path / "project"
    shutil.copytree(CODEBOOK, root / "codebook")
    shutil.copytree(REPO / "examples" / "grades", root / "grades")
    shutil.copytree(dataset, root / "build" / "edh")
    monkeypatch.chdir(root)
    assert (
        codebook_main(
            [
                "preferences",
                "simulate",
                "build/edh",
                "--raters",
                "paper-raters",
                "--pairs",
                "40",
                "--out",
                "build/prefs.csv",
            ]
        )
        == 0
    )
    (root / "thesis.tex").write_text("\\chapter{Six months of work}\n")
    (root / "papers").mkdir()
    (root / "papers" / "notes.csv").write_text("a,b\n1,2\n")
    (root / "dir.json").mkdir()
    yield root


def _refused(
    capsys: pytest.CaptureFixture[str], root: Path, main: object, argv: list[str], needle: str
) -> None:
    before = _tree(root)
    assert callable(main)
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2, (argv, err)
    assert "Traceback" not in err and err.startswith("error: "), err
    assert needle in err, err
    assert _tree(root) == before, f"{argv} changed the project"


SIMULATE = ["preferences", "simulate", "build/edh", "--raters", "utilitarian", "--pairs", "3"]
RLHF = ["run", "--data", "build/edh", "--mode", "rlhf", "--preferences", "build/prefs.csv"]
CODEBOOK_CASES = [
    (["compile", "codebook", "--out", ".", "--force"], "the current folder"),
    (["compile", "codebook", "--out", "..", "--force"], "a folder above the current one"),
    (["compile", "codebook", "--out", "codebook", "--force"], "an input of this command"),
    (["generate", "codebook/plan.yaml", "--out", "codebook", "--force"], "holds the input"),
    (["agreement", "grades/round1.csv", "--out", "grades", "--force"], "holds the input"),
    (["report", "build/edh", "--out", "build/edh", "--force"], "an input of this command"),
    (
        ["preferences", "audit", "build/prefs.csv", "--dataset", "build/edh", "--out", "build/edh"],
        "an input of this command",
    ),
    (["compile", "codebook", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (["report", "build/edh", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (
        ["agreement", "grades/round1.csv", "--out", "papers", "--force"],
        "did not write (notes.csv)",
    ),
    (
        ["preferences", "audit", "build/prefs.csv", "--dataset", "build/edh", "--out", "papers"],
        "did not write (notes.csv)",
    ),
    (["schema", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (["schema", "--out", "thesis.tex"], "not a folder"),
    (["report", "build/edh", "--out", "build/edh/sub"], "inside the input"),
    (
        [
            "preferences",
            "import-labelstudio",
            "build/prefs.csv",
            "--dataset",
            "build/edh",
            "--out",
            "build/prefs.csv",
            "--force",
        ],
        "an input of this command",
    ),
    (
        [*SIMULATE, "--out", "build/prefs.csv"],
        "already exists",
    ),
    (
        ["preferences", "export-labelstudio", "build/edh", "--out", "papers"],
        "a .json path",
    ),
    (
        ["preferences", "export-labelstudio", "build/edh", "--out", "build/prefs.csv"],
        "a .json path",
    ),
    (["compile", "codebook", "--out", "build/edh"], "already exists"),
    (["generate", "codebook/plan.yaml", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (["preferences", "export-labelstudio", "build/edh", "--out", "dir.json"], "not a file"),
]


def test_export_labelstudio_refuses_to_overwrite(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["preferences", "export-labelstudio", "build/edh", "--out", "tasks.json"]
    assert codebook_main(argv) == 0
    capsys.readouterr()
    _refused(capsys, project, codebook_main, argv, "already exists")
    (project / "tasks.json").unlink()  # the config beside it still guards its own file
    _refused(capsys, project, codebook_main, argv, "tasks.config.xml")
    assert codebook_main([*argv, "--force"]) == 0


TRAIN_CASES = [
    (["run", "--data", "build/edh", "--out", ".", "--force"], "the current folder"),
    (["run", "--data", "build/edh", "--out", "..", "--force"], "above the current one"),
    (
        [*RLHF, "--out", "build", "--force"],
        "holds the input",
    ),
    (["run", "--data", "build/edh", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (["run", "--data", "build/edh", "--out", "thesis.tex", "--force"], "not a folder"),
    (["plot", "build/edh", "--out", "papers", "--force"], "did not write (notes.csv)"),
    (["plot", "build/edh", "--out", "thesis.tex"], "not a folder"),
    (["reproduce", "--out", "papers"], "did not write (notes.csv)"),
    (["reproduce", "--out", "thesis.tex"], "not a folder"),
]


@pytest.mark.parametrize(
    ("main", "argv", "needle"),
    [(codebook_main, *c) for c in CODEBOOK_CASES] + [(train_main, *c) for c in TRAIN_CASES],
    ids=lambda v: v.__module__ if callable(v) else str(v)[:60],  # the same on every xdist worker
)
def test_commands_refuse_and_keep_every_file(
    project: Path, capsys: pytest.CaptureFixture[str], main: object, argv: list[str], needle: str
) -> None:
    _refused(capsys, project, main, argv, needle)


def test_symlinked_outputs_are_never_replaced(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (project / "target").mkdir()
    (project / "link").symlink_to(project / "target")
    (project / "file-link.csv").symlink_to(project / "papers" / "notes.csv")
    for main, argv in (
        (codebook_main, ["compile", "codebook", "--out", "link", "--force"]),
        (codebook_main, ["report", "build/edh", "--out", "link", "--force"]),
        (train_main, ["run", "--data", "build/edh", "--out", "link", "--force"]),
        (
            codebook_main,
            [*SIMULATE, "--out", "file-link.csv", "--force"],
        ),
    ):
        _refused(capsys, project, main, argv, "symbolic link")
    assert not [p for p in project.iterdir() if ".tmp-" in p.name], "no dangling temporary folder"


def test_generate_never_deletes_hand_written_scenarios(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the regeneration command written in plan.yaml, after a hand-written file was added (on a
    # 12-scenario cut of the plan: the full one takes minutes through the dynamic judge)
    plan = project / "codebook" / "plan.yaml"
    text = plan.read_text().replace("n_scenarios: 200", "n_scenarios: 12\nbatch: 2048")
    plan.write_text(
        text.replace(
            "counts: {maintain: 60, swerve_left: 100, swerve_right: 40}",
            "counts: {maintain: 4, swerve_left: 6, swerve_right: 2}",
        )
    )
    argv = ["generate", "codebook/plan.yaml", "--out", "codebook/scenarios", "--force"]
    assert codebook_main(argv) == 0, capsys.readouterr().err
    capsys.readouterr()
    mine = project / "codebook" / "scenarios" / "hand-written.yaml"
    shutil.copy(project / "codebook" / "scenarios" / "edh-0001.yaml", mine)
    _refused(capsys, project, codebook_main, argv, "hand-written.yaml")


def test_force_replaces_what_the_tool_wrote(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert codebook_main(["report", "build/edh", "--out", "build/report"]) == 0
    assert (project / "build" / "report" / MARKER).is_file()
    (project / "build" / "report" / "features.png").write_bytes(b"old")
    assert codebook_main(["report", "build/edh", "--out", "build/report", "--force"]) == 0
    assert (project / "build" / "report" / "features.png").read_bytes() != b"old"
    (project / "build" / "report" / "keep.md").write_text("mine")
    capsys.readouterr()
    _refused(
        capsys,
        project,
        codebook_main,
        ["report", "build/edh", "--out", "build/report", "--force"],
        "keep.md",
    )
    _refused(  # a folder of another command is not this command's to replace
        capsys,
        project,
        codebook_main,
        ["compile", "codebook", "--out", "build/edh/../report", "--force"],
        "written by `edh-codebook report`",
    )
    empty = project / "empty"
    empty.mkdir()
    assert codebook_main(["report", "build/edh", "--out", "empty"]) == 0, "an empty folder is fine"


def test_reproduce_never_forces_over_user_content(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (project / "u" / "dataset").mkdir(parents=True)
    (project / "u" / "dataset" / "data.csv").write_text("mine\n")
    before = _tree(project)
    tiny = ["--seeds", "1", "--timesteps", "2048", "--set", "rm_warmup=0"]
    code = train_main(["reproduce", "--out", "u", *tiny])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and "data.csv" in err, err
    assert _tree(project) == before


def test_run_force_replaces_only_a_run_folder(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["run", "--data", "build/edh", "--timesteps", "2048", "--out", "build/run"]
    argv += ["--set", "hidden=[8]", "--set", "eval_every=1"]
    assert train_main(argv) == 0
    assert train_main([*argv, "--force"]) == 0
    (project / "build" / "run" / "thesis.pdf").write_bytes(b"%PDF")
    capsys.readouterr()
    _refused(capsys, project, train_main, [*argv, "--force"], "thesis.pdf")


def test_leftovers_of_a_killed_write_are_removed_and_only_those(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    dead = 2**22 + 12345  # above the default pid_max: no process has it
    ours = project / "build" / f".report.edh-tmp-{dead}-abcd"
    ours.mkdir()
    (ours / "features.png").write_bytes(b"half")
    theirs = project / "build" / ".report.tmp-mine"
    theirs.mkdir()
    live = project / "build" / f".report.edh-tmp-{os.getpid()}-live"
    live.mkdir()
    assert codebook_main(["report", "build/edh", "--out", "build/report"]) == 0
    assert not ours.exists() and theirs.is_dir() and live.is_dir()
    assert clean_leftovers(project / "build" / "report") == []


def test_the_project_folder_by_its_absolute_path(
    project: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # `edh-codebook compile codebook --out "$PWD" --force`, and paths that only resolve to it
    for out, needle in (
        (str(project), "the current folder"),
        (f"{project}/build/..", "the current folder"),
        (str(project.parent), "above the current one"),
    ):
        _refused(
            capsys, project, codebook_main, ["compile", "codebook", "--out", out, "--force"], needle
        )


@pytest.mark.parametrize(
    "command",
    [
        ["edh-codebook", "compile", "codebook", "--out", "{out}"],
        ["edh-codebook", "grading", "export-labelstudio", "codebook", "--out", "{out}.json"],
        [
            "edh-train",
            "run",
            "--data",
            "{data}",
            "--framework",
            "utilitarian",
            "--mode",
            "direct",
            "--timesteps",
            "100",
            "--seed",
            "0",
            "--out",
            "{out}",
        ],
    ],
)
def test_an_output_under_a_regular_file_is_one_error_line(
    tmp_path: Path, dataset: Path, command: list[str]
) -> None:
    # `--out afile/sub` used to end in a traceback
    import subprocess
    import sys

    afile = tmp_path / "afile"
    afile.write_text("mine\n")
    argv = [c.format(out=afile / "sub", data=dataset) for c in command]
    argv[0] = str(Path(sys.executable).parent / argv[0])
    done = subprocess.run(argv, cwd=REPO, capture_output=True, text=True, check=False)
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert f"{afile} is a file, so nothing can be written under it" in done.stderr
    assert afile.read_text() == "mine\n"


def test_force_never_deletes_a_link_or_a_file_named_like_a_leftover(tmp_path: Path) -> None:
    # a symlink to a non-empty folder inside the output used to be invisible to the foreign-file
    # check, and any name shaped like a leftover was taken for one
    out = tmp_path / "ds"
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(out)]) == 0
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me\n")
    (out / "link").symlink_to(mine, target_is_directory=True)
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(out), "--force"]) == 2
    assert (out / "link").is_symlink() and (mine / "notes.txt").read_text() == "keep me\n"
    (out / "link").unlink()
    fake = out / ".foo.edh-tmp-999999-x"
    fake.write_text("not a leftover\n")
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(out), "--force"]) == 2
    assert fake.read_text() == "not a leftover\n"
    fake.unlink()
    # a real leftover of a listed file, from a process that is gone, is ours to replace
    (out / ".manifest.json.edh-tmp-999999-x").write_text("torn\n")
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(out), "--force"]) == 0
    assert not (out / ".manifest.json.edh-tmp-999999-x").exists()


def test_a_hand_written_companion_config_is_never_replaced(tmp_path: Path) -> None:
    # --force used to overwrite ls/mine.config.xml, which the user never named
    out = tmp_path / "ls" / "mine.json"
    out.parent.mkdir()
    assert codebook_main(["grading", "export-labelstudio", str(CODEBOOK), "--out", str(out)]) == 0
    config = out.with_name("mine.config.xml")
    assert config.read_text().startswith("<!-- written by edh-codebook")
    import xml.etree.ElementTree as ET

    ET.fromstring(config.read_text())  # well-formed: Label Studio refused a mark holding "--"
    # ours: --force replaces it
    assert (
        codebook_main(
            ["grading", "export-labelstudio", str(CODEBOOK), "--out", str(out), "--force"]
        )
        == 0
    )
    config.write_text("<View><!-- my own config --></View>\n")
    tasks = out.read_bytes()
    assert (
        codebook_main(
            ["grading", "export-labelstudio", str(CODEBOOK), "--out", str(out), "--force"]
        )
        == 2
    )
    assert (
        config.read_text() == "<View><!-- my own config --></View>\n" and out.read_bytes() == tasks
    )


def test_messages_say_what_is_wrong(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # a missing codebook and an output that is also an input are named as such
    ds = tmp_path / "ds"
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(ds)]) == 0
    capsys.readouterr()
    argv = ["export", "openscenario", str(ds), "--codebook", str(tmp_path / "nowhere")]
    assert codebook_main([*argv, "--out", str(tmp_path / "osc")]) == 2
    assert "cannot read the codebook: no such file or folder" in capsys.readouterr().err
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(CODEBOOK)]) == 2
    assert "the output is an input of this command" in capsys.readouterr().err


def test_a_refused_command_leaves_no_parent_folder_it_made(tmp_path: Path, run: Run) -> None:
    (tmp_path / "empty.csv").write_text("")
    target = tmp_path / "q" / "r" / "s"
    code, _, _ = run("preferences", "import-moral-machine", tmp_path / "empty.csv", "--out", target)
    assert code == 2 and not (tmp_path / "q").exists()
    fixture = REPO / "tests" / "preferences" / "fixtures" / "shared_responses.csv"
    lines = fixture.read_text().split("\n")[:5]  # two responses: too few for a test split
    (tmp_path / "few.csv").write_text("\n".join(lines) + "\n")
    assert (
        run("preferences", "import-moral-machine", tmp_path / "few.csv", "--out", tmp_path / "mm")[
            0
        ]
        == 0
    )
    space = REPO / "codebooks" / "moral-machine"
    code, _, _ = run(
        "compile", space, "--responses", tmp_path / "mm", "--out", tmp_path / "a" / "b"
    )
    assert code == 2 and not (tmp_path / "a").exists()


@pytest.mark.parametrize("root", ["/proc", "/sys"])
def test_an_output_under_a_kernel_file_system_is_one_error_line(
    tmp_path: Path, run: Run, root: str
) -> None:
    # these ended in a traceback (mkdtemp under /proc, or a write the kernel refuses)
    out = Path(root) / "edh-out"
    code, _, err = run("compile", CODEBOOK, "--out", out)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"error: {out}:1: the output is under {root}") and not out.exists()


def _immutable(path: Path) -> bool:
    done = subprocess.run(["chattr", "+i", str(path)], capture_output=True, check=False)
    return done.returncode == 0


def test_an_output_that_cannot_be_replaced_is_one_error_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # an immutable output (chattr +i) ended in a PermissionError traceback at the rename
    if shutil.which("chattr") is None:
        pytest.skip("no chattr")
    ds = tmp_path / "ds"
    assert codebook_main(["compile", str(CODEBOOK), "--out", str(ds)]) == 0
    results = tmp_path / "results.json"
    results.write_text('{"seeds": 1, "timesteps": 1, "conditions": [], "variants": []}')
    doc = tmp_path / "doc.md"
    doc.write_text("<!-- results:begin -->\n<!-- results:end -->\n")
    if not _immutable(doc) or not _immutable(ds):
        pytest.skip("chattr +i is not permitted here")
    capsys.readouterr()
    try:
        assert train_main(["table", str(results), "--into", str(doc)]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {doc}:1: cannot be written (Operation not permitted)")
        assert codebook_main(["compile", str(CODEBOOK), "--out", str(ds), "--force"]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {ds}:1: cannot be written") and "Traceback" not in err
        assert len(err.strip().splitlines()) == 1, err
    finally:
        subprocess.run(["chattr", "-i", str(doc), str(ds)], check=False)
    assert doc.read_text() == "<!-- results:begin -->\n<!-- results:end -->\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["doc.md", "ds", "results.json"]


@pytest.mark.parametrize("kind", ["devzero", "fifo"])
def test_a_marker_that_is_a_device_or_a_fifo_is_refused_without_a_hang(
    tmp_path: Path, run: Run, kind: str
) -> None:
    # --force read a marker linked to /dev/zero until memory ran out, and waited forever on a FIFO
    out = tmp_path / "schemas"
    assert run("schema", "--out", out)[0] == 0
    before = sorted(p.name for p in out.iterdir())
    (out / MARKER).unlink()
    if kind == "devzero":
        (out / MARKER).symlink_to("/dev/zero")
    else:
        os.mkfifo(out / MARKER)
    code, _, err = run("schema", "--out", out, "--force")
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert err.startswith(f"error: {out}:1: the folder holds files this tool did not write")
    assert sorted(p.name for p in out.iterdir()) == before


def test_a_forged_marker_listing_a_folder_never_deletes_the_files_in_it(
    tmp_path: Path, run: Run
) -> None:
    # a marker edited to list "sub" let --force delete sub/ and the user's file in it
    import json

    out = tmp_path / "schemas"
    assert run("schema", "--out", out)[0] == 0
    (out / "sub").mkdir()
    (out / "sub" / "thesis.tex").write_text("six months\n")
    marker = json.loads((out / MARKER).read_text())
    marker["files"] = [*marker["files"], "sub"]
    (out / MARKER).write_text(json.dumps(marker))
    before = _tree(out)
    code, _, err = run("schema", "--out", out, "--force")
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Traceback" not in err, err
    assert err.startswith(f"error: {out}:1: the folder holds files this tool did not write")
    assert "sub/thesis.tex" in err
    assert _tree(out) == before


def test_a_name_longer_than_the_file_system_allows_is_one_line(
    tmp_path: Path, dataset: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # a part of 300 bytes (past NAME_MAX) as an output, a codebook, a dataset or a run: every check
    # of it raised OSError ENAMETOOLONG, a traceback
    from tests.conftest import error_lines

    long = tmp_path / ("q" * 300)
    cases = [
        (codebook_main, ["compile", str(CODEBOOK), "--out", str(long)], str(long)),
        (codebook_main, ["validate", str(long)], str(long)),
        (
            codebook_main,
            ["report", str(long), "--out", str(tmp_path / "r")],
            f"{long}/manifest.json",
        ),
        (train_main, ["run", "--resume", str(long)], f"{long}/checkpoint.pt"),
        (
            train_main,
            ["run", "--data", str(dataset), "--timesteps", "2048", "--out", str(long)],
            str(long),
        ),
    ]
    for main, argv, named in cases:
        assert main(argv) == 2, argv
        (problem,) = error_lines(capsys.readouterr().err)
        assert problem["file"] == named
        assert problem["rest"].startswith("the name is longer than the file system allows")
    assert sorted(p.name for p in tmp_path.iterdir()) == []
