#!/usr/bin/env python3
"""Writes a KVN CDM as CCSDS NDM/XML (the CDM 1.0 schema's element nesting), copying every
value, unit and comment as text. Used once to make the XML twin of a KVN test file:

    python3 kvn_to_xml.py ../../../../shared/data/cdm/cara-pc/<file>.cdm > <file>.xml

A COMMENT goes to the block of the keyword that follows it, as cavoid's reader files it."""
import sys
from xml.sax.saxutils import escape

HEADER = ["CREATION_DATE", "ORIGINATOR", "MESSAGE_FOR", "MESSAGE_ID"]
REL_STATE = ["RELATIVE_POSITION_R", "RELATIVE_POSITION_T", "RELATIVE_POSITION_N",
             "RELATIVE_VELOCITY_R", "RELATIVE_VELOCITY_T", "RELATIVE_VELOCITY_N"]
OD = ["TIME_LASTOB_START", "TIME_LASTOB_END", "RECOMMENDED_OD_SPAN", "ACTUAL_OD_SPAN", "OBS_AVAILABLE",
      "OBS_USED", "TRACKS_AVAILABLE", "TRACKS_USED", "RESIDUALS_ACCEPTED", "WEIGHTED_RMS"]
ADD = ["AREA_PC", "AREA_DRG", "AREA_SRP", "MASS", "CD_AREA_OVER_MASS", "CR_AREA_OVER_MASS",
       "THRUST_ACCELERATION", "SEDR"]
STATE = ["X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"]


def block_of(key):
    if key in HEADER:
        return "header"
    if key in REL_STATE:
        return "relativeStateVector"
    if key in OD:
        return "odParameters"
    if key in ADD:
        return "additionalParameters"
    if key in STATE:
        return "stateVector"
    if key.startswith("C") and "_" in key and key not in ("CATALOG_NAME", "COVARIANCE_METHOD",
                                                            "COLLISION_PROBABILITY",
                                                            "COLLISION_PROBABILITY_METHOD"):
        return "covarianceMatrix"
    return None  # relativeMetadataData before OBJECT, metadata after


def main(path):
    version = None
    segments = []  # [(block, [(key, value, unit) or ("COMMENT", text, None)])]
    current_obj = None
    pending = []
    blocks = {"header": [], "relativeMetadataData": [], "relativeStateVector": []}
    for raw in open(path):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("COMMENT"):
            pending.append(("COMMENT", line[7:].strip(), None))
            continue
        key, _, rest = line.partition("=")
        key, rest = key.strip(), rest.strip()
        unit = None
        if rest.endswith("]"):
            i = rest.rfind("[")
            unit, rest = rest[i + 1:-1].strip(), rest[:i].strip()
        if key == "CCSDS_CDM_VERS":
            version = rest
            continue
        b = block_of(key)
        if key == "OBJECT":
            current_obj = {"metadata": [], "odParameters": [], "additionalParameters": [], "stateVector": [],
                           "covarianceMatrix": []}
            segments.append(current_obj)
        if b is None:
            b = "metadata" if current_obj is not None else "relativeMetadataData"
        target = blocks if b in ("header", "relativeMetadataData", "relativeStateVector") else current_obj
        # Comments before the relative state vector go to relativeMetadataData (the reader
        # files the two as one block).
        if b == "relativeStateVector" and pending:
            blocks["relativeMetadataData"].extend(pending)
        else:
            target[b].extend(pending)
        pending = []
        target[b].append((key, rest, unit))
    assert not pending, "comments at the end of the file"

    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<cdm xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
           'xsi:noNamespaceSchemaLocation="http://sanaregistry.org/r/ndmxml/ndmxml-1.0-master.xsd" '
           f'id="CCSDS_CDM_VERS" version="{version}">']

    def emit(items, indent):
        for key, value, unit in items:
            attr = f' units="{escape(unit)}"' if unit is not None else ""
            out.append(f"{' ' * indent}<{key}{attr}>{escape(value)}</{key}>")

    out.append("  <header>")
    emit(blocks["header"], 4)
    out.append("  </header>")
    out.append("  <body>")
    out.append("    <relativeMetadataData>")
    rel = blocks["relativeMetadataData"]
    # The relative state vector sits after RELATIVE_SPEED in the schema.
    split = next((i + 1 for i, (k, _, _) in enumerate(rel) if k == "RELATIVE_SPEED"), len(rel))
    emit(rel[:split], 6)
    out.append("      <relativeStateVector>")
    emit(blocks["relativeStateVector"], 8)
    out.append("      </relativeStateVector>")
    emit(rel[split:], 6)
    out.append("    </relativeMetadataData>")
    for seg in segments:
        out.append("    <segment>")
        out.append("      <metadata>")
        emit(seg["metadata"], 8)
        out.append("      </metadata>")
        out.append("      <data>")
        for b in ("odParameters", "additionalParameters", "stateVector", "covarianceMatrix"):
            out.append(f"        <{b}>")
            emit(seg[b], 10)
            out.append(f"        </{b}>")
        out.append("      </data>")
        out.append("    </segment>")
    out.append("  </body>")
    out.append("</cdm>")
    print("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
