"""Every function of stewart_designer against `stewart-cli ... --json` on the shipped (symmetric) and a
general design: the same keys and the same numbers (parsed from the same shortest-form text, so equal to the
printed digit); the arrays' shapes and dtypes; the map's values a view, not a copy."""

import json

import numpy as np
import pytest

import stewart_designer as sd
from conftest import GENERAL, SOS, cli_json, run_cli

POSE = [-0.01, 0.005, 0.27, 0.02, -0.01, 0.03]
REACHABLE_GENERAL = [0.0, 0.0, 0.34, 0.0, 0.0, 0.0]  # its home pose has two legs too long


def pose_text(pose):
    return ",".join(repr(v) for v in pose)


@pytest.mark.parametrize("pose", [None, POSE])
def test_analyze_and_size_equal_the_cli(design_path, pose):
    d = sd.Design.load(design_path)
    extra = [] if pose is None else [f"--pose={pose_text(pose)}"]
    for name, fn in (("analyze", sd.analyze), ("size", sd.size)):
        status, out, _ = run_cli(name, design_path, *extra, "--json", check=False)
        assert status in (0, 3)
        assert fn(d, pose=pose).json == json.loads(out), name


def test_analyze_arrays(design_path):
    a = sd.analyze(sd.Design.load(design_path))
    assert a.jacobian.shape == (6, 6) and a.jacobian.dtype == np.float64
    assert a.leg_vectors.shape == (6, 3)
    assert a.leg_lengths.shape == (6,)
    assert isinstance(a.reachable, bool)
    assert a["jacobian"] == a.jacobian.tolist()


@pytest.mark.parametrize(
    "x,y,metric,pose",
    [
        (("x", -0.05, 0.05, 7), ("rz", -0.2, 0.2, 5), "inverse_condition_number_2", None),
        (("base_radius", 0.2, 0.4, 4), ("z", 0.2, 0.3, 3), "det_weighted_jacobian", None),
        (("x", -0.3, 0.3, 9), ("y", -0.3, 0.3, 8), "actuator_force_box", POSE),
    ],
)
def test_map_equals_the_cli(design_path, x, y, metric, pose):
    if design_path == GENERAL and x[0] == "base_radius":
        with pytest.raises(sd.DesignError) as e:
            sd.map(sd.Design.load(design_path), x=x, y=y, metric=metric)
        assert e.value.problems[0].path == "base_radius"
        return
    axis = lambda a: ":".join(map(str, a))
    extra = [] if pose is None else [f"--pose={pose_text(pose)}"]
    cli = cli_json("map", design_path, "--x", axis(x), "--y", axis(y), "--metric", metric, *extra)
    m = sd.map(sd.Design.load(design_path), x=x, y=y, metric=metric, pose=pose, threads=2)
    assert m.to_json() == cli
    assert m.values.shape == (y[3], x[3]) and m.values.dtype == np.float64
    assert m.reasons.shape == (y[3], x[3]) and m.reasons.dtype == np.uint8
    assert m.reason_masks.dtype == np.uint8
    assert m.x.values.shape == (x[3],)
    names = m.reason_names
    assert all(int(c) in names for c in np.unique(m.reasons))
    assert (m.reasons == 0).sum() == m.reachable_cells


def test_map_values_are_a_view_of_the_core_buffer():
    m = sd.map(sd.Design.load(SOS), x=("x", -0.05, 0.05, 64), y=("y", -0.05, 0.05, 32))
    v = m.values
    assert not v.flags.owndata
    assert type(v.base).__name__ == "_MapGrid"  # the core's grid, not a NumPy copy
    assert v.base is m.reason_masks.base
    assert v.flags.c_contiguous and not v.flags.writeable
    assert m.reasons.flags.owndata  # the primary codes are computed from the masks


@pytest.mark.parametrize("kind", ["position", "orientation"])
def test_workspace_equals_the_cli(design_path, kind):
    args = ["workspace", design_path, "--kind", kind, "--max-samples", 16384, "--threads", 1]
    d = sd.Design.load(design_path)
    status, out, err = run_cli(*args, "--json", check=False)
    if status != 0:  # the general design's home pose is not reachable: the same refusal
        with pytest.raises(sd.DesignError) as e:
            sd.workspace(d, kind=kind, max_samples=16384, threads=1)
        p = e.value.problems[0]
        assert err.strip() == f"{design_path}: --{p.path}: {p.message}"
        pose = REACHABLE_GENERAL
        args += ["--pose", pose_text(pose)]
        assert sd.analyze(d, pose=pose).reachable
    else:
        pose = None
    py = sd.workspace(d, kind=kind, pose=pose, max_samples=16384, threads=1)
    assert py.json == cli_json(*args)
    assert py.volume > 0


def test_dexterity_equals_the_cli(design_path):
    region = [0.01, 0.01, 0.01, 0.05, 0.05, 0.05]
    pose = REACHABLE_GENERAL if design_path == GENERAL else POSE
    for kappa, over in (("frobenius", "region"), ("2", "workspace")):
        cli = cli_json("dexterity", design_path, "--region", pose_text(region), "--kappa", kappa,
                       "--gci-over", over, "--max-samples", 4096, "--pose", pose_text(pose))
        py = sd.dexterity(sd.Design.load(design_path), region, pose=pose, kappa=kappa, gci_over=over,
                          max_samples=4096)
        assert py.json == cli


def test_fk_tracking_and_all_equal_the_cli(design_path):
    d = sd.Design.load(design_path)
    lengths = sd.analyze(d, pose=POSE).leg_lengths.tolist()
    text = pose_text(lengths)
    assert sd.fk(d, lengths).json == cli_json("fk", design_path, "--lengths", text)
    guess = [0, 0, 0.25, 0, 0, 0]
    assert sd.fk(d, lengths, guess=guess).json == cli_json("fk", design_path, "--lengths", text, "--guess",
                                                           pose_text(guess))
    every = sd.fk(d, lengths, all=True)
    assert every.json == cli_json("fk", design_path, "--lengths", text, "--all")
    assert len(every.solutions) >= 1


def test_modes_equal_the_cli(design_path):
    m = sd.modes(sd.Design.load(design_path))
    assert m.json == cli_json("modes", design_path)
    assert m.frequencies.shape == (6,) and m.mode_shapes.shape == (6, 6)


def test_dynamics_equal_the_cli():
    d = sd.Design.load(SOS)
    for kind in ("reference", "compliance"):
        r = sd.response(d, kind=kind, points=40)
        assert r.json == cli_json("response", SOS, "--kind", kind, "--points", 40)
        assert r.magnitude.shape == (40, 6) and r.full_magnitude.shape == (40, 6, 6)
    s = sd.simulate(d, "step:z:10e-6:0.001", duration=0.02)
    assert s.json == cli_json("simulate", SOS, "--reference", "step:z:10e-6:0.001", "--duration", 0.02)
    assert s.time.shape == (201,) and s.pose.shape == (201, 6) and s.saturated.dtype == bool
    assert sd.tune(d).json == cli_json("tune", SOS)


def test_dynamics_refused_like_the_cli():
    """The general test design's gains make an unstable loop: the same problem as the CLI's stderr."""
    d = sd.Design.load(GENERAL)
    for fn, args in ((sd.response, ["response", GENERAL]),
                     (sd.simulate, ["simulate", GENERAL, "--reference", "step:z:10e-6:0.001"])):
        status, _, err = run_cli(*args, "--json", check=False)
        assert status == 3
        with pytest.raises(sd.DesignError) as e:
            fn(d) if fn is sd.response else fn(d, "step:z:10e-6:0.001")
        p = e.value.problems[0]
        assert err.strip() == f"{GENERAL}: --{p.path}: {p.message}"


@pytest.mark.parametrize(
    "vary,objectives,constraints",
    [
        (["base_radius", "platform_half_angle"], ["det_weighted_jacobian"], []),
        ([("base_radius", 0.2, 0.4), "home_height"], ["det_weighted_jacobian", ("actuator_force_box", 2.0)],
         ["travel", "lowest_mode"]),  # infeasible: the JSON says which constraint
    ],
)
def test_optimize_equals_the_cli(vary, objectives, constraints):
    def spell(items, sep):
        return ",".join(i if isinstance(i, str) else sep.join([i[0]] + [repr(v) for v in i[1:]]) for i in items)

    args = ["optimize", SOS, "--vary", spell(vary, ":"), "--objective", spell(objectives, "*"), "--budget", 0,
            "--evaluations", 300]
    if constraints:
        args += ["--constraint", spell(constraints, ":")]
    status, out, _ = run_cli(*args, "--json", check=False)
    cli = json.loads(out)
    assert cli.pop("written") is None
    d = sd.Design.load(SOS)
    r = sd.optimize(d, vary, objectives, constraints, budget=0, evaluations=300)
    assert r.json == cli
    assert (status == 0) == r.feasible
    for v in r.variables:
        assert r.design[v["name"]] == v["final"]
    assert d["base_radius"] == 0.3  # the start is unchanged


def test_optimize_refuses_like_the_cli():
    with pytest.raises(sd.DesignError) as e:
        sd.optimize(sd.Design.load(SOS), ["base_radus"], ["det_weighted_jacobian"])
    assert e.value.problems[0].path == "vary"
    with pytest.raises(sd.DesignError) as e:
        sd.optimize(sd.Design.load(SOS), ["base_radius"], ["kappa"])
    assert e.value.problems[0].path == "objective"


def test_choose_equals_the_cli(design_path):
    d = sd.Design.load(design_path)
    cli = cli_json("choose", design_path, "--kind", "actuators")
    r = sd.choose(d, kind="actuators")
    assert r.json == cli
    assert r.entries and all(e["kind"] == "actuators" for e in r["entries"])
    entry = r["entries"][0]["id"]
    chosen = sd.choose(d, kind="actuators", choose=entry)
    assert chosen.json == cli_json("choose", design_path, "--kind", "actuators", "--choose", entry)
    assert chosen.chosen == entry and chosen.changes
    with pytest.raises(sd.DesignError) as e:
        sd.choose(d, choose="no-such-entry")
    assert e.value.problems[0].path == "choose"
