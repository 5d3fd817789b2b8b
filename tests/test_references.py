"""The analytic references themselves (shared by tests and reports): checked against published
values and their own limits, so a wrong reference cannot pass the tests that use it."""
import math

import pytest

from filtration_tools import references as ref


def cell_operator(g, r, h):
    """L g = g'' + g'/r - g/r^2 by central differences of step h: psi = g(r) sin(theta) has
    lap psi = (L g) sin(theta), so L L g = 0 is the biharmonic (Stokes) equation."""
    return (g(r + h) - 2 * g(r) + g(r - h)) / h**2 + (g(r + h) - g(r - h)) / (2 * h * r) - g(r) / r**2


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.01, 0.1])
def test_kuwabara_stream_function_solves_the_cell_problem(check, alpha):
    """psi = U a f(r) sin(theta) (a = U = 1) against the problem that defines Kuwabara's cell
    (Kuwabara 1959), checked by finite differences, not by its own algebra: Stokes flow, L L f = 0
    in 1 < r < b (step 5e-3: truncation 1.5e-5 and round-off 3e-4 of the fourth derivative, hence
    1e-3 of it); no slip on the fibre, f(1) = f'(1) = 0; the uniform flow's stream function on the
    cell boundary, f(b) = b, and Kuwabara's zero vorticity there, L f(b) = 0 (1e-6 of L f inside).
    Four conditions fix the four constants of the biharmonic f, so a wrong coefficient fails one.
    Also the derivative kuwabara_df against a central difference of f."""
    def f(r):
        return ref.kuwabara_f(r, alpha)
    b, h = alpha ** -0.5, 5e-3
    for r in (1.3, 2.0, 0.5 * (1 + b)):
        fourth = abs((f(r + 2 * h) - 4 * f(r + h) + 6 * f(r) - 4 * f(r - h) + f(r - 2 * h)) / h**4)
        check(f"alpha {alpha}: L L f at r = {r:.3g} (Stokes flow), over the 4th derivative", 0.0,
              cell_operator(lambda s: cell_operator(f, s, h), r, h) / fourth, 1e-3)
    check(f"alpha {alpha}: f(1) (no slip)", 0.0, f(1.0), 1e-14)
    check(f"alpha {alpha}: f'(1) (no slip), central difference", 0.0, (f(1 + 1e-6) - f(1 - 1e-6)) / 2e-6, 1e-9)
    check(f"alpha {alpha}: f(b) = b (uniform flow on the cell boundary)", b, f(b), 1e-12, rel=True)
    check(f"alpha {alpha}: L f(b) = 0 (no vorticity on the cell boundary), over L f(1.3)", 0.0,
          cell_operator(f, b, 1e-3) / cell_operator(f, 1.3, 1e-3), 1e-6)
    check(f"alpha {alpha}: kuwabara_df against a central difference of f at r = 1.5",
          (f(1.5 + 1e-6) - f(1.5 - 1e-6)) / 2e-6, ref.kuwabara_df(1.5, alpha), 1e-9)


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.05, 0.1])
def test_kuwabara_interception_tends_to_lee_liu(check, alpha):
    """E_R = f(1 + R), the flux inside the streamline at r = a + r_p, against the small-R form of
    Lee & Liu (1982), E_R = (1 - alpha) R^2 / (Ku (1 + R)): their relative difference must vanish
    linearly in R (order 1.00 +- 0.05 from R 0.01 to 0.003; measured 0.29 R and 0.26 R at alpha
    0.05 and 0.1) and stay below R / 2."""
    rel = {R: ref.interception_efficiency(alpha, R) / ref.interception_lee_liu(alpha, R) - 1 for R in (0.01, 0.003)}
    check(f"alpha {alpha}: order of E_R / Lee-Liu - 1 in R", 1.0,
          math.log(rel[0.01] / rel[0.003]) / math.log(0.01 / 0.003), 0.05)
    check(f"alpha {alpha}: (E_R / Lee-Liu - 1) / R at R 0.01, in [0, 0.5]", 0.25, rel[0.01] / 0.01, 0.25)


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.01, 0.1])
def test_kuwabara_field_boundary_conditions(check, alpha):
    """The velocity field built from f: no slip on the fibre (r = 1), the uniform flow's normal
    velocity on the cell boundary (r = b)."""
    for theta in (0.3, 1.2, 2.5):
        ux, uy = ref.kuwabara_velocity(math.cos(theta), math.sin(theta), alpha)
        check(f"|u| on the fibre, theta={theta}", 0.0, math.hypot(ux, uy), 1e-12)
    b = alpha ** -0.5
    check("f(b) = b", b, ref.kuwabara_f(b, alpha), 1e-12, rel=True)
    for theta in (0.3, 1.2):                           # on the cell boundary: the uniform flow (1, 0)
        ux, uy = ref.kuwabara_velocity(b * math.cos(theta), b * math.sin(theta), alpha)
        check(f"u_r on the cell boundary, theta={theta}", math.cos(theta),
              ux * math.cos(theta) + uy * math.sin(theta), 1e-12)


@pytest.mark.unit
def test_trajectory_reference_tends_to_interception(check):
    """Inertial trajectories at Stk -> 0 reproduce the exact interception (first-order in Stk)."""
    e_r = ref.interception_efficiency(0.1, 0.1)
    check("E(Stk=1e-3) vs E_R", e_r, ref.inertial_efficiency(0.1, 0.1, 1e-3), 5e-3, rel=True)


@pytest.mark.unit
def test_critical_stokes_number(check):
    """Point particles in the Kuwabara cell, alpha 0.1: the critical Stokes number of the trajectory
    integration, 0.379, is a regression value (the project's own earlier result; no published
    table at hand). Beside it the physical checks: below it nothing is caught, above it something
    is, and the same integration tends to the exact interception as Stk -> 0
    (test_trajectory_reference_tends_to_interception)."""
    stk_c = ref.critical_stokes_number(0.1)
    check("critical Stokes number, alpha 0.1", 0.379, stk_c, 2e-3)
    assert ref.inertial_efficiency(0.1, 0.0, 0.95 * stk_c) == 0.0
    assert ref.inertial_efficiency(0.1, 0.0, 1.05 * stk_c) > 0.0


# --- the square array of fibres (references.SquareArrayFlow) --------------------------------

@pytest.fixture(scope="module")
def square_arrays():
    return {alpha: ref.SquareArrayFlow(alpha) for alpha in (0.05, 0.1)}


@pytest.mark.unit
@pytest.mark.validate
@pytest.mark.parametrize("alpha", [0.05, 0.1])
def test_square_array_drag_against_sangani_acrivos(check, square_arrays, alpha):
    """Collocation drag F/(4 pi mu U) against Sangani & Acrivos' (1982) square-array series
    1/K, K = -ln(alpha)/2 - 0.738 + alpha - 0.887 alpha^2 + 2.038 alpha^3, within 0.1 % (issue 14).
    The series' constant is given to 3 decimals (+-5e-4 in K: 6e-4 of the drag at alpha 0.05, 1e-3
    at 0.1). Measured +0.023 % and +0.079 %."""
    flow = square_arrays[alpha]
    K = ref.sangani_acrivos_square_factor(alpha)
    check(f"square array alpha {alpha}: F/(4 pi mu U)", 1 / K, flow.drag_factor(), 5e-4 / K, rel=True)


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.05, 0.1])
def test_square_array_layers_pressure_drop(check, alpha):
    """n layers in SI units (square_array_exact_pressure_drop: n F / s) against Sangani & Acrivos'
    dp = 16 alpha mu U L / (K d_f^2) over L = n s, an independent route through the units: within
    the series' own 5e-4 in K, as above."""
    mu, U, d, n = 0.05, 1e-3, 2e-5, 3
    L = n * ref.square_array_cell_side(alpha, d)
    K = ref.sangani_acrivos_square_factor(alpha)
    check(f"alpha {alpha}: {n} layers, dp [Pa]", ref.square_array_pressure_drop(alpha, mu, U, L, d),
          ref.square_array_exact_pressure_drop(alpha, mu, U, d, n), 5e-4 / K, rel=True)


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.05, 0.1])
def test_square_array_converges_in_modes(check, alpha):
    """Spectral convergence: the drag at 8, 12, 16 modes against 24; each step of 4 modes gains
    at least a factor 10, and 16 modes agree with 24 to 1e-7."""
    best = ref.SquareArrayFlow(alpha, modes=24).drag_factor()
    errors = [abs(ref.SquareArrayFlow(alpha, modes=m).drag_factor() / best - 1) for m in (8, 12, 16)]
    print(f"  alpha {alpha}: drag error at 8 / 12 / 16 modes against 24: " + " / ".join(f"{e:.1e}" for e in errors))
    assert errors[0] > 10 * errors[1] > 100 * errors[2] and errors[2] < 1e-7


@pytest.mark.unit
def test_square_array_boundary_conditions(check, square_arrays):
    """No slip on the fibre (exact per mode), v = 0 on the fore-aft plane x = s, the mean velocity 1
    through the upstream face (the collocation's least-squares fit of the sides bounds the rest)."""
    import numpy as np
    flow = square_arrays[0.1]
    t = np.linspace(0.1, 3.0, 7)
    u, v = flow.velocity(np.cos(t), np.sin(t))
    check("|u| on the fibre", 0.0, float(np.abs(np.hypot(u, v)).max()), 1e-12)
    y = np.linspace(0.0, flow.s, 9)
    _, v = flow.velocity(np.full_like(y, flow.s), y)
    check("v on x = s", 0.0, float(np.abs(v).max()), 1e-6)
    y = np.linspace(-flow.s, flow.s, 4001)
    u, _ = flow.velocity(np.full_like(y, -flow.s), y)
    check("mean u on the upstream face", 1.0, float(np.trapezoid(u, y)) / (2 * flow.s), 1e-6)


@pytest.mark.unit
@pytest.mark.validate
def test_square_array_trajectories_tend_to_interception(check, square_arrays):
    """Trajectories at Stk -> 0 reproduce the exact interception psi(1 + R, pi/2), first order in
    Stk (alpha 0.1, R 0.1: -0.59 % at Stk 1e-3, -0.06 % at 1e-4)."""
    flow = square_arrays[0.1]
    check("square array E(Stk 1e-4) against E_R", flow.interception(0.1), flow.inertial_efficiency(0.1, 1e-4),
          1e-3, rel=True)


@pytest.mark.unit
def test_square_array_trajectories_converge_in_the_step(check, square_arrays):
    """The trajectory integration (exact drag update at the midpoint's fluid velocity, second
    order) at alpha 0.1, R 0.01, Stk 1: path steps 0.01 a against 0.0025 a (measured 8e-6; an
    RK4 integration at the same step gave 0.136366)."""
    flow = square_arrays[0.1]
    fine = flow.inertial_efficiency(0.01, 1.0, ds=0.0025)
    check("square array E(Stk 1), ds 0.01 against 0.0025", fine, flow.inertial_efficiency(0.01, 1.0), 1e-4, rel=True)
    print(f"  alpha 0.1, R 0.01, Stk 1: E = {fine:.6f} (Kuwabara cell: {ref.inertial_efficiency(0.1, 0.01, 1.0):.6f})")


@pytest.mark.unit
@pytest.mark.parametrize("eta", [0.3, 1.0])
def test_glide_stop_sine_against_its_small_kappa_expansion(eta, check):
    """The glide-stop integration (RK4, bisection) against its first order in kappa derived by hand
    (ref.glide_stop_sine_small_kappa): the difference must be second order, so it falls
    100-fold per decade of kappa (measured order 2.00 at eta 0.3 and 1.0); at kappa 1e-4 it is
    below kappa^2 (the second-order coefficient is 0.54 and 0.88 there)."""
    r = {k: ref.glide_stop_sine(eta, k) - ref.glide_stop_sine_small_kappa(eta, k)
         for k in (1e-3, 1e-4)}
    check(f"eta {eta}: order of the difference over kappa 1e-3 -> 1e-4", 2.0, math.log10(r[1e-3] / r[1e-4]), 0.05)
    check(f"eta {eta}: |difference| / kappa^2 at kappa 1e-4 (below 1)", 0.5, abs(r[1e-4]) / 1e-8, 0.5)


@pytest.mark.unit
def test_standard_drag_curve_joins_and_tends_to_oseen(check):
    """Clift, Grace & Weber's piecewise standard curve: each piece is a fit over its own range, so
    a mistyped coefficient opens a gap at a join (the published pieces meet within 0.8 %, the
    largest gap at Re 20), and the first piece must tend to Oseen's exact 24/Re (1 + 3 Re/16) as
    Re -> 0: at Re 0.01 the next term, Proudman & Pearson's (9/160) Re^2 ln(Re/2), is -3e-5."""
    for Re in ref.STANDARD_DRAG_CURVE_JOINS:
        below, above = ref.standard_drag_coefficient(Re * (1 - 1e-12)), ref.standard_drag_coefficient(Re * (1 + 1e-12))
        check(f"standard drag curve: pieces at Re {Re:g}", below, above, 0.008, rel=True)
    oseen = 24 / 0.01 * (1 + 3 * 0.01 / 16)
    check("standard drag curve at Re 0.01 against Oseen", oseen, ref.standard_drag_coefficient(0.01), 1e-4, rel=True)
    with pytest.raises(ValueError, match="outside"):
        ref.standard_drag_coefficient(1e6)
