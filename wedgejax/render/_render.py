"""``render_figures``: draw the registry's figures headlessly (Agg) into files, plus the index page
that states the command used, the animation of the sample plan and the figures of k robots."""

from __future__ import annotations

import os
import shlex
import textwrap
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

from ._registry import EXTRA_FIGURES, FIGURES, ExtraSpec, FigureSpec, figure_spec

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["render_figures", "render_figure", "build_figure", "render_extra", "write_index",
           "figures_command", "FORMATS"]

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
    fig, note = build_figure(spec)
    description = f"Figure {spec.number}. {spec.caption}. {note}"
    fig.savefig(path, format=fmt, dpi=dpi, metadata=_metadata(fmt, spec.caption, description))
    return note


def build_figure(spec: FigureSpec | ExtraSpec) -> tuple[Figure, str]:
    """Draw one picture of the registry (a paper's figure or a picture beyond the paper's) into
    a new figure on an Agg canvas, as :func:`render_figure` and :func:`render_extra` save it.

    Args:
        spec: a :data:`FIGURES` entry, or an :data:`EXTRA_FIGURES` entry that is not animated.

    Returns:
        The figure (title and note drawn, not saved) and its note.

    Raises:
        ValueError: ``spec`` is an animation (it is written as frames, not one figure).
    """
    if isinstance(spec, ExtraSpec):
        if spec.animated:
            raise ValueError(f"{spec.stem} is an animation, not one figure")
        return _build(spec.draw, spec.size, None)
    # mathtext sets the subscript of \bigvee below it; {\bigvee}_3 puts it beside, as in TeX.
    title = spec.tex.replace(r"\bigvee_", r"{\bigvee}_")
    return _build(spec.draw, spec.size, f"Figure {spec.number}. {title}")


def _build(draw, size: tuple[float, float], title: str | None) -> tuple[Figure, str]:
    """Draw into a new figure (``title`` as its title unless None) with the note under it;
    return the figure and the note."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=size, layout="constrained")
    FigureCanvasAgg(fig)
    note = draw(fig)
    if title is not None:
        fig.suptitle(title, fontsize=12)
    fig.supxlabel(textwrap.fill(note, width=int(size[0] * 16)), fontsize=7.5,
                  style="italic", color="#334155")
    # Constrained layout places a legend anchored outside an equal-aspect axes by where the
    # axes were before its pass (Figure 6's legend would touch the note): one pass here, so the
    # draw that saves the figure finds the legend settled.
    engine = fig.get_layout_engine()
    if engine is not None:
        engine.execute(fig)
    return fig, note


def extra_path(spec: ExtraSpec, out: str | os.PathLike, fmt: str = "png") -> Path:
    """Where a figure beyond the paper's goes in ``out``: ``<stem>.gif`` for an animation,
    else ``<stem>.<fmt>``."""
    return Path(out) / f"{spec.stem}.{'gif' if spec.animated else fmt}"


def render_extra(spec: ExtraSpec, out: str | os.PathLike, fmt: str = "png", dpi: int = 100
                 ) -> tuple[Path, str]:
    """Draw one figure beyond the paper's (:data:`EXTRA_FIGURES`) into the folder ``out``.

    A picture is drawn headlessly with its own title, the note under it and the caption in the
    file's metadata (as :func:`render_figure`); an animation is written as a GIF.

    Args:
        spec: the registry entry.
        out: the output folder.
        fmt: a picture's format, ``"png"``, ``"pdf"`` or ``"svg"``.
        dpi: a picture's resolution (an animation has its own).

    Returns:
        The path written and the figure's note.
    """
    path = extra_path(spec, out, fmt)
    if spec.animated:
        return path, spec.draw(path)
    fig, note = build_figure(spec)
    fig.savefig(path, format=fmt, dpi=dpi,
                metadata=_metadata(fmt, spec.caption, f"{spec.caption}. {note}"))
    return path, note


def figures_command(out: str | os.PathLike, only: Iterable[int] | None = None, fmt: str = "png",
                    dpi: int = 100, gif: bool | None = None, index: bool | None = None,
                    extras: bool | None = None) -> str:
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
        extras: whether the figures of k robots were requested (None: the default).

    Returns:
        One line of shell or Python text.
    """
    numbers = None if only is None else [int(k) for k in only]
    if dpi == 100 and gif is None and index is None and extras is None:
        words = ["wedgejax", "figures", "--out", shlex.quote(os.fspath(out))]
        if numbers is not None:
            words += ["--only", ",".join(map(str, numbers))]
        if fmt != "png":
            words += ["--format", fmt]
        return " ".join(words)
    args = [repr(os.fspath(out))]
    for name, value, default in (("only", numbers, None), ("fmt", fmt, "png"), ("dpi", dpi, 100),
                                 ("gif", gif, None), ("index", index, None),
                                 ("extras", extras, None)):
        if value != default:
            args.append(f"{name}={value!r}")
    return f"wedgejax.render_figures({', '.join(args)})"


def write_index(out: str | os.PathLike, notes: dict[int, str], fmt: str = "png",
                gif: bool = True, command: str | None = None,
                extras: dict[str, str] | None = None) -> Path:
    """Write the index page ``README.md`` in ``out``: every figure drawn, with its caption and note.

    Args:
        out: the folder that holds the figures (the page links to them by file name).
        notes: figure number → the note its drawing returned; only these figures are listed.
        fmt: the format of the figure files, for the links.
        gif: link ``plan.gif`` (the animated sample plan) at the top.
        command: the command that produced the files, stated on the page (default
            :func:`figures_command` of ``out``, the listed figures and ``fmt``).
        extras: stem → note of the figures of k robots drawn (:data:`EXTRA_FIGURES`), listed
            after the paper's.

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
    lines += _extra_lines(extras or {}, fmt)
    path = out / INDEX_NAME
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


def _extra_lines(extras: dict[str, str], fmt: str) -> list[str]:
    """The index page's section on the figures of k robots drawn (stem → note)."""
    specs = [spec for spec in EXTRA_FIGURES if spec.stem in extras]
    if not specs:
        return []
    lines = ["## Beyond the paper: k robots", "",
             "Drawn from `wedgejax.krobots` (robots A, B, C, … in colour-blind-safe colours).", ""]
    for spec in specs:
        name = extra_path(spec, "", fmt).name
        lines += [f"### {spec.caption}", "", f"![{spec.caption}]({name})", "",
                  extras[spec.stem], ""]
    return lines


def _draw_all(out: Path, specs, fmt: str, dpi: int, gif: bool, extras: bool, steps):
    """Draw the paper's figures ``specs``, ``plan.gif`` and the figures of k robots, as asked,
    reporting each to ``steps``; return (paths written, notes by number, notes by stem)."""
    written, notes, extra_notes = [], {}, {}
    for spec in specs:
        steps.start(spec.stem)
        path = out / f"{spec.stem}.{fmt}"
        notes[spec.number] = render_figure(spec, path, fmt, dpi)
        written.append(path)
        steps.update(path.name)
    if gif:
        from ._animate import animate_plan

        steps.start(GIF_NAME)
        written.append(animate_plan(out / GIF_NAME))
        steps.update(GIF_NAME)
    for extra in EXTRA_FIGURES if extras else ():
        steps.start(extra.stem)
        path, extra_notes[extra.stem] = render_extra(extra, out, fmt, dpi)
        written.append(path)
        steps.update(path.name)
    return written, notes, extra_notes


def render_figures(out: str | os.PathLike, only: Iterable[int] | None = None, fmt: str = "png",
                   dpi: int = 100, progress: bool = True, gif: bool | None = None,
                   index: bool | None = None, extras: bool | None = None) -> list[Path]:
    """Render the paper's figures headlessly into ``out`` as ``figNN_<slug>.<fmt>``.

    Every figure is drawn from the library's computed objects (the network, the homotopy traces,
    the chain, the zigzag circle, the sample plan); the index page states the command that made
    it (:func:`figures_command`).

    Args:
        out: output folder (created with its parents).
        only: figure numbers to draw (default all 41).
        fmt: ``"png"``, ``"pdf"`` or ``"svg"``.
        dpi: resolution of raster output.
        progress: show progress: a bar on a terminal, one line per figure otherwise.
        gif: also write ``plan.gif``, the animation of the sample plan (default: when drawing
            all figures).
        index: also write ``README.md``, the index page (default: when drawing all figures).
        extras: also draw the figures of k robots, :data:`EXTRA_FIGURES` (``krobots_graph``
            in ``fmt``, ``krobots_plan.gif``; default: when drawing all figures).

    Returns:
        The paths written: the figures in the order drawn, then ``plan.gif``, then the figures
        of k robots, then the index.

    Raises:
        ValueError: ``fmt`` is not one of :data:`FORMATS`, or a number of ``only`` is not a
            figure of the paper (1 … 41).
    """
    from .._progress import Steps

    if fmt not in FORMATS:
        raise ValueError(f"format must be one of {FORMATS}, got {fmt!r}")
    specs = FIGURES if only is None else tuple(figure_spec(int(k)) for k in only)
    everything = only is None
    flags = {"gif": gif, "index": index, "extras": extras}
    gif, index, extras = (everything if v is None else v for v in flags.values())
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    todo = len(specs) + int(gif) + len(EXTRA_FIGURES) * int(extras)
    with Steps(todo, "figures", enabled=progress) as steps:
        written, notes, extra_notes = _draw_all(out, specs, fmt, dpi, gif, extras, steps)
    if index:
        given = {k: None if v is None or v == everything else v for k, v in flags.items()}
        command = figures_command(out, None if everything else [s.number for s in specs], fmt,
                                  dpi, given["gif"], given["index"], extras=given["extras"])
        written.append(write_index(out, notes, fmt, gif=gif, command=command,
                                   extras=extra_notes))
    return written
