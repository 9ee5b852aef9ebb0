"""Checks of a rendered report that every report test applies the same way (issue 24): nothing
unchecked in print, no repository file named in the body, no number for an invalid state, and
no figure the save-time legibility check flagged. Each returns what it found ([] when clean), so
a test can assert on it and a negative test can show that it finds a planted defect."""

from __future__ import annotations

import html as htmlmod
import re

# words that mark a text nobody checked; the report must never print them
UNCHECKED = ("TODO", "FIXME", "hypothesis, not yet checked")
# a path or file of the repository: the body names none (the reproducibility appendix does)
REPOSITORY_NAME = re.compile(
    r"(?<![\w.])(?:results|config|solver|workflow|docs|reports|tests|benchmarks)/[\w./<>&;-]*"
    r"|\bSnakefile\b|\b[\w-]+\.(?:py|smk|md|yaml|json)\b|\bMODEL\.md\b")
# the save-time check's warning (workflow/scripts/lib/report/legibility.py: save)
ILLEGIBLE = re.compile(r"warning: figure (\S+) .*? is not legible on A4:((?:\n  .*)*)")


def _text(fragment: str) -> str:
    fragment = re.sub(r"<style.*?</style>", " ", fragment, flags=re.S)
    fragment = re.sub(r"<script.*?</script>", " ", fragment, flags=re.S)
    fragment = re.sub(r'(?:href|src)="data:[^"]*"', "", fragment)   # embedded files and images
    fragment = re.sub(r"<[^>]+>", " ", fragment)
    return re.sub(r"\s+", " ", htmlmod.unescape(fragment))


def body_text(html: str) -> str:
    """The printed text before the reproducibility appendix (the one place that names files)."""
    return _text(html.split('id="app-repro"')[0])


def unchecked_text(html: str) -> list[str]:
    text = _text(html)
    return [text[max(m.start() - 60, 0):m.end() + 60]
            for word in UNCHECKED for m in re.finditer(re.escape(word), text)]


def repository_names(html: str) -> list[str]:
    text = body_text(html)
    # the one download link whose name is a file of the repository: the config file, embedded
    text = re.sub(r"\([\w.-]+\.yaml, \d+ lines\)", "", text)
    return [text[max(m.start() - 50, 0):m.end() + 20] for m in REPOSITORY_NAME.finditer(text)]


def legibility_warnings(output: str) -> list[str]:
    """Every figure the run's save-time legibility check flagged, with its problems."""
    return [f"{m.group(1)}:{m.group(2)}" for m in ILLEGIBLE.finditer(output)]


def dashboard_cells(html: str, table_id: str = "tab-dashboard"):
    """(column titles, {(row label, column title): the cell's first line, without a rank
    mark "#n"}) of a table of vehicles by metric: Table 5.1 or page one's ranking."""
    table = html.split(f'id="{table_id}"')[1].split("</table>")[0]
    heads = [re.sub(r"<[^>]+>", "", h).strip()
             for h in re.findall(r"<th>(.*?)(?:<br>|</th>)", table.split("</thead>")[0])][1:]
    cells = {}
    for row in re.findall(r"<tr><th>(.*?)</th>(.*?)</tr>", table.split("<tbody>")[1], re.S):
        label = htmlmod.unescape(re.sub(r"<[^>]+>", "", row[0])).strip()
        values = re.findall(r'<td class="n">(.*?)</td>', row[1], re.S)
        for head, value in zip(heads, values, strict=True):
            first = re.sub(r"<[^>]+>", "", re.split(r"<br>", value)[0])
            cells[(label, head)] = re.sub(r"\s*#\d+$", "", htmlmod.unescape(first).strip())
    return heads, cells


def dashboard_against_states(html: str, metric_rows: list[dict], plan: dict,
                             table_id: str = "tab-dashboard"):
    """Table 5.1 (or page one's ranking) cell by cell against results/tables/metrics.csv:
    (cells checked, cells whose state is invalid, the cells that print a number for an invalid
    state or none for a valid one)."""
    from lib.report.metrics_table import metric_table_index

    index = metric_table_index(metric_rows)
    heads, cells = dashboard_cells(html, table_id)
    titles = {m["title"]: m["name"] for m in plan["dashboard_metrics"]}
    labels = {htmlmod.unescape(v): k for k, v in plan["labels"].items()}
    wrong, invalid = [], 0
    for (label, head), text in cells.items():
        metric = index[(labels[label.rstrip("≈").strip()], titles[head])]
        if metric["value"] is None:
            invalid += 1
            if text != "–":
                wrong.append((label, head, text, "a number for an invalid state"))
        elif not re.fullmatch(r"-?[0-9]+(\.[0-9]+)?", text):
            wrong.append((label, head, text, "no number for a valid state"))
    return len(cells), invalid, wrong
