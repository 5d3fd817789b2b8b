/*---------------------------------------------------------------------------*\
Class
    Foam::flowDriver

Description
    Drives the flow through a streamwise-periodic domain by a uniform body force
    g_p = -(mean pressure gradient)/rho along `direction`:

        none               flow driven by boundary conditions only (g_p = 0)
        fixedFlowRate      after every time step the superficial velocity
                           U_s = integral(U . e dV) / V_box (V_box: the domain's bounding-box
                           volume, fibres included: U_s is the face velocity) is brought to `U`:
                           creeping flow is linear in g_p, so g_p, U, phi and p are scaled by
                           U/U_s together. With particle sources the scaling is a projection
                           onto the flow rate: it keeps the same steady state (U/U_s = 1 there)
                           and converges where a secant on U_s(g_p) diverged (the lagged
                           pseudo-transient response; Brinkman channel test). The flow rate is
                           held in the steady sense, which is
                           what creeping, quasi-steady filtration needs; a time-accurate flow
                           rate is set by inlet boundary conditions. (A per-corrector correction
                           as in fvOptions meanVelocityForce diverges once nu dt/dx^2 >> 1.)
        fixedPressureDrop  g_p = pressureDrop / (rho L), L the domain length along e

    Example (constant/filtrationProperties):
    \verbatim
    flowDriver
    {
        type         fixedFlowRate;   // none | fixedFlowRate | fixedPressureDrop
        direction    (1 0 0);
        U            1e-3;            // fixedFlowRate: superficial velocity [m/s]
        // pressureDrop 10;           // fixedPressureDrop: [Pa] over the domain length
    }
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef flowDriver_H
#define flowDriver_H

#include "volFields.H"
#include "Enum.H"
#include "IOdictionary.H"

namespace Foam
{

class flowDriver
{
public:
    enum class driverType { none, fixedFlowRate, fixedPressureDrop };
    static const Enum<driverType> driverNames;

private:
    const fvMesh& mesh_;
    driverType type_;
    vector dir_;
    scalar Utarget_;
    scalar gradP_;        // kinematic body force along dir_ [m/s2]
    scalar length_;       // domain length along dir_ [m]
    scalar boxVolume_;    // bounding-box volume [m3]

public:
    flowDriver
    (
        const fvMesh& mesh,
        const dictionary& dict,
        const dimensionedScalar& rho,
        const dimensionedScalar& nu
    );

    const word& typeName() const { return driverNames[type_]; }
    const vector& direction() const { return dir_; }
    scalar length() const { return length_; }

    //- Superficial velocity along the drive direction [m/s]
    scalar superficialVelocity(const volVectorField& U) const;

    //- Body force to add to the momentum equation [m/s2]
    dimensionedVector force() const;

    //- The kinematic body force along the direction [m/s2]
    scalar gradP() const { return gradP_; }

    //- Set the body force (part of the state an accelerated steady iteration combines)
    void setGradP(scalar gradP) { gradP_ = gradP; }

    //- fixedFlowRate, after a time step: meet the flow rate by scaling g_p, U, phi and p by U/U_s
    void endStep(volVectorField& U, volScalarField& p, surfaceScalarField& phi);

    //- fixedFlowRate, at write times: g_p to <time>/uniform/flowDriverProperties (read on restart)
    void write() const;

private:
    IOobject stateObject(IOobject::readOption r) const;
};

}

#endif
