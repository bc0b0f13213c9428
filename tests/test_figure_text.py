"""Every text of every figure the package renders lies inside its figure and overlaps no other
text: the paper's figures and the pictures beyond them (the registry), the frames of the
animations, and the analyzer's maps of two and three robots.

:func:`text_problems` draws a figure (Agg) and checks the window extents of its drawn texts:
titles, suptitles, axis and tick labels, legend texts, annotations, texts in tables and insets.
The default suite checks the figures that are quick to draw and the three-robot proof picture;
the sweep over all of them is marked slow.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
from collections.abc import Callable, Iterator
from unittest import mock

import numpy as np
import pytest
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.transforms import Bbox

TOLERANCE_PX = 1.0
"""Slack in display pixels (0.72 pt at 100 dpi), both for a text's reach past the figure's edge
and for the overlap of two texts. A text's extent is its font's line box (ascent to descent,
side bearings), a little larger than its ink, and Agg puts glyphs on whole pixels: boxes that
touch by a pixel (adjacent tick labels, the stacked lines of a legend) do not collide on the
page. A true overlap is wider and taller than this."""


@dataclasses.dataclass(frozen=True)
class Placed:
    """A drawn text and the part of its window extent that shows (its clip box applied)."""

    text: Text
    box: Bbox

    def __str__(self) -> str:
        words = " ".join(self.text.get_text().split())
        words = words if len(words) <= 70 else words[:67] + "..."
        ax = self.text.axes
        where = f" in axes {ax.get_title()[:40]!r}" if ax is not None and ax.get_title() else ""
        x0, y0, x1, y1 = self.box.extents
        return (f"{type(self.text).__name__} {words!r}{where} at "
                f"[{x0:.1f}, {y0:.1f}, {x1:.1f}, {y1:.1f}] px")


@contextlib.contextmanager
def _recording_draws() -> Iterator[dict[int, Bbox]]:
    """The window extents of the Text artists drawn inside the block, by id, taken as each is
    drawn (a 3D text has its projected position only while it is drawn); a text drawn on a
    box (``bbox=``, e.g. a white rounded patch) takes up its box too."""
    drawn: dict[int, Bbox] = {}
    original = Text.draw

    def draw(self, renderer, *args, **kwargs):
        out = original(self, renderer, *args, **kwargs)
        if self.get_visible() and self.get_text():
            box = self.get_window_extent(renderer)
            patch = self.get_bbox_patch()
            if patch is not None and patch.get_visible():
                box = Bbox.union([box, patch.get_window_extent(renderer)])
            drawn[id(self)] = box
        return out

    with mock.patch.object(Text, "draw", draw):
        yield drawn


def placed_texts(fig: Figure) -> list[Placed]:
    """Draw ``fig`` and return its visible, non-empty texts with their shown extents.

    The figure is drawn as saving draws it (layout engine included) with its canvas's renderer
    (Agg), but without rasterizing: ``fig.draw_without_rendering()``, a third of the time of
    ``fig.canvas.draw()`` on the analyzer's maps, with the same extents. The texts are those of
    ``fig.findobj(Text)`` that are visible, not blank, and drawn: an axis keeps spare tick
    objects (reused when the ticks change) and tick labels past the view limits, which carry
    text but are not drawn. Each extent is the one the text had when drawn
    (``get_window_extent``). A text clipped to its axes (``clip_on``) shows only inside its clip
    box; one clipped away entirely is left out.
    """
    with _recording_draws() as drawn:
        fig.draw_without_rendering()
    placed = []
    for text in fig.findobj(Text):
        box = drawn.get(id(text))
        if box is None or not (text.get_visible() and text.get_text().strip()):
            continue
        clip = text.get_clip_box() if text.get_clip_on() else None
        if clip is not None:
            box = Bbox.intersection(box, clip)
            if box is None:
                continue
        placed.append(Placed(text, box))
    return placed


def text_problems(fig: Figure, tolerance: float = TOLERANCE_PX) -> list[str]:
    """What is wrong with the placement of ``fig``'s texts, in words (empty when nothing is).

    (a) A text whose extent reaches more than ``tolerance`` pixels past the figure's edge
    (clipped in the saved file); (b) two texts whose extents overlap by more than ``tolerance``
    pixels both across and up. A text containing another counts as an overlap too: no figure
    puts a text inside another's box by design.

    Args:
        fig: a figure on an Agg canvas (it is drawn).
        tolerance: slack in display pixels (:data:`TOLERANCE_PX`).

    Returns:
        One line per problem, naming the texts and their boxes in display pixels.
    """
    placed = placed_texts(fig)
    frame = fig.bbox
    problems = []
    for p in placed:
        past = max(frame.x0 - p.box.x0, p.box.x1 - frame.x1, frame.y0 - p.box.y0,
                   p.box.y1 - frame.y1)
        if past > tolerance:
            problems.append(f"outside the figure [0, 0, {frame.x1:.0f}, {frame.y1:.0f}] by "
                            f"{past:.1f} px: {p}")
    if len(placed) < 2:
        return problems
    x0, y0, x1, y1 = np.array([p.box.extents for p in placed]).T
    wide = np.minimum(x1[:, None], x1[None]) - np.maximum(x0[:, None], x0[None])
    high = np.minimum(y1[:, None], y1[None]) - np.maximum(y0[:, None], y0[None])
    for i, j in zip(*np.nonzero(np.triu((wide > tolerance) & (high > tolerance), 1)),
                    strict=True):
        problems.append(f"overlap of {wide[i, j]:.1f} × {high[i, j]:.1f} px: {placed[i]} and "
                        f"{placed[j]}")
    return problems


def assert_texts_fit(fig: Figure, name: str) -> None:
    """Fail, naming the figure, when :func:`text_problems` finds anything."""
    problems = text_problems(fig)
    assert not problems, f"{name}: {len(problems)} text problem(s):\n  " + "\n  ".join(problems)


# -- the figures -----------------------------------------------------------------------------------

def _registry_figure(spec) -> Figure:
    from wedgejax.render._render import build_figure

    return build_figure(spec)[0]


def _animation_figure(frames) -> Figure:
    """An animation's figure with its moving texts drawn (as in its last frame) and the title
    that is widest on any frame: the frames are blitted, so the title and the robots' letters
    are animated artists, which a plain draw leaves out."""
    fig = frames.figure
    renderer = fig.canvas.get_renderer()
    [title] = [t for t in fig.texts if t.get_text() == frames.titles[-1]]
    widths = []
    for text in frames.titles:
        title.set_text(text)
        widths.append(title.get_window_extent(renderer).width)
    title.set_text(frames.titles[int(np.argmax(widths))])
    for text in fig.findobj(Text):
        text.set_animated(False)
    return fig


def _plan_animation() -> Figure:
    from wedgejax.render._animate import plan_frames

    return _animation_figure(plan_frames())           # every frame of plan.gif: every step


def _krobots_animation() -> Figure:
    from wedgejax.render._animate import krobot_frames

    return _animation_figure(krobot_frames())


# The analyzer's maps, from the synthetic slices of tests/test_render.py (no planning); for three
# robots the slice of ``wedgejax analyze --robots 3``: A and B vary, C fixed.

ZOOMED = 60
"""Samples per square side of the slices of the detection and proof maps: enough for the
magnified window (4 · ``maps.ZOOM_SAMPLES``), whose title and legend entry are texts too."""


def _three_robot_images(resolution: int, node: bool = False) -> tuple[dict, str]:
    """A synthetic slice of three robots (A, B vary, C fixed) and its goal as text: a jump
    exactly where A or B is at v."""
    from wedgejax.analysis import slice_configs, slice_grid
    from wedgejax.krobots import parse_k

    generic, special, fixed = slice_configs(3, 3)
    goal = special if node else generic
    start, _, valid = slice_grid(parse_k(goal), resolution, 3,
                                 start=parse_k(f"A=1:0.1,B=1:0.2,{fixed}"))
    valid = np.asarray(valid)
    predicted = valid & np.any(np.asarray(start.angle)[:, :2] == 0, -1)
    side = 3 * resolution
    images = {"jump": np.where(valid, np.where(predicted, 0.8, 2e-4), np.nan),
              "detected": predicted, "predicted": predicted,
              "domain": np.where(valid, predicted + float(node), np.nan)}
    return {k: v.reshape(side, side) for k, v in images.items()}, goal


@functools.cache
def _map_inputs(robots: int) -> dict:
    """Images, goals, summary and slice axes of the maps of two or three robots."""
    import test_render as tr

    from wedgejax.analysis import SliceAxes, slice_configs
    from wedgejax.analysis._job import scaling_pairs
    from wedgejax.render import maps

    summary = tr._summary(tr._slice())
    summary = tr._with_groups(summary, summary["samples"] // 2)
    names = list(scaling_pairs(robots))
    summary["scaling"] = {"deltas": [1e-1, 1e-2, 1e-3, 1e-4], "jump": {
        name: [1.0] * 4 if k == 0 else [0.2, 0.02, 2e-3, 2e-4] for k, name in enumerate(names)}}
    if robots == 2:
        images = {"slice": maps.slice_images(tr._slice(), 8),
                  "node_slice": maps.slice_images(tr._slice(node=True), 8),
                  "zoomed": maps.slice_images(tr._slice(resolution=ZOOMED), ZOOMED)}
        goals = {"slice": tr.GOAL, "node_slice": tr.NODE, "zoomed": tr.GOAL}
        return dict(images=images, goals=goals, summary=summary, axes=None)
    summary["n_robots"] = robots
    images, goals = {}, {}
    for name, resolution, node in (("slice", 8, False), ("node_slice", 8, True),
                                   ("zoomed", ZOOMED, False)):
        images[name], goals[name] = _three_robot_images(resolution, node)
    axes = SliceAxes((0, 1), slice_configs(robots, 3)[2])
    return dict(images=images, goals=goals, summary=summary, axes=axes)


def _map(robots: int, which: str) -> Figure:
    from wedgejax.render import maps

    m = _map_inputs(robots)
    images, goals, summary, axes = m["images"], m["goals"], m["summary"], m["axes"]
    if which == "jump":
        return maps.jump_figure(images["slice"], summary, 3, goals["slice"], axes)
    if which == "detected":
        return maps.detection_figure(images["zoomed"], 3, goals["zoomed"], summary, axes)
    if which == "domains":
        pair = ("slice", "node_slice")
        return maps.domains_figure({k: images[k] for k in pair}, {k: goals[k] for k in pair},
                                   summary, 3, axes)
    if which == "scaling":
        return maps.scaling_figure(summary)
    return maps.proof_figure(images["zoomed"], summary, 3, goals["zoomed"], axes)


def _cases() -> dict[str, Callable[[], Figure]]:
    """Every figure the package renders, by name, as a function that builds it (not saved)."""
    from wedgejax.render._registry import EXTRA_FIGURES, FIGURES

    cases: dict[str, Callable[[], Figure]] = {
        spec.stem: functools.partial(_registry_figure, spec) for spec in FIGURES}
    cases.update({spec.stem: functools.partial(_registry_figure, spec)
                  for spec in EXTRA_FIGURES if not spec.animated})
    cases["plan.gif"] = _plan_animation
    cases["krobots_plan.gif"] = _krobots_animation
    for robots in (2, 3):
        for which in ("jump", "detected", "domains", "scaling", "proof"):
            name = f"analyzer_{which}" + ("" if robots == 2 else f"_k{robots}")
            cases[name] = functools.partial(_map, robots, which)
    return cases


CASES = _cases()

QUICK = ("fig06_network", "fig13_chain", "fig16_horizontal_vertical", "fig17_teardrop",
         "analyzer_scaling_k3", "analyzer_proof_k3")
"""Figures checked in the default suite: some that draw in a fraction of a second without
planning (Figure 6 has a legend below an equal-aspect axes, which the layout settles late) and
the three-robot proof picture, whose panel titles are the widest."""


def test_every_figure_is_checked():
    from wedgejax.render import maps
    from wedgejax.render._registry import EXTRA_FIGURES, FIGURES
    from wedgejax.render._render import GIF_NAME, extra_path

    names = {spec.stem for spec in FIGURES} | {GIF_NAME}
    names |= {extra_path(spec, "").name if spec.animated else spec.stem for spec in EXTRA_FIGURES}
    stems = [name.removesuffix(".png") for name in maps._ABOUT]
    names |= {*stems, *(f"{stem}_k3" for stem in stems)}
    assert set(CASES) == names
    assert set(QUICK) <= names


@pytest.mark.parametrize("name", QUICK)
def test_texts_fit_in_quick_figures(name):
    assert_texts_fit(CASES[name](), name)


@pytest.mark.slow
@pytest.mark.parametrize("name", list(CASES))
def test_texts_fit_in_every_figure(name):
    assert_texts_fit(CASES[name](), name)


# -- the check itself ------------------------------------------------------------------------------

def _figure(size=(3.0, 2.0)) -> Figure:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    fig = Figure(figsize=size, dpi=100)
    FigureCanvasAgg(fig)
    return fig


def test_check_passes_a_tidy_figure():
    fig = _figure()
    ax = fig.add_subplot()
    ax.plot([0, 1], [0, 1], label="a line")
    ax.set_title("title")
    ax.legend()
    fig.tight_layout()
    assert text_problems(fig) == []
    texts = {p.text.get_text() for p in placed_texts(fig)}
    assert {"title", "a line", "0.0", "1.0"} <= texts


def test_check_finds_clipped_and_overlapping_texts():
    fig = _figure()
    fig.text(0.9, 0.5, "past the right edge")
    fig.text(0.1, 0.2, "first", fontsize=12)
    fig.text(0.12, 0.21, "second", fontsize=12)
    fig.text(0.1, 0.8, " ")                                          # blank: not a text
    fig.text(0.1, 0.9, "hidden", visible=False)
    problems = text_problems(fig)
    assert len(problems) == 2, problems
    assert problems[0].startswith("outside the figure [0, 0, 300, 200] by ")
    assert "'past the right edge'" in problems[0]
    assert problems[1].startswith("overlap of ") and "'first'" in problems[1]
    assert "'second'" in problems[1]
    with pytest.raises(AssertionError, match=r"the name: 2 text problem\(s\)"):
        assert_texts_fit(fig, "the name")


def test_check_takes_the_shown_part_of_clipped_and_3d_texts():
    fig = _figure()
    ax = fig.add_subplot(1, 2, 1)
    ax.set_axis_off()
    ax.text(5.0, 0.5, "clipped away", clip_on=True)                  # outside its axes
    ax.text(0.9, 0.5, "cut at the axes' edge, far past the figure's", clip_on=True)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    ax3.set_axis_off()
    ax3.text(0.5, 0.5, 0.5, "3D", ha="center")
    texts = {p.text.get_text(): p.box for p in placed_texts(fig)}
    assert "clipped away" not in texts
    assert texts["cut at the axes' edge, far past the figure's"].x1 <= ax.bbox.x1 + 1e-9
    assert fig.bbox.x1 / 2 < texts["3D"].x0 < fig.bbox.x1           # where it is drawn
    assert text_problems(fig) == []
