"""blowOff: deposits on a fibre under a flow raised step by step (the paper's Fig. 7 as a force
balance). A deposit at angle phi from the upstream stagnation line is blown off when the
tangential part of its steady Stokes drag at rest exceeds F_stick (friction eta = 0.1 holds none
of the chosen deposits): in a uniform flow 3 pi mu d U sin(phi); in the Kuwabara cell
3 pi mu d U sin(phi) f'(1 + R) (references.kuwabara_blow_off_velocity); in the solved square cell
3 pi mu d |u_t| with u_t the velocity the coupling sampled at the deposit.

The flow grows 1 % per stage, so a measured blow-off flow lies in [1, 1.01) of its balance: the
check is two-sided, 1.005 +- 0.5 %, at dt/tau 1 and 1e4 (tau = 1.1e-8 s for 2 um in oil): the
held deposit feels the steady drag whatever the step, and a released one keeps gliding where its
drag beats friction."""
import pytest
from conftest import assert_same_results, run_case

TAU = 2500.0 * (2.0e-6) ** 2 / (18 * 0.05)      # the scene's defaults: rho_p, d_p, mu


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("dt_over_tau", [1.0, 1e4])
@pytest.mark.parametrize("flow", ["uniform", "kuwabara", "solved"])
def test_deposits_blow_off_at_the_sticking_force_balance(tmp_path, check, flow, dt_over_tau):
    res = run_case("blowOff", tmp_path / "run", f"flow={flow}", f"dt={dt_over_tau * TAU!r}", "growth=1.01")
    assert abs(res["parameters"]["dt_over_relaxation_time"] / dt_over_tau - 1) < 1e-9
    for phi, U, ref in zip(res["angles_deg"], res["blow_off_velocity"], res["reference_blow_off_velocity"]):
        check(f"{flow}, dt/tau {dt_over_tau:g}: blow-off flow [m/s], deposit at {phi:g} deg", 1.005 * ref, U,
              0.005 * 1.005 * ref * (1 + 1e-9))
    assert (tmp_path / "run" / "blow_off.png").stat().st_size > 0, "the run draws U_off against the angle"


@pytest.mark.e2e
@pytest.mark.mpi
def test_two_ranks_blow_off_at_the_same_flows(tmp_path, check):
    """The solved cell (the coupled variant) on 2 ranks, cut at x = 0 beside the 80 deg deposit:
    the measured blow-off flows equal 1 rank's to the bit, and stay on the force balance (the
    test above). The references are the tangential velocity sampled at each deposit, and at the
    cut the stream function's jets are fitted on each rank's side and averaged
    (src/openfoam/filtrationFoam/streamFunction2D.H), not over both sides' points as on 1 rank:
    the 80 deg deposit's sample differs by 5.1e-5 (the others 1e-10), so the references are held
    to 1e-4, a regression bound of that one-sided fit (closing it needs the jets' neighbours
    across the cut)."""
    one = run_case("blowOff", tmp_path / "np1", "flow=solved", "growth=1.01")
    two = run_case("blowOff", tmp_path / "np2", "flow=solved", "growth=1.01", np=2)
    for phi, a, b in zip(one["angles_deg"], one["blow_off_velocity"], two["blow_off_velocity"]):
        check(f"2 ranks against 1: blow-off flow [m/s], deposit at {phi:g} deg", a, b, 0)
    for phi, a, b in zip(one["angles_deg"], one["reference_blow_off_velocity"], two["reference_blow_off_velocity"]):
        check(f"2 ranks against 1: reference flow [m/s], deposit at {phi:g} deg", a, b, 1e-4, rel=True)
    assert_same_results(one, two, tmp_path / "np1", tmp_path / "np2",
                        ignore=("np", "reference_blow_off_velocity", "blow_off_errors", "max_blow_off_error"))
    for phi, U, ref in zip(two["angles_deg"], two["blow_off_velocity"], two["reference_blow_off_velocity"]):
        check(f"2 ranks: blow-off flow over its balance, deposit at {phi:g} deg", 1.005, U / ref, 0.005 * (1 + 1e-9))
    print(f"  wall time 1 rank {one.get('wall_time_s')} s, 2 ranks {two.get('wall_time_s')} s")
