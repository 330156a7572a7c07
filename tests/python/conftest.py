"""Shared fixtures of the Python tests: the CLI as the oracle (its --json), the shipped and a general design.

Run by ctest (tests/python/CMakeLists.txt sets PYTHONPATH=build/<preset>/python, STEWART_CLI and
STEWART_SOURCE_DIR), or by hand:
    PYTHONPATH=build/release/python STEWART_CLI=build/release/app/stewart-cli python3 -m pytest tests/python
"""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("STEWART_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("STEWART_CLI", str(SOURCE / "build/release/app/stewart-cli"))
SOS = str(SOURCE / "resources/designs/tabletop-sos.stewart.json")
GENERAL = str(SOURCE / "tests/data/designs/general.stewart.json")


def run_cli(*args, check=True):
    """stewart-cli ARGS: (exit status, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"stewart-cli {' '.join(map(str, args))}: {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """The parsed output of `stewart-cli ARGS --json` (exit 0 required)."""
    return json.loads(run_cli(*args, "--json")[1])


@pytest.fixture(params=[SOS, GENERAL], ids=["sos", "general"])
def design_path(request):
    return request.param
