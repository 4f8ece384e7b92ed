"""Sphinx configuration of dipte's documentation: docs/*.md through myst-parser and the API
reference from the installed package's docstrings (`sphinx-build -W docs build/docs`)."""
import dipte

project = "dipte"
author = "the dipte authors"
copyright = "the dipte authors"
version = release = dipte.__version__

extensions = ["myst_parser", "sphinx.ext.autodoc"]
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build"]
# Docstrings say units in plain text ("[m]", "alpha''"): shown literally, not as reST roles.
default_role = "code"
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": True}
myst_heading_anchors = 3
html_theme = "alabaster"
html_static_path = []


def _plain_text(app, what, name, obj, options, lines):
    """dipte's docstrings are plain text that says units and formulas (|phi| < 1, alpha'',
    *args): characters that reST would read as markup are escaped, so they show as written."""
    import re
    for i, line in enumerate(lines):
        line = line.replace("\\", "\\\\").replace("|", "\\|").replace("*", "\\*")
        lines[i] = re.sub(r"(\w)_(?=\W|$)", r"\1\\_", line)


def setup(app):
    app.connect("autodoc-process-docstring", _plain_text)
