"""Label Studio round trips: tasks and a labelling config out, its exports back in.

For grading rounds (one task per scenario: the action a rule chooses, the rule cited, a note;
back as a long grading CSV that ``agreement`` reads) and for pairwise preferences (a Pairwise
task per pair of actions, with a tie answer; back as a preference file). Exports are read in
Label Studio's JSON, JSON_MIN and CSV formats.
"""

from edh_data.labelstudio.exports import FORMATS, read_export, read_users
from edh_data.labelstudio.grading import export_grading, grading_rows, write_grading
from edh_data.labelstudio.pairwise import claim_export, export_tasks, import_export

__all__ = [
    "FORMATS",
    "claim_export",
    "export_grading",
    "export_tasks",
    "grading_rows",
    "import_export",
    "read_export",
    "read_users",
    "write_grading",
]
