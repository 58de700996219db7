#!/usr/bin/python3
"""Runs the README's Planner Arena command on a benchmark database and reads its page as a browser shows it.

Builds a database with cirrt_benchmark from tests/data/tiny_benchmark.cfg, starts the installed Planner Arena
(build/plannerarena, which `make test` installs) as the README documents for another port,
`DATABASE=... shiny run --port PORT plannerarena.app:app` on a free port, and loads the page in headless Chromium
(Debian's) with --dump-dom. Shiny fills the page's inputs through its websocket after load, so the DOM is read
after some virtual time, again until the inputs are there. Checks the rendered DOM: the problem list holds the
database's problem, the planner list holds exactly the database's planners (as Planner Arena names them, without
the geometric_/control_ prefix) and so our CIRRTstar, and no Shiny output shows an error. Stops the server at the
end, also on failure.

Usage: planner_arena_page_test.py CIRRT_BENCHMARK TINY_CONFIG PLANNERARENA_VENV"""
from html.parser import HTMLParser
import os
import re
import shutil
import socket
import sqlite3
import subprocess
import sys
import tempfile
import time
import urllib.request

import daemons as servers

ATTEMPTS = 6  # page loads before giving up


class Failure(Exception):
    pass


class Inputs(HTMLParser):
    """The options of the performance tab's problem select and planner checkboxes, and Shiny's error outputs."""

    def __init__(self):
        super().__init__()
        self.select = None
        self.problems, self.planners, self.errors = [], [], 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "select":
            self.select = a.get("id")
        elif tag == "option" and self.select == "performance-problem":
            self.problems.append(a.get("value"))
        elif tag == "input" and a.get("name") == "performance-planners":
            self.planners.append(a.get("value"))
        if "shiny-output-error" in (a.get("class") or "").split():
            self.errors += 1

    def handle_endtag(self, tag):
        if tag == "select":
            self.select = None


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_server(url, server, timeout=60.0):
    end = time.time() + timeout
    while time.time() < end:
        if server.poll() is not None:
            raise Failure("Planner Arena exited with status %d at start" % server.returncode)
        try:
            with urllib.request.urlopen(url, timeout=5) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.5)
    raise Failure("Planner Arena did not answer at %s within %g s" % (url, timeout))


def dump_dom(url, scratch):
    # no background networking: on a machine without internet its connections fail and slow every start
    cmd = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-quic",
           "--disable-background-networking", "--disable-component-update", "--disable-sync",
           "--user-data-dir=" + scratch + "/chromium", "--virtual-time-budget=10000", "--dump-dom", url]
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        raise Failure("chromium exited with status %d:\n%s" % (out.returncode, out.stderr[-3000:]))
    return out.stdout


def page_test(binary, config, venv, scratch, server_box):
    db_path = scratch + "/tiny.db"
    subprocess.run([binary, config, "--output", scratch, "--jobs", "2", "--db", db_path], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    db = sqlite3.connect(db_path)
    problems = sorted({name for (name,) in db.execute("SELECT name FROM experiments")})
    planners = sorted(re.sub(r"^(geometric|control)_", "", name)
                      for (name,) in db.execute("SELECT name FROM plannerConfigs"))
    if "CIRRTstar" not in planners:
        raise Failure("the database has no CIRRTstar: %s" % planners)

    port = free_port()
    url = "http://127.0.0.1:%d/" % port
    server_box.append(servers.start([venv + "/bin/shiny", "run", "--port", str(port), "plannerarena.app:app"],
                                    scratch + "/plannerarena.log", env=dict(os.environ, DATABASE=db_path), cwd=scratch))
    start = time.time()
    wait_for_server(url, server_box[0])
    print("Planner Arena answered after %.1f s" % (time.time() - start))
    start = time.time()
    for attempt in range(1, ATTEMPTS + 1):
        page = Inputs()
        page.feed(dump_dom(url, scratch))
        if page.planners:
            break
        print("attempt %d: the planner list is not filled in yet" % attempt)
    print("page read in %.1f s: problems %s, planners %s" % (time.time() - start, page.problems, page.planners))
    if sorted(page.planners) != planners:
        raise Failure("Planner Arena's page lists the planners %s, expected the database's %s"
                      % (page.planners, planners))
    if sorted(page.problems) != problems:
        raise Failure("Planner Arena's page lists the problems %s, expected the database's %s"
                      % (page.problems, problems))
    if page.errors:
        raise Failure("Planner Arena's page shows %d Shiny output errors" % page.errors)


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    binary, config, venv = (os.path.abspath(a) for a in argv[1:])
    if not os.access(venv + "/bin/shiny", os.X_OK):
        print("FAIL: no Planner Arena in %s: `make test` installs it (make build/plannerarena/bin/plannerarena)"
              % venv, file=sys.stderr)
        return 1
    if shutil.which("chromium") is None:
        print("FAIL: no chromium: scripts/install-deps.sh installs it", file=sys.stderr)
        return 1
    scratch = tempfile.mkdtemp(prefix="cirrt-arena-")
    server_box = []
    failed = True
    servers.raise_on_sigterm(Failure)
    try:
        page_test(binary, config, venv, scratch, server_box)
        failed = False
    except (Failure, subprocess.SubprocessError, OSError, sqlite3.Error) as e:
        print("FAIL: %s" % e, file=sys.stderr)
    finally:
        for server in server_box:
            servers.stop(server)
        if failed and os.path.exists(scratch + "/plannerarena.log"):
            print("---- Planner Arena's log (last lines)")
            print("".join(open(scratch + "/plannerarena.log", errors="replace").readlines()[-30:]), end="")
        shutil.rmtree(scratch, ignore_errors=True)
    if not failed:
        print("PASS: Planner Arena's page lists our planners")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
