"""The run-time shape checks of the tests (jaxtyping's import hook, see conftest) are active."""

from __future__ import annotations

import numpy as np
import pytest
from conftest import TYPECHECK, TYPECHECKED

import wedgejax
from wedgejax import _space

pytestmark = pytest.mark.skipif(not TYPECHECK, reason="WEDGEJAX_TYPECHECK=0")


def test_hooked_modules_are_the_imported_ones():
    assert _space.__name__ in TYPECHECKED
    assert wedgejax.gamma_distance is _space.gamma_distance


def test_mismatched_shapes_are_caught():
    jaxtyping = pytest.importorskip("jaxtyping")
    c, a = np.zeros(3, np.int32), np.zeros(3, np.float32)
    assert _space.gamma_distance(c, a, c, a).shape == (3,)
    with pytest.raises(jaxtyping.TypeCheckError):
        _space.gamma_distance(c, a, c, np.zeros(4, np.float32))     # *b = (3,) vs (4,)


def test_wrong_dtype_is_caught():
    jaxtyping = pytest.importorskip("jaxtyping")
    with pytest.raises(jaxtyping.TypeCheckError):
        _space.vertex_distance(np.zeros(3, np.int32))               # Float annotated
