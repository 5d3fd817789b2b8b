#include "darcyResistance.H"

const Foam::Enum<Foam::darcyResistance::modelType> Foam::darcyResistance::modelNames
({
    { modelType::none, "none" },
    { modelType::depot, "depot" },
    { modelType::kozenyCarman, "kozenyCarman" },
});

Foam::darcyResistance::darcyResistance(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    model_(modelNames.get("model", dict)),
    C_(0),
    d_(0),
    phiMax_(0)
{
    if (model_ == modelType::none) return;

    word fieldName("depot");
    if (model_ == modelType::depot)
    {
        C_ = dict.getOrDefault<scalar>("C", 1e6);
        if (C_ < 0)
        {
            FatalIOErrorInFunction(dict) << "darcy: C = " << C_ << " must not be negative" << exit(FatalIOError);
        }
    }
    else
    {
        fieldName = "solidFraction";
        d_ = dict.get<scalar>("particleDiameter");
        phiMax_ = dict.getOrDefault<scalar>("maxSolidFraction", 0.95);
        if (d_ <= 0 || phiMax_ <= 0 || phiMax_ >= 1)
        {
            FatalIOErrorInFunction(dict)
                << "darcy kozenyCarman: particleDiameter (" << d_ << ") must be > 0 and "
                << "maxSolidFraction (" << phiMax_ << ") in (0, 1)" << exit(FatalIOError);
        }
    }
    field_.reset
    (
        new volScalarField
        (
            IOobject(fieldName, mesh.time().timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
            mesh
        )
    );
}

Foam::tmp<Foam::volScalarField> Foam::darcyResistance::R
(
    const dimensionedScalar& rho,
    const volScalarField& nu
) const
{
    tmp<volScalarField> tR
    (
        new volScalarField
        (
            IOobject("darcyR", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimless/dimTime, Zero)
        )
    );
    if (model_ == modelType::depot)
    {
        // grad(p)_Darcy = C depot u (paper), divided by rho for the kinematic equation
        tR.ref() = dimensionedScalar("C", dimDensity/dimTime, C_)*(*field_)/rho;
    }
    else if (model_ == modelType::kozenyCarman)
    {
        // nu/k with k = d^2 (1-phi)^3 / (180 phi^2)
        const volScalarField phi(min(max(*field_, scalar(0)), phiMax_));
        tR.ref() = 180*nu*sqr(phi)/(dimensionedScalar("d2", dimArea, sqr(d_))*pow3(1 - phi));
    }
    return tR;
}
