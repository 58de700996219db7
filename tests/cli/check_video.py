#!/usr/bin/python3
"""Checks a flight video of cirrt_simulate --video against the simulation's JSON (cirrt.simulation.v1).

Usage: check_video.py VIDEO.mp4 SIM.json [--fps F] [--speed S]

- the video has the frames the first run's duration gives: one every S/F simulated seconds (defaults 30 and 0.5,
  the tool's), counted by ffprobe;
- 640 x 480 frames, none of eight spread over the video blank (many distinct colours, not one grey);
- each executed contact of the first run is flashed: the frame at its time is far redder than the frames half a
  second away from every contact.
Exit status 0 when every check holds, 1 otherwise (the failures printed)."""
import argparse
import json
import math
import subprocess
import sys

import numpy as np

WIDTH, HEIGHT = 640, 480


def frame_count(video):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames,width,height", "-of", "csv=p=0", video],
                         check=True, capture_output=True, text=True).stdout.strip()
    width, height, frames = (int(x) for x in out.split(","))
    return width, height, frames


def frame(video, index):
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", video, "-vf", f"select=eq(n\\,{index})", "-frames:v", "1",
                          "-f", "rawvideo", "-pix_fmt", "rgb24", "-"], check=True, capture_output=True).stdout
    if len(raw) != WIDTH * HEIGHT * 3:
        raise ValueError(f"frame {index}: {len(raw)} bytes")
    return np.frombuffer(raw, dtype=np.uint8).reshape(HEIGHT, WIDTH, 3).astype(float)


def redness(image):
    """The share of red pixels (the contact flash's sphere, lit and blended: pink to red). The scene has no other
    red: grey-blue obstacles, a blue plan, an orange path (r > g + 30, but b far below g)."""
    r, g, b = image[..., 0], image[..., 1], image[..., 2]
    return float(np.mean((r > 120) & (r > g + 30) & (r > b + 25) & (b > g - 25)))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("video")
    parser.add_argument("simulation")
    parser.add_argument("--fps", type=float, default=30.0)
    parser.add_argument("--speed", type=float, default=0.5)
    args = parser.parse_args(argv[1:])
    with open(args.simulation, encoding="utf-8") as f:
        run = json.load(f)["runs"][0]
    failures = []
    width, height, frames = frame_count(args.video)
    if (width, height) != (WIDTH, HEIGHT):
        failures.append(f"frames of {width} x {height}, expected {WIDTH} x {HEIGHT}")
    step = args.speed / args.fps
    expected = math.floor(run["duration"] / step) + 1
    if abs(frames - expected) > 1:  # (the first sample is one control step after 0)
        failures.append(f"{frames} frames, the run's {run['duration']} s at {step} s a frame gives {expected}")
    for k in np.linspace(0, frames - 1, 8).astype(int):
        image = frame(args.video, int(k))
        distinct = len(np.unique(image.reshape(-1, 3)[::13], axis=0))
        if distinct < 100 or image.std() < 10:
            failures.append(f"frame {k} looks blank: {distinct} distinct colours, std {image.std():.1f}")
    contacts = [c["time"] for c in run["contacts"]]
    quiet = [t for t in np.arange(0.0, run["duration"], 0.25) if all(abs(t - c) > 0.5 for c in contacts)]
    calm = max((redness(frame(args.video, int(round(t / step)))) for t in quiet[:3]), default=0.0)
    for c in contacts:
        flash = redness(frame(args.video, min(frames - 1, int(math.ceil(c / step - 1e-9)) + 1)))
        if not (flash > 0.01 and flash > 5 * calm):
            failures.append(f"the contact at {c:.3f} s is not flashed: {100 * flash:.2f} % red pixels against "
                            f"{100 * calm:.2f} % away from contacts")
    for f in failures:
        print(f"check_video: {args.video}: {f}", file=sys.stderr)
    if not failures:
        print(f"check_video: {args.video}: {frames} frames, none blank, {len(contacts)} contact(s) flashed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
