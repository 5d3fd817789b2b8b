/* Stokes drag of a sphere in a random array at solid fraction phi, over 3 pi mu d U_s (U_s the
   superficial velocity): van der Hoef, Beetstra & Kuipers (2005), J. Fluid Mech. 528, 233-254,
   fitted to lattice-Boltzmann simulations of random arrays (phi 0.01-0.6):

     F(phi) = 10 phi / (1 - phi)^2 + (1 - phi)^2 (1 + 1.5 sqrt(phi)),   F(0) = 1 (Stokes)

   A bed of such spheres: -grad p = n 3 pi mu d U_s F / (1 - phi), so each sphere resists the
   superficial flow with beta = 3 pi mu d F / (1 - phi).
*/
#ifndef FILTRATION_BED_DRAG_H
#define FILTRATION_BED_DRAG_H

#include <cmath>

namespace Filtration {

inline double vanDerHoefDrag(double phi)
{
  return 10.0 * phi / ((1.0 - phi) * (1.0 - phi)) + (1.0 - phi) * (1.0 - phi) * (1.0 + 1.5 * std::sqrt(phi));
}

//- beta / rho_f of a deposited sphere [m3/s]: its share of the bed's resistance to U_s
inline double bedSphereResistance(double nu, double diameter, double phi)
{
  return 3.0 * M_PI * nu * diameter * vanDerHoefDrag(phi) / (1.0 - phi);
}

}  // namespace Filtration

#endif
