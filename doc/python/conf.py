# The Python package's API reference, from its docstrings (Sphinx autodoc
# and napoleon for numpy-style sections).  The tests build it with -W:
# a docstring that Sphinx cannot read is a failing test.
project = "jamscope"
extensions = ["sphinx.ext.autodoc", "sphinx.ext.napoleon"]
autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False}
napoleon_numpy_docstring = True
napoleon_google_docstring = False
html_theme = "basic"
exclude_patterns = ["_build"]
