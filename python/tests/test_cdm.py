"""CDM reading and writing: the repository's XML message, a KVN round trip, SI conversion
and the relative state checked in NumPy, errors; and every CDM of the repository's data/cdm
against CARA's expected.csv."""

import csv
import pathlib

import numpy as np
import pytest

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = ROOT / "data" / "cdm"
XML = DATA / "fixtures" / "xml" / "000038771_conj_000030802_20201216_182131_20201215_171306.xml"
# expected.csv prints MissDist_m to 15 significant digits.
PRINTED_REL = 1e-12


def test_xml_reads_and_converts_to_si():
    cdm = cavoid.read_cdm_file(str(XML))
    assert cdm.object1.ref_frame == "EME2000" and cdm.hbr_comment_m == 10.0
    conj = cavoid.conjunction_from_cdm(cdm)
    np.testing.assert_array_equal(conj.object1.r_m, cdm.object1.position_km * 1000.0)
    np.testing.assert_array_equal(conj.object2.v_mps, cdm.object2.velocity_kmps * 1000.0)
    np.testing.assert_array_equal(conj.object1.covariance_rtn, cdm.object1.covariance_rtn_6x6())
    cov = cdm.object1.covariance
    assert cov.shape == (9, 9)
    np.testing.assert_array_equal(cov, cov.T)
    # MISS_DISTANCE is printed to the metre in this message.
    assert np.linalg.norm(conj.object1.r_m - conj.object2.r_m) == pytest.approx(cdm.miss_distance_m, abs=0.5)
    assert "Conjunction(message_id=" in repr(conj)


def test_kvn_round_trip():
    cdm = cavoid.read_cdm_file(str(XML))
    text = cavoid.write_cdm_kvn(cdm)
    assert text.startswith("CCSDS_CDM_VERS")
    again = cavoid.parse_cdm(text, "round-trip")
    assert again == cdm
    again.object1.object_name = "CHANGED"
    assert again != cdm


def test_recompute_relative_state():
    cdm = cavoid.read_cdm_file(str(XML))
    cdm.object2.position_km = cdm.object2.position_km + np.array([0.5, 0.0, 0.0])
    cavoid.recompute_relative_state(cdm)
    r1, r2 = cdm.object1.position_km * 1e3, cdm.object2.position_km * 1e3
    assert cdm.miss_distance_m == pytest.approx(np.linalg.norm(r2 - r1), rel=1e-12)
    v1, v2 = cdm.object1.velocity_kmps * 1e3, cdm.object2.velocity_kmps * 1e3
    assert cdm.relative_speed_mps == pytest.approx(np.linalg.norm(v2 - v1), rel=1e-12)
    # Object 2 relative to object 1 in object 1's RTN frame, built in NumPy.
    rhat = r1 / np.linalg.norm(r1)
    nhat = np.cross(r1, v1) / np.linalg.norm(np.cross(r1, v1))
    that = np.cross(nhat, rhat)
    np.testing.assert_allclose(cdm.relative_position_rtn_m, [(r2 - r1) @ rhat, (r2 - r1) @ that, (r2 - r1) @ nhat],
                               rtol=1e-9, atol=1e-6)


def test_errors():
    with pytest.raises(cavoid.InvalidArgument, match="^<string>:"):
        cavoid.parse_cdm("CCSDS_CDM_VERS = 1.0\nNOT_A_KEYWORD = 3\n")
    with pytest.raises(cavoid.IoError) as info:
        cavoid.read_cdm_file("/nonexistent/x.cdm")
    assert isinstance(info.value, OSError)
    cdm = cavoid.read_cdm_file(str(XML))
    cdm.object1.ref_frame = "TEME"
    with pytest.raises(cavoid.InvalidArgument, match="TEME"):
        cavoid.conjunction_from_cdm(cdm)


def cara_rows():
    with open(DATA / "cara-pc" / "expected.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_shared_cdms_against_cara_miss_distance():
    rows = cara_rows()
    assert len(rows) == 11
    for row in rows:
        conj = cavoid.read_conjunction(str(DATA / "cara-pc" / row["file"]))
        miss = np.linalg.norm(conj.object1.r_m - conj.object2.r_m)
        speed = np.linalg.norm(conj.object1.v_mps - conj.object2.v_mps)
        assert miss == pytest.approx(float(row["MissDist_m"]), rel=PRINTED_REL), row["file"]
        assert speed == pytest.approx(float(row["Vrel_mps"]), rel=PRINTED_REL), row["file"]
        assert conj.hbr_comment_m == float(row["HBR_m"])


def test_every_shared_cdm_round_trips():
    files = sorted([*DATA.glob("cara-pc/*.cdm"), *DATA.glob("alfano-2009/*.cdm")])
    assert len(files) >= 20
    for path in files:
        cdm = cavoid.read_cdm_file(str(path))
        assert cavoid.parse_cdm(cavoid.write_cdm_kvn(cdm), "rt") == cdm, path.name
