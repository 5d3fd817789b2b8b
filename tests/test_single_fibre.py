"""singleFibre against the Kuwabara-cell references (README, singleFibre).

Releases are stratified by flux, so a measured efficiency is exact to one particle at each edge
of the captured band: with the band half-width set to a few times the expected capture offset
(the run itself fails if an outermost released particle is captured) and 4000 particles, that
quantisation stays below 0.5 %. The remaining error is the trajectory integration (the fluid is
sampled at the middle of each step: interception within 0.3 % of E_R at 50 steps per a/U) and,
for flow=solved, the square cell and its mesh against the circular Kuwabara cell.
"""
import functools

import pytest
from conftest import run_case

from filtration_tools import references

INTERCEPTION = [(alpha, R) for alpha in (0.05, 0.1) for R in (0.05, 0.1, 0.2, 0.3)]
INERTIAL = [(R, stk) for R in (0.0, 0.1, 0.2) for stk in (0.1, 0.3, 1.0, 2.0)]


@functools.lru_cache(maxsize=None)
def square_array(alpha):
    return references.SquareArrayFlow(alpha)


def band_for(expected, R):
    """Release half-width, in (a + r_p), of 3x the expected capture offset E a (at least 0.02)."""
    return min(1.25, max(0.02, 3 * expected / (1 + R)))  # the scene's own auto band, for any Stk


def run_single_fibre(tmp_path, flow, alpha, R, stk, expected, n=4000):
    return run_case("singleFibre", tmp_path / "run", f"flow={flow}", f"alpha={alpha}", f"R={R}", f"Stk={stk}",
                    f"n_particles={n}", f"release_halfwidth={band_for(expected, R)}")


def check_conservation(check, res):
    check("particles accounted for (captured + escaped)", res["injected"], res["captured"] + res["escaped_outlet"], 0)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("alpha,R", INTERCEPTION)
def test_interception_in_kuwabara_flow(tmp_path, check, alpha, R):
    E_R = references.interception_efficiency(alpha, R)
    res = run_single_fibre(tmp_path, "kuwabara", alpha, R, 0.0, E_R)
    check(f"E, kuwabara, alpha {alpha}, R {R}, Stk 0", E_R, res["efficiency"], 0.03, rel=True)
    check_conservation(check, res)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("alpha,R", INTERCEPTION)
def test_interception_in_solved_square_cell(tmp_path, check, alpha, R):
    """Against the exact creeping flow through the square array (references.SquareArrayFlow,
    checked against Sangani & Acrivos in test_references.py), the issue's 1 % at the default
    settings, plus the release quantisation (one particle at each edge of the captured band).
    Beside it the tracking against the solved field's own interception psi(a + r_p)/(U a) on the
    mesh line x = 0 (square_cell_interception, a 1D cubic through the summed face fluxes, not the
    tracking's 2D interpolant): 0.5 % (the two reconstructions differ at fourth order in the cell
    size) plus the quantisation; it separates the tracking from the flow solution."""
    exact = square_array(alpha).interception(R)
    res = run_single_fibre(tmp_path, "solved", alpha, R, 0.0, 1.2 * exact)
    quantisation = 2.0 / max(res["captured"], 1)
    own = res["square_cell_interception"]
    check(f"E, solved, alpha {alpha}, R {R}: tracking vs the field's psi", own, res["efficiency"],
          (0.005 + quantisation) * own)
    check(f"E, solved, alpha {alpha}, R {R} vs the exact square array", exact, res["efficiency"],
          (0.01 + quantisation) * exact)
    check_conservation(check, res)


SOLVED_INERTIAL = [(R, stk) for R in (0.01, 0.1) for stk in (0.5, 1.0, 2.0)]


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("R,stk", SOLVED_INERTIAL)
def test_inertial_capture_in_solved_square_cell(tmp_path, check, R, stk):
    """alpha 0.1, defaults, against the exact square array's trajectories
    (SquareArrayFlow.inertial_efficiency: release on the upstream face by flux with the fluid
    velocity, the exact drag update): the issue's 3 % plus the release quantisation. Measured
    (2026-12-22) at R 0.01 / 0.1: Stk 0.5 -0.5 / -0.2 %, Stk 1 -0.0 / +0.4 %, Stk 2 -0.3 / +0.9 %,
    the same at 50 and 200 steps per a/U. Before the first run kept the coupling's samples
    (DemHost::setUpFirstRun) they converged at first order in the step: Stk 2 was -4.5 / -4.0 %
    at 50 steps."""
    alpha = 0.1
    exact = square_array(alpha).inertial_efficiency(R, stk)
    res = run_single_fibre(tmp_path, "solved", alpha, R, stk, 1.2 * exact)
    quantisation = 2.0 / max(res["captured"], 1)
    check(f"E, solved, alpha {alpha}, R {R}, Stk {stk} vs the exact square array", exact, res["efficiency"],
          (0.03 + quantisation) * exact)
    check_conservation(check, res)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("R,stk", INERTIAL)
def test_inertial_capture_in_kuwabara_flow(tmp_path, check, R, stk):
    """alpha 0.1, against the trajectory reference: the release is stratified, so within its
    quantisation, two particles at the band edges, plus the reference's bisection (1e-5 in E).
    Measured within 5e-4 (relative) but at R 0.01, Stk 0.1 (-4 %: 8 particles captured, the two
    particles are 25 %); the scheme's error at the default step is below 1e-4
    (test_kuwabara_inertial_capture_does_not_depend_on_the_step). Point particles (R 0) below the
    critical Stokes number 0.379 are never captured."""
    alpha = 0.1
    res = run_single_fibre(tmp_path, "kuwabara", alpha, R, stk, references.inertial_efficiency(alpha, max(R, 0.1), stk))
    R_run = res["parameters"]["R"]                       # R 0 runs as 0.01 (single_fibre.POINT_R)
    E = references.inertial_efficiency(alpha, R_run, stk)
    check(f"E, kuwabara, alpha {alpha}, R {R_run}, Stk {stk}", E, res["efficiency"],
          2.0 / max(res["captured"], 1) * E + 1e-5)
    if R == 0.0 and stk < references.critical_stokes_number(alpha):
        # below Stk_c point particles never reach the fibre; the run's R 0.01 particles are
        # caught only by interception plus its inertial gain, both in the reference above
        check(f"point particles captured below Stk_c, Stk {stk} (reference)", 0.0,
              references.inertial_efficiency(alpha, 0.0, stk), 0.0)
        assert res["efficiency"] < 0.01 * references.inertial_efficiency(alpha, R_run, 1.0)
    check_conservation(check, res)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("stk", [1.0, 2.0])
@pytest.mark.parametrize("steps", [12.5, 50.0])
def test_kuwabara_inertial_capture_does_not_depend_on_the_step(tmp_path, check, stk, steps):
    """Kuwabara flow, alpha 0.1, R 0.1, a stratified release: the exact drag update with the fluid
    sampled at the step's midpoint is second order and its error at these steps is below 1e-4
    (the scheme alone, measured), so E equals the trajectory reference to the release's
    quantisation, two particles at the band edges, at 12.5 (3 DEM steps per sample) as at 50 steps
    per a/U. Guards the first run's lost samples: LIGGGHTS reset the fluid velocity of every
    particle present from the start to zero for the first interval (DemHost::setUpFirstRun), which
    made E converge at first order in the step (-1.6 % at Stk 2, 50 steps)."""
    R, alpha = 0.1, 0.1
    ref = references.inertial_efficiency(alpha, R, stk)
    res = run_case("singleFibre", tmp_path / "run", "flow=kuwabara", f"alpha={alpha}", f"R={R}", f"Stk={stk}",
                   "n_particles=4000", "release=stratified", f"steps_per_radius={steps}")
    check(f"E, kuwabara, stratified, Stk {stk}, {steps} steps per a/U", ref, res["efficiency"],
          2.0 / res["captured"] * ref)
    check_conservation(check, res)


GLIDE_CAPTURE = [(0.1, 0.1, 5.0, 0.0), (0.05, 0.2, 2.0, 0.0), (0.1, 0.3, 1.0, 0.0), (0.05, 0.3, 0.5, 0.05)]


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("alpha,R,eta,adhesion", GLIDE_CAPTURE)
def test_fibre_model_capture_in_oil_is_the_overdamped_glide_stop(tmp_path, check, alpha, R, eta, adhesion):
    """The paper's fibre model in Kuwabara flow, in oil (dt/tau > 1e3): a touching particle moves
    with the fluid velocity projected on the fibre less eta N / beta and stops where eta N >= beta
    |u_theta|, N = beta (-u_r) + F_adh (references.overdamped_glide_capture; adhesion given as
    F_adh/(beta U)). Within 3 % plus the release quantisation (one particle per band edge)."""
    ref = references.overdamped_glide_capture(alpha, R, eta, adhesion)
    d_p = R * 2e-5
    F_adh = adhesion * 3 * 3.141592653589793 * 0.05 * d_p * 1e-3        # mu 0.05, U 1e-3 (defaults)
    res = run_case("singleFibre", tmp_path / "run", "flow=kuwabara", f"alpha={alpha}", f"R={R}", "n_particles=4000",
                   "fibre_model=fibre", f"fibre_friction={eta}", f"adhesion_force={F_adh!r}",
                   f"release_halfwidth={band_for(ref, R)}")
    p = res["parameters"]
    assert p["dt_over_relaxation_time"] > 1e3, p["dt_over_relaxation_time"]
    quantisation = 2.0 / max(res["captured"], 1)
    check(f"E, fibre model, oil, alpha {alpha}, R {R}, eta {eta}, F_adh/(beta U) {adhesion}", ref,
          res["efficiency"], (0.03 + quantisation) * ref)
    check_conservation(check, res)


@pytest.mark.e2e
@pytest.mark.parametrize("setting,named", [
    ("R=3", "particle_diameter"),                # no room between the fibre and the cell boundary
    ("U=10", "Reynolds"),                        # not creeping flow
    ("flow=potential", "flow"),
    ("alpha=0", "alpha"),
])
def test_bad_input_is_named(tmp_path, setting, named):
    from conftest import run_launcher
    res = run_launcher("run", "singleFibre", "--out", tmp_path / "run", "--set", setting)
    assert res.returncode == 2 and named in res.stderr, res.stderr
    assert not (tmp_path / "run" / "results.json").exists()


@pytest.mark.e2e
@pytest.mark.long
@pytest.mark.parametrize("stk", [0.5, 1.0])
def test_solved_inertial_capture_converges_over_resolution(tmp_path, check, stk):
    """flow=solved beside flow=kuwabara (alpha 0.1, R 0.1): the square cell's inertial efficiency
    converges over resolution 8/16/32 (Richardson: the 16-32 change below the 8-16 change); the
    Kuwabara value is reported, not a bound (wake of the upstream fibre, README)."""
    runs = {}
    for resolution in (8, 16, 32):
        res = run_case("singleFibre", tmp_path / f"r{resolution}", "alpha=0.1", "R=0.1", f"Stk={stk}",
                       f"resolution={resolution}")
        runs[resolution] = res["efficiency"]
    kuwabara = run_case("singleFibre", tmp_path / "k", "flow=kuwabara", "alpha=0.1", "R=0.1", f"Stk={stk}")
    print(f"Stk {stk}: solved {runs}, kuwabara {kuwabara['efficiency']:.5f}, "
          f"reference {references.inertial_efficiency(0.1, 0.1, stk):.5f}")
    check(f"solved E, resolution 16 vs 32, Stk {stk}", runs[32], runs[16], abs(runs[8] - runs[16]))


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.parametrize("flow", ["solved", "kuwabara"])
def test_two_ranks_capture_the_same_particles(tmp_path, check, flow):
    """2 ranks (OpenFOAM and LIGGGHTS split the domain their own ways): the same stratified
    release gives the same captured count as 1 rank; tracking differs only by round-off."""
    one = run_case("singleFibre", tmp_path / "one", f"flow={flow}")
    two = run_case("singleFibre", tmp_path / "two", f"flow={flow}", np=2)
    check(f"captured, {flow}, 2 ranks vs 1", one["captured"], two["captured"], 1)
    check_conservation(check, two)
