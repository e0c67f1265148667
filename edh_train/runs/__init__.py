"""A training run on disk: its folder, checkpoints and resume, metrics and result files, and the
workers (a local pool or Ray) that run many.

Takes what ``edh_train.inputs`` reads and the ``Trainer`` of ``edh_train.learn``; gives run folders.
"""
