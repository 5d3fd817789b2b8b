"""Launcher contract: clear errors (exit 2) naming what is wrong; results never overwritten."""
import json

import pytest
from conftest import run_case, run_launcher

from filtration_tools.cases import CASES
from filtration_tools.foam import CLEAN_FLOW_CELLS_PER_RANK, mesh_cells
from filtration_tools.params import UsageError, resolve

# not a parameter value anywhere: non-finite numbers, nothing, a word where a number or a
# choice belongs
BAD_TEXTS = ("nan", "inf", "-inf", "", "many")


@pytest.mark.unit
def test_unknown_case_is_named():
    res = run_launcher("run", "no_such_case")
    assert res.returncode == 2
    assert "no_such_case" in res.stderr and "channelFibre" in res.stderr


@pytest.mark.unit
def test_unknown_key_is_named():
    res = run_launcher("run", "channelFibre", "--set", "no_such_key=1")
    assert res.returncode == 2
    assert "no_such_key" in res.stderr and "fibre_diameter" in res.stderr


@pytest.mark.unit
@pytest.mark.parametrize("setting, key", [("elasticity=1.5", "elasticity"),
                                          ("particle_diameter=-1e-6", "particle_diameter"),
                                          ("n_particles=many", "n_particles"), ("collisions=maybe", "collisions"),
                                          ("n_particles=1000000", "n_particles")])
def test_bad_value_is_named(setting, key):
    res = run_launcher("run", "channelFibre", "--set", setting)
    assert res.returncode == 2
    assert key in res.stderr


@pytest.mark.unit
@pytest.mark.parametrize("case", sorted(CASES))
def test_every_parameter_refuses_bad_text(case):
    """Every declared parameter of the scene, given each of BAD_TEXTS, is refused with a
    UsageError naming it (parsing, then the scene's derive, as the launcher does), except where
    the text is the parameter's own default (stl: empty, the generated mat)."""
    scene = CASES[case]
    accepted = []
    for p in scene.parameters:
        for text in BAD_TEXTS:
            if text == str(p.default):
                continue
            try:
                scene.derive(resolve(scene.parameters, [f"{p.name}={text}"]))
            except UsageError as err:
                assert p.name in str(err), f"{p.name}={text!r}: the error does not name it: {err}"
            else:
                accepted.append(f"{p.name}={text!r}")
    print(f"{case}: {len(scene.parameters)} parameters x {len(BAD_TEXTS)} texts, accepted: {accepted}")
    assert not accepted, f"{case} accepted {accepted}"


@pytest.mark.unit
@pytest.mark.parametrize("case, setting", [("fibreCell", "fibre_diameter=inf"), ("fibreCell", "alpha=nan"),
                                           ("singleFibre", "Stk=nan")])
def test_non_finite_value_exits_2(case, setting):
    """The launcher itself: exit code 2 and the parameter named, no traceback."""
    res = run_launcher("run", case, "--set", setting)
    assert res.returncode == 2, res.stderr
    assert setting.split("=")[0] in res.stderr and "Traceback" not in res.stderr


@pytest.mark.unit
def test_bad_word_lists_choices():
    res = run_launcher("run", "darcyBlock", "--set", "mode=sponge")
    assert res.returncode == 2
    assert "sponge" in res.stderr and "kozenyCarman" in res.stderr


@pytest.mark.e2e
def test_results_contract_and_no_overwrite(tmp_path):
    out = tmp_path / "run"
    results = run_case("channelFibre", out, "n_particles=200")
    for key in ("case", "parameters", "wall_time_s", "injected", "captured", "escaped_outlet", "efficiency"):
        assert key in results
    # versioned, with where it came from; strict JSON (no NaN)
    assert results["schema_version"] == 2
    origin = results["provenance"]
    assert origin["project"] and origin["packages"]["liggghts"].startswith("3.8")
    assert origin["packages"]["openfoam"].startswith("1912") and "channelFibre" in origin["command"]
    json.loads((out / "results.json").read_text(), parse_constant=lambda c: pytest.fail(f"non-JSON {c}"))
    assert results["parameters"]["n_particles"] == 200 and results["parameters"]["dt"] > 0
    before = (out / "results.json").read_text()
    # bad input into the same folder, and a good run without --overwrite: both refused, file kept
    for extra in (["--set", "elasticity=7"], []):
        res = run_launcher("run", "channelFibre", "--out", out, *extra)
        assert res.returncode == 2, res.stderr
    assert (out / "results.json").read_text() == before
    assert json.loads(before)["case"] == "channelFibre"


PHYSICS_SCENES = ["agglomeration", "blowOff", "channelFibre", "channelParticles", "fibreArray", "fibreMat",
                  "singleFibre"]


@pytest.mark.unit
@pytest.mark.parametrize("scene", PHYSICS_SCENES)
@pytest.mark.parametrize("setting, key", [("fibre_friction=-0.1", "fibre_friction"),
                                          ("sticking_force=-1e-9", "sticking_force"),
                                          ("adhesion_force=-1e-9", "adhesion_force"),
                                          ("pair_sticking_force=-2", "pair_sticking_force"),
                                          ("elasticity=1.5", "elasticity"),
                                          ("drag_law=magic", "drag_law"),
                                          ("gravity=0,-9.81", "gravity")])
def test_particle_physics_bad_input_named(tmp_path, scene, setting, key):
    """Every particle scene refuses a bad shared physics parameter by name, before writing."""
    out = tmp_path / "run"
    res = run_launcher("run", scene, "--out", out, "--set", setting)
    assert res.returncode == 2, res.stderr
    assert key in res.stderr, res.stderr
    assert not (out / "results.json").exists()


@pytest.mark.unit
@pytest.mark.parametrize("scene, extra", [("agglomeration", ["collisions=false"]), ("fibreArray", ["collisions=false"]),
                                          ("channelFibre", ["collisions=false"]), ("singleFibre", []),
                                          ("blowOff", [])])
def test_pair_barrier_without_collisions_is_refused(tmp_path, scene, extra):
    out = tmp_path / "run"
    args = ["run", scene, "--out", out, "--set", "pair_sticking_force=1e-9"]
    for e in extra:
        args += ["--set", e]
    res = run_launcher(*args)
    assert res.returncode == 2 and "pair_sticking_force" in res.stderr and "collisions" in res.stderr, res.stderr
    assert not (out / "results.json").exists()


@pytest.mark.e2e
@pytest.mark.mpi
def test_hostfile_run_on_local_hosts(tmp_path, check):
    """--hostfile with the local host (2 slots): the run goes through mpirun with it and gives the
    plain 2-rank result; a missing hostfile is named (exit 2) before anything is written."""
    hosts = tmp_path / "hosts"
    hosts.write_text("localhost slots=2\n")
    plain = run_case("filterMedium", tmp_path / "plain", "n_layers=2", np=2)
    res = run_launcher("run", "filterMedium", "--out", tmp_path / "hosts_run", "--np", 2, "--hostfile", hosts,
                       "--set", "n_layers=2")
    assert res.returncode == 0, res.stdout + res.stderr
    with_hosts = json.loads((tmp_path / "hosts_run" / "results.json").read_text())
    check("dp with --hostfile vs without [Pa]", plain["clean_pressure_drop_pa"], with_hosts["clean_pressure_drop_pa"],
          1e-12 * plain["clean_pressure_drop_pa"])
    missing = run_launcher("run", "filterMedium", "--out", tmp_path / "missing", "--np", 2, "--hostfile",
                           tmp_path / "no_such_hosts")
    assert missing.returncode == 2 and "no_such_hosts" in missing.stderr, missing.stderr
    assert not (tmp_path / "missing" / "results.json").exists()


@pytest.mark.e2e
@pytest.mark.mpi
@pytest.mark.parametrize("resolution", [16, 32])
def test_flow_phase_takes_the_ranks_that_pay(tmp_path, resolution):
    """--np 2: a coupled scene's particle-free flow phase runs on 2 ranks only from
    CLEAN_FLOW_CELLS_PER_RANK cells per rank (singleFibre: 1600 cells at resolution 16, more than
    4000 at 32), its coupled phase on 2 either way; the run's result does not depend on it."""
    run_case("singleFibre", tmp_path, f"resolution={resolution}", "n_particles=100", np=2)
    cells = mesh_cells(tmp_path / "case")
    ranks = 2 if cells >= 2 * CLEAN_FLOW_CELLS_PER_RANK else 1
    assert ranks == (1 if resolution == 16 else 2), cells
    clean = (tmp_path / "case" / "log.filtrationFoam").read_text()
    coupled = (tmp_path / "case" / "log.filtrationFoam.coupled").read_text()
    assert f"nProcs : {ranks}\n" in clean and "nProcs : 2\n" in coupled
    print(f"  resolution {resolution}: {cells} cells, flow phase on {ranks} rank(s), coupled phase on 2")


@pytest.mark.unit
def test_scene_seeds_are_distinct_primes():
    """seeds.scene_seed: the k-th prime from 10007 (LIGGGHTS takes primes above 10000 only), so
    every scene seed gives its own stream; the primes checked by trial division. next_prime(10007 +
    2 k), the former mapping, gave 10037 for k = 2, 3 and 4."""
    from filtration_tools.seeds import next_prime, scene_seed
    got = [scene_seed(k) for k in range(200)]
    assert len(set(got)) == len(got) and got == sorted(got)
    assert all(p > 10000 and all(p % d for d in range(2, int(p ** 0.5) + 1)) for p in got)
    assert got[:3] == [10007, 10009, 10037] and got[1:] == [next_prime(p + 1) for p in got[:-1]]
