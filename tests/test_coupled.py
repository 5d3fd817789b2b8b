"""filtrationFoam coupled to LIGGGHTS (coupling liggghts): particles in the solved channel flow."""
import re

import pytest

from conftest import run_case
from filtration_tools.cases import foam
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
    props = case / "constant" / "couplingProperties"
    props.write_text(re.sub(r"demStepsPerFluidStep\s+\d+;", "demStepsPerFluidStep 7;", props.read_text()))
    with pytest.raises(RunFailed) as err:
        foam.run_app(case, "filtrationFoam", Launch(), log="filtrationFoam.mismatch")
    assert "deltaT" in str(err.value) and "demStepsPerFluidStep" in str(err.value)


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.validate
def test_particles_follow_solved_channel_flow_on_two_ranks(tmp_path, check):
    """2 ranks: OpenFOAM splits the channel across y, LIGGGHTS its own way; particles are sampled
    by the rank owning their cell (owner-based exchange), none is lost, same accuracy."""
    res = run_case("channelParticles", tmp_path / "run", np=2)
    check("max |u_p - u(y)| / u_max, 2 ranks", 0.0, res["max_particle_velocity_error"], 0.01)
    check("particles accounted for, 2 ranks", res["injected"], res["particles_in_domain"], 0)
