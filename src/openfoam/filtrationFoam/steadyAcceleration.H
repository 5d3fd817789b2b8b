/*---------------------------------------------------------------------------*\
Class
    Foam::steadyAcceleration

Description
    Acceleration of the pseudo-transient iteration to a steady creeping flow.

    One pseudo-time step (momentum, pressure corrector, flow driver) is a fixed-point map
    x -> G(x) of the state x = (U, p, phi, g_p); at Re << 1 G is affine and its fixed point is the
    steady flow. The plain relaxed iteration (pressure relaxed by 0.03) converges slowly on fine
    meshes: 490 / 1218 / about 3300 steps at fibreCell resolution 16 / 32 / 64. Anderson
    acceleration (Walker & Ni, SIAM J. Numer. Anal. 49 (2011) 1715-1735; type II, undamped) keeps
    the last m residuals f_j = G(x_j) - x_j and images G(x_j) and takes

        gamma   = argmin || f_k - sum_j gamma_j (f_{j+1} - f_j) ||_W
        x_{k+1} = G(x_k) - sum_j gamma_j (G(x_{j+1}) - G(x_j))

    which on an affine map is GMRES on I - G. W weighs U and p by cell volume, each scaled by its
    mean square at the first step (and at each restart), p's at least (nu U_rms / L)^2; phi and
    g_p are combined but not weighed. The Gram matrix gains one row per step and is solved by its SVD pseudo-inverse
    (singular values below 1e-12 of the largest dropped); the history restarts when the residual
    grows tenfold above the smallest seen. Coefficients summing to one keep the flow rate of
    fixedFlowRate.

    The accelerated step is SIMPLEC (PIMPLE consistent) with the pressure relaxed by 0.7, not
    the plain iteration's 0.03, whose strong damping hides the modes Anderson needs to see
    (unrelaxed, 1.0, diverges in fibreArray's settle phase through plugged depot cells). Only the
    momentum relaxation (fvSolution, 0.97) enters the fixed point (Rhie-Chow face coefficient);
    it is kept, so the converged flow is that of the plain iteration (fibreCell: the same dp to
    2e-8). fibreCell 16 / 32 / 64: 67 / 91 / 151 steps against 490 / 1218 / 3351
    (tests/test_bench_steady_solve.py). Each restart halves the pressure relaxation (down to 0.03).

    Steady when the pressure drop and flow rate change by under steadyTolerance per step and the
    step's change of U and p (relative rms, residual()) is as small: consecutive accelerated
    pressure drops can agree before the flow has converged.

        none       the plain iteration
        anderson   depth m (`depth`, default 20); `consistent` (yes), `pRelaxation` (0.7)

    Used for a steady solve (steadyTolerance > 0, coupling none) and, with couplingProperties'
    steadyFlow > 0, for each solved coupling interval (restarted there: its sources changed);
    else a coupled run's flow takes one step an interval as fvSolution says.

    Example (constant/filtrationProperties):
    \verbatim
    steadyAcceleration { type anderson; depth 20; }
    \endverbatim
\*---------------------------------------------------------------------------*/

#ifndef steadyAcceleration_H
#define steadyAcceleration_H

#include "volFields.H"
#include "surfaceFields.H"
#include "Enum.H"
#include "DynamicList.H"
#include "scalarMatrices.H"

namespace Foam
{

class steadyAcceleration
{
public:
    enum class accelerationType { none, anderson };
    static const Enum<accelerationType> typeNames;

private:
    const fvMesh& mesh_;
    scalar nu_;                     // kinematic viscosity: the pressure's viscous scale
    accelerationType type_;
    label depth_;
    bool consistent_;
    scalar pRelaxation_;
    label restarts_;

    scalarField x_;                 // state before the current step
    scalarField fPrev_, gPrev_;     // residual and image of the previous step
    DynamicList<scalarField> dF_, dG_;
    scalarSquareMatrix gram_;       // <dF_i, dF_j>_W, one row added per step
    scalarField w_;                 // weights of the norm
    scalar bestResidual_;
    scalar residual_;

    //- The state (U, p, phi, g_p) as one vector
    scalarField pack(const volVectorField& U, const volScalarField& p, const surfaceScalarField& phi,
                     scalar gradP) const;
    void unpack(const scalarField& x, volVectorField& U, volScalarField& p, surfaceScalarField& phi,
                scalar& gradP) const;

    //- Weights of the norm (U and p by cell volume over their mean squares; phi, g_p not counted)
    scalarField weights(const scalarField& g) const;

    void clear();

    //- <a, b>_W summed over the ranks
    scalar dot(const scalarField& a, const scalarField& b) const;

public:
    steadyAcceleration(const fvMesh& mesh, const dictionary& dict, scalar nu);

    const word& typeName() const { return typeNames[type_]; }
    bool active() const { return type_ != accelerationType::none; }

    //- The accelerated step's pressure corrector: SIMPLEC (PIMPLE consistent) and its pressure
    //  relaxation factor, in place of fvSolution's for the plain iteration
    bool consistent() const { return consistent_; }
    scalar pRelaxation() const { return pRelaxation_; }

    //- Weighted norm of the last step's change, relative to the rms of U and p
    scalar residual() const { return residual_; }

    //- Forget the history (a new map: a coupled interval's new sources); weights kept
    void restart();

    //- Before a step: remember x_k
    void beginStep(const volVectorField& U, const volScalarField& p, const surfaceScalarField& phi,
                   scalar gradP);

    //- After the step (the fields hold G(x_k)): replace them by x_{k+1}
    void endStep(volVectorField& U, volScalarField& p, surfaceScalarField& phi, scalar& gradP);
};

}

#endif
