/* Material-pair parameters of the plugin's contact models, read through LIGGGHTS'
   property/global mechanism (peratomtypepair matrices). LIGGGHTS stops with an error naming the
   property when a deck does not define it, and when a value is outside its physical range.

   elasticity (E_pw, E_pp in [0, 1]): normal elasticity of impacts, paper Eq. 16 and Eq. 20.
       fix m1 all property/global elasticity peratomtypepair 2 0.0 0.0 0.0 0.0
   (LIGGGHTS' own coefficientRestitution demands > 0.05, which rules out the paper's usual
   fully inelastic fibre impact E = 0.)
*/
#ifndef FILTRATION_MODEL_PROPERTIES_H
#define FILTRATION_MODEL_PROPERTIES_H

#include "global_properties.h"

namespace Filtration {

inline MatrixProperty *createElasticity(PropertyRegistry &registry, const char *caller, bool sanity_checks)
{
  return MODEL_PARAMS::createPerTypePairProperty(registry, "elasticity", caller, sanity_checks, 0.0, 1.0);
}

}  // namespace Filtration

#endif
