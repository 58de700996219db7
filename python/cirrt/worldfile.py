"""The world files that plan files name: found, checked and read as obstacles for drawing.

A plan of a world of more than 10^4 obstacles (a sensor map: cirrt::planToJson, `cirrt_plan --inline-obstacles`)
does not hold them: its "world" is {"bounds": .., "obstacles": null, "obstacle_count": N,
"file": {"name": "hall.bt", "path": "/abs/hall.bt", "bytes": S, "crc32": C}}. `locate(file, plan_path)` finds that
file (at its recorded path, else under its name beside the plan file) and checks that it is the one planned in
(its size and CRC-32, zlib's, as the C++ library computes them); `obstacles(path)` reads it as the obstacle dicts of
cirrt::worldToJson: with the compiled package when it is importable (the planner's own merged boxes), else an
OctoMap file (.bt, .ot) by the reader below, each occupied leaf a box (the same space, unmerged).

Only the standard library and numpy, like plotting.py, which loads this file beside it."""
import os
import struct
import zlib

import numpy as np


class WorldFileError(Exception):
    """A named world file that is missing, another one than planned, or unreadable; the message says which."""


def _crc32(path):
    crc, size = 0, 0
    with open(path, "rb") as f:
        while True:
            block = f.read(1 << 20)
            if not block:
                return size, crc
            crc, size = zlib.crc32(block, crc), size + len(block)


def locate(file, plan_path=None):
    """The path of the world file a plan names (its "world.file" object): the recorded path, else the file's name
    beside the plan file, whichever exists first and has the recorded size and CRC-32. Raises WorldFileError naming
    the places looked in, or the file whose size or CRC-32 differs."""
    if not isinstance(file, dict) or not all(k in file for k in ("name", "bytes", "crc32")):
        raise WorldFileError("world.file: must be an object with name, bytes and crc32")
    candidates = []
    if isinstance(file.get("path"), str):
        candidates.append(file["path"])
    if plan_path and isinstance(file["name"], str):
        candidates.append(os.path.join(os.path.dirname(os.path.abspath(plan_path)), os.path.basename(file["name"])))
    differing = []
    for path in candidates:
        if not os.path.isfile(path):
            continue
        size, crc = _crc32(path)
        if size == file["bytes"] and crc == file["crc32"]:
            return path
        differing.append(f"'{path}' ({size} bytes, CRC-32 {crc})")
    if differing:
        raise WorldFileError(f"world.file: the plan was made in {file['name']} of {file['bytes']} bytes, CRC-32 "
                             f"{file['crc32']}, not in " + " or ".join(differing) + " (another or a changed map)")
    if not candidates:
        raise WorldFileError(f"world.file: the plan's world file {file['name']} has no recorded path, and the plan "
                             "is not a file to look beside")
    raise WorldFileError(f"world.file: the plan's world file {file['name']} is neither at "
                         + " nor at ".join(f"'{c}'" for c in candidates))


# ---- OctoMap files (octomap 1.9's formats) --------------------------------------------------------------------

_DEPTH = 16  # octomap's keys: 2^16 cells an axis, the origin at key 2^15


def _header(f, path):
    first = f.readline()
    if first.startswith(b"# Octomap OcTree binary file"):
        binary = True
    elif first.startswith(b"# Octomap OcTree file"):
        binary = False
    else:
        raise WorldFileError(f"'{path}': not an OctoMap file")
    fields = {}
    for line in f:
        line = line.strip()
        if not line or line.startswith(b"#"):
            continue
        if line == b"data":
            break
        key, _, value = line.partition(b" ")
        fields[key.decode("ascii", "replace")] = value.strip().decode("ascii", "replace")
    try:
        return binary, fields.get("id", ""), float(fields["res"]), int(fields["size"])
    except (KeyError, ValueError):
        raise WorldFileError(f"'{path}': the header needs res and size") from None


def occupied_leaves(path):
    """The occupied leaves of an OctoMap file as (low corners, sizes) in cells and the resolution: an (N, 3) int
    array of each leaf's lowest cell (cell c spans [c res, (c + 1) res]) and an (N,) array of its edge in cells.
    .bt: the binary format (2 bits a child: 01 free leaf, 10 occupied leaf, 11 inner, whose two bytes follow
    after its siblings' codes, depth first); .ot: the full format (each node's float log-odds, 3 colour bytes of a
    ColorOcTree, then a byte of the children that follow), a leaf occupied at log-odds >= 0 (octomap's default
    threshold of 0.5). Raises WorldFileError for a truncated or corrupt file."""
    with open(path, "rb") as f:
        binary, kind, res, size = _header(f, path)
        data = f.read()
    if not binary and kind not in ("OcTree", "ColorOcTree", "OcTreeStamped"):
        raise WorldFileError(f"'{path}': header key 'id': .ot files of type '{kind}' are not read (OcTree, "
                             "ColorOcTree and OcTreeStamped are)")
    payload = 7 if kind == "ColorOcTree" else 4
    lows, edges = [], []
    at = 0
    if size == 0:
        return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64), res
    # a stack of (low corner in cells, depth) of the nodes still to read keeps the walk iterative
    stack = [((-(1 << 15), -(1 << 15), -(1 << 15)), 0)]
    nodes = 1
    while stack:
        low, depth = stack.pop()
        edge = 1 << (_DEPTH - depth)  # the node's edge in cells; its children's is half of it
        half = edge >> 1
        if binary:
            if at + 2 > len(data):
                raise WorldFileError(f"'{path}': truncated or corrupt data: the file ends before the header's {size} "
                                     "nodes")
            codes = data[at] | data[at + 1] << 8
            at += 2
            inner = []
            for i in range(8):
                code = (codes >> (2 * i)) & 3
                if code == 0:
                    continue
                nodes += 1
                child = (low[0] + half * (i & 1), low[1] + half * (i >> 1 & 1), low[2] + half * (i >> 2 & 1))
                if code == 2:
                    lows.append(child)
                    edges.append(half)
                elif code == 3:
                    if depth + 1 >= _DEPTH:
                        raise WorldFileError(f"'{path}': corrupt data: deeper than octomap's 16 levels")
                    inner.append((child, depth + 1))
            stack.extend(reversed(inner))  # the first inner child is read first
        else:
            if at + payload + 1 > len(data):
                raise WorldFileError(f"'{path}': truncated or corrupt data: the file ends before the header's {size} "
                                     "nodes")
            (log_odds,) = struct.unpack_from("<f", data, at)
            children = data[at + payload]
            at += payload + 1
            if children == 0:
                if log_odds >= 0.0:
                    lows.append(low)
                    edges.append(edge)
                continue
            if depth >= _DEPTH:
                raise WorldFileError(f"'{path}': corrupt data: deeper than octomap's 16 levels")
            follow = [((low[0] + half * (i & 1), low[1] + half * (i >> 1 & 1), low[2] + half * (i >> 2 & 1)), depth + 1)
                      for i in range(8) if children >> i & 1]
            nodes += len(follow)
            stack.extend(reversed(follow))
        if nodes > size:
            raise WorldFileError(f"'{path}': corrupt data: more nodes than the header's {size}")
    if nodes != size:
        raise WorldFileError(f"'{path}': truncated or corrupt data: {nodes} nodes, the header says {size}")
    return np.array(lows, dtype=np.int64).reshape(-1, 3), np.array(edges, dtype=np.int64), res


def _octomap_obstacles(path):
    lows, edges, res = occupied_leaves(path)
    stem = os.path.splitext(os.path.basename(path))[0]
    identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    return [{"name": f"{stem}_{k}", "type": "box", "center": ((low + edge / 2.0) * res).tolist(),
             "size": [float(edge * res)] * 3, "rotation": identity} for k, (low, edge) in enumerate(zip(lows, edges))]


def obstacles(path):
    """The obstacles of the world file `path` as cirrt::worldToJson's dicts: the compiled package's World.load()
    when it imports (what the planner planned in), else an OctoMap file's occupied leaves as boxes. Raises
    WorldFileError for a world the standalone reader cannot read (a YAML world needs the compiled package)."""
    try:
        from cirrt import World  # noqa: F401  (the package, when installed)
    except ImportError:
        World = None
    if World is not None:
        try:
            world = World.load(path)
        except ValueError as e:
            raise WorldFileError(str(e)) from None
        out = []
        for o in world.obstacles:
            out.append({k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in o.items()})
        return out
    if os.path.splitext(path)[1] in (".bt", ".ot"):
        return _octomap_obstacles(path)
    raise WorldFileError(f"'{path}': drawing a world file other than an OctoMap (.bt, .ot) needs the cirrt "
                         "Python package (pip install .)")
