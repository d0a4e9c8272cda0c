"""Sphinx configuration of the uavtools documentation.

Build with ``python -m sphinx -W -b html docs docs/_build/html`` (``pip install -e ".[docs]"``).
The gallery (``docs/gallery/*.py``) runs when the docs build, with JSBSim, and shows its figures.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
sys.path.insert(0, str(DOCS.parent))
os.environ.setdefault("MPLBACKEND", "Agg")

import uavtools  # noqa: E402

project = "uavtools"
author = "the uavtools developers"
copyright = "2026, the uavtools developers"
version = release = uavtools.__version__

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.intersphinx",
    "sphinx.ext.mathjax",
    "numpydoc",
    "sphinx_gallery.gen_gallery",
]

source_suffix = {".md": "markdown", ".rst": "restructuredtext"}
exclude_patterns = ["_build", "gallery/README.rst", "Thumbs.db", ".DS_Store"]
root_doc = "index"
templates_path = ["_templates"]

# MyST: fenced ```{directive} blocks, $math$, anchors for every heading down to level 3
myst_enable_extensions = ["colon_fence", "dollarmath", "deflist"]
myst_heading_anchors = 3

# autodoc + numpydoc: the reference shows every public name's docstring
autodoc_typehints = "none"
autodoc_member_order = "bysource"
autosummary_generate = True
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False

# with -W every warning is an error: a link between pages or to a heading that does not resolve
# (MyST), a toctree entry, a docstring numpydoc cannot parse. Python cross-references inside the
# docstrings (:func:, :class:) are not checked (nitpicky off: numpydoc's plain types, 'float' or
# 'sequence of 3 float', would each be one); docs/check_site.py checks every link of the built site
nitpicky = False

intersphinx_mapping = {}

sphinx_gallery_conf = {
    "examples_dirs": "gallery",
    "gallery_dirs": "auto_examples",
    "filename_pattern": r"/plot_",
    "within_subsection_order": "FileNameSortKey",
    "download_all_examples": False,
    "remove_config_comments": True,
    "matplotlib_animations": False,
    "image_scrapers": ("matplotlib",),
    "reset_modules": ("matplotlib",),
    "abort_on_example_error": True,
    "show_memory": False,
    "plot_gallery": "True",
}

html_theme = "furo"
html_title = f"uavtools {release}"
