#!/usr/bin/python3
"""Runs command-line tools and checks what they did: the exit status, the output, and that each file the command
should write exists and parses. Used by the command-line tests in tools/CMakeLists.txt (CTest's
PASS_REGULAR_EXPRESSION alone ignores the exit status).

Usage: run_and_check.py [OPTIONS] -- COMMAND [ARGS...] [--and COMMAND [ARGS...]]...

Each COMMAND runs in turn (the next only if the previous one exited as expected); the output checks apply to the
output of all commands together, stdout then stderr of each.

  --exit N[,M...]       expected exit status of every command (default 0)
  --output REGEX        the output matches REGEX (Python re.search, DOTALL); repeatable
  --not-output REGEX    the output does not match REGEX; repeatable
  --remove PATH         removed (file or directory tree) before the first command runs; repeatable
  --json FILE           FILE exists and is JSON
  --csv FILE,HEADER,N   FILE exists, its first line is HEADER (a regex, matched in full), and at least N rows
                        follow with as many fields as the header
  --rows FILE,REGEX,N   at least N lines of FILE match REGEX in full (exactly N if N is written =N)
  --png FILE            FILE exists, is not empty and starts with the PNG signature
  --sqlite FILE         FILE exists and is an SQLite database with at least one table
  --text FILE           FILE exists and is not empty
  --absent FILE         FILE does not exist after the commands
  --same FILE,OTHER     FILE and OTHER exist and hold the same bytes
Exit status: 0 every check passed, 1 a check failed (the failed check on stderr), 2 bad usage."""
import csv
import json
import os
import re
import shutil
import sqlite3
import subprocess
import sys

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class CheckFailed(Exception):
    pass


def check_json(path):
    with open(path) as f:
        try:
            json.load(f)
        except ValueError as e:
            raise CheckFailed("%s: not JSON: %s" % (path, e))


def count(spec):
    """'N' or '=N' -> (N, exact)."""
    return (int(spec[1:]), True) if spec.startswith("=") else (int(spec), False)


def check_count(path, what, found, spec):
    n, exact = count(spec)
    if (found != n) if exact else (found < n):
        raise CheckFailed("%s: %d %s, expected %s%d" % (path, found, what, "" if exact else "at least ", n))


def check_csv(path, header, rows):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    if not table:
        raise CheckFailed("%s: empty" % path)
    if not re.fullmatch(header, ",".join(table[0])):
        raise CheckFailed("%s: header %r does not match %r" % (path, ",".join(table[0]), header))
    for i, row in enumerate(table[1:], start=2):
        if len(row) != len(table[0]):
            raise CheckFailed("%s: line %d has %d fields, the header %d" % (path, i, len(row), len(table[0])))
    check_count(path, "rows", len(table) - 1, rows)


def check_rows(path, regex, rows):
    with open(path) as f:
        found = sum(1 for line in f if re.fullmatch(regex, line.rstrip("\n")))
    check_count(path, "lines matching %r" % regex, found, rows)


def check_png(path):
    with open(path, "rb") as f:
        head = f.read(len(PNG_SIGNATURE))
    if head != PNG_SIGNATURE:
        raise CheckFailed("%s: not a PNG (starts %r)" % (path, head))


def check_sqlite(path):
    db = sqlite3.connect("file:%s?mode=ro" % path, uri=True)
    try:
        tables = db.execute("SELECT name FROM sqlite_master WHERE type = 'table'").fetchall()
    except sqlite3.DatabaseError as e:
        raise CheckFailed("%s: not an SQLite database: %s" % (path, e))
    finally:
        db.close()
    if not tables:
        raise CheckFailed("%s: an SQLite database without tables" % path)


def check_same(path, other):
    if not os.path.isfile(other):
        raise CheckFailed("%s: no such file (expected the same bytes as %s)" % (other, path))
    with open(path, "rb") as a, open(other, "rb") as b:
        if a.read() != b.read():
            raise CheckFailed("%s and %s differ" % (path, other))


def check_text(path):
    if os.path.getsize(path) == 0:
        raise CheckFailed("%s: empty" % path)


def parse(argv):
    if "--" not in argv:
        raise ValueError("no '--' before the command")
    split = argv.index("--")
    options, command = argv[:split], argv[split + 1:]
    commands = [[]]
    for arg in command:
        if arg == "--and":
            commands.append([])
        else:
            commands[-1].append(arg)
    if any(not c for c in commands):
        raise ValueError("an empty command")
    settings = {"exit": {0}, "output": [], "not-output": [], "remove": [], "files": [], "absent": []}
    i = 0
    while i < len(options):
        name = options[i]
        if not name.startswith("--") or i + 1 >= len(options):
            raise ValueError("expected --OPTION VALUE, got %r" % options[i:])
        key, value = name[2:], options[i + 1]
        i += 2
        if key == "exit":
            settings["exit"] = {int(v) for v in value.split(",")}
        elif key in ("output", "not-output", "remove", "absent"):
            settings[key].append(value)
        elif key == "same":
            if value.count(",") != 1:
                raise ValueError("--same FILE,OTHER: got %r" % value)
            settings["files"].append((key, value.split(",")))
        elif key in ("json", "png", "sqlite", "text"):
            settings["files"].append((key, [value]))
        elif key in ("csv", "rows"):
            fields = value.rsplit(",", 1)
            path, rest = fields[0].split(",", 1) if len(fields) == 2 else (None, None)
            if path is None:
                raise ValueError("--%s FILE,REGEX,N: got %r" % (key, value))
            count(fields[1])
            settings["files"].append((key, [path, rest, fields[1]]))
        else:
            raise ValueError("unknown option %s" % name)
    return settings, commands


CHECKS = {"json": check_json, "csv": check_csv, "rows": check_rows, "png": check_png, "sqlite": check_sqlite,
          "text": check_text, "same": check_same}


def main(argv):
    try:
        settings, commands = parse(argv[1:])
    except ValueError as e:
        print("run_and_check.py: %s\n%s" % (e, __doc__), file=sys.stderr)
        return 2
    for path in settings["remove"]:
        if os.path.isdir(path):
            shutil.rmtree(path)
        elif os.path.lexists(path):
            os.remove(path)
    output = ""
    try:
        for command in commands:
            print("run_and_check.py: running %s" % " ".join(command), flush=True)
            result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                    universal_newlines=True, errors="replace")
            output += result.stdout + result.stderr
            sys.stdout.write(result.stdout)
            sys.stdout.write(result.stderr)
            if result.returncode not in settings["exit"]:
                raise CheckFailed("exit status %d, expected %s" %
                                  (result.returncode, " or ".join(str(s) for s in sorted(settings["exit"]))))
        for regex in settings["output"]:
            if not re.search(regex, output, re.DOTALL):
                raise CheckFailed("the output does not match %r" % regex)
        for regex in settings["not-output"]:
            if re.search(regex, output, re.DOTALL):
                raise CheckFailed("the output matches %r" % regex)
        for kind, args in settings["files"]:
            if not os.path.isfile(args[0]):
                raise CheckFailed("%s: no such file (expected %s)" % (args[0], kind))
            CHECKS[kind](*args)
        for path in settings["absent"]:
            if os.path.lexists(path):
                raise CheckFailed("%s: exists, expected not" % path)
    except CheckFailed as e:
        print("run_and_check.py: FAILED: %s" % e, file=sys.stderr)
        return 1
    print("run_and_check.py: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
