"""What a user reads: the README, docs/, the FMUs' documentation and variable descriptions.

- Nothing points at material a user does not have (the engineers' reference folder, its
  notes file, source constants); every relative link of the README, ARCHITECTURE.md and docs/
  resolves, to a heading of the page when it names one, and every file ARCHITECTURE.md names
  exists.
- The FMU documentation has its contents, the zero-pose drawing, the DH table, the equations
  and the limitations, with every contents entry an anchor of the page.
- docs/README.md lists every page; docs/variables.md and docs/controller.md name every input and
  output of the two FMUs.
- The project has the licence its Cargo.toml declares.
"""
import re
import subprocess
import zipfile
from html.parser import HTMLParser

import pytest

# Things a clone of the project does not contain, so no user text may name them.
NOT_SHIPPED = ["shared/reference", "AM100iB.md", "LINK_ENVELOPES", "validation-tables.csv in shared"]
MARKDOWN_LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def user_markdown(repo_root):
    return [repo_root / "README.md", repo_root / "ARCHITECTURE.md"] + sorted((repo_root / "docs").glob("*.md"))


def fmu_documentation(path):
    with zipfile.ZipFile(path) as z:
        return z.read("documentation/index.html").decode()


def test_user_texts_name_nothing_that_does_not_ship(repo_root, fmu_path, controller_fmu_path, model_description,
                                                    controller_model_description):
    texts = {str(p.relative_to(repo_root)): p.read_text() for p in user_markdown(repo_root)}
    texts["robot FMU documentation"] = fmu_documentation(fmu_path)
    texts["controller FMU documentation"] = fmu_documentation(controller_fmu_path)
    for md in (model_description, controller_model_description):
        for v in md.modelVariables:
            texts[f"description of {v.name}"] = v.description or ""
    found = [(where, bad) for where, text in texts.items() for bad in NOT_SHIPPED if bad in text]
    assert not found, found


def test_relative_links_of_the_readme_and_docs_resolve(repo_root):
    broken = []
    for page in user_markdown(repo_root):
        for target in MARKDOWN_LINK.findall(page.read_text()):
            if "://" in target or target.startswith("#"):
                continue
            path = (page.parent / target.split("#")[0]).resolve()
            if not path.exists():
                broken.append((str(page.relative_to(repo_root)), target))
    assert not broken, broken


def github_anchor(heading):
    """The anchor GitHub gives a Markdown heading: lower case, punctuation but hyphens dropped,
    spaces to hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def test_anchors_of_the_readme_and_docs_links_exist(repo_root):
    """A link to `page.md#part` (or `#part` on the same page) names a heading of that page, so a
    renamed section cannot leave links that land at the top of a page."""
    broken = []
    for page in user_markdown(repo_root):
        for target in MARKDOWN_LINK.findall(page.read_text()):
            if "://" in target or "#" not in target:
                continue
            path, anchor = target.split("#", 1)
            linked = (page.parent / path).resolve() if path else page
            if linked.suffix != ".md" or not linked.exists():
                continue
            headings = re.findall(r"(?m)^#+ (.+)$", linked.read_text())
            if anchor not in {github_anchor(h) for h in headings}:
                broken.append((str(page.relative_to(repo_root)), target))
    assert not broken, broken


# A backticked file or folder name: `src/robot_fmu/mod.rs`, `api.rs`, `build/`, `docs/model.md`.
CODE_PATH = re.compile(r"`([\w.-]+(?:/[\w.-]+)*(?:/|\.(?:rs|py|md|toml|c|sh|json|html)))`")


def test_the_architecture_names_only_files_that_exist(repo_root):
    """ARCHITECTURE.md is a map of the code: every file or folder it names in backticks is a
    tracked path, or the tail of one (`model_description/render.rs`), so the map cannot drift
    from the code without this failing."""
    tracked = subprocess.run(["git", "ls-files"], cwd=repo_root, capture_output=True, text=True,
                             check=True).stdout.split()
    tails = set()
    for path in tracked:
        parts = path.split("/")
        for i in range(len(parts)):
            tails.add("/".join(parts[i:]))
            if i < len(parts) - 1:
                tails.update("/".join(parts[i:j]) + "/" for j in range(i + 1, len(parts)))
    named = set(CODE_PATH.findall((repo_root / "ARCHITECTURE.md").read_text()))
    assert len(named) > 50, f"only {len(named)} paths found: the pattern no longer matches the file"
    inside_the_fmu = {"documentation/index.html"}  # written by the packager into each .fmu
    missing = sorted(p for p in named if p not in tails | inside_the_fmu)
    assert not missing, f"ARCHITECTURE.md names paths that do not exist: {missing}"


class Anchors(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.hrefs, self.h2 = set(), [], []
        self._in_h2 = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "a" and a.get("href", "").startswith("#"):
            self.hrefs.append(a["href"][1:])
        self._in_h2 = tag == "h2"

    def handle_data(self, data):
        if self._in_h2:
            self.h2.append(data.strip())
            self._in_h2 = False


def test_robot_documentation_has_contents_drawing_dh_table_equations_limitations(fmu_path):
    html = fmu_documentation(fmu_path)
    parser = Anchors()
    parser.feed(html)
    for heading in ["Contents", "Overview", "The robot in its zero pose", "Denavit-Hartenberg table", "Dynamics",
                    "Limitations and validity", "Link envelopes", "Conventions", "Parameters", "Outputs"]:
        assert heading in parser.h2, (heading, parser.h2)
    missing = [h for h in parser.hrefs if h not in parser.ids]
    assert not missing, f"contents entries without a section: {missing}"
    assert len(parser.hrefs) >= 12
    svg = html[html.index("<svg"):html.index("</svg>")]
    for label in ["J1 +z", "J2 +y", "J3 -y", "J4 -x", "J5 -y", "J6 -x", "WORLD", "flange"]:
        assert label in svg, label
    assert "<td>q3 = J2 + J3</td>" in html and "<td>-0.615</td>" in html
    assert "(M(theta) + diag(N^2 Jm)) theta_dd" in html


def test_license_is_the_one_cargo_declares(repo_root):
    assert 'license = "MIT"' in (repo_root / "Cargo.toml").read_text()
    text = (repo_root / "LICENSE").read_text()
    assert text.startswith("MIT License") and "WITHOUT WARRANTY OF ANY KIND" in text


def test_every_docs_page_is_in_the_index(repo_root):
    pages = sorted(p.name for p in (repo_root / "docs").glob("*.md") if p.name != "README.md")
    assert len(pages) >= 15, pages
    index = (repo_root / "docs" / "README.md").read_text()
    missing = [page for page in pages if f"({page})" not in index]
    assert not missing, f"docs/README.md does not list {missing}"


def _summary_names(text):
    """Every `name` in backticks in a page's variable tables, with brace groups such as
    tcp.x/y/z expanded (tcp.x, tcp.y, tcp.z), and a token that starts with a dot (`.speed`
    after `reference[i].external.angle`) read on the head of the name before it."""
    names = set()
    head = ""
    for token in re.findall(r"`([^`]+)`", text):
        if token.startswith(".") and head:
            token = head + token
        head, _, tail = token.rpartition(".")
        for part in tail.split("/"):
            names.add(f"{head}.{part}" if head else part)
    return names


def _unnamed_inputs_and_outputs(page, model_description):
    names = _summary_names(page.read_text(encoding="utf-8"))
    return sorted({re.sub(r"\[\d+\]", "[i]", v.name) for v in model_description.modelVariables
                   if v.causality in ("input", "output")} - names)


def test_variables_page_names_every_input_and_output_of_the_robot(repo_root, model_description):
    missing = _unnamed_inputs_and_outputs(repo_root / "docs" / "variables.md", model_description)
    assert not missing, f"docs/variables.md misses {missing}"


def test_controller_page_names_every_input_and_output_of_the_controller(repo_root, controller_model_description):
    missing = _unnamed_inputs_and_outputs(repo_root / "docs" / "controller.md", controller_model_description)
    assert not missing, f"docs/controller.md misses {missing}"
