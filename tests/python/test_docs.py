"""The tour of docs/python.md: every ```python block, in order, in one namespace (as a newcomer pastes it)."""

import os
import re

from conftest import SOURCE


def test_the_tour_runs(tmp_path, monkeypatch):
    text = (SOURCE / "docs/python.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert len(blocks) >= 5
    os.symlink(SOURCE / "resources", tmp_path / "resources")
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in blocks:
        if "Client(" in block and "sweep(design" in block and "tcp://" in block:
            continue  # needs a cluster
        exec(compile(block, "docs/python.md", "exec"), namespace)
    assert (tmp_path / "kappa.png").stat().st_size > 1000
    assert (tmp_path / "step.png").stat().st_size > 1000
    df = namespace["df"]
    assert len(df) == 21 * 11 and (df.status == "ok").any()
    t = namespace["table1"]
    assert abs(t["net force (peak) [N]"] - 986.96) < 0.01  # 100 π² N, Table 1's "1 kN"
    assert abs(t["torque / force [m]"] - 0.15) < 1e-12
