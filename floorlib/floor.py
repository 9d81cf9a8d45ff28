"""The floor as an oscillating chain: lumped masses joined by spring-damper links.

Mass ``i`` sits on link ``i``; link 0 joins the first mass to the car base, whose motion
y0(t) is prescribed. A chain of any length is one :class:`Floor`; the paper's two variants
are data (``data/floor_parameters.yml``) turned into lumped values by eq. 1-7 and 19-20.
All arrays broadcast like numpy: the last axis is the chain, the leading axes are designs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .parameters import load_parameters, to_si


@dataclass(frozen=True)
class Floor:
    """A chain of masses [kg], link stiffnesses [N/m] and link damping coefficients [N s/m].

    Arrays have shape ``shape + (n,)``, ordered bottom (car base side) to top (floor surface).
    """

    masses: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    mass_names: tuple[str, ...]
    link_names: tuple[str, ...]
    params: dict = field(default_factory=dict)
    variant: int | None = None

    @property
    def n(self) -> int:
        """Number of masses in the chain."""
        return self.masses.shape[-1]

    @property
    def shape(self) -> tuple[int, ...]:
        """Shape of the design grid (``()`` for a single design)."""
        return self.masses.shape[:-1]

    def __getitem__(self, index) -> Floor:
        """One design (or a sub-grid) of a grid of designs, e.g. ``grid[3, 7]``."""
        if not isinstance(index, tuple):
            index = (index,)
        if len(index) > len(self.shape):
            raise IndexError(f"index {index} has more axes than the design grid {self.shape}")
        sub = index + (slice(None),)
        params = {k: np.broadcast_to(v, self.shape)[index] for k, v in self.params.items()}
        return Floor(
            self.masses[sub],
            self.stiffness[sub],
            self.damping[sub],
            self.mass_names,
            self.link_names,
            params,
            self.variant,
        )


def chain(masses, stiffness, damping, mass_names=None, link_names=None) -> Floor:
    """A :class:`Floor` for any chain: masses [kg], stiffness [N/m], damping [N s/m].

    The last axis is the chain (bottom to top); leading axes broadcast. Masses and stiffnesses
    must be positive, damping non-negative, all finite.
    """
    arrays = {}
    for name, value, allow_zero in (
        ("masses", masses, False),
        ("stiffness", stiffness, False),
        ("damping", damping, True),
    ):
        a = np.asarray(value, dtype=float)
        if a.ndim == 0:
            a = a[None]
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name}: {value!r} contains NaN or infinity (expected finite values)")
        bad = a < 0 if allow_zero else a <= 0
        if np.any(bad):
            expect = "non-negative" if allow_zero else "positive"
            raise ValueError(
                f"{name}: {a[bad].ravel()[:3]} not {expect} (expected {expect} values)"
            )
        arrays[name] = a
    n = {a.shape[-1] for a in arrays.values()}
    if len(n) != 1:
        shapes = {k: a.shape for k, a in arrays.items()}
        raise ValueError(f"chain: masses, stiffness, damping differ in chain length: {shapes}")
    (n,) = n
    shape = np.broadcast_shapes(*(a.shape[:-1] for a in arrays.values()))
    m, k, b = (np.broadcast_to(arrays[x], shape + (n,)).copy() for x in arrays)
    mass_names = (
        tuple(mass_names) if mass_names is not None else tuple(f"m{i + 1}" for i in range(n))
    )
    link_names = (
        tuple(link_names) if link_names is not None else tuple(f"link {i + 1}" for i in range(n))
    )
    if len(mass_names) != n or len(link_names) != n:
        raise ValueError(f"chain: need {n} mass names and {n} link names")
    return Floor(m, k, b, mass_names, link_names)


# --- the paper's elements: specific (per-area) parameters -> lumped ones -------------------


def lumped_mass(element: str, p: dict):
    """Lumped mass [kg] of a rigid layer over the area S (eq. 2, 4, 7)."""
    if element == "beams":  # eq. 2: m3 = gamma_w F S / sp
        return p["rho_w"] * p["F"] * p["S"] / p["sp"]
    if element == "plywood":  # eq. 4: m5 = d S gamma_p
        return p["d"] * p["S"] * p["rho_p"]
    if element == "load":  # eq. 7: specific load mp times the area
        return p["mp"] * p["S"]
    raise ValueError(f"unknown mass element {element!r}; expected beams, plywood or load")


def lumped_link(element: str, p: dict):
    """Lumped stiffness [N/m] and damping [N s/m] of an elastic layer over S (eq. 1, 3, 5, 6, 19, 20)."""
    if element == "absorbers":  # eq. 1, 19, 20: C2 = Cra Era S, beta2 = bra Era S
        return p["Cra"] * p["Era"] * p["S"], p["bra"] * p["Era"] * p["S"]
    if element == "membrane_strips":  # eq. 3: C4 = Cam S a / sp
        share = p["S"] * p["a"] / p["sp"]
        return p["Cam"] * share, p["bam"] * share
    if element == "membrane_layer":  # eq. 5: C6 = Cam S
        return p["Cam"] * p["S"], p["bam"] * p["S"]
    if element == "covering":  # eq. 6: C7 = Ccov S
        return p["Ccov"] * p["S"], p["bcov"] * p["S"]
    raise ValueError(
        f"unknown link element {element!r}; expected absorbers, membrane_strips, membrane_layer or covering"
    )


def specific_load(n_passengers, fill, passenger_mass, seats_mass, floor_area):
    """Specific load mp [kg/m^2] of eq. 7: (np kp mpas + mseat) / Sv."""
    values = dict(
        n_passengers=n_passengers,
        fill=fill,
        passenger_mass=passenger_mass,
        seats_mass=seats_mass,
        floor_area=floor_area,
    )
    for name, v in values.items():
        a = np.asarray(v, dtype=float)
        if not np.all(np.isfinite(a)) or np.any(a < 0) or (name == "floor_area" and np.any(a <= 0)):
            raise ValueError(
                f"specific_load: {name}={v!r} must be finite and non-negative (area > 0)"
            )
    return (n_passengers * fill * passenger_mass + seats_mass) / floor_area


def paper_floor(
    variant: int = 2, preset: str = "as_printed", path: str | Path | None = None, **overrides
) -> Floor:
    """The paper's floor: variant 1 (five layers, 3 masses) or 2 (seven layers, 4 masses).

    Parameters
    ----------
    variant : 1 or 2
    preset : str
        A named override set of the parameter file: ``"as_printed"`` (the section 5.3 example values) or
        ``"bench_corrected"`` (absorber stiffness recomputed from Table 1).
    path : path, optional
        Another parameter file.
    **overrides
        Any parameter by name, in its SI unit (see ``fl.parameters.EXPECTED_UNITS``) or as a
        pint Quantity; arrays broadcast into a grid of designs, e.g. ``Era=E[:, None], mp=M[None, :]``.
    """
    pf = load_parameters(path)
    if isinstance(variant, bool) or variant not in pf.variants:
        raise ValueError(
            f"variant: {variant!r} is not a floor variant; expected one of {sorted(pf.variants)}"
        )
    if preset not in pf.presets:
        raise ValueError(f"preset: {preset!r} is unknown; expected one of {sorted(pf.presets)}")
    p = pf.values()
    p.update({name: q.value for name, q in pf.presets[preset].items()})
    for name, value in overrides.items():
        p[name] = to_si(name, value)
    spec = pf.variants[variant]
    masses = [lumped_mass(element, p) for _, element in spec["masses"]]
    links = [lumped_link(element, p) for _, element in spec["links"]]
    shape = np.broadcast_shapes(*(np.shape(v) for v in p.values()))

    def stack(values):
        return np.stack(
            [np.broadcast_to(np.asarray(v, dtype=float), shape) for v in values], axis=-1
        )

    return Floor(
        masses=stack(masses),
        stiffness=stack([k for k, _ in links]),
        damping=stack([b for _, b in links]),
        mass_names=tuple(name for name, _ in spec["masses"]),
        link_names=tuple(name for name, _ in spec["links"]),
        params=p,
        variant=variant,
    )
