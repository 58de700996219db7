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


def _build_tool(relative, name):
    """A program of the C++ build (CIRRT_TOOLS is <build>/tools): its path; a failure when CIRRT_TOOLS is set (make
    python-test) and it is missing, else a skip."""
    tools = pathlib.Path(os.environ.get("CIRRT_TOOLS", REPO / "build" / "release" / "tools"))
    tool = tools.parent / relative / name if relative else tools / name
    if not tool.exists():
        if "CIRRT_TOOLS" in os.environ:  # make python-test sets it: the comparison must run
            pytest.fail(f"{tool} does not exist (CIRRT_TOOLS={os.environ['CIRRT_TOOLS']})")
        pytest.skip(f"{tool} is not built (make build, or set CIRRT_TOOLS)")
    return tool


@pytest.fixture(scope="session")
def first_contact_reference():
    """Runs the C++ detector on a world and primitives: a list of result lines (tests/python/first_contact_reference)."""
    tool = _build_tool("tests", "cirrt_first_contact_reference")

    def run(world, radius, tolerance, primitives):
        text = "\n".join(" ".join(repr(float(x)) for x in p) for p in primitives) + "\n"
        done = subprocess.run([str(tool), str(world), repr(radius), repr(tolerance)], input=text, capture_output=True,
                              text=True, timeout=600, check=True)
        return done.stdout.splitlines()

    return run


@pytest.fixture(scope="session")
def cirrt_plan():
    """Runs the command-line cirrt_plan with the given arguments; returns the CompletedProcess."""
    tool = _build_tool(None, "cirrt_plan")

    def run(*args):
        return subprocess.run([str(tool), *map(str, args)], capture_output=True, text=True, timeout=600)

    return run


def pytest_report_header(config):
    import cirrt

    return f"cirrt from {pathlib.Path(cirrt.__file__).parent}"
