"""The SymPy derivation of the floor's equations (paper eq. 8-14), independent of floorlib.

Importable from the repository root (``from derivation import lagrange_chain``); floorlib
never imports it.
"""
