/* fix ID group filtration/drag law NAME mu MU rho_f RHO flow uniform UX UY UZ|coupled [buoyancy GX GY GZ]
       [integrate yes|no]

   Fluid force on the particles: drag F = 3 pi mu d_p phi(Re) (u_f - u_p) with a law of
   coupling/core/drag_laws.h, and optionally buoyancy -rho_f V_p g.

   Stiff drag (relaxation time tau = m/(3 pi mu d phi) far below dt: oil, small particles) is
   integrated exactly: each half kick of the velocity-Verlet step gets the force that takes
   u_p to U_e + (u_p - U_e) exp(-h/tau), h = dt/2, U_e = u_f + tau a_other, the exact solution
   of du/dt = (u_f - u)/tau + a_other for the other forces of the step held constant. Any
   dt/tau is stable and relaxation and terminal velocities are reproduced (exactly for a
   constant phi; phi(Re) is frozen over each half kick, first order in dt otherwise). Where the
   law jumps upwards (paperSwitch at Re 4 and 6000) and a steady force lies between the drags
   just below and just above, the particle holds at the jump's speed (no speed balances the
   force; before, it chattered between the laws, 25 % off at dt/tau 100). The force is still
   one force per step (the paper's rule), evaluated after all other forces (pre_final_integrate)
   and again with the updated velocity before the next position update (pre_initial_integrate).

   flow uniform: u_f given; flow coupled: u_f per particle in f_filtrationFluidVelocity, written
   by the coupling layer; f_filtrationFluidForce (the coupling layer's pressure force,
   coupling/core/pressure_force.h) is added as a constant force and counted among the step's
   other forces. The coupling layer reads the fluid impulse accumulated per particle in
   f_filtrationFluidImpulse (sum of (F_drag + F_pressure) h) and resets it, so the fluid gets
   exactly minus the momentum the particles received from it. (Buoyancy is not exchanged: it is
   the hydrostatic part of the pressure, which the kinematic pressure of the solver leaves out.)
   Define this fix before fix filtration/state (the state fix must see the drag to decide glide
   and blow-off); the fix checks it.
   Example: fix drag all filtration/drag law stokes mu 0.05 rho_f 850 flow uniform 1e-3 0 0 buoyancy 0 -9.81 0
   fix_modify drag velocity UX UY UZ sets a new uniform flow between runs.
   An immobilised particle (fix filtration/state) is held at rest; it feels the steady drag
   3 pi mu d phi (u_f - u_p), which is what its sticking barrier must hold (blow-off).
   With fix filtration/state, the contact forces of each step are solved first (freeStep gives
   the solver each particle's free step) and enter the half kicks as other forces.

   integrate yes: the fix integrates its group itself, nve/sphere's velocity Verlet with the
   exact drag half kicks in the same pass over the particles: v is set to the relaxed velocity
   (no drag force is added to f, none stored to subtract), x and omega are updated as
   nve/sphere does. A drag-only step then streams the particle arrays twice instead of four
   times (docs/coupling.md, DEM cost). The group must not be integrated by another fix
   (nve/sphere: checked); f then holds the other forces only (a dump of fx shows no drag).
   integrate no (default): fix nve/sphere integrates; this fix adds its drag to f.
   integrate yes with flow coupled: within a run the impulse property holds the balance
   P = J - m v + t F_b (touched only by non-fluid forces), turned back into J by the run's last
   half kick; see impulse balance below and docs/coupling.md.
   fix_modify ID kernel general|auto: general, the general half kick and the plain impulse sum
   (the reference of tests/cpp/test_dem_host.cpp); auto (default), the Stokes kernel where it
   applies.
*/
#ifndef FILTRATION_FIX_DRAG_H
#define FILTRATION_FIX_DRAG_H

#include <vector>
#include "fix.h"
#include "drag_laws.h"
#include "folded_sources.h"
#include "step_relaxation.h"
#include "particle_state.h"

namespace LAMMPS_NS {

class FixFiltrationDrag : public Fix
{
public:
  FixFiltrationDrag(class LAMMPS *lmp, int narg, char **arg);
  ~FixFiltrationDrag();
  void post_create();
  int setmask();
  void init();
  void setup(int vflag);
  void pre_final_integrate();
  void pre_initial_integrate();
  void initial_integrate(int vflag);
  void final_integrate();
  double compute_vector(int n);
  //- fix_modify ID velocity UX UY UZ: a new uniform flow (a flow raised step by step);
  //  fix_modify ID scale S: the fluid velocity (uniform or coupled) times S, a creeping flow
  //  raised step by step (Stokes flow is linear in its driving)
  int modify_param(int narg, char **arg);
  //- fix filtration/state solves the contact forces of each step before the drag's half kick
  void setContactSolver(class FixFiltrationState *s) { contacts = s; }
  //- the step of local atom i over dt under drag and its other forces (those in atom->f plus this
  //  fix's buoyancy and fluid force), without contact forces
  Filtration::StepRelaxation freeStep(int i, double dt) const;
  //- fix filtration/state is about to set local atom i at rest: its momentum is not the fluid's
  void beforeHold(int i);
  void post_run();
  //- The coupling layer's request to fold the next run's momentum sources into its last half
  //  kick (core/folded_sources.h), for that run only; null: none. Folded where the last half kick
  //  is the Stokes kernel's (it sets target->done).
  void foldSources(Filtration::FoldedSources *target) { fold = target; }

private:
  Filtration::DragLaw law;
  double mu, rho_f;
  bool coupled;
  double u_uniform[3], g_buoyancy[3];
  class FixPropertyAtom *fluidVelocity;
  class FixPropertyAtom *fluidImpulse;  // coupled: (drag + pressure force) impulse for the coupling layer
  class FixPropertyAtom *fluidForce;    // coupled: the coupling layer's pressure force
  class FixPropertyAtom *couplingCell;  // coupled: [rank, cell] of the coupling's last sample
  class FixPropertyAtom *state;         // fix filtration/state's particle state, if defined
  double **drag;                        // force this fix added in the last half step, per local atom
  int nmax;
  double maxRe;  // largest particle Reynolds number of the last evaluation, on this rank
  //- the law's upward jumps: Re_s and the corrections just below and at it (none: Stokes etc.)
  struct Jump
  { double Re, below, above; };
  std::vector<Jump> jumps;

  class FixFiltrationState *contacts = nullptr;

  bool integrates = false;  // integrate yes: velocity Verlet done here
  //- one half kick of the drag (and with Integrates, of the whole velocity Verlet step: Initial
  //  also moves the particles); without Integrates the drag force goes into f for nve/sphere
  template <bool Integrates, bool Initial> void halfStep();
  //- halfStep<true, Initial> for Stokes drag, coupled, all atoms, none held: the loop alone
  // the run's first half kick, the others, its last, its last folding the sources (foldSources)
  enum class BalanceStep { enter, keep, leave, fold };
  Filtration::FoldedSources *fold = nullptr;
  template <bool Initial, BalanceStep Step> void stokesHalfStep();
  //- impulse balance (integrate yes, coupled): within a run the impulse property holds
  //  P = J - m v + t F_b (t the run's time so far, F_b buoyancy) instead of J, the sum of
  //  (F_drag + F_p) h. A half kick changes it by -h F_o (F_o the step's other forces), so a
  //  drag-only particle's is not touched between the run's first half kick, which enters it,
  //  and its last, which turns it back into J (post_run, if the run ends early). Exact as long as velocities change only by the
  //  half kicks and by fix filtration/state's hold (beforeHold); docs/coupling.md.
  // integrate yes and flow coupled: the impulse is kept as the balance
  bool balanced() const { return integrates && coupled; }
  bool inBalance = false;
  double balanceTime = 0.0;
  void adoptNewParticles();
  void leaveBalance();
  double rotationFactor(double dt) const;  // dt/2 over I/(m r^2): omega += it T / (m r^2)
  static double impulseOrZero(double J) { return J == Filtration::FLUID_IMPULSE_UNSET ? 0.0 : J; }
  //- fix_modify kernel general: the general half kick and the plain impulse sum, no balance (the
  //  reference the balance and stokesHalfStep are checked against, tests/cpp/test_dem_host.cpp)
  bool generalKernel = false;
  void growDrag();
  void checkSingleIntegrator();
  //- beta = 3 pi mu d phi(Re) of local atom i in the fluid velocity uf
  double dragCoefficientOf(int i, const double *uf) const;
  //- beta of a sphere of diameter d at (|u_f - v| d)^2 = wd2 (a law without Re: no square root)
  double betaOf(double d, double wd2) const
  {
    const double stokes = stokesBeta(d);
    return reynoldsDependent ? stokes * Filtration::dragCorrection(law, rho_f / mu * std::sqrt(wd2)) : stokes;
  }
  //- the Stokes drag coefficient 3 pi mu d (0 for law none), linear in d
  double stokesBeta(double d) const { return law == Filtration::DragLaw::none ? 0.0 : 3.0 * M_PI * mu * d; }
  double buoyancyPerD3[3] = {0.0, 0.0, 0.0};  // buoyancy over d^3, -rho_f pi/6 g [kg/m^3 m/s^2]
  bool buoyant = false;                       // g_buoyancy is not zero
  bool reynoldsDependent = true;              // phi depends on Re (all laws but stokes and none)
  void fluidVelocityOf(int i, double *uf) const;
  double flowScale = 1.0;
  void otherFluidForce(int i, double *F) const;

  void holdAtDragJump(double d, double m, const double *uf, const double *a_other, const double *rel,

                      double *vnew) const;
};

}  // namespace LAMMPS_NS

#endif
