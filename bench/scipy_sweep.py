#!/usr/bin/env python3
"""The cavoid-sweep default sweep (LEO + GEO, 72 h to 3 min before TCA every 60 s) done
with scipy SLSQP from 20 seeded random starts per point. Writes a CSV whose first line
summarises the run. Usage: scipy_sweep.py OUT.csv [--quick]"""
import sys

import numpy as np

sys.path.insert(0, __import__("os").path.dirname(__file__))
from compare import REGIMES, SEED, mean_motion, phi_rv, scipy_box_exit  # noqa: E402


def main():
    out, quick = sys.argv[1], "--quick" in sys.argv
    times = [72 * 3600 - 60.0 * k for k in range(4318)]
    if quick:
        times = times[::50]
    rng = np.random.default_rng(SEED)
    rows, wrong, failed = [], 0, 0
    for regime in ("leo", "geo"):
        n, box = mean_motion(regime), REGIMES[regime][1]
        for t in times:
            dv, _ = scipy_box_exit(n, box, t_fixed=t, rng=rng)
            exact = min(p / np.linalg.norm(row) for p, row in zip(box, phi_rv(n, t)))
            if not np.isfinite(dv):
                failed += 1
            elif abs(dv / exact - 1) > 1e-6:
                wrong += 1
            rows.append(f"{regime},{t},{dv},{exact}")
    with open(out, "w") as f:
        f.write(f"# {len(rows)} points{' (quick: every 50th)' if quick else ''}: {wrong} wrong, {failed} failed\n")
        f.write("regime,t_before_tca_s,dv_scipy_mps,dv_exact_mps\n" + "\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
