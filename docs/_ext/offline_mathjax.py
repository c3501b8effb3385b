"""Serve MathJax 3 from the site itself instead of a CDN, so that the math of the built
pages renders offline (and in CI's screenshots, which have no network).

MathJax's files come from the PyPI package ``sphinx-mathjax-offline`` (part of the
``docs`` extra); only the TeX-to-CommonHTML component and what it loads are copied
(about 3 MB of the package's 24 MB). Without the package the pages keep Sphinx's default,
MathJax from its CDN.
"""

from __future__ import annotations

import importlib.util
import pathlib

from sphinx.util import logging
from sphinx.util.fileutil import copy_asset

# tex-chtml.js and what it loads on demand: fonts, TeX extensions, the menu, a11y.
PARTS = ["tex-chtml.js", "output/chtml", "input/tex/extensions", "ui", "a11y"]


def _source() -> pathlib.Path | None:
    spec = importlib.util.find_spec("sphinx-mathjax-offline")
    if spec is None or spec.origin is None:
        return None
    path = pathlib.Path(spec.origin).parent / "static" / "mathjax"
    return path if (path / "tex-chtml.js").exists() else None


def _copy(app, exception) -> None:
    source = _source()
    if exception is not None or source is None or app.builder.format != "html":
        return
    target = pathlib.Path(app.outdir) / "_static" / "mathjax"
    for part in PARTS:
        src = source / part
        if src.is_dir():
            copy_asset(src, target / part)
        else:
            target.mkdir(parents=True, exist_ok=True)
            copy_asset(src, target)


def _configure(app, config) -> None:
    if _source() is None:
        logging.getLogger(__name__).info(
            "offline_mathjax: sphinx-mathjax-offline not installed; MathJax from its CDN")
        return
    config.mathjax_path = "mathjax/tex-chtml.js"


def setup(app):
    app.connect("config-inited", _configure)
    app.connect("build-finished", _copy)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
