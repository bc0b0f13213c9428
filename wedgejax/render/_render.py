"""``render_figures``: draw the registry's figures headlessly (Agg) into files, plus the index page
that states the command used and the animation of the sample plan."""

from __future__ import annotations

import os
import shlex
import textwrap
from collections.abc import Iterable
from pathlib import Path

from ._registry import FIGURES, FigureSpec, figure_spec

__all__ = ["render_figures", "render_figure", "write_index", "figures_command", "FORMATS"]

FORMATS = ("png", "pdf", "svg")
INDEX_NAME = "README.md"
GIF_NAME = "plan.gif"


def _metadata(fmt: str, title: str, description: str) -> dict[str, str]:
    """File metadata carrying the caption: PNG text chunks, PDF info, SVG Dublin Core."""
    key = "Subject" if fmt == "pdf" else "Description"
    return {"Title": title, key: description}


def render_figure(spec: FigureSpec, path: str | os.PathLike, fmt: str = "png", dpi: int = 100
                  ) -> str:
    """Draw one figure of the registry headlessly (Agg canvas) and save it to ``path``.

    The title is the paper's caption, typeset; the note the drawing returns (what it computed) is
    printed under the figure and stored with the caption in the file's metadata (PNG text chunks
    ``Title``/``Description``, PDF ``Title``/``Subject``, SVG Dublin Core).

    Args:
        spec: the registry entry (:data:`FIGURES`, :func:`figure_spec`).
        path: the file to write.
        fmt: ``"png"``, ``"pdf"`` or ``"svg"``.
        dpi: resolution of raster output, in dots per inch.

    Returns:
        The figure's note.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=spec.size, layout="constrained")
    FigureCanvasAgg(fig)
    note = spec.draw(fig)
    # mathtext sets the subscript of \bigvee below it; {\bigvee}_3 puts it beside, as in TeX.
    title = spec.tex.replace(r"\bigvee_", r"{\bigvee}_")
    fig.suptitle(f"Figure {spec.number}. {title}", fontsize=12)
    fig.supxlabel(textwrap.fill(note, width=int(spec.size[0] * 16)), fontsize=7.5,
                  style="italic", color="#334155")
    description = f"Figure {spec.number}. {spec.caption}. {note}"
    fig.savefig(path, format=fmt, dpi=dpi, metadata=_metadata(fmt, spec.caption, description))
    return note


def figures_command(out: str | os.PathLike, only: Iterable[int] | None = None, fmt: str = "png",
                    dpi: int = 100, gif: bool | None = None, index: bool | None = None) -> str:
    """The command that renders figures with these arguments, as the index page states it.

    The ``wedgejax figures`` command line when the arguments are ones it can express (its
    ``--out``, ``--only`` and ``--format`` options, default resolution and outputs), else the
    equivalent :func:`render_figures` call.

    Args:
        out: the output folder, as given.
        only: the figure numbers drawn, or None for all.
        fmt: the file format.
        dpi: the resolution of raster output.
        gif: whether ``plan.gif`` was requested (None: the default).
        index: whether the index page was requested (None: the default).

    Returns:
        One line of shell or Python text.
    """
    numbers = None if only is None else [int(k) for k in only]
    if dpi == 100 and gif is None and index is None:
        words = ["wedgejax", "figures", "--out", shlex.quote(os.fspath(out))]
        if numbers is not None:
            words += ["--only", ",".join(map(str, numbers))]
        if fmt != "png":
            words += ["--format", fmt]
        return " ".join(words)
    args = [repr(os.fspath(out))]
    for name, value, default in (("only", numbers, None), ("fmt", fmt, "png"), ("dpi", dpi, 100),
                                 ("gif", gif, None), ("index", index, None)):
        if value != default:
            args.append(f"{name}={value!r}")
    return f"wedgejax.render_figures({', '.join(args)})"


def write_index(out: str | os.PathLike, notes: dict[int, str], fmt: str = "png",
                gif: bool = True, command: str | None = None) -> Path:
    """Write the index page ``README.md`` in ``out``: every figure drawn, with its caption and note.

    Args:
        out: the folder that holds the figures (the page links to them by file name).
        notes: figure number → the note its drawing returned; only these figures are listed.
        fmt: the format of the figure files, for the links.
        gif: link ``plan.gif`` (the animated sample plan) at the top.
        command: the command that produced the files, stated on the page (default
            :func:`figures_command` of ``out``, the listed figures and ``fmt``).

    Returns:
        The path of the page written.
    """
    out = Path(out)
    if command is None:
        drawn = sorted(notes)
        everything = drawn == [spec.number for spec in FIGURES]
        command = figures_command(out, None if everything else drawn, fmt)
    lines = [
        "# The paper's figures, regenerated",
        "",
        f"Generated by `{command}` from the figure registry "
        "(`wedgejax/render/_registry.py`); numbering and captions follow the paper. Each note "
        "says what the figure computed. Robot A is a triangle ▲, robot B a square ■; in the flat "
        "picture x = robot A, y = robot B.",
        "",
    ]
    if gif:
        lines += ["## The sample plan, animated", "",
                  f"![the sample plan in Γ and in X]({GIF_NAME})", ""]
    lines += ["| # | caption | note |", "|---|---|---|"]
    for spec in FIGURES:
        if spec.number in notes:
            link = f"[{spec.caption}]({spec.stem}.{fmt})"
            lines.append(f"| {spec.number} | {link} | {notes[spec.number]} |")
    lines.append("")
    for spec in FIGURES:
        if spec.number in notes:
            lines += [f"### Figure {spec.number}. {spec.caption}", "",
                      f"![Figure {spec.number}]({spec.stem}.{fmt})", ""]
    path = out / INDEX_NAME
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


def render_figures(out: str | os.PathLike, only: Iterable[int] | None = None, fmt: str = "png",
                   dpi: int = 100, progress: bool = True, gif: bool | None = None,
                   index: bool | None = None) -> list[Path]:
    """Render the paper's figures headlessly into ``out`` as ``figNN_<slug>.<fmt>``.

    Every figure is drawn from the library's computed objects (the network, the homotopy traces,
    the chain, the zigzag circle, the sample plan); the index page states the command that made
    it (:func:`figures_command`).

    Args:
        out: output folder (created with its parents).
        only: figure numbers to draw (default all 41).
        fmt: ``"png"``, ``"pdf"`` or ``"svg"``.
        dpi: resolution of raster output.
        progress: show a tqdm progress bar.
        gif: also write ``plan.gif``, the animation of the sample plan (default: when drawing
            all figures).
        index: also write ``README.md``, the index page (default: when drawing all figures).

    Returns:
        The paths written: the figures in the order drawn, then ``plan.gif``, then the index.

    Raises:
        ValueError: ``fmt`` is not one of :data:`FORMATS`, or a number of ``only`` is not a
            figure of the paper (1 … 41).
    """
    from tqdm.auto import tqdm

    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {FORMATS}, got {fmt!r}")
    specs = FIGURES if only is None else tuple(figure_spec(int(k)) for k in only)
    everything = only is None
    gif = everything if gif is None else gif
    index = everything if index is None else index
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    written, notes = [], {}
    bar = tqdm(total=len(specs) + int(gif), desc="figures", unit="fig", disable=not progress)
    with bar:
        for spec in specs:
            bar.set_postfix_str(spec.stem)
            path = out / f"{spec.stem}.{fmt}"
            notes[spec.number] = render_figure(spec, path, fmt, dpi)
            written.append(path)
            bar.update()
        if gif:
            from ._animate import animate_plan

            bar.set_postfix_str(GIF_NAME)
            written.append(animate_plan(out / GIF_NAME))
            bar.update()
    if index:
        command = figures_command(out, None if everything else [s.number for s in specs], fmt,
                                  dpi, None if gif == everything else gif,
                                  None if index == everything else index)
        written.append(write_index(out, notes, fmt, gif=gif, command=command))
    return written
