"""Animated plans: ``plan.gif`` (two robots on Γ, the state moving in X beside) and
``krobots_plan.gif`` (k robots on Γ, the plan's steps on a timeline below).

Both are drawn the same way: the static picture once, then per frame the moving artists (the
robots, their letters, the title with t and the step) blitted onto a copy of it.
"""

from __future__ import annotations

import dataclasses
import os
from pathlib import Path
from typing import Any

import numpy as np

from .._steps import MAIN, STEP_NAMES
from . import _draw as draw
from . import _geometry as geo
from ._scene import K_SAMPLE_PAIR, SAMPLE_PAIR, k_sample_case, sample_case, steps_at

__all__ = ["animate_plan", "animate_plan_k", "PlanFrames", "plan_frames", "KFrames",
           "krobot_frames", "krobots_plan_gif", "STEP_WORDS"]

STEP_WORDS = ("retract onto G", "to a vertex of G", "a route in G", "from a vertex of G",
              "from G to P_f")
"""What the k-robot planner's steps preliminary, first, main, third, final do, in words."""

_SHORT_STEP_NAMES = ("prelim.", "1st", "main", "3rd", "final")
"""Step names on the timeline (the title names the current step in full)."""

_HOLD_MS = 1200
"""Display time of the first and last frames."""


def animate_plan(path: str | os.PathLike, frames: int = 80, dpi: int = 88,
                 pair: tuple[str, str] = SAMPLE_PAIR, frame_ms: int = 90) -> Path:
    """Write an animated GIF of the plan of ``pair`` (default the sample case of Figures 32–41).

    Frame k shows the path of ``wedgejax.plan_paths`` at t = k/(frames − 1) (t by travelled
    length); the first and last frames are held longer. Left: Γ with robots A ▲ and B ■; right:
    the flat picture of X with N, the path so far and the current state.

    Args:
        path: the GIF file to write.
        frames: number of frames (samples of the path).
        dpi: resolution of the frames.
        pair: (P_i, P_f) as text, ``"A=c:θ,B=c:θ"`` with circles from 1.
        frame_ms: display time of one frame, in milliseconds.

    Returns:
        The path written.

    Raises:
        ValueError: a configuration of ``pair`` does not parse or is invalid.
    """
    return _save_gif(plan_frames(pair, frames, dpi).images, path, frame_ms)


@dataclasses.dataclass(frozen=True, eq=False)
class PlanFrames:
    """The frames of :func:`animate_plan`.

    Attributes:
        images: the frames (PIL images, 64 colours).
        t: ``(F,)`` the path parameter of each frame.
        titles: the title text of each frame (t and the step named).
        figure: the matplotlib ``Figure`` the frames were drawn from (its last frame).
    """

    images: list
    t: np.ndarray
    titles: list[str]
    figure: Any


def plan_frames(pair: tuple[str, str] = SAMPLE_PAIR, frames: int = 80, dpi: int = 88
                ) -> PlanFrames:
    """The frames of :func:`animate_plan` (see :class:`PlanFrames`)."""
    from ..planners import plan_paths

    case = sample_case(pair)
    samples = plan_paths(case.start, case.goal, num_samples=frames)
    circle, angle = np.asarray(samples.circle), np.asarray(samples.angle, float)
    t = np.linspace(0.0, 1.0, frames)
    steps = [STEP_NAMES[int(s)] for s in steps_at(case.t_edges, case.step, t)]
    images, titles, fig = _frames(circle, angle, t, steps, pair, case.plan.n_circles, dpi)
    return PlanFrames(images, t, titles, fig)


def _save_gif(images: list, path: str | os.PathLike, frame_ms: int) -> Path:
    """Save the frames as a looping GIF, the first and last held for ``_HOLD_MS``."""
    durations = [frame_ms] * len(images)
    durations[0] = durations[-1] = _HOLD_MS
    path = Path(path)
    images[0].save(path, save_all=True, append_images=images[1:], duration=durations, loop=0,
                   optimize=True)
    return path


def _freeze(fig, canvas, title):
    """Draw the static picture once with its layout fixed and the title left out; return it."""
    canvas.draw()
    fig.set_layout_engine("none")
    title.set_animated(True)
    canvas.draw()
    return canvas.copy_from_bbox(fig.bbox)


def _robot_artists(ax, colors, markers, letters: str, size: float = 12) -> tuple[list, list]:
    """Animated marker and letter artists of the robots (placed by :func:`_show_robots`)."""
    dots = [ax.plot([], [], markers[r], ms=size, color=colors[r], mec="white", zorder=8,
                    animated=True)[0] for r in range(len(letters))]
    names = [ax.text(0, 0, letters[r], fontsize=10, fontweight="bold", color=colors[r],
                     ha="center", va="center", zorder=9, animated=True)
             for r in range(len(letters))]
    return dots, names


def _show_robots(ax, dots, names, circle, angle, n: int, offsets) -> None:
    """Move each robot's marker to its point of Γ (circles, angles ``(k,)``), its letter to the
    point plus ``offsets[r]``, and draw both."""
    for r in range(len(dots)):
        xy = geo.gamma_xy(circle[r], angle[r], n)
        dots[r].set_data([xy[0]], [xy[1]])
        names[r].set_position(xy + offsets[r])
        ax.draw_artist(dots[r])
        ax.draw_artist(names[r])


def _grab(canvas):
    """The canvas as a 64-colour frame."""
    from PIL import Image

    rgba = np.asarray(canvas.buffer_rgba())
    return Image.fromarray(rgba[..., :3]).quantize(colors=64, method=2)


def _frames(circle: np.ndarray, angle: np.ndarray, t: np.ndarray, steps: list[str],
            pair: tuple[str, str], n_circles: int, dpi: int) -> tuple[list, list[str], Any]:
    """The GIF's frames: a static picture drawn once, the moving artists blitted on a copy;
    with the title of each frame and the figure."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    from .._network import network

    net = network(n_circles)
    fig = Figure(figsize=(8.0, 4.2), dpi=dpi, layout="constrained")
    canvas = FigureCanvasAgg(fig)
    ax_g, ax_x = fig.subplots(1, 2)
    draw.gamma(ax_g, net.n)
    draw.flat(ax_x, net.n, labels=False)
    draw.network_flat(ax_x, net, color=draw.KIND_COLOR["faint"], lw=1.4)
    draw.flat_path(ax_x, circle, angle, color="#fda4af", lw=1.2, arrow=False, zorder=4)
    title = fig.suptitle(f"P_i = {pair[0]}  →  P_f = {pair[1]}", fontsize=10)
    background = _freeze(fig, canvas, title)
    markers, names = _robot_artists(ax_g, draw.ROBOT_COLOR, draw.ROBOT_MARKER, "AB")
    state = ax_x.plot([], [], "o", ms=8, color="#e11d48", mec="white", zorder=9,
                      animated=True)[0]
    offsets = (np.array([0.0, 0.26]), np.array([0.0, -0.26]))
    images, titles = [], []
    for k in range(len(t)):
        canvas.restore_region(background)
        _show_robots(ax_g, markers, names, circle[k], angle[k], net.n, offsets)
        for piece in geo.flat_pieces(circle[: k + 1], angle[: k + 1]):
            line = ax_x.plot(piece[:, 0], piece[:, 1], color="#e11d48", lw=2.0, zorder=7,
                             animated=True)[0]
            ax_x.draw_artist(line)
            line.remove()
        state.set_data(*[[c] for c in geo.flat_xy(circle[k], angle[k])])
        ax_x.draw_artist(state)
        title.set_text(f"P_i = {pair[0]}  →  P_f = {pair[1]}    t = {t[k]:.2f}  ({steps[k]} step)")
        fig.draw_artist(title)
        images.append(_grab(canvas))
        titles.append(title.get_text())
    return images, titles, fig


# -- k robots --------------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True, eq=False)
class KFrames:
    """The frames of a k-robot animation and where each robot was drawn in them.

    Attributes:
        images: the frames (PIL images, 64 colours).
        t: ``(F,)`` the path parameter of each frame.
        circle, angle: ``(F, k)`` the sampled configuration of each frame (``sample_k``).
        data_xy: ``(F, k, 2)`` each robot marker's position as drawn, in Γ's plane coordinates.
        pixel_xy: ``(F, k, 2)`` the same in image pixels (column, row from the top).
        marker_px: the markers' diameter in pixels.
        titles: the title text of each frame (t and the step named).
        figure: the matplotlib ``Figure`` the frames were drawn from (its last frame).
    """

    images: list
    t: np.ndarray
    circle: np.ndarray
    angle: np.ndarray
    data_xy: np.ndarray
    pixel_xy: np.ndarray
    marker_px: float
    titles: list[str]
    figure: Any


def animate_plan_k(path: str | os.PathLike, pair: tuple[str, str] = K_SAMPLE_PAIR,
                   n_circles: int = 3, frames: int = 72, dpi: int = 80,
                   frame_ms: int = 110) -> Path:
    """Write an animated GIF of the k-robot plan of ``pair`` (default :data:`K_SAMPLE_PAIR`).

    Frame j shows ``krobots.sample_k(plan, frames)`` at t = j/(frames − 1) (t by travelled
    length): Γ with each robot's marker and letter (Okabe–Ito colours), the whole path of each
    robot faint, P_i and P_f hollow and faded; below, the plan's steps on a timeline with the
    current t. The title names t and the step. The first and last frames are held longer.

    Args:
        path: the GIF file to write.
        pair: (P_i, P_f) as text, ``"A=c:θ,B=c:θ,C=c:θ"`` with circles from 1.
        n_circles: n.
        frames: number of frames (samples of the path), ≥ 2.
        dpi: resolution of the frames.
        frame_ms: display time of one frame, in milliseconds.

    Returns:
        The path written.

    Raises:
        ValueError: a configuration of ``pair`` does not parse, is invalid, or has no path.
    """
    return _save_gif(krobot_frames(pair, n_circles, frames, dpi).images, path, frame_ms)


def _k_layout(dpi: int):
    """Figure, canvas, Γ axes and timeline axes of the k-robot animation."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 6.0), dpi=dpi, layout="constrained")
    canvas = FigureCanvasAgg(fig)
    ax_g, ax_t = fig.subplots(2, 1, height_ratios=(1, 0.09))
    return fig, canvas, ax_g, ax_t


def _k_background(ax_g, ax_t, case, dense, n: int) -> None:
    """The static part: Γ, each robot's whole path (faint), P_i and P_f, legend, timeline."""
    from matplotlib.lines import Line2D

    k = dense.circle.shape[-1]
    draw.gamma(ax_g, n)
    circle, angle = np.asarray(dense.circle), np.asarray(dense.angle, float)
    for r in range(k):
        draw.gamma_trail(ax_g, circle, angle, r, n, color=draw.K_ROBOT_COLOR[r], lw=2.0,
                         arrow=False, offset=0.045 * (r - (k - 1) / 2))
    ends: list[tuple[Any, dict[str, Any]]] = [(case.start, dict(mfc="none", alpha=0.9)),
                                              (case.goal, dict(alpha=0.3))]
    for cfg, style in ends:
        for r in range(k):
            xy = geo.gamma_xy(int(cfg.circle[r]), float(cfg.angle[r]), n)
            ax_g.plot(*xy, draw.K_ROBOT_MARKER[r], ms=10, color=draw.K_ROBOT_COLOR[r], mew=1.4,
                      zorder=7, **style)
    handles = [Line2D([], [], ls="none", marker=draw.K_ROBOT_MARKER[r], ms=9,
                      color=draw.K_ROBOT_COLOR[r], mec="white") for r in range(k)]
    labels = [f"robot {draw.LETTERS[r]} (faint: its whole path)" for r in range(k)]
    handles += [Line2D([], [], ls="none", marker="o", ms=9, mfc="none", color="#334155"),
                Line2D([], [], ls="none", marker="o", ms=9, alpha=0.3, color="#334155")]
    labels += ["start P_i (hollow)", "goal P_f (faded)"]
    ax_g.legend(handles, labels, loc="upper left", fontsize=8.5, frameon=False,
                bbox_to_anchor=(-0.02, 1.02), handletextpad=0.3, labelspacing=0.35)
    _timeline(ax_t, case)


def _timeline(ax, case) -> None:
    """The plan's steps along t ∈ [0, 1], one coloured band per step, named inside."""
    for s in np.unique(case.step):
        on = np.flatnonzero((case.step == s) & (np.diff(case.t_edges) > 0))
        if len(on) == 0:
            continue
        lo, hi = case.t_edges[on[0]], case.t_edges[on[-1] + 1]
        ax.axvspan(lo, hi, color=draw.STEP_COLOR[s], alpha=0.3, lw=0)
        ax.text((lo + hi) / 2, 0.5, _SHORT_STEP_NAMES[s], ha="center", va="center",
                fontsize=8, color="#0f172a", clip_on=True)
    ax.set_xlim(0, 1)
    ax.set_ylim(0, 1)
    ax.set_yticks([])
    ax.set_xticks([0, 0.25, 0.5, 0.75, 1.0])
    ax.tick_params(labelsize=8, length=2, pad=1)
    ax.set_xlabel("t (fraction of the travelled length)", fontsize=8.5, labelpad=1)


def _label_offsets(circle, angle, n: int) -> list[np.ndarray]:
    """Where each robot's letter goes (:func:`draw.letter_offset`)."""
    return [draw.letter_offset(geo.gamma_xy(int(c), float(a) % 1.0, n), int(c), r, n, 0.3)
            for r, (c, a) in enumerate(zip(circle, angle, strict=True))]


def _k_title(pair: tuple[str, str], t: float, step: int) -> str:
    return (f"P_i = {pair[0]}  →  P_f = {pair[1]}\n"
            f"t = {t:.2f}   {STEP_NAMES[step]} step: {STEP_WORDS[step]}")


def krobot_frames(pair: tuple[str, str] = K_SAMPLE_PAIR, n_circles: int = 3, frames: int = 72,
                  dpi: int = 80) -> KFrames:
    """The frames of :func:`animate_plan_k`, with where each robot was drawn (see
    :class:`KFrames`)."""
    from ..krobots import sample_k

    case = k_sample_case(pair, n_circles)
    samples = sample_k(case.plan, frames)
    circle, angle = np.asarray(samples.circle), np.asarray(samples.angle, float)
    t = np.linspace(0.0, 1.0, frames)
    steps = steps_at(case.t_edges, case.step, t)
    k = circle.shape[-1]
    fig, canvas, ax_g, ax_t = _k_layout(dpi)
    _k_background(ax_g, ax_t, case, sample_k(case.plan, 8 * frames + 1), n_circles)
    title = fig.suptitle(_k_title(pair, 0.0, int(steps[0])), fontsize=10)
    cursor = ax_t.axvline(0.0, color="#0f172a", lw=2.0, animated=True)
    background = _freeze(fig, canvas, title)
    dots, names = _robot_artists(ax_g, draw.K_ROBOT_COLOR, draw.K_ROBOT_MARKER,
                                 draw.LETTERS[:k])
    images, data_xy, pixel_xy, titles = [], [], [], []
    height = canvas.get_width_height()[1]
    for j in range(frames):
        canvas.restore_region(background)
        _show_robots(ax_g, dots, names, circle[j], angle[j], n_circles,
                     _label_offsets(circle[j], angle[j], n_circles))
        cursor.set_xdata([t[j], t[j]])
        ax_t.draw_artist(cursor)
        title.set_text(_k_title(pair, t[j], int(steps[j])))
        fig.draw_artist(title)
        images.append(_grab(canvas))
        xy = np.array([np.ravel(d.get_data()) for d in dots], float)
        px = ax_g.transData.transform(xy)
        data_xy.append(xy)
        pixel_xy.append(np.stack([px[:, 0], height - px[:, 1]], -1))
        titles.append(title.get_text())
    size = dots[0].get_markersize() * dpi / 72
    return KFrames(images, t, circle, angle, np.array(data_xy), np.array(pixel_xy), size, titles,
                   fig)


def krobots_plan_gif(path: str | os.PathLike) -> str:
    """Write ``krobots_plan.gif`` (:func:`animate_plan_k` of :data:`K_SAMPLE_PAIR`); return
    its note: the domain and the vertices of G that the route joins, and its number of edges."""
    from .._explain import DOMAIN_NAMES
    from ..krobots import describe_vertex

    animate_plan_k(path)
    case = k_sample_case()
    p, k = case.plan, int(case.start.angle.shape[-1])
    moves = int(np.sum((case.step == MAIN) & (np.diff(case.t_edges) > 0)))
    u_i, u_f = (describe_vertex(int(u), p.n_circles, k) for u in np.asarray(p.vertices))
    return (f"P_i = {K_SAMPLE_PAIR[0]}, P_f = {K_SAMPLE_PAIR[1]} (krobots.plan_k, domain "
            f"{DOMAIN_NAMES[int(p.domain)]}′); the route in G: {moves} edges from [{u_i}] to "
            f"[{u_f}]")
