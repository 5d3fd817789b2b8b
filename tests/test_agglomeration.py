"""agglomeration: a particle stream agglomerating on a fibre, then a flow raised step by step
(issue: the paper's Fig. 5 deposits; hard case 1e4 particles agglomerating).

- Straight paths, contacts between particles off: with capture on touch every centre within
  a + r_p of the axis is caught, no other: captured/injected = (a + r_p)/h (h = W/2 - r_p, the
  release half-width), checked within 3 binomial standard errors and particle by particle.
  With the fibre adhesion model (Eq. 17-18) only particles arriving within phi_c of the
  stagnation line come to rest: references.glide_stop_sine (Stokes drag, friction eta, inertia
  kappa = U tau/(a + r_p)); the cut between caught and passing centres must be sharp and at
  sin(phi_c) within 0.6 dt/tau (1.9 % at the dt/tau 0.032 used here): the time-step error is
  first order, -0.15 % - 0.32 dt/tau (measured -5.3 %, -2.5 %, -1.0 %, -0.66 % at dt/tau 0.16,
  0.08, 0.032, 0.016; four clouds -0.98 % to -1.12 % at 0.032), the sampling of the cut < 0.2 %.
- Agglomeration: a dense stream (areal dose 2.6 projected particle layers) is caught mostly by
  particles; a dilute one (0.26) mostly by the fibre.
- Hard case: 1e4 particles (dose 26: a deposit 87 d_p high bridging the band), E = 0.5, the flow
  then raised 55-fold: every step finite, no particle faster than (2 + E) U, every stage's
  particles accounted for exactly.
"""
import math
import time
from pathlib import Path

import pytest
from conftest import assert_same_results, run_case, run_launcher

from filtration_tools import references
from filtration_tools.cases.deposit_census import read_dump

STRAIGHT = ("collisions=false", "n_particles=4000", "U_max=0.00105")   # one stage of phase 2 (oil, U 1e-3)
AIR = ("mu=1.8e-5", "rho_f=1.2", "U=0.02", "U_max=0.021")                # inertial particles


def released_y(out):
    """Initial y of every particle, by atom id (create_atoms numbers them in file order)."""
    lines = (Path(out) / "particles.lmp").read_text().splitlines()
    return {k + 1: float(l.split()[4]) for k, l in enumerate(lines)}


def deposition_dump(res):
    first = min(Path(res["dumps"]).glob("stage.*.dump"), key=lambda p: int(p.name.split(".")[1]))
    return read_dump(first)


def caught_ids(res):
    return {int(r["id"]) for r in deposition_dump(res) if r["f_filtrationState"] == 2}


def at_least(check, name, measured, bound):
    """A one-sided check: recorded in the table with the bound as reference, then asserted."""
    check(f"{name} (>= {bound:.3g})", bound, measured, abs(measured - bound))
    assert measured >= bound, f"{name}: {measured:.6g} < {bound:.6g}"


def at_most(check, name, measured, bound):
    check(f"{name} (<= {bound:.3g})", bound, measured, abs(measured - bound))
    assert measured <= bound, f"{name}: {measured:.6g} > {bound:.6g}"


def check_conserved(res, check, label):
    worst = max(abs(s["lost"]) for s in res["stages"])
    check(f"{label}: particles unaccounted for, worst stage", 0, worst, 0)
    assert len(res["stages"]) == res["parameters"]["stages"] + 1


@pytest.mark.e2e
@pytest.mark.validate
def test_capture_on_touch_is_straight_line_interception(tmp_path, check):
    out = tmp_path / "run"
    res = run_case("agglomeration", out, *STRAIGHT, "fibre_model=capture")
    p = res["parameters"]
    a, r_p = 0.5 * p["fibre_diameter"], 0.5 * p["particle_diameter"]
    ref = references.straight_line_capture_fraction(a, r_p, 0.5 * p["width"] - r_p)
    n = res["injected"]
    check("captured fraction, capture on touch", ref, res["capture_fraction"], 3 * references.binomial_stderr(ref, n))
    y = released_y(out)
    expected = {i for i, yi in y.items() if abs(yi) < a + r_p}
    caught = caught_ids(res)
    check("particles caught != released within a + r_p", 0, len(expected ^ caught), 0)
    check_conserved(res, check, "capture")
    assert (out / "agglomeration.png").stat().st_size > 0, "the run draws the deposit per stage"


@pytest.mark.e2e
@pytest.mark.validate
def test_fibre_adhesion_stops_the_stagnation_band(tmp_path, check):
    out = tmp_path / "run"
    res = run_case("agglomeration", out, *STRAIGHT, *AIR, "fibre_model=fibre", "fibre_friction=0.5",
                   "step_fraction=0.02")
    p = res["parameters"]
    a, r_p = 0.5 * p["fibre_diameter"], 0.5 * p["particle_diameter"]
    R, h = a + r_p, 0.5 * p["width"] - r_p
    sine = references.glide_stop_sine(p["fibre_friction"], p["U"] * p["relaxation_time"] / R)
    ref = R * sine / h
    assert res["reference_glide_stop_fraction"] == pytest.approx(ref, rel=1e-12)
    n = res["injected"]
    print(f"dt/tau = {p['dt_over_relaxation_time']:.4f}, kappa = {p['U'] * p['relaxation_time'] / R:.4f}, "
          f"tan(phi_c) = eta gives sin {p['fibre_friction'] / math.hypot(1, p['fibre_friction']):.5f}")
    check("captured fraction, glide-stop band", ref, res["capture_fraction"], 3 * references.binomial_stderr(ref, n))
    y = released_y(out)
    caught = caught_ids(res)
    inside = max(abs(y[i]) for i in caught) / R
    outside = min(abs(yi) for i, yi in y.items() if i not in caught) / R
    check("caught centres beyond the first passing one (sharp cut)", 0, int(inside > outside), 0)
    print(f"cut between |y|/(a + r_p) = {inside:.5f} (caught) and {outside:.5f} (passing)")
    check("sin(phi_c): cut between caught and passing centres", sine, 0.5 * (inside + outside),
          0.6 * p["dt_over_relaxation_time"], rel=True)
    check_conserved(res, check, "fibre")


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("model", ["capture", "fibre"])
def test_dense_stream_agglomerates(tmp_path, check, model):
    """A dense stream is caught by the particles already caught much more than a dilute one. With
    capture on touch it is caught mostly by particles (measured 0.91 against 0.26); with the fibre
    model in oil (friction 0.3, no adhesion) particles only stick where friction holds them on a
    deposit, and far fewer are caught (measured 0.43 against 0.07)."""
    dense = run_case("agglomeration", tmp_path / "dense", f"fibre_model={model}")
    dilute = run_case("agglomeration", tmp_path / "dilute", "n_particles=100", f"fibre_model={model}")
    for label, res in (("dense", dense), ("dilute", dilute)):
        check_conserved(res, check, f"{model} {label}")
        dep = res["deposit"]
        print(f"{model} {label}: dose {res['parameters']['areal_dose']:.3g}, injected {res['injected']}, captured "
              f"{res['captured']} (fibre {res['on_fibre']}, particles {res['agglomerated']}), "
              f"agglomerates {dep['agglomerates']}, largest {dep['largest_agglomerate']}, height "
              f"{dep['deposit_height_dp']:.3g} d_p; after the flow ramp to {res['final']['U']:.3g} m/s: "
              f"on the fibre {res['final']['touching_fibre']} of {dep['touching_fibre']}, floating "
              f"{res['final']['floating_particles']}, blown off {res['blown_off']}, first release at "
              f"{res['first_blow_off_velocity']} m/s "
              f"(F_stick balance at 90 deg {res['reference_blow_off_velocity_90deg']:.3g})")
    f1, n1 = dense["agglomerated_fraction"], dense["captured"]
    f0, n0 = dilute["agglomerated_fraction"], dilute["captured"]
    # binomial errors of both fractions (the dilute one at least that of one particle in n0)
    sigma = math.sqrt(f1 * (1 - f1) / n1 + max(f0 * (1 - f0), 1.0 / n0) / n0)
    at_least(check, f"{model}: dense minus dilute fraction captured by particles", f1 - f0, 3 * sigma)
    if model == "capture":
        at_least(check, "dense stream: fraction captured by particles", f1, 0.5)
        at_least(check, "dense stream: particles in the largest agglomerate",
                 dense["deposit"]["largest_agglomerate"], 20)
        at_least(check, "dense stream: deposit height [d_p]", dense["deposit"]["deposit_height_dp"], 3.0)
    # no deposit alone on the fibre outlives its balance: where friction cannot hold it
    # (tan(phi) > eta) and the drag beats F_stick, the model must have released it
    check(f"{model} dense: lone deposits on the fibre above their F_stick balance", 0, dense["free_above_balance"], 0)


@pytest.mark.e2e
@pytest.mark.mpi
def test_two_ranks_give_the_same_deposit(tmp_path, check):
    """The dense stream with the fibre model on 2 ranks cut at y = 0 (the deck's `processors 1 * 1`):
    the cut runs along the stagnation line, so the deposit's contact sets straddle it and the
    ghosts' states must be current before the forces. Every output equals 1 rank's to the bit
    (the solver's counts too: a set shared by both ranks is counted once). Sending the ghost states
    only after the forces gave 82 captured and 14 blown off against 76 and 46."""
    one = run_case("agglomeration", tmp_path / "np1")
    two = run_case("agglomeration", tmp_path / "np2", np=2)
    for key in ("captured", "agglomerated", "blown_off", "blow_offs", "contact_sets"):
        check(f"2 ranks against 1: {key}", one[key], two[key], 0)
    assert_same_results(one, two, tmp_path / "np1", tmp_path / "np2", ignore=("np",))
    check_conserved(two, check, "2 ranks")
    print(f"  wall time 1 rank {one['wall_time_s']:.2f} s, 2 ranks {two['wall_time_s']:.2f} s")


@pytest.mark.e2e
def test_periodic_sides_conserve(tmp_path, check):
    res = run_case("agglomeration", tmp_path / "run", "sides=periodic", "n_particles=500")
    check_conserved(res, check, "periodic sides")
    p = res["parameters"]
    assert res["reference_interception_fraction"] == pytest.approx(
        (0.5 * (p["fibre_diameter"] + p["particle_diameter"])) / (0.5 * p["width"]), rel=1e-12)


@pytest.mark.e2e
@pytest.mark.validate
@pytest.mark.parametrize("model", [pytest.param("capture", marks=pytest.mark.long), "fibre"])
def test_hard_case_ten_thousand_particles(tmp_path, check, model):
    """1e4 particles at elasticity 0.5: every value finite, speeds bounded, nothing lost, the held
    ones at rest. The fibre model in the default run; capture on touch (the one agglomerate of
    6572) with -m long, to keep the default run under 30 minutes."""
    t0 = time.perf_counter()
    res = run_case("agglomeration", tmp_path / "run", "n_particles=10000", "elasticity=0.5", f"fibre_model={model}")
    wall = time.perf_counter() - t0
    E = res["parameters"]["elasticity"]
    print(f"1e4 particles, {model}: wall time {wall:.1f} s "
          f"(scene {res['wall_time_s']:.1f} s, {res['dem_steps']} steps), "
          f"captured {res['captured']} ({res['agglomerated']} by particles), largest agglomerate "
          f"{res['deposit']['largest_agglomerate']}, height {res['deposit']['deposit_height_dp']:.3g} d_p")
    check("1e4: non-finite positions, velocities or step sums", 0, res["non_finite_values"], 0)
    check_conserved(res, check, "1e4")
    # a particle of the stream moves at most at U (drag); one collision of two such particles
    # (momentum conserved, restitution E) changes a velocity by at most (1 + E) |w_n|/2 <= (1 + E) U
    at_most(check, "1e4: largest speed over the flow of its stage", res["max_speed_over_flow"], 2 + E)
    held = [r for r in read_dump(max(Path(res["dumps"]).glob("stage.*.dump"),
                                     key=lambda p: int(p.name.split(".")[1]))) if r["f_filtrationState"] == 2]
    check("1e4: largest speed of an immobilised particle at the end [m/s]", 0.0,
          max(math.sqrt(r["vx"] ** 2 + r["vy"] ** 2 + r["vz"] ** 2) for r in held), 0.0)
    # jammed particles pressing on the deposit converge slowly (projected Gauss-Seidel, at most 100 sweeps):
    # reported, the stability checks above are what must hold
    print(f"1e4, {model}: contact sets {res['contact_sets']}, not converged in 100 sweeps "
          f"{res['contact_sets_unconverged']} ({res['contact_sets_unconverged'] / res['contact_sets']:.1%})")
    if model == "capture":
        at_least(check, "1e4: fraction captured by particles", res["agglomerated_fraction"], 0.9)


@pytest.mark.unit
@pytest.mark.parametrize("setting, key", [("elasticity=1.5", "elasticity"),
                                          ("particle_diameter=-1e-6", "particle_diameter"),
                                          ("particle_diameter=0", "particle_diameter"),
                                          ("fibre_model=glue", "fibre_model"),
                                          ("fibre_friction=-0.1", "fibre_friction"),
                                          ("sticking_force=-1e-9", "sticking_force"),
                                          ("adhesion_force=-1e-9", "adhesion_force"),
                                          ("drag_law=magic", "drag_law"),
                                          ("gravity=0,1", "gravity")])
def test_bad_input_is_refused_by_name(tmp_path, setting, key):
    out = tmp_path / "run"
    res = run_launcher("run", "agglomeration", "--out", out, "--set", setting)
    assert res.returncode == 2, res.stderr
    assert key in res.stderr, res.stderr
    assert not (out / "results.json").exists()
