"""Fluid force on particles (fix filtration/drag): exact stiff-drag integration, terminal
velocities of each drag law at its own fixed point and at the paperSwitch jump, law selection."""
import math
import re

import pytest
from conftest import deck_header, run_deck

from filtration_tools import references

MU, RHO_F, RHO_P, D = 0.05, 850.0, 2500.0, 1.0e-5
TAU = RHO_P * D * D / (18 * MU)                      # Stokes relaxation time, 2.8e-6 s here

BOX = 2.0                                            # periodic cube of side 2 m
DECK = deck_header(ntypes=1, boundary="p p p", half_size=0.5 * BOX) + """pair_style none
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {d} density {rho_p}
velocity all set 0 0 0 units box
{gravity}
fix drag all filtration/drag law {law} mu {mu} rho_f {rho_f} flow uniform {U} 0 0 {buoyancy} {integrator}
timestep {dt}
variable vx equal vx[1]
variable vy equal vy[1]
thermo_style custom step v_vx v_vy
thermo {every}
run {steps}
"""


# the two ways of integrating: the drag fix's own pass (integrate yes), or nve/sphere beside it
INTEGRATORS = {"drag": "integrate yes", "nveSphere": "\nfix integrate all nve/sphere"}


def deck(dt, steps, law="stokes", U=0.01, g=0.0, every=1, rho_f=RHO_F, d=D, integrator="nveSphere"):
    gravity = f"fix grav all gravity {g} vector 0 -1 0" if g else ""
    buoyancy = f"buoyancy 0 {-g} 0" if g else ""
    return DECK.format(d=d, rho_p=RHO_P, gravity=gravity, law=law, mu=MU, rho_f=rho_f, U=U,
                       buoyancy=buoyancy, dt=dt, steps=steps, every=every, integrator=INTEGRATORS[integrator])


def thermo_rows(out):
    return [tuple(map(float, m.groups())) for m in re.finditer(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s*$", out, re.M)]


@pytest.mark.validate
@pytest.mark.parametrize("integrator", sorted(INTEGRATORS))
@pytest.mark.parametrize("ratio", [0.01, 0.1, 1.0, 10.0, 1000.0])
def test_stokes_relaxation(tmp_path, check, ratio, integrator):
    """From rest in uniform flow: u(t) = U (1 - exp(-t/tau)) within 0.1 % at every step, any dt/tau,
    integrated by the drag fix itself or by nve/sphere."""
    U, dt = 0.01, ratio * TAU
    steps = max(int(5.0 / ratio), 5)
    rc, out, _ = run_deck(tmp_path, deck(dt, steps, U=U, integrator=integrator))
    assert rc == 0, out
    rows = [r for r in thermo_rows(out) if r[0] > 0]
    worst = max(abs(vx - U * (1 - math.exp(-step * dt / TAU))) / (U * (1 - math.exp(-step * dt / TAU)))
                for step, vx, _ in rows)
    check(f"max relative error of u(t), dt/tau={ratio:g} ({len(rows)} steps)", 0.0, worst, 1e-3)
    assert all(math.isfinite(vx) and abs(vx) <= U * (1 + 1e-12) for _, vx, _ in rows), "overshoot"


@pytest.mark.validate
@pytest.mark.parametrize("integrator", sorted(INTEGRATORS))
@pytest.mark.parametrize("ratio", [0.1, 1000.0])
def test_stokes_terminal_velocity(tmp_path, check, ratio, integrator):
    """Settling with gravity and buoyancy: V_t = g tau (rho_p - rho_f)/rho_p."""
    g, dt = 9.81, ratio * TAU
    steps = max(int(40.0 / ratio), 20)
    rc, out, _ = run_deck(tmp_path, deck(dt, steps, U=0.0, g=g, every=steps, integrator=integrator))
    assert rc == 0, out
    vy = thermo_rows(out)[-1][2]
    check(f"Stokes terminal velocity, dt/tau={ratio:g} [m/s]", -g * TAU * (RHO_P - RHO_F) / RHO_P, vy, 1e-6,
          rel=True)


def fixed_point_gravity(law_phi, Re, d):
    """Gravity making Re the terminal Reynolds number: (m - rho_f V) g = 3 pi mu d phi(Re) V_t."""
    vt = Re * MU / (RHO_F * d)
    volume = math.pi / 6 * d**3
    return 3 * math.pi * MU * d * law_phi(Re) * vt / ((RHO_P - RHO_F) * volume), vt


PHI = {law: (lambda Re, law=law: references.drag_correction(law, Re)) for law in ("abraham", "turtonLevenspiel")}


@pytest.mark.validate
@pytest.mark.parametrize("law", sorted(PHI))
@pytest.mark.parametrize("Re", [10.0, 100.0, 1000.0])
def test_terminal_velocity_at_law_fixed_point(tmp_path, check, law, Re):
    """Settling at Re 10-1000: the terminal velocity is the law's own fixed point (the
    reference drag law of references/), reached for a time step far above the relaxation time."""
    d = 1e-3                                         # a large particle in oil reaches these Re
    g, vt = fixed_point_gravity(PHI[law], Re, d)
    tau = RHO_P * d * d / (18 * MU * PHI[law](Re))
    rc, out, _ = run_deck(tmp_path, deck(5 * tau, 400, law=law, U=0.0, g=g, every=400, d=d))
    assert rc == 0, out
    check(f"{law} terminal velocity at Re={Re:g} [m/s]", -vt, thermo_rows(out)[-1][2], 1e-6, rel=True)


# Each empirical law against the standard drag curve (references.standard_drag_coefficient, Clift,
# Grace & Weber 1978) over the Re range it was published for: (lowest, highest) deviation
# C_D(law)/C_D(curve) - 1 of the published formula over that range on a grid of 400 Re (where:
# stokes -1.74 % at Re 0.1, i.e. Oseen's 3 Re/16; schillerNaumann -4.6 % at Re 20, +5.3 % at 258;
# abraham -4.5 % at 5000, +8.9 % at 1.2; turtonLevenspiel -7.0 % at 1.5e5, +4.6 % at 257),
# rounded outwards to 0.5 %. These bands are the fits' own scatter about the curve, not a
# numerical tolerance: the settling below measures the C++ law through fix filtration/drag to
# 1e-6, so a law that leaves its band has changed (a 10 % error at low Re leaves every band).
# paperPrinted (-27 % at 1.4e5, +10 % at 0.8) is not a fit of this curve and is left out.
STANDARD_CURVE_BANDS = {"stokes": ((0.01, 0.1), (-0.02, 0.0)),
                        "schillerNaumann": ((0.1, 1.0, 10.0, 100.0, 500.0), (-0.05, 0.055)),
                        "abraham": ((0.1, 1.0, 10.0, 100.0, 1000.0, 4000.0), (-0.045, 0.09)),
                        "turtonLevenspiel": ((0.1, 1.0, 10.0, 100.0, 1000.0, 1e4, 1e5), (-0.075, 0.05))}


@pytest.mark.validate
@pytest.mark.parametrize("law", sorted(STANDARD_CURVE_BANDS))
def test_drag_law_follows_the_standard_drag_curve(tmp_path, check, law):
    """Settling at a gravity chosen from the standard curve for each Re: the terminal speed w
    gives the law's C_D = 4 (rho_p - rho_f) g d / (3 rho_f w^2) at Re = rho_f w d / mu, which must
    lie in the law's band about the curve at that Re (the C++ law of coupling/core/drag_laws.h,
    not the Python mirror)."""
    d = 1e-3
    points, (low, high) = STANDARD_CURVE_BANDS[law]
    for target in points:
        vt = target * MU / (RHO_F * d)
        cd = references.standard_drag_coefficient(target)
        g = 3 * RHO_F * vt * vt * cd / (4 * (RHO_P - RHO_F) * d)
        tau = RHO_P * d * d / (18 * MU * cd * target / 24)
        text = deck(5 * tau, 400, law=law, U=0.0, g=g, every=400, d=d).replace(
            "thermo {every}".format(every=400), "thermo 400\nthermo_modify format float %.15g")
        rc, out, _ = run_deck(tmp_path / f"Re{target:g}", text)
        assert rc == 0, out[-2000:]
        w = -thermo_rows(out)[-1][2]
        Re = RHO_F * w * d / MU
        measured = 4 * (RHO_P - RHO_F) * g * d / (3 * RHO_F * w * w)
        deviation = measured / references.standard_drag_coefficient(Re) - 1
        check(f"{law}: C_D / standard curve - 1 at Re {Re:.4g}, band [{low:+.3f}, {high:+.3f}]",
              0.5 * (low + high), deviation, 0.5 * (high - low))


def jump_gravity(jump, d):
    """Gravity whose force lies between the drags just below and just above the jump at Re `jump`:
    at Re 4 the force of Stokes' terminal Re 5 (phi 1 below, 1.49 above); at Re 6000 the geometric
    mean of Abraham's and Turton-Levenspiel's drags there (phi 90.6 below, 10 % more above)."""
    if jump == 4.0:
        return fixed_point_gravity(lambda Re: 1.0, 5.0, d)[0]
    mean = math.sqrt(references.drag_correction("abraham", jump) * references.drag_correction("turtonLevenspiel", jump))
    return fixed_point_gravity(lambda Re: mean, jump, d)[0]


@pytest.mark.validate
@pytest.mark.parametrize("ratio", [0.3, 1.0, 3.0, 100.0])
@pytest.mark.parametrize("jump, d", [(4.0, 1e-3), (6000.0, 1e-4)])
def test_settling_holds_at_the_drag_jump(tmp_path, check, ratio, jump, d):
    """paperSwitch jumps upwards at Re 4 (phi 1 -> 1.49) and at Re 6000 (Abraham -> Turton-
    Levenspiel, +10 %). Gravity between the drags just below and just above a jump: no speed
    balances it, and the particle must hold at the jump (Filippov). Without that the two laws
    alternated step by step: at Re 4, Re 4.25 at dt/tau 1, 4.64 at 3 and the Stokes 5.00 at 100
    (positions). Checked on the velocity at the end and on the displacement over the last steps,
    within 1e-6 of the jump's Re (tau: the relaxation time just below the jump; d 0.1 mm at Re
    6000 so that a step moves less than the periodic box)."""
    g = jump_gravity(jump, d)
    tau = RHO_P * d * d / (18 * MU * references.drag_correction("paperSwitch", jump * (1 - 1e-9)))
    dt, steps = ratio * tau, max(400, int(60 / ratio))
    text = deck(dt, steps, law="paperSwitch", U=0.0, g=g, every=1, d=d)
    text = text.replace("variable vy equal vy[1]", "variable vy equal vy[1]\nvariable py equal y[1]")
    text = text.replace("thermo_style custom step v_vx v_vy",
                        "thermo_style custom step v_vx v_vy v_py\nthermo_modify format float %.15g")
    rc, out, _ = run_deck(tmp_path, text)
    assert rc == 0, out
    rows = [tuple(map(float, m.groups())) for m in
            re.finditer(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", out, re.M)]
    to_re = RHO_F * d / MU
    check(f"terminal Re at the Re {jump:g} jump (velocity), dt/tau={ratio:g}", jump, -rows[-1][2] * to_re,
          1e-6 * jump)
    w_s = jump * MU / (RHO_F * d)
    window = max(1, min(len(rows) // 2, int(0.5 / (w_s * dt))))   # less than half the periodic box
    k = len(rows) - 1 - window
    shift = rows[-1][3] - rows[k][3]
    shift -= BOX * round(shift / BOX)                                # the particle may wrap round the box
    speed = -shift / ((rows[-1][0] - rows[k][0]) * dt)
    check(f"terminal Re at the Re {jump:g} jump (displacement), dt/tau={ratio:g}", jump, speed * to_re, 1e-6 * jump)


@pytest.mark.unit
def test_unknown_law_lists_valid_ones(tmp_path):
    rc, out, _ = run_deck(tmp_path, deck(1e-6, 1, law="magic"))
    assert rc == 1 and "magic" in out and "turtonLevenspiel" in out and "stokes" in out, out[-600:]


@pytest.mark.unit
def test_drag_before_state_fix_is_enforced(tmp_path):
    text = deck(1e-6, 1).replace("fix drag all", "fix state all filtration/state\nfix drag all")
    rc, out, _ = run_deck(tmp_path, text)
    assert rc == 1 and "before fix filtration/state" in out, out[-600:]


@pytest.mark.unit
def test_integrate_yes_refuses_a_second_integrator(tmp_path):
    """integrate yes with nve/sphere on the same particles would integrate them twice: refused by name."""
    text = deck(1e-6, 1, integrator="drag").replace("fix drag all", "fix twice all nve/sphere\nfix drag all")
    rc, out, _ = run_deck(tmp_path, text)
    assert rc == 1 and "fix twice (nve/sphere)" in out and "integrate yes" in out, out[-600:]


# One particle settling in oil onto the fibre model's plane (glide with friction, then sticking):
# the drag fix integrating (integrate yes) against nve/sphere integrating.
GLIDE_DECK = deck_header() + """fix m1 all property/global elasticity peratomtypepair 2 0.5 0.5 0.5 0.5
fix m2 all property/global fibreFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix m3 all property/global stickingForce peratomtypepair 2 0 1e-9 1e-9 1e-9
fix m4 all property/global adhesionForce peratomtypepair 2 0 0 0 0
fix drag all filtration/drag law stokes mu 0.05 rho_f 850 flow uniform {U} 0 0 buoyancy 0 -9.81 0 {integrate}
fix state all filtration/state
fix wall all wall/gran model impulse tangential off cohesion fibre primitive type 2 yplane 0.0
fix grav all gravity 9.81 vector 0 -1 0
create_atoms 1 single 0 5.1e-6 0 units box
set atom 1 diameter 1e-5 density 2500
velocity all set 0 0 0 units box
pair_style none
{nve}
timestep 1e-4
variable vx equal vx[1]
variable px equal x[1]
variable py equal y[1]
thermo_style custom step v_vx v_px v_py f_state[2] f_state[3]
thermo_modify format float %.17g
thermo 100
run 3000
"""


@pytest.mark.validate
@pytest.mark.parametrize("U", [2e-3, 2e-7])
def test_integrate_yes_moves_particles_as_nve_sphere(tmp_path, check, U):
    """The fused integration is nve/sphere's velocity Verlet with the same drag kicks: a particle
    settling 0.1 um onto the plane, then gliding (flow U 2 mm/s: drag 9e-9 N over the friction
    eta N = 2.5e-12 N, still gliding at the end 60 diameters on) or immobilised at touch (U 0.2 um/s:
    drag 9e-13 N, held by friction, Eq. 18) follows the same path to round-off
    (1e-12 of the distance travelled) with the same glide and immobilisation counts."""
    rows = {}
    for name, integrate, nve in (("drag", "integrate yes", ""), ("nveSphere", "", "fix integrate all nve/sphere")):
        rc, out, _ = run_deck(tmp_path / name, GLIDE_DECK.format(U=U, integrate=integrate, nve=nve))
        assert rc == 0, out[-2000:]
        rows[name] = [tuple(map(float, m.groups())) for m in
                      re.finditer(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)\s*$", out, re.M)]
    a, b = rows["drag"], rows["nveSphere"]
    assert len(a) == len(b) == 31, (len(a), len(b))
    travelled = max(abs(r[2]) for r in b) + 1e-6             # along the plane, and the settling
    worst = max(abs(p[2] - q[2]) + abs(p[3] - q[3]) for p, q in zip(a, b))
    check(f"path difference / distance travelled, U {U:g}", 0.0, worst / travelled, 1e-12)
    assert [p[4:] for p in a] == [q[4:] for q in b], "glide and immobilisation counts differ"
    gliding, held = b[-1][4:]
    assert (gliding, held) == ((0.0, 1.0) if U < 1e-6 else (1.0, 0.0)), b[-1]
    assert travelled > (0.0 if U < 1e-6 else 5e-4), travelled
