"""MkDocs hooks of the wedgejax site (``hooks:`` in mkdocs.yml).

- ``on_files``: serve the committed pictures of ``figures/`` under ``figures/`` in the site, so
  pages link to them by a relative path and the repository keeps one copy of each.
- ``on_page_markdown``: expand four markers, so that these pages cannot drift from the code:
  ``<!-- figures-index -->`` (figures.md: every figure of the render registry with its caption
  and the note of its last rendering, read from ``figures/README.md``),
  ``<!-- cli-help -->`` (cli.md: the ``--help`` text of every command, from the argument
  parser), ``<!-- analyzer-results -->`` (analyzer.md: the tables of the committed
  ``experiments/results/analyze_summary.json``) and ``<!-- api-rest -->`` (api.md: a
  reference entry for every name of ``wedgejax.__all__`` that the page does not list by hand).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import logging
import os
import re
import sys
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parent.parent
FIGURES_DIR = ROOT / "figures"
PICTURES = (".png", ".gif", ".svg")
log = logging.getLogger("mkdocs.hooks.wedgejax")

if str(ROOT) not in sys.path:                  # document this checkout, not an installed copy
    sys.path.insert(0, str(ROOT))

# Groups of the figures index: (first number, last number, heading, what the group shows).
GROUPS = (
    (1, 5, "The track and the configuration space",
     "Γ, the product Γ × Γ and its flat picture of n² squares, with the diagonal removed."),
    (6, 19, "The network N and its shape",
     "N inside the flat picture, how H pushes each square onto it, the chain C of its circles "
     "and the bouquet of 19 circles it is homotopy equivalent to."),
    (20, 31, "States of N and the zigzag circle",
     "Cross, cross-center, diagonal and j-states, one example each in N, C and Γ; the "
     "counterclockwise direction; the zigzag circle that the main step follows."),
    (32, 41, "The sample plan, step by step",
     "One fixed pair (P_i, P_f) whose plan uses every kind of step, drawn in X, N, C and Γ."),
)


def on_files(files, config):
    """Add the pictures of ``figures/`` to the site as ``figures/<name>``."""
    for path in sorted(FIGURES_DIR.glob("*")):
        if path.suffix in PICTURES and files.get_file_from_path(f"figures/{path.name}") is None:
            files.append(File.generated(config, f"figures/{path.name}", abs_src_path=str(path)))
    return files


def _notes() -> dict[int, str]:
    """Figure number → note, from the table of the generated ``figures/README.md``."""
    index = FIGURES_DIR / "README.md"
    if not index.exists():
        return {}
    row = re.compile(r"^\| (\d+) \| \[[^\]]*\]\([^)]*\) \| (.*) \|$")
    return {int(m[1]): m[2] for m in map(row.match, index.read_text("utf-8").splitlines()) if m}


def _figures_index() -> str:
    from wedgejax.render._registry import FIGURES

    notes, lines = _notes(), []
    for first, last, heading, text in GROUPS:
        lines += [f"## Figures {first}–{last}: {heading}", "", text, "",
                  "| # | caption | what it shows |", "|---|---|---|"]
        for spec in FIGURES:
            if first <= spec.number <= last:
                link = f"[{spec.caption}](figures/{spec.stem}.png)"
                lines.append(f"| {spec.number} | {link} | {notes.get(spec.number, '')} |")
        lines.append("")
    numbers = sorted(spec.number for spec in FIGURES)
    covered = [k for first, last, *_ in GROUPS for k in range(first, last + 1)]
    if numbers != covered:
        log.warning("figures index: the groups cover %s, the registry has %s", covered, numbers)
    for spec in FIGURES:
        lines += [f"### Figure {spec.number}. {spec.caption}", "",
                  f"![Figure {spec.number}: {spec.caption}](figures/{spec.stem}.png)", ""]
    return "\n".join(lines)


def _cli_help() -> str:
    from wedgejax._cli import build_parser

    os.environ["COLUMNS"] = "96"                # argparse wraps to the terminal width
    parser = build_parser()
    blocks = [("wedgejax", parser.format_help())]
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            blocks += [(f"wedgejax {name}", sub.format_help())
                       for name, sub in action.choices.items()]
    out = []
    for title, text in blocks:
        out += [f"### `{title}`", "", "```text", text.rstrip(), "```", ""]
    return "\n".join(out)


def _api_rest(markdown: str) -> str:
    with contextlib.redirect_stderr(io.StringIO()):
        import wedgejax
    listed = set(re.findall(r"^::: wedgejax\.(\w+)$", markdown, flags=re.M))
    by_hand = {name for names in re.findall(r"<!-- by hand: ([\w ]+) -->", markdown)
               for name in names.split()}
    unknown = sorted((listed | by_hand) - set(wedgejax.__all__))
    # a name documented from the render subpackage covers its top-level export too
    listed |= by_hand | set(re.findall(r"^::: wedgejax\.render\.(\w+)$", markdown, flags=re.M))
    rest = [name for name in wedgejax.__all__ if name not in listed]
    if unknown:
        log.warning("api.md documents names that wedgejax.__all__ does not export: %s", unknown)
    if not rest:
        return ""
    log.info("api.md: adding %d names of wedgejax.__all__: %s", len(rest), rest)
    return "\n".join(["## More names", ""] + [f"::: wedgejax.{name}\n" for name in rest])


SUMMARY = ROOT / "experiments" / "results" / "analyze_summary.json"
GROUP_NAMES = {
    "slice": "flat picture, generic P_f", "node_slice": "flat picture, node-point P_f",
    "random": "uniform over X × X", "vertex": "one robot at v", "cross": "cross-center preimage",
    "steep": "near (v, v)",
}


def _cell(value, spec: str = ",") -> str:
    if value is None:
        return "—"
    return format(value, spec) if isinstance(value, int | float) else str(value)


def _analyzer_results() -> str:
    import json

    if not SUMMARY.exists():
        log.warning("analyzer.md: %s is missing", SUMMARY.relative_to(ROOT))
        return ""
    s = json.loads(SUMMARY.read_text("utf-8"))
    deltas = " and ".join(f"{d:g}" for d in s.get("deltas", ()))
    lines = [
        f"Run: n = {_cell(s.get('n_circles'))}, seed {_cell(s.get('seed'))}, "
        f"{_cell(s.get('dtype'))}, resolution {_cell(s.get('resolution'))}, "
        f"{_cell(s.get('pairs'))} random pairs, {_cell(s.get('targeted'))} targeted pairs per "
        f"group, δ = {deltas}, κ = {_cell(s.get('kappa'), 'g')}, K = "
        f"{_cell(s.get('num_samples'))} samples per path, {_cell(s.get('devices'))} "
        f"{_cell(s.get('backend'))} device(s).", "",
        "| measured | value |", "|---|---|",
        f"| pairs judged | {_cell(s.get('samples'))} |",
        f"| detected discontinuous / predicted (an endpoint with exactly one robot at v) | "
        f"{_cell(s.get('discontinuous'))} / {_cell(s.get('predicted'))} |",
        f"| precision, recall | {_cell(s.get('precision'), 'g')}, {_cell(s.get('recall'), 'g')} |",
        f"| pairs not measured, planner failures | {_cell(s.get('unmeasured'))}, "
        f"{_cell(s.get('planner_failures'))} |",
        f"| largest J/δ at cross-center node points (removable) | "
        f"{_cell(s.get('removable_max_ratio'), '.3g')} |",
        "| largest J/δ with perturbations restricted to U′, V′, W′ | "
        + ", ".join(_cell(s.get(d), ".3g") for d in "UVW") + " |", "",
        "Per group:", "",
        "| group | pairs | directions | discontinuous | predicted | precision | recall | "
        "removable pairs | largest J/δ there |", "|---|---|---|---|---|---|---|---|---|",
    ]
    directions = s.get("directions", {})
    for name, g in s.get("groups", {}).items():
        if name in GROUP_NAMES:
            lines.append(
                f"| `{name}`: {GROUP_NAMES[name]} | {_cell(g.get('samples'))} | "
                f"{_cell(directions.get(name))} | {_cell(g.get('discontinuous'))} | "
                f"{_cell(g.get('predicted'))} | {_cell(g.get('precision'), 'g')} | "
                f"{_cell(g.get('recall'), 'g')} | {_cell(g.get('removable_samples'))} | "
                f"{_cell(g.get('removable_max_ratio'), '.3g')} |")
    lines += ["", "Restricted to one domain (the largest J(δ)/δ, at each δ):", "",
              "| domain | pairs | " + " | ".join(f"δ = {d:g}" for d in s.get("deltas", ()))
              + " |", "|---|---|" + "---|" * len(s.get("deltas", ()))]
    for d in "UVW":
        lines.append(f"| {d}′ | {_cell(s.get(d + '_samples'))} | "
                     + " | ".join(_cell(x, ".3g") for x in s.get(d + "_by_delta", ())) + " |")
    return "\n".join(lines) + "\n"


def on_page_markdown(markdown: str, page, config, files) -> str:
    """Expand the markers of the generated sections."""
    if "<!-- figures-index -->" in markdown:
        markdown = markdown.replace("<!-- figures-index -->", _figures_index())
    if "<!-- cli-help -->" in markdown:
        markdown = markdown.replace("<!-- cli-help -->", _cli_help())
    if "<!-- analyzer-results -->" in markdown:
        markdown = markdown.replace("<!-- analyzer-results -->", _analyzer_results())
    if "<!-- api-rest -->" in markdown:
        markdown = markdown.replace("<!-- api-rest -->", _api_rest(markdown))
    return markdown
