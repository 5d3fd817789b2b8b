// Momentum: ddt(U) + div(phi U) - div(nu grad U) + (R_darcy + Ksp) U = -grad p + g_p e + F + fvOptions
// The viscous term is the Laplacian alone: at constant nu, div(nu (grad U)^T) = grad(nu div U) = 0.
// divDevReff's explicit form of that term carries the cell gradient's error (square-array drag
// +0.5 % on the O-grid, not converging with resolution; docs/filter_medium.md).
MRF.correctBoundaryVelocity(U);

const volScalarField resistance(darcy.R(rho, laminarTransport.nu()) + particleKsp);

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + MRF.DDt(U)
  - fvm::laplacian(turbulence->nuEff(), U)
  + fvm::Sp(resistance, U)
 ==
    driver.force() + particleForce + fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -seriesPressureGradient(p, resistance, UEqn.A()));   // pEqn.H's face-consistent gradient

    fvOptions.correct(U);
}
