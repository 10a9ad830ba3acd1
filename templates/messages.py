"""The one message catalog: prose per language, general formulas, the ``<<name>>`` filler.

In: a language (``es``, ``en``). Out: :func:`catalog` -- every ``templates/i18n/<lang>/*.yaml``
merged (one file per domain: ``document``, ``bodies``, ``robots``, ``checking``; top-level
keys are unique across domains, mappings with the same key are merged);
:func:`formulas` -- ``templates/formulas/*.yaml`` merged; :func:`fill` -- the one
placeholder filler of every sentence (``<<name>>``, strict: a missing value is an error).
Files are read with ``yaml.safe_load`` and cached.

>>> fill("the term <<term>> is missing", {"term": "m₁ d̈₁"})
'the term m₁ d̈₁ is missing'
>>> catalog("en")["verdicts"]["partial"]
'partial'
"""

from __future__ import annotations

import functools
from pathlib import Path
from types import MappingProxyType
from typing import Any, Mapping

import jinja2
import yaml

__all__ = ["TEMPLATES", "catalog", "formulas", "fill", "merged"]

TEMPLATES = Path(__file__).resolve().parent


def merged(folder: Path) -> dict[str, Any]:
    """All YAML files of ``folder`` (sorted by name) merged into one mapping."""
    result: dict[str, Any] = {}
    for path in sorted(folder.glob("*.yaml")):
        with path.open(encoding="utf-8") as handle:
            content = yaml.safe_load(handle) or {}
        for key, value in content.items():
            if isinstance(value, dict) and isinstance(result.get(key), dict):
                result[key] = {**result[key], **value}
            else:
                result[key] = value
    return result


@functools.lru_cache(maxsize=4)
def catalog(lang: str) -> Mapping[str, Any]:
    """The prose of ``lang``: every ``templates/i18n/<lang>/*.yaml`` merged (read-only)."""
    folder = TEMPLATES / "i18n" / lang
    if not folder.is_dir():
        raise ValueError(f"no prose for the language {lang!r}")
    return MappingProxyType(merged(folder))


@functools.lru_cache(maxsize=1)
def formulas() -> Mapping[str, Mapping[str, str]]:
    """The general formulas of the steps (``templates/formulas/*.yaml``), by step key."""
    return MappingProxyType(merged(TEMPLATES / "formulas"))


_FILLER = jinja2.Environment(variable_start_string="<<", variable_end_string=">>",
                             block_start_string="<%", block_end_string="%>",
                             comment_start_string="<#", comment_end_string="#>",
                             undefined=jinja2.StrictUndefined, autoescape=False)


@functools.lru_cache(maxsize=1024)
def _compiled(template: str) -> jinja2.Template:
    return _FILLER.from_string(template)


def fill(template: str, values: Mapping[str, Any]) -> str:
    """Fill the ``<<name>>`` placeholders of ``template`` with ``values`` (as they print)."""
    return _compiled(template).render(dict(values))
