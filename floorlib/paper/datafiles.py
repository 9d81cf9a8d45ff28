"""Where the paper's data files are: package data of :mod:`floorlib.paper`.

In the repository ``floorlib/paper/data`` is a link to ``data/`` (the one home of the
paper's tables and parameters); the wheel carries the files themselves (``pyproject.toml``,
``package-data``), so an installed floorlib reads them without the checkout.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

__all__ = ["DATA", "data_path"]

#: the folder of the paper's data files (parameter file, printed tables, claims)
DATA = Path(str(resources.files("floorlib.paper") / "data"))


def data_path(name: str) -> Path:
    """The path of one of the paper's data files, e.g. ``data_path("floor_parameters.yml")``.

    Parameters
    ----------
    name : str
        File name inside the data folder.

    Returns
    -------
    pathlib.Path
    """
    return DATA / name
