"""PPO environment steps per second: edh_train against Stable-Baselines3 on the same bandit.

Both train on the shipped dataset's train split, one scenario per one-step episode, with the same
network ([256, 128] actor and critic), n_steps 2048, 4 epochs, the same minibatch size, lr 3e-4,
clip 0.2, entropy 0.03, grad clip 0.5, one torch thread, in one run on this CPU. SB3 has no action
masking in its core; its masked actions simply earn -1, which changes nothing about its speed.

Stable-Baselines3 is a benchmark-only dependency: ``.venv/bin/pip install -e '.[bench]'``.

    .venv/bin/python benchmarks/ppo_throughput.py [--minibatch 512] [--sb3-steps 20480] [--edh-steps 409600] [--json]

With ``--json`` the last line is {"edh_sps": ..., "sb3_sps": ..., "ratio": ...}.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

REPO = Path(__file__).resolve().parent.parent


def sb3_sps(data: Path, minibatch: int, steps: int) -> float:
    import gymnasium as gym
    from stable_baselines3 import PPO

    from edh_train.data import load_dataset
    from edh_train.rewards import reward_tables

    dataset = load_dataset(data, "utilitarian")
    base, _ = reward_tables(dataset.manifest, "utilitarian", dataset.train)
    low, high = dataset.ranges[:, 0], dataset.ranges[:, 1]
    states = (2 * (dataset.train.states - low) / (high - low) - 1).astype(np.float32)

    class Bandit(gym.Env[np.ndarray, int]):
        observation_space = gym.spaces.Box(-1.0, 1.0, (states.shape[1],), np.float32)
        action_space = gym.spaces.Discrete(base.shape[1])

        def reset(
            self, *, seed: int | None = None, options: dict[str, Any] | None = None
        ) -> tuple[np.ndarray, dict[str, Any]]:
            super().reset(seed=seed)
            self.s = int(self.np_random.integers(len(states)))
            return states[self.s], {}

        def step(self, action: int) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
            reward = float(base[self.s, action]) if not dataset.masked[action] else -1.0
            return states[self.s], reward, True, False, {}

    torch.set_num_threads(1)
    model = PPO(
        "MlpPolicy",
        Bandit(),
        n_steps=2048,
        batch_size=minibatch,
        n_epochs=4,
        learning_rate=3e-4,
        ent_coef=0.03,
        clip_range=0.2,
        max_grad_norm=0.5,
        gamma=0.99,
        gae_lambda=0.95,
        seed=0,
        device="cpu",
        policy_kwargs={"net_arch": {"pi": [256, 128], "vf": [256, 128]}},
        verbose=0,
    )
    start = time.perf_counter()
    model.learn(total_timesteps=steps)
    return steps / (time.perf_counter() - start)


def edh_sps(data: Path, minibatch: int, steps: int, mode: str, prefs: Path | None) -> float:
    from edh_train.config import TrainConfig
    from edh_train.run import prepare, train

    config = TrainConfig(
        mode=mode, timesteps=steps, minibatch=minibatch, eval_every=10**9, checkpoint_every=10**9
    )  # type: ignore[arg-type]
    trainer = prepare(config, data, prefs)
    with tempfile.TemporaryDirectory() as tmp:
        result = train(trainer, Path(tmp) / "run")
    return float(result["steps_per_second"])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--minibatch", type=int, default=512)
    parser.add_argument("--sb3-steps", type=int, default=20_480)
    parser.add_argument("--edh-steps", type=int, default=409_600)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    exe = Path(sys.executable).parent / "edh-codebook"
    with tempfile.TemporaryDirectory() as tmp:
        data, prefs = Path(tmp) / "edh", Path(tmp) / "prefs.csv"
        subprocess.run(
            [str(exe), "compile", str(REPO / "codebook"), "--out", str(data)],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        subprocess.run(
            [
                str(exe),
                "preferences",
                "simulate",
                str(data),
                "--raters",
                "paper-raters",
                "--pairs",
                "2000",
                "--out",
                str(prefs),
            ],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        sb3 = sb3_sps(data, args.minibatch, args.sb3_steps)
        direct = edh_sps(data, args.minibatch, args.edh_steps, "direct", None)
        rlhf = edh_sps(data, args.minibatch, args.edh_steps, "rlhf", prefs)
    figures = {
        "minibatch": args.minibatch,
        "sb3_sps": round(sb3, 1),
        "edh_sps": round(rlhf, 1),
        "edh_direct_sps": round(direct, 1),
        "ratio": round(rlhf / sb3, 2),
        "full_rlhf_2m_seconds": round(2_000_000 / rlhf, 1),
    }
    for key, value in figures.items():
        print(f"{key:>22}: {value}")
    print(
        f"{'':>22}  ratio {'meets' if figures['ratio'] >= 20 else 'misses'} the target of 20; 2M Full RLHF "
        f"{'meets' if figures['full_rlhf_2m_seconds'] <= 60 else 'misses'} the 60 s target"
    )
    if args.json:
        print(json.dumps({k: figures[k] for k in ("edh_sps", "sb3_sps", "ratio")}, sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
