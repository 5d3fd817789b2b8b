/* Deposit field from immobilised particles, for the porous solver's Darcy model.

     paper       depot = 1 in cells whose centre lies inside an immobilised particle, else 0
     continuous  solid fraction = sum over immobilised particles of the sphere-cell overlap
                 volume over the cell volume (capped at 1), for the Kozeny-Carman and van der
                 Hoef models; with darcy particleDrag also each deposit's own drag per cell
                 (depositDragCells)
*/
#ifndef FILTRATION_DEPOSIT_FIELD_H
#define FILTRATION_DEPOSIT_FIELD_H

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>
#include "bed_drag.h"
#include "fluid_field.h"

namespace Filtration {

enum class DepositMode { paper, continuous };

inline DepositMode depositModeFromName(const std::string &name)
{
  if (name == "paper") return DepositMode::paper;
  if (name == "continuous") return DepositMode::continuous;
  throw std::invalid_argument("unknown deposit mode '" + name + "'; valid modes: paper, continuous");
}

struct Sphere
{
  Vec3 centre;
  double radius;
};

using CellFractions = std::vector<std::pair<long, double>>;

//- Per sphere: the cells it overlaps on this rank and the fraction of each cell's volume inside it.
inline std::vector<CellFractions> sphereOverlaps(const FluidField &fluid, const std::vector<Sphere> &stuck)
{
  std::vector<CellFractions> out(stuck.size());
  for (size_t i = 0; i < stuck.size(); ++i) {
    const Sphere &s = stuck[i];
    const Vec3 lo = {s.centre[0] - s.radius, s.centre[1] - s.radius, s.centre[2] - s.radius};
    const Vec3 hi = {s.centre[0] + s.radius, s.centre[1] + s.radius, s.centre[2] + s.radius};
    for (long c : fluid.cellsInBox(lo, hi)) {
      const double f = fluid.sphereOverlapFraction(c, s.centre, s.radius);
      if (f > 0.0) out[i].push_back({c, f});
    }
  }
  return out;
}

//- Deposit value of every cell touched by the immobilised particles (cells not listed: 0);
//  continuous mode from the spheres' overlaps.
inline std::map<long, double> depositCells(const FluidField &fluid, const std::vector<Sphere> &stuck, DepositMode mode,
                                           const std::vector<CellFractions> &overlaps = {})
{
  std::map<long, double> value;
  if (mode == DepositMode::continuous) {
    const std::vector<CellFractions> computed = overlaps.empty() ? sphereOverlaps(fluid, stuck) : overlaps;
    for (const CellFractions &cells : computed)
      for (const auto &cf : cells) value[cf.first] = std::min(1.0, value[cf.first] + cf.second);
    return value;
  }
  for (const Sphere &s : stuck) {
    const Vec3 lo = {s.centre[0] - s.radius, s.centre[1] - s.radius, s.centre[2] - s.radius};
    const Vec3 hi = {s.centre[0] + s.radius, s.centre[1] + s.radius, s.centre[2] + s.radius};
    for (long c : fluid.cellsInBox(lo, hi)) {
      const Vec3 m = fluid.cellCentre(c);
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) d2 += (m[k] - s.centre[k]) * (m[k] - s.centre[k]);
      if (d2 < s.radius * s.radius) value[c] = 1.0;
    }
  }
  return value;
}

// The neighbourhood of a deposit for its solid fraction: a ball of this many radii
constexpr double neighbourhoodRadii = 6.0;

//- Each deposit's own resistance, beta_i / rho = 3 pi nu d F(phi_i) / (1 - phi_i) (bed_drag.h),
//  spread over its cells by volume: R_c = sum_i (beta_i / rho) f_ic / V_i [1/s]. phi_i is the
//  solid fraction of the ball of 3 radii around the deposit without the deposit itself, from the
//  raw deposit field (`solid`, cell -> fraction) taken as uniform in each cell; the part of the
//  ball on this rank. The sum of R_c V_c is then the deposits' drag whatever smoothing follows.
inline std::map<long, double> depositDragCells(const FluidField &fluid, const std::vector<Sphere> &stuck,
                                               const std::vector<CellFractions> &overlaps,
                                               const std::map<long, double> &solid, double nu)
{
  std::map<long, double> value;
  for (size_t i = 0; i < stuck.size(); ++i) {
    const Sphere &s = stuck[i];
    double own = 0.0;
    for (const auto &cf : overlaps[i]) own += cf.second * fluid.cellVolume(cf.first);
    if (own <= 0.0) continue;
    const double R = neighbourhoodRadii * s.radius;
    const Vec3 lo = {s.centre[0] - R, s.centre[1] - R, s.centre[2] - R};
    const Vec3 hi = {s.centre[0] + R, s.centre[1] + R, s.centre[2] + R};
    double ball = 0.0, inBall = 0.0;
    for (long c : fluid.cellsInBox(lo, hi)) {
      const double v = fluid.sphereOverlapFraction(c, s.centre, R) * fluid.cellVolume(c);
      if (v <= 0.0) continue;
      ball += v;
      const auto found = solid.find(c);
      if (found != solid.end()) inBall += v * found->second;
    }
    const double phi = ball > own ? std::min(0.9, std::max(0.0, (inBall - own) / (ball - own))) : 0.0;
    const double Vs = 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    const double beta = bedSphereResistance(nu, 2.0 * s.radius, phi);
    for (const auto &cf : overlaps[i]) value[cf.first] += beta * cf.second / Vs;
  }
  return value;
}

}  // namespace Filtration

#endif
