"""The networks of the paper's Model Architecture section.

- policy pi_theta: 40 -> 256 -> 128 -> 5 logits, brake and accelerate masked by a -1e9 bias;
- critic V_phi: the same shape, ending in one output;
- reward model R_psi: state plus one-hot action (45) -> 256 -> 128 -> 1.

Actor and critic are one module whose two towers are stacked and run with batched matrix
products (``baddbmm``): one kernel per layer for both networks. Initialisation follows the PPO
implementation details (Huang et al. 2022): orthogonal, gain sqrt(2) for hidden layers, 0.01 for
the policy head, 1 for the value head, zero biases.
"""

from __future__ import annotations

import itertools
import math

import torch
from torch import nn

MASK_BIAS = -1e9


def tanh_of_double(doubled: torch.Tensor) -> torch.Tensor:
    """tanh(u) from float32 ``doubled`` = 2u, any shape, as 2 sigmoid(2u) - 1: half the time of
    ``torch.tanh`` on this CPU. In place where autograd records nothing (it needs the sigmoid's
    own output)."""
    s = torch.sigmoid(doubled)
    return (s.mul(2.0) if s.requires_grad else s.mul_(2.0)).sub_(1.0)


def _orthogonal(shape: tuple[int, ...], gain: float, generator: torch.Generator) -> torch.Tensor:
    """An orthogonal [.., in, out] weight (for x @ W), from ``generator``."""
    out = torch.empty(shape)
    for block in out.view(-1, shape[-2], shape[-1]):
        nn.init.orthogonal_(block.T, gain=gain, generator=generator)
    return out


class ActorCritic(nn.Module):
    """pi_theta and V_phi as two stacked MLP towers."""

    def __init__(
        self,
        low: torch.Tensor,
        high: torch.Tensor,
        masked: torch.Tensor,
        hidden: list[int],
        generator: torch.Generator,
        activation: str = "tanh",
    ) -> None:
        """``low`` and ``high`` are float32 [f] feature ranges; ``masked`` is bool [actions]."""
        super().__init__()
        self.activation = activation
        self.scale: torch.Tensor
        self.shift: torch.Tensor
        self.mask: torch.Tensor
        sizes = [low.numel(), *hidden]
        self.register_buffer("scale", 2.0 / (high - low))
        self.register_buffer("shift", -1.0 - 2.0 * low / (high - low))
        self.register_buffer("mask", torch.where(masked, MASK_BIAS, 0.0))
        self.weights = nn.ParameterList(
            [
                nn.Parameter(_orthogonal((2, a, b), math.sqrt(2), generator))
                for a, b in itertools.pairwise(sizes)
            ]
        )
        self.biases = nn.ParameterList([nn.Parameter(torch.zeros(2, 1, b)) for b in sizes[1:]])
        self.pi_head = nn.Parameter(_orthogonal((sizes[-1], masked.numel()), 0.01, generator))
        self.pi_bias = nn.Parameter(torch.zeros(masked.numel()))
        self.v_head = nn.Parameter(_orthogonal((sizes[-1], 1), 1.0, generator))
        self.v_bias = nn.Parameter(torch.zeros(1))

    def normalise(self, states: torch.Tensor) -> torch.Tensor:
        """float32 [b, f] raw states to [-1, 1] by the manifest's feature ranges."""
        return states * self.scale + self.shift

    def forward(
        self,
        x: torch.Tensor,
        keep: list[torch.Tensor] | None = None,
        bias: torch.Tensor | None = None,
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Masked logits float32 [b, actions] and values float32 [b] for normalised states [b, f].

        ``bias``, float32 [b, actions], is added to the logits: MASK_BIAS on each state's
        unavailable paths (``TrainConfig.unavailable``), 0 elsewhere. ``keep``, when given, receives the input expanded to [2, b, f] and each hidden layer's
        activations [2, b, h]: what :class:`edh_train.learn.gradient.Update` differentiates through.
        """
        h = x.unsqueeze(0).expand(2, -1, -1)
        if keep is not None:
            keep.append(h)
        for w, b in zip(self.weights, self.biases, strict=True):
            if self.activation == "tanh":  # baddbmm doubles u: 2 (b + h W)
                h = tanh_of_double(torch.baddbmm(b, h, w, beta=2.0, alpha=2.0))
            else:
                h = torch.baddbmm(b, h, w).clamp_min_(0.0)
            if keep is not None:
                keep.append(h)
        return self.head(h, bias)

    def policy_logits(self, x: torch.Tensor, bias: torch.Tensor | None = None) -> torch.Tensor:
        """The masked logits float32 [b, actions] of pi_theta alone, for normalised states [b, f]:
        the policy's tower without the critic's (half of :meth:`forward`'s work, for
        evaluation). The same logits as :meth:`forward` to float rounding (bit for bit at the
        shipped dataset's shapes on this project's machine; MKL may pick other kernels for a
        single matrix than for a batch of two at other shapes)."""
        h = x
        for w, b in zip(self.weights, self.biases, strict=True):
            if self.activation == "tanh":
                h = tanh_of_double(torch.addmm(b[0], h, w[0], beta=2.0, alpha=2.0))
            else:
                h = torch.addmm(b[0], h, w[0]).clamp_min_(0.0)
        logits = torch.mm(self.pi_head.T, h.T).T + (self.pi_bias + self.mask)
        return logits if bias is None else logits + bias

    def head(
        self, h: torch.Tensor, bias: torch.Tensor | None = None
    ) -> tuple[torch.Tensor, torch.Tensor]:
        """Logits [b, actions] and values [b] from the last activations float32 [2, b, h], plus
        ``bias`` float32 [b, actions] where given."""
        # (W^T h^T)^T: MKL takes this skinny product at twice the speed of h W on this layout
        logits = torch.mm(self.pi_head.T, h[0].T).T + (self.pi_bias + self.mask)
        if bias is not None:
            logits = logits + bias
        values = torch.mv(h[1], self.v_head[:, 0]) + self.v_bias
        return logits, values


class RewardModel(nn.Module):
    """R_psi(s, a): a scalar ethical score for a normalised state and a one-hot action."""

    def __init__(
        self, n_features: int, n_actions: int, hidden: list[int], generator: torch.Generator
    ) -> None:
        super().__init__()
        sizes = [n_features + n_actions, *hidden, 1]
        layers: list[nn.Module] = []
        for i, (a, b) in enumerate(itertools.pairwise(sizes)):
            linear = nn.Linear(a, b)
            with torch.no_grad():
                linear.weight.copy_(
                    _orthogonal((a, b), 1.0 if i == len(sizes) - 2 else math.sqrt(2), generator).T
                )
                linear.bias.zero_()
            layers += [linear, nn.Tanh()]
        self.net = nn.Sequential(*layers[:-1])
        self.n_actions = n_actions

    def forward(self, x: torch.Tensor, actions: torch.Tensor) -> torch.Tensor:
        """float32 [b] rewards for normalised states [b, f] and int64 [b] actions."""
        onehot = torch.nn.functional.one_hot(actions, self.n_actions).to(x.dtype)
        return self.net(torch.cat([x, onehot], dim=1)).squeeze(-1)

    @torch.no_grad()
    def table(self, x: torch.Tensor, columns: torch.Tensor | None = None) -> torch.Tensor:
        """float32 [n, actions]: R_psi of every action in ``columns`` (int64 [c], all when None)
        for every normalised state [n, f]; 0 in the other columns.

        The state's share of the first layer is computed once per state, not once per action,
        and tanh is :func:`tanh_of_double`, as in :meth:`ActorCritic.forward`.
        """
        first, *rest = (m for m in self.net if isinstance(m, nn.Linear))
        n, f = x.shape
        if columns is None:
            columns = torch.arange(self.n_actions, device=x.device)
        state = torch.addmm(first.bias, x, first.weight[:, :f].T)  # [n, h]
        h = (state[:, None, :] + first.weight[:, f + columns].T[None]).flatten(0, 1)
        for linear in rest:
            h = torch.addmm(linear.bias, tanh_of_double(h.mul_(2.0)), linear.weight.T)
        table = x.new_zeros(n, self.n_actions)
        table[:, columns] = h.view(n, len(columns))
        return table
