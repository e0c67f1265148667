"""The study ``edh-train reproduce`` runs: its design (conditions, readings, sweep), the reproduction
over seeds, its statistics, tables and figures, and the plots of runs.

Takes run folders (``edh_train.runs``); gives results.json, results.md and the figures.
"""
