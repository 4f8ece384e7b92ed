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


#: Section headings of numpydoc's layout (tests/python/test_numpydoc.py checks the docstrings).
_SECTIONS = ("Parameters", "Returns", "Yields", "Raises", "Warns", "See Also", "Notes", "Examples",
             "Attributes", "Methods")


def _numpydoc_sections(what, lines):
    """A function's, method's or class's docstring in numpydoc's layout, as reST field lists
    (sphinx.ext.napoleon's NumpyDocstring, called here rather than as an extension: napoleon
    would also read the first line of every property docstring, "meaning: detail", as
    "type: description"). Other docstrings are returned as they are."""
    if what not in ("function", "method", "class", "exception") or not any(
            a.strip() in _SECTIONS and b.strip() and set(b.strip()) == {"-"} for a, b in zip(lines, lines[1:])):
        return lines
    from sphinx.ext.napoleon import Config, NumpyDocstring
    config = Config(napoleon_google_docstring=False, napoleon_numpy_docstring=True, napoleon_use_rtype=False)
    return NumpyDocstring(lines, config, what=what).lines()


def _plain_text(app, what, name, obj, options, lines):
    """dipte's docstrings are plain text that says units and formulas (|phi| < 1, alpha'',
    *args): characters that reST would read as markup are escaped, so they show as written.
    A docstring in numpydoc's layout becomes field lists first (_numpydoc_sections); what
    that made markup (":param x:", ".. rubric::", a return type ":returns: *Chart* --") stays
    markup and the text after it is escaped; a doctest block (">>>" up to the next blank line)
    is literal and kept as it is."""
    import re
    lines[:] = _numpydoc_sections(what, list(lines))
    doctest = False
    for i, line in enumerate(lines):
        doctest = line.lstrip().startswith(">>>") or (doctest and line.strip() != "")
        if doctest:
            continue
        head = re.match(r"\s*(\.\. \w+::|:\w+(?: [^:]+)?:(?=\s|$)(?: \*[^*]+\* --)?)", line)
        start = head.end() if head else 0
        text = line[start:].replace("\\", "\\\\").replace("|", "\\|").replace("*", "\\*")
        lines[i] = line[:start] + re.sub(r"(\w)_(?=\W|$)", r"\1\\_", text)


def setup(app):
    app.connect("autodoc-process-docstring", _plain_text)
