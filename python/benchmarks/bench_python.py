#!/usr/bin/python3
"""Benchmarks of the Python module against the C++ core (docs/python.md, "Speed"). Not run by ctest:

    PYTHONPATH=build/release/python /usr/bin/python3 python/benchmarks/bench_python.py \
        --cpp build/release/tests/benchmarks/stewart-benchmarks

Each figure is the best of several repetitions (the machine may be shared). The C++ figures come from the
Google Benchmark binary of tests/benchmarks (BM_PoseEvaluationBoth: evaluatePose with both condition
numbers, what analyze computes; BM_MapFrobeniusAllCores/512: a 512 × 512 κ_F map of the study's design on
every core, one pass), so both sides time the same core code.
"""

import _thread
import argparse
import json
import os
import subprocess
import threading
import time

import stewart_designer as sd
from stewart_designer.sweep import sweep

SOS = os.path.join(os.path.dirname(__file__), "../../resources/designs/tabletop-sos.stewart.json")


def best(fn, repeat=5, number=1):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - t0) / number)
    return min(times)


def cpp(binary, name):
    out = subprocess.run([binary, f"--benchmark_filter=^{name}(/real_time)?$", "--benchmark_format=json",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=false"],
                         capture_output=True, text=True, check=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    return min(b["real_time"] * scale[b["time_unit"]] for b in runs)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cpp", help="the stewart-benchmarks binary (omit to skip the C++ side)")
    parser.add_argument("--sweep-points", type=int, default=4000)
    args = parser.parse_args()
    d = sd.Design.load(SOS)
    rows = []

    # 1. Call overhead of analyze.
    py_analyze = best(lambda: sd.analyze(d), repeat=7, number=2000)
    py_size = best(lambda: sd.size(d), repeat=7, number=2000)
    rows.append(("analyze from Python, per call", f"{py_analyze * 1e6:.1f} µs"))
    rows.append(("size from Python, per call", f"{py_size * 1e6:.1f} µs"))
    if args.cpp:
        c = cpp(args.cpp, "BM_PoseEvaluationBoth")
        rows.append(("C++ evaluatePose (both κ), per call", f"{c * 1e6:.2f} µs"))
        rows.append(("analyze overhead above the C++ call", f"{(py_analyze - c) * 1e6:.1f} µs"))

    # 2. A 512² map on every core.
    kw = dict(x=("x", -0.05, 0.05, 512), y=("y", -0.05, 0.05, 512))
    py_map = best(lambda: sd.map(d, **kw), repeat=5)
    rows.append(("map 512² (κ_F, all cores) from Python", f"{py_map * 1e3:.1f} ms"))
    if args.cpp:
        c = cpp(args.cpp, "BM_MapFrobeniusAllCores/512")
        rows.append(("map 512² C++ (BM_MapFrobeniusAllCores/512)", f"{c * 1e3:.1f} ms"))
        rows.append(("Python / C++", f"{py_map / c:.3f}"))

    # 3. GIL: two maps on two threads (one worker each) against the same two one after the other.
    one = dict(x=("x", -0.05, 0.05, 256), y=("y", -0.05, 0.05, 256), threads=1)
    serial = best(lambda: (sd.map(d, **one), sd.map(d, **one)), repeat=3)

    def parallel():
        ts = [threading.Thread(target=sd.map, args=(d,), kwargs=one) for _ in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()

    par = best(parallel, repeat=3)
    rows.append(("two 256² maps, one after the other", f"{serial * 1e3:.1f} ms"))
    rows.append(("two 256² maps on two Python threads", f"{par * 1e3:.1f} ms ({serial / par:.2f}×)"))

    # 4. Ctrl-C: from the interrupt to the KeyboardInterrupt out of a long map.
    reactions = []
    for _ in range(3):
        fired = []
        timer = threading.Timer(0.2, lambda: (fired.append(time.perf_counter()), _thread.interrupt_main()))
        timer.start()
        try:
            sd.map(d, x=("x", -0.08, 0.08, 2048), y=("y", -0.08, 0.08, 2048), threads=1)
        except KeyboardInterrupt:
            reactions.append(time.perf_counter() - fired[0])
        timer.join()
    rows.append(("KeyboardInterrupt during a 2048² map, reaction", f"{max(reactions) * 1e3:.1f} ms (worst of 3)"))

    # 5. Sweep throughput of size + modes.
    from distributed import Client, LocalCluster

    n = args.sweep_points
    side = int(n ** 0.5)
    grid = {"base_radius": (0.2, 0.4, side), "platform_radius": (0.1, 0.25, side)}
    points = side * side
    t0 = time.perf_counter()
    sweep(d, grid=grid, analyses=["size", "modes"], client="serial", progress=False)
    serial_s = time.perf_counter() - t0
    rows.append((f"sweep size+modes, {points} points, in process", f"{points / serial_s:.0f} points/s"))
    rates = {}
    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            sweep(d, grid={"base_radius": (0.2, 0.4, 4)}, analyses=["size"], client=client, progress=False)
            t0 = time.perf_counter()
            tasks = []
            sweep(d, grid=grid, analyses=["size", "modes"], client=client, progress=lambda a, b: tasks.append(a))
            wall = time.perf_counter() - t0
        rates[workers] = points / wall
        per_task = (wall * workers - serial_s) / max(len(tasks), 1)
        rows.append((f"sweep size+modes on {workers} worker(s)",
                     f"{rates[workers]:.0f} points/s, {len(tasks)} tasks, overhead ≈ {per_task * 1e3:.0f} ms/task"))
    rows.append(("scaling 2 workers / 1", f"{rates[2] / rates[1]:.2f}×"))

    width = max(len(r[0]) for r in rows)
    for name, value in rows:
        print(f"{name:<{width}}  {value}")


if __name__ == "__main__":
    main()
