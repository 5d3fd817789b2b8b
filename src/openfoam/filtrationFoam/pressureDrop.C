#include "pressureDrop.H"
#include "flowDriver.H"
#include "Time.H"
#include "surfaceFields.H"

Foam::pressureDrop::pressureDrop(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    inlet_(-1),
    outlet_(-1),
    value_(0),
    superficialVelocity_(0)
{
    const bool hasIn = dict.found("inlet"), hasOut = dict.found("outlet");
    if (hasIn != hasOut)
    {
        FatalIOErrorInFunction(dict) << "pressureDrop: give both 'inlet' and 'outlet' patches, or neither"
            << exit(FatalIOError);
    }
    if (hasIn)
    {
        for (const char* key : {"inlet", "outlet"})
        {
            const word name(dict.get<word>(key));
            const label id = mesh.boundaryMesh().findPatchID(name);
            if (id < 0)
            {
                FatalIOErrorInFunction(dict) << "pressureDrop: " << key << " patch '" << name
                    << "' not found; patches: " << mesh.boundaryMesh().names() << exit(FatalIOError);
            }
            (word(key) == "inlet" ? inlet_ : outlet_) = id;
        }
    }
    if (Pstream::master())
    {
        const fileName dir(mesh.time().globalPath()/"postProcessing"/"pressureDrop"/mesh.time().timeName());
        mkDir(dir);
        file_.reset(new OFstream(dir/"pressureDrop.dat"));
        file_() << "# time  pressureDrop[Pa]  superficialVelocity[m/s]" << nl;
    }
}

Foam::scalar Foam::pressureDrop::patchAverage(const volScalarField& p, label patchi) const
{
    const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
    return gSum(p.boundaryField()[patchi]*magSf)/gSum(magSf);
}

Foam::scalar Foam::pressureDrop::measure
(
    const volScalarField& p,
    const volVectorField& U,
    const flowDriver& driver,
    const dimensionedScalar& rho
)
{
    scalar dpKinematic = driver.gradP()*driver.length();
    if (inlet_ >= 0) dpKinematic += patchAverage(p, inlet_) - patchAverage(p, outlet_);
    value_ = rho.value()*dpKinematic;
    superficialVelocity_ = driver.superficialVelocity(U);
    return value_;
}

Foam::scalar Foam::pressureDrop::update
(
    const volScalarField& p,
    const volVectorField& U,
    const flowDriver& driver,
    const dimensionedScalar& rho
)
{
    measure(p, U, driver, rho);
    return repeat();
}

Foam::scalar Foam::pressureDrop::repeat()
{
    if (file_.valid())
    {
        file_() << mesh_.time().timeName() << tab << value_ << tab << superficialVelocity_ << endl;
    }
    return value_;
}
