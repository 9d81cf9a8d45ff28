"""Chain assembly: mass, damping and stiffness matrices and the base-excitation input.

For a chain with masses m_i and links (k_i, b_i), link i joining mass i-1 (the car base for
i = 0) to mass i, Lagrange's equations give

    M q'' + B q' + C q = b0 y0' + c0 y0,

with M = diag(m), C tridiagonal (C_ii = k_i + k_{i+1}, C_i,i+1 = C_i+1,i = -k_{i+1}),
B likewise from b, and b0 = (b_0, 0, ..., 0), c0 = (k_0, 0, ..., 0).
"""

from __future__ import annotations

import numpy as np

from .floor import Floor


def tridiagonal(links: np.ndarray) -> np.ndarray:
    """The symmetric tridiagonal matrix of a chain's links, shape ``links.shape + (n,)``.

    Parameters
    ----------
    links : numpy.ndarray
        Link stiffnesses [N/m] or damping coefficients [N s/m], shape ``(..., n)``.
    """
    n = links.shape[-1]
    above = np.zeros_like(links)
    above[..., :-1] = links[..., 1:]  # link i+1 above mass i (none above the top mass)
    out = np.zeros(links.shape + (n,), dtype=links.dtype)
    idx = np.arange(n)
    out[..., idx, idx] = links + above
    out[..., idx[:-1], idx[1:]] = -links[..., 1:]
    out[..., idx[1:], idx[:-1]] = -links[..., 1:]
    return out


def chain_matrices(floor: Floor):
    """Return ``(M, B, C, b0, c0)`` of the equations of motion, SI units.

    M, B, C have shape ``floor.shape + (n, n)``; b0, c0 have shape ``floor.shape + (n,)``.

    Parameters
    ----------
    floor : Floor
        A chain (or a grid of designs).
    """
    n = floor.n
    M = np.zeros(floor.shape + (n, n))
    idx = np.arange(n)
    M[..., idx, idx] = floor.masses
    B = tridiagonal(floor.damping)
    C = tridiagonal(floor.stiffness)
    b0 = np.zeros(floor.shape + (n,))
    c0 = np.zeros(floor.shape + (n,))
    b0[..., 0] = floor.damping[..., 0]
    c0[..., 0] = floor.stiffness[..., 0]
    return M, B, C, b0, c0


def state_matrix(floor: Floor) -> np.ndarray:
    """First-order system matrix ``A`` of ``x' = A x + ...`` for ``x = (q, q')``.

    ``A = [[0, I], [-M^-1 C, -M^-1 B]]`` [1/s, 1/s^2]; shape ``floor.shape + (2n, 2n)``.

    Parameters
    ----------
    floor : Floor
        A chain (or a grid of designs).
    """
    _, B, C, _, _ = chain_matrices(floor)
    n = floor.n
    minv = 1.0 / floor.masses[..., :, None]
    A = np.zeros(floor.shape + (2 * n, 2 * n))
    A[..., :n, n:] = np.eye(n)
    A[..., n:, :n] = -minv * C
    A[..., n:, n:] = -minv * B
    return A
