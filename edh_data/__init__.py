"""edh_data: codebooks in, datasets, grading agreement and preference data out.

One subpackage per stage, mirroring the commands; data flows one way:

- :mod:`edh_data.codebook` (``validate``): YAML files -> a validated, encoded, labelled
  :class:`~edh_data.codebook.Codebook`;
- :mod:`edh_data.compile` (``compile``, ``report``): a Codebook -> a dataset folder, and its
  figures;
- :mod:`edh_data.generate` (``generate``): a sampling plan -> scenario files;
- :mod:`edh_data.agreement` (``agreement``): grading-round CSVs -> reliability;
- :mod:`edh_data.preferences` (``preferences ...``): a dataset and raters -> preference files,
  Label Studio round trips and their audit;
- :mod:`edh_data.export` (``export openscenario``): scenarios -> OpenSCENARIO and OpenDRIVE files
  for CARLA ScenarioRunner.

``errors`` is the one error type under all of them; ``schemas`` writes every format's JSON
Schema; ``cli`` is the thin layer on top. Writes go through :mod:`edh_io`.
"""

__version__ = "0.1.0"
