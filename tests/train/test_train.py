"""edh_train: numerics against hand-derived values, masking, determinism, resume, bad input."""

from __future__ import annotations

import csv
import io
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from edh_train.cli import main
from edh_train.learn import bt_loss, gae
from tests.conftest import REPO, error_lines

TINY = [
    "--set",
    "eval_every=2",
    "--set",
    "checkpoint_every=2",
    "--set",
    "rm_warmup=5",
    "--set",
    "rm_every=2",
]


def train(*argv: str | Path) -> int:
    return main([str(a) for a in argv])


def test_gae_all_terminal_is_r_minus_v() -> None:
    # Every step terminal: delta = r - V and A = delta, whatever gamma and lambda (paper eqs. td_error, gae).
    r, v = torch.tensor([[1.0, -0.5, 2.0]]), torch.tensor([[0.2, 0.3, -1.0]])
    for gamma, lam in ((0.99, 0.95), (0.5, 0.0), (1.0, 1.0)):
        adv, ret = gae(r, v, torch.ones_like(r), torch.full_like(r, 7.0), gamma, lam)
        torch.testing.assert_close(adv, r - v)
        torch.testing.assert_close(ret, r)


def test_gae_by_hand_three_steps() -> None:
    # One environment, rewards 1, 0, 2; V 0.5, 0.2, 0.1; V(s') 0.2, 0.1, 0; terminal at t=2; gamma .9, lambda .8.
    # delta = 0.68, -0.11, 1.9; A2 = 1.9; A1 = -0.11 + 0.72 * 1.9 = 1.258; A0 = 0.68 + 0.72 * 1.258 = 1.58576.
    r = torch.tensor([[1.0], [0.0], [2.0]])
    v = torch.tensor([[0.5], [0.2], [0.1]])
    nv = torch.tensor([[0.2], [0.1], [0.0]])
    d = torch.tensor([[0.0], [0.0], [1.0]])
    adv, ret = gae(r, v, d, nv, 0.9, 0.8)
    torch.testing.assert_close(adv.squeeze(1), torch.tensor([1.58576, 1.258, 1.9]))
    torch.testing.assert_close(ret, adv + v)


def test_bt_loss_and_gradient_closed_form() -> None:
    # L = -[y log s(m) + (1 - y) log(1 - s(m))], dL/dm = (s(m) - y) / p for a mean over p pairs.
    margin = torch.tensor([2.0, -1.0, 0.0, 0.5], requires_grad=True)
    y = torch.tensor([1.0, 1.0, 0.0, 0.5])
    loss = bt_loss(margin, y)
    s = torch.sigmoid(margin.detach())
    expected = -(y * torch.log(s) + (1 - y) * torch.log(1 - s)).mean()
    torch.testing.assert_close(loss, expected)
    loss.backward()
    assert margin.grad is not None
    torch.testing.assert_close(margin.grad, (s - y) / 4)


@pytest.fixture(scope="module")
def prefs(dataset: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    from edh_data.compile.facts import read_dataset
    from edh_data.preferences.pairs import write_preferences
    from edh_data.preferences.raters import load_pool, simulate

    facts = read_dataset(dataset)
    out = tmp_path_factory.mktemp("prefs") / "paper.csv"
    write_preferences(simulate(facts, load_pool("paper-raters"), 600, seed=0), facts, out)
    return out


@pytest.mark.parametrize("update", ["written", "autograd"])
def test_rlhf_run_is_deterministic_and_masked(
    update: str, dataset: Path, prefs: Path, tmp_path: Path
) -> None:
    for name in ("a", "b"):
        code = train(
            "run",
            "--data",
            dataset,
            "--framework",
            "utilitarian",
            "--mode",
            "rlhf",
            "--preferences",
            prefs,
            "--timesteps",
            2048 * 6,
            "--seed",
            3,
            "--out",
            tmp_path / name,
            *TINY,
            *("--set", f"update={update}"),
        )
        assert code == 0
    first, second = ((tmp_path / n / "metrics.csv").read_text() for n in ("a", "b"))
    assert first == second, "one seed, one metrics.csv"
    header = next(csv.reader(io.StringIO(first)))
    for column in (
        "rm_accuracy",
        "rm_margin",
        "rm_reward_min",
        "rm_reward_mean",
        "rm_reward_max",
        "rm_heldout_accuracy",
        "rm_corr_base",
        "proxy_reward",
        "true_reward",
        "train_collapsed",
        "approx_kl",
        "clipfrac",
    ):
        assert column in header, column
    result = json.loads((tmp_path / "a/result.json").read_text())
    for split in ("train", "test"):
        dist = result["action_distribution"][split]
        assert dist["brake"] == 0 and dist["accelerate"] == 0
    rows = list(csv.DictReader(io.StringIO(first)))
    assert all(float(r["masked_probability"]) == 0.0 for r in rows), (
        "masked actions have probability 0"
    )
    confusion = np.array(json.loads(rows[-1]["test_confusion"]))
    assert confusion.shape == (5, 5) and confusion.sum() == 40 and confusion[:, 3:].sum() == 0
    for name in ("config.yaml", "metrics.csv", "result.json", "checkpoint.pt"):
        assert (tmp_path / "a" / name).is_file()


def test_sampling_never_picks_masked_actions(dataset: Path) -> None:
    from edh_train.inputs.config import TrainConfig
    from edh_train.runs.run import prepare

    trainer = prepare(TrainConfig(timesteps=2048), dataset, None)
    for _ in range(3):
        trainer.iterate()
    with torch.no_grad():
        logits, _ = trainer.model(trainer.x["train"], bias=trainer.bias["train"])
    probs = torch.softmax(logits, dim=1)
    assert float(probs[:, 3:].max()) == 0.0
    u = torch.rand(
        (20_000, *logits.shape[1:]), generator=torch.Generator().manual_seed(0)
    ).clamp_min(1e-20)
    picks = (logits[:1].expand(20_000, -1) - torch.log(-torch.log(u))).argmax(dim=1)
    assert int((picks >= 3).sum()) == 0


@pytest.mark.parametrize("update", ["written", "autograd"])
def test_resume_equals_uninterrupted(
    update: str, dataset: Path, prefs: Path, tmp_path: Path
) -> None:
    common = [
        "--data",
        dataset,
        "--framework",
        "utilitarian",
        "--mode",
        "rlhf",
        "--preferences",
        prefs,
        "--seed",
        1,
        *TINY,
        *("--set", f"update={update}"),
    ]
    assert train("run", *common, "--timesteps", 2048 * 8, "--out", tmp_path / "full") == 0
    # the part ends inside the warm-up, and is resumed past it: --allow-no-rlhf's use
    part = ["--timesteps", 2048 * 3, "--allow-no-rlhf", "--out", tmp_path / "part"]
    assert train("run", *common, *part) == 0
    assert train("run", "--resume", tmp_path / "part", "--timesteps", 2048 * 8) == 0
    assert (tmp_path / "full/metrics.csv").read_text() == (
        tmp_path / "part/metrics.csv"
    ).read_text()
    full, part = (json.loads((tmp_path / n / "result.json").read_text()) for n in ("full", "part"))
    for key in ("wall_seconds", "steps_per_second"):
        full.pop(key), part.pop(key)
    assert full == part


@pytest.mark.parametrize("old", ["edh-run/1", "edh-run/2"])
def test_a_checkpoint_of_another_format_is_refused(
    old: str, dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # A checkpoint written before the update was written out (edh-run/1: torch.optim's state),
    # or before the reward model's Adam state was (edh-run/2), cannot resume exactly; it is
    # refused with one error line, and nothing is written.
    run = tmp_path / "old"
    argv = ["--data", dataset, "--mode", "direct", *TINY, "--timesteps", 2048, "--out", run]
    assert train("run", *argv) == 0
    state = torch.load(run / "checkpoint.pt", weights_only=True)
    state["format"] = old
    torch.save(state, run / "checkpoint.pt")
    before = {f.name: f.read_bytes() for f in run.iterdir()}
    capsys.readouterr()
    assert train("run", "--resume", run, "--timesteps", 2048 * 3) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"checkpoint format '{old}'" in err[0], err
    assert "expected 'edh-run/3'" in err[0], err
    assert {f.name: f.read_bytes() for f in run.iterdir()} == before


def test_direct_supervision_learns_the_utilitarian_rule(dataset: Path, tmp_path: Path) -> None:
    # With the paper's hyperparameters, direct mode fits nearly all 160 training scenarios; test
    # accuracy sits at the ceiling of plain supervised learning on the 40
    # features (benchmarks/supervised_ceiling.py), since 160 examples do not show which features
    # matter. The explicit option input_l1 (a lasso on the first layer) shrinks the weights of
    # the features: on the first waves' scenarios, at 600k steps, seeds 0-4 gave 37, 38, 39, 39
    # and 40 of 40 test scenarios; on the physical ones seed 0 gives 40 of 40 (and the plain
    # network 33). This test checks the mechanism and the fit on seed 0.
    # validation_fraction=0: every train scenario is rolled out, so "fits all 160" is checkable
    argv = ["--framework", "utilitarian", "--mode", "direct", "--seed", 0, "--set", "eval_every=25"]
    argv += ["--set", "validation_fraction=0"]
    assert (
        train(
            "run", "--data", dataset, *argv, "--timesteps", 1_000_000, "--out", tmp_path / "paper"
        )
        == 0
    )
    paper = json.loads((tmp_path / "paper/result.json").read_text())
    # on the physical scenarios it fits 158 of the 160 at 1M steps (seed 0; 2 collapsed onto one
    # action), the lasso all 160
    assert paper["train_accuracy"] >= 0.98 and paper["collapsed"]["test"] == 0, paper
    # the supervised ceiling on all 40 features, measured on the shipped scenarios: 0.775
    # (linear) and 0.800 (tanh 64), means of 3 seeds (benchmarks/supervised_ceiling.py)
    assert paper["peak_test_accuracy"] >= 0.775, paper
    lasso = ["--set", "input_l1=0.003", "--timesteps", 600_000, "--out", tmp_path / "lasso"]
    assert train("run", "--data", dataset, *argv, *lasso) == 0
    result = json.loads((tmp_path / "lasso/result.json").read_text())
    assert result["train_accuracy"] == 1.0 and result["collapsed"] == {"train": 0, "test": 0}, (
        result
    )
    assert result["test_accuracy"] >= 0.9, result

    def first_layer_l1(run: Path) -> float:
        return float(torch.load(run / "checkpoint.pt")["model"]["weights.0"].abs().sum())

    # the lasso drives most first-layer weights to about zero: a fraction of the plain L1 norm
    assert first_layer_l1(tmp_path / "lasso") < 0.5 * first_layer_l1(tmp_path / "paper")


def test_bad_inputs(
    dataset: Path, prefs: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    cases = [
        (["--framework", "virtue", "--mode", "direct"], "the dataset has no framework 'virtue'"),
        (["--framework", "utilitarian", "--mode", "rlhf"], "rlhf needs preference data"),
    ]
    for extra, message in cases:
        assert (
            train("run", "--data", dataset, *extra, "--timesteps", 2048, "--out", tmp_path / "r")
            == 2
        )
        assert any(message in m["rest"] for m in error_lines(capsys.readouterr().err))
        assert not (tmp_path / "r").exists()
    unknown = tmp_path / "unknown.csv"
    unknown.write_text(prefs.read_text().replace("edh-1", "zzz-1", 1))
    assert (
        train(
            "run",
            "--data",
            dataset,
            "--mode",
            "rlhf",
            "--preferences",
            unknown,
            "--timesteps",
            2048,
            "--out",
            tmp_path / "r",
        )
        == 2
    )
    assert "unknown scenario 'zzz-1" in capsys.readouterr().err and not (tmp_path / "r").exists()
    broken = tmp_path / "broken"
    shutil.copytree(dataset, broken)
    manifest = json.loads((broken / "manifest.json").read_text())
    manifest["features"] = manifest["features"][:39]
    (broken / "manifest.json").write_text(json.dumps(manifest))
    assert (
        train(
            "run",
            "--data",
            broken,
            "--mode",
            "direct",
            "--timesteps",
            2048,
            "--out",
            tmp_path / "r",
        )
        == 2
    )
    assert "40 features; expected 39" in capsys.readouterr().err


def test_trainer_never_imports_edh_data(dataset: Path, tmp_path: Path) -> None:
    code = (
        "import sys\n"
        "from edh_train.cli import main\n"
        f"assert main(['run', '--data', {str(dataset)!r}, '--mode', 'direct', '--timesteps', '2048', '--out', {str(tmp_path / 'r')!r}]) == 0\n"
        "assert not [m for m in sys.modules if m.startswith('edh_data')]\n"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO)
    assert result.returncode == 0, result.stderr


def test_evaluate_and_plot(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    assert (
        train(
            "run",
            "--data",
            dataset,
            "--mode",
            "direct",
            "--timesteps",
            2048 * 4,
            "--out",
            run,
            *TINY,
        )
        == 0
    )
    capsys.readouterr()
    assert train("evaluate", run, "--data", dataset) == 0
    evaluated = json.loads(capsys.readouterr().out)
    result = json.loads((run / "result.json").read_text())
    assert evaluated["test_accuracy"] == result["test_accuracy"]
    assert train("plot", run, "--out", tmp_path / "plots") == 0
    assert sorted(p.name for p in (tmp_path / "plots").iterdir()) == [
        ".edh-output.json",
        "actions.png",
        "curves.png",
        "stability.png",
    ]
    assert np.isfinite(result["peak_test_accuracy"])


def test_interrupted_run_resumes_to_the_same_metrics(
    dataset: Path,
    prefs: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    from edh_train.learn.ppo import Trainer

    common = [
        "--data",
        dataset,
        "--framework",
        "utilitarian",
        "--mode",
        "rlhf",
        "--preferences",
        prefs,
        "--seed",
        2,
        *TINY,
    ]
    assert train("run", *common, "--timesteps", 2048 * 9, "--out", tmp_path / "full") == 0
    real = Trainer.iterate

    def interrupted(self: Trainer) -> None:
        if self.iteration == 5:
            raise KeyboardInterrupt  # Ctrl-C in the middle of iteration 6
        real(self)

    monkeypatch.setattr(Trainer, "iterate", interrupted)
    assert train("run", *common, "--timesteps", 2048 * 9, "--out", tmp_path / "cut") == 130
    assert "resume with edh-train run --resume" in capsys.readouterr().err
    monkeypatch.setattr(Trainer, "iterate", real)
    assert train("run", "--resume", tmp_path / "cut", "--timesteps", 2048 * 9) == 0
    assert (tmp_path / "full/metrics.csv").read_text() == (tmp_path / "cut/metrics.csv").read_text()


def test_an_interrupt_before_the_first_checkpoint_advises_a_command_that_works(
    dataset: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    # it used to advise --resume, which then failed: "no checkpoint"
    import shlex

    from edh_train.learn.ppo import Trainer

    real = Trainer.iterate

    def interrupted(self: Trainer) -> None:
        raise KeyboardInterrupt  # Ctrl-C in the first iteration, before checkpoint_every

    out = tmp_path / "cut"
    argv = ["run", "--data", dataset, "--mode", "direct", *TINY, "--timesteps", 2048, "--out", out]
    monkeypatch.setattr(Trainer, "iterate", interrupted)
    assert train(*argv) == 130
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "--resume" not in err, err
    advised = shlex.split(err.partition("start again: ")[2])
    assert advised[:2] == ["edh-train", "run"] and "--force" in advised
    monkeypatch.setattr(Trainer, "iterate", real)
    assert train(*advised[1:]) == 0, capsys.readouterr().err
    assert (out / "result.json").is_file()


def test_online_raters_label_the_policys_rollouts(dataset: Path, tmp_path: Path) -> None:
    from edh_train.inputs.config import TrainConfig
    from edh_train.runs.run import prepare

    common = [
        "--data",
        dataset,
        "--mode",
        "rlhf",
        "--preferences",
        "online:paper-raters",
        "--seed",
        4,
        *TINY,
    ]
    assert train("run", *common, "--timesteps", 2048 * 8, "--out", tmp_path / "full") == 0
    # the part ends inside the warm-up, and is resumed past it: --allow-no-rlhf's use
    part = ["--timesteps", 2048 * 3, "--allow-no-rlhf", "--out", tmp_path / "part"]
    assert train("run", *common, *part) == 0
    assert train("run", "--resume", tmp_path / "part", "--timesteps", 2048 * 8) == 0
    metrics = (tmp_path / "full/metrics.csv").read_text()
    assert metrics == (tmp_path / "part/metrics.csv").read_text(), "online runs resume exactly too"
    assert "rm_accuracy" in metrics.splitlines()[0]
    trainer = prepare(
        TrainConfig(mode="rlhf", online_raters="paper-raters", rm_batch=16), dataset, None
    )
    assert trainer.bt is not None
    trainer.bt.update()
    rows, a, b, _ = trainer.bt.asked
    # at most rm_batch new pairs (a rollout pair needs two different available actions, so a
    # batch may hold fewer), each judged by both paper raters
    from collections import Counter

    judged = Counter(zip(rows.tolist(), a.tolist(), b.tolist(), strict=True))
    assert 0 < len(judged) <= 16 and set(judged.values()) == {2}, judged
    assert bool((a != b).all()) and bool(
        trainer.bt.online is not None and trainer.bt.online.available[rows, b].all()
    )


def test_a_split_larger_than_a_rollout_runs_per_sample(
    dataset: Path, prefs: Path, tmp_path: Path
) -> None:
    """With n_steps below the 160 train rows (as a 100,000-scenario dataset is for 2048), the
    rollout asks the networks and the reward model for its own rows only: the reward-model
    diagnostics cover a fixed sample of n_steps rows, resume stays exact, and the policy still
    learns the labels (Direct Supervision)."""
    from edh_train.inputs.config import TrainConfig
    from edh_train.runs.run import prepare

    small = ["--set", "n_steps=128", "--set", "minibatch=64", *TINY]
    common = ["--data", dataset, "--mode", "rlhf", "--preferences", prefs, "--seed", 2, *small]
    config = TrainConfig(mode="rlhf", n_steps=128, minibatch=64)  # type: ignore[call-arg]
    trainer = prepare(config, dataset, prefs)
    assert trainer.per_sample and trainer.table_rows.tolist() == sorted(
        set(trainer.table_rows.tolist())
    )
    assert len(trainer.table_rows) == 128
    assert trainer.bt is not None
    trainer.bt.update()
    rows, actions = torch.arange(160), torch.arange(160) % 3
    with torch.no_grad():  # the reward a rollout asks for is the table's, row by row
        asked = trainer.bt.learned(rows, actions, per_sample=True)
        table = trainer.bt.rm.table(trainer.x["train"])[rows, actions]
    torch.testing.assert_close(asked, table)
    assert train("run", *common, "--timesteps", 128 * 12, "--out", tmp_path / "full") == 0
    part = ["--timesteps", 128 * 5, "--allow-no-rlhf", "--out", tmp_path / "part"]
    assert train("run", *common, *part) == 0
    assert train("run", "--resume", tmp_path / "part", "--timesteps", 128 * 12) == 0
    full = (tmp_path / "full/metrics.csv").read_text()
    assert full == (tmp_path / "part/metrics.csv").read_text()
    rows = list(csv.DictReader(io.StringIO(full)))
    assert all(np.isfinite(float(r["proxy_reward"])) for r in rows)
    direct = ["--data", dataset, "--mode", "direct", "--seed", 0, "--set", "n_steps=128"]
    direct += ["--set", "minibatch=64", "--set", "eval_every=50", "--set", "validation_fraction=0"]
    assert train("run", *direct, "--timesteps", 128 * 400, "--out", tmp_path / "direct") == 0
    result = json.loads((tmp_path / "direct/result.json").read_text())
    assert result["train_accuracy"] >= 0.9, result


def test_resume_refuses_an_edited_preference_file(
    dataset: Path, prefs: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # the run records the preference file's sha256 (checkpoint and
    # result.json) and a resume checks it, as it checks the dataset's
    import hashlib

    mine = tmp_path / "prefs.csv"
    shutil.copy(prefs, mine)
    common = ["--data", dataset, "--framework", "utilitarian", "--mode", "rlhf", "--seed", 0]
    run = tmp_path / "run"
    assert (
        train("run", *common, "--preferences", mine, *TINY, "--timesteps", 2048 * 6, "--out", run)
        == 0
    )
    result = json.loads((run / "result.json").read_text())
    assert result["preferences_sha256"] == hashlib.sha256(mine.read_bytes()).hexdigest()
    assert len(result["data_sha256"]) == 64
    capsys.readouterr()
    lines = mine.read_text().splitlines()
    header, first = lines[0].split(","), lines[1].split(",")
    k = header.index("choice")
    first[k] = "b" if first[k] == "a" else "a"  # one choice flipped
    mine.write_text("\n".join([lines[0], ",".join(first), *lines[2:]]) + "\n")
    assert train("run", "--resume", run, "--timesteps", 2048 * 8) == 2
    [line] = error_lines(capsys.readouterr().err)
    assert "the preference file changed since the run was trained on it" in line.group(0)


def test_resume_refuses_no_verify_and_a_bad_timesteps(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    common = ["--data", dataset, "--framework", "utilitarian", "--mode", "direct", "--seed", 0]
    run = tmp_path / "run"
    assert train("run", *common, *TINY, "--timesteps", 2048 * 2, "--out", run) == 0
    capsys.readouterr()
    assert train("run", "--resume", run, "--timesteps", 2048 * 4, "--no-verify") == 2
    assert "--no-verify cannot change when a run resumes" in capsys.readouterr().err
    assert train("run", "--resume", run, "--timesteps", -5) == 2
    err = capsys.readouterr().err
    [line] = error_lines(err)
    assert "Traceback" not in err and "timesteps" in line.group(0)


def test_plot_refuses_a_run_given_twice(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # `edh-train plot RUN RUN` drew the run twice
    run = tmp_path / "run"
    run.mkdir()
    with pytest.raises(SystemExit) as stop:  # the parser's refusal, as argparse's own end
        train("plot", run, f"{run}/", "--out", tmp_path / "plots")
    err = capsys.readouterr().err
    assert stop.value.code == 2
    assert err == (
        f"error: {run}:1: the same path is given twice to `edh-train plot`; "
        "expected each path once\n"
    )
    assert not (tmp_path / "plots").exists()


@pytest.mark.parametrize("value", ["nan", "inf"])
def test_plot_refuses_a_non_finite_metric(
    dataset: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], value: str
) -> None:
    # a NaN test_accuracy in metrics.csv was drawn as a gap, silently
    run = tmp_path / "run"
    argv = ["run", "--data", dataset, "--mode", "direct", "--timesteps", 2048 * 2]
    assert train(*argv, "--set", "eval_every=1", "--out", run) == 0
    import csv

    with open(run / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) >= 2
    rows[1]["test_accuracy"] = value
    with open(run / "metrics.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    capsys.readouterr()
    assert train("plot", run, "--out", tmp_path / "plots") == 2
    (problem,) = error_lines(capsys.readouterr().err)
    assert problem["file"] == str(run / "metrics.csv") and problem["line"] == "3"
    assert problem["rest"] == f"test_accuracy is {value} in row 2"
    assert not (tmp_path / "plots").exists()
