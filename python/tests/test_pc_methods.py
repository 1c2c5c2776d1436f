"""The 2-D usage flags against CARA's codes, method selection with CARA's
Nc2D/Nc3D, covariance dilution, and the Monte Carlo against CARA's interval on a high-Pc case."""

import csv
import pathlib

import cavoid

ROOT = pathlib.Path(__file__).resolve().parents[2]
CARA = ROOT / "data" / "cdm" / "cara-pc"


def rows():
    with open(CARA / "expected.csv", newline="") as f:
        return list(csv.DictReader(f))


def test_usage_flags_match_cara_codes():
    flagged = 0
    for row in rows():
        conj = cavoid.read_conjunction(str(CARA / row["file"]))
        usage = cavoid.pc_2d_usage(conj, float(row["HBR_m"]))
        assert bool(usage.flags) == (int(row["ViolationsPc2D"]) != 0), row["file"]
        assert usage.flag_list == ";".join(usage.flags)
        flagged += bool(usage.flags)
    assert flagged == 6


def test_method_selection_with_cara_nc():
    methods = []
    for row in rows():
        conj = cavoid.read_conjunction(str(CARA / row["file"]))
        hbr = float(row["HBR_m"])
        usage = cavoid.pc_2d_usage(conj, hbr)
        pc2d = cavoid.conjunction_pc(conj, hbr).pc.pc
        rec = cavoid.recommend_pc(pc2d, usage, float(row["Nc2D"]), float(row["Nc3D"]))
        methods.append(rec.method)
        assert (rec.method == "2d") == (rec.reason == "")
    assert methods.count("2d") == 5 and methods.count("nc2d") == 5 and methods.count("nc3d") == 1


def test_dilution_maximum_not_below_pc():
    conj = cavoid.read_conjunction(str(CARA / rows()[0]["file"]))
    d = cavoid.pc_dilution(conj, 10.0)
    assert d.pc_max >= d.pc_at_one > 0.0
    assert d.diluted == (d.scale_at_max < 1.0)


def test_monte_carlo_overlaps_cara_and_is_thread_independent():
    row = rows()[0]  # 000038771...: Pc 1.6e-3
    conj = cavoid.read_conjunction(str(CARA / row["file"]))
    one = cavoid.pc_monte_carlo(conj, float(row["HBR_m"]), seed=5, threads=1)
    two = cavoid.pc_monte_carlo(conj, float(row["HBR_m"]), seed=5, threads=2)
    assert (one.hits, one.trials) == (two.hits, two.trials)
    assert one.accuracy_reached
    assert one.lower95 <= float(row["PcSDMCHi"]) and float(row["PcSDMCLo"]) <= one.upper95
