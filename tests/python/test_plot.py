"""cirrt.plot draws what cirrt_plan --plot draws (the same module, cirrt.plotting)."""
import json

import pytest

import cirrt

matplotlib = pytest.importorskip("matplotlib")
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture(scope="module")
def gap_plan(configs):
    return cirrt.Problem.load(str(configs / "gap.cfg")).plan(seed=2, time=600, iterations=1500)


def test_plot_draws_world_tree_and_trajectory(gap_plan, tmp_path):
    ax = cirrt.plot(gap_plan)
    assert len(ax.patches) >= len(gap_plan.problem.world)  # one patch per obstacle (and the bounds)
    assert ax.collections, "the tree's edges"
    assert "CIRRTstar" in ax.get_title()
    ax.figure.savefig(tmp_path / "gap.png")
    assert (tmp_path / "gap.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    plt.close(ax.figure)


def test_plot_onto_given_axes_and_from_a_plan_file(gap_plan, tmp_path):
    fig, axes = plt.subplots(1, 2)
    assert cirrt.plot(gap_plan, ax=axes[0], title="mine") is axes[0]
    assert axes[0].get_title() == "mine"
    gap_plan.save(str(tmp_path / "plan.json"))
    cirrt.plot(json.loads((tmp_path / "plan.json").read_text()), ax=axes[1])
    assert len(axes[1].patches) == len(axes[0].patches)
    plt.close(fig)


def test_plot_refuses_a_bad_document():
    from cirrt import plotting

    with pytest.raises(plotting.PlanError, match="format"):
        cirrt.plot({"format": "other"})
