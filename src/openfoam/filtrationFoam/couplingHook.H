/*---------------------------------------------------------------------------*\
Class
    Foam::couplingHook

Description
    Where the particle coupling layer is called, once per coupling interval, before the fluid
    step. Selected in constant/couplingProperties:

    \verbatim
    coupling     none;     // none: pure CFD solver
    \endverbatim

    The coupling layer (coupling/) fills the particle momentum source fields particleKsp
    (implicit, [1/s]) and particleForce (explicit, [m/s2]) and the deposit field of the Darcy
    model; with `none` they stay zero.
\*---------------------------------------------------------------------------*/

#ifndef couplingHook_H
#define couplingHook_H

#include "volFields.H"
#include "Enum.H"

namespace Foam
{

class couplingHook
{
public:
    enum class hookType { none };
    static const Enum<hookType> hookNames;

private:
    hookType type_;

public:
    explicit couplingHook(const fvMesh& mesh);

    const word& typeName() const { return hookNames[type_]; }
    bool active() const { return type_ != hookType::none; }

    //- Exchange with the particles before the fluid step at the current time
    void beforeFluidStep() {}
};

}

#endif
