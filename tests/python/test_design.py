"""Design: files in and out, parameters by the table's names, and the errors (DesignError.problems are the
(path, message) pairs stewart-cli prints)."""

import copy
import json
import pickle

import pytest

import stewart_designer as sd
from conftest import GENERAL, SOS, run_cli


def test_load_parameters_and_round_trip(tmp_path):
    d = sd.Design.load(SOS)
    assert d["base_radius"] == d["geometry.base_radius"] == 0.3
    assert d.kind == "symmetric" and "base_radius" in d
    d["base_radius"] = 0.31
    assert d["base_radius"] == 0.31
    out = tmp_path / "d.stewart.json"
    d.save(str(out))
    again = sd.Design.load(str(out))
    assert again["base_radius"] == 0.31
    # The CLI reads the saved file the same way.
    assert json.loads(run_cli("analyze", out, "--json")[1]) == sd.analyze(again).json
    assert sd.Design.from_json(d.to_json())["base_radius"] == 0.31
    assert pickle.loads(pickle.dumps(d))["base_radius"] == 0.31
    c = copy.deepcopy(d)
    c["base_radius"] = 0.29
    assert d["base_radius"] == 0.31


def test_every_parameter_reads_and_writes_back():
    d = sd.Design.load(GENERAL)
    for name in d.keys():
        value = d[name]
        if value is not None:
            d[name] = value
            assert d[name] == value, name


def test_unknown_keys_are_kept_on_save(tmp_path):
    doc = json.loads(open(SOS).read())
    doc["x_lab"] = {"bench": 7, "notes": ["a", "b"]}
    doc["payload"]["x_serial"] = "SN-1"
    d = sd.Design.from_json(json.dumps(doc))
    d["home_height"] = 0.26
    out = tmp_path / "kept.stewart.json"
    d.save(str(out))
    saved = json.loads(out.read_text())
    assert saved["x_lab"] == {"bench": 7, "notes": ["a", "b"]}
    assert saved["payload"]["x_serial"] == "SN-1"


def test_bad_name_names_the_nearest():
    d = sd.Design.load(SOS)
    with pytest.raises(sd.DesignError) as e:
        d["base_radus"] = 0.3
    assert [(p.path, p.message) for p in e.value.problems] == [
        ("base_radus", 'unknown parameter; did you mean "base_radius"?')
    ]
    with pytest.raises(sd.DesignError) as e:
        d["home_hieght"]
    assert 'did you mean "home_height"?' in str(e.value)


def test_bad_value_as_the_cli_prints_it(tmp_path):
    doc = json.loads(open(SOS).read())
    doc["geometry"]["base_radius"] = -0.3
    bad = tmp_path / "bad.stewart.json"
    bad.write_text(json.dumps(doc))
    status, _, err = run_cli("analyze", bad, check=False)
    assert status == 3
    with pytest.raises(sd.DesignError) as e:
        sd.Design.load(str(bad))
    assert [str(p) for p in e.value.problems] == err.strip().splitlines()
    # Setting the same value names the same path and message, and leaves the design unchanged.
    d = sd.Design.load(SOS)
    with pytest.raises(sd.DesignError) as e:
        d["base_radius"] = -0.3
    (p,) = e.value.problems
    assert (p.path, p.message) == ("geometry.base_radius", "must be > 0 m, got -0.3")
    assert f"{bad}: {p.path}: {p.message}" in err
    assert d["base_radius"] == 0.3
    with pytest.raises(sd.DesignError):
        d["base_radius"] = "wide"
    with pytest.raises(sd.DesignError):
        d["base_radius"] = float("nan")


def test_bad_files(tmp_path):
    with pytest.raises(sd.DesignError) as e:
        sd.Design.load(str(tmp_path / "missing.stewart.json"))
    assert "missing.stewart.json" in str(e.value)
    broken = tmp_path / "broken.stewart.json"
    broken.write_text('{"format": "stewart-designer/design",\n  "version": 1,,}')
    with pytest.raises(sd.DesignError) as e:
        sd.Design.load(str(broken))
    p = e.value.problems[0]
    assert p.line == 2 and p.column > 0
    status, _, err = run_cli("analyze", broken, check=False)
    assert err.strip().splitlines()[0] == str(p)
    with pytest.raises(sd.DesignError):
        sd.Design.from_json("[]")


def test_bad_options_name_the_option():
    d = sd.Design.load(SOS)
    cases = [
        (lambda: sd.analyze(d, pose=[0, 0, 0.26]), "pose"),
        (lambda: sd.map(d, x=("x", 0, 1, 0), y=("y", 0, 1, 2)), "x"),
        (lambda: sd.map(d, x=("x", 0, 1, 2), y=("y", 0, 1, 2), metric="kappa"), "metric"),
        (lambda: sd.workspace(d, kind="volume"), "kind"),
        (lambda: sd.map(d, x=("x", 0, 1, 2), y=("y", 0, 1, 2), threads=-1), "threads"),
        (lambda: sd.fk(d, [0.3] * 5), "lengths"),
        (lambda: sd.response(d, points=1), "points"),
    ]
    for call, path in cases:
        with pytest.raises(sd.DesignError) as e:
            call()
        assert e.value.problems[0].path == path, e.value


def test_help_documents_units_and_ranges():
    doc = sd.Design.__doc__
    assert "base_radius [m], > 0:" in doc
    rows = {r["name"]: r for r in sd.parameter_table()}
    assert rows["base_radius"]["unit"] == "m" and rows["base_radius"]["json_path"] == "geometry.base_radius"
    for name, row in rows.items():
        assert name in doc
    assert "[m, rad]" in sd.analyze.__doc__ or "[m]" in sd.analyze.__doc__


def test_stubs_list_every_parameter():
    """The stubs' ParameterName is the parameter table (an IDE completes design["..."])."""
    import pathlib
    import re

    stub = (pathlib.Path(sd.__file__).parent / "__init__.pyi").read_text()
    names = re.search(r"ParameterName = Literal\[(.*?)\]", stub, re.S).group(1)
    assert sorted(re.findall(r'"([^"]+)"', names)) == sorted(r["name"] for r in sd.parameter_table())
    for fn in sd.__all__:
        assert re.search(rf"\b{fn}\b", stub), fn
