"""robodyn's presentation layer: Jinja templates per format, prose per language, renderers."""

from pathlib import Path

TEMPLATES_DIR = Path(__file__).resolve().parent
