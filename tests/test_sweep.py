"""scripts/filtration sweep (sweep.py, statistics.py): the Student-t quantiles against the table of
Abramowitz & Stegun, the confidence interval's coverage by simulation, and a sweep over media
realisations on 2 ranks (every run once, dynamically handed out, statistics of its outputs, the
report's plot of them)."""
import json
import math

import numpy as np
import pytest
from conftest import run_launcher

from filtration_tools.statistics import (
    mean_interval,
    normal_quantile,
    over_realisations,
    student_t_quantile,
    student_t_two_sided,
    weighted_fraction_interval,
    wilson_interval,
)

# t_(0.975, nu): Abramowitz & Stegun (1964), Table 26.10, printed to 3 decimals
AS_T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 7: 2.365, 10: 2.228, 20: 2.086, 30: 2.042, 60: 2.000,
           120: 1.980}


@pytest.mark.unit
def test_student_t_quantiles_against_the_table(check):
    """The series' quantile against the 3-decimal table: within its rounding, 5e-4; nu = 1 (the
    Cauchy distribution) also in closed form, P(|T| < t) = 2 arctan(t) / pi."""
    worst = max(abs(student_t_quantile(0.95, nu) - t) for nu, t in AS_T975.items())
    check("max |t_0.975 - A&S Table 26.10| over 11 nu", 0.0, worst, 5e-4)
    check("nu 1: P(|T| < 1)", 0.5, student_t_two_sided(1.0, 1), 1e-15)
    check("nu 2: P(|T| < t) = t / sqrt(2 + t^2) at t = 3", 3.0 / math.sqrt(11.0), student_t_two_sided(3.0, 2), 1e-15)


@pytest.mark.unit
@pytest.mark.parametrize("n", [3, 8])
def test_confidence_interval_covers_the_mean(check, n):
    """Normal samples of n: the 95 % interval holds the true mean in 95 % of 20000 draws, within 4
    binomial errors (0.0062)."""
    rng = np.random.default_rng(11)
    trials = 20000
    hits = 0
    for sample in rng.normal(3.0, 2.0, (trials, n)):
        st = mean_interval(sample)
        hits += abs(st["mean"] - 3.0) <= st["ci_half_width"]
    check(f"coverage of the 95 % interval, n = {n}", 0.95, hits / trials, 4.0 * math.sqrt(0.95 * 0.05 / trials))


# Wilson score intervals at 95 %, Newcombe (Stat. Med. 17, 1998, 857), Table II, method 3, 4 decimals
NEWCOMBE_WILSON = {(81, 263): (0.2553, 0.3662), (15, 148): (0.0624, 0.1605), (0, 20): (0.0, 0.1611),
                   (1, 29): (0.0061, 0.1718)}


@pytest.mark.unit
def test_wilson_interval_against_newcombe(check):
    """The binomial interval of a counted efficiency against Newcombe's published examples (within
    their rounding, 5e-5); the normal quantile against erf's tabulated 1.959964 and 2.575829."""
    check("z of 95 %", 1.959964, normal_quantile(0.95), 5e-7)
    check("z of 99 %", 2.575829, normal_quantile(0.99), 5e-7)
    worst = max(abs(a - b) for (k, n), ref in NEWCOMBE_WILSON.items() for a, b in zip(wilson_interval(k, n), ref))
    check("max |Wilson - Newcombe Table II| over 4 examples", 0.0, worst, 5e-5)


@pytest.mark.unit
@pytest.mark.parametrize("p, n", [((0.05, 0.4, 0.97), 60), ((0.02, 0.05, 0.1), 30)])
def test_mass_efficiency_interval_covers(check, p, n):
    """Three size classes of n particles with capture probabilities p and masses 1 : 8 : 27: the
    95 % interval of the captured mass fraction holds the true value in 95 % of 20000 draws, within
    4 binomial errors (0.0062) and the approximation's own coverage error (0.94-0.97 measured over
    four such sets: 0.02 allowed)."""
    rng = np.random.default_rng(5)
    w, trials = [1.0, 8.0, 27.0], 20000
    truth = float(np.dot(p, w) / sum(w))
    hits = 0
    for c in rng.binomial(n, p, (trials, 3)):
        _, lo, hi = weighted_fraction_interval([(int(k), n) for k in c], w)
        hits += lo <= truth <= hi
    check(f"coverage of the mass-efficiency interval, p {p}", 0.95, hits / trials,
          4.0 * math.sqrt(0.95 * 0.05 / trials) + 0.02)

SMALL_RANDOM = ["arrangement=random", "alpha=0.1", "width=9e-5", "thickness=9e-5", "cells_per_diameter=4",
                "clear_length=0.5"]


@pytest.mark.unit
def test_an_output_null_in_some_realisations_is_averaged_over_the_others(check):
    """Three seeds, an output null in the first (a loading the run did not reach): its statistics
    over the two that have it, (10 + 14) / 2 = 12 with n 2; a failed run is left out."""
    rows = [{"vary": {"seed": "1"}, "status": "ok", "rise": None, "dp": 1.0},
            {"vary": {"seed": "2"}, "status": "ok", "rise": 10.0, "dp": 2.0},
            {"vary": {"seed": "3"}, "status": "ok", "rise": 14.0, "dp": 3.0},
            {"vary": {"seed": "4"}, "status": "failed", "rise": 99.0, "dp": 99.0}]
    (group,) = over_realisations(rows, ["seed"])
    check("mean over the realisations that have it", 12.0, group["outputs"]["rise"]["mean"], 1e-12)
    check("realisations that have it", 2, group["outputs"]["rise"]["n"], 0)
    check("an output every run has: its mean over the 3 that succeeded", 2.0, group["outputs"]["dp"]["mean"], 1e-12)


@pytest.mark.e2e
@pytest.mark.mpi
def test_sweep_over_realisations_on_two_ranks(tmp_path, check):
    """4 realisations of a small random medium by 2 worker ranks (--hostfile: the local host with 2
    slots): each run once, both ranks take
    runs, and sweep.json's statistics are the mean and t interval of the runs' own values."""
    out = tmp_path / "sweep"
    hosts = tmp_path / "hosts"
    hosts.write_text("localhost slots=2\n")
    args = ["sweep", "filterMedium", "--vary", "mat_seed=1,2,3,4", "--np", "2", "--hostfile", hosts, "--out", out]
    for s in SMALL_RANDOM:
        args += ["--set", s]
    res = run_launcher(*args, timeout=900)
    assert res.returncode == 0, res.stdout + res.stderr
    data = json.loads((out / "sweep.json").read_text())
    assert [r["dir"] for r in data["runs"]] == [f"run-{k:03d}" for k in range(4)]
    assert [r["vary"]["mat_seed"] for r in data["runs"]] == ["1", "2", "3", "4"]
    assert "rank 0: run" in res.stdout and "rank 1: run" in res.stdout, res.stdout
    values = [r["clean_pressure_drop_pa"] for r in data["runs"]]
    assert len(set(values)) == 4                       # four different media
    (group,) = data["statistics"]
    st = group["outputs"]["clean_pressure_drop_pa"]
    mean, std = float(np.mean(values)), float(np.std(values, ddof=1))
    check("statistics: mean clean dp [Pa]", mean, st["mean"], 1e-12 * mean)
    check("statistics: 95 % half-width [Pa]", 3.182 * std / 2.0, st["ci_half_width"], 5e-4 * std)
    rep = run_launcher("report", out)
    assert rep.returncode == 0 and (out / "realisations.png").stat().st_size > 10000, rep.stdout + rep.stderr
    print(f"  clean dp {st['mean']:.4g} +- {st['ci_half_width']:.3g} Pa; Davies ratio "
          f"{group['outputs']['davies_ratio']['mean']:.3f} +- {group['outputs']['davies_ratio']['ci_half_width']:.3f}")
