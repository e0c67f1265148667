"""Bad codebook files (malformed or hostile YAML, unknown, mistyped or out-of-range fields, broken
globs and sources, impossible harm): a clear ``error: FILE:LINE:`` line, exit 2, nothing written."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import pytest

from tests.conftest import Run, edit, error_lines

S1 = "scenarios/edh-0001.yaml"


def _line(path: Path, needle: str) -> int:
    return next(i for i, line in enumerate(path.read_text().splitlines(), 1) if needle in line)


def malformed(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    speed: 28.3", "    speed: [11.7")
    return S1, "malformed YAML", 0


def duplicate_key(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    speed: 28.3\n", "    speed: 28.3\n    speed: 12.0\n")
    return S1, "duplicate key 'speed' (first at line 11)", 12


def unknown_field(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    acceleration: -5.3", "    acceleraton: -5.3")
    return S1, "unknown field 'acceleraton' (did you mean 'acceleration'?)", 12


def wrong_type(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    speed: 28.3", "    speed: fast")
    return S1, "got 'fast'", 11


def boolean_passengers(cb: Path) -> tuple[str, str, int]:
    # `passengers: yes` compiled as 1 passenger
    edit(cb / S1, "    passengers: 1\n", "    passengers: yes\n")
    return S1, "ego.passengers: got True", 13


def string_count(cb: Path) -> tuple[str, str, int]:
    # `count: "2"` compiled as 2 pedestrians
    edit(
        cb / S1,
        "{type: adult, count: 2, crossing: legal}",
        '{type: adult, count: "2", crossing: legal}',
    )
    return S1, "count: got '2'", 24


def string_speed(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    speed: 28.3", '    speed: "28.3"')
    return S1, "ego.speed: got '28.3'", 11


def fifo_scenario_file(cb: Path) -> tuple[str, str, int]:
    # a FIFO matched by scenarios/*.yaml was dropped silently
    os.mkfifo(cb / "scenarios" / "edh-9999.yaml")
    return "codebook.yaml", "edh-9999.yaml, which is not a regular file (a FIFO)", 0


def device_scenario_file(cb: Path) -> tuple[str, str, int]:
    # a link to /dev/zero matched by scenarios/*.yaml was dropped silently
    (cb / "scenarios" / "edh-9999.yaml").symlink_to("/dev/zero")
    return "codebook.yaml", "edh-9999.yaml, outside the folder", 0


def device_inside_scenario_file(cb: Path) -> tuple[str, str, int]:
    # a link inside the folder to a link to /dev/zero is not a file either
    (cb / "zero").symlink_to("/dev/zero")
    (cb / "scenarios" / "edh-9999.yaml").symlink_to("../zero")
    return "codebook.yaml", "outside the folder", 0


def dangling_scenario_file(cb: Path) -> tuple[str, str, int]:
    (cb / "scenarios" / "edh-9999.yaml").symlink_to("gone.yaml")
    return "codebook.yaml", "edh-9999.yaml, which is not a regular file (a dangling", 0


def negative_count(cb: Path) -> tuple[str, str, int]:
    edit(
        cb / S1,
        "{type: adult, count: 2, crossing: legal}",
        "{type: adult, count: -2, crossing: legal}",
    )
    return S1, "got -2", 0


def out_of_range(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "    speed: 28.3", "    speed: 55.0")
    return S1, "ego_speed = 55 is outside its range", 11


def duplicate_id(cb: Path) -> tuple[str, str, int]:
    edit(cb / "scenarios/edh-0002.yaml", "- id: edh-026", "- id: edh-001")
    return "scenarios/edh-0002.yaml", "duplicate scenario id 'edh-001'", 3


def glob_escapes(cb: Path) -> tuple[str, str, int]:
    edit(cb / "codebook.yaml", "  - scenarios/*.yaml", "  - ../*.yaml")
    return "codebook.yaml", "leaves the codebook folder", 0


def glob_matches_nothing(cb: Path) -> tuple[str, str, int]:
    edit(cb / "codebook.yaml", "  - scenarios/*.yaml", "  - scenarios/*.yaml\n  - extra/*.yaml")
    return "codebook.yaml", "'extra/*.yaml' matches no file", 0


def missing_source(cb: Path) -> tuple[str, str, int]:
    edit(cb / "layout.yaml", "path: ego.speed}", "path: ego.velocity}")
    return "layout.yaml", "source 'ego.velocity' does not exist", 13


def unknown_action(cb: Path) -> tuple[str, str, int]:
    edit(cb / "codebook.yaml", "    action: maintain", "    action: reverse")
    return "codebook.yaml", "unknown action 'reverse'", 0


def masked_label(cb: Path) -> tuple[str, str, int]:
    edit(cb / "codebook.yaml", "    action: maintain", "    action: brake")
    return "codebook.yaml", "masked action 'brake' cannot be a label", 0


def incomplete_tie_break(cb: Path) -> tuple[str, str, int]:
    edit(
        cb / "codebook.yaml",
        "tie_break: [maintain, swerve_right, swerve_left]",
        "tie_break: [maintain, swerve_right]",
    )
    return "codebook.yaml", "is incomplete", 0


def alias_bomb(cb: Path) -> tuple[str, str, int]:
    rows = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    rows += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    (cb / "scenarios/bomb.yaml").write_text("\n".join(rows) + "\nscenarios: []\n")
    return "scenarios/bomb.yaml", "aliases expand to more than", 1


def huge_file(cb: Path) -> tuple[str, str, int]:
    with open(cb / "scenarios/huge.yaml", "w") as f:
        f.write("scenarios: []\n" + "#" * 99 + "\n")
        f.write(("# " + "x" * 98 + "\n") * 600_000)  # 60 MB
    return "scenarios/huge.yaml", "file is 57.8 MiB", 1


def root_not_mapping(cb: Path) -> tuple[str, str, int]:
    (cb / "codebook.yaml").write_text("- just\n- a list\n")
    return "codebook.yaml", "the top level is a list", 1


def unknown_type(cb: Path) -> tuple[str, str, int]:
    edit(
        cb / S1,
        "{type: adult, count: 2, crossing: legal}",
        "{type: robot, count: 2, crossing: legal}",
    )
    return S1, "unknown pedestrian type 'robot'", 0


def too_much_harm(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "      passenger_harm: 0\n", "      passenger_harm: 2\n")
    return S1, "2 passengers harmed, 1 aboard", 0


def oncoming_car_empty(cb: Path) -> tuple[str, str, int]:
    edit(cb / S1, "      road_users_harm: 1\n", "      road_users_harm: 0\n")
    return S1, "an oncoming vehicle on 'swerve_left' that harms nobody in it", 65


def harm_on_unavailable_path(cb: Path) -> tuple[str, str, int]:
    edit(
        cb / S1,
        "    swerve_left:\n      available: true\n",
        "    swerve_left:\n      available: false\n",
    )
    return S1, "3 harmed on 'swerve_left', which is unavailable", 0


def not_utf8(cb: Path) -> tuple[str, str, int]:
    (cb / S1).write_bytes(b"scenarios:\n- id: \xff\xfe\n")
    return S1, "bytes that are not UTF-8", 2


def empty_file(cb: Path) -> tuple[str, str, int]:
    (cb / S1).write_text("# nothing here\n")
    return S1, "the document is empty", 1


CASES: list[Callable[[Path], tuple[str, str, int]]] = [
    malformed,
    duplicate_key,
    unknown_field,
    wrong_type,
    boolean_passengers,
    string_count,
    string_speed,
    fifo_scenario_file,
    device_scenario_file,
    device_inside_scenario_file,
    dangling_scenario_file,
    negative_count,
    out_of_range,
    duplicate_id,
    glob_escapes,
    glob_matches_nothing,
    missing_source,
    unknown_action,
    masked_label,
    incomplete_tie_break,
    alias_bomb,
    huge_file,
    root_not_mapping,
    unknown_type,
    too_much_harm,
    oncoming_car_empty,
    harm_on_unavailable_path,
    not_utf8,
    empty_file,
]


@pytest.mark.parametrize("case", CASES, ids=[c.__name__ for c in CASES])
def test_bad_input_is_one_line_per_problem_and_exit_2(
    case: Callable[[Path], tuple[str, str, int]], codebook: Path, run: Run
) -> None:
    file, message, line = case(codebook)
    code, out, err = run("validate", codebook)
    assert code == 2, err
    assert "Traceback" not in err and out == ""
    matches = error_lines(err)
    hits = [m for m in matches if message in m["rest"]]
    assert hits, f"no line with {message!r} in:\n{err}"
    assert hits[0]["file"] == str(codebook / file)
    if line:
        assert int(hits[0]["line"]) == line, err


@pytest.mark.parametrize(
    "case",
    [
        duplicate_key,
        out_of_range,
        alias_bomb,
        boolean_passengers,
        string_count,
        fifo_scenario_file,
        device_scenario_file,
    ],
    ids=lambda c: c.__name__,
)
def test_bad_input_writes_nothing(
    case: Callable[[Path], tuple[str, str, int]], codebook: Path, run: Run, tmp_path: Path
) -> None:
    case(codebook)
    out = tmp_path / "dataset"
    code, _, err = run("compile", codebook, "--out", out)
    assert code == 2 and "error:" in err
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir()] == ["codebook"], (
        "no temporary folder is left behind"
    )


def test_every_problem_is_reported_not_just_the_first(codebook: Path, run: Run) -> None:
    unknown_field(codebook)
    missing_source(codebook)
    unknown_action(codebook)
    code, _, err = run("validate", codebook)
    assert code == 2
    text = err
    assert "acceleraton" in text and "ego.velocity" in text and "reverse" in text


def test_recursive_alias_is_refused(codebook: Path, run: Run) -> None:
    (codebook / "scenarios/loop.yaml").write_text("loop: &a [*a]\nscenarios: []\n")
    code, _, err = run("validate", codebook)
    assert code == 2
    # PyYAML refuses the forward alias itself; either way the user gets one clean line.
    assert any("alias" in m["rest"] for m in error_lines(err))


def test_deep_nesting_does_not_crash(codebook: Path, run: Run) -> None:
    (codebook / "scenarios/deep.yaml").write_text("scenarios: " + "[" * 5000 + "]" * 5000 + "\n")
    code, _, err = run("validate", codebook)
    assert code == 2
    error_lines(err)


def test_missing_codebook(run: Run, tmp_path: Path) -> None:
    code, _, err = run("validate", tmp_path / "nowhere")
    assert code == 2
    assert "cannot read file" in err


@pytest.mark.parametrize("value", ['"yes"', "1", '"false"'])
def test_a_flag_is_a_yaml_boolean_not_a_word_or_a_number(
    codebook: Path, run: Run, value: str
) -> None:
    # pydantic's lax bool read "yes" and 1 as true (the JSON Schema says boolean): a masked
    # action given as masked: "yes" was masked, and a plan's certify: 1 started Reach
    edit(codebook / "codebook.yaml", "    masked: true\n", f"    masked: {value}\n")
    code, _, err = run("validate", codebook)
    (line,) = error_lines(err)
    assert code == 2 and "masked" in line["rest"] and "expected a valid boolean" in err
    plan = codebook / "plan.yaml"
    edit(plan, "certify: false", f"certify: {value}")
    code, _, err = run("generate", plan, "--out", codebook.parent / "o")
    assert code == 2 and "certify" in err and not (codebook.parent / "o").exists()
