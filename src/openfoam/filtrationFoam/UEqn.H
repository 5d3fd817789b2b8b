// Momentum: ddt(U) + div(phi U) - div(nu_eff grad U) + (R_darcy + Ksp) U = -grad p + g_p e + F + fvOptions
MRF.correctBoundaryVelocity(U);

const volScalarField resistance(darcy.R(rho, laminarTransport.nu()) + particleKsp);

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + MRF.DDt(U)
  + turbulence->divDevReff(U)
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
