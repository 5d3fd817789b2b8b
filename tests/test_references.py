"""The analytic references themselves (shared by tests and reports): checked against published
values and their own limits, so a wrong reference cannot pass the tests that use it."""
import math

import pytest

from filtration_tools import references as ref


@pytest.mark.unit
@pytest.mark.parametrize("alpha, R, published", [(0.05, 0.1, 0.01115), (0.05, 0.2, 0.04194),
                                                  (0.1, 0.1, 0.01681), (0.1, 0.2, 0.06299)])
def test_kuwabara_interception(check, alpha, R, published):
    """E_R = [2(1+R)ln(1+R) - (1-a)(1+R) + (1-a/2)/(1+R) - (a/2)(1+R)^3]/(2 Ku)."""
    closed_form = (2 * (1 + R) * math.log(1 + R) - (1 - alpha) * (1 + R) + (1 - alpha / 2) / (1 + R)
                   - alpha / 2 * (1 + R) ** 3) / (2 * ref.kuwabara_factor(alpha))
    check(f"E_R closed form alpha={alpha} R={R}", closed_form, ref.interception_efficiency(alpha, R), 1e-14,
          rel=True)
    check(f"E_R vs published alpha={alpha} R={R}", published, ref.interception_efficiency(alpha, R), 5e-4,
          rel=True)


@pytest.mark.unit
@pytest.mark.parametrize("alpha", [0.01, 0.1])
def test_kuwabara_field_boundary_conditions(check, alpha):
    """No slip on the fibre (r = 1), f(b) = b on the cell boundary (uniform inflow), div u = 0."""
    for theta in (0.3, 1.2, 2.5):
        ux, uy = ref.kuwabara_velocity(math.cos(theta), math.sin(theta), alpha)
        check(f"|u| on the fibre, theta={theta}", 0.0, math.hypot(ux, uy), 1e-12)
    b = alpha ** -0.5
    check("f(b) = b", b, ref.kuwabara_f(b, alpha), 1e-12, rel=True)
    x, y, h = -1.7, 0.6, 1e-5
    div = ((ref.kuwabara_velocity(x + h, y, alpha)[0] - ref.kuwabara_velocity(x - h, y, alpha)[0])
           + (ref.kuwabara_velocity(x, y + h, alpha)[1] - ref.kuwabara_velocity(x, y - h, alpha)[1])) / (2 * h)
    check("div u (central difference)", 0.0, div, 1e-8)


@pytest.mark.unit
def test_trajectory_reference_tends_to_interception(check):
    """Inertial trajectories at Stk -> 0 reproduce the exact interception (first-order in Stk)."""
    e_r = ref.interception_efficiency(0.1, 0.1)
    check("E(Stk=1e-3) vs E_R", e_r, ref.inertial_efficiency(0.1, 0.1, 1e-3), 5e-3, rel=True)


@pytest.mark.unit
def test_critical_stokes_number(check):
    """Point particles in the Kuwabara cell, alpha 0.1: published critical Stokes number ~0.379."""
    stk_c = ref.critical_stokes_number(0.1)
    check("critical Stokes number, alpha 0.1", 0.379, stk_c, 2e-3)
    assert ref.inertial_efficiency(0.1, 0.0, 0.95 * stk_c) == 0.0
    assert ref.inertial_efficiency(0.1, 0.0, 1.05 * stk_c) > 0.0
