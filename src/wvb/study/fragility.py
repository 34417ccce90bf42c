"""Exceedance probability against mean wind speed: exact binomial intervals and a lognormal
fragility curve fitted by maximum likelihood, with profile-likelihood confidence intervals.

At each mean wind speed U_i the seeds give k_i crossings of n_i whose maximum exceeds the limit.
The fragility p(U) = Phi((ln U - mu) / beta) (median exp(mu), log-standard deviation beta) is
fitted to all of them at once by maximising the binomial log-likelihood

    l(mu, beta) = sum_i k_i ln Phi(z_i) + (n_i - k_i) ln Phi(-z_i),  z_i = (ln U_i - mu) / beta

(Shinozuka et al. 2000 [SHI]; Baker 2015 [BAK]). The wind speed at a probability p is
U_p = exp(mu + beta z_p), z_p = Phi^-1(p); its confidence interval is the set of theta = ln U_p
whose profile likelihood (l maximised over beta with mu = theta - beta z_p) stays within
chi^2_1(confidence) / 2 of the maximum (Venzon & Moolgavkar 1988 [VEN]); the median's is that of
p = 0.5. beta is bounded to [BETA_MIN, BETA_MAX]: crossings that are all below or all above each
wind speed (a step, beta -> 0) then give the step between the highest wind with none and the
lowest with all, not a failed fit. The per-wind intervals are Clopper & Pearson's (1934) [CLO].
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import optimize, special, stats

Array = NDArray[np.float64]
BETA_MIN, BETA_MAX = 0.01, 3.0  # [-] bounds of the fitted log-standard deviation
BETAS = np.geomspace(BETA_MIN, BETA_MAX, 241)  # the profile's grid over beta (2.4 % apart)
SPAN = np.log(20.0)  # [-] the intervals are sought within a factor 20 of the data's winds


def clopper_pearson(k: int, n: int, confidence: float) -> tuple[float, float]:
    """[-] The exact binomial confidence interval of a probability from k successes in n."""
    if n <= 0:
        return (0.0, 1.0)
    alpha = 1.0 - confidence
    lo = 0.0 if k == 0 else float(stats.beta.ppf(alpha / 2, k, n - k + 1))
    hi = 1.0 if k == n else float(stats.beta.ppf(1 - alpha / 2, k + 1, n - k))
    return (lo, hi)


@dataclass(frozen=True, slots=True)
class Fragility:
    """A lognormal fragility curve fitted to exceedance counts, with its data."""

    median: float  # [m/s] exp(mu)
    beta: float  # [-] log-standard deviation
    log_likelihood: float  # at the maximum
    wind: Array  # (n,) [m/s] the wind speeds with data, > 0
    exceeded: Array  # (n,) crossings whose maximum exceeds the limit
    seeds: Array  # (n,) crossings run
    confidence: float  # [-] of the intervals

    def probability(self, wind: Array | float) -> Array:
        """[-] The fitted probability of exceedance at `wind` [m/s]."""
        u = np.maximum(np.asarray(wind, dtype=np.float64), 1e-300)
        return special.ndtr((np.log(u) - np.log(self.median)) / self.beta)

    def wind_at(self, p: float) -> float:
        """[m/s] The wind speed at which the fitted probability reaches p."""
        return float(self.median * np.exp(self.beta * special.ndtri(p)))

    def wind_interval(self, p: float) -> tuple[float, float]:
        """[m/s] The confidence interval of the wind speed at probability p (profile likelihood);
        an end that the data do not bound is the search's limit (a factor 20 beyond the data)."""
        z = float(special.ndtri(p))
        theta = float(np.log(self.median) + self.beta * z)

        def profile(t: float) -> float:
            return _profile(t, z, self.wind, self.exceeded, self.seeds)

        cut = profile(theta) - 0.5 * float(stats.chi2.ppf(self.confidence, 1))

        def gap(t: float) -> float:
            return profile(t) - cut

        logs = np.log(self.wind)
        return (
            float(np.exp(_crossing(gap, theta, min(theta, float(logs.min())) - SPAN))),
            float(np.exp(_crossing(gap, theta, max(theta, float(logs.max())) + SPAN))),
        )

    def beta_interval(self) -> tuple[float, float]:
        """[-] The confidence interval of beta (profile likelihood over mu), within the bounds."""
        logs = np.log(self.wind)
        mu = float(np.log(self.median))
        bounds = (min(mu, float(logs.min())) - SPAN, max(mu, float(logs.max())) + SPAN)

        def profile(log_beta: float) -> float:
            beta = float(np.exp(log_beta))
            return -optimize.minimize_scalar(
                lambda mu: -_log_likelihood(mu, beta, logs, self.exceeded, self.seeds),
                bounds=bounds,
                method="bounded",
                options={"xatol": 1e-8},
            ).fun

        here = float(np.log(self.beta))
        cut = profile(here) - 0.5 * float(stats.chi2.ppf(self.confidence, 1))

        def gap(log_beta: float) -> float:
            return profile(log_beta) - cut

        return (
            float(np.exp(_crossing(gap, here, np.log(BETA_MIN)))),
            float(np.exp(_crossing(gap, here, np.log(BETA_MAX)))),
        )


def _log_likelihood(mu, beta, logs: Array, k: Array, n: Array):
    """The binomial log-likelihood; mu and beta may be arrays that broadcast against the data
    along a last axis."""
    z = (logs - np.asarray(mu)[..., None]) / np.asarray(beta)[..., None]
    return (k * special.log_ndtr(z) + (n - k) * special.log_ndtr(-z)).sum(axis=-1)


def _profile(theta: float, z: float, wind: Array, k: Array, n: Array) -> float:
    """The log-likelihood maximised over beta (on BETAS) with ln U_p = theta held."""
    mu = theta - BETAS * z
    return float(_log_likelihood(mu, BETAS, np.log(wind), k, n).max())


def _crossing(gap, start: float, limit: float) -> float:
    """Where `gap` (>= 0 at `start`) falls to zero between start and limit; limit if it does not
    (start itself where the gap is not positive there)."""
    if gap(limit) >= 0.0:
        return limit
    if gap(start) <= 0.0:
        return start
    return float(optimize.brentq(gap, start, limit, xtol=1e-6))


def fit_fragility(
    wind: Array, exceeded: Array, seeds: Array, confidence: float = 0.9
) -> Fragility | None:
    """The maximum-likelihood lognormal fragility of the counts (None without a crossing that
    exceeds the limit or without one that holds it: nothing to fit).

    Parameters
    ----------
    wind : array, shape (n,)
        [m/s] Mean wind speeds, >= 0; those at 0 must have no exceedance (a lognormal has none).
    exceeded, seeds : array, shape (n,)
        Crossings whose maximum exceeds the limit, and crossings run, at each wind speed.
    confidence : float
        [-] Of the intervals the curve gives.
    """
    wind, k, n = (np.asarray(a, dtype=np.float64) for a in (wind, exceeded, seeds))
    if np.any(k[wind <= 0.0] > 0):
        raise ValueError("the limit is exceeded at zero wind: a lognormal fragility cannot fit")
    keep = (wind > 0.0) & (n > 0)
    wind, k, n = wind[keep], k[keep], n[keep]
    if k.sum() == 0 or k.sum() == n.sum():
        return None
    logs = np.log(wind)
    thetas = np.linspace(logs.min() - 1.0, logs.max() + 1.0, 401)
    grid = _log_likelihood(thetas[:, None], BETAS[None, :], logs, k, n)
    tied = np.flatnonzero(grid.ravel() >= grid.max() - 1e-9)  # a flat top: its middle
    i, j = np.unravel_index(tied[tied.size // 2], grid.shape)
    best = optimize.minimize(
        lambda x: -_log_likelihood(x[0], np.clip(np.exp(x[1]), BETA_MIN, BETA_MAX), logs, k, n),
        x0=[thetas[i], np.log(BETAS[j])],
        method="Nelder-Mead",
        options={"xatol": 1e-9, "fatol": 1e-12, "maxiter": 4000},
    )
    mu, beta = float(best.x[0]), float(np.clip(np.exp(best.x[1]), BETA_MIN, BETA_MAX))
    ll = float(_log_likelihood(mu, beta, logs, k, n))
    if ll < grid[i, j]:
        mu, beta, ll = float(thetas[i]), float(BETAS[j]), float(grid[i, j])
    return Fragility(float(np.exp(mu)), beta, ll, wind, k, n, confidence)
