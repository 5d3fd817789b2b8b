"""Fluid force on particles (fix filtration/drag): exact stiff-drag integration, terminal
velocities of each drag law at its own fixed point and at the paperSwitch jump, law selection."""
import math
import re

import pytest

from conftest import deck_header, run_deck
from filtration_tools import references

MU, RHO_F, RHO_P, D = 0.05, 850.0, 2500.0, 1.0e-5
TAU = RHO_P * D * D / (18 * MU)                      # Stokes relaxation time, 2.8e-6 s here

DECK = deck_header(ntypes=1, boundary="p p p", half_size=1.0) + """pair_style none
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {d} density {rho_p}
velocity all set 0 0 0 units box
{gravity}
fix drag all filtration/drag law {law} mu {mu} rho_f {rho_f} flow uniform {U} 0 0 {buoyancy}
fix integrate all nve/sphere
timestep {dt}
variable vx equal vx[1]
variable vy equal vy[1]
thermo_style custom step v_vx v_vy
thermo {every}
run {steps}
"""


def deck(dt, steps, law="stokes", U=0.01, g=0.0, every=1, rho_f=RHO_F, d=D):
    gravity = f"fix grav all gravity {g} vector 0 -1 0" if g else ""
    buoyancy = f"buoyancy 0 {-g} 0" if g else ""
    return DECK.format(d=d, rho_p=RHO_P, gravity=gravity, law=law, mu=MU, rho_f=rho_f, U=U,
                       buoyancy=buoyancy, dt=dt, steps=steps, every=every)


def thermo_rows(out):
    return [tuple(map(float, m.groups())) for m in re.finditer(r"^\s*(\d+)\s+(\S+)\s+(\S+)\s*$", out, re.M)]


@pytest.mark.validate
@pytest.mark.parametrize("ratio", [0.01, 0.1, 1.0, 10.0, 1000.0])
def test_stokes_relaxation(tmp_path, check, ratio):
    """From rest in uniform flow: u(t) = U (1 - exp(-t/tau)) within 0.1 % at every step, any dt/tau."""
    U, dt = 0.01, ratio * TAU
    steps = max(int(5.0 / ratio), 5)
    rc, out, _ = run_deck(tmp_path, deck(dt, steps, U=U))
    assert rc == 0, out
    rows = [r for r in thermo_rows(out) if r[0] > 0]
    worst = max(abs(vx - U * (1 - math.exp(-step * dt / TAU))) / (U * (1 - math.exp(-step * dt / TAU)))
                for step, vx, _ in rows)
    check(f"max relative error of u(t), dt/tau={ratio:g} ({len(rows)} steps)", 0.0, worst, 1e-3)
    assert all(math.isfinite(vx) and abs(vx) <= U * (1 + 1e-12) for _, vx, _ in rows), "overshoot"


@pytest.mark.validate
@pytest.mark.parametrize("ratio", [0.1, 1000.0])
def test_stokes_terminal_velocity(tmp_path, check, ratio):
    """Settling with gravity and buoyancy: V_t = g tau (rho_p - rho_f)/rho_p."""
    g, dt = 9.81, ratio * TAU
    steps = max(int(40.0 / ratio), 20)
    rc, out, _ = run_deck(tmp_path, deck(dt, steps, U=0.0, g=g, every=steps))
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
    reference drag law of references.py), reached for a time step far above the relaxation time."""
    d = 1e-3                                         # a large particle in oil reaches these Re
    g, vt = fixed_point_gravity(PHI[law], Re, d)
    tau = RHO_P * d * d / (18 * MU * PHI[law](Re))
    rc, out, _ = run_deck(tmp_path, deck(5 * tau, 400, law=law, U=0.0, g=g, every=400, d=d))
    assert rc == 0, out
    check(f"{law} terminal velocity at Re={Re:g} [m/s]", -vt, thermo_rows(out)[-1][2], 1e-6, rel=True)


@pytest.mark.validate
@pytest.mark.parametrize("ratio", [0.3, 1.0, 3.0, 100.0])
def test_settling_holds_at_the_drag_jump(tmp_path, check, ratio):
    """paperSwitch jumps upwards at Re 4 (phi 1 -> 1.49). Gravity whose Stokes terminal Re is 5
    lies between the drags just below and just above the jump: no speed balances it, and the
    particle must hold at Re 4 (Filippov). Without that the two laws alternated step by step:
    Re 4.25 at dt/tau 1, 4.64 at 3 and the Stokes 5.00 at 100 (positions). Checked on the velocity
    at the end and on the displacement over the last steps, within 1e-6 of Re 4."""
    d = 1e-3
    g, _ = fixed_point_gravity(lambda Re: 1.0, 5.0, d)
    tau = RHO_P * d * d / (18 * MU)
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
    check(f"terminal Re at the Re 4 jump (velocity), dt/tau={ratio:g}", 4.0, -rows[-1][2] * to_re, 4e-6)
    w_s = 4.0 * MU / (RHO_F * d)
    window = max(1, min(len(rows) // 2, int(0.5 / (w_s * dt))))   # less than half the periodic box
    k = len(rows) - 1 - window
    speed = -(rows[-1][3] - rows[k][3]) / ((rows[-1][0] - rows[k][0]) * dt)
    check(f"terminal Re at the Re 4 jump (displacement), dt/tau={ratio:g}", 4.0, speed * to_re, 4e-6)


@pytest.mark.unit
def test_unknown_law_lists_valid_ones(tmp_path):
    rc, out, _ = run_deck(tmp_path, deck(1e-6, 1, law="magic"))
    assert rc == 1 and "magic" in out and "turtonLevenspiel" in out and "stokes" in out, out[-600:]


@pytest.mark.unit
def test_drag_before_state_fix_is_enforced(tmp_path):
    text = deck(1e-6, 1).replace("fix drag all", "fix state all filtration/state\nfix drag all")
    rc, out, _ = run_deck(tmp_path, text)
    assert rc == 1 and "before fix filtration/state" in out, out[-600:]
