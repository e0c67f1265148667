"""Generate scenario files from a sampling plan.

Takes a plan (distributions per field, constraints, quotas) and the codebook it belongs to.
Gives scenario YAML files that the codebook stage reads, labelled and described, written
atomically into a folder that only ``generate`` has written.
"""

from edh_data.generate.scenarios import generate, sample_scenarios

__all__ = ["generate", "sample_scenarios"]
