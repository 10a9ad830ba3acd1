"""robodyn's command-line interface (Typer)."""
