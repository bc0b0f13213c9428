"""Tracks: the spaces the robots move on. Today the wedge of circles Γ = ∨ₙ S¹."""

from ._wedge import Wedge, as_track

__all__ = ["Wedge", "as_track"]
