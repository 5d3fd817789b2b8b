#include "flowDriver.H"
#include "fvc.H"

const Foam::Enum<Foam::flowDriver::driverType> Foam::flowDriver::driverNames
({
    { driverType::none, "none" },
    { driverType::fixedFlowRate, "fixedFlowRate" },
    { driverType::fixedPressureDrop, "fixedPressureDrop" },
});

Foam::flowDriver::flowDriver
(
    const fvMesh& mesh,
    const dictionary& dict,
    const dimensionedScalar& rho,
    const dimensionedScalar& nu
)
:
    mesh_(mesh),
    type_(driverNames.get("type", dict)),
    dir_(1, 0, 0),
    Utarget_(0),
    gradP_(0),
    length_(0),
    boxVolume_(0)
{
    dir_ = type_ == driverType::none ? dict.getOrDefault<vector>("direction", dir_) : dict.get<vector>("direction");
    if (mag(dir_) < SMALL)
    {
        FatalIOErrorInFunction(dict) << "flowDriver: direction must not be zero" << exit(FatalIOError);
    }
    dir_ /= mag(dir_);
    const boundBox& bb = mesh.bounds();
    const vector span = bb.span();
    length_ = mag(cmptMultiply(span, dir_));
    boxVolume_ = span.x()*span.y()*span.z();

    if (type_ == driverType::none)
    {
        return;
    }
    else if (type_ == driverType::fixedFlowRate)
    {
        Utarget_ = dict.get<scalar>("U");
        // start from the body force of the current mean flow state: zero, corrected each step
        // slot flow between walls a distance h apart: U_s = g h^2/(12 nu); walls and fibres
        // elsewhere only lower it. nu is read from transportProperties by the caller.
        scalar h = GREAT;
        for (Foam::direction d = 0; d < vector::nComponents; ++d)
        {
            if (mag(dir_[d]) < 0.5 && span[d] > SMALL && mesh.geometricD()[d] > 0) h = min(h, span[d]);
        }
        gradP_ = Utarget_*12*nu.value()/sqr(h);   // first guess: at most the needed force
        // a restart continues from the force written with the fields
        const IOdictionary saved(stateObject(IOobject::READ_IF_PRESENT));
        if (saved.found("gradP")) gradP_ = saved.get<scalar>("gradP");
    }
    else
    {
        const scalar dp = dict.get<scalar>("pressureDrop");
        gradP_ = dp/(rho.value()*length_);
    }
}

Foam::IOobject Foam::flowDriver::stateObject(IOobject::readOption r) const
{
    const Time& runTime = mesh_.time();
    return IOobject("flowDriverProperties", runTime.timeName(), "uniform", runTime, r, IOobject::NO_WRITE, false);
}

void Foam::flowDriver::write() const
{
    if (type_ != driverType::fixedFlowRate || !mesh_.time().writeTime()) return;
    IOdictionary state(stateObject(IOobject::NO_READ));
    state.add("gradP", gradP_);
    state.regIOobject::writeObject(IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true);
}

Foam::scalar Foam::flowDriver::superficialVelocity(const volVectorField& U) const
{
    return gSum((U.primitiveField() & dir_)*mesh_.V().field())/boxVolume_;
}

Foam::dimensionedVector Foam::flowDriver::force() const
{
    return dimensionedVector("flowDriverForce", dimVelocity/dimTime, gradP_*dir_);
}

void Foam::flowDriver::endStep(volVectorField& U, volScalarField& p, surfaceScalarField& phi)
{
    if (type_ != driverType::fixedFlowRate) return;

    // Creeping flow driven by g_p alone is linear in g_p: scaling g_p, U, phi and p together by
    // U/U_s keeps every equation satisfied as well as before and meets the flow rate now.
    const scalar Us = superficialVelocity(U);
    if (mag(Us) < VSMALL) return;
    const scalar ratio = Utarget_/Us;
    gradP_ *= ratio;
    U.primitiveFieldRef() *= ratio;
    U.correctBoundaryConditions();
    phi *= ratio;
    p *= ratio;
}
