"""Shared fixtures: tween_cli (TWEEN_CLI, set by scripts/test.sh), the bundled
cube, the test's own mesh writers (tests/cli/meshfiles.py, independent of
posetween)."""
import os
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "cli"))
DATA = os.path.join(ROOT, "examples", "data")


@pytest.fixture(scope="session")
def tween_cli():
    exe = os.environ.get("TWEEN_CLI") or shutil.which("tween_cli")
    if not exe:
        pytest.fail("set TWEEN_CLI to tween_cli's path (scripts/test.sh does)")
    return exe


@pytest.fixture
def cube():
    return os.path.join(DATA, "cube_start.obj"), os.path.join(DATA, "cube_end.obj")


def run_cli(exe, *args):
    p = subprocess.run([exe, *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr
