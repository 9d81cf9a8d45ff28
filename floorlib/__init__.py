"""floorlib: lumped-chain vibration model of a multi-layer railway car floor.

>>> import floorlib as fl
>>> floor = fl.paper_floor(variant=2)
>>> floor.n
4
"""

from . import bench, comfort, design, metrics, model, transient
from .floor import Floor, chain, lumped_link, lumped_mass, paper_floor, specific_load
from .parameters import EXPECTED_UNITS, load_parameters
from .response import Modes, modes, resonance, transmissibility, transmissibility_dense
from .timedomain import TimeResponse, simulate, steady_amplitude

__all__ = [
    "EXPECTED_UNITS",
    "Floor",
    "Modes",
    "TimeResponse",
    "bench",
    "chain",
    "comfort",
    "design",
    "load_parameters",
    "lumped_link",
    "lumped_mass",
    "metrics",
    "model",
    "modes",
    "paper_floor",
    "resonance",
    "simulate",
    "specific_load",
    "steady_amplitude",
    "transient",
    "transmissibility",
    "transmissibility_dense",
]
