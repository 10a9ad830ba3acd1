"""Figure files are named from exercise ids; two ids with one safe name (``cone.a`` and
``cone-a``) still get a figure each, and each exercise points at its own."""

import re
from pathlib import Path

import typer
from typer.testing import CliRunner

from robodyn.cli.render_command import register
from support.cli_apps import app_with

_BODY = """\
id: {id}
number: {number}
kind: body
title: {{es: "{title}", en: "{title}"}}
statement: {{es: "Sea el cuerpo.", en: "Consider the body."}}
body:
  shape: {shape}
  dimensions: {dimensions}
  mass: m
frames:
  "1": {{R: [[1, 0, 0], [0, 1, 0], [0, 0, 1]], p_com: [0, 0, h]}}
want: [center_of_mass, inertia_com, inertia]
"""


def _app() -> typer.Typer:
    return app_with(register)


def _write(folder: Path, name: str, **fields) -> None:
    (folder / name).write_text(_BODY.format(**fields), encoding="utf-8")


def test_colliding_ids_get_one_figure_file_each(tmp_path):
    source = tmp_path / "src"
    source.mkdir()
    _write(source, "a.yaml", id="cone.a", number=1, title="Cono", shape="cone",
           dimensions="{radius: r, height: h}")
    _write(source, "b.yaml", id="cone-a", number=2, title="Prisma", shape="cuboid",
           dimensions="{x: a, y: b, z: c}")
    out = tmp_path / "build" / "set.md"
    result = CliRunner().invoke(_app(), ["render", str(source), "--format", "md",
                                         "-o", str(out)])
    assert result.exit_code == 0, result.output
    text = out.read_text(encoding="utf-8")
    # the exercises in order, each with the figure written right after its heading
    parts = re.split(r"^## ", text, flags=re.M)
    cone = next(p for p in parts if p.startswith("Ejercicio 1. Cono"))
    prism = next(p for p in parts if p.startswith("Ejercicio 2. Prisma"))
    cone_src = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", cone)
    prism_src = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", prism)
    assert cone_src == ["set-cone-a.svg"]
    assert prism_src == ["set-cone-a-2.svg"]
    figures = sorted(p.name for p in out.parent.glob("*.svg"))
    assert figures == ["set-cone-a-2.svg", "set-cone-a.svg"]
    assert (out.parent / "set-cone-a.svg").read_bytes() != (
        out.parent / "set-cone-a-2.svg").read_bytes()


def test_a_very_long_id_gives_a_bounded_figure_name(tmp_path):
    long_id = "cono-" + "x" * 2000
    path = tmp_path / "long.yaml"
    path.write_text(f"id: {long_id}\nnumber: 1\nkind: body\ntitle: t\nstatement: s\n"
                    "body: {shape: cone, dimensions: {radius: R, height: h}, mass: m}\n", encoding="utf-8")
    out = tmp_path / "out" / "set.md"
    from robodyn.solvers.exercise.loader import load_exercise
    from robodyn.solvers.solve import solve
    from robodyn.templates.rendering import render_document
    render_document([solve(load_exercise(path))], "md", "es", out=out)
    (figure,) = [p for p in out.parent.iterdir() if p.suffix == ".svg"]
    assert len(figure.name.encode()) <= 130 and figure.name in out.read_text(encoding="utf-8")
