#!/usr/bin/python3
"""Opens a viewer page (cirrt_plan --html, cirrt_simulate --html) in headless Chromium and checks what a person sees.

Usage: viewer_page_test.py PAGE.html [--obstacles N] [--runs N] [--points-above N --switch-to-boxes]
                           [--screenshot OUT.png]

Chromium (Debian's, software WebGL: SwiftShader) is driven through the DevTools protocol on a pipe
(--remote-debugging-pipe: JSON messages ended by NUL on file descriptors 3 and 4), so no network port and no
websocket library are needed. The checks:
- the page loads, its viewer reports ready and has drawn a frame;
- no console error, no uncaught exception, no error in the browser's log;
- the 3D canvas, shot with the page's panel and time bar hidden (their colour bar and legend have the same
  colours), is not blank (many distinct colours, not one background) and holds pixels of the trajectory's colour
  map (plasma, in sRGB as the colour bar shows it) and of the vehicle (magenta);
- the obstacles drawn are as many as the scene holds (the scene JSON in the page, read here), and with
  --obstacles N as many as the world has (the problem's own count, given by the caller);
- moving the time slider (its value set and an input event sent, as a drag does) moves the vehicle: to the
  trajectory's end position, computed here from the scene's polynomials, and on the screen (the magenta pixels'
  centre moves);
- with --switch-to-boxes, a map drawn as points (more boxes than the page's #points-above=N, default 50 000)
  switches to boxes without an error and keeps its count (a small world with --points-above: the hall's boxes take
  16 s a frame in software WebGL);
- with --runs N, the scene holds N executed paths.
Exit status 0 when every check holds, 1 otherwise (the failures are printed)."""
import argparse
import base64
import io
import json
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import numpy as np  # noqa: E402

PLASMA = np.array([[13, 8, 135], [84, 2, 163], [139, 10, 165], [185, 50, 137], [219, 92, 104], [244, 136, 73],
                   [254, 188, 43], [240, 249, 33]], dtype=float)
WIDTH, HEIGHT = 1280, 860


class Failure(Exception):
    pass


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    raise Failure("no Chromium found (scripts/install-deps.sh installs Debian's chromium)")


class DevTools:
    """The DevTools protocol over Chromium's pipe: send() a command, wait for its answer; events are kept."""

    def __init__(self, profile):
        to_browser_r, self.to_browser = os.pipe()
        self.from_browser, from_browser_w = os.pipe()

        def child_fds():  # the browser reads commands on fd 3 and writes answers on fd 4
            read, write = os.dup(to_browser_r), os.dup(from_browser_w)  # (either may be 3 or 4 already)
            os.dup2(read, 3)
            os.dup2(write, 4)

        args = [chromium(), "--headless=new", "--no-sandbox", "--remote-debugging-pipe", "--disable-gpu",
                "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run",
                "--disable-background-networking", "--disable-extensions", "--mute-audio",
                f"--window-size={WIDTH},{HEIGHT}", f"--user-data-dir={profile}", "about:blank"]
        self.process = subprocess.Popen(args, pass_fds=(3, 4), preexec_fn=child_fds,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_browser_r)
        os.close(from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []
        self.session = None

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Failure:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
            self.process.wait()
        os.close(self.to_browser)
        os.close(self.from_browser)

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise Failure("Chromium did not answer in time")
            ready, _, _ = select.select([self.from_browser], [], [], max(0.0, min(1.0, deadline - time.time())))
            if ready:
                chunk = os.read(self.from_browser, 1 << 20)
                if not chunk:
                    raise Failure("Chromium closed its DevTools pipe (exit status %s)" % self.process.poll())
                self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, timeout=300, session=True):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            answer = self._read_message(deadline)
            if answer.get("id") == self.next_id:
                if "error" in answer:
                    raise Failure(f"{method}: {answer['error']}")
                return answer.get("result", {})
            self.events.append(answer)

    def drain(self, seconds):
        """Reads events for `seconds`."""
        deadline = time.time() + seconds
        try:
            while True:
                self.events.append(self._read_message(deadline))
        except Failure:
            pass

    def evaluate(self, expression, timeout=300):  # (a frame of a large world in software WebGL takes seconds)
        result = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True,
                                                "awaitPromise": True}, timeout)
        if "exceptionDetails" in result:
            raise Failure(f"{expression}: {result['exceptionDetails'].get('text')} "
                          f"{result['exceptionDetails'].get('exception', {}).get('description', '')}")
        return result["result"].get("value")

    def screenshot(self, canvas_only=True):
        """A PNG of the page, by default of the 3D canvas alone: the panel and the time bar hidden."""
        visibility = "hidden" if canvas_only else "visible"
        self.evaluate(f"for (const id of ['panel', 'timebar']) document.getElementById(id).style.visibility = "
                      f"'{visibility}'")
        self.drain(0.3)
        data = self.send("Page.captureScreenshot", {"format": "png"})["data"]
        png = base64.b64decode(data)
        image = mpimg.imread(io.BytesIO(png), format="png")
        return png, (image[:, :, :3] * 255).round()


def errors_of(events):
    found = []
    for e in events:
        method, params = e.get("method"), e.get("params", {})
        if method == "Runtime.consoleAPICalled" and params.get("type") in ("error", "assert"):
            found.append("console." + params["type"] + ": " +
                         " ".join(str(a.get("value", a.get("description", ""))) for a in params.get("args", [])))
        elif method == "Runtime.exceptionThrown":
            details = params.get("exceptionDetails", {})
            found.append("exception: " + details.get("text", "") + " " +
                         details.get("exception", {}).get("description", ""))
        elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
            found.append("log: " + params["entry"].get("text", ""))
    return found


def scene_of(page):
    with open(page, encoding="utf-8") as f:
        text = f.read()
    match = re.search(r'<script type="application/json" id="cirrt-scene">(.*?)</script>', text, re.S)
    if not match:
        raise Failure(f"{page}: no scene in the page")
    return json.loads(match.group(1))


def end_position(scene):
    """The trajectory's end, from its last segment's position polynomial (evaluated here, not by the viewer)."""
    s = scene["trajectory"]["segments"][-1]
    tau = s["t1"] - s["t0"]
    return np.array([sum(c[k] * tau ** k for k in range(6)) for c in s["c"]])


def magenta(image):
    mask = (image[:, :, 0] > 200) & (image[:, :, 1] < 70) & (image[:, :, 2] > 200)
    return mask


def plasma_pixels(image):
    colours = np.concatenate([np.linspace(PLASMA[k], PLASMA[k + 1], 8, endpoint=False) for k in range(len(PLASMA) - 1)])
    flat = image.reshape(-1, 3)
    step = max(1, len(flat) // 400000)
    sample = flat[::step]
    distance = np.min(np.linalg.norm(sample[:, None, :] - colours[None, :, :], axis=2), axis=1)
    return int(np.count_nonzero(distance < 12)) * step


def check(page, runs, obstacles, screenshot_path, timings, points_above=None, switch_to_boxes=False):
    failures = []
    scene = scene_of(page)
    counts = {k: scene["world"][k]["count"] for k in ("boxes", "rotated_boxes", "spheres")}
    expected_instances = sum(counts.values()) + (1 if scene["world"]["hulls"]["count"] > 0 else 0)
    profile = tempfile.mkdtemp(prefix="cirrt_viewer_test_")
    tools = DevTools(profile)
    try:
        targets = tools.send("Target.getTargets", session=False)["targetInfos"]
        page_target = next(t for t in targets if t["type"] == "page")
        tools.session = tools.send("Target.attachToTarget", {"targetId": page_target["targetId"], "flatten": True},
                                   session=False)["sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            tools.send(domain + ".enable")
        tools.send("Emulation.setDeviceMetricsOverride", {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1,
                                                          "mobile": False})
        url = "file://" + os.path.abspath(page) + (f"#points-above={points_above}" if points_above is not None else "")
        tools.send("Page.navigate", {"url": url})
        started = time.time()
        deadline = started + 300  # (generous: a loaded 2-core machine renders the hall in software)
        while not tools.evaluate("!!(window.cirrtViewer && window.cirrtViewer.ready && window.cirrtViewer.frames() > 0)"):
            if time.time() > deadline:
                raise Failure("the viewer did not report ready and drawn within 300 s")
            tools.drain(0.5)
        timings["ready"] = time.time() - started  # loaded, parsed, built and drawn once
        timings["frame"] = sorted(tools.evaluate("cirrtViewer.renderMilliseconds()") for _ in range(3))[1]
        tools.drain(1.0)
        if screenshot_path:  # what a person sees: with the panel
            with open(screenshot_path, "wb") as f:
                f.write(tools.screenshot(canvas_only=False)[0])
        png, first = tools.screenshot()
        distinct = len(np.unique(first.reshape(-1, 3)[::7], axis=0))
        if distinct < 50 or first.std() < 5:
            failures.append(f"the screenshot looks blank: {distinct} distinct colours, std {first.std():.1f}")
        trajectory_pixels = plasma_pixels(first)
        if scene["trajectory"]["segments"] and trajectory_pixels < 200:
            failures.append(f"only {trajectory_pixels} pixels of the trajectory's colours (plasma)")
        before = magenta(first)
        if scene["trajectory"]["segments"] and before.sum() < 10:
            failures.append(f"the vehicle is not on the screen: {before.sum()} magenta pixels")
        instances = tools.evaluate("cirrtViewer.obstacleInstances()")
        if instances != expected_instances:
            failures.append(f"the viewer drew {instances} obstacle instances, the scene holds {expected_instances}")
        held = sum(counts.values()) + scene["world"]["hulls"]["count"]
        if obstacles is not None and held != obstacles:
            failures.append(f"the scene holds {held} obstacles, the world has {obstacles}")
        if len(scene["runs"]) != runs:
            failures.append(f"the scene holds {len(scene['runs'])} executed paths, expected {runs}")
        if scene["trajectory"]["segments"]:
            start = np.array(tools.evaluate("cirrtViewer.vehicle()"))
            frames = tools.evaluate("cirrtViewer.frames()")
            tools.evaluate("(() => { const s = document.getElementById('time'); s.value = s.max;"
                           " s.dispatchEvent(new Event('input', {bubbles: true})); })()")
            deadline = time.time() + 300
            while tools.evaluate("cirrtViewer.frames()") <= frames:
                if time.time() > deadline:
                    raise Failure("no frame drawn after the slider moved")
                tools.drain(0.2)
            tools.drain(0.5)
            end = np.array(tools.evaluate("cirrtViewer.vehicle()"))
            expected = end_position(scene)
            if np.linalg.norm(end - expected) > 1e-4:
                failures.append(f"after the slider's end the vehicle is at {end}, the trajectory ends at {expected}")
            if np.linalg.norm(end - start) < 1e-3:
                failures.append(f"the slider did not move the vehicle ({start} -> {end})")
            _, second = tools.screenshot()
            after = magenta(second)
            if after.sum() < 10:
                failures.append("the vehicle is not on the screen at the trajectory's end")
            elif before.sum() >= 10:
                moved = np.linalg.norm(np.argwhere(after).mean(axis=0) - np.argwhere(before).mean(axis=0))
                if moved < 10:
                    failures.append(f"the vehicle moved {moved:.1f} pixels on the screen when the slider moved")
        if switch_to_boxes:  # a map drawn as points: switch to boxes
            if not tools.evaluate("!!document.getElementById('as-boxes')"):
                raise Failure("the map is not drawn as points: no switch to boxes")
            frames = tools.evaluate("cirrtViewer.frames()")
            tools.evaluate("document.getElementById('as-boxes').click()")
            deadline = time.time() + 300
            while tools.evaluate("cirrtViewer.frames()") <= frames:
                if time.time() > deadline:
                    raise Failure("no frame drawn after switching the map to boxes")
                tools.drain(0.5)
            if tools.evaluate("cirrtViewer.obstacleInstances()") != expected_instances:
                failures.append("after switching the map to boxes the viewer draws "
                                f"{tools.evaluate('cirrtViewer.obstacleInstances()')} obstacles")
        failures += errors_of(tools.events)
    finally:
        tools.close()
        shutil.rmtree(profile, ignore_errors=True)
    return failures


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("page")
    parser.add_argument("--runs", type=int, default=0)
    parser.add_argument("--obstacles", type=int)
    parser.add_argument("--points-above", type=int)
    parser.add_argument("--switch-to-boxes", action="store_true")
    parser.add_argument("--screenshot")
    args = parser.parse_args(argv[1:])
    try:
        timings = {}
        failures = check(args.page, args.runs, args.obstacles, args.screenshot, timings, args.points_above,
                         args.switch_to_boxes)
    except (Failure, OSError, ValueError, StopIteration) as e:
        failures = [f"{type(e).__name__}: {e}"]
    for f in failures:
        print(f"viewer_page_test: {args.page}: {f}", file=sys.stderr)
    if not failures:
        print(f"viewer_page_test: {args.page}: drawn, slider moves the vehicle, no console errors "
              f"(first frame {timings['ready']:.1f} s after the page was opened, then {timings['frame']:.0f} ms a "
              f"frame: median of 3)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
