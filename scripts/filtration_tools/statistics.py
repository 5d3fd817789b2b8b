"""Statistics over realisations (a sweep over a seed): mean, standard deviation and the Student-t
confidence interval of the mean; binomial confidence intervals of a counted fraction (Wilson).

P(|T| < t) for Student's t with an integer number nu of degrees of freedom is the finite series of
Abramowitz & Stegun (1964) 26.7.3 (nu odd) and 26.7.4 (nu even), theta = arctan(t / sqrt(nu)):

    nu odd:  A = (2/pi) (theta + sin(theta) (cos(theta) + 2/3 cos^3 + ...
                                             + (2 4 ... (nu-3)) / (1 3 ... (nu-2)) cos^(nu-2)))
    nu even: A = sin(theta) (1 + 1/2 cos^2 + 1 3 / (2 4) cos^4 + ... + (1 3 ... (nu-3)) / (2 4 ... (nu-2)) cos^(nu-2))

and the two-sided quantile t_(1 - a/2, nu) solves A = 1 - a by bisection (A rises with t).
"""
from __future__ import annotations

import math
from collections.abc import Sequence

CONFIDENCE = 0.95


def student_t_two_sided(t: float, nu: int) -> float:
    """P(|T| < t), T Student-t with nu (an integer >= 1) degrees of freedom."""
    if nu < 1 or int(nu) != nu:
        raise ValueError(f"degrees of freedom must be a positive integer, got {nu}")
    theta = math.atan(t / math.sqrt(nu))
    c2 = math.cos(theta) ** 2
    if nu % 2 == 1:
        if nu == 1:
            return 2.0 / math.pi * theta
        term, total = math.cos(theta), math.cos(theta)
        for k in range(3, nu - 1, 2):             # term_k = term_(k-2) (k-1)/k cos^2
            term *= (k - 1) / k * c2
            total += term
        return 2.0 / math.pi * (theta + math.sin(theta) * total)
    term, total = 1.0, 1.0
    for k in range(2, nu - 1, 2):                 # term_k = term_(k-2) (k-1)/k cos^2
        term *= (k - 1) / k * c2
        total += term
    return math.sin(theta) * total


def student_t_quantile(confidence: float, nu: int) -> float:
    """t with P(|T| < t) = confidence (the two-sided quantile t_(1 - a/2, nu), a = 1 - confidence)."""
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence}")
    lo, hi = 0.0, 1.0
    while student_t_two_sided(hi, nu) < confidence:
        hi *= 2.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if student_t_two_sided(mid, nu) < confidence else (lo, mid)
        if hi - lo <= 1e-12 * hi:
            break
    return 0.5 * (lo + hi)


def normal_quantile(confidence: float) -> float:
    """z with P(|Z| < z) = erf(z / sqrt 2) = confidence, Z standard normal (bisection on math.erf)."""
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence}")
    lo, hi = 0.0, 40.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if math.erf(mid / math.sqrt(2.0)) < confidence else (lo, mid)
        if hi - lo <= 1e-15 * hi:
            break
    return 0.5 * (lo + hi)


def wilson_interval(k: int, n: int, confidence: float = CONFIDENCE) -> tuple[float, float] | None:
    """(low, high) of a binomial fraction k / n: the Wilson score interval (Wilson, J. Am. Stat.
    Assoc. 22, 1927, 209), centre (p + z^2/2n) / (1 + z^2/n), half-width z sqrt(p (1 - p)/n +
    z^2/4n^2) / (1 + z^2/n). Unlike p +- z sqrt(p (1 - p)/n) it keeps its coverage at k = 0 or n
    and at small n (Newcombe, Stat. Med. 17, 1998, 857). None for n = 0."""
    if n <= 0:
        return None
    z, p = normal_quantile(confidence), k / n
    denominator = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denominator
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denominator
    return max(0.0, centre - half), min(1.0, centre + half)


def weighted_fraction_interval(counts: Sequence[tuple[int, int]], weights: Sequence[float],
                               confidence: float = CONFIDENCE) -> tuple[float, float, float] | None:
    """(estimate, low, high) of sum_k w_k c_k / sum_k w_k n_k over classes of counted fractions
    c_k / n_k (the captured mass fraction, w_k a class's particle mass): the normal interval with
    var = sum_k w_k^2 n_k q_k (1 - q_k) / (sum_k w_k n_k)^2, q_k = (c_k + 1) / (n_k + 2): one success
    and one failure added to each class, Agresti & Caffo's rule for linear combinations of
    proportions (Am. Stat. 54, 2000, 280), so that a class at 0 or 1 still counts. Its coverage,
    measured in tests/test_sweep.py, is 0.94-0.97 at 95 %. counts: [(c_k, n_k)]. None when no class
    has particles."""
    total = sum(w * n for (_, n), w in zip(counts, weights))
    if total <= 0:
        return None
    z = normal_quantile(confidence)
    estimate = sum(w * c for (c, _), w in zip(counts, weights)) / total
    var = 0.0
    for (c, n), w in zip(counts, weights):
        if n > 0:
            q = (c + 1.0) / (n + 2.0)
            var += w * w * n * q * (1 - q)
    half = z * math.sqrt(var) / total
    return estimate, max(0.0, estimate - half), min(1.0, estimate + half)


def mean_interval(values: Sequence[float], confidence: float = CONFIDENCE) -> dict:
    """{'n', 'mean', 'std' (sample, n - 1), 'ci_half_width'} of the mean at `confidence` (null
    half-width for a single value)."""
    values = [float(v) for v in values]
    n = len(values)
    if n == 0:
        raise ValueError("no values")
    mean = sum(values) / n
    if n == 1:
        return {"n": 1, "mean": mean, "std": None, "ci_half_width": None, "confidence": confidence}
    std = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return {"n": n, "mean": mean, "std": std,
            "ci_half_width": student_t_quantile(confidence, n - 1) * std / math.sqrt(n), "confidence": confidence}


def is_realisation_key(key: str) -> bool:
    """A varied parameter that draws a new realisation (a seed) rather than a new condition."""
    return key.endswith("seed")


def over_realisations(rows: Sequence[dict], vary_keys: Sequence[str]) -> list[dict]:
    """Groups of runs equal in every varied parameter but the seeds, each with mean_interval of
    every numeric top-level output of the runs that succeeded. [] when no seed is varied."""
    seeds = [k for k in vary_keys if is_realisation_key(k)]
    if not seeds:
        return []
    others = [k for k in vary_keys if not is_realisation_key(k)]
    groups: dict[tuple, list[dict]] = {}
    for row in rows:
        if row.get("status") == "ok":
            groups.setdefault(tuple(row["vary"][k] for k in others), []).append(row)
    out = []
    for label, members in groups.items():
        # over all members: an output that is null in some runs (not reached) is averaged over the others
        names = list(dict.fromkeys(k for m in members for k, v in m.items()
                                   if isinstance(v, (int, float)) and not isinstance(v, bool) and k not in ("np",)))
        stats = {}
        for name in names:
            values = [m[name] for m in members if isinstance(m.get(name), (int, float)) and math.isfinite(m[name])]
            if values:
                stats[name] = mean_interval(values)
        out.append({"vary": dict(zip(others, label)), "over": seeds, "runs": len(members), "outputs": stats})
    return out
