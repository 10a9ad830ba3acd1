r"""Solution -> format-neutral blocks: headings, sentences, equations (LaTeX rows), texts.

In: a :class:`~robodyn.solvers.steps.Solution` and the language's :class:`Catalog` (general
formulas and prose of :mod:`robodyn.templates.messages`, the one catalog).
Out: a list of :class:`Block` per exercise. Sentences keep their ``$...$`` math; equations
are the rows of an ``aligned`` chain ``lhs &= rhs \\ &= form_1 \\ ... &= result``, already
broken to the page width. Each format then turns blocks into its own markup.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Mapping

import sympy as sp

from robodyn.solvers.exercise.model import Text
from robodyn.templates import messages
from robodyn.templates.notation import LatexPrinter, joint_indices, latex, symbol_latex, symbol_parts
from robodyn.templates.inline import sanitize_math
from robodyn.templates.layout import TEXT_WIDTH, EntryNamer, break_form, latex_width
from robodyn.templates.units_text import UNIT_SPACE, uniform_unit, unit_latex, with_units

__all__ = ["Catalog", "catalog", "Block", "Chain", "exercise_joints", "entry_namer",
           "solution_blocks", "fill"]

TEMPLATES = messages.TEMPLATES


@dataclass(frozen=True)
class Catalog:
    """Formulas and prose of one language, all YAML files of each folder merged."""

    lang: str
    formulas: Mapping[str, Mapping[str, str]]
    sections: Mapping[str, str]
    steps: Mapping[str, str]
    notes: Mapping[str, str]
    document: Mapping[str, str]


@functools.lru_cache(maxsize=4)
def catalog(lang: str) -> Catalog:
    """The formulas and the ``lang`` prose (``es`` or ``en``), from :mod:`templates.messages`."""
    prose = messages.catalog(lang)
    return Catalog(lang=lang, formulas=messages.formulas(),
                   sections=prose.get("sections", {}), steps=prose.get("steps", {}),
                   notes=prose.get("notes", {}), document=prose.get("document", {}))


def fill(template: str, values: Mapping[str, Any], *, joints=None) -> str:
    """Fill ``<<name>>`` placeholders (:func:`templates.messages.fill`); sympy values print
    as LaTeX, strings are sanitised (frame names come from exercise files)."""
    def shown(value):
        if isinstance(value, sp.Basic):
            return latex(value, joints=joints)
        if isinstance(value, str):
            return sanitize_math(value)
        return value
    return messages.fill(template, {k: shown(v) for k, v in values.items()})


@dataclass(frozen=True)
class Chain:
    """An equation: its LaTeX rows, and the sympy pieces the terminal needs."""

    rows: tuple[str, ...]
    lhs: str | None = None
    rhs: str | None = None
    forms: tuple[Any, ...] = ()
    table: tuple[tuple[str, ...], tuple[tuple, ...]] | None = None   # (columns, rows) of a table
    assignments: tuple[tuple[str, Any], ...] | None = None   # (lhs LaTeX, expr) rows of a CSE form
    unit: str | None = None      # the unit of the result (the last form), after it
    quantities: tuple[str, ...] | None = None   # "symbol = value unit" LaTeX of given values


@dataclass(frozen=True)
class Block:
    """``kind`` is ``section``, ``sentence`` (trusted prose), ``note`` (trusted prose set
    apart: what an abbreviation stands for), ``text`` (from the exercise file), ``equation``
    or ``definitions`` (named matrix entries; ``text`` is "where:")."""

    kind: str
    text: str = ""
    chain: Chain | None = None


def exercise_joints(exercise) -> dict[sp.Symbol, str]:
    """Joint variables with c/s notation for a robot exercise, {} otherwise."""
    robot = getattr(getattr(exercise, "problem", None), "robot", None)
    return joint_indices(robot.q) if robot is not None else {}


@dataclass
class _Builder:
    catalog: Catalog
    joints: Mapping[sp.Symbol, str]
    namer: EntryNamer
    blocks: list[Block] = field(default_factory=list)
    # False for the terminal, which shows a chain's forms, not its LaTeX rows: a form's
    # rows are then its whole LaTeX, unbroken (they only tell which abbreviations are used)
    broken: bool = True

    @cached_property
    def printer(self) -> LatexPrinter:
        return LatexPrinter({"joint_indices": dict(self.joints)})

    def values(self, step) -> dict[str, Any]:
        return {**dict(step.data), **dict(step.labels)}

    def add_step(self, step) -> None:
        values = self.values(step)
        if step.is_section:
            title = self.catalog.sections.get(step.key[len("section."):])
            if title is not None:
                self.blocks.append(Block("section", fill(title, values, joints=self.joints)))
            return
        sentence = self.catalog.steps.get(step.key)
        if sentence:
            self.blocks.append(Block("sentence", fill(sentence, values, joints=self.joints)))
        for value in step.data.values():
            if isinstance(value, Text):
                self.blocks.append(Block("text", value.get(self.catalog.lang)))
        formula = self.catalog.formulas.get(step.key) or {}
        quantities = step.data.get("values")
        if isinstance(quantities, Mapping) and quantities and all(
                hasattr(q, "unit") for q in quantities.values()):
            self.add_quantities(quantities)
            return
        if "columns" in formula and "rows" in step.data:
            self.add_table(formula["columns"], step.data["rows"])
            return
        if "assignments" in step.data:
            self.add_assignments(formula, step.data["assignments"], step.data["outputs"])
            return
        forms = list(step.forms)
        if not formula and not forms:
            return
        unit = step.data.get("unit")
        if unit is not None and forms:   # a numeric result: its unit after it, or per entry
            unit = uniform_unit(unit) if not isinstance(unit, str) else unit
            if unit is None:
                forms[-1] = with_units(forms[-1], step.data["unit"])
        lhs = fill(formula["lhs"], values, joints=self.joints) if formula.get("lhs") else None
        rhs = fill(formula["rhs"], values, joints=self.joints) if formula.get("rhs") else None
        if forms and isinstance(forms[-1], Mapping):
            self.add_per_frame(step, formula, forms, values, unit)
            return
        self.add_chain(lhs, rhs, forms, unit, formula.get("entries"))

    def add_table(self, columns, rows) -> None:
        """A table of values (the DH parameters) as an ``array`` with a header row."""
        printer = self.printer
        header = " & ".join(columns)
        body = [" & ".join(cell if isinstance(cell, str) else printer.doprint(cell) for cell in row)
                for row in rows]
        spec = "c|" + "c" * (len(columns) - 1)
        tex = (r"\begin{array}{%s} %s \\ \hline %s \end{array}"
               % (spec, header, r" \\ ".join(body)))
        self.blocks.append(Block("equation", chain=Chain((tex,), table=(tuple(columns), tuple(rows)))))

    def add_quantities(self, quantities) -> None:
        """The values an exercise gives, as written: ``R = 100 mm, ρ = 2700 kg/m³``."""
        printer = self.printer
        parts = []
        for symbol, quantity in quantities.items():
            unit = unit_latex(quantity.unit)
            parts.append(f"{printer.doprint(symbol)} = {printer.doprint(quantity.value)}"
                         + (UNIT_SPACE + unit if unit else ""))
        rows, current = [], ""
        for part in parts:
            if current and latex_width(current + r",\quad " + part) > TEXT_WIDTH:
                rows.append(current + ",")
                current = ""
            current = f"{current},\\quad {part}" if current else f"&{part}"
        rows.append(current)
        self.blocks.append(Block("equation", chain=Chain(tuple(rows),
                                                         quantities=tuple(parts))))

    def add_assignments(self, formula, assignments, outputs) -> None:
        """The CSE form: one row per temporary, then one per nonzero output entry."""
        printer = self.printer
        pairs = [(printer.doprint(temp), expr) for temp, expr in assignments]
        vector = outputs.cols == 1
        for i in range(outputs.rows):
            for j in range(outputs.cols):
                if outputs[i, j] != 0:
                    labels = {"i": i + 1, "j": j + 1} if not vector else {"i": i + 1}
                    pairs.append((fill(formula["entry"], labels, joints=self.joints), outputs[i, j]))
        rows = []
        for lhs, expr in pairs:
            lines = break_form(expr, printer, self.namer, TEXT_WIDTH - latex_width(lhs) - 2).lines
            rows.append(f"{lhs} &= {lines[0]}")
            rows.extend(r"&\quad " + line for line in lines[1:])
        self.blocks.append(Block("equation", chain=Chain(tuple(rows), assignments=tuple(pairs))))

    def add_per_frame(self, step, formula, forms, values, unit=None) -> None:
        """A result by frame name (``{"1": I^1, "2": I^2}``): one chain per frame."""
        for name, result in forms[-1].items():
            frame_values = {**values, "frame": str(name)}
            lhs = fill(formula.get("lhs", r"\{<<frame>>\}"), frame_values, joints=self.joints)
            rhs = fill(formula["rhs"], frame_values, joints=self.joints) \
                if formula.get("rhs") else None
            earlier = [f[name] if isinstance(f, Mapping) else f for f in forms[:-1]
                       if not isinstance(f, Mapping) or name in f]
            self.add_chain(lhs, rhs, earlier + [result], unit)

    def add_chain(self, lhs: str | None, rhs: str | None, forms: list,
                  unit: str | None = None, entries: str | None = None) -> None:
        """The rows of ``lhs = rhs = form_1 = ...``; ``unit`` (a unit string) after the last;
        ``entries`` (a symbol name, the formula's): the names of the result's entries when
        it is too wide (G_1, G_2, ... for G), never a letter of the DH table."""
        lhs_width = latex_width(lhs) + 2 if lhs else 0.0
        room = TEXT_WIDTH - lhs_width
        rows: list[str] = []
        current = f"{lhs} &= {rhs}" if lhs and rhs else (f"{lhs} &=" if lhs else "&")
        used = latex_width(rhs) if rhs else 0.0
        fresh = not rhs       # the current row has no right-hand side yet
        previous = rhs
        definitions = []
        printer = self.printer
        for number, form in enumerate(forms, start=1):
            if isinstance(form, bool) or form in (sp.true, sp.false):
                word = self.catalog.document.get("true" if bool(form) else "false")
                lines, defs = [r"\text{%s}" % word], []
            elif not self.broken:
                lines, defs = [printer.doprint(form)], []
            else:
                broken = break_form(form, printer, self.namer, room,
                                    entries if number == len(forms) else None)
                lines, defs = broken.lines, broken.definitions
            if lines[0] == previous and len(lines) == 1:
                continue
            previous = lines[0] if len(lines) == 1 else None
            definitions.extend(defs)
            glue = " " if fresh else " = "
            if len(lines) == 1 and used + latex_width(glue + lines[0]) <= room:
                current += glue + lines[0]
                used += latex_width(glue + lines[0])
                fresh = False
                continue
            if not fresh:
                rows.append(current)
                current = "&="
            current += " " + lines[0]
            rows.append(current)
            rows.extend(r"&\quad " + line for line in lines[1:])
            current, used, fresh = "&=", 0.0, True
        if current and current not in ("&", "&="):
            rows.append(current)
        if rows and unit_latex(unit or ""):
            rows[-1] += UNIT_SPACE + unit_latex(unit)
        if rows:
            self.blocks.append(Block("equation", chain=Chain(tuple(rows), lhs, rhs,
                                                             tuple(forms), unit=unit)))
        if definitions:
            def_rows = []
            for name, lines in definitions:
                def_rows.append(f"{name} &= {lines[0]}")
                def_rows.extend(r"&\quad " + line for line in lines[1:])
            self.blocks.append(Block("definitions", self.catalog.document.get("where", ""),
                                     chain=Chain(tuple(def_rows))))


_TRIG = re.compile(r"(?<![A-Za-z\\])[cs]_\{\d+\}")
_DOTS = re.compile(r"\\d?dot\{")


def _uses(block: Block, pattern: re.Pattern) -> bool:
    rows = block.chain.rows if block.chain else ()
    return any(pattern.search(text) for text in (block.text, *rows))


def _joint_letter(exercise, joints: Mapping[sp.Symbol, str]) -> str:
    """The LaTeX of the joint variables' common letter (``\theta``), or ``q``."""
    links = exercise.problem.robot.links
    bases = {symbol_parts(link.q.name)[0] for link in links
             if link.joint == "revolute" and link.q in joints}
    return symbol_latex(bases.pop()) if len(bases) == 1 else "q"


def _with_abbreviations(blocks: list[Block], exercise, joints, document) -> list[Block]:
    """The blocks with a sentence explaining c_i, s_ij and the dots after the block that
    first uses each (once per exercise)."""
    notes = []
    if joints:
        notes.append((_TRIG, fill(document["abbreviation_trig"],
                                  {"q": _joint_letter(exercise, joints)})))
    notes.append((_DOTS, document["abbreviation_dots"]))
    out: list[Block] = []
    pending: list[str] = []
    for block in blocks:
        if pending and block.kind != "definitions":   # after a matrix's named entries
            out.extend(Block("note", text) for text in pending)
            pending = []
        out.append(block)
        if block.kind in ("section", "text"):   # the file's own words explain nothing here
            continue
        for pattern, text in list(notes):
            if _uses(block, pattern):
                pending.append(text)
                notes.remove((pattern, text))
    out.extend(Block("note", text) for text in pending)
    return out


def entry_namer(exercise) -> EntryNamer:
    """The names of a too-wide matrix's entries in this exercise: none of its own symbols'
    letters, nor (for a robot) a letter of the DH table."""
    taken = {symbol_parts(symbol.name)[0] for symbol in getattr(exercise, "symbols", {}).values()
             if isinstance(symbol, sp.Symbol)}
    if exercise.kind == "robot":
        taken |= {"alpha", "theta"}
    return EntryNamer(taken=taken)


# A note that repeats what a step already said ("so the skew-symmetry property holds."):
# shown only when that step is not in the solution.
_SAID_BY_STEP = {"note.skew_symmetric": "fact.skew.holds",
                 "note.not_skew_symmetric": "fact.skew.fails"}


def solution_blocks(solution, lang: str, *, broken: bool = True) -> list[Block]:
    """The blocks of a solution's steps and notes, in order. ``broken=False`` (the
    terminal): each form's LaTeX is kept whole, not broken into rows that fit a page."""
    exercise = solution.exercise
    builder = _Builder(catalog(lang), exercise_joints(exercise), entry_namer(exercise),
                       broken=broken)
    for step in solution.steps:
        builder.add_step(step)
    stated = {step.key for step in solution.steps}
    for note in solution.notes:
        sentence = builder.catalog.notes.get(note.key)
        if sentence and _SAID_BY_STEP.get(note.key) not in stated:
            builder.blocks.append(Block("sentence", fill(sentence, dict(note.data),
                                                         joints=builder.joints)))
    return _with_abbreviations(builder.blocks, exercise, builder.joints, builder.catalog.document)
