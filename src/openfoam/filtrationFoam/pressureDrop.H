/*---------------------------------------------------------------------------*\
Class
    Foam::pressureDrop

Description
    Inlet-outlet pressure drop [Pa], written every time step to
    postProcessing/pressureDrop/<startTime>/pressureDrop.dat (time, dp, U_s):

        dp = rho [ (p_inlet - p_outlet) + g_p L ]

    with area-averaged kinematic pressures on the optional `inlet` and `outlet` patches and the
    flow driver's body force g_p over the domain length L (periodic domains).

    Example (constant/filtrationProperties):
    \verbatim
    pressureDrop { inlet inlet; outlet outlet; }   // or {} for a periodic domain
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef pressureDrop_H
#define pressureDrop_H

#include "volFields.H"
#include "OFstream.H"
#include "autoPtr.H"

namespace Foam
{

class flowDriver;

class pressureDrop
{
    const fvMesh& mesh_;
    label inlet_;
    label outlet_;
    autoPtr<OFstream> file_;
    scalar value_;
    scalar superficialVelocity_;

    scalar patchAverage(const volScalarField& p, label patchi) const;

public:
    pressureDrop(const fvMesh& mesh, const dictionary& dict);

    //- Evaluate and write one line; returns dp [Pa]
    scalar update(const volScalarField& p, const volVectorField& U, const flowDriver& driver,
                  const dimensionedScalar& rho);

    //- update's values without writing them (a pseudo step within an interval, steadyFlow)
    scalar measure(const volScalarField& p, const volVectorField& U, const flowDriver& driver,
                   const dimensionedScalar& rho);

    //- The flow did not change since the last update (not solved): write its line again at this
    //  time, nothing evaluated (no reductions over the ranks); returns dp [Pa]
    scalar repeat();

    scalar value() const { return value_; }
    //- superficial velocity at the last update [m/s]
    scalar superficialVelocity() const { return superficialVelocity_; }
};

}

#endif
