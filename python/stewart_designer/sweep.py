"""Design sweeps on Dask distributed (docs/python.md): each point is a design, each analysis adds columns.

    import stewart_designer as sd
    from stewart_designer.sweep import sweep
    design = sd.Design.load("resources/designs/tabletop-sos.stewart.json")
    df = sweep(design, grid={"base_radius": (0.2, 0.4, 50), "platform_radius": (0.1, 0.2, 50)},
               analyses=["size", "modes"])

The points: `grid` (every combination, the first name varying slowest), `samples=N` with `bounds` (a Latin
hypercube, seeded), or `designs` (a list of Design). The result is a pandas DataFrame with one row per point
in point order, whatever the number of workers: `point`, the swept parameters, `status` ("ok", "invalid":
the core refused the point's design or an analysis, `problems` says why as stewart-cli would; "error": an
analysis raised something else, `problems` holds its message), then one column per JSON key of each analysis
(`size.net_force_peak`, `modes.frequencies[0]`, `size.actuator_force_peak.box`, ...; SI units).

Engine: `client=None` starts a LocalCluster (one single-threaded worker process per core);
`client=Client("tcp://scheduler:8786")` runs on a cluster; `client="serial"` runs in this process. Points are
batched into tasks of about `batch_seconds`; a worker that dies has its tasks rerun by Dask; finished batches
are written to `checkpoint` (HDF5, h5py) so that a stopped sweep resumes where it stopped.

Shell: python3 -m stewart_designer.sweep --help (installed as stewart-sweep).
"""

import argparse
import hashlib
import itertools
import json
import math
import os
import sys
import time
import uuid

import numpy as np

from . import DesignError, Design, analyze, dexterity, modes, size, workspace

#: The analyses a sweep can run: name → function(design) returning the core's JSON (a dict).
ANALYSES = {
    "analyze": lambda d, **o: analyze(d, **o).json,
    "size": lambda d, **o: size(d, **o).json,
    "modes": lambda d, **o: modes(d, **o).json,
    "workspace": lambda d, **o: workspace(d, **{"threads": 1, **o}).json,
    "dexterity": lambda d, **o: dexterity(d, **{"threads": 1, **o}).json,
}

_FORMAT = "stewart-designer/sweep-checkpoint"


def flatten(json, prefix):
    """The JSON keys as columns: nested objects joined by '.', list entries as [i]; leaves as they are."""
    out = {}

    def walk(value, key):
        if isinstance(value, dict):
            for k, v in value.items():
                walk(v, f"{key}.{k}")
        elif isinstance(value, list):
            for i, v in enumerate(value):
                walk(v, f"{key}[{i}]")
        else:
            out[key] = value

    walk(json, prefix)
    return out


def _problems_text(problems):
    return "; ".join(str(p) for p in problems)


def evaluate_point(design, values, analyses, options=None):
    """One row: `values` ({parameter: value [SI]}) set on a copy of `design`, then each analysis. Never raises
    for the point's own problems: they are the row's status and problems."""
    options = options or {}
    row = {"status": "ok", "problems": ""}
    d = design.copy()
    try:
        for name, value in values.items():
            d[name] = value
        d.validate()
        for a in analyses:
            row.update(flatten(ANALYSES[a](d, **options.get(a, {})), a))
    except DesignError as e:
        row["status"], row["problems"] = "invalid", _problems_text(e.problems)
    except (KeyboardInterrupt, SystemExit):
        raise
    except Exception as e:  # a point that raises is a row with its message, never a lost sweep
        row["status"], row["problems"] = "error", f"{type(e).__name__}: {e}"
    return row


def run_batch(design_json, points, analyses, options, first):
    """A task: the rows of points[...] (their indices start at `first`) as a pandas DataFrame (columns pickle
    as whole arrays: far cheaper to send back than one dict per row)."""
    import pandas as pd

    design = Design.from_json(design_json) if isinstance(design_json, str) else design_json
    rows = []
    for k, item in enumerate(points):
        if isinstance(item, str):  # a whole design (sweep(designs=...)) as its JSON
            row = evaluate_point(Design.from_json(item), {}, analyses, options)
        else:
            row = evaluate_point(design, item, analyses, options)
        rows.append({"point": first + k, **({} if isinstance(item, str) else item), **row})
    return pd.DataFrame.from_records(rows)


def grid_points(grid):
    """Every combination of the axes {name: (min, max, n) or a list of values}, the first name slowest."""
    axes = []
    for name, spec in grid.items():
        if isinstance(spec, tuple) and len(spec) == 3 and isinstance(spec[2], (int, np.integer)):
            axes.append((name, np.linspace(float(spec[0]), float(spec[1]), int(spec[2])).tolist()))
        else:
            axes.append((name, [float(v) for v in spec]))
    names = [n for n, _ in axes]
    return [dict(zip(names, combo)) for combo in itertools.product(*(v for _, v in axes))]


def latin_hypercube(bounds, samples, seed):
    """`samples` points of a Latin hypercube over {name: (min, max)} [SI], reproducible from `seed`."""
    rng = np.random.default_rng(seed)
    columns = {}
    for name, (lo, hi) in bounds.items():
        u = (rng.permutation(samples) + rng.random(samples)) / samples
        columns[name] = (float(lo) + u * (float(hi) - float(lo))).tolist()
    return [{n: columns[n][k] for n in bounds} for k in range(samples)]


def _fingerprint(design_json, points, analyses, options):
    text = json.dumps([design_json, points, list(analyses), options], sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()


class _Checkpoint:
    """Finished batches in an HDF5 file, one group per batch and a dataset per column: numbers and booleans
    as they are, any other column as JSON text per cell (exact: NaN and None kept apart), so a batch reads
    back equal to what was computed."""

    def __init__(self, path, fingerprint):
        import h5py

        self.path = path
        self.h5py = h5py
        with h5py.File(path, "a") as f:
            if "format" in f.attrs:
                if f.attrs["format"] != _FORMAT or f.attrs["fingerprint"] != fingerprint:
                    raise ValueError(
                        f"{path}: checkpoint of another sweep (design, points, analyses or options differ)")
            else:
                f.attrs["format"] = _FORMAT
                f.attrs["fingerprint"] = fingerprint
                f.create_group("batches")

    def done(self):
        import pandas as pd

        batches = {}
        with self.h5py.File(self.path, "r") as f:
            for name, group in f["batches"].items():
                if name.endswith(".partial"):  # a batch whose writing was interrupted: computed again
                    continue
                columns = json.loads(group.attrs["columns"])
                data = {}
                for k, column in enumerate(columns):
                    dataset = group[str(k)]
                    if dataset.attrs.get("json", False):
                        data[column] = pd.Series([json.loads(v) for v in dataset.asstr()[()]], dtype=object)
                    else:
                        data[column] = dataset[()]
                batches[int(name)] = pd.DataFrame(data, columns=columns)
        return batches

    def write(self, first, frame):
        with self.h5py.File(self.path, "a") as f:
            if f"{first}.partial" in f["batches"]:
                del f["batches"][f"{first}.partial"]
            group = f["batches"].create_group(f"{first}.partial")
            group.attrs["columns"] = json.dumps(list(frame.columns))
            for k, column in enumerate(frame.columns):
                values = frame[column]
                if values.dtype == object:
                    text = [json.dumps(v) for v in values]
                    dataset = group.create_dataset(str(k), data=np.array(text, dtype=self.h5py.string_dtype()))
                    dataset.attrs["json"] = True
                else:
                    group.create_dataset(str(k), data=values.to_numpy())
            f["batches"].move(f"{first}.partial", str(first))  # whole batches only
            f.flush()


def _batch_size(design_json, points, analyses, options, batch_seconds, workers):
    """Points per task for about `batch_seconds` each (timed on a few points here), and at least about four
    tasks per worker so that the work spreads."""
    probe = points[: min(5, len(points))]
    t0 = time.perf_counter()
    run_batch(design_json, probe, analyses, options, 0)
    per_point = max((time.perf_counter() - t0) / max(len(probe), 1), 1e-6)
    size = max(1, int(batch_seconds / per_point))
    return max(1, min(size, math.ceil(len(points) / (4 * max(workers, 1)))))


def _progress_bar(total, enabled):
    if not enabled:
        return None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return None
    return tqdm(total=total, unit="point", desc="sweep")


def sweep(design, grid=None, samples=None, bounds=None, designs=None, analyses=("size",), options=None,
          client=None, seed=1, batch_seconds=1.0, batch_size=None, checkpoint=None, progress=True):
    """Run `analyses` on every point and return a pandas DataFrame, one row per point (see the module's
    docstring). options: {analysis: keyword arguments} (e.g. {"workspace": {"max_samples": 4096}}).
    progress: True (a tqdm bar in a notebook or on a terminal), False, or a callable(done, total) called in
    this process as batches finish (raising from it stops the sweep; the checkpoint keeps what finished)."""
    import pandas as pd

    analyses = list(analyses)
    for a in analyses:
        if a not in ANALYSES:
            raise DesignError([("analyses", f"unknown analysis \"{a}\"; expected one of {', '.join(ANALYSES)}")])
    options = options or {}
    given = [x is not None for x in (grid, samples, designs)]
    if sum(given) != 1:
        raise ValueError("give exactly one of grid=, samples= (with bounds=) or designs=")
    if grid is not None:
        points = grid_points(grid)
    elif samples is not None:
        if not bounds:
            raise ValueError("samples= needs bounds={name: (min, max)}")
        points = latin_hypercube(bounds, int(samples), seed)
    else:
        points = [d.to_json() for d in designs]
    design_json = design.to_json() if design is not None else None
    if design_json is None and designs is None:
        raise ValueError("a design is needed for grid= and samples=")

    serial = isinstance(client, str) and client == "serial"
    own_cluster = None
    if client is None:
        from distributed import Client, LocalCluster

        own_cluster = LocalCluster(n_workers=os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                   dashboard_address=None)
        client = Client(own_cluster)
    try:
        workers = 1 if serial else max(1, len(client.scheduler_info()["workers"]))
        if batch_size is None:
            batch_size = _batch_size(design_json, points, analyses, options, batch_seconds, workers)
        starts = list(range(0, len(points), batch_size))
        store = None
        finished = {}
        if checkpoint is not None:
            store = _Checkpoint(checkpoint, _fingerprint(design_json, points, analyses, options))
            finished = {k: v for k, v in store.done().items() if k in starts}
        todo = [s for s in starts if s not in finished]
        bar = _progress_bar(len(points), progress is True)
        done_points = sum(len(v) for v in finished.values())
        if bar is not None:
            bar.update(done_points)

        def finish(first, frame):
            nonlocal done_points
            finished[first] = frame
            if store is not None:
                store.write(first, frame)
            done_points += len(frame)
            if bar is not None:
                bar.update(len(frame))
            if callable(progress):
                progress(done_points, len(points))

        try:
            if serial:
                for s in todo:
                    finish(s, run_batch(design_json, points[s:s + batch_size], analyses, options, s))
            else:
                from concurrent.futures import CancelledError

                from distributed import as_completed
                from distributed.scheduler import KilledWorker

                # Keys of this call only: a key shared with an earlier sweep on the same client could be
                # released by that sweep's clean-up after this one submitted it (the task then cancelled).
                run = uuid.uuid4().hex[:12]
                shared = client.scatter(design_json, broadcast=True, hash=False) if design_json else None
                attempts = {}

                def submit(s):
                    attempts[s] = attempts.get(s, 0) + 1
                    return client.submit(run_batch, shared, points[s:s + batch_size], analyses, options, s,
                                         key=f"stewart-sweep-{run}-{s}-{attempts[s]}", retries=3, pure=False)

                futures = {submit(s): s for s in todo}
                pending = as_completed(list(futures))
                try:
                    for future in pending:
                        s = futures.pop(future)
                        try:
                            frame = future.result()
                        except (CancelledError, KilledWorker):
                            # The result was on a worker that died before it was fetched (Dask reports the
                            # rescheduled task as cancelled), or the task killed its workers: run it again.
                            if attempts[s] >= 5:
                                raise
                            again = submit(s)
                            futures[again] = s
                            pending.add(again)
                            continue
                        finish(s, frame)
                finally:
                    for future in futures:
                        future.cancel()
        finally:
            if bar is not None:
                bar.close()
    finally:
        if own_cluster is not None:
            client.close()
            own_cluster.close()
    if not finished:
        return pd.DataFrame(columns=["point", "status", "problems"])
    return pd.concat([finished[s] for s in sorted(finished)], ignore_index=True, sort=False)


def _parse_grid(text):
    grid = {}
    for part in text.split(","):
        fields = part.split(":")
        if len(fields) != 4:
            raise argparse.ArgumentTypeError(f"--grid: '{part}': expected NAME:MIN:MAX:N")
        grid[fields[0]] = (float(fields[1]), float(fields[2]), int(fields[3]))
    return grid


def _parse_bounds(text):
    bounds = {}
    for part in text.split(","):
        fields = part.split(":")
        if len(fields) != 3:
            raise argparse.ArgumentTypeError(f"--bounds: '{part}': expected NAME:MIN:MAX")
        bounds[fields[0]] = (float(fields[1]), float(fields[2]))
    return bounds


def write_hdf5(df, path):
    """The DataFrame as HDF5 (h5py): one dataset per column (float64, int64, bool or UTF-8 strings)."""
    import h5py

    with h5py.File(path, "w") as f:
        f.attrs["columns"] = json.dumps(list(df.columns))
        for column in df.columns:
            values = df[column]
            if values.dtype == object:
                data = np.array(["" if v is None or (isinstance(v, float) and math.isnan(v)) else str(v)
                                 for v in values], dtype=h5py.string_dtype())
            else:
                data = values.to_numpy()
            f.create_dataset(column, data=data)


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="stewart-sweep",
        description="Sweep a design over a grid or a Latin hypercube of its parameters on Dask "
                    "(docs/python.md). One row per point: the parameters, status, problems, and the JSON keys "
                    "of each analysis (SI units).")
    parser.add_argument("design", help="the *.stewart.json design file")
    points = parser.add_mutually_exclusive_group(required=True)
    points.add_argument("--grid", type=_parse_grid, help="NAME:MIN:MAX:N,... every combination")
    points.add_argument("--samples", type=int, help="N points of a Latin hypercube over --bounds")
    parser.add_argument("--bounds", type=_parse_bounds, help="NAME:MIN:MAX,... for --samples")
    parser.add_argument("--analyses", default="size", help=f"comma-separated: {', '.join(ANALYSES)}")
    out = parser.add_mutually_exclusive_group(required=True)
    out.add_argument("--csv", help="write the rows as CSV")
    out.add_argument("--hdf5", help="write the rows as HDF5 (one dataset per column)")
    parser.add_argument("--scheduler", help="a Dask scheduler address (tcp://host:8786); default a local cluster")
    parser.add_argument("--serial", action="store_true", help="no Dask: compute in this process")
    parser.add_argument("--checkpoint", help="HDF5 file of finished batches; rerun to resume")
    parser.add_argument("--seed", type=int, default=1, help="seed of the Latin hypercube (default 1)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    args = parser.parse_args(argv)
    try:
        design = Design.load(args.design)
        client = "serial" if args.serial else None
        if args.scheduler:
            from distributed import Client

            client = Client(args.scheduler)
        df = sweep(design, grid=args.grid, samples=args.samples, bounds=args.bounds,
                   analyses=[a for a in args.analyses.split(",") if a], client=client, seed=args.seed,
                   checkpoint=args.checkpoint, progress=not args.no_progress)
    except DesignError as e:
        for p in e.problems:
            print(f"{args.design}: {p}", file=sys.stderr)
        return 3
    except ValueError as e:
        print(f"stewart-sweep: {e}", file=sys.stderr)
        return 2
    if args.csv:
        df.to_csv(args.csv, index=False)
    else:
        write_hdf5(df, args.hdf5)
    invalid = int((df["status"] != "ok").sum()) if len(df) else 0
    print(f"{len(df)} points, {invalid} not ok, written to {args.csv or args.hdf5}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
