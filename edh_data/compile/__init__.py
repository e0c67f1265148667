"""Compile a codebook into a dataset folder, and read one back.

Takes a :class:`~edh_data.codebook.Codebook` (and optionally the grading rounds). Gives a dataset
folder written atomically: parquet tables, ``.npy`` arrays, ``manifest.json`` with the sha256 of
every input and output, and a dataset card; :func:`read_dataset` gives what the preference tools
need from it, and :func:`draw_report` its figures.
"""

from edh_data.compile.dataset import compile_dataset, summary
from edh_data.compile.facts import DatasetFacts, read_dataset
from edh_data.compile.report import draw_report
from edh_data.compile.sources import dataset_source

__all__ = [
    "DatasetFacts",
    "compile_dataset",
    "dataset_source",
    "draw_report",
    "read_dataset",
    "summary",
]
