#!/usr/bin/env bash
# Installs the cirrt build tree into a scratch prefix, then configures, builds and runs tests/consumer
# against it, with the C++ example of README.md. Arguments: build directory of cirrt, scratch directory.
set -euo pipefail
build="$1"
scratch="$2"
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
mkdir -p "$scratch"
/usr/bin/python3 "$here/extract_readme_example.py" "$here/../../README.md" "$scratch/readme_example.cpp"
cmake -S "$here" -B "$scratch/build" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
    -DCIRRT_README_EXAMPLE="$scratch/readme_example.cpp" >/dev/null
cmake --build "$scratch/build" >/dev/null
export LD_LIBRARY_PATH="$scratch/prefix/lib:${LD_LIBRARY_PATH:-}"
"$scratch/build/consumer"
"$scratch/build/readme_example"
echo "README example compiled and ran"
