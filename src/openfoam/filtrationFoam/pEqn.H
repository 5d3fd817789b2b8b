// Pressure correction (PISO/PIMPLE) with the face coefficient 1/interp(A) (Rhie & Chow's averaged
// coefficients): a face between a clear and a Darcy cell then carries two half cells of resistance in
// series, exact for 1D Darcy flow. The usual interp(rAU) is dominated by the clear side and lets the
// flow skip half a cell of resistance at each edge of a deposit or block.
const volScalarField A(UEqn.A());
volScalarField rAU(1.0/A);
const surfaceScalarField Af(fvc::interpolate(A));
surfaceScalarField rAUf("rAUf", 1.0/Af);
const volVectorField H(UEqn.H());
volVectorField HbyA(constrainHbyA(rAU*H, U, p));
surfaceScalarField phiHbyA
(
    "phiHbyA",
    rAUf*fvc::flux(H)
  + MRF.zeroFilter(rAUf*fvc::ddtCorr(U, phi))
);
{
    // non-coupled patches take the constrained HbyA's flux (fixed-value velocity patches)
    const surfaceScalarField phiHbyAb(fvc::flux(HbyA));
    forAll(phiHbyA.boundaryField(), patchi)
    {
        if (!phiHbyA.boundaryField()[patchi].coupled())
        {
            phiHbyA.boundaryFieldRef()[patchi] = phiHbyAb.boundaryField()[patchi];
        }
    }
}

MRF.makeRelative(phiHbyA);

if (p.needReference())
{
    adjustPhi(phiHbyA, U, p);
}

tmp<volScalarField> rAtU(rAU);
tmp<surfaceScalarField> rAtUf(rAUf);

if (consistentStep)   // PIMPLE consistent, or the accelerated steady step's own (filtrationFoam.C)
{
    rAtU = 1.0/max(1.0/rAU - UEqn.H1(), 0.1/rAU);
    rAtUf = 1.0/fvc::interpolate(1.0/rAtU());
    phiHbyA += (rAtUf() - rAUf)*fvc::snGrad(p)*mesh.magSf();
    HbyA -= (rAU - rAtU())*seriesPressureGradient(p, resistance, A);
}

if (pimple.nCorrPISO() <= 1)
{
    tUEqn.clear();
}

constrainPressure(p, U, phiHbyA, rAtU(), MRF);

while (pimple.correctNonOrthogonal())
{
    fvScalarMatrix pEqn
    (
        fvm::laplacian(rAtUf(), p) == fvc::div(phiHbyA)
    );

    pEqn.setReference(pRefCell, pRefValue);

    pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

    if (pimple.finalNonOrthogonalIter())
    {
        phi = phiHbyA - pEqn.flux();
    }
}

#include "continuityErrs.H"

if (accelerate) p.relax(acceleration.pRelaxation()); else p.relax();

U = HbyA - rAtU*seriesPressureGradient(p, resistance, A);
U.correctBoundaryConditions();
fvOptions.correct(U);

