#include "couplingHook.H"
#include "IOdictionary.H"
#include "Time.H"

const Foam::Enum<Foam::couplingHook::hookType> Foam::couplingHook::hookNames
({
    { hookType::none, "none" },
});

Foam::couplingHook::couplingHook(const fvMesh& mesh)
:
    type_
    (
        hookNames.get
        (
            "coupling",
            IOdictionary
            (
                IOobject("couplingProperties", mesh.time().constant(), mesh,
                         IOobject::MUST_READ, IOobject::NO_WRITE)
            )
        )
    )
{}
