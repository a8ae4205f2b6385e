"""Shared fixtures of the Python tests (python/README.md).

Run from the top of a build:

    PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/python

TENON_CLI names the command to compare with (default build/src/tenon).
"""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def cli_path():
    return pathlib.Path(os.environ.get("TENON_CLI", ROOT / "build" / "src" / "tenon"))


@pytest.fixture(scope="session")
def cli():
    path = cli_path()
    if not path.exists():
        pytest.fail(f"{path} not built (set TENON_CLI)")

    def run(*args, check_json=True):
        p = subprocess.run([str(path), *map(str, args)], stdin=subprocess.DEVNULL, capture_output=True, text=True,
                           timeout=300)
        return p.returncode, (json.loads(p.stdout) if check_json and p.stdout.strip() else p.stdout), p.stderr

    return run


@pytest.fixture(scope="session")
def examples():
    return EXAMPLES
