"""floorlib.book: what only the book needs.

The figure style and per-figure helpers (``floorlib.book.figures``) and the notebooks'
parameter checks (:mod:`floorlib.book.checks`). Neither the core nor :mod:`floorlib.paper`
imports this package.
"""
