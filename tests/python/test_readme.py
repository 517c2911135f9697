"""The README's Python block runs as printed (a user pastes it first)."""
import pathlib
import re

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_the_readme_python_block_runs(tmp_cwd, capsys):
    blocks = re.findall(r"```python\n(.*?)```", README.read_text(), re.S)
    assert len(blocks) == 1
    exec(compile(blocks[0], "README.md", "exec"), {})
    printed = capsys.readouterr().out.split("\n")
    assert printed[0].startswith("True ")        # r.ok
    assert printed[1].startswith("m ")           # the unit of y
    assert printed[2] == "True 3"                # three planned hops of the ODE leg
    assert (tmp_cwd / "slip.csv").exists() and (tmp_cwd / "slip.csv.json").exists()
