"""The Python package plans as the command line does: for the same problem, planner, seed and iteration budget
the plan file is the same bytes, the summary line the same text, and the samples the CSV's numbers."""
import csv
import json

import numpy as np
import pytest

import cirrt

# CIRRTstar (its own generator) and an OMPL planner (OMPL's global seed, set again by each seeded plan())
CASES = [("tunnel.cfg", "cirrtstar", 2000), ("hysst_tunnel.cfg", "cirrtstar", 1500), ("tunnel.cfg", "cerrtstar", 800),
         ("gap.cfg", "geometric_rrt", 3000)]


@pytest.mark.parametrize("config,planner,iterations", CASES)
def test_plan_file_is_the_command_lines(configs, cirrt_plan, tmp_path, config, planner, iterations):
    json_path, csv_path = tmp_path / "plan.json", tmp_path / "plan.csv"
    run = cirrt_plan(configs / config, "--planner", planner, "--seed", 7, "--time", 600, "--iterations", iterations,
                     "--json", json_path, "--csv", csv_path, "--quiet")
    assert run.returncode in (0, 1), run.stderr
    problem = cirrt.Problem.load(str(configs / config))
    plan = problem.plan(planner, time=600, seed=7, iterations=iterations)

    assert plan.to_json() == json_path.read_text()
    assert plan.summary == run.stdout.strip()
    assert plan.exact == (run.returncode == 0)
    figures = plan.figures
    assert figures["status"] == run.stdout.split()[1]
    assert f"nodes={figures['nodes']}" in run.stdout

    # samples against the C++ CSV (written with 17 significant digits: equal to the last bit)
    samples = plan.trajectory.sample(0.01)
    with open(csv_path) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(samples["t"])
    table = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    np.testing.assert_array_equal(samples["t"], table["t"])
    for key, columns in (("p", "xyz"), ("v", ("vx", "vy", "vz")), ("a", ("ax", "ay", "az")), ("j", ("jx", "jy", "jz"))):
        names = columns if key != "p" else list(columns)
        np.testing.assert_array_equal(samples[key], np.column_stack([table[n] for n in names]))
    np.testing.assert_array_equal(samples["thrust"], table["thrust"])
    np.testing.assert_array_equal(samples["body_rate_bound"], table["body_rate_bound"])
    np.testing.assert_array_equal(samples["segment"], table["segment"].astype(int))
    np.testing.assert_array_equal(samples["collision"], table["collision"].astype(int))


def test_error_messages_are_the_command_lines(cirrt_plan, tmp_path, configs):
    bad = tmp_path / "bad.cfg"
    bad.write_text((configs / "tunnel.cfg").read_text().replace("velocity.max = 3", "velocity.max = fast"))
    (tmp_path / "tunnel.yaml").write_text((configs / "tunnel.yaml").read_text())
    run = cirrt_plan(bad)
    assert run.returncode == 2
    with pytest.raises(ValueError) as error:
        cirrt.Problem.load(str(bad))
    assert run.stderr.strip() == "cirrt_plan: " + str(error.value)
    assert "velocity.max" in str(error.value) and "'fast'" in str(error.value) and "line " in str(error.value)

    run = cirrt_plan(tmp_path / "missing.cfg")
    with pytest.raises(ValueError) as error:
        cirrt.Problem.load(str(tmp_path / "missing.cfg"))
    assert run.returncode == 2 and run.stderr.strip() == "cirrt_plan: " + str(error.value)
