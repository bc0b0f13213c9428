"""``plan.gif``: the two robots moving on Γ along the sample plan, the state moving in X beside."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from .._planner import STEP_NAMES
from . import _draw as draw
from . import _geometry as geo
from ._scene import SAMPLE_PAIR, sample_case

__all__ = ["animate_plan"]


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
    from .._planner import plan_paths

    case = sample_case(pair)
    samples = plan_paths(case.start, case.goal, num_samples=frames)
    circle, angle = np.asarray(samples.circle), np.asarray(samples.angle, float)
    t = np.linspace(0.0, 1.0, frames)
    segment = np.clip(np.searchsorted(case.t_edges, t, side="right") - 1, 0, len(case.step) - 1)
    steps = [STEP_NAMES[int(case.step[segment[k]])] for k in range(frames)]
    images = _frames(circle, angle, t, steps, pair, case.plan.n_circles, dpi)
    durations = [frame_ms] * frames
    durations[0] = durations[-1] = 1200
    path = Path(path)
    images[0].save(path, save_all=True, append_images=images[1:], duration=durations, loop=0,
                   optimize=True)
    return path


def _frames(circle: np.ndarray, angle: np.ndarray, t: np.ndarray, steps: list[str],
            pair: tuple[str, str], n_circles: int, dpi: int) -> list:
    """The GIF's frames: a static picture drawn once, the moving artists blitted on a copy."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from PIL import Image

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
    canvas.draw()
    fig.set_layout_engine("none")
    title.set_animated(True)
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    markers = [ax_g.plot([], [], draw.ROBOT_MARKER[r], ms=12, color=draw.ROBOT_COLOR[r],
                         mec="white", zorder=8, animated=True)[0] for r in range(2)]
    names = [ax_g.text(0, 0, "AB"[r], fontsize=10, fontweight="bold", color=draw.ROBOT_COLOR[r],
                       ha="center", va="center", zorder=9, animated=True) for r in range(2)]
    state = ax_x.plot([], [], "o", ms=8, color="#e11d48", mec="white", zorder=9,
                      animated=True)[0]
    images = []
    for k in range(len(t)):
        canvas.restore_region(background)
        for r in range(2):
            xy = geo.gamma_xy(circle[k, r], angle[k, r], net.n)
            markers[r].set_data([xy[0]], [xy[1]])
            names[r].set_position(xy + (0.0, 0.26 if r == 0 else -0.26))
            ax_g.draw_artist(markers[r])
            ax_g.draw_artist(names[r])
        for piece in geo.flat_pieces(circle[: k + 1], angle[: k + 1]):
            line = ax_x.plot(piece[:, 0], piece[:, 1], color="#e11d48", lw=2.0, zorder=7,
                             animated=True)[0]
            ax_x.draw_artist(line)
            line.remove()
        state.set_data(*[[c] for c in geo.flat_xy(circle[k], angle[k])])
        ax_x.draw_artist(state)
        title.set_text(f"P_i = {pair[0]}  →  P_f = {pair[1]}    t = {t[k]:.2f}  ({steps[k]} step)")
        fig.draw_artist(title)
        rgba = np.asarray(canvas.buffer_rgba())
        images.append(Image.fromarray(rgba[..., :3]).quantize(colors=64, method=2))
    return images
