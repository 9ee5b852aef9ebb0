"""Every document the repository refers to is in the repository.

A reader who clones the repository must be able to follow each reference. So:
- no file outside docs/ cites the specification that lived outside the repository (its
  four-letter name, see EXTERNAL_CITATION, followed by a section mark, a section number, "section",
  "decision" or ".md");
- every `docs/<name>.md §N[.M]` reference names a file of the repository and a numbered
  heading of it (`## N. ...`, `### N.M ...`); inside docs/<name>.md a bare `§N.M` is a
  reference to its own headings;
- every path of the repository a docs/ page names in backticks exists, and the functions it
  names there (`solver/x.py: name, other`) are defined in that file.

"The repository's files" are those git tracks plus the untracked ones it does not ignore
(`git ls-files --cached --others --exclude-standard`), so a new page counts before its commit.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# the word, then what makes it a citation of that document (written so this file has none)
EXTERNAL_CITATION = re.compile(r"\bS[P]EC\b(?:\.md\b|\s*(?:§|sections?\b|decision\b|\d))")
DOC_REF = re.compile(r"\bdocs/([A-Za-z0-9_-]+\.md)((?:\s*(?:,|and|or|/)?\s*§\d+(?:\.\d+)*)*)")
SECTION = re.compile(r"§(\d+(?:\.\d+)*)")
HEADING = re.compile(r"^#{1,6}\s+(\d+(?:\.\d+)*)\.?\s", re.MULTILINE)
# a section mark not right after a document name (within a docs page: its own sections)
BARE_SECTION = re.compile(r"(?<![.\w])(?<!md )§(\d+(?:\.\d+)*)")
PATH_REF = re.compile(
    r"`((?:solver|workflow|config|reports|tests|docs|benchmarks|profiles)/[\w./-]*)"
    r"(?::\s*([\w, ]+))?`")


def repository_files(root: Path = REPO) -> list[str]:
    """Tracked files plus untracked files that are not ignored, relative to `root`."""
    if shutil.which("git") is None or not (root / ".git").exists():
        pytest.skip("not a git checkout")
    out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                         cwd=root, capture_output=True, check=True).stdout
    return sorted({p for p in out.decode("utf-8").split("\0") if p and (root / p).is_file()})


def read_text(path: Path) -> str | None:
    """The file as text, or None for a binary file."""
    data = path.read_bytes()
    if b"\0" in data:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


def external_spec_references(files, root: Path = REPO) -> list[str]:
    """`path:line: text` of every citation of the outside specification, docs/ excepted."""
    found = []
    for name in files:
        if name.startswith("docs/"):
            continue
        text = read_text(root / name)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            if EXTERNAL_CITATION.search(line):
                found.append(f"{name}:{number}: {line.strip()}")
    return found


def headings(text: str) -> set[str]:
    """The section numbers of a Markdown page's numbered headings."""
    return set(HEADING.findall(text))


def broken_doc_references(files, root: Path = REPO) -> list[str]:
    """`path:line: problem` for every docs/<name>.md reference to a missing file or section,
    and every bare § in a docs page that is not one of its own headings."""
    present = set(files)
    sections = {}
    for name in files:
        if name.startswith("docs/") and name.endswith(".md"):
            sections[name] = headings(read_text(root / name) or "")
    problems = []
    for name in files:
        text = read_text(root / name)
        if text is None:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            where = f"{name}:{number}"
            for match in DOC_REF.finditer(line):
                doc = f"docs/{match[1]}"
                if doc not in present:
                    problems.append(f"{where}: {doc} is not a file of the repository")
                    continue
                for section in SECTION.findall(match[2]):
                    if section not in sections[doc]:
                        problems.append(f"{where}: {doc} has no section {section}")
            if name in sections:
                for section in BARE_SECTION.findall(DOC_REF.sub("", line)):
                    if section not in sections[name]:
                        problems.append(f"{where}: §{section} is not a section of this page")
    return problems


def broken_path_references(files, root: Path = REPO) -> list[str]:
    """`path:line: problem` for every repository path a docs page names that does not exist
    (results/ and other outputs are not named with these prefixes) and every function it names
    in that file that the file does not define."""
    present = set(files)
    problems = []
    for name in files:
        if not (name.startswith("docs/") and name.endswith(".md")):
            continue
        for number, line in enumerate((read_text(root / name) or "").splitlines(), 1):
            for match in PATH_REF.finditer(line):
                path, names = match[1].rstrip("/"), match[2]
                is_dir = any(f.startswith(path + "/") for f in present)
                if path not in present and not is_dir:
                    problems.append(f"{name}:{number}: {path} is not in the repository")
                    continue
                if names and not is_dir:
                    source = read_text(root / path) or ""
                    for symbol in (s.strip() for s in names.split(",") if s.strip()):
                        if not re.search(rf"^\s*(?:def|class)\s+{symbol}\b|^{symbol}\s*=",
                                         source, re.MULTILINE):
                            problems.append(f"{name}:{number}: {path} defines no {symbol}")
    return problems


@pytest.fixture(scope="module")
def files():
    return repository_files()


def test_no_reference_to_the_outside_specification(files):
    found = external_spec_references(files)
    assert not found, ("references to a specification that is not in the repository "
                       "(cite docs/MODEL.md §N.M or the thesis's own numbers):\n"
                       + "\n".join(found))


def test_doc_references_name_existing_files_and_sections(files):
    problems = broken_doc_references(files)
    assert not problems, "\n".join(problems)


def test_docs_name_existing_paths_and_functions(files):
    problems = broken_path_references(files)
    assert not problems, "\n".join(problems)


def test_the_model_description_is_part_of_the_repository(files):
    assert "docs/MODEL.md" in files
    assert {"1", "2.1", "9.3", "10.2"} <= headings((REPO / "docs/MODEL.md").read_text("utf-8"))


# ------------------------------------------------------------------ the checks themselves
def _scratch(tmp_path, pages):
    for name, text in pages.items():
        (tmp_path / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / name).write_text(text, encoding="utf-8")
    return sorted(pages)


def test_the_checks_find_what_they_are_for(tmp_path):
    # the citations are assembled, so that this file itself cites nothing
    word, docs = "SP" + "EC", "docs" + "/"
    files = _scratch(tmp_path, {
        "docs/MODEL.md": "## 1. One\n### 1.2 Two\nSee §1.2 and §7.\n"
                         "[`solver/a.py: here, gone`] [`solver/missing.py`]\n",
        "solver/a.py": f"# {word} §3.5\n# {word} section 2\n# {word}.md\n"
                       f"# {docs}MODEL.md §1.2 and §1.3, {docs}NOPE.md §1\n_{word}IAL = 1\n"
                       f"MAP_{word}S = []\ndef here():\n    pass\n",
    })
    assert [r.split(":")[1] for r in external_spec_references(files, tmp_path)] == ["1", "2", "3"]
    problems = broken_doc_references(files, tmp_path)
    assert any("§7 is not a section" in p for p in problems)
    assert any(f"{docs}MODEL.md has no section 1.3" in p for p in problems)
    assert any(f"{docs}NOPE.md is not a file" in p for p in problems)
    assert not any("1.2" in p for p in problems)
    paths = broken_path_references(files, tmp_path)
    assert any("solver/a.py defines no gone" in p for p in paths)
    assert any("solver/missing.py is not in the repository" in p for p in paths)
    assert not any("here" in p for p in paths)
