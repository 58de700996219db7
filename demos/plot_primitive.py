#!/usr/bin/python3
"""Plots the CSV written by primitive_demo: position, velocity, acceleration, thrust with its limits, and the
body rate with its bound ||j||/f and limit. Usage: plot_primitive.py SAMPLES.csv OUTPUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    source, target = argv[1], argv[2]
    meta = {}
    try:
        with open(source) as f:
            for line in f:
                if not line.startswith("#"):
                    break
                key, _, value = line[1:].strip().partition(" ")
                meta[key] = value
        data = np.genfromtxt(source, delimiter=",", skip_header=len(meta), names=True)
    except (OSError, ValueError) as e:
        print(f"plot_primitive.py: cannot read '{source}': {e}", file=sys.stderr)
        return 2
    t = data["t"]
    fig, axes = plt.subplots(5, 1, figsize=(8, 11), sharex=True)
    for ax, prefix, label in zip(axes[:3], ["p", "v", "a"], ["position (m)", "velocity (m/s)",
                                                           "acceleration (m/s²)"]):
        for axis, color in zip("xyz", ["tab:red", "tab:green", "tab:blue"]):
            ax.plot(t, data[prefix + axis], color=color, label=axis)
        ax.set_ylabel(label)
        ax.legend(loc="upper right", ncol=3, fontsize="small")
        ax.grid(alpha=0.3)
    axes[3].plot(t, data["thrust"], color="black", label="thrust f = ‖a − g‖")
    for key, style in (("fmin", "--"), ("fmax", "--")):
        if key in meta:
            axes[3].axhline(float(meta[key]), color="tab:orange", linestyle=style, label=key)
    axes[3].set_ylabel("thrust (m/s²)")
    axes[3].legend(loc="upper right", fontsize="small")
    axes[3].grid(alpha=0.3)
    axes[4].plot(t, data["body_rate"], color="black", label="body rate ‖j × z‖/f")
    axes[4].plot(t, data["body_rate_bound"], color="tab:purple", linestyle=":", label="bound ‖j‖/f")
    if "wmax" in meta:
        axes[4].axhline(float(meta["wmax"]), color="tab:orange", linestyle="--", label="wmax")
    axes[4].set_ylabel("body rate (rad/s)")
    axes[4].set_xlabel("time (s)")
    axes[4].legend(loc="upper right", fontsize="small")
    axes[4].grid(alpha=0.3)
    fig.suptitle(f"minimum-jerk primitive: T = {float(meta.get('duration', t[-1])):.3g} s, "
                 f"J = {float(meta.get('cost', 'nan')):.4g} m²/s⁵, {meta.get('verdict', '')}")
    fig.tight_layout()
    fig.savefig(target, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
