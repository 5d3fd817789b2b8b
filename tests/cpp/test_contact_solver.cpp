// Contact solver (src/liggghts/contact_solver.h) against exact solutions of single steps and of
// steady states, from the inertial (dt << tau) to the overdamped limit (dt >> tau).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>
#include "contact_solver.h"
#include "particle_state.h"
#include "step_relaxation.h"

using namespace Filtration;

namespace {

struct Particle
{
  std::int64_t tag;
  double m, beta;
  double v[3];
};

// The step of particle p under drag towards uf and the constant force F.
ParticleStep stepOf(const Particle &p, const double *uf, const double *F, double dt, bool held = false)
{
  const StepRelaxation s = relaxStep(p.v, uf, F, p.m, p.beta, dt);
  ParticleStep q;
  q.tag = p.tag;
  q.type = 1;
  for (int d = 0; d < 3; ++d) {
    q.v[d] = p.v[d];
    q.A[d] = s.v[d];
  }
  q.W = s.W;
  q.mass = p.m;
  q.decay = s.decay();
  q.held_before = held;
  return q;
}

ContactStep wall(std::int64_t i, double nx, double ny, double nz, int kind, double eta = 0.0, double fstick = 0.0)
{
  ContactStep c;
  c.i = i;
  c.j = -1;
  c.partner_type = 2;
  c.n[0] = nx;
  c.n[1] = ny;
  c.n[2] = nz;
  c.kind = kind;
  c.friction = eta;
  c.sticking = fstick;
  return c;
}

ContactStep pair(std::int64_t i, std::int64_t j, const double *n, int kind, double E = 0.0)
{
  ContactStep c;
  c.i = i;
  c.j = j;
  for (int d = 0; d < 3; ++d) c.n[d] = n[d];
  c.kind = kind;
  c.elasticity = E;
  return c;
}

const double ZERO[3] = {0, 0, 0};

}  // namespace

// Glide on a plane pressed by N with a drag along it: the steady glide speed is U - eta N / beta at
// every dt/tau (the exact drag update and friction solved together), immobilised where eta N >= beta U.
class GlideOnPlane : public ::testing::TestWithParam<double>
{
};

TEST_P(GlideOnPlane, SteadySpeedIsDriveLessFrictionOverBeta)
{
  const double dt_over_tau = GetParam();
  const double m = 1e-12, beta = 3e-7, tau = m / beta, dt = dt_over_tau * tau;
  const double U = 1e-3, N = 2e-10, eta = 0.5;  // eta N / beta = 0.333 U
  const double uf[3] = {U, 0, 0}, F[3] = {0, 0, -N};
  Particle p{1, m, beta, {0, 0, 0}};
  ContactSolver solver;
  std::vector<ParticleResult> res;
  const int steps = static_cast<int>(40.0 / std::min(dt_over_tau, 1.0)) + 2;
  for (int s = 0; s < steps; ++s) {
    std::vector<ParticleStep> ps = {stepOf(p, uf, F, dt)};
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, eta)};
    solver.solve(ps, cs, res);
    for (int d = 0; d < 3; ++d) p.v[d] = res[0].v[d];
    ASSERT_EQ(res[0].state, GLIDING);
  }
  const double expected = U - eta * N / beta;
  EXPECT_NEAR(p.v[0] / expected - 1.0, 0.0, 1e-10) << "dt/tau " << dt_over_tau;
  EXPECT_NEAR(p.v[2], 0.0, 1e-14 * U);
}

TEST_P(GlideOnPlane, ImmobilisedWhereFrictionHoldsTheDrive)
{
  // from rest the step's drive W A_t = beta U (1 - e)/(1 - e) is the fluid force exactly, at any dt/tau
  const double dt_over_tau = GetParam();
  const double m = 1e-12, beta = 3e-7, dt = dt_over_tau * m / beta;
  const double U = 1e-3, eta = 0.5;
  for (double ratio : {0.999, 1.001}) {  // eta N / (beta U)
    const double N = ratio * beta * U / eta;
    const double uf[3] = {U, 0, 0}, F[3] = {0, 0, -N};
    Particle p{1, m, beta, {0, 0, 0}};
    ContactSolver solver;
    std::vector<ParticleResult> res;
    std::vector<ParticleStep> ps = {stepOf(p, uf, F, dt)};
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, eta)};
    solver.solve(ps, cs, res);
    EXPECT_EQ(res[0].state, ratio >= 1.0 ? IMMOBILISED : GLIDING) << "ratio " << ratio;
    EXPECT_EQ(cs[0].stuck, ratio >= 1.0);
    EXPECT_NEAR(cs[0].lambda / N - 1, 0.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(DtOverTau, GlideOnPlane, ::testing::Values(1e-2, 1.0, 1e2, 1e4));

// Inertial limit (no drag): Eq. 18 stops a glide whose friction impulse dt eta N exceeds m v_t.
TEST(ContactSolver, InertialGlideStopsWhenFrictionImpulseExceedsMomentum)
{
  const double m = 1e-12, dt = 1e-6, g = 9.81, eta = 0.3, N = m * g;
  for (double vt : {0.99 * eta * g * dt, 1.01 * eta * g * dt}) {
    Particle p{1, m, 0.0, {vt, 0, 0}};
    const double F[3] = {0, 0, -N};
    ContactSolver solver;
    std::vector<ParticleResult> res;
    std::vector<ParticleStep> ps = {stepOf(p, ZERO, F, dt)};
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, eta)};
    solver.solve(ps, cs, res);
    if (vt < eta * g * dt) {
      EXPECT_EQ(res[0].state, IMMOBILISED);
    } else {
      EXPECT_EQ(res[0].state, GLIDING);
      EXPECT_NEAR(res[0].v[0], vt - eta * g * dt, 1e-15);
    }
    EXPECT_NEAR(res[0].v[2], 0.0, 1e-18);
  }
}

// The sticking barrier: a stuck particle holds a tangential load up to max(F_stick, eta N) and glides
// (kinetic friction eta N) above it.
TEST(ContactSolver, StuckParticleReleasedAboveBarrier)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e4 * m / beta, eta = 0.3, N = 1e-10, fstick = 1e-9;
  for (double load : {0.99 * fstick, 1.01 * fstick}) {
    Particle p{1, m, beta, {0, 0, 0}};
    const double F[3] = {load, 0, -N};
    ContactSolver solver;
    std::vector<ParticleResult> res;
    std::vector<ParticleStep> ps = {stepOf(p, ZERO, F, dt, true)};
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, eta, fstick)};
    cs[0].stuck = true;
    solver.solve(ps, cs, res);
    if (load < fstick) {
      EXPECT_EQ(res[0].state, IMMOBILISED);
      EXPECT_TRUE(cs[0].stuck);
      EXPECT_NEAR(cs[0].T[0], -load, 1e-12 * load);
    } else {
      EXPECT_EQ(res[0].state, GLIDING);
      EXPECT_FALSE(cs[0].stuck);
      EXPECT_NEAR(res[0].v[0], (load - eta * N) / beta, 1e-10 * load / beta);
      EXPECT_EQ(solver.stats().releases, 1);
    }
  }
}

// A set shared between ranks is solved by each of them (fix filtration/state): the statistics
// count it on the rank owning its lowest tag alone, so their sums over ranks are one rank's.
TEST(ContactSolver, SharedSetCountedByTheOwnerOfItsLowestTag)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e4 * m / beta, eta = 0.3, N = 1e-10, fstick = 1e-9;
  const double F[3] = {1.01 * fstick, 0, -N}, n[3] = {1, 0, 0};
  long releases[2] = {0, 0}, sets[2] = {0, 0};
  for (int owner = 0; owner < 2; ++owner) {  // the rank owning tag 1, then the rank owning tag 2
    Particle a{1, m, beta, {0, 0, 0}}, b{2, m, beta, {0, 0, 0}};
    std::vector<ParticleStep> ps = {stepOf(a, ZERO, F, dt, true), stepOf(b, ZERO, F, dt, true)};
    ps[0].reports = owner == 0;
    ps[1].reports = owner == 1;
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, eta, fstick), pair(1, 2, n, FRICTIONLESS)};
    cs[0].stuck = true;
    ContactSolver solver;
    std::vector<ParticleResult> res;
    solver.solve(ps, cs, res);
    EXPECT_FALSE(cs[0].stuck);  // both ranks release the contact: the same result
    releases[owner] = solver.stats().releases;
    sets[owner] = solver.stats().components;
  }
  EXPECT_EQ(releases[0] + releases[1], 1);
  EXPECT_EQ(sets[0] + sets[1], 1);
  EXPECT_EQ(releases[0], 1);
}

// Impacts: the normal velocity reverses with E in the inertial limit, then relaxes over the step
// (impulse at the start of the step); an overdamped particle does not rebound.
TEST(ContactSolver, WallImpactRebound)
{
  const double m = 1e-12, E = 0.5, v0 = 0.01;
  for (double dt_over_tau : {0.0, 0.3, 1e3}) {
    const double beta = dt_over_tau > 0 ? 3e-7 : 0.0, dt = dt_over_tau > 0 ? dt_over_tau * m / beta : 1e-6;
    Particle p{1, m, beta, {0, 0, -v0}};
    ContactSolver solver;
    std::vector<ParticleResult> res;
    std::vector<ParticleStep> ps = {stepOf(p, ZERO, ZERO, dt)};
    std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FRICTIONLESS)};
    cs[0].elasticity = E;
    solver.solve(ps, cs, res);
    const double e = std::exp(-dt_over_tau);
    EXPECT_NEAR(res[0].v[2], E * v0 * e, 1e-14 * v0) << "dt/tau " << dt_over_tau;
  }
}

// Eq. 19-20: unequal spheres, head-on and oblique; relative normal velocity reversed with E,
// momentum conserved to round-off, at any dt/tau (equal tau: the drag does not change momentum
// differences).
TEST(ContactSolver, PairCollisionMomentumAndRestitution)
{
  for (double E : {0.0, 0.5, 1.0})
    for (double dt_over_tau : {0.0, 1.0}) {
      const double m1 = 1e-12, m2 = 2.7e-12, dt = 1e-6;
      const double b1 = dt_over_tau > 0 ? m1 / (dt / dt_over_tau) : 0.0, b2 = b1 * m2 / m1;
      Particle a{1, m1, b1, {0.01, 0.002, 0}}, b{2, m2, b2, {-0.006, 0, 0}};
      const double n[3] = {0.8, 0.6, 0.0};
      ContactSolver solver;
      std::vector<ParticleResult> res;
      std::vector<ParticleStep> ps = {stepOf(a, ZERO, ZERO, dt), stepOf(b, ZERO, ZERO, dt)};
      std::vector<ContactStep> cs = {pair(1, 2, n, FRICTIONLESS, E)};
      solver.solve(ps, cs, res);
      double p0[3], p1[3];
      for (int d = 0; d < 3; ++d) {
        p0[d] = m1 * ps[0].A[d] + m2 * ps[1].A[d];
        p1[d] = m1 * res[0].v[d] + m2 * res[1].v[d];
        EXPECT_NEAR(p1[d], p0[d], 1e-13 * m1 * 0.01);
      }
      const double u0 = (a.v[0] - b.v[0]) * n[0] + (a.v[1] - b.v[1]) * n[1];
      const double u1 = (res[0].v[0] - res[1].v[0]) * n[0] + (res[0].v[1] - res[1].v[1]) * n[1];
      const double e = std::exp(-dt_over_tau);
      EXPECT_NEAR(u1, -E * u0 * e, 1e-14) << "E " << E << " dt/tau " << dt_over_tau;
    }
}

// Overdamped push: a forced particle pushes a free one; both move at F / (beta_a + beta_b), the
// contact forces equal and opposite.
TEST(ContactSolver, OverdampedPushMovesBothAtCombinedResistance)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e5 * m / beta, F = 1e-9;
  Particle a{1, m, beta, {0, 0, 0}}, b{2, m, 2 * beta, {0, 0, 0}};
  const double Fa[3] = {F, 0, 0}, n[3] = {1, 0, 0};
  ContactSolver solver;
  std::vector<ParticleResult> res;
  std::vector<ParticleStep> ps = {stepOf(a, ZERO, Fa, dt), stepOf(b, ZERO, ZERO, dt)};
  std::vector<ContactStep> cs = {pair(1, 2, n, FRICTIONLESS)};
  solver.solve(ps, cs, res);
  const double v = F / (3 * beta);
  EXPECT_NEAR(res[0].v[0] / v - 1, 0.0, 1e-9);
  EXPECT_NEAR(res[1].v[0] / v - 1, 0.0, 1e-9);
}

// A particle wedged where two fibres cross, pressed into the crotch: the two normal reactions carry
// the load, so even a tiny barrier holds it.
TEST(ContactSolver, WedgedParticleHeldByBothNormals)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e4 * m / beta, load = 1e-9;
  Particle p{1, m, beta, {0, 0, 0}};
  const double F[3] = {0, 0, -load}, s = std::sqrt(0.5);
  ContactSolver solver;
  std::vector<ParticleResult> res;
  std::vector<ParticleStep> ps = {stepOf(p, ZERO, F, dt, true)};
  std::vector<ContactStep> cs = {wall(1, s, 0, -s, FIBRE, 0.1, 1e-15), wall(1, -s, 0, -s, FIBRE, 0.1, 1e-15)};
  cs[1].order = 1;
  cs[0].stuck = cs[1].stuck = true;
  solver.solve(ps, cs, res);
  EXPECT_EQ(res[0].state, IMMOBILISED);
  EXPECT_TRUE(cs[0].stuck && cs[1].stuck);
  EXPECT_NEAR(cs[0].lambda, load / (2 * s), 1e-9 * load);
  EXPECT_NEAR(cs[1].lambda, load / (2 * s), 1e-9 * load);
}

// A chain of k particles stacked on a base (normal to the plane), drag along the plane: the base holds
// the members' summed load k beta U against F_stick and is released above it; the chain moves as one
// when its bonds hold and breaks next to the base where the (k-1) beta U of the members above exceeds
// the pair barrier.
TEST(ContactSolver, AgglomerateLoadReachesBase)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e4 * m / beta, fstick = 1e-9;
  const double up[3] = {0, 0, 1};
  for (int k : {1, 3, 10})
    for (double ratio : {0.99, 1.01}) {  // k beta U / F_stick
      for (bool weak_bonds : {false, true}) {
        const double U = ratio * fstick / (k * beta);
        const double uf[3] = {U, 0, 0};
        std::vector<ParticleStep> ps;
        std::vector<ContactStep> cs = {wall(1, 0, 0, -1, FIBRE, 0.3, fstick)};
        cs[0].stuck = true;
        for (int t = 1; t <= k; ++t) {
          Particle p{t, m, beta, {0, 0, 0}};
          ps.push_back(stepOf(p, uf, ZERO, dt, true));
          if (t > 1) {
            ContactStep c = pair(t - 1, t, up, FIBRE);
            c.friction = 0.3;
            // weak: the bond next to the base gives way below the base's barrier
            c.sticking = weak_bonds ? 0.5 * (k - 1) / double(k) * fstick : 2 * fstick;
            c.stuck = true;
            cs.push_back(c);
          }
        }
        ContactSolver solver;
        std::vector<ParticleResult> res;
        solver.solve(ps, cs, res);
        // the bond next to the base is the most overloaded contact: it gives way, the base holds
        const bool breaks = weak_bonds && k > 1;
        if (breaks) {
          // the members above the base leave as one body at (k-1) beta U / ((k-1) beta) = U
          EXPECT_FALSE(cs[1].stuck) << "k " << k;
          EXPECT_EQ(res[0].state, IMMOBILISED);
          for (int t = 2; t <= k; ++t) {
            EXPECT_NEAR(res[t - 1].v[0] / U - 1, 0.0, 1e-9);
            if (t > 2) { EXPECT_TRUE(cs[t - 1].stuck); }
          }
        } else if (ratio < 1) {
          for (int t = 1; t <= k; ++t) EXPECT_EQ(res[t - 1].state, IMMOBILISED) << "k " << k;
          EXPECT_NEAR(-cs[0].T[0] / (k * beta * U) - 1, 0.0, 1e-9);
        } else {
          // released as a whole: glides at U less the friction of its pressing force (none here)
          EXPECT_FALSE(cs[0].stuck);
          for (int t = 1; t <= k; ++t) {
            EXPECT_EQ(res[t - 1].state, GLIDING);  // the body touches the plane
            EXPECT_NEAR(res[t - 1].v[0] / U - 1, 0.0, 1e-9) << "k " << k << " member " << t;
          }
          for (int t = 2; t <= k; ++t)
            EXPECT_TRUE(cs[t - 1].stuck) << "k " << k << " weak " << weak_bonds << " ratio " << ratio << " breaks "
                                         << solver.stats().breaks << " rel " << solver.stats().releases;
        }
      }
    }
}

// cohesion capture: immobilised at the first touch of a wall or of a held particle, never released.
TEST(ContactSolver, CaptureOnTouch)
{
  const double m = 1e-12, beta = 3e-7, dt = 1e4 * m / beta;
  const double uf[3] = {1, 0, 0}, n[3] = {1, 0, 0};
  Particle held{1, m, beta, {0, 0, 0}}, mobile{2, m, beta, {1, 0, 0}}, a{3, m, beta, {1, 0, 0}},
      b{4, m, beta, {0, 0, 0}};
  std::vector<ParticleStep> ps = {stepOf(held, uf, ZERO, dt, true), stepOf(mobile, uf, ZERO, dt),
                                  stepOf(a, uf, ZERO, dt), stepOf(b, uf, ZERO, dt)};
  std::vector<ContactStep> cs = {wall(1, 1, 0, 0, CAPTURE), pair(2, 1, n, CAPTURE), pair(3, 4, n, CAPTURE)};
  ContactSolver::canonicalise(cs);
  ContactSolver solver;
  std::vector<ParticleResult> res;
  solver.solve(ps, cs, res);
  EXPECT_EQ(res[0].state, IMMOBILISED);
  EXPECT_EQ(res[0].captured_by, 2);  // the wall's type
  EXPECT_EQ(res[1].state, IMMOBILISED);
  EXPECT_EQ(res[1].captured_by, 1);  // held by particle 1
  EXPECT_EQ(res[2].state, MOBILE);   // two mobile particles do not stick
  EXPECT_EQ(res[3].state, MOBILE);
  // equal particles, one overtaking the other: they collide inelastically, momentum kept
  EXPECT_NEAR(res[2].v[0] + res[3].v[0], ps[2].A[0] + ps[3].A[0], 1e-12);
}

// The result does not depend on the order the contacts arrive in (MPI ranks, neighbour lists).
TEST(ContactSolver, IndependentOfInputOrder)
{
  const double m = 1e-12, beta = 3e-7, dt = 1.0 * m / beta;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<ParticleStep> ps;
  std::vector<ContactStep> cs;
  for (int t = 1; t <= 12; ++t) {
    Particle p{t, m, beta, {U(rng), U(rng), U(rng)}};
    const double uf[3] = {U(rng), 0, 0}, F[3] = {0, 0, -1e-7};
    ps.push_back(stepOf(p, uf, F, dt));
    cs.push_back(wall(t, 0, 0, -1, FIBRE, 0.3, 1e-8));
    if (t > 1) {
      double n[3] = {U(rng), U(rng), 0.1};
      const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (double &x : n) x /= l;
      cs.push_back(pair(t, t - 1, n, FRICTIONLESS, 0.5));
    }
  }
  std::vector<ContactStep> a = cs, b = cs;
  std::shuffle(b.begin(), b.end(), rng);
  ContactSolver::canonicalise(a);
  ContactSolver::canonicalise(b);
  ContactSolver s1, s2;
  std::vector<ParticleResult> r1, r2;
  s1.solve(ps, a, r1);
  s2.solve(ps, b, r2);
  for (size_t p = 0; p < ps.size(); ++p)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(r1[p].v[d], r2[p].v[d]);
}
