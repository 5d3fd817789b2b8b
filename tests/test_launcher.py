"""Launcher contract: clear errors (exit 2) naming what is wrong; results never overwritten."""
import json

import pytest

from conftest import run_case, run_launcher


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
@pytest.mark.parametrize("setting, key", [("E_pw=1.5", "E_pw"), ("particle_diameter=-1e-6", "particle_diameter"),
                                          ("n_particles=many", "n_particles"), ("collisions=maybe", "collisions"),
                                          ("n_particles=1000000", "n_particles")])
def test_bad_value_is_named(setting, key):
    res = run_launcher("run", "channelFibre", "--set", setting)
    assert res.returncode == 2
    assert key in res.stderr


@pytest.mark.unit
def test_bad_word_lists_choices():
    res = run_launcher("run", "darcyBlock", "--set", "mode=sponge")
    assert res.returncode == 2
    assert "sponge" in res.stderr and "kozenyCarman" in res.stderr


@pytest.mark.e2e
def test_results_contract_and_no_overwrite(tmp_path):
    out = tmp_path / "run"
    results = run_case("channelFibre", out, "n_particles=200")
    for key in ("case", "parameters", "wall_time_s", "injected", "captured", "escaped", "efficiency"):
        assert key in results
    assert results["parameters"]["n_particles"] == 200 and results["parameters"]["dt"] > 0
    before = (out / "results.json").read_text()
    # bad input into the same folder, and a good run without --overwrite: both refused, file kept
    for extra in (["--set", "E_pp=7"], []):
        res = run_launcher("run", "channelFibre", "--out", out, *extra)
        assert res.returncode == 2, res.stderr
    assert (out / "results.json").read_text() == before
    assert json.loads(before)["case"] == "channelFibre"
