/* Deposit field from immobilised particles, for the porous solver's Darcy model.

     paper       depot = 1 in cells whose centre lies inside an immobilised particle, else 0
     continuous  solid fraction = sum over immobilised particles of the sphere-cell overlap
                 volume over the cell volume (capped at 1), for the Kozeny-Carman model
*/
#ifndef FILTRATION_DEPOSIT_FIELD_H
#define FILTRATION_DEPOSIT_FIELD_H

#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>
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

//- Deposit value of every cell touched by the immobilised particles (cells not listed: 0).
inline std::map<long, double> depositCells(const FluidField &fluid, const std::vector<Sphere> &stuck, DepositMode mode)
{
  std::map<long, double> value;
  for (const Sphere &s : stuck) {
    const Vec3 lo = {s.centre[0] - s.radius, s.centre[1] - s.radius, s.centre[2] - s.radius};
    const Vec3 hi = {s.centre[0] + s.radius, s.centre[1] + s.radius, s.centre[2] + s.radius};
    for (long c : fluid.cellsInBox(lo, hi)) {
      if (mode == DepositMode::paper) {
        const Vec3 m = fluid.cellCentre(c);
        double d2 = 0.0;
        for (int k = 0; k < 3; ++k) d2 += (m[k] - s.centre[k]) * (m[k] - s.centre[k]);
        if (d2 < s.radius * s.radius) value[c] = 1.0;
      } else {
        const double f = fluid.sphereOverlapFraction(c, s.centre, s.radius);
        if (f > 0.0) value[c] = std::min(1.0, value[c] + f);
      }
    }
  }
  return value;
}

}  // namespace Filtration

#endif
