"""Apply each mutation of issue 11 to a copy of the trainer and run ``pytest -m rlhf`` on it.

Prints one line per mutation: killed (some rlhf test failed) or SURVIVED. The working tree is
never touched: each mutant lives in a temporary copy of the repository.

    .venv/bin/python scripts/mutations.py
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
MUTATIONS = {
    "learned reward's sign flipped": (
        "edh_train/ppo.py",
        "reward = reward + self.beta * z",
        "reward = reward - self.beta * z",
    ),
    "z-score removed": (
        "edh_train/ppo.py",
        "z = ((learned - self.stats.mean) / max(self.stats.std, 1e-8)).clamp(",
        "z = (learned).clamp(",
    ),
    "reward model never trained": (
        "edh_train/ppo.py",
        "self.rm_optimizer.step()",
        "pass",
    ),
    "Bradley-Terry labels swapped": (
        "edh_train/ppo.py",
        "loss = bt_loss(margin, self.pref_y[pairs])",
        "loss = bt_loss(margin, 1 - self.pref_y[pairs])",
    ),
    "PPO clip removed": (
        "edh_train/ppo.py",
        "ratio.clamp(1 - cfg.clip, 1 + cfg.clip) * adv",
        "ratio * adv",
    ),
    "entropy sign flipped": (
        "edh_train/ppo.py",
        "loss = policy_loss - cfg.ent_coef * entropy",
        "loss = policy_loss + cfg.ent_coef * entropy",
    ),
    "advantage normalisation removed": (
        "edh_train/ppo.py",
        "adv = (adv - adv.mean()) / (adv.std() + 1e-8) if len(mb) > 1 else adv",
        "adv = adv",
    ),
    "masking removed": (
        "edh_train/model.py",
        "logits = torch.addmm(self.pi_bias, h[0], self.pi_head) + self.mask",
        "logits = torch.addmm(self.pi_bias, h[0], self.pi_head)",
    ),
    "value target wrong": (
        "edh_train/ppo.py",
        "return advantages, advantages + values",
        "return advantages, advantages",
    ),
}


def main() -> int:
    survived = 0
    with tempfile.TemporaryDirectory() as tmp:
        copy = Path(tmp) / "repo"
        shutil.copytree(REPO, copy, ignore=shutil.ignore_patterns(".venv", ".git", "build"))
        for name, (file, old, new) in MUTATIONS.items():
            path = copy / file
            original = path.read_text()
            if original.count(old) < 1:
                print(f"{name}: the code to mutate is gone ({old!r})")
                return 2
            path.write_text(original.replace(old, new))
            done = subprocess.run(
                [
                    sys.executable,
                    "-m",
                    "pytest",
                    "-q",
                    "-x",
                    "-m",
                    "rlhf",
                    "-p",
                    "no:cacheprovider",
                    "tests/train/test_rlhf_core.py",
                ],
                cwd=copy,
                capture_output=True,
                text=True,
            )
            path.write_text(original)
            killed = done.returncode != 0
            survived += not killed
            failed = [
                ln.split("::")[-1].split(" ")[0]
                for ln in done.stdout.splitlines()
                if ln.startswith("FAILED")
            ]
            print(
                f"{'killed  ' if killed else 'SURVIVED'} {name}"
                + (f" (by {failed[0]})" if failed else "")
            )
    print(f"{len(MUTATIONS) - survived} of {len(MUTATIONS)} killed")
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())
