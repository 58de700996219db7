#!/usr/bin/env bash
# Installs the cirrt build tree into a scratch prefix, then configures, builds and runs tests/consumer
# against it, with the C++ example of README.md. The consumer must find the OMPL cirrt was built with (its
# configure output names ompl_DIR and ompl_VERSION) and load the same libompl as the build's libcirrt.
# Arguments: build directory of cirrt, scratch directory, the build's ompl_DIR and ompl_VERSION.
set -euo pipefail
build="$1"
scratch="$2"
ompl_dir="$3"
ompl_version="$4"
fail() { echo "FAIL: $*" >&2; exit 1; }
here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
mkdir -p "$scratch"
/usr/bin/python3 "$here/extract_readme_example.py" "$here/../../README.md" "$scratch/readme_example.cpp"
cmake -S "$here" -B "$scratch/build" -G Ninja -DCMAKE_PREFIX_PATH="$scratch/prefix" \
    -DCIRRT_README_EXAMPLE="$scratch/readme_example.cpp" >"$scratch/configure.out" 2>&1 \
    || { cat "$scratch/configure.out"; fail "the consumer project does not configure"; }
found=$(grep -o 'cirrt consumer: ompl_DIR=.*' "$scratch/configure.out") || fail "no ompl line in the configure output"
[ "$found" = "cirrt consumer: ompl_DIR=$ompl_dir ompl_VERSION=$ompl_version" ] \
    || fail "the consumer found another OMPL: '$found', the build used ompl_DIR=$ompl_dir ompl_VERSION=$ompl_version"
cmake --build "$scratch/build" >/dev/null
export LD_LIBRARY_PATH="$scratch/prefix/lib:${LD_LIBRARY_PATH:-}"
"$scratch/build/consumer"
"$scratch/build/readme_example"
# the libompl the consumer loads is the one the build's libcirrt loads
libompl() { ldd "$1" | awk '/libompl\.so/ {print $3}' | xargs -r readlink -f; }
ours=$(libompl "$scratch/build/consumer")
theirs=$(libompl "$(find "$build" -maxdepth 1 -name 'libcirrt.so*' | head -n 1)")
[ -n "$ours" ] && [ "$ours" = "$theirs" ] || fail "the consumer loads libompl '$ours', the build's libcirrt '$theirs'"
echo "consumer: OMPL $ompl_version from $ompl_dir, $ours"
echo "README example compiled and ran"
