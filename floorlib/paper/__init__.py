"""floorlib.paper: what belongs to Holovashchenko, Shostak and Tkachenko (2025).

Its parameter file and presets, eq. 1-7 and 19-20, the printed tables, its claims and the
scorecard that checks them. The core (``floorlib``) never imports this package.
"""
