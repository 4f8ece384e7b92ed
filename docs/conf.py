"""Sphinx configuration of dipte's documentation: docs/*.md through myst-parser, the API
reference from the installed package's docstrings, and the tutorial and gallery from
docs/examples/ through sphinx-gallery, which runs every example when the documentation is
built (`sphinx-build -W docs build/docs`)."""
import dipte

project = "dipte"
author = "the dipte authors"
copyright = "the dipte authors"
version = release = dipte.__version__

extensions = ["myst_parser", "sphinx.ext.autodoc", "sphinx_gallery.gen_gallery"]
# docs/examples/*.py run in file-name order (the tutorial first); their pages, scripts and
# notebooks are written to docs/gallery/ (not kept in git). An example that fails fails the
# build.
sphinx_gallery_conf = {
    "examples_dirs": "examples",
    "gallery_dirs": "gallery",
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "abort_on_example_error": True,
    "download_all_examples": False,
    "write_computation_times": False,
    "show_memory": False,
    "remove_config_comments": True,
}
source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
exclude_patterns = ["_build", "examples"]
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
