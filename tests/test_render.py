"""Tests of wedgejax.render: every figure renders with its caption; the pictures' geometry and the
counts the figures show are computed from N, the zigzag circle and the sample plan."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from wedgejax._network import CROSS, DIAGONAL, network
from wedgejax._planner import FIRST, MAIN, PRELIMINARY, THIRD, plan, plan_paths
from wedgejax._space import Config
from wedgejax.render import _geometry as geo
from wedgejax.render._registry import FIGURES, figure_spec
from wedgejax.render._render import render_figures
from wedgejax.render._scene import sample_case

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared"
NET = network(3)


# -- the registry against FIGURES.md and the paper -------------------------------------------------

def _figures_md_rows() -> list[tuple[list[int], str]]:
    path = SHARED / "FIGURES.md"
    if not path.exists():
        pytest.skip(f"{path} not found")
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        match = re.match(r"\|\s*(\d+)(?:-(\d+))?\s*\|\s*([^|]*?)\s*\|", line)
        if match:
            lo, hi = int(match[1]), int(match[2] or match[1])
            rows.append((list(range(lo, hi + 1)), match[3]))
    return rows


def _stems(text: str) -> set[str]:
    return {w.lower().rstrip("s") for w in re.findall(r"[A-Za-z]{4,}", text)}


def test_registry_covers_figures_md():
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
    papers = sorted((SHARED / "paper").glob("*.txt")) if (SHARED / "paper").exists() else []
    if not papers:
        pytest.skip("the paper's text is not beside the clone")
    text = papers[0].read_text(encoding="utf-8")
    captions = []
    for match in re.finditer(r"\\caption\{", text):
        depth, k = 1, match.end()
        while depth:
            depth += {"{": 1, "}": -1}.get(text[k], 0)
            k += 1
        captions.append(" ".join(text[match.end(): k - 1].split()))
    return captions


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


def test_import_does_not_load_matplotlib():
    code = ("import sys, wedgejax, wedgejax.render; "
            "assert 'matplotlib' not in sys.modules, 'matplotlib imported'; "
            "assert 'wedgejax.render.maps' not in sys.modules, 'maps imported'")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


# -- rendering -------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def rendered(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("figures")
    render_figures(out, dpi=28, progress=False)
    return out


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


def test_index_lists_every_figure(rendered):
    index = (rendered / "README.md").read_text(encoding="utf-8")
    for spec in FIGURES:
        assert f"| {spec.number} | [{spec.caption}]({spec.stem}.png) |" in index
    assert "(plan.gif)" in index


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
    ta = draw(st.floats(0.0, 0.999, allow_subnormal=False))
    tb = draw(st.floats(0.0, 0.999, allow_subnormal=False))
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
