/*---------------------------------------------------------------------------*\
Class
    Foam::darcyResistance

Description
    Darcy resistance of deposited particles, as the kinematic coefficient
    R = mu/(k rho) [1/s] of the implicit momentum sink -R U:

        none          R = 0
        depot         R = C depot / rho,  grad(p)_Darcy = C depot u  (paper; C default 1e6 kg/(m3 s))
        kozenyCarman  R = nu / k,  k = d^2 (1 - phi)^3 / (180 phi^2),  phi = solidFraction,
                      capped at maxSolidFraction so a plugged cell stays finite

    Example (constant/filtrationProperties):
    \verbatim
    darcy
    {
        model            depot;      // none | depot | kozenyCarman
        C                1e6;        // depot: [kg/(m3 s)]
        // particleDiameter 5e-6;    // kozenyCarman: [m]
        // maxSolidFraction 0.95;    // kozenyCarman (default 0.95)
    }
    \endverbatim
    depot reads 0/depot, kozenyCarman reads 0/solidFraction (volScalarField, 0..1);
    the coupling layer overwrites them as particles deposit.
\*---------------------------------------------------------------------------*/

#ifndef darcyResistance_H
#define darcyResistance_H

#include "volFields.H"
#include "Enum.H"
#include "autoPtr.H"

namespace Foam
{

class darcyResistance
{
public:
    enum class modelType { none, depot, kozenyCarman };
    static const Enum<modelType> modelNames;

private:
    const fvMesh& mesh_;
    modelType model_;
    scalar C_;                    // depot coefficient [kg/(m3 s)]
    scalar d_;                    // Kozeny-Carman particle diameter [m]
    scalar phiMax_;               // Kozeny-Carman cap on the solid fraction
    autoPtr<volScalarField> field_;   // depot or solidFraction

public:
    darcyResistance(const fvMesh& mesh, const dictionary& dict);

    bool active() const { return model_ != modelType::none; }
    const word& modelName() const { return modelNames[model_]; }

    //- The deposit field the coupling layer writes (depot or solidFraction)
    volScalarField& field() { return *field_; }

    //- Kinematic resistance coefficient R [1/s]
    tmp<volScalarField> R(const dimensionedScalar& rho, const volScalarField& nu) const;
};

}

#endif
