"""filtrationFoam (the porous solver) against analytic flows; its input errors."""
import re

import pytest
from conftest import run_case

from filtration_tools import foam, references
from filtration_tools.cases.base import Launch, RunFailed


@pytest.mark.e2e
@pytest.mark.validate
def test_channel_poiseuille(tmp_path, check):
    """Plane Poiseuille flow: dp = 12 mu U L/H^2 and u_max = 1.5 U, within 0.5 %."""
    res = run_case("channel", tmp_path / "run")
    check("pressure drop [Pa]", res["reference_pressure_drop_pa"], res["pressure_drop_pa"], 5e-3, rel=True)
    check("centreline velocity [m/s]", res["reference_centreline_velocity"], res["centreline_velocity"],
          5e-3, rel=True)
    check("superficial velocity held [m/s]", res["parameters"]["U"], res["superficial_velocity"], 1e-9, rel=True)


@pytest.mark.e2e
@pytest.mark.validate
def test_channel_warm_start_reaches_the_same_flow(tmp_path, check):
    """The analytic profile as the start (initial_flow poiseuille, the default) only warm-starts the
    steady solve: the discrete flow from rest is the same to its stopping error (steady_tolerance
    1e-10 per step over a contraction of about 0.99 a step: 1e-8), reached in fewer steps."""
    rest = run_case("channel", tmp_path / "rest", "initial_flow=rest")
    warm = run_case("channel", tmp_path / "warm")
    check("pressure drop, warm start against rest [Pa]", rest["pressure_drop_pa"], warm["pressure_drop_pa"], 1e-8,
          rel=True)
    check("centreline velocity, warm start against rest [m/s]", rest["centreline_velocity"],
          warm["centreline_velocity"], 1e-8, rel=True)
    assert warm["steps"] < rest["steps"], (warm["steps"], rest["steps"])


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("mode", ["depot", "kozenyCarman"])
def test_darcy_block(tmp_path, check, mode):
    """Porous block: dp = mu U L/k within 0.5 % (depot: mu/k = C; Kozeny-Carman k(phi, d))."""
    res = run_case("darcyBlock", tmp_path / "run", f"mode={mode}")
    p = res["parameters"]
    k = p["mu"] / p["C"] if mode == "depot" else references.kozeny_carman_permeability(
        p["particle_diameter"], p["solid_fraction"])
    ref = references.darcy_pressure_drop(p["mu"], p["U"], p["block_length"], k)
    assert res["reference_pressure_drop_pa"] == pytest.approx(ref, rel=1e-12)
    check(f"Darcy pressure drop, {p['darcy_model']} [Pa]", ref, res["pressure_drop_pa"], 5e-3, rel=True)


@pytest.mark.e2e
@pytest.mark.validate
def test_auto_depot_coefficient_follows_darcy(tmp_path, check):
    """depot, C auto, a block across the whole one-cell channel: Darcy's law with the cell's own
    coefficient, mu/k = mu (3/f - 1)(2/h^2 + 4/H^2) (darcy_block.permeability)."""
    res = run_case("darcyBlock", tmp_path / "run", "C=0")
    p = res["parameters"]
    ref = references.darcy_pressure_drop(p["mu"], p["U"], p["block_length"], res["permeability"])
    # plug flow is exact in the discretisation; the steady stop (dp change < 1e-10 a step) bounds the rest
    check("C auto: Darcy pressure drop [Pa]", ref, res["pressure_drop_pa"], 1e-8, rel=True)
    check("C auto: flux through the block (all of it)", 1.0, res["block_flux_fraction"], 1e-6)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("cells, across, block", [(3, 20, 1), (30, 30, 10)], ids=["one cell", "10x10 cells"])
def test_plugged_cells_carry_under_one_percent(tmp_path, check, cells, across, block):
    """depot, C auto (pluggedFlux 0.01): a plugged cell takes R = 299 A_v (A_v its own viscous
    coefficient), so it carries 1 % of its clear flux when driven 3x harder than clear. Bound:
    under 1 % (issue 13). One cell one cell behind the inlet, where the stream piles up most
    (with R = 99 A_v it carried 2.04 %: driven 2.04x harder), and a square of 10 x 10 cells."""
    res = run_case("darcyBlock", tmp_path / "run", "C=0", f"cells={cells}", f"cells_across={across}",
                   f"block_cells_across={block}")
    fraction = res["block_flux_fraction"]
    check(f"plugged {block}x{block}: flux over the clear flux (< 0.01)", 0.005, fraction, 0.005)


@pytest.mark.e2e
@pytest.mark.validate
def test_plugged_row_across_a_channel(tmp_path, check):
    """depot, C auto: one row of plugged cells across a no-slip channel (20 cells across, 63 long).
    Acceptance (issue 13): the pressure drop rises at least 100x, so that at the clear pressure drop
    the channel carries under 1 % of its flux (Stokes flow is linear: that fraction is dp_clear /
    dp_plugged). The row's own drop, rho U h R with R = (3/f - 1) nu A_v, lies within the Wiener
    bounds of its cells (A_v = 4/h^2 inside, 5/h^2 at the two wall cells, whose wall face is h/2
    away): mean(1/R)^-1 .. mean(R). Measured x557 (flux 0.18 %), the row 1282.2 Pa in [1281.6, 1287.1]."""
    sets = ("C=0", "cells=63", "cells_across=20", "walls=noSlip", "block_cells_along=1")
    clear = run_case("darcyBlock", tmp_path / "clear", *sets, "block_depot=0")
    plugged = run_case("darcyBlock", tmp_path / "plugged", *sets)
    p = clear["parameters"]
    h = 3 * p["block_length"] / 63
    R = [(3 / p["plugged_flux"] - 1) * a * p["mu"] / h**2 for a in [5] * 2 + [4] * 18]   # mu / k per cell
    lo = p["U"] * h * len(R) / sum(1 / r for r in R)
    hi = p["U"] * h * sum(R) / len(R)
    rise = plugged["pressure_drop_pa"] / clear["pressure_drop_pa"]
    assert clear["reference_pressure_drop_pa"] is None        # no closed form here: NaN is written as null
    print(f"  clear {clear['pressure_drop_pa']:.5g} Pa, plugged {plugged['pressure_drop_pa']:.5g} Pa: x{rise:.1f}")
    check("plugged row: flux at the clear drive over the clear flux (< 0.01, i.e. a rise >= 100x)", 0.005,
          1 / rise, 0.005)
    check("plugged row: its drop within its cells' Wiener bounds [Pa]", 0.5 * (lo + hi),
          plugged["pressure_drop_pa"] - clear["pressure_drop_pa"], 0.5 * (hi - lo))


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("alpha", [0.01, 0.03, 0.1])
def test_fibre_cell_kuwabara(tmp_path, check, alpha):
    """Clean square-array cell vs the Kuwabara pressure drop 16 alpha mu U L/(Ku d_f^2), within 5 %
    (the square array itself differs from the Kuwabara cell by about 1 %)."""
    res = run_case("fibreCell", tmp_path / "run", f"alpha={alpha}")
    p = res["parameters"]
    ref = references.kuwabara_pressure_drop(alpha, p["mu"], p["U"], p["cell_side"], p["fibre_diameter"])
    check(f"fibre cell dp vs Kuwabara, alpha={alpha} [Pa]", ref, res["pressure_drop_pa"], 0.05, rel=True)
    sq = references.square_array_pressure_drop(alpha, p["mu"], p["U"], p["cell_side"], p["fibre_diameter"])
    check(f"fibre cell dp vs square array, alpha={alpha} [Pa]", sq, res["pressure_drop_pa"], 0.01, rel=True)


@pytest.mark.e2e
@pytest.mark.validate
def test_fibre_cell_resolution_convergence(tmp_path, check):
    """Resolution 16, 32, 64 (the steady solve Anderson-accelerated: about 20 s for the three)
    converge to the exact square array (boundary collocation, references.SquareArrayFlow): the
    finest within its own last change |dp64 - dp32|, a bound on the remaining error for any
    convergence order >= 1, and the error at 32 below that at 16. Prints the table."""
    rows = []
    for r in (16, 32, 64):
        res = run_case("fibreCell", tmp_path / f"r{r}", f"resolution={r}")
        p = res["parameters"]
        exact = references.square_array_exact_pressure_drop(p["alpha"], p["mu"], p["U"], p["fibre_diameter"])
        rows.append((r, p["cells"], res["pressure_drop_pa"], res["pressure_drop_pa"] / exact - 1,
                     res["steps"], res["wall_time_s"], exact))
    print("\nresolution  cells  dp[Pa]  error vs exact square array  steps  wall[s]")
    for r in rows:
        print(f"{r[0]:10d} {r[1]:6d} {r[2]:.6g} {r[3]:+.4%} {r[4]:6d} {r[5]:.1f}")
    exact = rows[0][6]
    check("resolution 64 dp vs exact square array [Pa]", exact, rows[2][2], abs(rows[2][2] - rows[1][2]))
    check("|error| at 32 below |error| at 16 (1: yes)", 1, int(abs(rows[1][3]) < abs(rows[0][3])), 0)


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.validate
@pytest.mark.parametrize("case, sets", [("fibreCell", ("resolution=16",)), ("channel", ()),
                                        ("darcyBlock", ("mode=depot",))])
def test_two_ranks_same_pressure_drop(tmp_path, check, case, sets):
    """decomposePar onto 2 ranks gives the 1-rank pressure drop to 1e-6 relative (each solve stops
    at 1e-10 per step; the parallel sums differ in round-off only), and the same reference."""
    one = run_case(case, tmp_path / "np1", *sets)
    two = run_case(case, tmp_path / "np2", *sets, np=2)
    check(f"{case}: dp on 2 ranks vs 1 rank [Pa]", one["pressure_drop_pa"], two["pressure_drop_pa"], 1e-6, rel=True)
    check(f"{case}: dp error against its reference, 2 ranks vs 1", one["pressure_drop_error"],
          two["pressure_drop_error"], 1e-6)


def prepared_channel(tmp_path):
    from filtration_tools.cases import channel_flow as channel
    e = channel.derive({p.name: p.default for p in channel.PARAMETERS})
    out = tmp_path / "run"
    out.mkdir()
    case = foam.prepare_case("channel", out, {
        **channel.solver_parameters(e, e["height"]), "L": 1e-3, "H": 1e-3, "depth": 2.5e-4, "nx": 2,
        "ny": 8, "wallGrading": 1.0, "wallGradingInv": 1.0, "U": 0.01, "np": 1, "decomposition": (1, 1, 1)})
    foam.run_app(case, "blockMesh")
    return case


def edit(path, pattern, replacement):
    text = path.read_text()
    new = re.sub(pattern, replacement, text)
    assert new != text, f"{pattern} not found in {path}"
    path.write_text(new)


@pytest.mark.unit
@pytest.mark.parametrize("dictionary, pattern, replacement, named", [
    ("constant/transportProperties", r"\nrho\s+\$rho;[^\n]*", "", "rho"),
    ("constant/filtrationProperties", r" U \$U;", " ", "U"),
    ("constant/filtrationProperties", r"model none;", "model sponge;", "kozenyCarman"),
    ("constant/filtrationProperties", r"type fixedFlowRate;", "type windy;", "fixedPressureDrop"),
    ("constant/couplingProperties", r"coupling none;", "coupling magic;", "none"),
], ids=["missing rho", "missing flowDriver U", "unknown darcy model", "unknown flow driver",
        "unknown coupling"])
def test_bad_dictionary_is_named(tmp_path, dictionary, pattern, replacement, named):
    case = prepared_channel(tmp_path)
    edit(case / dictionary, pattern, replacement)
    if named == "rho":   # the dictionaries #include the parameters file: drop it there too
        edit(case / "parameters", r"\nrho\s[^\n]*", "")
    with pytest.raises(RunFailed) as err:
        foam.run_app(case, "filtrationFoam", Launch())
    message = str(err.value)
    print(message[:400])
    assert "FOAM FATAL" in (case / "log.filtrationFoam").read_text() and named in message
