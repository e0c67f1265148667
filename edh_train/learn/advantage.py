"""Generalised advantage estimation (Schulman et al. 2016): the advantages and returns PPO's
update steps on, from a rollout's rewards and the critic's values.
"""

from __future__ import annotations

import torch


def gae(
    rewards: torch.Tensor,
    values: torch.Tensor,
    dones: torch.Tensor,
    next_values: torch.Tensor,
    gamma: float,
    lam: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Advantages and returns, float32 [T, E], for rewards, values, dones and next values [T, E].

    delta_t = r_t + gamma V(s_{t+1}) (1 - d_t) - V(s_t)            (paper eq. td_error)
    A_t = delta_t + gamma lambda (1 - d_t) A_{t+1}                   (paper eq. gae)
    G_t = A_t + V(s_t)
    """
    advantages = torch.zeros_like(rewards)
    running = torch.zeros_like(rewards[0])
    for t in reversed(range(rewards.shape[0])):
        delta = rewards[t] + gamma * next_values[t] * (1 - dones[t]) - values[t]
        running = delta + gamma * lam * (1 - dones[t]) * running
        advantages[t] = running
    return advantages, advantages + values
