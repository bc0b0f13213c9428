"""The look of the analyzer's maps: the Okabe–Ito palette (colour-blind safe), the styles of
the predicted band, the mismatch marks and collisions, and the type sizes."""

from __future__ import annotations

from typing import Any

# Okabe–Ito colours.
_BLACK, _ORANGE, _SKY, _GREEN = "#000000", "#E69F00", "#56B4E9", "#009E73"
_BLUE, _VERMILLION, _PURPLE, _GREY = "#0072B2", "#D55E00", "#CC79A7", "#7F7F7F"

DOMAIN_COLORS = ("#D9D9D9", _ORANGE, _BLUE)
"""Colours of U' (neither endpoint a node point), V' (exactly one), W' (both)."""

_PREDICTED_BAND: dict[str, Any] = dict(color=_SKY, alpha=0.6)
_MISMATCH: dict[str, Any] = dict(color=_VERMILLION, s=90, linewidths=2.2, zorder=6)
_COLLISION = "#FFFFFF"

# Font sizes (points): readable when the 1600 px proof picture is shown about 900 px wide.
_TICK_PT, _LABEL_PT, _LEGEND_PT, _CAPTION_PT, _PANEL_PT = 10, 10.5, 10.5, 11.5, 12.5
_HEAD_PT, _SUB_PT = 17, 12.5
