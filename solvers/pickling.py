"""Pickling solutions exactly: frozen records with read-only mappings, sympy as built.

Two things stop a :class:`~robodyn.solvers.steps.Solution` from coming back from ``pickle``
as it went in:

- the records of the exercise model and of a solution keep their mappings read-only
  (``MappingProxyType``), which ``pickle`` cannot store. :func:`reduce_frozen` is their
  ``__reduce__``: it rebuilds a record through its constructor from plain dicts, so
  ``__post_init__`` makes them read-only again;
- sympy rebuilds a sum or product by evaluating it again, so a form the solver kept as
  written (``-(a + b)``, terms in the order they were collected) would come back
  distributed or reordered and render differently. :func:`dumps` stores ``Add`` and ``Mul``
  with their arguments as they are; :func:`loads` reads what :func:`dumps` wrote.

>>> import sympy as sp
>>> a, b = sp.symbols("a b")
>>> kept = sp.Mul(-1, a + b, evaluate=False)
>>> sp.srepr(loads(dumps(kept))) == sp.srepr(kept)
True
"""

from __future__ import annotations

import io
import pickle
from dataclasses import fields
from types import MappingProxyType
from typing import Any

import sympy as sp

__all__ = ["reduce_frozen", "thawed", "dumps", "loads"]


def thawed(value: Any) -> Any:
    """``value`` with every read-only mapping in it (nested too) as a plain dict."""
    if isinstance(value, MappingProxyType):
        return {key: thawed(item) for key, item in value.items()}
    return value


def reduce_frozen(record: Any) -> tuple:
    """``__reduce__`` of a frozen dataclass built from its fields (in order, all of them
    constructor arguments) whose mappings are ``MappingProxyType``."""
    return type(record), tuple(thawed(getattr(record, field.name)) for field in fields(record))


_AS_BUILT = (sp.Add, sp.Mul)   # the classes whose pickling evaluates again


def _as_built(cls: type, args: tuple) -> sp.Basic:
    """A sum or product with exactly ``args``, in order, not evaluated again."""
    return cls._from_args(args)


class _Pickler(pickle.Pickler):
    def reducer_override(self, obj: Any) -> Any:
        if type(obj) in _AS_BUILT:
            return _as_built, (type(obj), obj.args)
        return NotImplemented


def dumps(value: Any) -> bytes:
    """``pickle.dumps`` (highest protocol) that keeps sympy sums and products as built."""
    buffer = io.BytesIO()
    _Pickler(buffer, protocol=pickle.HIGHEST_PROTOCOL).dump(value)
    return buffer.getvalue()


def loads(data: bytes) -> Any:
    """The value :func:`dumps` stored (``pickle.loads``; only for data robodyn wrote)."""
    return pickle.loads(data)
