"""Shared fixtures of the Python package's tests: the repository's problem files and the C++ tools to compare
with (CIRRT_TOOLS, default build/release/tools: make test builds them before it runs pytest)."""
import os
import pathlib
import subprocess

import pytest

REPO = pathlib.Path(__file__).resolve().parents[2]
CONFIGS = REPO / "benchmark_configs"


@pytest.fixture(scope="session")
def configs():
    return CONFIGS


@pytest.fixture(scope="session")
def cirrt_plan():
    """Runs the command-line cirrt_plan with the given arguments; returns the CompletedProcess."""
    tool = pathlib.Path(os.environ.get("CIRRT_TOOLS", REPO / "build" / "release" / "tools")) / "cirrt_plan"
    if not tool.exists():
        if "CIRRT_TOOLS" in os.environ:  # make python-test sets it: the comparison must run
            pytest.fail(f"{tool} does not exist (CIRRT_TOOLS={os.environ['CIRRT_TOOLS']})")
        pytest.skip(f"{tool} is not built (make build, or set CIRRT_TOOLS)")

    def run(*args):
        return subprocess.run([str(tool), *map(str, args)], capture_output=True, text=True, timeout=600)

    return run


def pytest_report_header(config):
    import cirrt

    return f"cirrt from {pathlib.Path(cirrt.__file__).parent}"
