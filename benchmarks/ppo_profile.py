"""Where a Full RLHF PPO iteration's time goes: the torch profiler over real iterations.

Runs the trainer on the shipped dataset (one thread) for a warm-up, then profiles ``--iterations``
iterations (each: a rollout and 16 gradient steps of minibatch 512) and prints the self CPU time
per group of operators, per gradient step, beside the compute floor of one step (the FLOPs over
the 160 distinct states at this CPU's large-sgemm rate, as ``ppo_throughput.py`` measures it).

    .venv/bin/python benchmarks/ppo_profile.py [--iterations 30] [--json]
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch
from torch.profiler import ProfilerActivity, profile

sys.path.insert(0, str(Path(__file__).resolve().parent))
from ppo_throughput import EPOCHS, MINIBATCH, N_STEPS, REPO, sgemm_gflops, step_flops

GROUPS = {
    "matmul (forward and backward)": (
        "addmm",
        "baddbmm",
        "bmm",
        "mm",
        "matmul",
        "aten::mv",
        "outer",
    ),
    "activations and their gradients": ("tanh", "sigmoid", "addcmul"),  # tanh' = 1 - h^2
    "optimiser (Adam)": ("adam", "_foreach_"),
    "gradient clipping": ("norm", "clip"),
    "softmax, gather, losses": ("softmax", "gather", "exp", "clamp", "min", "mean", "std", "sum"),
    "indexing and copies": ("index", "copy", "select", "slice", "expand", "view", "cat", "stack"),
    "allocation and bookkeeping": ("empty", "zeros", "ones", "fill", "resize", "detach", "item"),
}


def _group(name: str) -> str:
    low = name.lower()
    for group, keys in GROUPS.items():
        if any(k in low for k in keys):
            return group
    return "other operators"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--iterations", type=int, default=30)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    from edh_train.inputs.config import TrainConfig
    from edh_train.runs.run import prepare

    torch.set_num_threads(1)
    exe = Path(sys.executable).parent / "edh-codebook"
    with tempfile.TemporaryDirectory() as tmp:
        data, prefs = Path(tmp) / "edh", Path(tmp) / "prefs.csv"
        subprocess.run([str(exe), "compile", str(REPO / "codebook"), "--out", str(data)],
                       check=True, stdout=subprocess.DEVNULL)  # fmt: skip
        subprocess.run([str(exe), "preferences", "simulate", str(data), "--raters", "paper-raters",
                        "--pairs", "2000", "--out", str(prefs)], check=True,
                       stdout=subprocess.DEVNULL)  # fmt: skip
        config = TrainConfig(mode="rlhf", timesteps=10**7, rm_warmup=0)  # type: ignore[call-arg]
        trainer = prepare(config, data, prefs)
        assert trainer.bt is not None
        trainer.bt.update()
        for _ in range(5):
            trainer.iterate()
        start = time.perf_counter()
        for _ in range(args.iterations):
            trainer.iterate()
        plain = (time.perf_counter() - start) / args.iterations
        with profile(activities=[ProfilerActivity.CPU]) as prof:
            for _ in range(args.iterations):
                trainer.iterate()
        n_features = trainer.x["train"].shape[1]
        n_actions = trainer.base["train"].shape[1]
    steps = args.iterations * EPOCHS * (N_STEPS // MINIBATCH)
    groups: dict[str, float] = {}
    for event in prof.key_averages():
        groups[_group(event.key)] = groups.get(_group(event.key), 0.0) + event.self_cpu_time_total
    profiled = sum(groups.values()) / 1e3 / steps
    limit = step_flops(160, n_features, n_actions) / (sgemm_gflops() * 1e9) * 1e3
    per_step = plain * 1e3 / (EPOCHS * N_STEPS // MINIBATCH)
    rows = {g: round(t / 1e3 / steps, 3) for g, t in sorted(groups.items(), key=lambda x: -x[1])}
    print(f"per gradient step (unprofiled): {per_step:.3f} ms; compute floor {limit:.3f} ms "
          f"({per_step / limit:.2f}x); self CPU time under the profiler: {profiled:.3f} ms")  # fmt: skip
    for group, ms in rows.items():
        print(f"  {group:<36} {ms:7.3f} ms  {ms / profiled:6.1%}")
    if args.json:
        print(json.dumps({"ms_per_step": round(per_step, 3), "limit_ms_per_step": round(limit, 3),
                          "profiled_ms_per_step": round(profiled, 3), "groups": rows}))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
