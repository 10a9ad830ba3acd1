"""The Octave/MATLAB backend: one function file per quantity.

In: a :class:`~robodyn.solvers.robots.cse.model.CSEModel`. Out: :func:`octave_files`,
{file name: text} for ``<prefix>tau.m``, ``<prefix>M.m``, ``<prefix>C.m`` and
``<prefix>G.m``; free parameters are a last ``params`` argument. There is no
single-text form: the files go into a folder.
"""

from __future__ import annotations

from pathlib import Path

from sympy.printing.octave import OctaveCodePrinter

from robodyn.solvers.export.names import DOCS, QUANTITIES, Names, header_lines, unpacked
from robodyn.solvers.robots.cse.model import CSEModel

__all__ = ["octave_files", "files"]

class _OctavePrinter(OctaveCodePrinter):
    def _print_Float(self, expr):
        return repr(float(expr))


def octave_files(model: CSEModel, prefix: str = "robodyn_",
                 source: str = "an exercise") -> dict[str, str]:
    """{file name: text}: one function file per quantity (``<prefix>tau.m`` ...)."""
    names = Names.of(model)
    printer = _OctavePrinter({"inline": True})
    n = model.n
    out = {}
    for quantity, inputs in QUANTITIES:
        args = list(inputs) + (["params"] if names.parameters else [])
        lines = [f"function {quantity} = {prefix}{quantity}({', '.join(args)})"]
        lines += [f"  % {line}" for line in header_lines(model, names, source, first_index=1)]
        lines.append(f"  % {DOCS[quantity]} Vectors have {n} entries; the result is "
                     + ("a column." if quantity in ("tau", "G") else f"{n} x {n}."))
        assignments, outputs = names.block(getattr(model, quantity))
        used = names.used(assignments, outputs)
        lines += [f"  {name} = {array}({k + 1});"
                  for name, array, k in unpacked(inputs, n, len(names.parameters), used)]
        for temp, expr in assignments:
            lines.append(f"  {temp} = {printer.doprint(expr)};")
        lines.append(f"  {quantity} = zeros({n}, {outputs.cols});")
        for i in range(outputs.rows):
            for j in range(outputs.cols):
                if outputs[i, j] != 0:
                    lines.append(f"  {quantity}({i + 1}, {j + 1}) = {printer.doprint(outputs[i, j])};")
        lines.append("end")
        out[f"{prefix}{quantity}.m"] = "\n".join(lines) + "\n"
    return out


def files(model: CSEModel, output: Path, prefix: str, source: str) -> dict[Path, str]:
    """{path: text} to write for ``-o output`` (a folder): one function file per quantity."""
    return {output / name: text for name, text in octave_files(model, prefix, source).items()}
