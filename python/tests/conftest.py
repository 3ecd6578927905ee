"""Shared helpers of the tests: the repository's data, the installed
headers, and a subprocess runner of Python with a chosen environment."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPOSITORY = Path(__file__).resolve().parents[2]
CASES = REPOSITORY / "data" / "cases"
ELEMENT_TESTS = REPOSITORY / "data" / "element_tests"


def include_dir() -> Path:
    """The include directory of the installed libraries: MMALE_PREFIX/include,
    else pkg-config's includedir of vof, else /usr/include."""
    prefix = os.environ.get("MMALE_PREFIX")
    if prefix:
        return Path(prefix) / "include"
    if shutil.which("pkg-config"):
        result = subprocess.run(["pkg-config", "--variable=includedir", "vof"], capture_output=True, text=True)
        if result.returncode == 0 and result.stdout.strip():
            return Path(result.stdout.strip())
    return Path("/usr/include")


@pytest.fixture
def installed_header():
    """installed_header("vof/vof.h") -> the header's text; fails if the
    header is not installed (the headers are part of every install)."""
    def read(name: str) -> str:
        path = include_dir() / name
        assert path.is_file(), f"installed header {path} not found (set MMALE_PREFIX)"
        return path.read_text()
    return read


def run_python(code: str, **environment: str | None) -> subprocess.CompletedProcess:
    """Runs `code` in a fresh interpreter (a library is loaded once per
    process, at import) with the environment changed: a value of None
    removes the variable."""
    env = dict(os.environ)
    for name, value in environment.items():
        if value is None:
            env.pop(name, None)
        else:
            env[name] = value
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
