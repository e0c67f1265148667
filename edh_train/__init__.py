"""edh_train: a compact Bradley-Terry reward model and PPO trainer for compiled EDH datasets.

It reads dataset folders (manifest.json and .npy arrays) and preference files only; it never
imports edh_data.
"""

__version__ = "0.1.0"
