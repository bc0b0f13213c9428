"""Shared test setup: optional float64 (``WEDGEJAX_X64=1``), tolerances, config strategies."""

from __future__ import annotations

import os

import jax
import numpy as np
import pytest
from hypothesis import settings

if os.environ.get("WEDGEJAX_X64", "0") == "1":
    jax.config.update("jax_enable_x64", True)

settings.register_profile("default", deadline=None, max_examples=15, derandomize=True)
settings.register_profile("thorough", deadline=None, max_examples=500)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))


def tol(dtype=None) -> float:
    """Absolute tolerance for angle comparisons at the active float precision."""
    x64 = jax.config.jax_enable_x64 if dtype is None else np.dtype(dtype) == np.float64
    return 1e-9 if x64 else 2e-6


@pytest.fixture
def x64():
    """Run one test in float64, restoring the previous setting afterwards."""
    previous = jax.config.jax_enable_x64
    jax.config.update("jax_enable_x64", True)
    yield
    jax.config.update("jax_enable_x64", previous)
