#!/usr/bin/env bash
# Installs the Debian packages cirrt needs to build, test and draw its demos.
# Idempotent: packages already installed are left alone, and `apt-get update` runs only when
# something is missing. Works as root, or as a normal user with sudo.
set -euo pipefail

packages=(
    # toolchain
    g++ make cmake ninja-build pkg-config
    # libraries
    libompl-dev libeigen3-dev libboost-dev
    # OMPL 1.5.2's CMake config links these but its package does not depend on them
    libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
    # worlds: geometry back end, world files, convex hulls
    libfcl-dev liboctomap-dev libyaml-dev libqhull-dev
    # trajectory files (JSON) and problem files (INI); zlib: the CRC-32 of the world files plan files name
    nlohmann-json3-dev libboost-program-options-dev zlib1g-dev
    # executing plans in a physics engine (the cirrt::sim library, MuJoCo 2.2.2)
    libmujoco-dev
    # tests and micro benchmarks
    libgtest-dev libbenchmark-dev
    # benchmarks: ompl_benchmark_statistics (OMPL's log -> Planner Arena database); a virtual environment for
    # Planner Arena itself (from PyPI)
    ompl-demos python3-venv
    # plots (Debian's /usr/bin/python3 with matplotlib)
    python3 python3-matplotlib
    # the Python package (pip install .: the headers to build its module; NumPy, which it returns arrays of);
    # scikit-build-core, nanobind and pytest come from PyPI into build/venv
    python3-dev python3-numpy
    # integration tests (tests/integration): a one-node Slurm cluster for the documented array job, and headless
    # Chromium to load Planner Arena's page
    munge slurmctld slurmd slurm-client chromium
    # flight videos (cirrt_simulate --video): MuJoCo's renderer in an EGL context without a display, Mesa's
    # software renderer, and the encoder
    libegl-dev libegl-mesa0 libgl1-mesa-dri ffmpeg
    # CMake's FindOpenGL (find_package(OpenGL COMPONENTS EGL)) requires GLVND's libOpenGL.so, and its OpenGL::EGL
    # links it; libegl-dev does not pull it in (without it a fresh machine's configure stops: "Could NOT find
    # OpenGL (missing: OPENGL_opengl_LIBRARY)"; tests/install/check_install_deps.py finds such a package)
    libopengl-dev
    # the viewer's three.js, downloaded from registry.npmjs.org at configure, and pip's packages from PyPI come
    # over HTTPS: the certificate authorities (only python3-venv's pip wheel pulls them in)
    ca-certificates
    # the reference optimiser (scripts/reference_optimizer.py, truth for tests and studies, never linked): its
    # world files; CasADi with IPOPT and pytest come from PyPI into build/refopt (scripts/refopt-venv.sh)
    python3-yaml
)

missing=()
for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
    as_root=()
elif command -v sudo >/dev/null 2>&1; then
    as_root=(sudo)
else
    echo "install-deps: missing packages (${missing[*]}) and neither root nor sudo is available" >&2
    exit 1
fi

echo "install-deps: installing ${missing[*]}" >&2
"${as_root[@]}" apt-get update -q
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
