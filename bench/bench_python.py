#!/usr/bin/env python3
"""Overhead of the Python bindings: a vectorised 1e5-point box-exit sweep
against the same C++ loop timed inside the extension, and the cost of single calls.

    python bench/bench_python.py          # with cavoid importable (pip install .)

Targets: vectorised sweep within 2x of the C++ loop; single-call overhead <= 2 us.
Timings are the best of several repeats (the least disturbed by other load).
"""

import argparse
import time
import timeit

import numpy as np

import cavoid


def best_of(fn, repeats):
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def per_call_s(stmt, number, repeats, namespace):
    return min(timeit.repeat(stmt, globals=namespace, number=number, repeat=repeats)) / number


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=100_000)
    parser.add_argument("--repeats", type=int, default=15)
    args = parser.parse_args()

    leo = cavoid.find_regime("leo")
    orbit, box = leo.orbit(), leo.box
    t = np.linspace(180.0, 72 * 3600.0, args.points)

    vectorised = best_of(lambda: cavoid.box_exit_min_dv(orbit, t, box), args.repeats)
    cpp_loop = min(cavoid._cavoid._bench.box_exit_cpp_loop_s(orbit, t, box) for _ in range(args.repeats))
    ratio = vectorised / cpp_loop
    print(f"box-exit sweep, {args.points} burn times (LEO, 3 min to 72 h):")
    print(f"  C++ loop of box_exit_min_dv     {cpp_loop * 1e3:8.3f} ms  ({cpp_loop / args.points * 1e9:6.1f} ns/point)")
    print(f"  cavoid.box_exit_min_dv(array)   {vectorised * 1e3:8.3f} ms  ({vectorised / args.points * 1e9:6.1f} ns/point)")
    print(f"  ratio Python/C++                {ratio:8.2f}   (target <= 2)  {'ok' if ratio <= 2 else 'MISSED'}")

    ns = {"cavoid": cavoid, "orbit": orbit, "box": box, "noop": cavoid._cavoid._bench.noop,
          "n": orbit.mean_motion_radps()}
    noop = per_call_s("noop()", 200_000, args.repeats, ns)
    scalar = per_call_s("cavoid.box_exit_min_dv(orbit, 3600.0, box)", 50_000, args.repeats, ns)
    phi = per_call_s("cavoid.cw_phi_rv(n, 3600.0)", 50_000, args.repeats, ns)
    mean_motion = per_call_s("orbit.mean_motion_radps()", 200_000, args.repeats, ns)
    kernel = cpp_loop / args.points
    overhead = scalar - kernel
    print("single calls (per call):")
    print(f"  empty bound function            {noop * 1e6:8.3f} us")
    print(f"  orbit.mean_motion_radps()       {mean_motion * 1e6:8.3f} us")
    print(f"  cw_phi_rv(n, t) -> (3, 3)       {phi * 1e6:8.3f} us")
    print(f"  box_exit_min_dv(orbit, t, box)  {scalar * 1e6:8.3f} us, of which C++ {kernel * 1e6:.3f} us")
    print(f"  overhead of that call           {overhead * 1e6:8.3f} us   (target <= 2)  "
          f"{'ok' if overhead <= 2e-6 else 'MISSED'}")


if __name__ == "__main__":
    main()
