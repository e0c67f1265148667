"""The learner: the networks, the written-out PPO update, the rewards, the Bradley-Terry reward
model, the online raters and the greedy evaluation.

Takes a ``TrainConfig``, a ``Dataset`` and optional ``Preferences`` (``edh_train.inputs``); gives
the ``Trainer``, which iterates and evaluates in memory. Writes no file.
"""
