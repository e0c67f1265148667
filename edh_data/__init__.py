"""edh_data: validate and compile EDH codebooks into datasets.

Data flows one way: YAML files -> :class:`~edh_data.loader.Codebook` -> arrays -> a dataset
folder.
"""

__version__ = "0.1.0"
