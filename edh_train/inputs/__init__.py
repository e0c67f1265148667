"""What a run reads: its config (TrainConfig, every option with its bounds and the sentence it
rests on) and the compiled dataset and preference files, checked (sha256, shapes, values).

Takes files; gives ``TrainConfig``, ``Dataset`` and ``Preferences``. Imports nothing else of the trainer.
"""
