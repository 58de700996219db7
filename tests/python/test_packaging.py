"""What the installed package keeps from its build: the OMPL it was compiled against is the one it loads (and the
command-line tools' too), and cirrt.plot without matplotlib says which extra to install."""
import os
import pathlib
import subprocess
import sys

import cirrt
from conftest import _build_tool


def _mapped_libompl():
    """The real paths of the libompl files mapped into this process (/proc/self/maps)."""
    paths = set()
    with open("/proc/self/maps", encoding="utf-8") as maps:
        for line in maps:
            fields = line.split()
            if len(fields) >= 6 and os.path.basename(fields[5]).startswith("libompl.so"):
                paths.add(os.path.realpath(fields[5]))
    return paths


def _linked_libompl(binary):
    """The real path of the libompl a program loads (ldd)."""
    out = subprocess.run(["ldd", str(binary)], capture_output=True, text=True, check=True).stdout
    found = [line.split("=>")[1].split()[0] for line in out.splitlines() if "libompl.so" in line and "=>" in line]
    assert len(found) == 1, out
    return os.path.realpath(found[0])


def test_the_module_loads_the_ompl_it_was_compiled_against():
    cirrt.Problem  # (the module is loaded: its libompl is mapped)
    mapped = _mapped_libompl()
    assert len(mapped) == 1, f"more than one libompl in this process: {sorted(mapped)}"
    (path,) = mapped
    # libompl.so.<version>: the file's own version is the one of the headers the module was compiled with
    assert pathlib.Path(path).name == f"libompl.so.{cirrt.OMPL_VERSION}", (path, cirrt.OMPL_VERSION)


def test_the_tools_load_the_same_ompl_as_the_module():
    assert _linked_libompl(_build_tool(None, "cirrt_plan")) in _mapped_libompl()


def test_plot_without_matplotlib_names_the_extra():
    # a Python where matplotlib cannot be imported (None in sys.modules), as in a plain venv without the extra
    code = ("import sys; sys.modules['matplotlib'] = None\n"
            "import cirrt\n"
            "try:\n"
            "    cirrt.plot({})\n"
            "except ImportError as e:\n"
            "    print('ImportError:', e.name, e)\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert "ImportError: matplotlib cirrt.plot needs matplotlib" in run.stdout
    assert "pip install 'cirrt[plot]'" in run.stdout
