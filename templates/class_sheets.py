r"""A class's variants -> files: each student's problem sheet, the teacher's key, variants.json.

In: :class:`~robodyn.solvers.variants.class_sheets.ClassVariants`, the output folder, the
format (``pdf`` | ``html``), the language and the key's form (``solutions``: each exercise's
worked solution once, symbolically, as it is the same for everyone, then one section per
student with their statements and the "Numerical values" of the solution at their numbers;
``table``: one table of every student's numeric answers). Out: ``DIR/<student_id>.<fmt>``, ``DIR/key.<fmt>``, ``DIR/variants.json``,
each written atomically (never over an input, never outside DIR: the ids are safe file names,
checked by the roster reader, and checked again here).

PDF: every sheet goes into ONE LaTeX document (each starts on a new page and announces its
first page in the log, ``ROBODYN-SHEET:<n>:<page>``), typeset once, then split per student
(:mod:`.pdf_split`: each student's pages and the objects they use, fonts once; poppler's
``pdfseparate``/``pdfunite`` for a PDF of another form): one TeX run for the class instead
of one per student. The key is a second document. Figures are drawn at each student's numbers, once per
distinct set of the numbers a figure depends on (a robot's lengths, a body's sizes), by
forked worker processes, one per processor (matplotlib's 3-D drawing is what costs here).
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path
from typing import Callable, Iterable

from markupsafe import Markup

from robodyn.solvers.errors import OutputError
from robodyn.solvers.output_files import write_atomic
from robodyn.solvers.time_limit import stage
from robodyn.solvers.variants.roster import safe_student_id
from robodyn.solvers.variants.solution import split_numeric
from robodyn.solvers.variants.variants_file import variants_text
from robodyn.templates import figures
from robodyn.templates.messages import catalog
from robodyn.templates.inline import tex_text
from robodyn.templates.figure_refs import figure_numbers
from robodyn.templates.pdf_split import PdfPages, UnsupportedPdf
from robodyn.templates.figure_captions import caption, html_figure
from robodyn.templates.rendering import _environment, _exercise_context

__all__ = ["write_sheets", "SHEET_FORMATS", "KEY_FORMATS"]

SHEET_FORMATS = ("pdf", "html")
KEY_FORMATS = ("solutions", "table")
_PAGE_MARK = re.compile(r"^ROBODYN-SHEET:(\d+):(\d+)", re.M)
_PAGES = re.compile(r"Output written on .*?\((\d+) pages?", re.S)


def _sheets_environment(fmt: str):
    import jinja2
    env = _environment("tex" if fmt == "pdf" else "html")
    folders = [Path(__file__).parent / "sheets", Path(__file__).parent / ("tex" if fmt == "pdf" else "html")]
    env.loader = jinja2.FileSystemLoader([str(f) for f in folders])
    return env


def write_sheets(out: Path, variants, fmt: str, lang: str, *, key_format: str = "solutions",
                 protect: Iterable[Path] = (), progress: Callable[[int, int], None] | None = None) -> list[Path]:
    """Write the class's files into ``out``; returns their paths."""
    if fmt not in SHEET_FORMATS:
        raise OutputError(f"unknown format {fmt!r} for sheets ({', '.join(SHEET_FORMATS)})")
    if key_format not in KEY_FORMATS:
        raise OutputError(f"unknown key format {key_format!r} ({', '.join(KEY_FORMATS)})")
    for sheet in variants.sheets:
        if not safe_student_id(sheet.student.id):
            raise OutputError(f"student id {sheet.student.id!r} is not a safe file name")
    protect = {Path(p) for p in protect}
    out = Path(out)
    written = [write_atomic(out / "variants.json", variants_text(variants.table), protect=protect)]
    if fmt == "html":
        return written + _html(out, variants, lang, key_format, protect, progress)
    return written + _pdf(out, variants, lang, key_format, protect, progress)


def _words(lang: str):
    return catalog(lang)["sheets"], catalog(lang)["document"]


def _table(variants, lang: str, escape) -> dict:
    """Every student's numeric answers: one row per student, exercise and result."""
    from robodyn.templates.notation import format_number
    words, _ = _words(lang)
    rows = []
    for sheet in variants.sheets:
        for solution in sheet.solutions:
            for key, value in solution.numeric.items():
                if isinstance(value, dict) or isinstance(value, bool):
                    continue
                entries = list(value) if hasattr(value, "shape") else [value]
                try:
                    shown = ", ".join(format_number(e, times="×", power="^") for e in entries)
                except (TypeError, ValueError):
                    continue
                rows.append((f"{sheet.student.name} ({sheet.student.id})", str(solution.exercise.id), key, shown))
    header = (words["student"], words["exercise"], words["item"], words["value"])
    return {"title": escape(words["table_title"]), "header": [escape(h) for h in header],
            "rows": [[escape(cell) for cell in row] for row in rows]}


def _html(out, variants, lang, key_format, protect, progress) -> list[Path]:
    words, document = _words(lang)
    env = _sheets_environment("html")
    exercise = env.get_template("exercise.html")
    written, sheets = [], []
    made: dict[tuple, dict | None] = {}

    def figure(solution, number):   # drawn once per distinct set of the numbers it depends on
        key = (_figure_key(solution), number)
        if key not in made:
            made[key] = html_figure(solution, lang, number)
        return made[key]

    for done, sheet in enumerate(variants.sheets, start=1):
        numbers = figure_numbers(sheet.solutions)
        fragments = [Markup(exercise.render(_exercise_context(s, "html", lang, with_solutions=False,
                                                              figure=figure(s, n), by_label=numbers.by_label)))
                     for s, n in zip(sheet.solutions, numbers.by_exercise)]
        page = env.get_template("key.html").render(
            lang=lang, title=words["sheet_title"], table=None, shared=None, shared_title="",
            sheets=[{"student_word": words["student"], "name": sheet.student.name,
                     "id": sheet.student.id, "exercises": fragments}])
        written.append(write_atomic(out / f"{sheet.student.id}.html", page, protect=protect))
        if key_format == "solutions":
            sheets.append({"student_word": words["student"], "name": sheet.student.name,
                           "id": sheet.student.id,
                           "exercises": [Markup(exercise.render(_exercise_context(
                               split_numeric(s)[1], "html", lang, with_solutions=True, figure=None,
                               by_label=numbers.by_label)))
                               for s in sheet.solutions]})
        if progress:
            progress(done, len(variants.sheets))
    table = _table(variants, lang, str) if key_format == "table" else None
    shared_labels = figure_numbers(variants.symbolic).by_label
    shared = [] if key_format != "solutions" else [
        Markup(exercise.render(_exercise_context(split_numeric(s)[0], "html", lang, with_solutions=True,
                                                 figure=None, by_label=shared_labels)))
        for s in variants.symbolic]
    key = env.get_template("key.html").render(lang=lang, title=words["key_title"], sheets=sheets,
                                              table=table, shared=shared, shared_title=words["shared_title"])
    written.append(write_atomic(out / "key.html", key, protect=protect))
    return written


def _figure_inputs(solution) -> set:
    """The symbols a figure is drawn with (:mod:`.figures`: a robot's T0; a body's shape,
    centre of mass and frames), or None when that is not known (a composite: every value)."""
    exercise = solution.exercise
    problem = exercise.problem
    exprs: list = []
    if exercise.kind == "robot":
        exprs = list(solution.results.get("T0", {}).values())
    elif getattr(problem, "body", None) is not None and problem.body.shape not in ("composite", "custom"):
        exprs = [*problem.body.dimensions.values(), solution.results.get("center_of_mass")]
        for frame in problem.frames:
            exprs += [frame.R, frame.origin, frame.p_com]
    else:
        return None
    found: set = set()
    for expr in exprs:
        found |= getattr(expr, "free_symbols", set())
    return found


def _figure_key(solution) -> tuple:
    """What the figure depends on: the exercise and the values of the symbols it is drawn with."""
    values = solution.exercise.problem.values
    inputs = _figure_inputs(solution)
    used = sorted((s.name, str(getattr(v, "si", v))) for s, v in values.items() if inputs is None or s in inputs)
    return (str(solution.exercise.id), tuple(used))


_figure_jobs: list = []


def _draw(index: int) -> bytes | None:
    return figures.figure_pdf(_figure_jobs[index])


def _set_jobs(jobs: list) -> None:
    global _figure_jobs
    from robodyn.solvers.time_limit import forget_inherited_limits
    forget_inherited_limits()   # the command's time limit is the parent's to enforce
    _figure_jobs = jobs


def _draw_figures(variants, work: Path) -> dict[tuple, str | None]:
    """Every distinct figure of the class as ``work/figure-<n>.pdf``: {figure key: file name}.

    The first figure of each exercise is drawn here, before the workers fork: they inherit
    matplotlib imported, its fonts loaded and every label's parsed mathtext
    (:mod:`.figures.mathtext_cache`), instead of each paying for them again."""
    import multiprocessing
    import os
    distinct: dict[tuple, object] = {}
    for sheet in variants.sheets:
        for solution in sheet.solutions:
            distinct.setdefault(_figure_key(solution), solution)
    keys, jobs = list(distinct), list(distinct.values())
    drawn: list = [None] * len(jobs)
    first_of_exercise: dict[str, int] = {}
    for index, key in enumerate(keys):
        first_of_exercise.setdefault(key[0], index)
    warmed = set(first_of_exercise.values())
    for index in warmed:
        drawn[index] = figures.figure_pdf(jobs[index])
    rest = [index for index in range(len(jobs)) if index not in warmed]
    cpus = os.cpu_count() or 1
    if cpus > 1 and len(rest) > 4 and "fork" in multiprocessing.get_all_start_methods():
        from concurrent.futures import ProcessPoolExecutor
        global _figure_jobs
        _figure_jobs = jobs    # forked workers inherit the solutions: nothing is pickled on the way in
        with ProcessPoolExecutor(max_workers=cpus, mp_context=multiprocessing.get_context("fork"),
                                 initializer=_set_jobs, initargs=(jobs,)) as pool:
            for index, data in zip(rest, pool.map(_draw, rest, chunksize=max(1, len(rest) // (4 * cpus)))):
                drawn[index] = data
        _figure_jobs = []
    else:
        for index in rest:
            drawn[index] = figures.figure_pdf(jobs[index])
    names: dict[tuple, str | None] = {}
    for number, (key, data) in enumerate(zip(keys, drawn), start=1):
        names[key] = None
        if data is not None:
            names[key] = f"figure-{number}.pdf"
            (work / names[key]).write_bytes(data)
    return names


def _figure_file(solution, lang: str, names: dict, number: int | None) -> dict | None:
    name = names.get(_figure_key(solution))
    return None if name is None or number is None else {"src": name, **caption(solution, lang, "tex", number)}


def _tex_document(env, lang, sheets, table=None, shared=None, split=False) -> str:
    _, document = _words(lang)
    return env.get_template("sheets.tex").render(babel=document["babel"], sheets=sheets, table=table,
                                                 shared=shared, split=split)


def _key_document(env, exercise, variants, lang, key_format, keys) -> str:
    """The key's LaTeX: the shared symbolic solutions and each student's section, or the table."""
    words, _ = _words(lang)
    table = _table(variants, lang, tex_text) if key_format == "table" else None
    if table is not None:
        table = {**table, "header": " & ".join(table["header"]),
                 "rows": [" & ".join(row) for row in table["rows"]]}
    shared = None
    if key_format == "solutions":
        shared_labels = figure_numbers(variants.symbolic).by_label
        shared = {"title": tex_text(words["shared_title"]),
                  "exercises": [exercise.render(_exercise_context(split_numeric(s)[0], "tex", lang,
                                                                  with_solutions=True, figure=None,
                                                                  by_label=shared_labels))
                                for s in variants.symbolic]}
    return _tex_document(env, lang, keys, table, shared)


def _pdf(out, variants, lang, key_format, protect, progress) -> list[Path]:
    from robodyn.templates.pdf import compile_pdf
    words, _ = _words(lang)
    env = _sheets_environment("pdf")
    exercise = env.get_template("exercise.tex")
    total = len(variants.sheets)
    with tempfile.TemporaryDirectory(prefix="robodyn-sheets-") as folder:
        work = Path(folder)
        with stage("drawing the figures"):
            names = _draw_figures(variants, work)
        sheets, keys = [], []
        for index, sheet in enumerate(variants.sheets):
            student = {"index": index, "student_word": tex_text(words["student"]),
                       "name": tex_text(sheet.student.name), "id": tex_text(sheet.student.id)}
            numbers = figure_numbers(sheet.solutions)
            shown = [(s, _figure_file(s, lang, names, n)) for s, n in zip(sheet.solutions, numbers.by_exercise)]
            sheets.append({**student, "title": tex_text(words["sheet_title"]),
                           "exercises": [exercise.render(_exercise_context(s, "tex", lang, with_solutions=False,
                                                                           figure=f, by_label=numbers.by_label))
                                         for s, f in shown]})
            if key_format == "solutions":
                keys.append({**student, "title": tex_text(words["key_title"]),
                             "exercises": [exercise.render(_exercise_context(
                                 split_numeric(s)[1], "tex", lang, with_solutions=True, figure=None,
                                 by_label=numbers.by_label))
                                 for s in sheet.solutions]})
            if progress:
                progress(index + 1, total + 2)
        source = work / "sheets.tex"
        source.write_text(_tex_document(env, lang, sheets, split=True), encoding="utf-8")
        from concurrent.futures import ThreadPoolExecutor
        # the two TeX runs are one process each: the sheets' runs while the key is written
        # and typeset (two processors busy instead of one)
        with stage("typesetting the sheets and the key"), ThreadPoolExecutor(max_workers=1) as tex:
            sheets_pdf = tex.submit(compile_pdf, source)
            key_source = work / "key.tex"
            key_source.write_text(_key_document(env, exercise, variants, lang, key_format, keys), encoding="utf-8")
            key_pdf = compile_pdf(key_source)
            pdf = sheets_pdf.result()
        written = _split(pdf, source.with_suffix(".log"), variants, out, protect, work)
        if progress:
            progress(total + 1, total + 2)
        written.append(write_atomic(out / "key.pdf", key_pdf.read_bytes(), protect=protect))
        if progress:
            progress(total + 2, total + 2)
    return written


def _page_ranges(log: Path, variants) -> list[tuple[int, int]]:
    """Each student's (first, last) page of the class's document, by the marks in the TeX log."""
    text = log.read_text(encoding="latin-1")
    starts = {int(n): int(page) for n, page in _PAGE_MARK.findall(text)}
    pages = _PAGES.search(text)
    count = int(pages.group(1)) if pages else None
    if count is None or len(starts) != len(variants.sheets):
        raise OutputError("the sheets' document did not mark every student's first page")
    ranges = []
    for index in range(len(variants.sheets)):
        last = starts[index + 1] - 1 if index + 1 < len(variants.sheets) else count
        ranges.append((starts[index], last))
    return ranges


def _split(pdf: Path, log: Path, variants, out: Path, protect, work: Path) -> list[Path]:
    """One PDF per student from the class's document: each student's pages with the objects
    they use, copied once (:mod:`.pdf_split`); poppler's tools when the PDF is not of the
    form that reads."""
    ranges = _page_ranges(log, variants)
    with stage("splitting the sheets"):
        try:
            document = PdfPages(pdf.read_bytes())
        except UnsupportedPdf:
            return _split_with_poppler(pdf, ranges, variants, out, protect, work)
        return [write_atomic(out / f"{sheet.student.id}.pdf", document.extract(first, last), protect=protect)
                for sheet, (first, last) in zip(variants.sheets, ranges)]


def _split_with_poppler(pdf: Path, ranges, variants, out: Path, protect, work: Path) -> list[Path]:
    """:func:`_split` by poppler's ``pdfseparate`` and ``pdfunite`` (bigger files: each
    page carries its fonts)."""
    if not (shutil.which("pdfseparate") and shutil.which("pdfunite")):
        raise OutputError("splitting the sheets needs poppler's pdfseparate and pdfunite "
                          "(apt-get install poppler-utils)")
    pieces = work / "pages"
    pieces.mkdir()

    def unite(index: int) -> Path:
        first, last = ranges[index]
        target = work / f"student-{index}.pdf"
        parts = [str(pieces / f"p-{page}.pdf") for page in range(first, last + 1)]
        if len(parts) == 1:
            shutil.copyfile(parts[0], target)
        else:
            subprocess.run(["pdfunite", *parts, str(target)], check=True, capture_output=True, timeout=120)
        return target

    subprocess.run(["pdfseparate", str(pdf), str(pieces / "p-%d.pdf")], check=True,
                   capture_output=True, timeout=300)
    from concurrent.futures import ThreadPoolExecutor
    import os
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:   # the work is in pdfunite
        united = list(pool.map(unite, range(len(variants.sheets))))
    return [write_atomic(out / f"{sheet.student.id}.pdf", target.read_bytes(), protect=protect)
            for sheet, target in zip(variants.sheets, united)]
