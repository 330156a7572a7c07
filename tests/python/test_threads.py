"""The GIL is released while the core computes; progress callbacks; Ctrl-C stops a long computation.

Timing on a shared 2-core machine is noisy, so these tests check what cannot be noise: the main thread keeps
running Python while a map computes (the GIL is free), and a KeyboardInterrupt ends a map that would run for
seconds long before it would have finished. The numbers (two threads vs one, the reaction time) are measured
by python/benchmarks/bench_python.py and written in docs/python.md."""

import _thread
import threading
import time

import numpy as np
import pytest

import stewart_designer as sd
from conftest import SOS

BIG = dict(x=("x", -0.08, 0.08, 2048), y=("y", -0.08, 0.08, 2048), threads=1)


def test_python_runs_while_a_map_computes():
    d = sd.Design.load(SOS)
    t0 = time.perf_counter()
    sd.map(d, x=("x", -0.05, 0.05, 256), y=("y", -0.05, 0.05, 256), threads=1)
    alone = time.perf_counter() - t0
    size = max(256, int(256 * (0.4 / max(alone, 1e-3)) ** 0.5))  # about 0.4 s of map
    done = threading.Event()

    def work():
        sd.map(d, x=("x", -0.05, 0.05, size), y=("y", -0.05, 0.05, size), threads=1)
        done.set()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        sum(range(200))
    worker.join()
    span = ticks[-1] - ticks[0]
    gaps = [b - a for a, b in zip(ticks, ticks[1:])]
    # With the GIL held for the whole map the main thread would stop for its whole duration.
    assert len(ticks) > 100 and span > 0.1
    assert max(gaps) < 0.5 * span, f"main thread stalled {max(gaps):.3f} s of {span:.3f} s"


def test_two_threads_compute_in_parallel():
    """Two maps on two threads at once give the maps one thread gives (their speed is measured by the benchmark:
    on a loaded machine a timing assertion would flake; the gap test above proves the GIL is free)."""
    d = sd.Design.load(SOS)
    kw = dict(x=("x", -0.05, 0.05, 200), y=("y", -0.05, 0.05, 200), threads=1)
    results = []
    threads = [threading.Thread(target=lambda: results.append(sd.map(d, **kw))) for _ in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 2
    assert np.array_equal(results[0].values, results[1].values, equal_nan=True)
    assert np.array_equal(results[0].values, sd.map(d, **kw).values, equal_nan=True)


def test_progress_rises_and_an_exception_in_it_cancels():
    d = sd.Design.load(SOS)
    seen = []
    m = sd.map(d, x=("x", -0.08, 0.08, 600), y=("y", -0.08, 0.08, 600), threads=1, progress=seen.append)
    assert seen[-1] == 1.0 and seen == sorted(seen) and m.complete

    class Stop(Exception):
        pass

    def stop(fraction):
        raise Stop()

    t0 = time.perf_counter()
    with pytest.raises(Stop):
        sd.map(d, progress=stop, **BIG)
    assert time.perf_counter() - t0 < 2.0


def test_keyboard_interrupt_stops_a_long_map():
    d = sd.Design.load(SOS)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sd.map(d, **BIG)  # 4 Mi cells on one thread: many seconds
    elapsed = time.perf_counter() - t0
    timer.join()
    # 0.3 s until the interrupt, then well under 0.1 s to stop (measured in the benchmark); 1 s is the bound
    # a loaded CI machine always meets.
    assert elapsed < 1.3, elapsed


def test_keyboard_interrupt_stops_a_simulation():
    d = sd.Design.load(SOS)
    timer = threading.Timer(0.3, _thread.interrupt_main)
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sd.simulate(d, "step:z:10e-6:0.001", duration=30.0, output_rate=100)
    timer.join()
    assert time.perf_counter() - t0 < 1.3
