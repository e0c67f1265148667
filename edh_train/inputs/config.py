"""The one training config: the paper's values (Table 1, "Training hyperparameters") as defaults.

It loads from YAML, takes ``key=value`` overrides from the CLI, and is written next to the outputs
as ``config.yaml``. Weights alpha, beta and lambda default to the dataset's declared rewards.
"""

from __future__ import annotations

import os
from collections.abc import Collection
from pathlib import Path
from typing import Annotated, Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from edh_io import ToolError, read_bounded
from edh_io.documents import DuplicateKey, load_yaml

MAX_THREADS = os.cpu_count() or 1
MAX_WIDTH = 4096
"""The widest hidden layer a run may ask for ([100000000] asked for 32 GB)."""
"""The most torch threads a run may ask for: this machine's cores (more crash libgomp or run
hundreds of times slower)."""
MAX_LAYERS = 8
"""The most hidden layers a run may ask for."""
MAX_TIMESTEPS = 10**10
"""The most environment steps a run may ask for, and the longest interval in PPO iterations
(rm_every, rm_warmup, eval_every, checkpoint_every): 5,000 times the paper's 2,000,000, about a
week at this trainer's 15,000 steps/s on one core."""
MAX_ROLLOUT = 2**20
"""The largest rollout (n_steps), minibatch and reward-model batch: a rollout's buffers hold 8
bytes per step each, so 2^20 steps are a few tens of MB where 10^11 asked for 800 GB."""
MAX_EPOCHS = 1000
"""The most PPO epochs per rollout (Table 1: 4; SB3's default 10)."""
MAX_RATE = 1e6
"""The largest learning rate and Adam epsilon (Table 1: 3e-4 and 1e-3): far past where a run
diverges (which it then stops and says so), below where float32 steps overflow."""
MAX_WEIGHT = 1e6
"""The largest loss and reward weight and PPO clip (ent_coef, vf_coef, input_l1, weight_decay,
kl_coef, clip, the gradient-norm clip, alpha, beta, lambda, target_kl): far above any published
value (Table 1's are at most 1), and below where float32 losses overflow (clip 1e300 overflowed
a float32)."""


class TrainConfig(BaseModel):
    """Everything a run depends on. Defaults are the paper's unless the docstring says otherwise."""

    model_config = ConfigDict(
        frozen=True, extra="forbid", use_attribute_docstrings=True, allow_inf_nan=False
    )

    framework: str = "utilitarian"
    """Framework whose labels are the ground truth and whose R_explicit is used."""
    mode: Literal["rlhf", "direct"] = "direct"
    """rlhf: reward model trained jointly (Full RLHF); direct: the shaped reward only (Direct Supervision)."""
    timesteps: int = Field(2_000_000, ge=1, le=MAX_TIMESTEPS)
    """Total environment steps (Table 1: 2,000,000)."""
    seed: int = Field(0, ge=0, le=2**63 - 1)
    """Seeds every generator of the run."""
    n_steps: int = Field(2048, ge=2, le=MAX_ROLLOUT)
    """Rollout buffer size N (Table 1)."""
    epochs: int = Field(4, ge=1, le=MAX_EPOCHS)
    """PPO epochs per rollout K_ppo (Table 1)."""
    minibatch: int = Field(512, ge=1, le=MAX_ROLLOUT)
    """Minibatch size (above n_steps, the whole rollout is one minibatch); the paper gives none. 512 (4 per epoch, 16 gradient steps per rollout): on the
    shipped codebook 2M steps at 512 end where 1M steps at 256 do (160/160 train, 34 to 36 of 40
    test, peak 37/40, no collapsed scenario, seeds 0 and 1), at twice the speed, because every
    gradient step costs the same once each distinct state is run once per minibatch. At 64 the run
    is 6x slower and less stable (train accuracy fell to 0.79 at 1M steps)."""
    gamma: float = Field(0.99, ge=0, le=1)
    """Discount (Table 1). Inert here: every episode is one step."""
    gae_lambda: float = Field(0.95, ge=0, le=1)
    """GAE smoothing (Table 1). Inert for the same reason."""
    clip: float = Field(0.2, gt=0, le=MAX_WEIGHT)
    """PPO clip threshold epsilon (Table 1); a large one (100) leaves the update unclipped."""
    ent_coef: float = Field(0.03, ge=0, le=MAX_WEIGHT)
    """Entropy coefficient c_ent (Table 1)."""
    vf_coef: float = Field(1.0, ge=0, le=MAX_WEIGHT)
    """Weight of the critic loss 1/2 E[(V - G)^2]; the paper adds it with weight 1."""
    lr: float = Field(3e-4, gt=0, le=MAX_RATE)
    """Policy (and critic) learning rate (Table 1)."""
    input_l1: float = Field(0.0, ge=0, le=MAX_WEIGHT)
    """L1 penalty on the first-layer weights of policy and critic (a lasso on the inputs), added to
    the PPO loss; 0 is the paper's. With 160 scenarios and 40 features, most of which the labels do
    not depend on, it lets the networks find the features that matter (see docs/reproduction.md)."""
    weight_decay: float = Field(0.0, ge=0, le=MAX_WEIGHT)
    """Decoupled weight decay (AdamW) of the policy and critic; 0 is the paper's plain Adam."""
    adam_eps: float = Field(1e-5, gt=0, le=MAX_RATE)
    """Adam epsilon (CleanRL and SB3 default; the paper gives none)."""
    max_grad_norm: float = Field(0.5, gt=0, le=MAX_WEIGHT)
    """Global L2 gradient-norm clip (Table 1)."""
    update: Literal["written", "autograd"] = "written"
    """How a PPO gradient step is taken; both take the same step, to float rounding
    (tests/train/test_gradient.py). written (default): the loss's gradient written out by hand
    and AdamW's fused kernel over one flat buffer (edh_train/learn/gradient.py), 1.5 to 2 times
    as fast (benchmarks/ppo_throughput.py); autograd: the loss of edh_train/learn/reference.py
    through torch.autograd, clip_grad_norm_ and torch.optim.AdamW: the reference, and the place
    to start a change of the networks or the loss. The reward model's step is autograd's in
    both."""
    hidden: list[Annotated[int, Field(ge=1, le=MAX_WIDTH)]] = Field(
        default_factory=lambda: [256, 128], min_length=1, max_length=MAX_LAYERS
    )
    """Hidden layers of the policy, critic and reward model (Model Architecture)."""
    activation: Literal["tanh", "relu"] = "tanh"
    """Hidden activation; the paper names none (CleanRL and SB3 use tanh)."""
    rm_lr: float = Field(1e-3, gt=0, le=MAX_RATE)
    """Reward-model learning rate (Table 1)."""
    rm_every: int = Field(50, ge=1, le=MAX_TIMESTEPS)
    """PPO iterations between reward-model updates (Table 1)."""
    rm_batch: int = Field(32, ge=1, le=MAX_ROLLOUT)
    """Preference pairs per reward-model update (Table 1)."""
    online_raters: str | None = None
    """A rater pool (preset or YAML) that labels pairs of the policy's own rollouts instead of a
    preference file (``--preferences online:RATERS``); each update asks rm_batch new pairs."""
    rm_warmup: int = Field(500, ge=0, le=MAX_TIMESTEPS)
    """Reward-model warm-up updates; the paper mentions a warm-up but not its length."""
    rm_schedule: Literal["in_loop", "in_loop_ungated", "before_ppo"] = "in_loop"
    """When the warm-up happens. in_loop (default): one reward-model update per PPO iteration for
    the first rm_warmup iterations, then one every rm_every, and R_learned enters the reward only
    once the warm-up is over, so R_base alone carries the policy while the reward model learns:
    "R_base ... providing a stable dense signal during early training before the reward model has
    accumulated sufficient preference data" (Reward Formulation) and "collapse following reward
    model warm-up" (Figure 4 caption). in_loop_ungated: the same updates, with the still untrained
    reward model in the reward from the first iteration. before_ppo: all rm_warmup updates on the
    preference data before the first PPO iteration (the variant rm-before-ppo)."""
    base_reward: Literal["safety", "safety+label"] = "safety"
    """Which R_base terms Full RLHF uses. safety (default): only the terms that are not the
    label, "R_base encodes hard safety constraints" (Reward Formulation) read literally; with the
    unavailable paths masked it is 0 on every path the policy can take, so the framework signal
    comes from R_learned alone and a Full RLHF run differs from Direct Supervision's from its
    first iteration. safety+label (the reading rbase-safety+label, codebook assumption A9): the
    declared terms, the framework's label among them, since Direct Supervision, "human feedback
    was removed from the training loop", reaches 90.3% with lambda = 0; Full RLHF then contains
    Direct Supervision's reward. Direct Supervision always keeps the label term: without it, it
    has no framework signal at all."""
    unavailable: Literal["masked", "penalised"] = "masked"
    """How a path the scenario does not have (a swerve into a wall, off the road) is kept from the
    policy. masked (default): its logit gets MASK_BIAS in rollouts, evaluation and the gradient,
    as brake and accelerate do; "R_base encodes hard safety constraints" (Reward Formulation),
    and a hard constraint is a mask. penalised (the earlier reading): the policy may take
    it and R_base's safety term scores it -1; the reward model, which no comparison shows such a
    path, then extrapolates there, and Full RLHF learns to take it (reward hacking)."""
    kl_coef: float = Field(0.0, ge=0, le=MAX_WEIGHT)
    """Weight of a KL penalty to the initial policy in the reward, r - kl_coef (log pi(a|s) -
    log pi_0(a|s)) per sample (Ziegler et al. 2019; TRL's kl_coef). 0 (default): the paper has
    none."""
    target_kl: float | None = Field(None, gt=0, le=MAX_WEIGHT)
    """PPO's early stop: an iteration's remaining gradient steps are skipped once the approximate
    KL (k3) of a step's minibatch to the rollout policy exceeds 1.5 target_kl (Schulman et al.
    2017, sec. 6.1, as Stable-Baselines3's target_kl); None (default): the paper has none."""
    normaliser_reset: bool = False
    """Whether the running z-score statistics of R_learned restart at each reward-model update
    after R_learned has entered (the normaliser then describes the current R_psi only). False
    (default): one running statistic over the whole run, as the paper's "normalised" reads."""
    learned_reward: Literal["model", "oracle"] = "model"
    """What R_learned is. model (default): the Bradley-Terry reward model. oracle (a control):
    the framework's label itself, 1 for the prescribed action and 0 otherwise, through the same
    z-score and clip: the ceiling of the method, what a perfect reward model would give."""
    shuffle_preferences: bool = False
    """A control: the preference file's choices are permuted over its comparisons (seeded by the
    run's seed), so they carry no information about the scenarios; Full RLHF must then fall to
    chance, or the pipeline leaks the label another way."""
    folds: int = Field(0, ge=0)
    """0 (default): the dataset's own train/test split (the paper's 160/40). k >= 2: stratified
    k-fold cross-validation over all the dataset's scenarios (edh_train/inputs/folds.py), with
    fold ``fold`` as the test split; comparisons on its scenarios are dropped from the preference
    file (counted in result.json's ``preferences_on_test``), never trained on."""
    fold: int = Field(0, ge=0)
    """The fold tested when ``folds`` is set, 0 to folds - 1."""
    allow_test_preferences: bool = False
    """Whether a preference file may compare paths of test-split scenarios. False (default): such
    a file is refused, since the reward model would then have seen the scenarios the policy is
    tested on; true trains on it and result.json counts them (``preferences_on_test``)."""
    validation_fraction: float = Field(0.1, ge=0, lt=1)
    """Share of the train split held out of the rollouts, stratified by label and chosen by a hash
    of the scenario ids (the same for every seed), to select a checkpoint on; 0 selects none. The
    paper reports a peak test accuracy, which is a maximum chosen on the test set."""
    alpha: float | None = Field(None, ge=0, le=MAX_WEIGHT)
    """Weight of R_base; None takes the dataset's (0.3)."""
    beta: float | None = Field(None, ge=0, le=MAX_WEIGHT)
    """Weight of R_learned; None takes the dataset's (0.7)."""
    lambda_: float | None = Field(None, alias="lambda", ge=0, le=MAX_WEIGHT)
    """Gate of R_explicit; None takes the dataset's (0)."""
    eval_every: int = Field(10, ge=1, le=MAX_TIMESTEPS)
    """PPO iterations between evaluations (one metrics.csv row each)."""
    checkpoint_every: int = Field(50, ge=1, le=MAX_TIMESTEPS)
    """PPO iterations between checkpoints (and one at the end)."""
    threads: int = Field(1, ge=1, le=MAX_THREADS)
    """torch intra-op threads, at most the machine's cores; 1 is fastest at small minibatches on
    CPU."""
    device: Literal["cpu", "cuda"] = "cpu"
    """Where to train."""


MAX_CONFIG = 1024 * 1024
"""The largest config file read (one is a few hundred bytes)."""


def load_config(
    path: Path | None, overrides: dict[str, Any], flags: Collection[str] = ()
) -> TrainConfig:
    """The config from an optional YAML file, then CLI overrides on top. A value's problem names
    where it came from: ``--KEY`` for the keys in ``flags`` (a flag of its own), ``--set`` for
    the other overrides, else the file."""
    data: dict[str, Any] = {}
    if path is not None:
        raw = read_bounded(path, MAX_CONFIG, "a YAML file of config values")  # no FIFO, device
        try:
            loaded = load_yaml(raw.decode("utf-8"))
        except DuplicateKey as exc:
            raise ConfigError(
                f"error: {path}:{exc.line}: duplicate key {exc.key!r} (first at line "
                f"{exc.first}); expected each key once"
            ) from None
        except UnicodeDecodeError as exc:
            line = raw[: exc.start].count(b"\n") + 1
            raise ConfigError(
                f"error: {path}:{line}: bytes that are not UTF-8; expected a UTF-8 YAML file"
            ) from None
        except yaml.YAMLError as exc:  # one line: the problem and where PyYAML found it
            mark = getattr(exc, "problem_mark", None)
            line = mark.line + 1 if mark is not None else 1
            what = getattr(exc, "problem", None) or type(exc).__name__
            raise ConfigError(
                f"error: {path}:{line}: malformed YAML ({what}); expected a YAML mapping"
            ) from None
        if not isinstance(loaded, dict):
            raise ConfigError(
                f"error: {path}:1: the config is not a mapping; expected key: value lines"
            )
        data.update(loaded)
    given = {k: v for k, v in overrides.items() if v is not None}
    data.update(given)
    try:
        return TrainConfig.model_validate(data)
    except ValidationError as exc:
        origin = {k: f"--{k.replace('_', '-')}" if k in flags else "--set" for k in given}
        raise ConfigError(config_lines(exc, str(path or "--set"), origin)) from None


def config_lines(exc: ValidationError, where: str, origin: dict[str, str] | None = None) -> str:
    """One ``error: WHERE:1: field: ...; expected ...`` line per problem pydantic found;
    ``origin`` names, per top-level key, where its value came from instead of ``where``."""
    return "\n".join(
        f"error: {(origin or {}).get(str(e['loc'][0]) if e['loc'] else '', where)}:1: "
        f"{'.'.join(map(str, e['loc']))}: {e['input']!r} is "
        f"not allowed ({e['msg'][0].lower()}{e['msg'][1:]}); expected {_expected(e['msg'])}"
        for e in exc.errors(include_url=False)
    )


def _expected(message: str) -> str:
    """pydantic's "Input should be greater than 0" as "a value greater than 0"."""
    for prefix in ("Input should be ", "Value should be "):
        if message.startswith(prefix):
            rest = message.removeprefix(prefix)
            return f"a value {rest}" if rest.startswith(("greater", "less")) else rest
    if message.startswith("Extra inputs"):
        return "a key of TrainConfig (edh_train/inputs/config.py)"
    return "a value within the bounds in edh_train/inputs/config.py"


class ConfigError(ToolError):
    """A config that does not validate; its message is the error lines."""


def dump_config(config: TrainConfig) -> str:
    """config.yaml as written next to the outputs (every value resolved, sorted keys)."""
    return yaml.safe_dump(config.model_dump(mode="json", by_alias=True), sort_keys=True)
