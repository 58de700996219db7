#!/usr/bin/python3
"""Checks that shards partition a benchmark: the (planner, seed) pairs of the shard logs are disjoint and their
union is the unsharded log's, with equal results for our deterministic planners.

Usage: check_shards.py FULL.log SHARD.log..."""
import sys


def runs(path):
    """(planner, seed) -> run properties, read from OMPL's benchmark log format."""
    lines = [line.rstrip("\n") for line in open(path)]
    out = {}
    i = 0
    while i < len(lines):
        if lines[i].endswith(" planners"):
            count = int(lines[i].split()[0])
            i += 1
            for _ in range(count):
                name = lines[i]
                i += 1
                ncommon = int(lines[i].split()[0])
                i += 1 + ncommon
                nprops = int(lines[i].split()[0])
                props = lines[i + 1:i + 1 + nprops]
                i += 1 + nprops
                nruns = int(lines[i].split()[0])
                i += 1
                for r in range(nruns):
                    values = [v.strip() for v in lines[i + r].split(";")][:nprops]
                    run = dict(zip(props, values))
                    key = (name, run["seed INTEGER"])
                    assert key not in out, ("duplicate run", path, key)
                    out[key] = run
                i += nruns
                if i < len(lines) and lines[i].endswith("progress properties for each run"):
                    n = int(lines[i].split()[0])
                    i += 1 + n
                    m = int(lines[i].split()[0])
                    i += 1 + m
                assert lines[i] == ".", (path, i, lines[i])
                i += 1
            break
        i += 1
    return out


def main(argv):
    if len(argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    full = runs(argv[1])
    union = {}
    for path in argv[2:]:
        part = runs(path)
        overlap = set(part) & set(union)
        assert not overlap, ("shards overlap", overlap)
        union.update(part)
    assert set(union) == set(full), (sorted(set(full) ^ set(union)))
    for key, run in full.items():
        if key[0] in ("CIRRTstar", "CE-RRT*"):
            # deterministic for a seed except for the time budget: the same first solution is found
            assert run["solved BOOLEAN"] == union[key]["solved BOOLEAN"], key
    print("ok:", len(full), "runs in", len(argv) - 2, "shards")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
