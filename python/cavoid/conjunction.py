"""cavoid.conjunction: Conjunction data and probability (C++ include/cavoid/conjunction/): CCSDS CDMs, the conjunction
and its encounter geometry, the 2-D Pc, the hard-body radius, UTC time.

The same objects as at the top level of cavoid (which keeps every name).
"""

from ._cavoid import (  # noqa: F401
    Cdm,
    CdmBlock,
    CdmEntry,
    CdmObject,
    Conjunction,
    ConjunctionObject,
    ConjunctionPc,
    EncounterGeometry,
    HardBodyRadius,
    MissConvention,
    Pc2dKernel,
    Pc2dOptions,
    Pc2dResult,
    conjunction_from_cdm,
    conjunction_pc,
    encounter_geometry,
    parse_cdm,
    pc_2d,
    read_cdm_file,
    read_conjunction,
    resolve_hard_body_radius,
    rtn_to_inertial,
    utc_seconds_since_2000,
    write_cdm_kvn,
)

__all__ = [
    "Cdm",
    "CdmBlock",
    "CdmEntry",
    "CdmObject",
    "Conjunction",
    "ConjunctionObject",
    "ConjunctionPc",
    "EncounterGeometry",
    "HardBodyRadius",
    "MissConvention",
    "Pc2dKernel",
    "Pc2dOptions",
    "Pc2dResult",
    "conjunction_from_cdm",
    "conjunction_pc",
    "encounter_geometry",
    "parse_cdm",
    "pc_2d",
    "read_cdm_file",
    "read_conjunction",
    "resolve_hard_body_radius",
    "rtn_to_inertial",
    "utc_seconds_since_2000",
    "write_cdm_kvn",
]
