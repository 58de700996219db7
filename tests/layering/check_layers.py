#!/usr/bin/env python3
"""The layering of cirrt's library, checked: a header or source of a layer includes only cirrt headers of its own
or of lower layers (CONTRIBUTING.md). Every folder of include/cirrt/ and src/ must be a layer, so a new folder is
placed in the order before it is used. Exit 0 when no file includes upwards, 1 with one line per violation.

    check_layers.py REPOSITORY      check the repository
    check_layers.py --self-test     check that an upward include in a scratch tree is found
"""
import pathlib
import re
import sys
import tempfile

# lowest first: a layer may include itself and the layers before it
LAYERS = ["primitive", "spaces", "collision", "planners", "io", "setup", "benchmark", "sim"]
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]cirrt/([A-Za-z_]+)/[^">]+[">]', re.M)
LOCAL = re.compile(r'^\s*#\s*include\s*"([^"/]+)"', re.M)
# a quoted include that climbs out of its folder would bypass the layers
CLIMB = re.compile(r'^\s*#\s*include\s*"([^"]*\.\.[^"]*)"', re.M)


def violations(root: pathlib.Path):
    found = []
    for top in (root / "include" / "cirrt", root / "src"):
        if not top.is_dir():
            found.append(f"{top}: missing")
            continue
        for path in sorted(p for p in top.iterdir() if p.is_file() and p.suffix in (".h", ".hpp", ".cpp")):
            found.append(f"{path}: outside every layer (put it in one of {', '.join(LAYERS)})")
        for folder in sorted(p for p in top.iterdir() if p.is_dir()):
            if folder.name not in LAYERS:
                found.append(f"{folder}: not a layer (tests/layering/check_layers.py lists {', '.join(LAYERS)})")
                continue
            rank = LAYERS.index(folder.name)
            for path in sorted(folder.rglob("*")):
                if path.suffix not in (".h", ".hpp", ".cpp"):
                    continue
                text = path.read_text(encoding="utf-8")
                for match in INCLUDE.finditer(text):
                    layer = match.group(1)
                    line = text.count("\n", 0, match.start()) + 1
                    if layer not in LAYERS:
                        found.append(f"{path}:{line}: includes cirrt/{layer}/, which is no layer")
                    elif LAYERS.index(layer) > rank:
                        found.append(f"{path}:{line}: {folder.name}/ includes the higher layer {layer}/: "
                                     f"{match.group(0).strip()}")
                for match in CLIMB.finditer(text):
                    line = text.count("\n", 0, match.start()) + 1
                    found.append(f"{path}:{line}: includes \"{match.group(1)}\" by a relative path out of its folder")
                # a private header must sit in the including file's own folder
                for match in LOCAL.finditer(text):
                    if not (path.parent / match.group(1)).is_file():
                        line = text.count("\n", 0, match.start()) + 1
                        found.append(f"{path}:{line}: includes \"{match.group(1)}\", not in {path.parent}")
    return found


def self_test():
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        for layer in ("primitive", "planners"):
            (root / "include" / "cirrt" / layer).mkdir(parents=True)
            (root / "src" / layer).mkdir(parents=True)
        (root / "include/cirrt/planners/P.h").write_text('#include "cirrt/primitive/Q.h"\n')
        assert violations(root) == [], violations(root)
        (root / "src/primitive/Q.cpp").write_text('#include "cirrt/primitive/Q.h"\n#include "cirrt/planners/P.h"\n')
        found = violations(root)
        assert len(found) == 1 and "higher layer planners/" in found[0] and "Q.cpp:2" in found[0], found
        (root / "src/primitive/Q.cpp").write_text('#include "../planners/P.h"\n')
        found = violations(root)
        assert len(found) == 1 and "relative path" in found[0], found
        (root / "src/primitive/Q.cpp").write_text('#include "cirrt/primitive/Q.h"\n')
        (root / "src/Loose.cpp").write_text("\n")
        assert any("outside every layer" in v for v in violations(root)), violations(root)
        (root / "src/Loose.cpp").unlink()
        (root / "src/tools").mkdir()
        assert any("not a layer" in v for v in violations(root)), violations(root)
    print("self-test: an upward include, a relative climb, a loose file and an unknown folder are found")


def main():
    if sys.argv[1:] == ["--self-test"]:
        self_test()
        return 0
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    found = violations(pathlib.Path(sys.argv[1]))
    for v in found:
        print(v)
    if not found:
        print("layers: no upward include (" + " < ".join(f"{l}/" for l in LAYERS) + ")")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
