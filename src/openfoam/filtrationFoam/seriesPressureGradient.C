#include "seriesPressureGradient.H"
#include "linear.H"
#include "fvcSurfaceIntegrate.H"

Foam::tmp<Foam::volVectorField>
Foam::seriesPressureGradient
(
    const volScalarField& p,
    const volScalarField& R,
    const volScalarField& A
)
{
    const fvMesh& mesh = p.mesh();
    const dimensionedScalar c("c", R.dimensions(), 1e-9*gMax(A));
    const volScalarField rK(1.0/(R + c));
    const surfaceScalarField pf(linearInterpolate(rK*p)/linearInterpolate(rK));
    tmp<volVectorField> tgrad(fvc::surfaceIntegrate(mesh.Sf()*pf));
    tgrad.ref().rename("grad(" + p.name() + ')');
    tgrad.ref().correctBoundaryConditions();
    return tgrad;
}
