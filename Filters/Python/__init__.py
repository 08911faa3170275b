"""KappaCVT: remeshing by restricted CVT on curvature-dominant segments.

The VTK classes of the KappaCVT::Filters module, for pvpython, pvbatch or any Python that
has ParaView's (or the same) VTK:

    import kappacvt
    q = kappacvt.vtkRemeshQuality()
"""
from .KappaCVTFilters import *  # noqa: F401,F403

#: Names of the arrays the stages exchange (the pipeline contract).
ARRAY_NAMES = {
    "LFS": "LFS",
    "KappaMax": "KappaMax",
    "SegmentId": "SegmentId",
    "Quality": "Quality",
    "MinAngle": "MinAngle",
    "NonManifold": "NonManifold",
}
