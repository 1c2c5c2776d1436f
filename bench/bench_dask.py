"""Dask overhead of cavoid.batch.screen: the same CDMs screened here (no client,
--jobs 1 and 2) and on a distributed.LocalCluster of 2 single-threaded worker processes at
several partition sizes; prints seconds, us per file, and Dask's overhead per file and per task
against the local run with the same two cores.

Usage: python bench/bench_dask.py [N_FILES (default 4000)] [PARTITION ...] (default 2000 200 20)
A benchmark, not a test: the numbers depend on the machine and its load (docs/performance.md).
Needs the package with its Dask extra (pip install .[dask]).
"""

import os
import pathlib
import shutil
import sys
import tempfile
import time

import cavoid.batch
from distributed import Client, LocalCluster

ROOT = pathlib.Path(__file__).resolve().parent.parent
# The bundled CDMs whose 2-D usage checks do not call for Nc3D (as bench/bench_batch.sh).
FAST = [
    "cara-pc/000027424_conj_000031201_20230823_165542_20230819_215513.cdm",
    "cara-pc/000028654_conj_000042397_20230830_144301_20230828_004035.cdm",
    "cara-pc/000032060_conj_000053480_20220918_094157_20220916_064125.cdm",
    "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm",
    "cara-pc/000044628_conj_000027127_20220313_181420_20220311_225243.cdm",
    "alfano-2009/AlfanoTestCase03.cdm",
    "alfano-2009/AlfanoTestCase05.cdm",
]


def timed(f):
    start = time.perf_counter()
    rows = f()
    return time.perf_counter() - start, rows


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
    partitions = [int(a) for a in sys.argv[2:]] or [2000, 200, 20]
    work = pathlib.Path(tempfile.mkdtemp(prefix="cavoid-bench-dask-"))
    try:
        texts = [(ROOT / "data" / "cdm" / f).read_bytes() for f in FAST]
        for i in range(n):
            (work / f"f{i:06d}.cdm").write_bytes(texts[i % len(texts)])
        print(f"{n} files, load average {os.getloadavg()[0]:.1f}")
        local = {}
        for jobs in (1, 2):
            t, rows = timed(lambda: cavoid.batch.screen([work], jobs=jobs, progress=False))
            local[jobs] = (t, rows)
            print(f"local, jobs {jobs}: {t:.2f} s, {t / n * 1e6:.0f} us per file")
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
            with Client(cluster) as client:
                cavoid.batch.screen([work / "f000000.cdm"], client=client, progress=False)  # workers warm
                for size in partitions:
                    t, rows = timed(
                        lambda: cavoid.batch.screen([work], client=client, partition_size=size, progress=False)
                    )
                    same = rows.equals(local[2][1]) if hasattr(rows, "equals") else None
                    tasks = -(-n // size)
                    over = t - local[2][0]
                    print(
                        f"dask, 2 workers, partition {size} ({tasks} tasks): {t:.2f} s, {t / n * 1e6:.0f} us per file; "
                        f"overhead vs local jobs 2: {over / n * 1e6:.0f} us per file, {over / tasks * 1e3:.1f} ms per task; "
                        f"same rows: {same}"
                    )
        print(f"load average {os.getloadavg()[0]:.1f}")
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
