"""The figures' shared mathtext cache: one parse per label and process, equal to matplotlib's own."""

from __future__ import annotations

from matplotlib.font_manager import FontProperties
from matplotlib.ft2font import LoadFlags
from matplotlib.mathtext import MathTextParser

from robodyn.templates.figures.mathtext_cache import share_parses


def test_parsers_share_a_label_and_get_what_matplotlib_computes():
    share_parses()
    share_parses()                                      # idempotent: wrapped once
    assert not hasattr(MathTextParser._parse_cached.uncached, "robodyn_shared")
    first = MathTextParser("path").parse("$x_{1}$", 72, FontProperties(size=10))
    again = MathTextParser("path").parse("$x_{1}$", 72, FontProperties(size=10))
    assert again is first                               # another figure's parser: no new parse
    fresh = MathTextParser._parse_cached.uncached(MathTextParser("path"), "$x_{1}$", 72,
                                                  FontProperties(size=10), True, LoadFlags.NO_HINTING)
    assert (fresh.width, fresh.height, fresh.depth) == (first.width, first.height, first.depth)
    assert [g[1:] for g in fresh.glyphs] == [g[1:] for g in first.glyphs]
    assert type(MathTextParser("agg").parse("$x_{1}$", 72, FontProperties(size=10))).__name__ == "RasterParse"
    assert MathTextParser("path").parse("$x_{1}$", 72, FontProperties(size=20)).width > first.width
    assert MathTextParser("path").parse("$x_{2}$", 72, FontProperties(size=10)) is not first
