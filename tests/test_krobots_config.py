"""Text form and validation of k-robot configurations."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from test_krobots_support import k_configs, stack

import wedgejax as wj
from wedgejax.krobots import format_k, parse_k, status_k, validate_k


def test_parse_and_format_round_trip():
    cfg = parse_k("A=1:0.2,B=2:0.7,C=3:0.5")
    np.testing.assert_array_equal(cfg.circle, [0, 1, 2])
    np.testing.assert_allclose(cfg.angle, [0.2, 0.7, 0.5])
    assert format_k(cfg) == "A=1:0.2,B=2:0.7,C=3:0.5"
    assert format_k(parse_k(" A = 2 : 0.25 ")) == "A=2:0.25"
    np.testing.assert_array_equal(parse_k(format_k(cfg)).angle, cfg.angle)


@pytest.mark.parametrize("text, match", [
    ("A=1:0.2,C=2:0.7", "expected 'B="),
    ("B=1:0.2", "expected 'A="),
    ("A=1:x", "must be a number"),
    ("A=0:0.3", "numbered from 1"),
    ("A=1;0.3", "cannot parse"),
])
def test_parse_errors(text, match):
    with pytest.raises(ValueError, match=match):
        parse_k(text)


def test_validate_names_the_entry():
    cfg = wj.Config.of([[0, 1, 2], [0, 1, 1]], [[0.1, 0.2, 0.3], [0.0, 0.4, 0.4]])
    with pytest.raises(ValueError, match=r"cfg\[1\]: collision.*A=1:0,B=2:0.4,C=2:0.4"):
        validate_k(cfg, 3)
    at_v = wj.Config.of([0, 1, 2], [0.0, 0.0, 0.5])             # two robots at v collide
    with pytest.raises(ValueError, match="collision"):
        validate_k(at_v, 3)
    with pytest.raises(ValueError, match="circle index out of range"):
        validate_k(wj.Config.of([0, 3], [0.1, 0.2]), 3)
    with pytest.raises(ValueError, match=r"angle outside \[0, 1\)"):
        validate_k(wj.Config.of([0, 1], [0.1, 1.0]), 3)
    with pytest.raises(ValueError, match="NaN"):
        validate_k(wj.Config.of([0, 1], [0.1, np.nan]), 3)
    with pytest.raises(ValueError, match="integer dtype"):
        validate_k(wj.Config(jnp.asarray([0.0, 1.0]), jnp.asarray([0.1, 0.2])), 3)
    with pytest.raises(TypeError):
        validate_k((0, 1), 3)
    assert validate_k(wj.Config.of([0, 1, 0], [0.1, 0.0, 0.9]), 2) is not None


@settings(max_examples=4)
@given(st.sampled_from([(1, 3), (2, 4), (3, 3), (4, 2)]).flatmap(
    lambda nk: st.tuples(st.just(nk[0]), st.lists(k_configs(*nk), min_size=32, max_size=32))))
def test_drawn_configurations_are_valid(case):
    """The k-robot strategy checks collisions in plain Python: the library agrees."""
    n, drawn = case
    np.testing.assert_array_equal(status_k(stack(drawn), n), 0)
