"""robodyn's own expression reader: text -> tokens -> sympy, never ``eval``.

The pipeline, one module per step:

1. :mod:`.unicode_input` maps Unicode spellings (``θ``, ``·``, ``−``, ``²``) to ASCII,
   keeping every character's original offset for error messages;
2. :mod:`.lexer` splits plain syntax into :mod:`.tokens`, and :mod:`.latex_lexer` lexes
   LaTeX into the same token language (Greek letters from :mod:`.greek`);
3. :mod:`.parser` checks the limits (:class:`Limits`: length, nesting, exponents, nodes)
   and runs the grammar (:mod:`.grammar`, with :mod:`.matrices`, :mod:`.names` and
   :mod:`.nodes`), which builds the sympy tree node by node.

>>> parse_expression("m*R**2/2", new_symbol=__import__("sympy").Symbol)
R**2*m/2
"""

from robodyn.solvers.expressions.parser import Limits, parse_expression

__all__ = ["parse_expression", "Limits"]
