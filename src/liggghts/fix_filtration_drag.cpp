#include "fix_filtration_drag.h"
#include "fix_filtration_state.h"
#include "particle_state.h"

#include <mpi.h>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_property_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixFiltrationDrag::FixFiltrationDrag(LAMMPS *lmp, int narg, char **arg)
  : Fix(lmp, narg, arg), law(Filtration::DragLaw::stokes), mu(-1.0), rho_f(-1.0), coupled(false), fluidVelocity(NULL),
    fluidImpulse(NULL), fluidForce(NULL), couplingCell(NULL), state(NULL), drag(NULL), nmax(0), maxRe(0.0)
{
  const char *usage = "fix filtration/drag law NAME mu MU rho_f RHO flow uniform UX UY UZ|coupled [buoyancy GX GY GZ] "
                      "[integrate yes|no]";
  u_uniform[0] = u_uniform[1] = u_uniform[2] = 0.0;
  g_buoyancy[0] = g_buoyancy[1] = g_buoyancy[2] = 0.0;
  bool has_law = false, has_flow = false;
  for (int i = 3; i < narg; ++i) {
    const std::string key = arg[i];
    auto need = [&](int n) {
      if (i + n >= narg)
        error->all(FLERR,
                   (std::string("fix filtration/drag: '") + key + "' needs " + std::to_string(n) +
                    " value(s); usage: " + usage)
                       .c_str());
    };
    if (key == "law") {
      need(1);
      try {
        law = Filtration::dragLawFromName(arg[++i]);
      } catch (const std::invalid_argument &e) {
        error->all(FLERR, (std::string("fix filtration/drag: ") + e.what()).c_str());
      }
      has_law = true;
    } else if (key == "mu") {
      need(1);
      mu = force->numeric(FLERR, arg[++i]);
    } else if (key == "rho_f") {
      need(1);
      rho_f = force->numeric(FLERR, arg[++i]);
    } else if (key == "flow") {
      need(1);
      const std::string kind = arg[++i];
      if (kind == "coupled")
        coupled = true;
      else if (kind == "uniform") {
        need(3);
        for (int k = 0; k < 3; ++k) u_uniform[k] = force->numeric(FLERR, arg[++i]);
      } else
        error->all(FLERR, "fix filtration/drag: flow must be 'uniform UX UY UZ' or 'coupled'");
      has_flow = true;
    } else if (key == "buoyancy") {
      need(3);
      for (int k = 0; k < 3; ++k) g_buoyancy[k] = force->numeric(FLERR, arg[++i]);
    } else if (key == "integrate") {
      need(1);
      const std::string yes = arg[++i];
      if (yes != "yes" && yes != "no") error->all(FLERR, "fix filtration/drag: 'integrate' must be yes or no");
      integrates = yes == "yes";
    } else
      error->all(FLERR, (std::string("fix filtration/drag: unknown keyword '") + key + "'; usage: " + usage).c_str());
  }
  if (!has_law) error->all(FLERR, "fix filtration/drag: missing 'law NAME'");
  if (!has_flow) error->all(FLERR, "fix filtration/drag: missing 'flow uniform UX UY UZ' or 'flow coupled'");
  if (!(mu > 0.0)) error->all(FLERR, "fix filtration/drag: 'mu' (dynamic viscosity, Pa s) must be given and > 0");
  if (!(rho_f >= 0.0)) error->all(FLERR, "fix filtration/drag: 'rho_f' (fluid density) must be given and >= 0");
  if (!atom->rmass_flag || !atom->radius_flag) error->all(FLERR, "fix filtration/drag needs atom_style granular");
  if (integrates && !atom->sphere_flag)
    error->all(FLERR, "fix filtration/drag integrate yes needs atom_style granular (sphere)");
  time_integrate = integrates ? 1 : 0;
  buoyant = g_buoyancy[0] != 0.0 || g_buoyancy[1] != 0.0 || g_buoyancy[2] != 0.0;
  reynoldsDependent = Filtration::dragDependsOnRe(law);
  // buoyancy -rho_f V g = -(rho_f pi/6 g) d^3
  for (int k = 0; k < 3; ++k) buoyancyPerD3[k] = -rho_f * M_PI / 6.0 * g_buoyancy[k];
  // the corrections on either side of the jump (its own Re may belong to either: paperSwitch's
  // Abraham includes Re 6000, so taking the upper side there at Re_s itself would give no jump)
  for (double Re_s : Filtration::dragJumps(law))
    jumps.push_back({Re_s, Filtration::dragCorrection(law, Re_s * (1.0 - 1e-12)),
                     Filtration::dragCorrection(law, Re_s * (1.0 + 1e-12))});
  vector_flag = 1;
  size_vector = 1;
  global_freq = 1;
  extvector = 0;
}

FixFiltrationDrag::~FixFiltrationDrag() { memory->destroy(drag); }

void FixFiltrationDrag::post_create()
{
  if (!coupled) return;
  // per-particle coupling data; property/atom values migrate with their particles between ranks
  auto vectorProperty = [&](const char *name, int n, const char *initial) {
    FixPropertyAtom *p =
        static_cast<FixPropertyAtom *>(modify->find_fix_property(name, "property/atom", "vector", n, 0, style, false));
    if (p) return p;
    const char *fixarg[] = {name, "all", "property/atom", name, "vector", "yes", "no", "no", initial, initial, initial};
    return modify->add_fix_property_atom(8 + n, const_cast<char **>(fixarg), style);
  };
  fluidVelocity = vectorProperty(Filtration::FLUID_VELOCITY_PROPERTY, 3, "0");
  fluidImpulse = vectorProperty(Filtration::FLUID_IMPULSE_PROPERTY, 3, Filtration::FLUID_IMPULSE_UNSET_TEXT);
  fluidForce = vectorProperty(Filtration::FLUID_FORCE_PROPERTY, 3, "0");
  // [owner rank, cell] of the last sample; -1: never sampled (a particle new to the coupling)
  couplingCell = vectorProperty(Filtration::COUPLING_CELL_PROPERTY, 2, "-1");
}

int FixFiltrationDrag::setmask()
{
  // integrating, the half kicks come after fix filtration/state's pre-integrate holds
  return integrates ? INITIAL_INTEGRATE | PRE_FINAL_INTEGRATE | FINAL_INTEGRATE
                    : PRE_INITIAL_INTEGRATE | PRE_FINAL_INTEGRATE;
}

// integrate yes: no particle of the group may be integrated by another fix as well
void FixFiltrationDrag::checkSingleIntegrator()
{
  for (int k = 0; k < modify->nfix; ++k) {
    Fix *other = modify->fix[k];
    if (other == this || !other->time_integrate) continue;
    int mine = 0, all = 0;
    for (int i = 0; i < atom->nlocal && !mine; ++i)
      mine = (atom->mask[i] & groupbit) && (atom->mask[i] & other->groupbit);
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, world);
    if (all)
      error->all(FLERR,
                 (std::string("fix filtration/drag integrate yes integrates its group itself, but fix ") + other->id +
                  " (" + other->style + ") integrates some of the same particles: remove one")
                     .c_str());
  }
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
  if (integrates) checkSingleIntegrator();
}

void FixFiltrationDrag::setup(int)
{
  // the set-up forces carry no drag yet: nothing to subtract at the first half kick
  if (integrates) return;  // integrating, f never holds the drag
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(drag);
    memory->create(drag, nmax, 3, "filtration/drag:drag");
  }
  for (int i = 0; i < atom->nlocal; ++i) drag[i][0] = drag[i][1] = drag[i][2] = 0.0;
}

void FixFiltrationDrag::growDrag()
{
  if (atom->nmax <= nmax) return;  // atoms inserted since: their drag starts at 0
  double **old = drag;
  drag = NULL;
  memory->create(drag, atom->nmax, 3, "filtration/drag:drag");
  for (int i = 0; i < atom->nmax; ++i)
    for (int k = 0; k < 3; ++k) drag[i][k] = i < nmax && old ? old[i][k] : 0.0;
  memory->destroy(old);
  nmax = atom->nmax;
}

void FixFiltrationDrag::fluidVelocityOf(int i, double *uf) const
{
  const double *u = coupled ? fluidVelocity->array_atom[i] : u_uniform;
  for (int k = 0; k < 3; ++k) uf[k] = flowScale * u[k];
}

double FixFiltrationDrag::dragCoefficientOf(int i, const double *uf) const
{
  const double *v = atom->v[i], d = 2.0 * atom->radius[i];
  const double w2 = (uf[0] - v[0]) * (uf[0] - v[0]) + (uf[1] - v[1]) * (uf[1] - v[1]) + (uf[2] - v[2]) * (uf[2] - v[2]);
  return betaOf(d, w2 * d * d);
}

void FixFiltrationDrag::otherFluidForce(int i, double *F) const
{
  const double *Fp = coupled ? fluidForce->array_atom[i] : NULL;  // the coupling layer's pressure force
  for (int k = 0; k < 3; ++k) F[k] = Fp ? Fp[k] : 0.0;
  if (!buoyant) return;
  const double d = 2.0 * atom->radius[i];
  for (int k = 0; k < 3; ++k) F[k] += buoyancyPerD3[k] * d * d * d;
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

int FixFiltrationDrag::modify_param(int narg, char **arg)
{
  if (narg >= 1 && strcmp(arg[0], "scale") == 0) {
    if (narg < 2) error->all(FLERR, "fix_modify filtration/drag scale needs a factor");
    flowScale = force->numeric(FLERR, arg[1]);
    if (!(flowScale >= 0.0)) error->all(FLERR, "fix_modify filtration/drag scale: the factor must be >= 0");
    return 2;
  }
  if (narg >= 1 && strcmp(arg[0], "kernel") == 0) {
    if (narg < 2 || (strcmp(arg[1], "general") != 0 && strcmp(arg[1], "auto") != 0))
      error->all(FLERR, "fix_modify filtration/drag kernel: general or auto");
    generalKernel = strcmp(arg[1], "general") == 0;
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
  double all = 0.0;  // every rank evaluates a variable or thermo output: a collective call
  MPI_Allreduce(&maxRe, &all, 1, MPI_DOUBLE, MPI_MAX, world);
  return all;
}
