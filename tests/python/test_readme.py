"""The README is the front door: its first FMPy example runs as written, the summary it shows
for build/demo is the one the demo prints, it stays a few screens long, and it leads to every page
of the reference in docs/ (directly or through the index)."""
import io
import pathlib
import re
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"))
import experiment  # noqa: E402

# The README says what the project is, the two commands, what you get, a first run and where to
# read on; the reference lives in docs/. Beyond this it is turning back into the manual.
FRONT_DOOR_LINES = 150


def _readme(repo_root):
    return (repo_root / "README.md").read_text(encoding="utf-8")


def test_readme_fmpy_example_runs(repo_root, fmu_path, model_description):
    text = _readme(repo_root)
    example = text.split("## A first run from FMPy", 1)[1].split("```python", 1)[1].split("```", 1)[0]
    example = example.replace('"target/fmu/FanucAM100iB.fmu"', repr(fmu_path))
    scope = {}
    exec(compile(example, "README example", "exec"), scope)
    result = scope["result"]
    assert result["time"][-1] == float(model_description.defaultExperiment.stopTime)


def test_readme_shows_what_build_demo_prints(repo_root, fmu_path, controller_fmu_path, tmp_path):
    text = _readme(repo_root)
    shown = text.split("`build/demo` ends with", 1)[1].split("```\n", 1)[1].split("```", 1)[0]
    summary = experiment.experiment(fmu_path, 1, controller_fmu_path, out=tmp_path, quiet=True, replay_page=False)
    printed = io.StringIO()
    experiment.print_summary(summary, printed)
    # The last line shown names the files build/demo writes (results/), here in tmp_path.
    assert shown.splitlines()[:-1] == printed.getvalue().splitlines()
    assert shown.splitlines()[-1].startswith("  results in results/experiment01.csv")


def test_readme_is_a_front_door(repo_root):
    text = _readme(repo_root)
    lines = text.count("\n")
    assert lines <= FRONT_DOOR_LINES, f"README.md has {lines} lines: move reference material to docs/"
    headings = re.findall(r"(?m)^## (.+)$", text)
    for heading in ["Two commands", "What you get", "A first run from FMPy", "Where to read on"]:
        assert heading in headings, (heading, headings)
    for command in ["`build/demo`", "`build/test`", "`build/live`"]:
        assert command in text, command


def test_readme_leads_to_every_docs_page(repo_root):
    """Each docs page is linked from the README itself or from docs/README.md, which the README
    links: a page nobody links is a page nobody finds."""
    readme = _readme(repo_root)
    assert "(docs/README.md)" in readme
    index = (repo_root / "docs" / "README.md").read_text(encoding="utf-8")
    unlinked = [p.name for p in sorted((repo_root / "docs").glob("*.md"))
                if p.name != "README.md" and f"(docs/{p.name}" not in readme and f"({p.name})" not in index]
    assert not unlinked, f"docs pages linked from neither README.md nor docs/README.md: {unlinked}"
