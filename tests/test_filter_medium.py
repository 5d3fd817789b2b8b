"""filterMedium (docs/filter_medium.md): the square arrangement's clean pressure drop against the
exact square array (references.square_array_exact_pressure_drop), 2 ranks against 1, bad input."""
import pytest

from conftest import run_case, run_launcher
from filtration_tools import references

# The acceptance: n layers within 2 % of n exact square-array cells. Measured (README,
# filterMedium): +0.57 % (alpha 0.05) and +1.10 % (0.2) at n = 4, of which the end effect (the first
# and last fibres see the clear flow, not the array's) is dp(n) - n dp_layer = 0.30 Pa, 3.1 % of a
# cell, and the rest the O-grid's per-layer drop, -0.19 % from the exact cell.
TOLERANCE = 0.02


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("alpha", [0.05, 0.2])
def test_square_layers_clean_pressure_drop(tmp_path, check, alpha):
    """n = 4 layers, 2 fibres across: dp within 2 % of 4 times the exact square-array cell (the
    inlet fixes the flux exactly); Davies printed for information (the square array is not a
    random mat)."""
    res = run_case("filterMedium", tmp_path / "run", f"alpha={alpha}", "n_layers=4", "n_across=2")
    p = res["parameters"]
    for key in ("arrangement", "n_layers", "alpha", "fibre_diameter", "U", "mu"):
        assert key in p, key
    check(f"alpha {alpha}: clean dp of 4 layers [Pa]", res["reference_pressure_drop_pa"],
          res["clean_pressure_drop_pa"], TOLERANCE, rel=True)
    assert res["medium"]["n_fibres"] == 8 and res["medium"]["solid_fraction"] == pytest.approx(alpha, rel=1e-12)
    print(f"  Davies over the same thickness: {res['davies_pressure_drop_pa']:.4g} Pa "
          f"({res['davies_pressure_drop_pa'] / res['reference_pressure_drop_pa'] - 1:+.1%} from the square array)")


@pytest.mark.e2e
@pytest.mark.validate
def test_square_layer_drop_without_end_effects(tmp_path, check):
    """The drop per interior layer, (dp(6) - dp(2)) / 4, which the end effects cancel from, against
    the exact cell within 1 %: measured -0.19 % at the defaults; the O-grid converges to the exact
    cell (-0.25 % / +0.006 % at resolution 16 / 32 with 16 radial cells, README fibreCell), so
    1 % is 4x the default's discretisation error."""
    runs = {n: run_case("filterMedium", tmp_path / f"n{n}", f"n_layers={n}") for n in (2, 6)}
    dp = {n: r["clean_pressure_drop_pa"] for n, r in runs.items()}
    p = runs[2]["parameters"]
    cell = references.square_array_exact_pressure_drop(p["alpha"], p["mu"], p["U"], p["fibre_diameter"])
    check("dp per interior layer [Pa]", cell, (dp[6] - dp[2]) / 4, 0.01, rel=True)
    print(f"  end effect dp(n) - n dp_layer: {dp[2] - 2 * (dp[6] - dp[2]) / 4:.4g} Pa")


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.validate
def test_square_layers_two_ranks(tmp_path, check):
    """decomposePar onto 2 ranks gives the 1-rank pressure drop to the steady tolerance; the wall
    times of both are printed (measured, not asserted)."""
    one = run_case("filterMedium", tmp_path / "np1", "n_layers=4")
    two = run_case("filterMedium", tmp_path / "np2", "n_layers=4", np=2)
    check("dp on 2 ranks vs 1 rank [Pa]", one["clean_pressure_drop_pa"], two["clean_pressure_drop_pa"], 1e-6,
          rel=True)
    print(f"  wall time: 1 rank {one['wall_time_s']:.2f} s, 2 ranks {two['wall_time_s']:.2f} s "
          f"(ratio {one['wall_time_s'] / two['wall_time_s']:.2f})")


@pytest.mark.e2e
@pytest.mark.parametrize("setting, named", [("arrangement=random", "arrangement"), ("n_layers=0", "n_layers"),
                                            ("alpha=0.9", "alpha")])
def test_bad_filter_medium_input(tmp_path, setting, named):
    res = run_launcher("run", "filterMedium", "--out", tmp_path / "run", "--set", setting)
    assert res.returncode == 2, res.stdout + res.stderr
    assert named in res.stderr, res.stderr
    assert not (tmp_path / "run" / "results.json").exists()
