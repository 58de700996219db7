"""examples/python/plan_tunnel.py runs: exit 0, the summary and contact lines, and the picture."""
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python" / "plan_tunnel.py"


def test_the_example_plans_and_draws_the_tunnel(tmp_path):
    png = tmp_path / "tunnel.png"
    run = subprocess.run([sys.executable, str(EXAMPLE), "--time", "600", "--iterations", "2000", "--seed", "7",
                          "--output", str(png)],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("tunnel: solved planner=CIRRTstar")
    assert "contact with " in run.stdout and "m/s into the wall" in run.stdout
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
