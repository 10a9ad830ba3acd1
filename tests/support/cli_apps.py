"""A Typer app holding one registered command, for CliRunner tests of that command alone."""

from __future__ import annotations

import typer


def app_with(register) -> typer.Typer:
    """An app with the command ``register`` adds, plus a second command that keeps it a
    named subcommand (typer collapses an app of one command into that command)."""
    app = typer.Typer()
    register(app)

    @app.command()
    def other() -> None:
        pass
    return app
