"""robodyn's presentation layer: Jinja templates per format, prose per language, renderers."""
