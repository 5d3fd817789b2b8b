"""blowOff: deposits on a fibre under a flow raised step by step (issue 7, the paper's Fig. 7 as a
force balance). A deposit at angle phi from the upstream stagnation line is blown off when the
tangential part of its steady Stokes drag, 3 pi mu d U sin(phi), exceeds F_stick. The flow grows
2 % per stage, so a measured blow-off flow lies within +2 % of the balance; limit 10 %.

Stiff particles (tau = 1.1e-8 s at dt 1e-6 s) are the hard part: a held deposit must feel the
steady drag, not the exponential update's m u/h, and a released one must keep gliding where its
drag beats friction (tan(phi) > eta), not be re-stuck by a friction impulse dt eta N / m."""
import pytest

from conftest import run_case


@pytest.mark.e2e
@pytest.mark.validate
def test_deposits_blow_off_at_the_sticking_force_balance(tmp_path, check):
    res = run_case("blowOff", tmp_path / "run")
    for phi, U, ref in zip(res["angles_deg"], res["blow_off_velocity"], res["reference_blow_off_velocity"]):
        check(f"blow-off flow [m/s], deposit at {phi:g} deg", ref, U, 0.10, rel=True)
        assert U >= ref, "a deposit must hold below its force balance"
