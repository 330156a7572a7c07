"""stewart_designer.sweep on a 2-worker LocalCluster: the rows equal a plain serial loop over the points, a
killed worker loses no row, a resumed sweep equals an uninterrupted one, invalid points are rows."""

import math
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pandas as pd
import pytest

import stewart_designer as sd
from conftest import SOS
from stewart_designer.sweep import grid_points, latin_hypercube, sweep

distributed = pytest.importorskip("distributed")

GRID = {"base_radius": (0.15, 0.45, 100), "platform_radius": (0.05, 0.35, 100)}  # 10 000 points


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.fixture(scope="module")
def design():
    return sd.Design.load(SOS)


def serial_loop(design, points):
    """The oracle: each point set on a copy and sized, one by one, without the sweep's machinery."""
    rows = []
    for values in points:
        d = design.copy()
        try:
            for name, v in values.items():
                d[name] = v
            d.validate()
            rows.append(("ok", sd.size(d).json))
        except sd.DesignError as e:
            rows.append(("invalid", "; ".join(str(p) for p in e.problems)))
    return rows


def assert_rows_equal(df, design, points):
    expected = serial_loop(design, points)
    assert len(df) == len(points)
    assert df["point"].tolist() == list(range(len(points)))
    for name in points[0]:
        assert df[name].tolist() == [p[name] for p in points]
    for (status, body), (_, row) in zip(expected, df.iterrows()):
        assert row["status"] == status
        if status == "ok":
            for key, value in body.items():
                if isinstance(value, (int, float)) and not isinstance(value, bool):
                    assert row[f"size.{key}"] == value or (value is None and math.isnan(row[f"size.{key}"]))
        else:
            assert row["problems"] == body


def test_10000_points_on_two_workers_equal_the_serial_loop(client, design):
    points = grid_points(GRID)
    assert len(points) == 10000
    df = sweep(design, grid=GRID, analyses=["size"], client=client, progress=False)
    assert_rows_equal(df, design, points)
    # Some points are invalid (a platform larger than the base is fine, a joint layout that is not): rows too.
    assert set(df["status"]) <= {"ok", "invalid"}


def test_the_same_rows_whatever_the_batching(client, design):
    grid = {"base_radius": (0.2, 0.4, 7), "home_height": (0.2, 0.3, 6)}
    a = sweep(design, grid=grid, analyses=["size", "modes"], client=client, batch_size=5, progress=False)
    b = sweep(design, grid=grid, analyses=["size", "modes"], client="serial", batch_size=42, progress=False)
    pd.testing.assert_frame_equal(a, b)


def test_invalid_points_are_rows_with_the_problems(client, design):
    df = sweep(design, grid={"base_radius": [-0.1, 0.3], "leg_length_min": [0.1]}, analyses=["size"],
               client=client, progress=False)
    assert df["status"].tolist() == ["invalid", "ok"]
    assert df["problems"][0] == "geometry.base_radius: must be > 0 m, got -0.1"
    assert math.isnan(df["size.net_force_peak"][0]) and df["size.net_force_peak"][1] > 0


def test_latin_hypercube_is_reproducible_and_stratified():
    a = latin_hypercube({"base_radius": (0.2, 0.4), "home_height": (0.2, 0.3)}, 50, seed=7)
    assert a == latin_hypercube({"base_radius": (0.2, 0.4), "home_height": (0.2, 0.3)}, 50, seed=7)
    strata = sorted(int((p["base_radius"] - 0.2) / 0.2 * 50) for p in a)
    assert strata == list(range(50))


def test_a_killed_worker_loses_nothing(client, design):
    grid = {"base_radius": (0.15, 0.45, 60), "platform_radius": (0.05, 0.35, 50)}
    points = grid_points(grid)
    pids = list(client.run(os.getpid).values())
    killed = []

    def kill_one(done, total):
        if not killed and done >= total // 5:
            os.kill(pids[0], signal.SIGKILL)
            killed.append(done)

    df = sweep(design, grid=grid, analyses=["size"], client=client, batch_size=25, progress=kill_one)
    assert killed, "the worker was never killed"
    assert_rows_equal(df, design, points)
    client.wait_for_workers(2, timeout=30)  # the nanny restarts it for the next tests


def test_resume_from_the_checkpoint_equals_an_uninterrupted_sweep(client, design, tmp_path):
    grid = {"base_radius": (0.2, 0.4, 30), "home_height": (0.22, 0.3, 20)}
    whole = sweep(design, grid=grid, analyses=["size"], client=client, batch_size=40, progress=False)
    path = str(tmp_path / "sweep.h5")

    class Stop(Exception):
        pass

    def stop(done, total):
        if done >= 200:
            raise Stop()

    with pytest.raises(Stop):
        sweep(design, grid=grid, analyses=["size"], client=client, batch_size=40, checkpoint=path,
              progress=stop)
    import h5py

    with h5py.File(path) as f:
        kept = len([k for k in f["batches"] if not k.endswith(".partial")])
    assert 0 < kept < 15
    calls = []
    resumed = sweep(design, grid=grid, analyses=["size"], client=client, batch_size=40, checkpoint=path,
                    progress=lambda done, total: calls.append(done))
    pd.testing.assert_frame_equal(resumed, whole)
    assert len(calls) == 15 - kept  # only the batches that were missing ran
    with pytest.raises(ValueError, match="another sweep"):
        sweep(design, grid={"base_radius": (0.2, 0.4, 3)}, client="serial", checkpoint=path, progress=False)


def test_the_shell_twin(tmp_path, design):
    out = tmp_path / "out.csv"
    p = subprocess.run([sys.executable, "-m", "stewart_designer.sweep", SOS, "--grid",
                        "base_radius:0.2:0.4:3,home_height:0.22:0.3:2", "--analyses", "size", "--csv", str(out),
                        "--serial", "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    df = pd.read_csv(out)
    expected = sweep(design, grid={"base_radius": (0.2, 0.4, 3), "home_height": (0.22, 0.3, 2)},
                     client="serial", progress=False)
    assert len(df) == 6 and np.allclose(df["size.net_force_peak"], expected["size.net_force_peak"], rtol=0,
                                        atol=0)
    h5 = tmp_path / "out.h5"
    p = subprocess.run([sys.executable, "-m", "stewart_designer.sweep", SOS, "--grid", "base_radius:0.2:0.4:3",
                        "--hdf5", str(h5), "--serial", "--no-progress"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    bad = subprocess.run([sys.executable, "-m", "stewart_designer.sweep", SOS, "--grid", "base_radus:0.2:0.4:3",
                          "--csv", str(out), "--serial"], capture_output=True, text=True)
    assert bad.returncode == 0  # an unknown name makes every point an invalid row, not a crash
    assert 'did you mean "base_radius"' in pd.read_csv(out)["problems"][0]
