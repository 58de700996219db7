"""The README's Python example runs as written (from the repository's root, as the README's paths assume)."""
import os
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_the_readme_example_runs(monkeypatch, tmp_path):
    text = README.read_text()
    section = text[text.index("## Using cirrt from Python"):text.index("## Using cirrt from C++")]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) == 1
    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.chdir(README.parent)
    code = blocks[0].replace('plan.save("plan.json")', f'plan.save({str(tmp_path / "plan.json")!r})')
    namespace = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert namespace["plan"].exact and os.path.exists(tmp_path / "plan.json")
