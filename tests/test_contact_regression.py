"""Regression references: forces of each contact model in fixed configurations.

Each configuration is a deck evaluated with `run 0` (the set-up force pass of LIGGGHTS' own
spring models) or one step (the plugin's impulse model: its forces are solved at the end of the
step, docs/contact_model.md); the numbers are compared with tests/reference/contact_forces.json
to 1e-12 relative, so any change of a model's force shows. Where an analytic value exists it is
checked as well. Regenerate after an
intended change with FILTRATION_UPDATE_REFERENCES=1 scripts/filtration test -k regression.
"""
import json
import math
import os
from pathlib import Path

import pytest
from conftest import deck_header, run_deck

REFERENCE = Path(__file__).parent / "reference" / "contact_forces.json"
RHO, D, DT = 2500.0, 1.0e-5, 1.0e-6

BASE = deck_header(neighbor=2e-5) + """fix m1 all property/global elasticity peratomtypepair 2 0.5 0.5 0.5 0.5
fix m2 all property/global fibreFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix m3 all property/global stickingForce peratomtypepair 2 1e-9 1e-9 1e-9 1e-9
fix m3a all property/global adhesionForce peratomtypepair 2 0 0 0 0
fix m4 all property/global youngsModulus peratomtype 1e7 1e7
fix m5 all property/global poissonsRatio peratomtype 0.3 0.3
fix m6 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m7 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix m8 all property/global characteristicVelocity scalar 0.01
fix state all filtration/state
fix integrate all nve/sphere
timestep {dt}
{contact}
create_atoms 1 single 0 0 {z1} units box
set atom 1 diameter {d} density {rho}
velocity all set 0.002 0.001 -0.01 units box
{second}
run {steps}
variable fx equal fx[1]
variable fy equal fy[1]
variable fz equal fz[1]
variable vz equal vz[1]
"""
SECOND = """create_atoms 1 single 0 0 {z2} units box
set atom 2 diameter {d} density {rho}
group b id 2
velocity b set 0 0 0.004 units box"""
PAIR_Z = (0.0, -0.99e-5)      # overlapping pair, approaching along z
WALL_Z = 0.5 * D - 1.0e-7     # overlapping the plane z = 0 by 0.1 um

CONFIGS = {
    "impulse_pair": dict(contact="pair_style gran model impulse tangential off\npair_coeff * *", pair=True, steps=1),
    "impulse_wall": dict(contact="fix w all wall/gran model impulse tangential off primitive type 2 zplane 0.0",
                         steps=1),
    "hertz_pair": dict(contact="pair_style gran model hertz tangential history\npair_coeff * *", pair=True),
    "hooke_pair": dict(contact="pair_style gran model hooke tangential history\npair_coeff * *", pair=True),
    "hertz_wall_fibre": dict(contact="fix w all wall/gran model hertz tangential history cohesion fibre "
                                     "primitive type 2 zplane 0.0"),
    "impulse_wall_fibre": dict(contact="fix w all wall/gran model impulse tangential off cohesion fibre "
                                       "primitive type 2 zplane 0.0", steps=1),
}


def evaluate(tmp_path, name):
    c = CONFIGS[name]
    deck = BASE.format(dt=DT, d=D, rho=RHO, contact=c["contact"], steps=c.get("steps", 0),
                       z1=PAIR_Z[0] if c.get("pair") else WALL_Z,
                       second=SECOND.format(z2=PAIR_Z[1], d=D, rho=RHO) if c.get("pair") else "")
    rc, out, v = run_deck(tmp_path, deck, report=("fx", "fy", "fz", "vz"))
    assert rc == 0, out
    return v


@pytest.fixture(scope="module")
def stored():
    return json.loads(REFERENCE.read_text()) if REFERENCE.exists() else {}


@pytest.mark.unit
@pytest.mark.parametrize("name", sorted(CONFIGS))
def test_contact_force_regression(tmp_path, check, stored, name):
    values = evaluate(tmp_path, name)
    if os.environ.get("FILTRATION_UPDATE_REFERENCES"):
        data = json.loads(REFERENCE.read_text()) if REFERENCE.exists() else {}
        data[name] = values
        REFERENCE.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
        pytest.skip("reference updated")
    assert name in stored, f"no stored reference for {name}: regenerate (see module docstring)"
    for key, ref in stored[name].items():
        check(f"{name} {key}", ref, values[key], 1e-12 * max(abs(ref), 1e-30))


@pytest.mark.unit
def test_impulse_pair_force_is_eq20(tmp_path, check):
    """Force of the first step on an approaching overlapping pair: F = m_eff (1 + E) v_n / dt along
    the contact normal (Eq. 19-20), the normal where the step has moved the spheres."""
    v = evaluate(tmp_path, "impulse_pair")
    m = RHO * math.pi / 6 * D**3
    v1, v2 = (0.002, 0.001, -0.01), (0.0, 0.0, 0.004)
    x1 = [DT * c for c in v1]
    x2 = [0.0, 0.0, PAIR_Z[1]]
    x2 = [x + DT * c for x, c in zip(x2, v2)]
    sep = [a - b for a, b in zip(x1, x2)]
    n = [c / math.sqrt(sum(x * x for x in sep)) for c in sep]      # from 2 to 1
    vn = -sum((a - b) * c for a, b, c in zip(v1, v2, n))            # closing speed
    F = 0.5 * m * 1.5 * vn / DT
    for k, c in zip("xyz", n):
        check(f"impulse pair force f{k} [N]", F * c, v[f"f{k}"], 1e-12 * F)


# LIGGGHTS' spring models (its documentation of pair_style gran model hertz / hooke): for two
# equal materials Y* = Y / (2 (1 - nu^2)), G* = Y / (4 (2 - nu)(1 + nu)), 1/R* = 1/R1 + 1/R2,
# 1/m* = 1/m1 + 1/m2 (a wall: R* = R, m* = m), beta = ln e / sqrt(ln^2 e + pi^2).
#   hertz: k_n = 4/3 Y* sqrt(R* delta), gamma_n = -2 sqrt(5/6) beta sqrt(2 Y* sqrt(R* delta) m*)
#          (Hertz 1882; the damping of Tsuji, Tanaka & Ishida 1992), tangential gamma_t the same
#          with S_t = 8 G* sqrt(R* delta)
#   hooke: k_n = 16/15 sqrt(R*) Y* (15 m* V^2 / (16 sqrt(R*) Y*))^(1/5) (V: characteristicVelocity),
#          gamma_n = sqrt(4 m* k_n / (1 + (pi / ln e)^2))
# At run 0 the tangential spring has no history yet: only its damping acts.
SPRING = dict(Y=1e7, nu=0.3, e=0.5, V=0.01)


def spring_forces(model, pair, overlap, closing, sliding):
    """(normal, tangential) force magnitudes of the published spring-dashpot laws above."""
    Y, nu, e, V = SPRING["Y"], SPRING["nu"], SPRING["e"], SPRING["V"]
    m, R = RHO * math.pi / 6 * D**3, 0.5 * D
    ms, Rs = (0.5 * m, 0.5 * R) if pair else (m, R)
    Ys, Gs = Y / (2 * (1 - nu**2)), Y / (4 * (2 - nu) * (1 + nu))
    beta = math.log(e) / math.sqrt(math.log(e) ** 2 + math.pi**2)
    if model == "hertz":
        root = math.sqrt(Rs * overlap)
        kn, gn = 4 / 3 * Ys * root, -2 * math.sqrt(5 / 6) * beta * math.sqrt(2 * Ys * root * ms)
        gt = -2 * math.sqrt(5 / 6) * beta * math.sqrt(8 * Gs * root * ms)
        return kn * overlap + gn * closing, gt * sliding
    kn = 16 / 15 * math.sqrt(Rs) * Ys * (15 * ms * V * V / (16 * math.sqrt(Rs) * Ys)) ** 0.2
    return kn * overlap + math.sqrt(4 * ms * kn / (1 + (math.pi / math.log(e)) ** 2)) * closing, None


@pytest.mark.unit
@pytest.mark.parametrize("name, model, pair", [("hertz_pair", "hertz", True), ("hooke_pair", "hooke", True),
                                               ("hertz_wall_fibre", "hertz", False)])
def test_spring_models_follow_their_published_laws(tmp_path, check, name, model, pair):
    """The physical check beside the regression values of LIGGGHTS' spring models: the normal force
    (z) from the overlap (0.1 um) and closing speed (pair 0.014 m/s, wall 0.01 m/s), and for hertz
    the tangential damping of the sliding speed (x, 0.002 m/s), to round-off (1e-12)."""
    v = evaluate(tmp_path, name)
    overlap = D - (PAIR_Z[0] - PAIR_Z[1]) if pair else 0.5 * D - WALL_Z
    closing = 0.014 if pair else 0.01
    normal, tangential = spring_forces(model, pair, overlap, closing, 0.002)
    check(f"{name}: normal force f_z against the {model} law [N]", normal, v["fz"], 1e-12 * normal)
    if tangential is not None:
        check(f"{name}: tangential damping f_x against the {model} law [N]", -tangential, v["fx"],
              1e-12 * abs(tangential))
