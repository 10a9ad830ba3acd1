"""Text from an exercise file (titles, statements, captions) made safe for one output format.

``text`` (the terminal) is wrapped at the terminal's width; ``plain`` is the same text left
unwrapped, for a caller that wraps a longer line around it.
"""

from __future__ import annotations

from typing import Any

from markupsafe import Markup

from robodyn.templates.html_math import inline_mathml
from robodyn.templates.inline import html_text, md_text, plain_text, tex_text
from robodyn.templates.text_wrap import text_columns, wrap_prose

__all__ = ["untrusted_text"]


def untrusted_text(text: str, fmt: str) -> Any:
    """``text`` escaped for ``fmt`` (tex, md, html, text or plain)."""
    if fmt == "tex":
        return tex_text(text)
    if fmt == "md":
        return md_text(text)
    if fmt == "html":
        return Markup(html_text(text, inline_mathml))
    if fmt == "plain":
        return plain_text(text)
    return wrap_prose(plain_text(text), text_columns())
