"""filtrationFoam coupled to LIGGGHTS (coupling liggghts): particles in the solved channel flow."""
import math

import pytest
from conftest import run_case

from filtration_tools import foam, references
from filtration_tools.bench import brinkman_cloud
from filtration_tools.cases.base import Launch, RunFailed


@pytest.mark.e2e
@pytest.mark.validate
def test_particles_follow_solved_channel_flow(tmp_path, check):
    """Released at rest in the steady Poiseuille flow (dt/tau = 36, stiff), particles move with the
    local fluid velocity: the cell-point interpolated solution is within ~0.4 % of the parabola
    on this mesh, so 1 % of u_max. Dilute scene: the plan switches feedback and points off."""
    res = run_case("channelParticles", tmp_path / "run")
    check("max |u_p - u(y)| / u_max", 0.0, res["max_particle_velocity_error"], 0.01)
    check("particles accounted for", res["injected"], res["particles_in_domain"], 0)
    plan = "\n".join(res["coupling_plan"])
    assert "momentum feedback off" in plan and "auxiliary points off" in plan, plan


@pytest.mark.e2e
def test_coupling_interval_mismatch_is_named(tmp_path):
    run_case("channelParticles", tmp_path / "run", "intervals=1")
    case = tmp_path / "run" / "case"
    foam.set_parameters(case, {"demStepsPerFluidStep": 7})   # couplingProperties reads it from there
    with pytest.raises(RunFailed) as err:
        foam.run_app(case, "filtrationFoam", Launch(), log="filtrationFoam.mismatch")
    assert "deltaT" in str(err.value) and "demStepsPerFluidStep" in str(err.value)


@pytest.mark.e2e
@pytest.mark.parametrize("key, value", [("steadyFlow", 1.5), ("steadyFlowMaxSteps", 0)])
def test_steady_flow_settings_out_of_range_are_named(tmp_path, key, value):
    run_case("channelParticles", tmp_path / "run", "intervals=1")
    case = tmp_path / "run" / "case"
    if key == "steadyFlow":  # couplingProperties reads it from the parameters file
        foam.set_parameters(case, {"steadyFlow": value})
    else:
        props = case / "constant" / "couplingProperties"
        props.write_text(props.read_text().replace("    quasiSteady", f"    {key} {value};\n    quasiSteady", 1))
    with pytest.raises(RunFailed) as err:
        foam.run_app(case, "filtrationFoam", Launch(), log="filtrationFoam.bad")
    assert key in str(err.value), str(err.value)[:400]


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.validate
def test_particles_follow_solved_channel_flow_on_two_ranks(tmp_path, check):
    """2 ranks: OpenFOAM splits the channel across y, LIGGGHTS its own way; particles are sampled
    by the rank owning their cell (owner-based exchange), none is lost, same accuracy."""
    res = run_case("channelParticles", tmp_path / "run", np=2)
    check("max |u_p - u(y)| / u_max, 2 ranks", 0.0, res["max_particle_velocity_error"], 0.01)
    check("particles accounted for, 2 ranks", res["injected"], res["particles_in_domain"], 0)


@pytest.mark.e2e
@pytest.mark.mpi
def test_two_ranks_move_the_same_particles_as_one(tmp_path, check):
    """The launcher draws the cloud (not LIGGGHTS' insert/pack, which drew per sub-domain), so 1 and
    2 ranks start from the same particles; with momentum feedback on, the coupled pressure drop and
    the particles' largest velocity error agree to 1e-8 (relative): the decomposed flow solve
    differs by round-off and its solver tolerance (measured 1e-10 on 1e5 particles)."""
    sets = ("momentum_feedback=on", "n_particles=2000", "particle_diameter=4e-6")
    one = run_case("channelParticles", tmp_path / "np1", *sets)
    two = run_case("channelParticles", tmp_path / "np2", *sets, np=2)
    for key in ("coupled_pressure_drop_pa", "max_particle_velocity_error", "mean_particle_velocity_error"):
        check(f"{key}, 2 ranks against 1", one[key], two[key], 1e-8, rel=True)
    check("particles accounted for, 2 ranks", 2000, two["particles_in_domain"], 0)


@pytest.mark.e2e
@pytest.mark.mpi
def test_sources_folded_into_the_dem_equal_the_couplers_pass(tmp_path, check):
    """The momentum sources summed per cell in the drag fix's last half kick (fold_sources on, the
    default; docs/coupling.md) against the coupler's own pass over the particles (off), on 2 ranks
    with feedback on (particles crossing between the ranks' parts are left to the coupler). The
    sources differ by round-off (1e-16 of Ksp |u|, tests/cpp/test_coupler.cpp); the flow solve
    carries that through its solver tolerance, as between 1 and 2 ranks: the coupled pressure drop
    and the particles' velocity errors agree to 1e-8 (relative). Every interval must be folded
    with it on and none with it off (the comparison is empty otherwise)."""
    sets = ("momentum_feedback=on", "n_particles=2000", "particle_diameter=4e-6")
    on = run_case("channelParticles", tmp_path / "on", *sets, np=2)
    off = run_case("channelParticles", tmp_path / "off", *sets, "fold_sources=off", np=2)
    for key in ("coupled_pressure_drop_pa", "max_particle_velocity_error", "mean_particle_velocity_error"):
        check(f"{key}, sources folded against the coupler's pass", off[key], on[key], 1e-8, rel=True)
    check("intervals folded, fold_sources on", on["parameters"]["intervals"], on["folded_intervals"], 0)
    check("intervals folded, fold_sources off", 0, off["folded_intervals"], 0)


def brinkman_reference(res, settings, volume):
    """The exact Brinkman slot flow's pressure drop for the run's fixed cloud (references.brinkman_slot:
    drag density n beta / V, beta = 3 pi mu d): (dp [Pa], kH)."""
    mu, U = res["parameters"]["mu"], res["parameters"]["U"]
    beta = 3 * math.pi * mu * settings["particle_diameter"]
    return references.brinkman_slot(mu, U, 1.0e-3, 1.0e-3, res["particles_in_domain"] * beta / volume)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("np", [1, pytest.param(2, marks=pytest.mark.mpi)])
def test_fixed_cloud_raises_channel_pressure_drop_as_brinkman(tmp_path, check, np):
    """Two-way coupling in OpenFOAM: 20 000 fixed spheres spread uniformly over the channel take
    drag n beta u from the flow, and at the fixed flow rate the pressure drop rises from
    Poiseuille's to Brinkman's (kH = 2.5: +62 %). Tolerance 2.5 %: the mesh's 0.2 % on Poiseuille
    plus 3 x the 1/sqrt(N) = 0.7 % scatter of a random cloud's drag density."""
    settings, volume = brinkman_cloud(20000, 2.5)
    res = run_case("channelParticles", tmp_path / "run", *(f"{k}={v}" for k, v in settings.items()), np=np)
    n = res["particles_in_domain"]
    dp_ref, kH = brinkman_reference(res, settings, volume)
    dp = res["coupled_pressure_drop_pa"]
    check(f"Brinkman channel dp [Pa], kH {kH:.2f}, {np} rank(s)", dp_ref, dp, 0.025 * dp_ref)
    check("particles accounted for", settings["n_particles"], n, 0)
    series = [row[1] for row in res["coupled_pressure_drop_series"]]
    check("steady: dp change over the last 10 steps (relative)", 0.0, abs(series[-1] / series[-11] - 1), 1e-6)
    assert dp > 1.5 * res["pressure_drop_pa"], "the cloud must raise the pressure drop (feedback applied)"


@pytest.mark.e2e
@pytest.mark.validate
def test_quasi_steady_flow_reaches_brinkman_with_fewer_solves(tmp_path, check):
    """quasi_steady 1e-6: the flow is solved only while the pressure drop still changes by more than
    1e-6 per interval or the spheres' force on the fluid moved by more than that. The fixed cloud's
    force settles with the flow, so the solves stop before the run does. The pressure drop must
    still be Brinkman's (the same reference and tolerance as the every-interval test), and the run
    must skip solves (it does nothing otherwise)."""
    settings, volume = brinkman_cloud(20000, 2.5)
    res = run_case("channelParticles", tmp_path / "run", *(f"{k}={v}" for k, v in settings.items()),
                   "quasi_steady=1e-6")
    dp_ref, kH = brinkman_reference(res, settings, volume)
    check(f"quasi-steady Brinkman channel dp [Pa], kH {kH:.2f}", dp_ref, res["coupled_pressure_drop_pa"],
          0.025 * dp_ref)
    print(f"flow solved in {res['flow_solves']} of {res['flow_intervals']} intervals")
    assert res["flow_intervals"] == settings["intervals"]
    assert res["flow_solves"] < res["flow_intervals"], "quasi-steady skipped no solve"


@pytest.mark.e2e
@pytest.mark.validate
def test_steady_flow_follows_the_sources_at_once_on_a_fine_mesh(tmp_path, check):
    """The coupled flow's lag (README, the porous solver): one relaxed step an interval is a pseudo
    time step of about h^2/(0.06 nu), so on 10 x 100 cells the fixed cloud's flow would take
    hundreds of intervals to reach Brinkman's. With steady_flow 1e-6 each solved interval is
    iterated to its steady flow: every interval's pressure drop, the first included, must be
    Brinkman's (the reference and 2.5 % tolerance of the every-interval test), every interval
    steady within its pseudo-step limit, and the one-step run on the same mesh must still lag
    (its first interval below Brinkman's by more than that tolerance: what the option is for)."""
    settings, volume = brinkman_cloud(20000, 2.5)
    sets = [*(f"{k}={v}" for k, v in settings.items() if k != "intervals"), "intervals=10", "cells_along=10",
            "cells=100"]
    res = run_case("channelParticles", tmp_path / "steady", *sets, "steady_flow=1e-6")
    dp_ref, kH = brinkman_reference(res, settings, volume)
    series = [row[1] for row in res["coupled_pressure_drop_series"]]
    check(f"steady-flow Brinkman dp, first interval [Pa], kH {kH:.2f}", dp_ref, series[0], 0.025 * dp_ref)
    worst = max(series, key=lambda dp: abs(dp - dp_ref))
    check(f"steady-flow Brinkman dp, worst of the {len(series)} intervals [Pa]", dp_ref, worst, 0.025 * dp_ref)
    check("intervals not steady within steadyFlowMaxSteps", 0, res["flow_unsteady_intervals"], 0)
    print(f"{res['flow_pseudo_steps']} pseudo steps in {len(series)} intervals")
    lagging = run_case("channelParticles", tmp_path / "step", *sets)
    first = lagging["coupled_pressure_drop_series"][0][1]
    print(f"one step an interval: first interval {first:.4g} Pa against Brinkman's {dp_ref:.4g} Pa")
    assert first < 0.975 * dp_ref, "the one-step flow no longer lags: the README's limit is gone"


@pytest.mark.e2e
@pytest.mark.validate
def test_particles_larger_than_the_cells(tmp_path, check):
    """Hard case (plugging issue): particles of 1.2e-4 m in the solved channel, 1.3x the cube root
    of the smallest cell volume and 10x the height of the wall cells (auxiliary points on),
    released at rest: every inserted particle is in the domain or counted as removed, and each
    moves at its Faxen velocity, u(y) + (d^2/24) u'' = u(y) - 0.5 U d^2/H^2, so |v - u(y)| is
    the slip 0.0048 u_max for all of them. Tolerance: a cell's linear reconstruction errs by
    u'' h^2/8 at a point, 1.8x the slip at h = d/1.3, of which the 48 points' average leaves a
    little: the mean within 10 % and the worst particle within 25 % of the slip (measured -1.7 %
    and +8.5 %). (d_p/d_c = 4 needs a scene deeper than the channel's depth L/4, which refuses
    such particles by name.)"""
    res = run_case("channelParticles", tmp_path / "run", "particle_diameter=1.2e-4", "n_particles=20",
                   "momentum_feedback=off")
    check("particles accounted for (in domain + removed)", res["injected"],
          res["particles_in_domain"] + res["removed_outside"], 0)
    plan = "\n".join(res["coupling_plan"])
    assert "auxiliary points on" in plan, plan
    d, H = res["parameters"]["particle_diameter"], res["parameters"]["height"]
    slip = 0.5 * d * d / (H * H) / 1.5                      # in u_max = 1.5 U, as the outputs
    check("large particles: mean |v - u(y)| / u_max vs the Faxen slip", slip, res["mean_particle_velocity_error"],
          0.10 * slip)
    check("large particles: largest |v - u(y)| / u_max vs the Faxen slip", slip, res["max_particle_velocity_error"],
          0.25 * slip)


@pytest.mark.e2e
def test_particles_too_large_for_the_channel_are_refused(tmp_path):
    from conftest import run_launcher
    res = run_launcher("run", "channelParticles", "--out", tmp_path / "run", "--set", "particle_diameter=3.6e-4")
    assert res.returncode == 2 and "particle_diameter" in res.stderr, res.stderr
