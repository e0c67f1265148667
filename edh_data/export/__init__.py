"""Export scenarios for simulators: OpenSCENARIO 1.0 (or 1.2) and OpenDRIVE 1.7 files for CARLA
ScenarioRunner, and CommonRoad scenarios with the ego's trajectory per action.

Takes a codebook (or a dataset with the codebook it was compiled from, checked against its
manifest). Gives, per scenario, a road and a scenario file whose decision action is chosen by the
parameter ``EdhAction``; :func:`xsd_errors` and :func:`read_back` check them.
"""

from edh_data.export.folder import COMMAND, COMMONROAD, export_commonroad, export_openscenario
from edh_data.export.readback import read_back, xsd_errors

__all__ = [
    "COMMAND",
    "COMMONROAD",
    "export_commonroad",
    "export_openscenario",
    "read_back",
    "xsd_errors",
]
