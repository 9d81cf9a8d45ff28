"""How sure is a number: push parameter samples through a model and read intervals.

Two methods, for any vectorised model ``model(**params) -> {output: array}``:

* **Monte Carlo** (:func:`propagate`): draw ``n`` joint parameter samples, evaluate the model
  once on all of them (numpy broadcasting: parameter arrays of shape ``(n,)`` or
  ``(n, 1, ...)`` against a design grid), and read percentile intervals of every output.
  Samples come from :func:`uniform_samples` (a range with no known distribution inside it is
  sampled uniformly) and :func:`resample` (draws of a bootstrap are resampled as whole rows,
  so that quantities estimated together, a stiffness and a damping from one replicate, keep
  their correlation). It makes no assumption about the model's shape: asymmetric ranges and
  curved responses give asymmetric intervals.
* **Linearised** (:func:`linearised`): the normalised sensitivities
  ``S_i = d ln y / d ln p_i`` at the nominal point (central differences in log space) give
  ``var(ln y) = sum_i S_i^2 var(ln p_i)`` for independent parameters, and a normal interval
  of ``ln y``. Cheap and it says which parameter contributes how much, but it is exact only
  for a model that is linear in ``ln p`` and for a normal ``ln y``.

A sampled interval depends on the number of samples: :func:`convergence` repeats it with
more samples so that the change can be reported.

Nothing here knows the floor: the model and the ranges are the caller's.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np
from scipy.special import ndtri

__all__ = [
    "Linearised",
    "Propagation",
    "combine",
    "convergence",
    "linearised",
    "log_sd",
    "propagate",
    "resample",
    "uniform_samples",
]


def _rng(seed):
    if isinstance(seed, np.random.Generator):
        return seed
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed: {seed!r}, expected a non-negative integer or a numpy Generator")
    return np.random.default_rng(int(seed))


def _count(name: str, value, low: int = 1) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or value < low:
        raise ValueError(f"{name}: {value!r}, expected an integer >= {low}")
    return int(value)


def _confidence(confidence) -> float:
    c = float(confidence)
    if not 0 < c < 1:
        raise ValueError(f"confidence: {confidence!r}, expected a level in (0, 1), e.g. 0.95")
    return c


def _range(name: str, rng) -> tuple[float, float]:
    try:
        lo, hi = (float(v) for v in rng)
    except (TypeError, ValueError):
        raise ValueError(f"ranges[{name!r}]: {rng!r}, expected a pair (low, high)") from None
    if not (np.isfinite(lo) and np.isfinite(hi) and lo <= hi):
        raise ValueError(f"ranges[{name!r}]: {rng!r}, expected finite (low, high) with low <= high")
    return lo, hi


def uniform_samples(ranges: Mapping, n: int, seed=0) -> dict[str, np.ndarray]:
    """Independent uniform samples of every parameter over its range.

    Parameters
    ----------
    ranges : mapping of str -> (float, float)
        ``{name: (low, high)}``: the finite range of every parameter, ``low <= high``
        [the parameter's own unit, e.g. N/m for a stiffness; the samples are in the same unit].
    n : int
        Number of samples, >= 1.
    seed : int or numpy.random.Generator
        Seed (or generator) of the draws; one generator draws the names in the given order.

    Returns
    -------
    dict of str -> numpy.ndarray, shape ``(n,)``
        The samples of every parameter, in the unit of its range.

    Examples
    --------
    >>> s = uniform_samples({"k": (1.0, 2.0)}, 1000, seed=1)
    >>> bool(1.0 <= s["k"].min() and s["k"].max() <= 2.0)
    True
    """
    n = _count("n", n)
    g = _rng(seed)
    checked = {name: _range(name, r) for name, r in ranges.items()}
    return {name: g.uniform(lo, hi, n) for name, (lo, hi) in checked.items()}


def resample(draws: Mapping, n: int, seed=0) -> dict[str, np.ndarray]:
    """``n`` rows drawn with replacement from joint draws (e.g. bootstrap replicates).

    Row ``j`` of every array belongs to one draw; a resampled row keeps all its values
    together, so correlations between the quantities of one draw are kept.

    Parameters
    ----------
    draws : mapping of str -> array_like, shape ``(N,)`` each (one common N >= 1)
        ``{name: values}``: the joint draws, row ``j`` of every array from draw ``j``
        [each quantity's own unit, kept in the resampled rows].
    n : int
        Number of rows to draw, >= 1.
    seed : int or numpy.random.Generator
        Seed (or generator) of the row indices, drawn uniformly with replacement.

    Returns
    -------
    dict of str -> numpy.ndarray, shape ``(n,)``
        The resampled rows of every quantity, in its unit.
    """
    n = _count("n", n)
    arrays = {k: np.asarray(v, dtype=float).ravel() for k, v in draws.items()}
    sizes = {k: a.size for k, a in arrays.items()}
    if not arrays or len(set(sizes.values())) != 1 or 0 in sizes.values():
        raise ValueError(f"draws: sizes {sizes}, expected one common, non-zero number of draws")
    size = next(iter(sizes.values()))
    rows = _rng(seed).integers(0, size, n)
    return {k: a[rows] for k, a in arrays.items()}


def combine(*sample_sets: Mapping, how: Mapping | None = None) -> dict[str, np.ndarray]:
    """Merge sample sets of one length; a name in several sets is combined by ``how[name]``.

    Parameters
    ----------
    *sample_sets : mappings of str -> numpy.ndarray, shape ``(n,)``
        Sample sets with one common number of samples ``n`` [each parameter's own unit; a
        set combined by ``"multiply"`` is typically a dimensionless factor].
    how : mapping of str -> {"multiply", "add"}, optional
        For names that occur in more than one set (default: such a name is an error):
        ``"multiply"`` takes the product of their samples, ``"add"`` the sum.

    Returns
    -------
    dict of str -> numpy.ndarray
        Every name once, with its (combined) samples, shape ``(n,)``.
    """
    how = dict(how or {})
    out: dict[str, np.ndarray] = {}
    n = None
    for s in sample_sets:
        for name, value in s.items():
            a = np.asarray(value, dtype=float)
            if n is None:
                n = a.shape[0]
            if a.shape[0] != n:
                raise ValueError(f"samples[{name!r}]: {a.shape[0]} samples, expected {n}")
            if name not in out:
                out[name] = a
            elif how.get(name) == "multiply":
                out[name] = out[name] * a
            elif how.get(name) == "add":
                out[name] = out[name] + a
            else:
                raise ValueError(
                    f"samples: {name!r} occurs in two sets; give how[{name!r}] = 'multiply' or 'add'"
                )
    return out


@dataclass(frozen=True)
class Propagation:
    """Monte Carlo samples of a model's inputs and outputs.

    Attributes
    ----------
    inputs : dict of str -> numpy.ndarray, shape ``(n,)``
    outputs : dict of str -> numpy.ndarray, shape ``(n,) + output shape``
    """

    inputs: dict
    outputs: dict

    @property
    def n(self) -> int:
        """Number of samples."""
        return next(iter(self.outputs.values())).shape[0]

    def _get(self, name: str) -> np.ndarray:
        if name not in self.outputs:
            raise ValueError(f"output: {name!r} unknown; expected one of {sorted(self.outputs)}")
        return self.outputs[name]

    def interval(self, name: str, confidence: float = 0.95):
        """Central percentile interval ``(low, high)`` of an output over the samples.

        NaN samples (a model that found no value) are ignored; :meth:`missing` counts them.

        Parameters
        ----------
        name : str
            The output's name (a key of `outputs`).
        confidence : float
            Confidence level of the interval, in (0, 1), e.g. 0.95 [-]; the ends are the
            ``50 (1 - confidence)`` and ``50 (1 + confidence)`` percentiles.

        Returns
        -------
        (low, high) : tuple of float or of numpy.ndarray
            Scalars for a scalar output, arrays of the output's shape otherwise (a band)
            [the output's unit].
        """
        q = 50.0 * (1.0 - _confidence(confidence))
        lo, hi = np.nanpercentile(self._get(name), [q, 100.0 - q], axis=0)
        return (float(lo), float(hi)) if np.ndim(lo) == 0 else (lo, hi)

    def median(self, name: str):
        """Median of an output over the samples (NaN samples ignored).

        Parameters
        ----------
        name : str
            The output's name (a key of `outputs`).

        Returns
        -------
        float or numpy.ndarray
            A float for a scalar output, an array of the output's shape otherwise
            [the output's unit].
        """
        m = np.nanmedian(self._get(name), axis=0)
        return float(m) if np.ndim(m) == 0 else m

    def std_log(self, name: str):
        """Standard deviation of ``ln`` of a positive output over the samples (NaN ignored).

        Parameters
        ----------
        name : str
            The output's name (a key of `outputs`); its samples must be positive.

        Returns
        -------
        float or numpy.ndarray
            The sample standard deviation (``ddof=1``) of ``ln y`` [-], a float for a scalar
            output, an array of the output's shape otherwise.
        """
        s = np.nanstd(np.log(self._get(name)), axis=0, ddof=1)
        return float(s) if np.ndim(s) == 0 else s

    def missing(self, name: str) -> int:
        """Number of NaN values of an output (all axes).

        Parameters
        ----------
        name : str
            The output's name (a key of `outputs`).

        Returns
        -------
        int
            How many values (over the samples and the output's grid) are NaN.
        """
        return int(np.isnan(self._get(name)).sum())


def _outputs(result) -> dict:
    if isinstance(result, Mapping):
        return {k: np.asarray(v, dtype=float) for k, v in result.items()}
    raise ValueError(f"model: returned {type(result).__name__}, expected a mapping {{name: array}}")


def propagate(model: Callable, samples: Mapping, *, sample_axes: int = 0) -> Propagation:
    """Evaluate ``model(**samples)`` once on all samples (Monte Carlo propagation).

    Parameters
    ----------
    model : callable
        ``model(**params) -> {output: array}``, vectorised: given parameter arrays of shape
        ``(n,) + (1,) * sample_axes`` it returns outputs of shape ``(n,) + ...``.
    samples : mapping of str -> numpy.ndarray, shape ``(n,)``
        Joint samples, one row per sample, passed to ``model`` by name [each parameter in
        the unit the model expects].
    sample_axes : int
        Trailing length-1 axes added to every sample array, so that the samples broadcast
        against a design grid of that many axes built inside the model.

    Returns
    -------
    Propagation

    Examples
    --------
    A spring of uniform stiffness under a 100 kg mass; its natural frequency is monotone in
    the stiffness, so its quantiles are those of the stiffness mapped through the formula:

    >>> import numpy as np
    >>> s = uniform_samples({"k": (4.0e5, 9.0e5)}, 20000, seed=0)
    >>> mc = propagate(lambda k: {"f": np.sqrt(k / 100.0) / (2 * np.pi)}, s)
    >>> lo, hi = mc.interval("f", 0.95)
    >>> exact = np.sqrt((4.0e5 + np.array([0.025, 0.975]) * 5.0e5) / 100.0) / (2 * np.pi)
    >>> bool(np.allclose([lo, hi], exact, rtol=2e-3))
    True
    """
    extra = (1,) * _count("sample_axes", sample_axes, low=0)
    inputs = {k: np.asarray(v, dtype=float) for k, v in samples.items()}
    sizes = {k: a.shape for k, a in inputs.items()}
    if not inputs or any(len(s) != 1 for s in sizes.values()) or len(set(sizes.values())) != 1:
        raise ValueError(f"samples: shapes {sizes}, expected arrays of one common shape (n,)")
    n = next(iter(sizes.values()))[0]
    out = _outputs(model(**{k: a.reshape((n,) + extra) for k, a in inputs.items()}))
    for k, v in out.items():
        if v.ndim == 0 or v.shape[0] != n:
            raise ValueError(f"model: output {k!r} has shape {v.shape}, expected ({n}, ...)")
    return Propagation(inputs, out)


def log_sd(samples: Mapping) -> dict[str, float]:
    """Standard deviation of ``ln p`` of every sampled parameter (for :func:`linearised`).

    Parameters
    ----------
    samples : mapping of str -> array_like
        Positive samples of every parameter [any unit: a unit is a factor on ``p``, which does
        not change the spread of ``ln p``].

    Returns
    -------
    dict of str -> float
        The sample standard deviation (``ddof=1``) of ``ln p`` of every parameter [-].

    Examples
    --------
    >>> round(log_sd({"k": [1.0, np.e]})["k"], 6)
    0.707107
    """
    return {
        k: float(np.std(np.log(np.asarray(v, dtype=float)), ddof=1)) for k, v in samples.items()
    }


@dataclass(frozen=True)
class Linearised:
    """First-order (log-linear) propagation of independent parameter spreads.

    Attributes
    ----------
    nominal : dict of str -> numpy.ndarray
        The outputs at the nominal point.
    sensitivity : dict of str -> dict of str -> numpy.ndarray
        ``sensitivity[output][parameter] = d ln y / d ln p`` [-].
    sd : dict of str -> numpy.ndarray
        ``sd[output]``: standard deviation of ``ln y`` [-], ``sqrt(sum_i (S_i sd_i)^2)``.
    parameter_sd : dict of str -> float
        The standard deviation of ``ln p`` of every parameter [-] used.
    """

    nominal: dict
    sensitivity: dict
    sd: dict
    parameter_sd: dict

    def interval(self, name: str, confidence: float = 0.95):
        """``nominal * exp(-+ z sd)``: the interval if ``ln y`` were normal about the nominal.

        Parameters
        ----------
        name : str
            The output's name (a key of `sd`).
        confidence : float
            Confidence level of the interval, in (0, 1), e.g. 0.95 [-]; ``z`` is the standard
            normal quantile of ``(1 + confidence) / 2``.

        Returns
        -------
        (low, high) : tuple of float or of numpy.ndarray
            Scalars for a scalar output, arrays of the output's shape otherwise
            [the output's unit].
        """
        if name not in self.sd:
            raise ValueError(f"output: {name!r} unknown; expected one of {sorted(self.sd)}")
        # the standard normal quantile: scipy.stats.norm.ppf is ndtri (scipy.stats itself
        # costs ~0.5 s at import)
        z = ndtri(0.5 + 0.5 * _confidence(confidence))
        lo = self.nominal[name] * np.exp(-z * self.sd[name])
        hi = self.nominal[name] * np.exp(z * self.sd[name])
        return (float(lo), float(hi)) if np.ndim(lo) == 0 else (lo, hi)

    def shares(self, name: str) -> dict[str, np.ndarray]:
        """Share of every parameter in ``var(ln y)`` [-] (they add up to 1).

        Parameters
        ----------
        name : str
            The output's name (a key of `sensitivity`).

        Returns
        -------
        dict of str -> numpy.ndarray
            ``(S_i sd_i)^2 / var(ln y)`` of every parameter [-], of the output's shape.
        """
        var = {p: (self.sensitivity[name][p] * s) ** 2 for p, s in self.parameter_sd.items()}
        total = sum(var.values())
        return {p: v / total for p, v in var.items()}


def linearised(model: Callable, nominal: Mapping, sd: Mapping, step: float = 0.01) -> Linearised:
    """Linearised propagation through normalised sensitivities at the nominal point.

    Parameters
    ----------
    model : callable
        ``model(**params) -> {output: array}`` (as for :func:`propagate`).
    nominal : mapping of str -> float
        The nominal value of every parameter in ``sd`` (> 0), and any fixed ones [each
        parameter in the unit the model expects].
    sd : mapping of str -> float
        Standard deviation of ``ln p`` of each varied parameter (:func:`log_sd`), finite and
        >= 0 [-]; the parameters are taken as independent.
    step : float
        Log step ``h`` of the central differences, ``0 < h < 0.5`` [-] (0.01 is a 1 % step).

    Returns
    -------
    Linearised

    Examples
    --------
    ``f = sqrt(k)`` is linear in ``ln k`` with slope 1/2:

    >>> lin = linearised(lambda k: {"f": np.sqrt(k)}, {"k": 4.0}, {"k": 0.1})
    >>> round(float(lin.sd["f"]), 6)
    0.05
    """
    h = float(step)
    if not (np.isfinite(h) and 0 < h < 0.5):
        raise ValueError(f"step: {step!r}, expected a log step 0 < h < 0.5 (0.01 is 1 %)")
    base = dict(nominal)
    for p, s in sd.items():
        if p not in base:
            raise ValueError(f"sd: {p!r} has no nominal value; expected one of {sorted(base)}")
        if not (np.isfinite(float(s)) and float(s) >= 0):
            raise ValueError(f"sd[{p!r}]: {s!r}, expected a finite standard deviation >= 0")
        if not np.all(np.asarray(base[p], dtype=float) > 0):
            raise ValueError(f"nominal[{p!r}]: {base[p]!r}, expected > 0 (log sensitivities)")
    y0 = _outputs(model(**base))
    sens: dict[str, dict] = {k: {} for k in y0}
    for p in sd:
        up = _outputs(model(**{**base, p: np.asarray(base[p], dtype=float) * np.exp(h)}))
        dn = _outputs(model(**{**base, p: np.asarray(base[p], dtype=float) * np.exp(-h)}))
        for k in y0:
            sens[k][p] = (np.log(up[k]) - np.log(dn[k])) / (2 * h)
    psd = {p: float(s) for p, s in sd.items()}
    total = {k: np.sqrt(sum((sens[k][p] * psd[p]) ** 2 for p in psd)) for k in y0}
    return Linearised(y0, sens, total, psd)


def convergence(
    make_samples: Callable, model: Callable, n: int, factor: int = 4, confidence: float = 0.95
) -> dict[str, float]:
    """Largest relative change of every output's interval ends from ``n`` to ``factor * n``.

    Parameters
    ----------
    make_samples : callable
        ``make_samples(n) -> samples`` (seeded inside, so the result is reproducible).
    model : callable
        As for :func:`propagate`.
    n : int
        The number of samples whose intervals are reported.
    factor : int
        Refinement factor, >= 2.
    confidence : float
        Confidence level of the compared intervals, in (0, 1) [-] (see
        :meth:`Propagation.interval`).

    Returns
    -------
    dict of str -> float
        ``max |end(factor n) / end(n) - 1|`` over both ends (and over the output's grid) [-].
    """
    n = _count("n", n)
    factor = _count("factor", factor, low=2)
    coarse = propagate(model, make_samples(n))
    fine = propagate(model, make_samples(factor * n))
    out = {}
    for k in coarse.outputs:
        a, b = coarse.interval(k, confidence), fine.interval(k, confidence)
        out[k] = float(np.nanmax(np.abs(np.asarray(b) / np.asarray(a) - 1)))
    return out
