#!/usr/bin/env bash
# Installs the cirrt build tree into a scratch prefix and runs the installed tools from there, with no
# LD_LIBRARY_PATH: cirrt_plan (and cirrt_simulate) must find the installed libraries through their run path
# ($ORIGIN/../lib) and the installed plot scripts, and write every file they are asked for. Arguments: build directory, scratch directory,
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

# the installed tools run: a plan of the tunnel with every output, and the benchmark tool's help; the viewer's page
# from the installed viewer files (share/cirrt/viewer/, marked here: the build tree's would not carry the mark)
viewer="$scratch/prefix/share/cirrt/viewer"
if [ -d "$build/viewer" ]; then  # (a build with the viewer: CIRRT_VIEWER)
    for f in viewer.html viewer.js three.module.min.js OrbitControls.js THREEJS-LICENSE; do
        [ -s "$viewer/$f" ] || fail "the viewer's $f is not installed in $viewer"
    done
    echo '<!-- installed viewer -->' >>"$viewer/viewer.html"
    html=(--html "$scratch/tunnel.html")
else
    html=()
fi
status=0
"$bin/cirrt_plan" "$configs/tunnel.cfg" --iterations 1500 --time 60 --seed 1 --json "$scratch/tunnel.json" \
    --csv "$scratch/tunnel.csv" --plot "$scratch/tunnel.png" "${html[@]}" >"$scratch/plan.out" 2>&1 || status=$?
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
if [ ${#html[@]} -gt 0 ]; then
    grep -q '<!-- installed viewer -->' "$scratch/tunnel.html" || fail "tunnel.html is not made of the installed viewer"
    grep -q 'id="cirrt-scene">{' "$scratch/tunnel.html" || fail "tunnel.html holds no scene"
fi
"$bin/cirrt_benchmark" --help >/dev/null || fail "installed cirrt_benchmark --help exited with $?"

# cirrt_simulate, when cirrt::sim was built: the plan flown, its picture by the installed plot_simulation.py
if [ -x "$bin/cirrt_simulate" ]; then
    lib=$(ldd "$bin/cirrt_simulate" | awk '/libcirrt_sim\.so/ {print $3}')
    case "$(readlink -f "${lib:-none}")" in
        "$(readlink -f "$scratch/prefix")"/*) ;;
        *) fail "cirrt_simulate loads '${lib}', not the installed libcirrt_sim under $scratch/prefix" ;;
    esac
    [ -f "$scratch/prefix/share/cirrt/plot_simulation.py" ] || fail "plot_simulation.py is not installed"
    "$bin/cirrt_simulate" "$configs/tunnel.cfg" "$scratch/tunnel.json" --plot "$scratch/sim.png" --quiet \
        >"$scratch/sim.out" 2>&1 || { cat "$scratch/sim.out"; fail "installed cirrt_simulate exited with $?"; }
    grep -q 'runs=1 success=1' "$scratch/sim.out" || fail "cirrt_simulate: $(cat "$scratch/sim.out")"
    [ "$(head -c 8 "$scratch/sim.png" | od -An -tx1 | tr -d ' ')" = "89504e470d0a1a0a" ] || fail "sim.png is no PNG"
fi
echo "installed tools ran from $scratch/prefix"
