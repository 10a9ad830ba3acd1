"""One cache of parsed mathtext for every figure a process draws.

matplotlib caches a parsed label per parser object (``MathTextParser._parse_cached``, an
``lru_cache`` of 50 keyed by the parser), and every figure's renderers make parsers of their
own: a class's figures (the same labels, ``$a$``, ``$x_{1}$``..., at other numbers) parse
every label again, and parsing is most of what a figure costs. :func:`share_parses` keys
the cache by what the parse depends on instead (the parser's output type, the text, dpi,
font, antialiasing and glyph flags), so each label is parsed once per process. The results
are matplotlib's own, shared on a hit exactly as its cache shares them.
"""

from __future__ import annotations

import functools

__all__ = ["share_parses", "CACHE_SIZE"]

CACHE_SIZE = 4096


def share_parses() -> None:
    """Make matplotlib's mathtext parses shared across parsers (idempotent)."""
    from matplotlib.mathtext import MathTextParser
    current = MathTextParser._parse_cached
    if getattr(current, "robodyn_shared", False):
        return
    parse = getattr(current, "__wrapped__", current)   # the parse itself, without its cache

    @functools.lru_cache(CACHE_SIZE)
    def cached(output_type, s, dpi, prop, antialiased, load_glyph_flags):
        parser = MathTextParser("path" if output_type == "vector" else "agg")
        return parse(parser, s, dpi, prop, antialiased, load_glyph_flags)

    def _parse_cached(self, s, dpi, prop, antialiased, load_glyph_flags):
        return cached(self._output_type, s, dpi, prop, antialiased, load_glyph_flags)

    _parse_cached.robodyn_shared = True
    _parse_cached.uncached = parse          # matplotlib's parse itself (for tests)
    _parse_cached.cache_info = cached.cache_info
    MathTextParser._parse_cached = _parse_cached
