#include "fix_filtration_drag.h"
#include "fix_filtration_state.h"
#include "particle_state.h"

#include <mpi.h>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr const char *FLUID_VELOCITY = "filtrationFluidVelocity";
constexpr const char *FLUID_IMPULSE = "filtrationFluidImpulse";
constexpr const char *FLUID_FORCE = "filtrationFluidForce";
}

FixFiltrationDrag::FixFiltrationDrag(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), law(Filtration::DragLaw::stokes), mu(-1.0), rho_f(-1.0), coupled(false),
    fluidVelocity(NULL), fluidImpulse(NULL), fluidForce(NULL), state(NULL), dragCoefficient(NULL), drag(NULL),
    nmax(0), maxRe(0.0)
{
  const char *usage = "fix filtration/drag law NAME mu MU rho_f RHO flow uniform UX UY UZ|coupled [buoyancy GX GY GZ]";
  u_uniform[0] = u_uniform[1] = u_uniform[2] = 0.0;
  g_buoyancy[0] = g_buoyancy[1] = g_buoyancy[2] = 0.0;
  bool has_law = false, has_flow = false;
  for (int i = 3; i < narg; ++i) {
    const std::string key = arg[i];
    auto need = [&](int n) {
      if (i + n >= narg) error->all(FLERR, (std::string("fix filtration/drag: '") + key + "' needs " + std::to_string(n) + " value(s); usage: " + usage).c_str());
    };
    if (key == "law") {
      need(1);
      try { law = Filtration::dragLawFromName(arg[++i]); }
      catch (const std::invalid_argument &e) { error->all(FLERR, (std::string("fix filtration/drag: ") + e.what()).c_str()); }
      has_law = true;
    } else if (key == "mu") { need(1); mu = force->numeric(FLERR, arg[++i]); }
    else if (key == "rho_f") { need(1); rho_f = force->numeric(FLERR, arg[++i]); }
    else if (key == "flow") {
      need(1);
      const std::string kind = arg[++i];
      if (kind == "coupled") coupled = true;
      else if (kind == "uniform") { need(3); for (int k = 0; k < 3; ++k) u_uniform[k] = force->numeric(FLERR, arg[++i]); }
      else error->all(FLERR, "fix filtration/drag: flow must be 'uniform UX UY UZ' or 'coupled'");
      has_flow = true;
    } else if (key == "buoyancy") { need(3); for (int k = 0; k < 3; ++k) g_buoyancy[k] = force->numeric(FLERR, arg[++i]); }
    else error->all(FLERR, (std::string("fix filtration/drag: unknown keyword '") + key + "'; usage: " + usage).c_str());
  }
  if (!has_law) error->all(FLERR, "fix filtration/drag: missing 'law NAME'");
  if (!has_flow) error->all(FLERR, "fix filtration/drag: missing 'flow uniform UX UY UZ' or 'flow coupled'");
  if (!(mu > 0.0)) error->all(FLERR, "fix filtration/drag: 'mu' (dynamic viscosity, Pa s) must be given and > 0");
  if (!(rho_f >= 0.0)) error->all(FLERR, "fix filtration/drag: 'rho_f' (fluid density) must be given and >= 0");
  if (!atom->rmass_flag || !atom->radius_flag) error->all(FLERR, "fix filtration/drag needs atom_style granular");
  buoyant = g_buoyancy[0] != 0.0 || g_buoyancy[1] != 0.0 || g_buoyancy[2] != 0.0;
  reynoldsDependent = law != Filtration::DragLaw::stokes && law != Filtration::DragLaw::none;
  for (double Re_s : Filtration::dragJumps(law))
    jumps.push_back({Re_s, Filtration::dragCorrection(law, Re_s * (1.0 - 1e-12)), Filtration::dragCorrection(law, Re_s)});
  vector_flag = 1;
  size_vector = 1;
  global_freq = 1;
  extvector = 0;
}

FixFiltrationDrag::~FixFiltrationDrag()
{
  memory->destroy(drag);
}

void FixFiltrationDrag::post_create()
{
  // per-particle drag coefficient beta [kg/s] of the last evaluation, for fix filtration/state
  {
    const char *fixarg[] = {Filtration::DRAG_COEFFICIENT_PROPERTY, "all", "property/atom",
                            Filtration::DRAG_COEFFICIENT_PROPERTY, "scalar", "yes", "no", "no", "0"};
    if (!modify->find_fix_property(Filtration::DRAG_COEFFICIENT_PROPERTY, "property/atom", "scalar", 0, 0, style,
                                   false))
      dragCoefficient = modify->add_fix_property_atom(9, const_cast<char **>(fixarg), style);
  }
  if (!coupled) return;
  // per-particle coupling data; property/atom values migrate with their particles between ranks
  auto vectorProperty = [&](const char *name, int n, const char *initial) {
    FixPropertyAtom *p = static_cast<FixPropertyAtom *>(modify->find_fix_property(name, "property/atom", "vector", n, 0, style, false));
    if (p) return p;
    const char *fixarg[] = {name, "all", "property/atom", name, "vector", "yes", "no", "no", initial, initial, initial};
    return modify->add_fix_property_atom(8 + n, const_cast<char **>(fixarg), style);
  };
  fluidVelocity = vectorProperty(FLUID_VELOCITY, 3, "0");
  fluidImpulse = vectorProperty(FLUID_IMPULSE, 3, "0");
  fluidForce = vectorProperty(FLUID_FORCE, 3, "0");
  // [owner rank, cell] of the last sample; -1: never sampled (a particle new to the coupling)
  vectorProperty("filtrationCouplingCell", 2, "-1");
}

int FixFiltrationDrag::setmask()
{
  return PRE_INITIAL_INTEGRATE | PRE_FINAL_INTEGRATE;
}

void FixFiltrationDrag::init()
{
  // the state fix acts on the complete force, drag included: it must come after this fix
  for (int i = 0; i < modify->nfix; ++i) {
    if (modify->fix[i] == this) break;
    if (std::strcmp(modify->fix[i]->style, "filtration/state") == 0)
      error->all(FLERR, "fix filtration/drag must be defined before fix filtration/state");
  }
  // immobilised particles (fix filtration/state) feel the steady drag, see halfStep
  state = static_cast<FixPropertyAtom *>(
      modify->find_fix_property(Filtration::STATE_PROPERTY, "property/atom", "scalar", 0, 0, style, false));
  dragCoefficient = static_cast<FixPropertyAtom *>(modify->find_fix_property(
      Filtration::DRAG_COEFFICIENT_PROPERTY, "property/atom", "scalar", 0, 0, style, false));
}

void FixFiltrationDrag::setup(int)
{
  // the set-up forces carry no drag yet: nothing to subtract at the first half kick
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(drag);
    memory->create(drag, nmax, 3, "filtration/drag:drag");
  }
  for (int i = 0; i < atom->nlocal; ++i) drag[i][0] = drag[i][1] = drag[i][2] = 0.0;
}

void FixFiltrationDrag::halfStep(bool subtract_previous)
{
  if (atom->nmax > nmax) {                       // atoms inserted since: their drag starts at 0
    double **old = drag;
    drag = NULL;
    memory->create(drag, atom->nmax, 3, "filtration/drag:drag");
    for (int i = 0; i < atom->nmax; ++i)
      for (int k = 0; k < 3; ++k) drag[i][k] = i < nmax && old ? old[i][k] : 0.0;
    memory->destroy(old);
    nmax = atom->nmax;
  }
  const double h = 0.5 * update->dt, inv_h = 1.0 / h;
  double **v = atom->v, **f = atom->f;
  const double *radius = atom->radius, *rmass = atom->rmass;
  const int *mask = atom->mask;
  // the per-particle properties looked up once per half kick (this loop is most of a drag-only
  // DEM step: no division, square root or call per particle on the Stokes path)
  double *const *J_atom = fluidImpulse ? fluidImpulse->array_atom : NULL;
  double *const *Fp_atom = coupled ? fluidForce->array_atom : NULL;
  const double *state_atom = state ? state->vector_atom : NULL;
  double *beta_atom = dragCoefficient ? dragCoefficient->vector_atom : NULL;
  const double stokes_per_d = law == Filtration::DragLaw::none ? 0.0 : 3.0 * M_PI * mu;
  double max_wd2 = 0.0;                          // the largest (|u_f - v| d)^2: Re = rho_f/mu sqrt of it
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass[i], d = 2.0 * radius[i];
    double *vi = v[i], *fi = f[i], *dragi = drag[i];
    double uf[3];
    fluidVelocityOf(i, uf);
    double Fo[3], rel[3];
    for (int k = 0; k < 3; ++k) {
      Fo[k] = fi[k] - (subtract_previous ? dragi[k] : 0.0);   // other forces of the step
      rel[k] = uf[k] - vi[k];
    }
    const double wd2 = (rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]) * d * d;
    max_wd2 = std::max(max_wd2, wd2);
    const double beta = reynoldsDependent ? dragCoefficientOf(i, uf) : stokes_per_d * d;
    const bool held = state_atom && state_atom[i] == Filtration::IMMOBILISED;
    if (beta_atom) beta_atom[i] = beta;
    double Fextra[3], Fdrag[3] = {0.0, 0.0, 0.0}, Fall[3];
    otherFluidForce(i, Fextra);    // forces this fix adds besides drag: buoyancy, the coupling layer's fluid force
    for (int k = 0; k < 3; ++k) Fall[k] = Fo[k] + Fextra[k];
    if (held) {
      // held in place: the fluid force is the steady drag (the exponential update is for a
      // particle free to relax; held, it would be limited to m u/h and underrate blow-off)
      for (int k = 0; k < 3; ++k) Fdrag[k] = beta * rel[k];
    } else if (beta > 0.0) {
      // v goes to Ue + (v - Ue) exp(-h/tau) in the coming half kick, with the other forces; the
      // drag is what the kick needs besides them, m (v_new - v)/h - F_other
      const Filtration::StepRelaxation step = Filtration::relaxStep(vi, uf, Fall, m, beta, h);
      double vnew[3] = {step.v[0], step.v[1], step.v[2]};
      if (!jumps.empty()) {
        const double inv_m = 1.0 / m;
        const double a_other[3] = {Fall[0] * inv_m, Fall[1] * inv_m, Fall[2] * inv_m};
        holdAtDragJump(d, m, uf, a_other, rel, vnew);
      }
      const double m_h = m * inv_h;
      for (int k = 0; k < 3; ++k) Fdrag[k] = m_h * (vnew[k] - vi[k]) - Fall[k];
    }
    double *impulse = J_atom ? J_atom[i] : NULL;
    const double *Fp = impulse ? Fp_atom[i] : NULL;
    for (int k = 0; k < 3; ++k) {
      fi[k] = Fall[k] + Fdrag[k];
      dragi[k] = Fextra[k] + Fdrag[k];
      if (impulse) impulse[k] += (Fdrag[k] + Fp[k]) * h;
    }
  }
  maxRe = rho_f / mu * std::sqrt(max_wd2);     // reduced over the ranks only when asked (compute_vector)
}

// At an upward jump of the law (dragJumps) with an external force between the drags just below
// and just above it, no relative speed balances the force: a half kick crossing the jump's speed
// w_s, or starting on it, ends on it (the velocity moves along its update to |u_f - v| = w_s),
// so the particle holds at the jump instead of chattering between the two laws.
void FixFiltrationDrag::holdAtDragJump(double d, double m, const double *uf, const double *a_other,
                                       const double *rel, double *vnew) const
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
    const bool held_there = std::abs(w - w_s) <= 1e-9 * w_s;      // held at the jump before
    if (!(below < F && F < above) || w_new <= 0.0) continue;
    if (!held_there && (w - w_s) * (w_new - w_s) >= 0.0) continue;
    for (int k = 0; k < 3; ++k) vnew[k] = uf[k] - r[k] * (w_s / w_new);
    return;
  }
}

void FixFiltrationDrag::fluidVelocityOf(int i, double *uf) const
{
  const double *u = coupled ? fluidVelocity->array_atom[i] : u_uniform;
  for (int k = 0; k < 3; ++k) uf[k] = flowScale * u[k];
}

double FixFiltrationDrag::dragCoefficientOf(int i, const double *uf, double *wd2) const
{
  const double *v = atom->v[i], d = 2.0 * atom->radius[i];
  const double w2 = (uf[0] - v[0]) * (uf[0] - v[0]) + (uf[1] - v[1]) * (uf[1] - v[1]) + (uf[2] - v[2]) * (uf[2] - v[2]);
  if (wd2) *wd2 = w2 * d * d;
  const double stokes = 3.0 * M_PI * mu * d;
  // a law without Re (Stokes, none) needs no square root per particle
  if (!reynoldsDependent) return law == Filtration::DragLaw::none ? 0.0 : stokes;
  return stokes * Filtration::dragCorrection(law, rho_f / mu * std::sqrt(w2) * d);
}

void FixFiltrationDrag::otherFluidForce(int i, double *F) const
{
  const double *Fp = coupled ? fluidForce->array_atom[i] : NULL;   // the coupling layer's pressure force
  for (int k = 0; k < 3; ++k) F[k] = Fp ? Fp[k] : 0.0;
  if (!buoyant) return;
  const double d = 2.0 * atom->radius[i], volume = M_PI / 6.0 * d * d * d;
  for (int k = 0; k < 3; ++k) F[k] -= rho_f * volume * g_buoyancy[k];
}

Filtration::StepRelaxation FixFiltrationDrag::freeStep(int i, double dt) const
{
  double uf[3];
  fluidVelocityOf(i, uf);
  const bool dragged = atom->mask[i] & groupbit;
  double F[3] = {0.0, 0.0, 0.0};
  if (dragged) otherFluidForce(i, F);
  for (int k = 0; k < 3; ++k) F[k] += atom->f[i][k];
  return Filtration::relaxStep(atom->v[i], uf, F, atom->rmass[i], dragged ? dragCoefficientOf(i, uf) : 0.0, dt);
}

void FixFiltrationDrag::pre_final_integrate()
{
  if (contacts) contacts->solveContacts();
  halfStep(false);
}

void FixFiltrationDrag::pre_initial_integrate()
{
  halfStep(true);
}

int FixFiltrationDrag::modify_param(int narg, char **arg)
{
  if (narg >= 1 && strcmp(arg[0], "scale") == 0) {
    if (narg < 2) error->all(FLERR, "fix_modify filtration/drag scale needs a factor");
    flowScale = force->numeric(FLERR, arg[1]);
    if (!(flowScale >= 0.0)) error->all(FLERR, "fix_modify filtration/drag scale: the factor must be >= 0");
    return 2;
  }
  if (narg < 1 || strcmp(arg[0], "velocity") != 0) return 0;
  if (coupled) error->all(FLERR, "fix_modify filtration/drag velocity: only for flow uniform");
  if (narg < 4) error->all(FLERR, "fix_modify filtration/drag velocity needs UX UY UZ");
  for (int k = 0; k < 3; ++k) u_uniform[k] = force->numeric(FLERR, arg[1 + k]);
  return 4;
}

double FixFiltrationDrag::compute_vector(int)
{
  double all = 0.0;      // every rank evaluates a variable or thermo output: a collective call
  MPI_Allreduce(&maxRe, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}
