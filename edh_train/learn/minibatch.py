"""An iteration's minibatches as the weighted (state, action) cells the PPO update steps on.

Two paths take the same gradient steps: one row per rollout sample (:func:`sample_cells`), or,
when a minibatch holds at least as many samples as there are states to draw, one cell per (state,
action) weighted by how many of the minibatch's samples it holds (:func:`cell_table`).
"""

from __future__ import annotations

import torch

from edh_train.inputs.config import TrainConfig
from edh_train.learn.gradient import Cells


def sample_cells(
    cfg: TrainConfig,
    orders: torch.Tensor,
    idx: torch.Tensor,
    actions: torch.Tensor,
    logits: torch.Tensor,
    advantages: torch.Tensor,
    returns: torch.Tensor,
    x: torch.Tensor,
    bias: torch.Tensor,
) -> list[Cells]:
    """Every minibatch of the epochs' ``orders`` (int64 [epochs, n] sample indices) as one row per
    sample: the rollout's train rows ``idx`` and ``actions`` (int64 [n]), its ``logits`` float32
    [n, actions] (pi_old), advantages and returns float32 [n]; ``x`` and ``bias`` are the train
    split's normalised states and action biases. Advantages are normalised per minibatch."""
    n, m = cfg.n_steps, cfg.minibatch
    cells = []  # one row per sample
    n_actions = logits.shape[1]
    old_logp = torch.log_softmax(logits, dim=1).gather(1, actions[:, None]).squeeze(1)
    for order in orders:
        for start in range(0, n, m):
            mb = order[start : start + m]
            adv = advantages[mb]
            adv = (adv - adv.mean()) / (adv.std() + 1e-8) if len(mb) > 1 else adv
            cells.append(
                Cells.of(
                    cfg,
                    x[idx[mb]],
                    torch.nn.functional.one_hot(actions[mb], n_actions).to(adv.dtype),
                    adv[:, None].expand(-1, n_actions),
                    old_logp[mb, None].expand(-1, n_actions),
                    returns[mb, None].expand(-1, n_actions),
                    len(mb),
                    bias[idx[mb]],
                )
            )
    return cells


def cell_table(
    cfg: TrainConfig,
    x_fit: torch.Tensor,
    bias_fit: torch.Tensor,
    minibatches: torch.Tensor,
    pick: torch.Tensor,
    actions: torch.Tensor,
    advantages: torch.Tensor,
    returns: torch.Tensor,
    fit_logits: torch.Tensor,
) -> list[Cells]:
    """Every minibatch (int64 [S, m] sample indices) as cells over the distinct states: each
    (state, action) cell has one advantage, G and pi_old, since reward and value depend on
    nothing else; a minibatch only counts how many of its samples each cell holds.

    ``x_fit`` and ``bias_fit`` are the states a rollout draws from and their action biases,
    ``fit_logits`` the policy's logits on them; ``pick`` (int64 [n]) says which state each sample
    is, ``actions`` its action.
    """
    steps, m = minibatches.shape
    rows, n_actions = fit_logits.shape
    cell = (pick, actions)
    cell_adv = advantages.new_zeros(rows, n_actions).index_put_(cell, advantages)
    cell_ret = returns.new_zeros(rows, n_actions).index_put_(cell, returns)
    adv = advantages[minibatches]
    if m > 1:  # normalised per minibatch, as the samples' advantages are
        mean, std = adv.mean(dim=1), adv.std(dim=1) + 1e-8
        normalised = (cell_adv - mean[:, None, None]) / std[:, None, None]
    else:
        normalised = cell_adv.expand(steps, -1, -1)
    key = (torch.arange(steps, device=minibatches.device)[:, None] * rows + pick[minibatches]) * (
        n_actions
    ) + actions[minibatches]
    count = torch.bincount(key.flatten(), minlength=steps * rows * n_actions)
    table = Cells.of(
        cfg,
        x_fit,
        count.view(steps, rows, n_actions).to(adv.dtype),
        normalised,
        torch.log_softmax(fit_logits, dim=1).expand(steps, -1, -1),
        cell_ret.expand(steps, -1, -1),
        m,
        bias_fit,
    )
    return table.split()
