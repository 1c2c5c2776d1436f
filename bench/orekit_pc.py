#!/usr/bin/env python3
"""Orekit's 2-D Pc methods on the same encounter-plane inputs as cavoid (docs/performance.md).

Reads cavoid's JSON lines (`cavoid-bench-conjunction --json`: one "pc" object per CDM of
cara-pc and alfano-2009, with the miss vector and standard deviations in the eigenframe of
the projected covariance), feeds them to every method of
org.orekit.ssa.collision.shorttermencounter.probability.twod through its
compute(xm, ym, sigmaX, sigmaY, radius) entry point, and writes per method and CDM the Pc,
its relative difference from cavoid's, and the time per call.

Orekit's order: sigmaX <= sigmaY (ShortTermEncounter2DDefinition diagonalises "to have
sigma_xx^2 <= sigma_yy^2"); cavoid's eigenframe has sigma(0) >= sigma(1), so Orekit's x is
cavoid's axis 1. The Pc is also computed with the axes the other way round
("swapped"), which changes nothing mathematically but shows which methods rely on the order.

Timing: a small Java class (compiled here with javac against Orekit's jars) calls compute()
in a loop inside the JVM, after a JIT warm-up of WARMUP_CALLS calls per method and CDM, and
returns the median over REPS samples of the thread's CPU time per call, so neither the
Python-to-Java call cost nor the JIT or GC threads are counted. Without javac it falls back
to timing the calls from Python (JPype overhead included, and said so).

Needs `orekit-jpype` (PyPI; bundles Orekit and Hipparchus jars) and a Java 11+ runtime. The
2-D methods need no Orekit data context (no Earth model, time scales or frames).

Usage: orekit_pc.py CAVOID_JSONL OUT_JSON [--quick]
Exit status 0 with {"skipped": "<why>"} in OUT_JSON when Orekit cannot be used.
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

METHODS = ["Alfano2005", "Alfriend1999", "Alfriend1999Max", "Chan1997", "Laas2015", "Patera2005"]
PACKAGE = "org.orekit.ssa.collision.shorttermencounter.probability.twod"

TIMER_JAVA = """
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Arrays;
import org.orekit.ssa.collision.shorttermencounter.probability.twod.ShortTermEncounter2DPOCMethod;

public final class CavoidOrekitPcTimer {
    public static double sink = 0.0;
    private CavoidOrekitPcTimer() {}
    /** Median CPU seconds per call of method.compute(...) over reps samples of calls calls. */
    public static double secondsPerCall(ShortTermEncounter2DPOCMethod method, double xm, double ym,
                                        double sigmaX, double sigmaY, double radius,
                                        long warmup, long calls, int reps) {
        ThreadMXBean bean = ManagementFactory.getThreadMXBean();
        double acc = 0.0;
        for (long i = 0; i < warmup; ++i) acc += method.compute(xm, ym, sigmaX, sigmaY, radius).getValue();
        double[] samples = new double[reps];
        for (int r = 0; r < reps; ++r) {
            long t0 = bean.getCurrentThreadCpuTime();
            for (long i = 0; i < calls; ++i) acc += method.compute(xm, ym, sigmaX, sigmaY, radius).getValue();
            samples[r] = (bean.getCurrentThreadCpuTime() - t0) * 1e-9 / calls;
        }
        sink += acc;
        Arrays.sort(samples);
        return samples[reps / 2];
    }
}
"""


def skip(out, why):
    print(f"orekit_pc.py: Orekit skipped: {why}", file=sys.stderr)
    with open(out, "w") as f:
        json.dump({"skipped": why}, f)
    return 0


def compile_timer(jars, workdir):
    javac = shutil.which("javac")
    if javac is None:
        return None, "javac not found: timed from Python (JPype call overhead included)"
    src = os.path.join(workdir, "CavoidOrekitPcTimer.java")
    with open(src, "w") as f:
        f.write(TIMER_JAVA)
    r = subprocess.run([javac, "-d", workdir, "-cp", os.pathsep.join(jars), src], capture_output=True, text=True)
    if r.returncode != 0:
        return None, f"javac failed ({r.stderr.strip()[:200]}): timed from Python (JPype call overhead included)"
    return workdir, "in-JVM loop, thread CPU time"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("cavoid_jsonl")
    ap.add_argument("out_json")
    ap.add_argument("--quick", action="store_true", help="shorter warm-up and fewer samples")
    args = ap.parse_args()
    warmup, reps, sample_s = (3000, 3, 0.01) if args.quick else (20000, 7, 0.03)

    try:
        import jpype
        import orekit_jpype
    except ImportError as e:
        return skip(args.out_json, f"orekit-jpype not importable ({e}); `pip install orekit-jpype` into the bench venv")
    jar_dir = os.path.join(os.path.dirname(orekit_jpype.__file__), "jars")
    jars = sorted(os.path.join(jar_dir, j) for j in os.listdir(jar_dir) if j.endswith(".jar")) if os.path.isdir(
        jar_dir) else []
    cases = [json.loads(line) for line in open(args.cavoid_jsonl) if line.strip()]
    cases = [c for c in cases if c.get("kind") == "pc"]
    with tempfile.TemporaryDirectory() as tmp:
        timer_dir, timing_note = compile_timer(jars, tmp) if jars else (None, "no jars found: timed from Python")
        try:
            orekit_jpype.initVM(additional_classpaths=[timer_dir] if timer_dir else None)
        except Exception as e:  # a missing or unusable JVM
            return skip(args.out_json, f"JVM did not start ({type(e).__name__}: {e})")
        version = next((os.path.basename(j)[len("orekit-"):-len(".jar")] for j in jars
                        if os.path.basename(j).startswith("orekit-")), "unknown")
        java_version = str(jpype.JClass("java.lang.System").getProperty("java.version"))
        timer = jpype.JClass("CavoidOrekitPcTimer") if timer_dir else None
        results = {"orekit_version": version, "java_version": java_version, "timing": timing_note, "methods": {}}
        for name in METHODS:
            try:
                method = jpype.JClass(f"{PACKAGE}.{name}")()
            except Exception as e:
                results["methods"][name] = {"error": f"not available: {e}"}
                continue
            rows = []
            for c in cases:
                # Orekit's x axis: the smaller standard deviation (cavoid's axis 1).
                xm, ym = c["miss_eigen_m"][1], c["miss_eigen_m"][0]
                sx, sy = c["sigma_m"][1], c["sigma_m"][0]
                r = float(c["hbr_m"])
                row = {"set": c["set"], "file": c["file"], "cavoid_pc": c["pc"]}
                try:
                    pc = float(method.compute(xm, ym, sx, sy, r).getValue())
                    pc_swapped = float(method.compute(ym, xm, sy, sx, r).getValue())
                    row.update(pc=pc, pc_swapped=pc_swapped)
                    if timer is not None:
                        calls = 1
                        while True:  # calls per sample: ~sample_s of CPU
                            per = float(timer.secondsPerCall(method, xm, ym, sx, sy, r, 0, calls, 1))
                            if per * calls >= sample_s or calls >= 1 << 24:
                                break
                            calls *= 2
                        row["s_per_call"] = float(timer.secondsPerCall(method, xm, ym, sx, sy, r, warmup, calls, reps))
                    else:
                        for _ in range(warmup):
                            method.compute(xm, ym, sx, sy, r)
                        samples = []
                        for _ in range(reps):
                            t0 = time.thread_time()
                            for _ in range(1000):
                                method.compute(xm, ym, sx, sy, r)
                            samples.append((time.thread_time() - t0) / 1000)
                        row["s_per_call"] = statistics.median(samples)
                except Exception as e:  # Orekit throws for inputs a method does not handle
                    row["error"] = f"{type(e).__name__}: {str(e)[:160]}"
                rows.append(row)
            results["methods"][name] = {"rows": rows}
            print(f"orekit_pc.py: {name} done", file=sys.stderr)
    with open(args.out_json, "w") as f:
        json.dump(results, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
