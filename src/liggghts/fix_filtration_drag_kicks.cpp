// fix filtration/drag: the half kicks (the exact drag relaxation of each half step, its Stokes
// fast path) and the impulse balance that spares a drag-only particle the impulse sums
// (docs/coupling.md). The fix's set-up, options and per-particle queries: fix_filtration_drag.cpp.
#include "fix_filtration_drag.h"
#include "fix_filtration_state.h"
#include "particle_state.h"

#include <algorithm>
#include <cmath>
#include "atom.h"
#include "domain.h"
#include "fix_property_atom.h"
#include "force.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;

// nve/sphere's rotation factor dt/2 ftm2v / (I / (m r^2)), I = 0.4 m r^2 (0.5 for discs)
double FixFiltrationDrag::rotationFactor(double dt) const
{ return 0.5 * dt * force->ftm2v / (domain->dimension == 2 ? 0.5 : 0.4); }

namespace {
// nve/sphere's rotation kick, omega += dt/2 T / I (dtirot = dt/2 / I); a torque-free particle (the
// plugin's models exert none) leaves omega untouched, so its array is not streamed for nothing
inline void kickRotation(double *omega, const double *T, double dtirot)
{
  if (T[0] == 0.0 && T[1] == 0.0 && T[2] == 0.0) return;
  for (int k = 0; k < 3; ++k) omega[k] += dtirot * T[k];
}
}  // namespace

// One half kick h = dt/2. The per-particle properties are read through their contiguous storage
// (property/atom arrays are one block) and everything of a particle is done in one visit: this
// loop is most of a drag-only DEM step (on the Stokes path one division, 1/beta, and no square
// root or call per particle). Integrates: the velocity is set (and with Initial the position moved, x += dt v),
// omega kicked by the torque as nve/sphere does; else the drag goes into f for nve/sphere, and
// the next step's first half kick subtracts it (Initial) to recover the other forces.
template <bool Integrates, bool Initial> void FixFiltrationDrag::halfStep()
{
  if (!Integrates) growDrag();
  const double dt = update->dt, h = 0.5 * dt, inv_h = 1.0 / h;
  // the impulse balance (header): entered at a run's first half kick, on every rank alike
  const bool balance = Integrates && balanced() && !generalKernel;
  const bool entering = balance && !inBalance;
  if (entering) {
    inBalance = true;
    balanceTime = 0.0;
  } else if (balance && !Initial && neighbor->ago == 0) {
    adoptNewParticles();  // particles are inserted only on steps that re-neighbour
  }
  if (balance) balanceTime += h;  // the time after this half kick, counted on every rank
  // the run's last half kick turns the balance back into the impulse (post_run: a run cut short)
  const bool leaving = balance && !Initial && update->ntimestep == update->laststep;
  const int nlocal = atom->nlocal;
  if (nlocal == 0) {
    maxRe = 0.0;
    inBalance = inBalance && !leaving;
    if (leaving) fold = nullptr;
    return;
  }
  if (Integrates && coupled && !generalKernel && !reynoldsDependent && law != Filtration::DragLaw::none &&
      jumps.empty() && groupbit == 1 && !(state && (!contacts || contacts->heldOnRank() > 0))) {
    if (entering)
      stokesHalfStep<Initial, BalanceStep::enter>();
    else if (leaving && fold)
      stokesHalfStep<Initial, BalanceStep::fold>();
    else if (leaving)
      stokesHalfStep<Initial, BalanceStep::leave>();
    else
      stokesHalfStep<Initial, BalanceStep::keep>();
    inBalance = inBalance && !leaving;
    if (leaving) fold = nullptr;
    return;
  }
  // the per-atom arrays as their contiguous blocks, not aliasing each other
  double *__restrict v = atom->v[0];
  double *__restrict f = atom->f[0];
  double *__restrict x = Integrates ? atom->x[0] : NULL;
  double *__restrict omega = Integrates ? atom->omega[0] : NULL;
  const double *__restrict torque = Integrates ? atom->torque[0] : NULL;
  double *__restrict drag_of = Integrates ? NULL : drag[0];
  const double *__restrict radius = atom->radius;
  const double *__restrict rmass = atom->rmass;
  const int *__restrict mask = atom->mask;
  double *__restrict J = fluidImpulse ? fluidImpulse->array_atom[0] : NULL;
  const double *__restrict Fp = coupled ? fluidForce->array_atom[0] : NULL;
  const double *__restrict U = coupled ? fluidVelocity->array_atom[0] : NULL;
  // immobilised particles are looked up only where the state fix holds some on this rank
  const double *__restrict state_atom = state && (!contacts || contacts->heldOnRank() > 0) ? state->vector_atom : NULL;
  const bool everyAtom = groupbit == 1;  // group all: no mask test
  const double dtfrot = rotationFactor(dt);
  double max_wd2 = 0.0;  // the largest (|u_f - v| d)^2: Re = rho_f/mu sqrt of it
  for (int i = 0; i < nlocal; ++i) {
    if (!everyAtom && !(mask[i] & groupbit)) continue;
    const double m = rmass[i], d = 2.0 * radius[i];
    double *vi = v + 3 * i, *fi = f + 3 * i;
    double uf[3], Fextra[3], Fall[3], rel[3];
    const double d3 = d * d * d;
    for (int k = 0; k < 3; ++k) {
      uf[k] = flowScale * (U ? U[3 * i + k] : u_uniform[k]);
      // forces this fix adds besides drag: the coupling layer's fluid force, buoyancy
      Fextra[k] = (Fp ? Fp[3 * i + k] : 0.0) + buoyancyPerD3[k] * d3;
      const double Fo = fi[k] - (!Integrates && Initial ? drag_of[3 * i + k] : 0.0);  // other forces of the step
      Fall[k] = Fo + Fextra[k];
      rel[k] = uf[k] - vi[k];
    }
    const double wd2 = (rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]) * d * d;
    max_wd2 = std::max(max_wd2, wd2);
    const double beta = betaOf(d, wd2);
    const bool held = state_atom && state_atom[i] == Filtration::IMMOBILISED;
    double Fdrag[3] = {0.0, 0.0, 0.0}, vnew[3] = {vi[0], vi[1], vi[2]};
    if (held) {
      // held in place: the fluid force is the steady drag (the exponential update is for a
      // particle free to relax; held, it would be limited to m u/h and underrate blow-off)
      for (int k = 0; k < 3; ++k) Fdrag[k] = beta * rel[k];
    } else if (beta > 0.0) {
      // v goes to Ue + (v - Ue) exp(-h/tau) in the coming half kick, with the other forces; the
      // drag is what the kick needs besides them, m (v_new - v)/h - F_other
      const Filtration::StepRelaxation step = Filtration::relaxStep(vi, uf, Fall, m, beta, h);
      for (int k = 0; k < 3; ++k) vnew[k] = step.v[k];
      if (!jumps.empty()) {
        const double inv_m = 1.0 / m;
        const double a_other[3] = {Fall[0] * inv_m, Fall[1] * inv_m, Fall[2] * inv_m};
        holdAtDragJump(d, m, uf, a_other, rel, vnew);
      }
      const double m_h = m * inv_h;
      for (int k = 0; k < 3; ++k) Fdrag[k] = m_h * (vnew[k] - vi[k]) - Fall[k];
    } else if (Integrates) {
      const double h_m = h / m;  // no drag: nve/sphere's kick by the other forces
      for (int k = 0; k < 3; ++k) vnew[k] = vi[k] + h_m * Fall[k];
    }
    for (int k = 0; k < 3; ++k) {
      if (J) {
        const int ik = 3 * i + k;
        const double dJ = (Fdrag[k] + Fp[ik]) * h;
        if (balance) {
          // the balance P = J - m v + t F_b: dP = dJ - m dv + h F_b (held: dv = 0)
          const double v_set = held ? vi[k] : vnew[k];
          const double P = entering ? impulseOrZero(J[ik]) - m * vi[k] : J[ik];
          J[ik] = P + dJ - m * (v_set - vi[k]) + h * buoyancyPerD3[k] * d3;
        } else {
          J[ik] = impulseOrZero(J[ik]) + dJ;
        }
      }
      if (Integrates) {
        if (!held) vi[k] = vnew[k];  // held: at rest (fix filtration/state)
      } else {
        fi[k] = Fall[k] + Fdrag[k];
        drag_of[3 * i + k] = Fextra[k] + Fdrag[k];
      }
    }
    if (Integrates) {
      if (Initial)
        for (int k = 0; k < 3; ++k) x[3 * i + k] += dt * vi[k];
      kickRotation(omega + 3 * i, torque + 3 * i, dtfrot / (radius[i] * radius[i] * m));
    }
  }
  maxRe = rho_f / mu * std::sqrt(max_wd2);  // reduced over the ranks only when asked (compute_vector)
  if (leaving) leaveBalance();
  if (leaving) fold = nullptr;  // not folded: the coupling layer takes every particle
}

// The half kick of halfStep<true, Initial> for the commonest step: Stokes drag, coupled, every
// atom of the fix, none held on this rank. The same velocities to the bit (relaxStep's two
// branches inline). The impulse balance changes by dP = (F_drag + F_p) h - m dv + h F_b = -h F_o,
// F_o the step's other forces: a drag-only particle's balance is not touched at all. Everything
// the loop needs is a local (no member reloaded after the stores), so it streams the arrays at
// about nve/sphere's cost (docs/coupling.md).
template <bool Initial, FixFiltrationDrag::BalanceStep Step> void FixFiltrationDrag::stokesHalfStep()
{
  const int nlocal = atom->nlocal;
  const double dt = update->dt, h = 0.5 * dt;
  double *__restrict v = atom->v[0];
  double *__restrict x = atom->x[0];
  double *__restrict omega = atom->omega[0];
  const double *__restrict f = atom->f[0];
  const double *__restrict torque = atom->torque[0];
  const double *__restrict radius = atom->radius;
  const double *__restrict rmass = atom->rmass;
  double *__restrict J = fluidImpulse->array_atom[0];
  const double *__restrict Fp = fluidForce->array_atom[0];
  const double *__restrict U = fluidVelocity->array_atom[0];
  const double scale = flowScale, beta_per_d = stokesBeta(1.0);  // beta is linear in d
  const double t = balanceTime;                                  // after this half kick
  const double b[3] = {buoyancyPerD3[0], buoyancyPerD3[1], buoyancyPerD3[2]};
  const double dtfrot = rotationFactor(dt);
  double max_wd2 = 0.0;
  // what depends on the particle's mass and size alone, kept from the last particle while they
  // repeat (a cloud of one size computes one expm1 per half kick, not one per particle)
  double m_of = -1.0, d_of = -1.0, d3 = 0.0, inv_beta = 0.0, relaxed = 0.0;
  bool relaxed_fully = false;
  // BalanceStep::fold: the sources of the particles sampled on this rank, summed per cell
  // (core/folded_sources.h); the others are left to the coupling layer
  const bool folding = Step == BalanceStep::fold;
  const double *__restrict sampled = folding ? couplingCell->array_atom[0] : NULL;
  double *__restrict cells = folding ? fold->cells.data() : NULL;
  const long ncells = folding ? static_cast<long>(fold->cells.size() / 4) : 0;
  const double rank = folding ? fold->rank : 0.0, beta_fold_per_d = folding ? fold->betaPerD : 0.0;
  const double perInterval = folding ? fold->perInterval : 0.0;
  double drag_sum[3] = {0.0, 0.0, 0.0};
  if (folding) fold->rest.clear();
  for (int i = 0; i < nlocal; ++i) {
    const double m = rmass[i], d = 2.0 * radius[i];
    if (m != m_of || d != d_of) {
      m_of = m;
      d_of = d;
      d3 = d * d * d;
      const double beta = beta_per_d * d, hb = h * beta;
      inv_beta = 1.0 / beta;
      // 1 - e of the half kick: 1 to the last bit beyond h/tau 40 (relaxStep)
      relaxed_fully = hb > 40.0 * m;
      relaxed = relaxed_fully ? 1.0 : -std::expm1(-hb / m);
    }
    double w2 = 0.0;
    const long cell = folding ? static_cast<long>(sampled[2 * i + 1]) : -1;
    double *__restrict into = folding && sampled[2 * i] == rank && cell >= 0 && cell < ncells ? cells + 4 * cell : NULL;
    const double beta_fold = into ? beta_fold_per_d * d : 0.0;
    if (into) into[0] += beta_fold;
    for (int k = 0; k < 3; ++k) {
      const int ik = 3 * i + k;
      const double uf = scale * U[ik], vk = v[ik];
      const double Fb = b[k] * d3, Fall = f[ik] + (Fp[ik] + Fb);  // halfStep's sum, to the bit
      const double Ue = uf + Fall * inv_beta;
      const double vn = relaxed_fully ? Ue : vk + relaxed * (Ue - vk);
      w2 += (uf - vk) * (uf - vk);
      if (Step == BalanceStep::enter)
        J[ik] = impulseOrZero(J[ik]) - m * vk - h * f[ik];
      else if (Step == BalanceStep::leave || folding) {
        const double Jk = J[ik] - h * f[ik] + m * vn - t * Fb;  // back to the impulse
        if (into) {                                             // folded: the cell's source, taken
          const double D = Jk * perInterval;                    // the interval's mean drag
          into[1 + k] += beta_fold * U[ik] - D;
          drag_sum[k] += D;
        }
        J[ik] = into ? 0.0 : Jk;
      } else if (f[ik] != 0.0)
        J[ik] -= h * f[ik];
      v[ik] = vn;
      if (Initial) x[ik] += dt * vn;
    }
    max_wd2 = std::max(max_wd2, w2 * d * d);
    kickRotation(omega + 3 * i, torque + 3 * i, dtfrot / (radius[i] * radius[i] * m));
    if (folding && !into) fold->rest.push_back(i);
  }
  maxRe = rho_f / mu * std::sqrt(max_wd2);
  if (folding) {
    for (int k = 0; k < 3; ++k) fold->drag[k] = drag_sum[k];
    fold->done = true;
  }
}

// Particles inserted since the balance was entered carry the property's default (unset): their
// impulse starts at 0, so their balance at t is -m v + t F_b.
void FixFiltrationDrag::adoptNewParticles()
{
  double *J = fluidImpulse->array_atom[0];
  const double *v = atom->v[0];
  for (int i = 0; i < atom->nlocal; ++i) {
    if (J[3 * i] != Filtration::FLUID_IMPULSE_UNSET || !(atom->mask[i] & groupbit)) continue;
    const double m = atom->rmass[i], d = 2.0 * atom->radius[i];
    for (int k = 0; k < 3; ++k) J[3 * i + k] = -m * v[3 * i + k] + balanceTime * buoyancyPerD3[k] * d * d * d;
  }
}

// A run cut short (its last half kick did not leave the balance): back to the impulse.
void FixFiltrationDrag::post_run()
{
  if (inBalance) leaveBalance();
  fold = nullptr;  // a fold is asked for one run
}

// The balance back to the impulse, J = P + m v - t F_b, for the coupling layer.
void FixFiltrationDrag::leaveBalance()
{
  inBalance = false;
  double *J = fluidImpulse->array_atom[0];
  const double *v = atom->v[0];
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(atom->mask[i] & groupbit)) continue;  // kept as the impulse: this fix does not kick them
    const double m = atom->rmass[i], d = 2.0 * atom->radius[i], d3 = d * d * d;
    for (int k = 0; k < 3; ++k) {
      const int ik = 3 * i + k;
      J[ik] = J[ik] + m * v[ik] - balanceTime * buoyancyPerD3[k] * d3;
    }
  }
}

void FixFiltrationDrag::beforeHold(int i)
{
  // the fibre or wall that stops the particle takes its momentum, not the fluid: J is kept
  if (!inBalance || !(atom->mask[i] & groupbit)) return;
  for (int k = 0; k < 3; ++k) fluidImpulse->array_atom[i][k] += atom->rmass[i] * atom->v[i][k];
}

// At an upward jump of the law (dragJumps) with an external force between the drags just below
// and just above it, no relative speed balances the force: a half kick crossing the jump's speed
// w_s, or starting on it, ends on it (the velocity moves along its update to |u_f - v| = w_s),
// so the particle holds at the jump instead of chattering between the two laws.
void FixFiltrationDrag::holdAtDragJump(double d, double m, const double *uf, const double *a_other, const double *rel,
                                       double *vnew) const
{
  const double F = m * std::sqrt(a_other[0] * a_other[0] + a_other[1] * a_other[1] + a_other[2] * a_other[2]);
  const double w = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
  double r[3];
  for (int k = 0; k < 3; ++k) r[k] = uf[k] - vnew[k];
  const double w_new = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  for (const Jump &jump : jumps) {
    const double w_s = jump.Re * mu / (rho_f * d);
    const double stokes = 3.0 * M_PI * mu * d * w_s;
    const double below = stokes * jump.below, above = stokes * jump.above;
    const bool held_there = std::abs(w - w_s) <= 1e-9 * w_s;  // held at the jump before
    if (!(below < F && F < above) || w_new <= 0.0) continue;
    if (!held_there && (w - w_s) * (w_new - w_s) >= 0.0) continue;
    for (int k = 0; k < 3; ++k) vnew[k] = uf[k] - r[k] * (w_s / w_new);
    return;
  }
}

void FixFiltrationDrag::pre_final_integrate()
{
  if (contacts) contacts->solveContacts();
  if (!integrates) halfStep<false, false>();
}

void FixFiltrationDrag::pre_initial_integrate() { halfStep<false, true>(); }

void FixFiltrationDrag::initial_integrate(int) { halfStep<true, true>(); }

void FixFiltrationDrag::final_integrate() { halfStep<true, false>(); }
