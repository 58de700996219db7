#!/usr/bin/env bash
# Installs the cirrt build tree into a scratch prefix and runs the installed tools from there, with no
# LD_LIBRARY_PATH: cirrt_plan must find the installed libcirrt through its run path ($ORIGIN/../lib) and the
# installed plot script, and write every file it is asked for. Arguments: build directory, scratch directory,
# benchmark_configs directory.
set -euo pipefail
build="$1"
scratch="$2"
configs="$3"
rm -rf "$scratch"
mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
unset LD_LIBRARY_PATH
bin="$scratch/prefix/bin"
fail() { echo "FAIL: $*" >&2; exit 1; }

# the library the installed binary loads is the installed one
for tool in cirrt_plan cirrt_benchmark; do
    lib=$(ldd "$bin/$tool" | awk '/libcirrt\.so/ {print $3}')
    [ -n "$lib" ] || fail "$tool: ldd finds no libcirrt: $(ldd "$bin/$tool" | grep cirrt)"
    case "$(readlink -f "$lib")" in
        "$(readlink -f "$scratch/prefix")"/*) ;;
        *) fail "$tool loads $lib, not the installed library under $scratch/prefix" ;;
    esac
done

# the installed tools run: a plan of the tunnel with every output, and the benchmark tool's help
status=0
"$bin/cirrt_plan" "$configs/tunnel.cfg" --iterations 1500 --time 60 --seed 1 --json "$scratch/tunnel.json" \
    --csv "$scratch/tunnel.csv" --plot "$scratch/tunnel.png" >"$scratch/plan.out" 2>&1 || status=$?
cat "$scratch/plan.out"
[ "$status" -eq 0 ] || fail "installed cirrt_plan exited with $status"
grep -q '^tunnel: solved planner=CIRRTstar' "$scratch/plan.out" || fail "cirrt_plan did not report a solution"
/usr/bin/python3 - "$scratch" <<'PY'
import csv, json, sys
d = sys.argv[1]
plan = json.load(open(f"{d}/tunnel.json"))
assert plan["format"].startswith("cirrt."), plan.get("format")
rows = list(csv.reader(open(f"{d}/tunnel.csv")))
assert len(rows) > 10 and rows[0][0] == "t", rows[:1]
assert open(f"{d}/tunnel.png", "rb").read(8) == b"\x89PNG\r\n\x1a\n", "tunnel.png is no PNG"
PY
"$bin/cirrt_benchmark" --help >/dev/null || fail "installed cirrt_benchmark --help exited with $?"
echo "installed tools ran from $scratch/prefix"
