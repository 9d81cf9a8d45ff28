"""Sphinx extension: write the "Design your floor" page's data into the HTML output.

Loaded through ``sphinx: local_extensions`` in ``_config.yml``. When an HTML build has
finished, ``tools/export_designer.py`` writes ``_static/designer/designer-data.js`` (the
floor, the criteria and the book's admissible intervals, exported from floorlib) and the
page's no-JavaScript figure into the output, next to the page's scripts that
``html_static_path`` copied there. It is recomputed only when one of its inputs changed.
"""

from __future__ import annotations

import sys
from pathlib import Path

from sphinx.application import Sphinx
from sphinx.util import logging

sys.path.insert(0, str(Path(__file__).resolve().parent))
import export_designer  # noqa: E402

logger = logging.getLogger(__name__)


def _write_designer_data(app: Sphinx, exception: Exception | None) -> None:
    if exception is not None or app.builder.format != "html":
        return
    outdir = Path(app.outdir) / "_static" / "designer"
    target = export_designer.write(outdir, repo=Path(app.srcdir), cache=True)
    logger.info(f"designer: wrote {target.relative_to(app.outdir)}")


PAGE = "book/designer"
STATIC = ("_static", "designer")


def _static_changed(app: Sphinx, env, added, changed, removed) -> list[str]:
    """Re-write the page when one of its static files differs from the published copy.

    Sphinx copies ``html_static_path`` only when some page is written, so an edit of the
    page's JavaScript alone would never reach ``_build/html`` in an incremental build.
    """
    src, out = Path(app.srcdir).joinpath(*STATIC), Path(app.outdir).joinpath(*STATIC)
    if PAGE not in env.found_docs or not src.is_dir():
        return []
    for path in src.rglob("*"):
        if path.is_file():
            copy = out / path.relative_to(src)
            if not copy.is_file() or copy.read_bytes() != path.read_bytes():
                return [PAGE]
    return []


def setup(app: Sphinx) -> dict:
    app.connect("env-get-outdated", _static_changed)
    app.connect("build-finished", _write_designer_data)
    return {"parallel_read_safe": True, "parallel_write_safe": True, "version": "1"}
