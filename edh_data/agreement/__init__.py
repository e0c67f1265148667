"""Measure grading agreement: one CSV per grading round in, a reliability report out.

Takes long or wide grading CSVs (and optionally the codebook, for its labels). Gives, per round,
Krippendorff's alpha with a scenario-bootstrap CI, Fleiss' kappa, Gwet's AC1, Cohen's kappa per
pair, the disagreements, and the change across rounds; as JSON, CSV, Markdown and a figure.
"""

from edh_data.agreement.reliability import analyse, reference_from
from edh_data.agreement.report import render_text, write_reliability

__all__ = ["analyse", "reference_from", "render_text", "write_reliability"]
