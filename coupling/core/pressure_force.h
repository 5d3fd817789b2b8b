/* The fluid force on a particle besides its drag (docs/coupling.md, "Pressure force").

   The drag 3 pi mu d phi (<u>_S - v) uses the surface average of the undisturbed flow (the
   auxiliary-point average for large particles: Faxen's law, exact for quadratic flows). The
   undisturbed flow itself also pushes on the particle's volume:
       F_u = integral over the surface of sigma_u . n dS = V (-grad p + mu lap u) = rho_f V Du/Dt,
   which vanishes in creeping flow, where grad p = mu lap u. Models:

     none               F = 0
     paper              F = -A_hp sum_i (P_i - P_mean) n_i   (Eq. 22-24; auxiliary-point particles
                        only), P_i = p_i + r G.n_i the whole pressure at the point, the mean
                        gradient's part included: the pressure part alone, about -V mu lap u in
                        creeping flow, which makes large particles slip and pushes them off
                        stagnation points
     undisturbedStress  F = V <f>,  f = -grad p + mu lap u - G, the undisturbed flow's stress
                        divergence averaged over the auxiliary points in the fluid (the centre
                        sample for small particles or when none lies in the fluid): pressure and
                        viscous parts together, so about zero in creeping flow (the default)
   G is the mean pressure gradient a periodic case drives its flow with (rho g_p of fixedFlowRate),
   which the periodic pressure p does not hold. In `paper` it enters through the points like the
   rest of the pressure (so -V G exactly where sum n n^T = M/3 I, M a multiple of 24 or M = 6).

   Points of a particle touching a wall lie in the solid. In `paper` each such point takes the
   pressure of a linear field through the centre and its antipode, p(n) = 2 p_c - p(-n), so the
   pressure force stays -V grad p for linear fields; with both ends of a pair in the solid the
   pair counts p_c (no force).
*/
#ifndef FILTRATION_PRESSURE_FORCE_H
#define FILTRATION_PRESSURE_FORCE_H

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include "auxiliary_points.h"
#include "model_names.h"

namespace Filtration {

enum class PressureForce { none, paper, undisturbedStress };

inline const ModelNames<PressureForce> &pressureForceNames()
{
  static const ModelNames<PressureForce> names = {{"none", PressureForce::none},
                                                  {"paper", PressureForce::paper},
                                                  {"undisturbedStress", PressureForce::undisturbedStress}};
  return names;
}

//- Model by name; an unknown name throws, listing the valid ones.
inline PressureForce pressureForceFromName(const std::string &name)
{ return modelFromName(pressureForceNames(), name, "pressure force model", "models"); }

//- Eq. 22-24 on the auxiliary points: normals n_i with their antipodes (auxiliaryPointAntipodes),
//  pressures p_i where inFluid[i], the centre pressure pc, the mean gradient G (the pressure
//  r G.n_i it adds at point i, relative to the centre, goes into the same sum).
inline Vec3 paperPressureForce(double r, const std::vector<Vec3> &n, const std::vector<int> &antipode,
                               const std::vector<double> &p, const std::vector<char> &inFluid, double pc, const Vec3 &G)
{
  std::vector<double> whole(n.size());
  for (size_t i = 0; i < n.size(); ++i) {
    const double sampled = inFluid[i] ? p[i] : inFluid[antipode[i]] ? 2.0 * pc - p[antipode[i]] : pc;
    whole[i] = sampled + r * (G[0] * n[i][0] + G[1] * n[i][1] + G[2] * n[i][2]);
  }
  return auxiliaryPointPressureForce(r, n, whole);
}

//- V f: the stress divergence f sampled at the particle's centre alone.
inline Vec3 undisturbedStressForceAtCentre(double r, const Vec3 &f)
{
  const double V = 4.0 / 3.0 * M_PI * r * r * r;
  return {V * f[0], V * f[1], V * f[2]};
}

//- V <f>: the stress divergence f sampled at the points in the fluid, averaged.
inline Vec3 undisturbedStressForce(double r, const std::vector<Vec3> &f)
{
  const double V = 4.0 / 3.0 * M_PI * r * r * r;
  Vec3 F = {0.0, 0.0, 0.0};
  if (f.empty()) return F;
  for (const Vec3 &fi : f)
    for (int k = 0; k < 3; ++k) F[k] += V * fi[k] / f.size();
  return F;
}

}  // namespace Filtration

#endif
