"""Tests of wedgejax.render: every figure renders with its caption; the pictures' geometry and the
counts the figures show are computed from N, the zigzag circle and the sample plan."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from wedgejax import FIRST, MAIN, PRELIMINARY, THIRD, plan, plan_paths
from wedgejax._network import CROSS, DIAGONAL, network
from wedgejax._space import Config
from wedgejax.render import _geometry as geo
from wedgejax.render._registry import EXTRA_FIGURES, FIGURES, figure_spec
from wedgejax.render._render import render_figures, write_index
from wedgejax.render._scene import sample_case

ROOT = Path(__file__).resolve().parents[1]
FIGURE_LIST = json.loads((ROOT / "tests" / "data" / "figures.json").read_text(encoding="utf-8"))
NET = network(3)


# -- the registry against the paper's figure list (tests/data/figures.json) ----------------------

def _figures_md_rows() -> list[tuple[list[int], str]]:
    return [(row["numbers"], row["caption"]) for row in FIGURE_LIST["rows"]]


def _stems(text: str) -> set[str]:
    return {w.lower().rstrip("s") for w in re.findall(r"[A-Za-z]{4,}", text)}


def test_registry_covers_the_figure_list():
    rows = _figures_md_rows()
    numbers = [k for ks, _ in rows for k in ks]
    assert numbers == list(range(1, 42))
    assert [spec.number for spec in FIGURES] == numbers
    assert len({spec.stem for spec in FIGURES}) == len(FIGURES)
    for ks, caption in rows:
        for k in ks:
            spec = figure_spec(k)
            if len(ks) == 1:
                assert spec.caption == caption
            else:       # a grouped row: each caption shares a word with the row's caption
                assert _stems(spec.caption) & _stems(caption), (k, spec.caption, caption)


def _paper_captions() -> list[str]:
    return list(FIGURE_LIST["paper_captions"])


def test_registry_tex_is_the_papers_caption():
    captions = _paper_captions()
    assert len(captions) == len(FIGURES)
    for spec, caption in zip(FIGURES, captions, strict=True):
        assert " ".join(spec.tex.split()) == caption


def test_bad_requests_raise():
    with pytest.raises(ValueError, match="1 … 41"):
        figure_spec(42)
    with pytest.raises(ValueError, match="format"):
        render_figures("/nonexistent", only=[1], fmt="jpg")


# -- rendering -------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def rendered(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("figures")
    render_figures(out, dpi=28, progress=False)
    return out


@pytest.mark.slow
def test_every_figure_renders_with_its_caption(rendered):
    for spec in FIGURES:
        path = rendered / f"{spec.stem}.png"
        assert path.exists(), path
        with Image.open(path) as im:
            assert im.text["Title"] == spec.caption
            assert im.text["Description"].startswith(f"Figure {spec.number}. {spec.caption}")
            pixels = np.asarray(im.convert("L"), float)
        drawn = np.mean(pixels < 245)
        assert drawn > 0.02, (spec.stem, drawn)
        assert pixels.std() > 10, spec.stem


def _assert_index_lists_every_figure(index: str) -> None:
    for spec in FIGURES:
        assert f"| {spec.number} | [{spec.caption}]({spec.stem}.png) |" in index
    assert "(plan.gif)" in index
    for extra in EXTRA_FIGURES:
        assert extra.stem in index, extra.stem


def test_index_page_lists_every_figure_with_its_note(tmp_path):
    notes = {spec.number: f"note {spec.number}" for spec in FIGURES}
    extras = {extra.stem: f"note {extra.stem}" for extra in EXTRA_FIGURES}
    index = write_index(tmp_path, notes, extras=extras).read_text(encoding="utf-8")
    _assert_index_lists_every_figure(index)
    assert all(note in index for note in [*notes.values(), *extras.values()])


@pytest.mark.slow
def test_index_lists_every_figure(rendered):
    _assert_index_lists_every_figure((rendered / "README.md").read_text(encoding="utf-8"))


@pytest.mark.slow
def test_gif_has_frames(rendered):
    with Image.open(rendered / "plan.gif") as im:
        assert im.n_frames >= 60
        first = np.asarray(im.convert("RGB"), float)
        im.seek(im.n_frames // 2)
        middle = np.asarray(im.convert("RGB"), float)
    assert np.abs(first - middle).mean() > 0.05          # the robots moved


def test_vector_formats_carry_the_title(tmp_path):
    paths = render_figures(tmp_path, only=[7], fmt="svg", progress=False)
    assert "<dc:title>Cross segments</dc:title>" in paths[0].read_text(encoding="utf-8")
    paths = render_figures(tmp_path, only=[7], fmt="pdf", progress=False)
    assert b"/Title (Cross segments)" in paths[0].read_bytes()


# -- the evidence the figures show -----------------------------------------------------------------

def test_chain_has_a_circle_per_circle_of_n():
    layout = geo.chain_layout(3)
    assert len(NET.circles) == 15
    assert len(layout.ring) == len(geo.border_circles(NET)) == 12
    assert len(geo.connecting_circles(NET)) == 3
    for e in range(NET.num_edges):        # each curve joins the nodes of its edge
        np.testing.assert_allclose(layout.curve(e, 0.0), layout.node_xy[NET.edge_nodes[e, 0]],
                                   atol=1e-12)
        np.testing.assert_allclose(layout.curve(e, 1.0), layout.node_xy[NET.edge_nodes[e, 1]],
                                   atol=1e-12)
        radius = np.linalg.norm(layout.curve(e, 0.5))
        if NET.edge_circle_name[e] in layout.ring:   # exterior outside the ring, interior inside
            assert (radius > 1) == (e in layout.exterior)


def test_bouquet_has_b1_petals():
    tree, petals = geo.spanning_tree(NET)
    assert len(tree) == NET.num_nodes - 1
    assert len(petals) == NET.betti_1 == 19
    import networkx as nx

    graph = nx.Graph([tuple(NET.edge_nodes[e]) for e in tree])
    assert nx.is_tree(graph) and graph.number_of_nodes() == NET.num_nodes


def test_zigzag_visits_every_node_once():
    edges = geo.zigzag_edges(NET)
    cycle = NET.zigzag_cycle()
    assert len(edges) == len(set(cycle)) == 12
    for k, e in enumerate(edges):          # consecutive ccw edges along the cycle
        assert tuple(NET.edge_nodes[e]) == (cycle[k], cycle[(k + 1) % len(cycle)])
    # One exterior semicircle on each border circle.
    assert sorted(NET.edge_circle_name[e] for e in edges) == sorted(geo.border_circles(NET))


def test_sample_case_uses_every_kind_of_step():
    case = sample_case()
    p = case.plan
    assert tuple(np.asarray(p.states)) == (CROSS, DIAGONAL)
    assert [NET.node_names[int(m)] for m in np.asarray(p.nodes)] == ["CC(1,2)", "JB(1)"]
    lengths = np.asarray(p.segment_length)
    steps = np.asarray(p.step)
    for step in (PRELIMINARY, FIRST, THIRD):
        assert lengths[steps == step].sum() > 0
    assert lengths[-1] > 0                                    # final = P_f's trace, reversed
    assert len(case.segments(MAIN)) == 5
    movers = {int(np.flatnonzero(case.seg_end[k] != case.seg_start[k])[0])
              for k in case.segments(MAIN)}
    assert movers == {0, 1}                                   # both robots take zigzag moves
    assert len(set(case.circle[case.segments(MAIN)].ravel())) == 3    # on all three circles


# -- geometry --------------------------------------------------------------------------------------

@st.composite
def _configs(draw):
    ca, cb = draw(st.integers(0, 2)), draw(st.integers(0, 2))
    # Angles as float32 stores them, tiny ones flushed to v as XLA does, before the guard.
    ta, tb = (float(np.float32(draw(st.floats(0.0, 0.999, allow_subnormal=False))))
              for _ in range(2))
    ta, tb = (0.0 if x < 1e-30 else x for x in (ta, tb))
    if ca == cb and abs(ta - tb) < 1e-3 or ta == tb == 0.0:
        tb = (ta + 0.37) % 1.0
    return [ca, cb], [ta, tb]


@settings(max_examples=min(15, settings.default.max_examples))   # a Python loop per sample
@given(st.lists(st.tuples(_configs(), _configs()), min_size=4, max_size=4))
def test_flat_pieces_stay_in_one_square(pairs):
    start = Config.of([p[0][0] for p in pairs], [p[0][1] for p in pairs])
    goal = Config.of([p[1][0] for p in pairs], [p[1][1] for p in pairs])
    paths = plan_paths(start, goal, num_samples=257)
    lengths = np.asarray(plan(start, goal).length)
    for b in range(len(pairs)):
        pieces = geo.flat_pieces(np.asarray(paths.circle[b]), np.asarray(paths.angle[b]))
        drawn = 0.0
        for piece in pieces:
            square = np.floor(piece / (1 + geo.GAP) + 1e-9)
            inside = piece - square[0] * (1 + geo.GAP)
            assert np.all(square == square[0]), "a piece leaves its square"
            assert np.all((inside > -1e-6) & (inside < 1 + 1e-6))
            drawn += np.abs(np.diff(piece, axis=0)).sum()
        assert drawn <= lengths[b] + 1e-3


@given(st.integers(0, NET.num_edges - 1), st.floats(0.01, 0.99))
def test_locate_finds_edge_points(e, s):
    start, end = NET.edge_start[e], NET.edge_end[e]
    circle, angle = NET.edge_circle[e], start + s * (end - start)
    node, edge, frac = geo.locate(NET, circle[None], np.mod(angle, 1.0)[None])
    assert node[0] == -1 and edge[0] == e
    assert abs(frac[0] - s) < 1e-9


def test_locate_nodes_and_off_network():
    for m in range(NET.num_nodes):
        node, edge, _ = geo.locate(NET, NET.node_circle[m][None], NET.node_angle[m][None])
        assert node[0] == m and edge[0] == -1
    node, edge, _ = geo.locate(NET, np.array([[0, 1]]), np.array([[0.2, 0.7]]))
    assert node[0] == -1 and edge[0] == -1


def test_edges_in_flat_picture_join_node_images():
    images = geo.node_flat_points(NET)
    for e in range(NET.num_edges):
        ends = geo.edge_flat(NET, e)
        for end, m in zip(ends, NET.edge_nodes[e], strict=True):
            assert np.min(np.abs(images[m] - end).sum(-1)) < 1e-9
    # A j-point has an image on each square edge its robot at v may lie on: 2 per circle.
    assert [len(p) for p in images] == [6] * 6 + [1] * 6


# -- the analyzer's maps ---------------------------------------------------------------------------
# Synthetic slices (no planning): the predicted set of slice_grid (exactly one robot at v), the
# detected set equal to it except where a test plants a mismatch; summaries from summarize().

GOAL, NODE = "A=2:0.35,B=3:0.80", "A=2:0.375,B=3:0.625"
DELTAS = (1e-3, 1e-4)


def _slice(resolution: int = 8, extra=(), missed=(), node: bool = False):
    import wedgejax

    start, goal, valid = wedgejax.slice_grid(Config.parse(NODE if node else GOAL), resolution, 3)
    angle = np.asarray(start.angle)
    predicted = valid & (np.sum(angle == 0, -1) == 1)
    discontinuous = predicted.copy()
    discontinuous[list(extra)] = True
    discontinuous[list(missed)] = False
    jump = np.stack([np.where(discontinuous, 0.8, 2e-3), np.where(discontinuous, 0.8, 2e-4)], -1)
    jump[~valid] = np.nan
    size = valid.shape[0]
    return wedgejax.AnalysisResult(
        start=start, goal=goal, jump=jump, discontinuous=discontinuous & valid,
        predicted=predicted, domain=predicted.astype(int) + int(node),
        kind=np.zeros((size, 2), int), valid=valid, directions=np.full((size, 2), 12),
        perturbed=np.tile([True, False], (size, 1)), restricted=np.zeros(size, bool),
        measured=np.ones((size, len(DELTAS)), bool), deltas=DELTAS)


def _summary(result) -> dict:
    import wedgejax

    summary = wedgejax.summarize(result)
    summary.update(n_circles=3, scaling={
        "deltas": [1e-1, 1e-2, 1e-3, 1e-4],
        "jump": {"vertex (A at v)": [1.0, 1.0, 1.0, 1.0], "generic": [0.2, 0.02, 2e-3, 2e-4]}})
    for key in ("U", "V", "W", "removable_max_ratio"):
        summary[key] = summary[key] or 1.5
    return summary


def _generic_index(result) -> int:
    """A valid sample far from the vertex lines (a mismatch planted there stands out)."""
    angle = np.asarray(result.start.angle)
    return int(np.flatnonzero(np.asarray(result.valid) & np.all(np.abs(angle - 0.5) < 0.2, -1)
                              & ~np.asarray(result.predicted))[0])


@pytest.fixture(scope="module")
def maps():
    from wedgejax.render import maps

    return maps


def _panels(fig):
    """The plot axes of a figure (colorbars excluded; insets and secondary axes are children)."""
    return [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]


def test_every_map_has_a_headline_title_and_legend(maps):
    result = _slice()
    images, node = maps.slice_images(result, 8), maps.slice_images(_slice(node=True), 8)
    summary = _summary(result)
    figures = {"jump": (maps.jump_figure(images, summary, 3, GOAL), 1),
               "detected": (maps.detection_figure(images, 3, GOAL), 1),
               "domains": (maps.domains_figure({"slice": images, "node_slice": node},
                                               {"slice": GOAL, "node_slice": NODE}, summary, 3),
                           2),
               "scaling": (maps.scaling_figure(summary), 1),
               "proof": (maps.proof_figure(images, summary, 3, GOAL), 3)}
    for name, (fig, count) in figures.items():
        assert fig.get_label() and fig.get_label() in {
            f"{a.get_text()}. {b.get_text()}".replace("\n", " ")
            for a in fig.texts for b in fig.texts}, name          # the headline is drawn
        panels = _panels(fig)
        assert len(panels) == count, name
        for ax in panels:
            assert ax.get_title(), name
            legend = ax.get_legend()
            assert legend is not None, name
            labels = [t.get_text() for t in legend.get_texts()]
            assert labels and all(labels), name
            assert len(labels) == len(legend.legend_handles), name
        assert sum(len(t.get_text()) > 120 for t in fig.texts) >= count, name   # captions
    rules = [t.get_text() for ax in _panels(figures["domains"][0])
             for t in ax.get_legend().get_texts()]
    assert any(r.startswith("rule 1 (U')") for r in rules)
    assert any(r.startswith("rule 3 (W')") for r in rules)
    assert any("collision" in r for r in rules)


def test_headline_is_computed_from_the_summary(maps):
    summary = _summary(_slice())
    line, sub = maps.headline(summary)
    n = summary["discontinuous"]
    assert line == (f"{n:,} of {n:,} detected discontinuities lie on the predicted set; "
                    "precision 1.0, recall 1.0")
    assert "nowhere else" in sub and f"{summary['samples']:,}" in sub
    changed = dict(summary, true_positives=15_000, discontinuous=15_002, predicted=15_001,
                   precision=15_000 / 15_002, recall=15_000 / 15_001, samples=1_234_567)
    line, sub = maps.headline(changed)
    assert line == ("15,000 of 15,002 detected discontinuities lie on the predicted set; "
                    "precision 0.9998, recall 0.9999")            # rounded down, never 1.0
    assert "1,234,567" in sub and "jumps where none is predicted: 2;" in sub
    assert "predicted jumps not found: 1." in sub and "nowhere else" not in sub
    fig = maps.proof_figure(maps.slice_images(_slice(), 8), changed, 3, GOAL)
    assert fig.get_label().startswith("15,000 of 15,002 detected")
    assert any(t.get_text().startswith("15,000 of 15,002") for t in fig.texts)
    flat = dict(summary, scaling={"deltas": [1e-1, 1e-2], "jump": {"a": [1.0, 1.0],
                                                                   "b": [0.5, 0.5]}})
    assert maps.scaling_figure(flat).get_label() == (
        "2 of 2 pairs keep jumping as the nudge shrinks: a, b. None shrinks with the nudge.")
    still = dict(summary, scaling={"deltas": [1e-1, 1e-2], "jump": {"a": [1.0, 1.0],
                                                                    "b": [0.0, 0.0]}})
    assert maps.scaling_figure(still).get_label() == (       # a path that does not move
        "1 of 2 pairs keeps jumping as the nudge shrinks: a. The other 1 shrink with the nudge "
        "(slopes inf to inf; 1 means J proportional to δ): continuous.")
    assert maps.scaling_figure(summary).get_label().startswith(
        "1 of 2 pairs keeps jumping as the nudge shrinks: robot A exactly at the junction v")


def _vermillion_offsets(ax) -> np.ndarray:
    from matplotlib.colors import to_rgba

    loud = np.array(to_rgba("#D55E00"))
    found = []
    for coll in ax.collections:
        colors = np.concatenate([coll.get_facecolors(), coll.get_edgecolors()])
        if len(coll.get_offsets()) and any(np.allclose(c, loud) for c in colors):
            found.append(np.asarray(coll.get_offsets()))
    return np.concatenate(found) if found else np.zeros((0, 2))


def test_mismatches_are_drawn_loud_and_listed(maps):
    from matplotlib.figure import Figure

    clean = _slice()
    ax = Figure().add_subplot()
    counts = maps.detection_map(ax, maps.slice_images(clean, 8), 3)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "mismatch, detected but not predicted: none" in labels
    assert "mismatch, predicted but not detected: none" in labels
    assert counts["detected_not_predicted"] == counts["predicted_not_detected"] == 0
    assert len(_vermillion_offsets(ax)) == 0

    fp = _generic_index(clean)
    fn = int(np.flatnonzero(np.asarray(clean.predicted))[5])      # on the row θ_B = 0
    assert np.asarray(clean.start.angle[fn])[1] == 0
    bad = _slice(extra=[fp], missed=[fn])
    ax = Figure().add_subplot()
    counts = maps.detection_map(ax, maps.slice_images(bad, 8), 3)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "mismatch, detected but not predicted: 1" in labels
    assert "mismatch, predicted but not detected: 1" in labels
    marks = _vermillion_offsets(ax)
    planted = []
    for i in (fp, fn):
        circle, angle = np.asarray(bad.start.circle[i]), np.asarray(bad.start.angle[i])
        planted.append(circle + angle)
    planted.append(planted[-1] + [0, 3])       # B at v: drawn at y = 0 and y = 3 (θ = 1 is v)
    for where in planted:       # a mark within one sample of each planted mismatch, no other
        assert np.min(np.abs(marks - where).max(-1)) <= 1 / 8 + 1e-9
    assert len(marks) == len(planted)
    summary = _summary(bad)
    assert maps.headline(summary)[0].startswith(
        f"{summary['discontinuous'] - 1:,} of {summary['discontinuous']:,}")


def test_magnified_window_shows_each_sample(maps):
    from matplotlib.figure import Figure

    res = 4 * maps.ZOOM_SAMPLES
    side = 3 * res
    at_v = np.arange(side) % res == 0                         # θ = 0 columns / rows
    predicted = at_v[None, :] ^ at_v[:, None]                 # exactly one robot at v
    collision = np.eye(side, dtype=bool) | (at_v[None, :] & at_v[:, None])
    images = {"detected": predicted & ~collision, "predicted": predicted & ~collision,
              "domain": np.where(collision, np.nan, predicted.astype(float)),
              "jump": np.where(predicted, 0.8, 2e-4)}
    ax = Figure().add_subplot()
    maps.detection_map(ax, images, 3)
    [inset] = [a for a in ax.child_axes if a.get_label() == "magnified"]
    sizes = [len(c.get_offsets()) for c in inset.collections]
    k = maps.ZOOM_SAMPLES
    assert sizes[0] == sizes[2] == k           # predicted and detected: the line x = 1
    assert sizes[1] == k * k - k               # every other sample of the window
    assert sizes[3] == 0                       # no mismatch
    ax = Figure().add_subplot()
    maps.detection_map(ax, maps.slice_images(_slice(), 8), 3)
    assert not [a for a in ax.child_axes if a.get_label() == "magnified"]   # too coarse to magnify


def test_thin_lines_survive_pooling(maps):
    side = 3 * 300
    line = np.zeros((side, side), bool)
    line[:, 300] = True                                       # θ_A = 0 on circle 2: x = 1
    shown, (lo, hi, _, _) = maps._display(line, 3, grow=1, max_pixels=maps.MAX_PIXELS)
    assert shown.shape[0] <= maps.MAX_PIXELS + 2
    step = (hi - lo) / shown.shape[1]
    cols = np.flatnonzero(np.nanmax(shown, 0) > 0)
    assert len(cols) == 3                                     # widened to 3 display pixels
    centre = lo + (cols.mean() + 0.5) * step
    assert abs(centre - 1.0) < step                           # and centred on the line
    first = np.zeros((side, side), bool)
    first[:, 0] = True                                        # x = 0 is v, so is x = 3
    shown, (lo, hi, _, _) = maps._display(first, 3)
    step = (hi - lo) / shown.shape[1]
    cols = np.flatnonzero(np.nanmax(shown, 0) > 0)
    assert lo + cols.min() * step < 0 < lo + (cols.min() + 1) * step
    assert lo + cols.max() * step < 3 < lo + (cols.max() + 1) * step


def test_save_maps_writes_every_map_and_an_index(maps, tmp_path):
    result = _slice()
    summary = _summary(result)
    paths = maps.save_maps(tmp_path, {"slice": (result, 8, GOAL),
                                      "node_slice": (_slice(node=True), 8, NODE)}, summary, dpi=40)
    names = [Path(p).name for p in paths]
    pngs = [f"analyzer_{k}.png" for k in ("jump", "detected", "domains", "scaling", "proof")]
    assert names == [*pngs, "index.html"]
    index = (tmp_path / "index.html").read_text(encoding="utf-8")
    assert f"<h1>{maps.headline(summary)[0]}</h1>" in index
    for name in pngs:
        assert index.count(f'src="{name}"') == 1
        with Image.open(tmp_path / name) as im:
            assert im.text["Title"] == name
            assert im.text["Description"]
            pixels = np.asarray(im.convert("L"), float)
        assert pixels.std() > 10
        assert (tmp_path / name).stat().st_size < 500_000
    with pytest.raises(ValueError, match="R=9 has 729 samples, got 576"):
        maps.save_maps(tmp_path, {"slice": (result, 9, GOAL)}, summary)


def _with_groups(summary: dict, slices: int) -> dict:
    """The summary of a run whose samples are ``slices`` grid starts, random and targeted."""
    rest = summary["samples"] - slices
    groups = {"slice": {"samples": slices}, "random": {"samples": rest - rest // 3},
              "vertex": {"samples": rest // 3 - rest // 5}, "cross": {"samples": rest // 5},
              "U": {"samples": 0}}
    return dict(summary, groups=groups, kappa=10.0)


def test_headline_says_where_the_samples_come_from(maps):
    summary = _summary(_slice())
    plain = maps.headline(summary)[1]
    assert "grid slices" not in plain and maps.sample_groups(summary) == {}
    full = dict(summary, samples=1_760_692)
    full = _with_groups(full, 736_116)
    groups = maps.sample_groups(full)
    assert sum(groups.values()) == 1_760_692 and groups["slices"] == 736_116
    assert groups["random"] == full["groups"]["random"]["samples"]
    assert groups["targeted"] == (full["groups"]["vertex"]["samples"]
                                  + full["groups"]["cross"]["samples"])
    sub = maps.headline(full)[1]
    assert (f"The 1,760,692 pairs: 736,116 on grid slices (one shown below), "
            f"{groups['random']:,} random start/goal pairs anywhere, "
            f"{groups['targeted']:,} targeted pairs near the special points.") in sub
    with pytest.raises(ValueError, match="the groups hold"):
        maps.sample_groups(dict(full, samples=5))


def test_goal_and_detector_rule_in_words(maps):
    assert maps.goal_words(GOAL) == "A on circle 2 at 0.35 turn, B on circle 3 at 0.80 turn"
    assert maps.goal_words("somewhere") == "somewhere"
    rule = maps.detector_rule({"deltas": [1e-3, 1e-4], "kappa": 10.0})
    assert "δ₁ = 0.001 and δ₂ = 0.0001" in rule and "at least 10 × δ₂" in rule
    assert "less than 3.2 times when the nudge shrinks 10 times" in rule
    other = maps.detector_rule({"deltas": [1e-2, 1e-4], "kappa": 5.0})
    assert "at least 5 × δ₂" in other and "less than 10 times when the nudge shrinks 100" in other
    from wedgejax.analysis import KAPPA

    assert f"at least {KAPPA:g} × δ₂" in maps.detector_rule({"deltas": [1e-3, 1e-4]})


def _text_box(fig, artist):
    return artist.get_window_extent(fig.canvas.get_renderer())


def test_proof_picture_explains_itself_and_nothing_overlaps(maps):
    res = 4 * maps.ZOOM_SAMPLES                                  # large enough to magnify
    result = _slice(resolution=res)
    images = maps.slice_images(result, res)
    summary = _with_groups(_summary(result), int(np.sum(np.asarray(result.valid))))
    fig = maps.proof_figure(images, summary, 3, GOAL)
    a0, a1, a2 = _panels(fig)
    labels = [[t.get_text().replace("\n", " ") for t in ax.get_legend().get_texts()]
              for ax in (a0, a1, a2)]
    starts = int(np.sum(np.asarray(result.valid)))
    assert any(f"of the {starts:,} grid starts shown here, goal fixed" in t for t in labels[1])
    assert any(t.startswith("rule 3 (W')") and "not in this slice" in t
               and "analyzer_domains.png" in t for t in labels[2])
    assert any("grey diagonal: collision" in t for t in labels[0])
    assert any("steep" in t and "continuous" in t for t in labels[0])
    ticks = [t.get_text() for t in a0.get_xticklabels()]
    assert ticks == ["0", "½", "1|0", "½", "1|0", "½", "1"]            # no "v ½ v"
    captions = [t for t in fig.texts if t.get_label() == "<caption>"]
    text = " ".join(t.get_text().replace("\n", " ") for t in captions)
    for phrase in ("black box", "A on circle 2 at 0.35 turn", "at least 10 × δ₂",
                   "in proportion to the nudge", "0 and 1 are both v"):
        assert phrase in text, phrase
    assert min(t.get_fontsize() for t in captions) >= 11
    assert min(t.get_fontsize() for ax in (a0, a1, a2)
               for t in ax.get_legend().get_texts()) >= 10
    [inset] = [a for a in a1.child_axes if a.get_label() == "magnified"]
    assert inset.title.get_fontsize() >= 9
    width = fig.get_size_inches()[0] * fig.dpi
    boxes = [_text_box(fig, t) for t in captions]
    for i, box in enumerate(boxes):                         # captions: inside, side by side
        assert 0 <= box.x0 and box.x1 <= width
        assert all(box.x1 <= other.x0 or other.x1 <= box.x0 for other in boxes[i + 1:])
    top = max(b.y1 for b in boxes)
    for ax in (a0, a1, a2):                                 # legends above every caption
        assert _text_box(fig, ax.get_legend()).y0 > top


def test_progress_off_a_terminal_is_one_plain_line_per_figure(tmp_path, capsys) -> None:
    render_figures(tmp_path, only=[17, 7], dpi=20, progress=True)
    err = capsys.readouterr().err
    assert "\r" not in err and "\x1b" not in err, repr(err)
    assert err.splitlines() == ["figures: 1 of 2: fig17_teardrop.png",
                                "figures: 2 of 2: fig07_cross_segments.png"], err


def test_progress_on_a_terminal_is_a_bar() -> None:
    import io

    from wedgejax._progress import Steps

    class Terminal(io.StringIO):
        def isatty(self) -> bool:
            return True

    stream = Terminal()
    with Steps(2, "figures", stream=stream) as steps:
        for name in ("a.png", "b.png"):
            steps.start(name)
            steps.update(name)
    assert "\r" in stream.getvalue() and "2/2" in stream.getvalue()
    quiet = io.StringIO()
    with Steps(2, "figures", enabled=False, stream=quiet) as steps:
        steps.update("a.png")
    assert quiet.getvalue() == ""
