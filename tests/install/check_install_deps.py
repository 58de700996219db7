#!/usr/bin/env python3
"""Every Debian package whose files a configured build tree uses is installed by scripts/install-deps.sh: listed in
its packages=(...) array, or reached from a listed package through Depends/Pre-Depends (what
`apt-get install --no-install-recommends` brings along), or Essential (on every Debian system). A package that
only this machine happens to have (libopengl-dev for FindOpenGL, say) makes a fresh machine's build fail; this
check finds it here.

The files the build used, from /usr (and the merged-/usr aliases /lib, /bin, /sbin; not /usr/local, /opt or the
trees of the project, which no Debian package installs):
  - the headers its objects included (ninja's deps log, BUILD/.ninja_deps, read directly: `ninja -t deps` would
    write the log while another ninja builds there, and truncates it when it reads a half-written record),
  - the libraries, compilers and tools in its commands, and every CMake file configure read (BUILD/build.ninja's
    commands and its RERUN_CMAKE dependencies; CMakeFiles/Makefile.cmake and the link.txt files of a Makefile tree),
  - the tests' commands (CTestTestfile.cmake), and the REQUIRED_VARS of every find_package_handle_standard_args
    (CMakeCache.txt's FIND_PACKAGE_MESSAGE_DETAILS_<Package>: FindOpenGL's libOpenGL.so, libEGL.so and include
    directory).
The other files in CMakeCache.txt (a *_LIBRARY found but neither linked nor required, as FindOpenGL's GLU) are
listed when unreached, and checked with --all-found. A batched `dpkg-query -S` names the package of each file and
of a symbolic link's target (of /usr/bin/c++, which belongs to the alternatives and no package, the target's
only); `dpkg-query -W` gives the installed packages' dependencies.

Exit 0 when every file's package is reached, 1 with one line per file that is not (the file, its package, where
the build used it), 2 on bad usage, 77 without dpkg (not a Debian system: CTest skips).

    check_install_deps.py [-v] [--all-found] BUILD_DIR INSTALL_DEPS_SH
        check a configured (and best built: its headers come from ninja's deps log) build tree against the script;
        -v prints every package with the chain that reaches it
    check_install_deps.py --self-test BUILD_DIR INSTALL_DEPS_SH
        the parsers on fixed inputs, then the check on the tree: passes with the script, fails naming the package
        that a copy of the script without one of its needed packages (libopengl-dev when it can) no longer reaches
"""
import collections
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

SKIP = 77
# where Debian's packages put files; /usr/local is the machine's own
SYSTEM_TOPS = ("usr", "lib", "lib32", "lib64", "libx32", "bin", "sbin")
# under merged /usr, /lib/x is /usr/lib/x, but dpkg knows each file by the one path its package ships
MERGED = ("lib", "lib32", "lib64", "libx32", "bin", "sbin")
PATH_IN_TEXT = re.compile(r"(?<![\w.~+-])/(?:usr|lib|lib32|lib64|libx32|bin|sbin)/[^\s;,:=\"'()\[\]<>{}$|*?]+")
GLOB = re.compile(r"[*?\[\\]")


def usage(message):
    print(f"check_install_deps: {message}\n", file=sys.stderr)
    print(__doc__, file=sys.stderr)
    return 2


# ---- install-deps.sh ----

def listed_packages(script_text):
    """The words of the script's packages=(...) array (comments dropped, a ')' in a comment is no end)."""
    start = re.search(r"^\s*packages\+?=\(", script_text, re.M)
    if not start:
        raise ValueError("no packages=( array")
    words = []
    rest = script_text[start.end():]
    for line in rest.splitlines():
        code = re.split(r"(?:^|\s)#", line, maxsplit=1)[0]
        for word in code.split():
            end = word.find(")")
            if end >= 0:
                word = word[:end]
            word = word.strip("'\"")
            if word:
                if not re.fullmatch(r"[a-z0-9][a-z0-9+.-]*(:[a-z0-9-]+)?", word):
                    raise ValueError(f"packages=( holds {word!r}, which is no package name")
                words.append(word.split(":")[0])
            if end >= 0:
                return words
    raise ValueError("packages=( is not closed")


def without_package(script_text, name):
    """The script with NAME taken out of its packages array (its comments kept)."""
    start = re.search(r"^\s*packages\+?=\(", script_text, re.M).end()
    head, rest = script_text[:start], script_text[start:]
    out = []
    done = False
    for line in rest.splitlines(keepends=True):
        if not done:
            parts = re.split(r"((?:^|\s)#)", line, maxsplit=1)
            code = parts[0]
            done = ")" in code
            code = re.sub(rf"(?<!\S){re.escape(name)}(?=\s|\)|$)", "", code)
            line = code + "".join(parts[1:])
        out.append(line)
    return head + "".join(out)


# ---- dpkg ----

def parse_relations(field):
    """Depends/Pre-Depends: a list of alternatives lists of names (versions, arch qualifiers, restrictions off)."""
    groups = []
    for clause in field.split(","):
        alternatives = []
        for alternative in clause.split("|"):
            alternative = re.sub(r"\([^)]*\)|\[[^\]]*\]|<[^>]*>", " ", alternative).strip()
            name = alternative.split(":")[0].strip()
            if name:
                alternatives.append(name)
        if alternatives:
            groups.append(alternatives)
    return groups


def parse_status(text):
    """dpkg-query -W lines (Package, Status, Depends, Pre-Depends, Provides, Essential) -> installed packages."""
    installed = {}
    for line in text.splitlines():
        fields = line.split("\t")
        if len(fields) != 6 or not fields[1].endswith(" installed"):
            continue
        name, _, depends, pre_depends, provides, essential = fields
        package = installed.setdefault(name, {"depends": [], "provides": set(), "essential": False})
        package["depends"] += parse_relations(depends) + parse_relations(pre_depends)
        package["provides"] |= {a for group in parse_relations(provides) for a in group}
        package["essential"] |= essential == "yes"
    return installed


def closure(installed, roots):
    """Every installed package reached from ROOTS, and the Essential ones (which no package needs to depend on),
    through Depends and Pre-Depends: {package: the package it was reached from, or None for a root}. Of a
    dependency's alternatives the first that an installed package satisfies is followed (apt installs the first
    it can); a virtual name leads to every installed package providing it."""
    providers = {}
    for name, package in installed.items():
        providers.setdefault(name, []).append(name)
        for virtual in package["provides"]:
            providers.setdefault(virtual, []).append(name)
    reached = {}
    queue = collections.deque()
    for name in list(roots) + sorted(n for n, p in installed.items() if p["essential"]):
        if name in installed and name not in reached:
            reached[name] = None
            queue.append(name)
    while queue:
        name = queue.popleft()
        for group in installed[name]["depends"]:
            for alternative in group:
                if alternative in providers:
                    for target in providers[alternative]:
                        if target not in reached:
                            reached[target] = name
                            queue.append(target)
                    break
    return reached


def chain(reached, name, listed):
    """How NAME is reached: "libc6-dev <- libstdc++-12-dev <- g++-12 <- g++ (listed)"."""
    names = [name]
    while reached.get(names[-1]):
        names.append(reached[names[-1]])
    return " <- ".join(names) + (" (listed)" if names[-1] in listed else " (Essential)")


def installed_packages():
    fields = "${Package}\\t${Status}\\t${Depends}\\t${Pre-Depends}\\t${Provides}\\t${Essential}\\n"
    result = subprocess.run(["dpkg-query", "-W", "-f", fields], capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"dpkg-query -W failed: {result.stderr.strip()}")
    return parse_status(result.stdout)


def aliases(path):
    parts = path.split("/", 3)  # "", top, next, rest
    if parts[1] == "usr" and len(parts) > 2 and parts[2] in MERGED:
        return [path, path[len("/usr"):]]
    if parts[1] in MERGED:
        return [path, "/usr" + path]
    return [path]


def parse_search(text):
    """dpkg-query -S output -> {path: [packages]} (diversion lines skipped, :arch qualifiers dropped)."""
    owners = {}
    for line in text.splitlines():
        if line.startswith("diversion by ") or ": " not in line:
            continue
        packages, path = line.split(": ", 1)
        owners[path] = sorted({p.strip().split(":")[0] for p in packages.split(",") if p.strip()})
    return owners


def owners_of(paths):
    """{path: [(file, [packages])]}: the packages that ship PATH (under it or its merged-/usr alias) and, when PATH
    is a symbolic link, those that ship its target (a link dpkg does not know, as /usr/bin/c++ of the alternatives,
    has its target only). A path no package ships has no entry. One dpkg-query -S per 1000 paths."""
    views = {}
    for path in paths:
        real = os.path.realpath(path)
        views[path] = [aliases(path)] + ([aliases(real)] if real != path else [])
    names = sorted({n for groups in views.values() for group in groups for n in group if not GLOB.search(n)})
    owners = {}
    for i in range(0, len(names), 1000):
        result = subprocess.run(["dpkg-query", "-S"] + names[i:i + 1000], capture_output=True, text=True)
        if result.returncode not in (0, 1):
            raise RuntimeError(f"dpkg-query -S failed: {result.stderr.strip()}")
        owners.update(parse_search(result.stdout))
    found = {}
    for path, groups in views.items():
        entries = []
        for group in groups:
            owned = next((n for n in group if owners.get(n)), None)
            if owned:
                entries.append((group[0], owners[owned]))
        if entries:
            found[path] = entries
    return found


def unreached(used, owners, reached):
    """[(path, file, [packages])]: the files the build used whose packages are not reached ([] when none ships it)."""
    missing = []
    for path in sorted(used):
        entries = owners.get(path)
        if not entries:
            missing.append((path, path, []))
        for file, packages in entries or []:
            if not any(p in reached for p in packages):
                missing.append((path, file, packages))
    return missing


# ---- the build tree ----

def system_file(path):
    """PATH normalised when it is an existing file from the system's directories (not /usr/local), else None."""
    if not path.startswith("/"):
        return None
    path = os.path.normpath(path)
    if path.split("/")[1] not in SYSTEM_TOPS or path.startswith("/usr/local/") or not os.path.isfile(path):
        return None
    return path


def read_deps_log(path):
    """The dependencies ninja recorded (its .ninja_deps, versions 3 and 4): the latest of every output."""
    with open(path, "rb") as f:
        data = f.read()
    header = b"# ninjadeps\n"
    if not data.startswith(header) or len(data) < len(header) + 4:
        raise ValueError(f"{path}: not a ninja deps log")
    version = struct.unpack_from("<i", data, len(header))[0]
    if version not in (3, 4):
        raise ValueError(f"{path}: ninja deps log version {version} (3 or 4 known)")
    nodes, deps = [], {}
    offset = len(header) + 4
    while offset + 4 <= len(data):
        size = struct.unpack_from("<I", data, offset)[0]
        is_deps, size = size >> 31, size & 0x7FFFFFFF
        record = data[offset + 4:offset + 4 + size]
        if len(record) < size or size % 4 or size < 4:
            break  # a record being written now
        offset += 4 + size
        if is_deps:
            ints = struct.unpack_from(f"<{size // 4}i", record)
            out, inputs = ints[0], ints[(3 if version == 4 else 2):]
            deps[out] = inputs
        else:
            checksum = struct.unpack_from("<I", record, size - 4)[0]
            if (~checksum & 0xFFFFFFFF) != len(nodes):
                break
            nodes.append(record[:size - 4].rstrip(b"\0").decode("utf-8", "surrogateescape"))
    return {nodes[i] for inputs in deps.values() for i in inputs if 0 <= i < len(nodes)}


def read_cache(path):
    """CMakeCache.txt -> {name: value}."""
    cache = {}
    with open(path, encoding="utf-8", errors="surrogateescape") as f:
        for line in f:
            match = re.match(r"([^#/\s][^:=]*)(?::[A-Z]+)?=(.*)$", line.rstrip("\n"))
            if match:
                cache[match.group(1)] = match.group(2)
    return cache


def paths_in(text):
    return set(PATH_IN_TEXT.findall(text.replace("$ ", " ").replace("$:", ":")))


def used_and_found(build):
    """{file: where the build used it} and {file: the cache entry that found it} (those not used)."""
    used, found = {}, {}

    def use(paths, where):
        for p in paths:
            p = system_file(p)
            if p:
                used.setdefault(p, where)

    deps_log = os.path.join(build, ".ninja_deps")
    if os.path.isfile(deps_log):
        use(read_deps_log(deps_log), "includes it (ninja's deps log)")
    ninja = os.path.isfile(os.path.join(build, "build.ninja"))
    texts = [("build.ninja", "uses it in build.ninja")]
    for top, dirs, files in os.walk(build):
        # not into downloads, virtual environments or the build trees that tests make (tests/consumer's)
        dirs[:] = [d for d in dirs if d not in ("_deps", "venv")
                   and not os.path.isfile(os.path.join(top, d, "CMakeCache.txt"))]
        rel = os.path.relpath(top, build)
        for name in files:
            if name == "CTestTestfile.cmake":
                texts.append((os.path.join(rel, name), "runs it in a test (CTestTestfile.cmake)"))
            elif (not ninja and name in ("link.txt", "flags.make", "Makefile.cmake")
                  and "CMakeFiles" in rel.split(os.sep)):
                texts.append((os.path.join(rel, name), f"uses it in {os.path.join(rel, name)}"))
    for name, where in texts:  # (texts grows by the files a ninja file includes: CMakeFiles/rules.ninja)
        try:
            with open(os.path.join(build, name), encoding="utf-8", errors="surrogateescape") as f:
                text = f.read()
        except FileNotFoundError:
            continue
        use(paths_in(text), where)
        if name.endswith(".ninja"):
            texts += [(n, f"uses it in {n}") for n in re.findall(r"^(?:include|subninja)\s+(\S+)", text, re.M)]
    cache = read_cache(os.path.join(build, "CMakeCache.txt"))
    for key, value in sorted(cache.items()):
        if key.startswith("FIND_PACKAGE_MESSAGE_DETAILS_"):
            use(paths_in(value), f"needs it for find_package({key[len('FIND_PACKAGE_MESSAGE_DETAILS_'):]}) "
                                 f"(CMakeCache.txt: {key})")
    for key, value in sorted(cache.items()):
        for p in paths_in(value):
            p = system_file(p)
            if p and p not in used:
                found.setdefault(p, f"found it, uses it nowhere (CMakeCache.txt: {key})")
    return used, found


# ---- the check ----

def check(build, script, all_found=False, verbose=False, out=sys.stdout):
    began = time.monotonic()
    with open(script, encoding="utf-8") as f:
        listed = listed_packages(f.read())
    used, found = used_and_found(build)
    if all_found:
        used.update(found)
        found = {}
    installed = installed_packages()
    reached = closure(installed, listed)
    owners = owners_of(sorted(used) + sorted(found))
    name = os.path.basename(script)
    for path, file, packages in unreached(found, owners, reached):
        print(f"note: {file} ({', '.join(packages) or 'no package'}) is not reached from {name}, but the build "
              f"{found[path]}: not checked (--all-found checks it)", file=out)
    absent = [p for p in listed if p not in installed]
    if absent:
        print(f"note: listed in {name} but not installed here (their dependencies unknown): {' '.join(absent)}",
              file=out)
    packages = sorted({p for path in used for _, owning in owners.get(path, []) for p in owning})
    if verbose:
        for p in packages:
            print(f"  {p}: {chain(reached, p, listed) if p in reached else 'NOT REACHED'}", file=out)
    missing = unreached(used, owners, reached)
    for path, file, owning in missing:
        target = "" if file == path else f" (the target of {path})"
        if owning:
            print(f"{file}{target}: package {', '.join(owning)}, not reached from {name} (neither in its "
                  f"packages=(...) nor a Depends/Pre-Depends of a listed package); the build {used[path]}", file=out)
        else:
            print(f"{file}: owned by no installed package, so no package installs it; the build {used[path]}",
                  file=out)
    seconds = time.monotonic() - began
    if missing:
        names = sorted({p for _, _, owning in missing for p in owning or ["(no package)"]})
        print(f"install-deps: {len(missing)} of the {len(used)} files the build in {build} used come from packages "
              f"{script} does not install: {' '.join(names)} ({seconds:.1f} s)", file=out)
        return 1
    print(f"install-deps: the {len(used)} files the build in {build} used (headers, libraries, tools, CMake files) "
          f"come from {len(packages)} packages, all installed by {script} ({len(listed)} listed, {len(reached)} "
          f"with their dependencies and the Essential packages) ({seconds:.1f} s)", file=out)
    return 0


def self_test(build, script):
    text = "packages=(\n    # tools (a comment with (parentheses) and a ) alone)\n    g++ make  # end of line\n" \
           "    'cmake' libfoo-dev:amd64\n    last)\nmissing=()\n"
    assert listed_packages(text) == ["g++", "make", "cmake", "libfoo-dev", "last"], listed_packages(text)
    assert listed_packages(without_package(text, "make")) == ["g++", "cmake", "libfoo-dev", "last"]
    assert listed_packages(without_package(text, "last")) == ["g++", "make", "cmake", "libfoo-dev"]
    assert "(parentheses)" in without_package(text, "g++")
    relations = parse_relations("libc6 (>= 2.34), python3:any (>= 3.11~), libgl1 | libgl1-mesa-glx:amd64 [amd64], "
                                "foo <!nocheck>")
    assert relations == [["libc6"], ["python3"], ["libgl1", "libgl1-mesa-glx"], ["foo"]], relations
    status = ("a\tinstall ok installed\tb (= 1) | c, v\t\t\tno\n"
              "b\tinstall ok installed\td:any\t\t\tno\n"
              "c\tinstall ok installed\tunreached-through-second-alternative\t\t\tno\n"
              "d\tinstall ok installed\t\te\t\tno\n"
              "p\tinstall ok installed\t\t\tv (= 2)\tno\n"
              "ess\tinstall ok installed\tlibx\t\t\tyes\n"
              "libx\tinstall ok installed\t\t\t\tno\n"
              "unreached-through-second-alternative\tinstall ok installed\t\t\t\tno\n"
              "gone\tdeinstall ok config-files\t\t\t\tno\n"
              "lone\tinstall ok installed\t\t\t\tno\n")
    reached = closure(parse_status(status), ["a", "gone"])
    assert set(reached) == {"a", "b", "d", "p", "ess", "libx"}, reached
    assert chain(reached, "d", ["a"]) == "d <- b <- a (listed)", chain(reached, "d", ["a"])
    assert chain(reached, "libx", ["a"]) == "libx <- ess (Essential)", chain(reached, "libx", ["a"])
    assert parse_search("libegl-dev:amd64: /usr/lib/x/libEGL.so\ndiversion by dash from: /bin/sh\n"
                        "libc6-dev:amd64, libfoo: /usr/include\n") == {
        "/usr/lib/x/libEGL.so": ["libegl-dev"], "/usr/include": ["libc6-dev", "libfoo"]}
    assert aliases("/usr/lib/x86_64-linux-gnu/libc.so.6") == ["/usr/lib/x86_64-linux-gnu/libc.so.6",
                                                             "/lib/x86_64-linux-gnu/libc.so.6"]
    assert aliases("/usr/include/yaml.h") == ["/usr/include/yaml.h"]
    print("self-test: the packages array, Depends, the closure and dpkg -S's output are parsed as they should be")
    if not shutil.which("dpkg-query"):
        print("self-test: SKIP the check on the build tree: no dpkg-query (not a Debian system)")
        return SKIP

    def run(script_path):
        result = subprocess.run([sys.executable, os.path.abspath(__file__), build, script_path],
                                capture_output=True, text=True)
        return result.returncode, result.stdout + result.stderr

    code, output = run(script)
    assert code == 0, f"the check fails on {build} with {script} (exit {code}):\n{output}"
    print(f"self-test: passes with {script}: {output.strip().splitlines()[-1]}")
    # a package to take out: one listed that owns a file the build used and that no other listed package reaches
    with open(script, encoding="utf-8") as f:
        text = f.read()
    listed = listed_packages(text)
    used, _ = used_and_found(build)
    owners = owners_of(sorted(used))
    installed = installed_packages()
    owning = {p for path in used for _, packages in owners.get(path, []) for p in packages}
    choices = [p for p in listed if p in owning and unreached(used, owners, closure(installed, set(listed) - {p}))]
    assert choices, f"no package of {script} could be missed: every one is reached from the others"
    removed = "libopengl-dev" if "libopengl-dev" in choices else choices[0]
    with tempfile.TemporaryDirectory() as d:
        copy = os.path.join(d, "install-deps.sh")
        with open(copy, "w", encoding="utf-8") as f:
            f.write(without_package(text, removed))
        assert listed_packages(without_package(text, removed)) == [p for p in listed if p != removed]
        code, output = run(copy)
    assert code == 1, f"without {removed} the check exits {code}, not 1:\n{output}"
    lines = [line for line in output.splitlines() if f"package {removed}" in line and "not reached" in line]
    assert lines, f"without {removed} the check does not name it:\n{output}"
    print(f"self-test: without {removed} the check fails and names it ({len(lines)} of its files): {lines[0]}")
    return 0


def main(argv):
    args = [a for a in argv if not a.startswith("-")]
    flags = [a for a in argv if a.startswith("-")]
    unknown = [f for f in flags if f not in ("--self-test", "--all-found", "-v", "--verbose")]
    if unknown:
        return usage(f"unknown option {' '.join(unknown)}")
    if len(args) != 2:
        return usage("give a build directory and scripts/install-deps.sh")
    build, script = args
    if not os.path.isfile(os.path.join(build, "CMakeCache.txt")):
        return usage(f"{build} is no configured build tree (no CMakeCache.txt)")
    if not os.path.isfile(script):
        return usage(f"{script}: no such file")
    try:
        with open(script, encoding="utf-8") as f:
            listed_packages(f.read())
    except ValueError as e:
        return usage(f"{script}: {e}")
    if "--self-test" in flags:
        try:
            return self_test(build, script)
        except AssertionError as e:
            print(f"self-test FAILED: {e}", file=sys.stderr)
            return 1
    if not shutil.which("dpkg-query"):
        print("check_install_deps: SKIP: no dpkg-query, so no Debian packages to check", file=sys.stderr)
        return SKIP
    try:
        return check(build, script, all_found="--all-found" in flags,
                     verbose=bool({"-v", "--verbose"} & set(flags)))
    except (RuntimeError, ValueError) as e:  # dpkg-query failed, or the deps log is no ninja's
        print(f"check_install_deps: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
