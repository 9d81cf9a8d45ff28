"""Symbolic derivation of the floor's equations of motion (paper eq. 8-14) with SymPy.

A chain of ``n`` rigid masses stacked on a moving car base. Link ``i`` (a spring
``c_i`` in parallel with a viscous damper ``beta_i``) joins mass ``i-1`` to mass
``i``; "mass 0" is the car base with the prescribed motion ``y_0(t)``. From the
kinetic energy ``K``, the potential energy ``P`` and the dissipation function
``D`` (paper eq. 10-12), Lagrange's equation of the second kind (eq. 8) gives
the equations of motion, which this module puts in the matrix form

    M q'' + B q' + C q = b0 y0' + c0 y0,

and from there the transfer functions ``Y_i(s)/Y_0(s)``, the characteristic
polynomial and numeric (lambdified) versions to check the numeric library
``floorlib`` against.

This module is deliberately independent of floorlib: floorlib is numeric and
never imports it; tests and the derivation notebooks import it from the
repository root as ``from derivation import lagrange_chain``.

Examples
--------
>>> ch = paper_chain(variant=1)
>>> [str(q) for q in ch.coords]
['y_3(t)', 'y_5(t)', 'y_p(t)']
>>> M, B, C, b0, c0 = matrices(ch)
>>> C
Matrix([
[C_2 + C_4,      -C_4,    0],
[     -C_4, C_4 + C_7, -C_7],
[        0,      -C_7,  C_7]])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

__all__ = [
    "Chain",
    "build_chain",
    "paper_chain",
    "energies",
    "lagrange_equations",
    "matrices",
    "cauchy_form",
    "paper_eq13",
    "dynamic_matrix",
    "characteristic_polynomial",
    "link_impedances",
    "continuants",
    "ring",
    "ring_det",
    "same_fraction",
    "transfer_functions",
    "numeric_matrices",
    "numeric_transfer",
    "t",
    "s",
]

#: time and the Laplace variable
t = sp.Symbol("t", real=True)
s = sp.Symbol("s")


@dataclass(frozen=True)
class Chain:
    """A symbolic chain of masses on a moving base.

    Attributes
    ----------
    coords : list of sympy functions of ``t``
        Generalised coordinates ``q_1 .. q_n`` (bottom to top).
    base : sympy function of ``t``
        The prescribed base motion ``y_0(t)``.
    masses, stiffness, damping : list of sympy symbols
        ``m_i`` of mass ``i`` and ``c_i``, ``beta_i`` of link ``i`` (link ``i``
        joins mass ``i-1``, the base for ``i = 1``, to mass ``i``).
    """

    coords: list
    base: sp.Expr
    masses: list
    stiffness: list
    damping: list

    @property
    def n(self) -> int:
        """Number of masses."""
        return len(self.coords)

    @property
    def parameters(self) -> list:
        """All parameter symbols: masses, then stiffnesses, then dampings (distinct, in order)."""
        out = []
        for sym in [*self.masses, *self.stiffness, *self.damping]:
            if sym not in out:
                out.append(sym)
        return out


def _check_n(n) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 1:
        raise ValueError(f"n: got {n!r}, expected a positive integer number of masses")
    return int(n)


def build_chain(n, coord_names=None, mass_names=None, link_names=None, base_name="0") -> Chain:
    """A chain of ``n`` masses with positive symbols.

    Parameters
    ----------
    n : int
        Number of masses (>= 1).
    coord_names : list of str, optional
        Subscripts of the coordinates ``y_<name>``; default ``1 .. n``.
    mass_names : list of str, optional
        Subscripts of the masses ``m_<name>``; equal names give one shared
        symbol (the paper's two plywood layers share ``m_5``). Default: the
        coordinate subscripts.
    link_names : list of str, optional
        Subscripts of the links: stiffness ``C_<name>``, damping ``beta_<name>``.
        Default ``1 .. n``.
    base_name : str
        Subscript of the base coordinate (``y_0``).

    Examples
    --------
    >>> ch = build_chain(2)
    >>> ch.masses, ch.stiffness, ch.damping
    ([m_1, m_2], [C_1, C_2], [beta_1, beta_2])
    """
    n = _check_n(n)
    coord_names = [str(i) for i in range(1, n + 1)] if coord_names is None else list(coord_names)
    mass_names = list(coord_names) if mass_names is None else list(mass_names)
    link_names = [str(i) for i in range(1, n + 1)] if link_names is None else list(link_names)
    for label, names in (("coord_names", coord_names), ("mass_names", mass_names)):
        if len(names) != n:
            raise ValueError(f"{label}: got {len(names)} names, expected n = {n}")
    if len(link_names) != n:
        raise ValueError(f"link_names: got {len(link_names)} names, expected n = {n}")
    coords = [sp.Function(f"y_{name}", real=True)(t) for name in coord_names]
    base = sp.Function(f"y_{base_name}", real=True)(t)
    masses = [sp.Symbol(f"m_{name}", positive=True) for name in mass_names]
    stiffness = [sp.Symbol(f"C_{name}", positive=True) for name in link_names]
    damping = [sp.Symbol(f"beta_{name}", positive=True) for name in link_names]
    return Chain(coords, base, masses, stiffness, damping)


def paper_chain(variant=2, equal_plywood=True) -> Chain:
    """The paper's chain with its own names (Fig. 4, eq. 9-13); the base is ``y_0`` (the
    book's notation; the printed eq. 13 writes it ``y_o``).

    Variant 2 (seven layers): coordinates ``y_3, y_51, y_52, y_p`` (beams,
    plywood 1, plywood 2, floor under the passenger), links 2, 4, 6, 7 (rubber
    shock absorbers, membrane strips, membrane sheet, floor covering). Eq. 10
    gives both plywood layers the same mass ``m_5`` (``equal_plywood=True``);
    with ``equal_plywood=False`` they are ``m_51`` and ``m_52``.

    Variant 1 (five layers) has no second plywood and no membrane sheet:
    coordinates ``y_3, y_5, y_p``, links 2, 4, 7.
    """
    if variant == 2:
        plywood = ["5", "5"] if equal_plywood else ["51", "52"]
        return build_chain(
            4,
            coord_names=["3", "51", "52", "p"],
            mass_names=["3", *plywood, "p"],
            link_names=["2", "4", "6", "7"],
        )
    if variant == 1:
        return build_chain(
            3,
            coord_names=["3", "5", "p"],
            mass_names=["3", "5", "p"],
            link_names=["2", "4", "7"],
        )
    raise ValueError(f"variant: got {variant!r}, expected 1 (five-layer floor) or 2 (seven-layer)")


def _velocity(q):
    return sp.diff(q, t)


def energies(chain: Chain):
    """Kinetic energy ``K``, potential energy ``P`` and dissipation function ``D``.

    ``2K = sum m_i q_i'^2``, ``2P = sum c_i (q_{i-1} - q_i)^2``,
    ``2D = sum beta_i (q_{i-1}' - q_i')^2`` with ``q_0 = y_0`` (paper eq. 10-12).
    """
    below = [chain.base, *chain.coords[:-1]]
    K = sp.Rational(1, 2) * sum(
        m * _velocity(q) ** 2 for m, q in zip(chain.masses, chain.coords, strict=True)
    )
    P = sp.Rational(1, 2) * sum(
        c * (lo - q) ** 2 for c, lo, q in zip(chain.stiffness, below, chain.coords, strict=True)
    )
    D = sp.Rational(1, 2) * sum(
        b * (_velocity(lo) - _velocity(q)) ** 2
        for b, lo, q in zip(chain.damping, below, chain.coords, strict=True)
    )
    return K, P, D


def lagrange_equations(chain: Chain):
    """Left-hand sides of Lagrange's equation (paper eq. 8) for every coordinate.

    Returns the list ``d/dt dK/dq_i' + dD/dq_i' + dP/dq_i`` (each equals zero
    on a motion of the chain).
    """
    K, P, D = energies(chain)
    out = []
    for q in chain.coords:
        qd = _velocity(q)
        expr = sp.diff(sp.diff(K, qd), t) + sp.diff(D, qd) + sp.diff(P, q)
        out.append(sp.expand(expr))
    return out


def _key(chain: Chain) -> tuple:
    return (
        tuple(chain.coords),
        chain.base,
        tuple(chain.masses),
        tuple(chain.stiffness),
        tuple(chain.damping),
    )


_MATRICES: dict = {}


def matrices(chain: Chain):
    """Matrix form ``M q'' + B q' + C q = b0 y0' + c0 y0`` of the Lagrange equations.

    Returns
    -------
    M, B, C : sympy.Matrix, shape (n, n)
    b0, c0 : sympy.Matrix, shape (n, 1)

    The split is checked exactly: the Lagrange equations minus the matrix form, expanded,
    vanish term by term (a ``RuntimeError`` otherwise). Both sides are polynomials in the
    symbols and the coordinates and their derivatives, so ``expand`` decides the equality;
    no ``simplify``. The result is remembered per chain (the same symbols give the same
    matrices), so the LaTeX helpers can ask for it row by row.
    """
    key = _key(chain)
    if key in _MATRICES:
        return tuple(m.copy() for m in _MATRICES[key])
    eqs = lagrange_equations(chain)
    q = chain.coords
    qd = [_velocity(x) for x in q]
    qdd = [sp.diff(x, t, 2) for x in q]
    y0, y0d = chain.base, _velocity(chain.base)

    def coeff(expr, var):
        return expr.coeff(var)  # eqs are expanded already

    n = chain.n
    # Coefficients of the highest derivatives first, so that y_i' is not confused with y_i''.
    M = sp.Matrix(n, n, lambda i, j: coeff(eqs[i], qdd[j]))
    B = sp.Matrix(n, n, lambda i, j: coeff(eqs[i], qd[j]))
    C = sp.Matrix(n, n, lambda i, j: coeff(eqs[i], q[j]))
    b0 = sp.Matrix(n, 1, lambda i, _: -coeff(eqs[i], y0d))
    c0 = sp.Matrix(n, 1, lambda i, _: -coeff(eqs[i], y0))
    qv, qdv, qddv = sp.Matrix(q), sp.Matrix(qd), sp.Matrix(qdd)
    residual = sp.Matrix(eqs) - (M * qddv + B * qdv + C * qv - b0 * y0d - c0 * y0)
    if residual.applyfunc(sp.expand) != sp.zeros(n, 1):
        raise RuntimeError("matrix form does not reproduce the Lagrange equations")
    _MATRICES[key] = (M, B, C, b0, c0)
    return tuple(m.copy() for m in _MATRICES[key])


def cauchy_form(chain: Chain):
    """The accelerations ``q_i''`` solved from the Lagrange equations (the paper's eq. 13 form).

    Returns a list of ``(q_i'', rhs_i)`` pairs.
    """
    M, B, C, b0, c0 = matrices(chain)
    if not M.is_diagonal():
        raise RuntimeError("the mass matrix of a chain is diagonal")
    q = sp.Matrix(chain.coords)
    qd = sp.Matrix([_velocity(x) for x in chain.coords])
    y0, y0d = chain.base, _velocity(chain.base)
    forces = b0 * y0d + c0 * y0 - B * qd - C * q
    # M is diagonal (one mass per coordinate): row i divided by m_i, no matrix inverse
    return [(sp.diff(x, t, 2), sp.expand(forces[i] / M[i, i])) for i, x in enumerate(chain.coords)]


def paper_eq13(chain: Chain | None = None):
    """The paper's eq. 13 exactly as printed, in the names of :func:`paper_chain` (variant 2).

    Returns a list of ``(q_i'', rhs_i)`` pairs in the order y_3, y_51, y_52, y_p.
    The printed masses are m_3, m_5, m_5, m_p (eq. 10).
    """
    ch = paper_chain(2) if chain is None else chain
    if ch.n != 4:
        raise ValueError(f"chain: got {ch.n} masses, expected the paper's 4-mass chain (variant 2)")
    y3, y51, y52, yp = ch.coords
    yo = ch.base
    m3, m5a, m5b, mp = ch.masses
    C2, C4, C6, C7 = ch.stiffness
    b2, b4, b6, b7 = ch.damping
    d = _velocity
    rhs = [
        ((b2 + b4) * d(y3) - b2 * d(yo) - b4 * d(y51) + (C2 + C4) * y3 - C2 * yo - C4 * y51) / m3,
        ((b4 + b6) * d(y51) - b4 * d(y3) - b6 * d(y52) + (C4 + C6) * y51 - C4 * y3 - C6 * y52)
        / m5a,
        ((b6 + b7) * d(y52) - b6 * d(y51) - b7 * d(yp) + (C6 + C7) * y52 - C6 * y51 - C7 * yp)
        / m5b,
        (b7 * (d(yp) - d(y52)) + C7 * (yp - y52)) / mp,
    ]
    return [(sp.diff(x, t, 2), sp.expand(r)) for x, r in zip(ch.coords, rhs, strict=True)]


def dynamic_matrix(chain: Chain):
    """``Z(s) = M s^2 + B s + C`` and the input column ``u(s) = b0 s + c0``.

    In the Laplace domain from rest, ``Z(s) Y(s) = u(s) Y_0(s)``.
    """
    M, B, C, b0, c0 = matrices(chain)
    return M * s**2 + B * s + C, b0 * s + c0


def characteristic_polynomial(chain: Chain, method="continuant"):
    """``det(M s^2 + B s + C)`` as a polynomial in ``s`` (a ``sympy.Poly``).

    ``method="continuant"`` (default) uses the chain recursion of :func:`continuants`;
    ``"det"`` the general determinant of ``Z(s)``, computed exactly in the polynomial ring
    (:func:`ring_det`): the same polynomial, the second a check of the first for short chains.
    """
    if method == "continuant":
        return continuants(chain, as_poly=True)[0]
    if method != "det":
        raise ValueError(f"method: got {method!r}, expected 'det' or 'continuant'")
    Z, _ = dynamic_matrix(chain)
    return sp.Poly(ring_det(Z, chain), s, domain=sp.ZZ[tuple(chain.parameters)])


def ring(chain: Chain):
    """The polynomial ring ``ZZ[s, parameters]`` in which the chain's algebra is exact."""
    return sp.ZZ[(s, *chain.parameters)]


def ring_det(Z: sp.Matrix, chain: Chain) -> sp.Expr:
    """``det Z`` of a matrix of polynomials in ``s`` and the chain's symbols, expanded.

    Computed in the polynomial ring (SymPy's ``DomainMatrix``, fraction-free elimination):
    exact, and much faster than the general determinant of expressions (Berkowitz plus
    ``expand``) for the paper's chains; its cost still grows steeply with ``n``
    (n = 4: 0.06 s, n = 6: about 8 s per determinant on this machine), which is why the
    book's chains use :func:`continuants` and this only checks them for n <= 4.
    """
    from sympy.polys.matrices import DomainMatrix

    return DomainMatrix.from_Matrix(Z).convert_to(ring(chain)).det().as_expr()


def same_fraction(a, b, chain: Chain) -> bool:
    """``a == b`` exactly, for two ratios of polynomials in ``s`` and the chain's symbols.

    Cross-multiplied in the polynomial ring: ``num(a) den(b) - num(b) den(a) == 0``. Exact,
    no ``simplify`` (nor ``together`` of the difference).
    """
    R = ring(chain)
    (na, da), (nb, db) = sp.fraction(a), sp.fraction(b)
    poly = [R.from_sympy(sp.expand(x)) for x in (na, da, nb, db)]
    return poly[0] * poly[3] - poly[2] * poly[1] == R.zero


def link_impedances(chain: Chain):
    """``z_i(s) = beta_i s + C_i``: the force of link ``i`` per unit of relative displacement."""
    return [b * s + c for b, c in zip(chain.damping, chain.stiffness, strict=True)]


def continuants(chain: Chain, as_poly=False):
    """The lower-right minors ``E_i(s) = det Z[i:, i:]`` of the chain, ``i = 1 .. n + 1``.

    For a chain ``Z`` is tridiagonal, so ``E_{n+1} = 1``, ``E_n = m_n s^2 + z_n``
    and ``E_i = (m_i s^2 + z_i + z_{i+1}) E_{i+1} - z_{i+1}^2 E_{i+2}``; ``E_1`` is
    the characteristic polynomial. Returned as a list ``[E_1, ..., E_{n+1}]`` of
    expanded expressions, or of ``sympy.Poly`` in ``s`` with ``as_poly`` (the
    recursion runs in the polynomial ring either way, which is fast).
    """
    domain = sp.ZZ[tuple(chain.parameters)]

    def poly(expr):
        return sp.Poly(expr, s, domain=domain)

    z = [poly(zk) for zk in link_impedances(chain)] + [poly(0)]
    n = chain.n
    E = [poly(0)] * (n + 3)
    E[n + 1] = poly(1)  # 1-based: E[i] for i = 1 .. n + 1; E[n + 2] = 0
    for i in range(n, 0, -1):
        a = poly(chain.masses[i - 1] * s**2) + z[i - 1] + z[i]
        E[i] = a * E[i + 1] - z[i] ** 2 * E[i + 2]
    out = E[1 : n + 2]
    return out if as_poly else [e.as_expr() for e in out]


def transfer_functions(chain: Chain, method="continuant"):
    """``H_i(s) = Y_i(s) / Y_0(s)`` for every mass, as ``N_i(s) / Delta(s)``.

    Parameters
    ----------
    method : {"continuant", "cramer"}
        ``"continuant"`` (default): the chain's closed form
        ``H_i = z_1 z_2 ... z_i E_{i+1} / E_1`` (milliseconds, any length).
        ``"cramer"``: Cramer's rule on ``Z(s) Y = u(s) Y_0`` with general determinants,
        independent of the chain structure, computed exactly in the polynomial ring
        (:func:`ring_det`; numerator and denominator expanded): the check of the closed form
        for short chains.

    Returns
    -------
    list of sympy expressions, ``N_i / Delta`` with ``Delta = det Z(s)``.
    """
    if method == "continuant":
        E = continuants(chain)
        z = link_impedances(chain)
        return [sp.Mul(*z[: i + 1]) * E[i + 1] / E[0] for i in range(chain.n)]
    if method != "cramer":
        raise ValueError(f"method: got {method!r}, expected 'cramer' or 'continuant'")
    Z, u = dynamic_matrix(chain)
    delta = ring_det(Z, chain)
    out = []
    for i in range(chain.n):
        Zi = Z.copy()
        Zi[:, i] = u
        out.append(ring_det(Zi, chain) / delta)
    return out


def _as_params(chain: Chain, masses, stiffness, damping):
    """Map per-mass and per-link numeric values onto the chain's (possibly shared) symbols."""
    values = {}
    for label, syms, vals in (
        ("masses", chain.masses, masses),
        ("stiffness", chain.stiffness, stiffness),
        ("damping", chain.damping, damping),
    ):
        vals = np.asarray(vals, dtype=float)
        if vals.shape != (chain.n,):
            raise ValueError(f"{label}: got shape {vals.shape}, expected ({chain.n},)")
        for sym, v in zip(syms, vals, strict=True):
            if sym in values and values[sym] != v:
                raise ValueError(
                    f"{label}: {sym} is one symbol in this chain but got two values "
                    f"{values[sym]!r} and {v!r}"
                )
            values[sym] = float(v)
    return [values[p] for p in chain.parameters]


def numeric_matrices(chain: Chain):
    """A numeric function ``f(masses, stiffness, damping) -> (M, B, C, b0, c0)`` (NumPy arrays).

    ``masses``, ``stiffness``, ``damping`` are length-``n`` sequences, bottom to top.
    """
    mats = matrices(chain)
    fns = [sp.lambdify(chain.parameters, m, modules="numpy") for m in mats]

    def evaluate(masses, stiffness, damping):
        p = _as_params(chain, masses, stiffness, damping)
        M, B, C, b0, c0 = (np.asarray(f(*p), dtype=float) for f in fns)
        return M, B, C, b0.reshape(-1), c0.reshape(-1)

    return evaluate


def numeric_transfer(chain: Chain, transfer=None, method="continuant"):
    """A numeric function ``f(s_values, masses, stiffness, damping) -> H`` of shape (len(s), n).

    ``s_values`` are complex Laplace variables (``1j * omega`` for the AFR).
    ``transfer`` defaults to :func:`transfer_functions` of the chain (with ``method``).
    Each ``N_i / Delta`` is evaluated as its numerator over its denominator, and a denominator
    the transfer functions share (``Delta``) is turned into code once: printing the expanded
    ``Delta`` of a six-mass chain once per mass took seconds.
    """
    H = transfer_functions(chain, method=method) if transfer is None else transfer
    fractions = [sp.fraction(h) for h in H]
    dens = list(dict.fromkeys(d for _, d in fractions))
    which = [dens.index(d) for _, d in fractions]
    fn = sp.lambdify([s, *chain.parameters], [n for n, _ in fractions] + dens, modules="numpy")

    def evaluate(s_values, masses, stiffness, damping):
        p = _as_params(chain, masses, stiffness, damping)
        sv = np.asarray(s_values, dtype=complex).reshape(-1)
        vals = [np.broadcast_to(np.asarray(v, dtype=complex), sv.shape) for v in fn(sv, *p)]
        nums, den = vals[: len(H)], vals[len(H) :]
        return np.stack([num / den[k] for num, k in zip(nums, which, strict=True)], axis=-1)

    return evaluate


# --- LaTeX for the book: equations in the paper's notation (dots for time derivatives) -------


def _subscript(x) -> str:
    return x.func.__name__.split("_", 1)[1]


def latex_terms(terms) -> str:
    """``sum c_k v_k`` as LaTeX from ``(coefficient, variable_latex)`` pairs, zeros skipped."""
    out = ""
    for coef, var in terms:
        coef = sp.factor_terms(sp.expand(coef))
        if coef == 0:
            continue
        neg = coef.could_extract_minus_sign()
        mag = -coef if neg else coef
        body = "" if mag == 1 else sp.latex(mag)
        if isinstance(mag, sp.Add):
            body = rf"\left({body}\right)"
        sep = (" - " if out else "-") if neg else (" + " if out else "")
        out += f"{sep}{body} {var}".rstrip() if body else f"{sep}{var}"
    return out or "0"


def _ordered_vars(chain: Chain, i: int):
    """The variables of row ``i`` in the paper's order: own, below, above; velocities first."""
    q = chain.coords
    own, below = q[i], (chain.base if i == 0 else q[i - 1])
    above = [q[i + 1]] if i + 1 < chain.n else []
    order = [own, below, *above]
    vel = [(sp.diff(x, t), rf"\dot{{y}}_{{{_subscript(x)}}}") for x in order]
    pos = [(x, rf"y_{{{_subscript(x)}}}") for x in order]
    return vel + pos


def latex_motion(chain: Chain, i: int) -> str:
    """Row ``i`` of the matrix form as LaTeX: ``m_i ddot y_i + ... = b0_i dot y_0 + c0_i y_0``."""
    M, B, C, b0, c0 = matrices(chain)
    q = chain.coords
    sub = _subscript(q[i])
    lhs = [(M[i, i], rf"\ddot{{y}}_{{{sub}}}")]
    idx = {x: j for j, x in enumerate(q)}
    for x, tex in _ordered_vars(chain, i):
        if x == chain.base or x == sp.diff(chain.base, t):
            continue
        if isinstance(x, sp.Derivative):
            lhs.append((B[i, idx[x.expr]], tex))
        else:
            lhs.append((C[i, idx[x]], tex))
    yo = _subscript(chain.base)
    rhs = [(b0[i], rf"\dot{{y}}_{{{yo}}}"), (c0[i], rf"y_{{{yo}}}")]
    return f"{latex_terms(lhs)} = {latex_terms(rhs)}"


def latex_cauchy(chain: Chain, i: int, rhs) -> str:
    """``ddot y_i = (numerator) / m_i`` as LaTeX for an acceleration ``rhs`` of row ``i``."""
    m = chain.masses[i]
    num = sp.expand(rhs * m)
    terms = []
    for x, tex in _ordered_vars(chain, i):
        terms.append((num.coeff(x), tex))
        num = sp.expand(num - num.coeff(x) * x)
    if num != 0:
        raise RuntimeError(f"row {i}: terms left over after collecting: {num}")
    sub = _subscript(chain.coords[i])
    return rf"\ddot{{y}}_{{{sub}}} = \frac{{{latex_terms(terms)}}}{{{sp.latex(m)}}}"
