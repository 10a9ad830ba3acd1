"""The one table of Greek letters: LaTeX command name -> Unicode character.

Used by the expression lexer (``\\theta`` and ``θ`` in formulas), by the LaTeX printer
(:data:`robodyn.templates.notation.GREEK`: which symbol bases are Greek; of those, the
ones :data:`PARSER_NAMES` reads as themselves print as ``\\theta``) and by
the inline-text converters (the TeX whitelist, and ``\\theta`` -> ``θ`` on the terminal).

>>> GREEK_UNICODE["theta"], PARSER_NAMES["vartheta"], UNICODE_NAMES["π"]
('θ', 'theta', 'pi')
"""

from __future__ import annotations

from types import MappingProxyType

__all__ = ["GREEK", "GREEK_UNICODE", "PARSER_NAMES", "UNICODE_NAMES"]

# In the printer's order (lower case, then upper case). Only the capitals that differ from
# a Latin letter have a command.
GREEK_UNICODE = MappingProxyType(dict(zip(
    "alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu "
    "nu xi pi rho sigma tau upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi Pi "
    "Sigma Upsilon Phi Psi Omega".split(),
    "αβγδϵεζηθϑικλμνξπρστυϕφχψωΓΔΘΛΞΠΣΥΦΨΩ")))

GREEK: tuple[str, ...] = tuple(GREEK_UNICODE)

# The parser reads a variant as its letter (``\varphi`` is the symbol ``phi``), and
# ``\varrho`` too, which the printer never writes. ``\Pi`` and ``\Upsilon`` are not read:
# the parser has never accepted them. So the printer writes none of these commands: the
# symbols vartheta, Pi... print as their names, which read back as the same symbols.
_VARIANTS = {"varepsilon": "epsilon", "vartheta": "theta", "varphi": "phi", "varrho": "rho"}
_NOT_READ = frozenset({"Pi", "Upsilon"})
PARSER_NAMES = MappingProxyType({
    **{name: name for name in GREEK if name not in _NOT_READ and name not in _VARIANTS},
    **_VARIANTS})

# A Unicode letter in a formula is read as the symbol of its letter (``θ`` and ``ϑ``: theta).
UNICODE_NAMES = MappingProxyType({
    char: PARSER_NAMES[name] for name, char in GREEK_UNICODE.items() if name in PARSER_NAMES})
