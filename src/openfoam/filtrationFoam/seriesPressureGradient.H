/*---------------------------------------------------------------------------*\
    seriesPressureGradient: the cell pressure gradient that matches the face fluxes of pEqn.H
    where the momentum diagonal A = 1/rAU jumps (deposit or Darcy block edges).

    The faces carry 1/interp(A): across a face between resistances R_P and R_N the drop is two
    half cells in series, R_P d_P + R_N d_N. The face pressure that splits it that way is

        p_f = interp(p/K)/interp(1/K),   K = R + c      (linear interpolation weights)

    and the Gauss gradient with these face values gives each cell only its own half of every
    face drop. With the plain linear p_f a clear cell next to a deposit cell sees half the
    deposit's drop and gets tens of times the flux velocity. c (1e-9 of the largest diagonal)
    only keeps clear cells (R = 0) finite: between equal K, p_f is linear (Gauss linear).
\*---------------------------------------------------------------------------*/
#ifndef seriesPressureGradient_H
#define seriesPressureGradient_H

#include "volFields.H"

namespace Foam
{

//- grad p from the face values above; R the resistance [1/s], A the momentum diagonal [1/s]
tmp<volVectorField> seriesPressureGradient
(
    const volScalarField& p,
    const volScalarField& R,
    const volScalarField& A
);

}

#endif
