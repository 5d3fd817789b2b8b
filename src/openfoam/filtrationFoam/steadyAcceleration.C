#include "steadyAcceleration.H"
#include "SVD.H"

const Foam::Enum<Foam::steadyAcceleration::accelerationType> Foam::steadyAcceleration::typeNames
({
    { accelerationType::none, "none" },
    { accelerationType::anderson, "anderson" },
});

namespace
{
    // the history restarts when the residual exceeds this many times the smallest seen
    constexpr Foam::scalar restartGrowth = 10;
    // singular values of the Gram matrix below this fraction of the largest are dropped
    constexpr Foam::scalar minCondition = 1e-12;
    // a restart halves the pressure relaxation down to this (the plain iteration's 0.03)
    constexpr Foam::scalar minPRelaxation = 0.03;
}

Foam::steadyAcceleration::steadyAcceleration(const fvMesh& mesh, const dictionary& dict, scalar nu)
:
    mesh_(mesh),
    nu_(nu),
    type_(typeNames.getOrDefault("type", dict, accelerationType::none)),
    depth_(dict.getOrDefault<label>("depth", 20)),
    consistent_(dict.getOrDefault<bool>("consistent", true)),
    pRelaxation_(dict.getOrDefault<scalar>("pRelaxation", 0.7)),
    restarts_(0),
    gram_(max(depth_, 1), max(depth_, 1), Zero),
    bestResidual_(GREAT),
    residual_(GREAT)
{
    if (active() && depth_ < 1)
    {
        FatalIOErrorInFunction(dict) << "steadyAcceleration: depth must be at least 1, not " << depth_
            << exit(FatalIOError);
    }
    if (active() && !(pRelaxation_ > 0 && pRelaxation_ <= 1))
    {
        FatalIOErrorInFunction(dict) << "steadyAcceleration: pRelaxation must be in (0, 1], not "
            << pRelaxation_ << exit(FatalIOError);
    }
}

Foam::scalarField Foam::steadyAcceleration::pack
(
    const volVectorField& U, const volScalarField& p, const surfaceScalarField& phi, scalar gradP
) const
{
    const label nCells = mesh_.nCells();
    label n = 4*nCells + phi.primitiveField().size() + 1;
    forAll(phi.boundaryField(), patchi) n += phi.boundaryField()[patchi].size();

    scalarField x(n);
    label k = 0;
    for (const vector& u : U.primitiveField()) { x[k++] = u.x(); x[k++] = u.y(); x[k++] = u.z(); }
    for (const scalar v : p.primitiveField()) x[k++] = v;
    for (const scalar v : phi.primitiveField()) x[k++] = v;
    forAll(phi.boundaryField(), patchi)
    {
        for (const scalar v : phi.boundaryField()[patchi]) x[k++] = v;
    }
    x[k++] = gradP;
    return x;
}

void Foam::steadyAcceleration::unpack
(
    const scalarField& x, volVectorField& U, volScalarField& p, surfaceScalarField& phi, scalar& gradP
) const
{
    label k = 0;
    for (vector& u : U.primitiveFieldRef()) { u.x() = x[k++]; u.y() = x[k++]; u.z() = x[k++]; }
    for (scalar& v : p.primitiveFieldRef()) v = x[k++];
    for (scalar& v : phi.primitiveFieldRef()) v = x[k++];
    forAll(phi.boundaryField(), patchi)
    {
        for (scalar& v : phi.boundaryFieldRef()[patchi]) v = x[k++];
    }
    gradP = x[k++];
    U.correctBoundaryConditions();
    p.correctBoundaryConditions();
}

Foam::scalarField Foam::steadyAcceleration::weights(const scalarField& g) const
{
    // U and p each by V_i / (V sum of their mean square), so that both count alike
    const scalarField& V = mesh_.V().field();
    const label nCells = mesh_.nCells();
    const scalar Vsum = gSum(V);
    scalar u2 = 0, pm = 0;
    for (label i = 0; i < nCells; ++i)
    {
        u2 += V[i]*(sqr(g[3*i]) + sqr(g[3*i + 1]) + sqr(g[3*i + 2]));
        pm += V[i]*g[3*nCells + i];
    }
    reduce(u2, sumOp<scalar>());
    reduce(pm, sumOp<scalar>());
    pm /= Vsum;
    scalar p2 = 0;
    for (label i = 0; i < nCells; ++i) p2 += V[i]*sqr(g[3*nCells + i] - pm);
    reduce(p2, sumOp<scalar>());
    // a pressure all but uniform (a periodic channel: the driver's body force carries the drop)
    // is weighed by the viscous scale nu U_rms / L instead, L the domain's largest extent:
    // relative to its own tiny variance, round-off would dominate the norm
    const scalar L = cmptMax(mesh_.bounds().span());
    p2 = max(p2, sqr(nu_/L)*u2);

    scalarField w(g.size(), Zero);
    const scalar wu = u2 > VSMALL ? 1/u2 : 1/Vsum;
    const scalar wp = p2 > VSMALL ? 1/p2 : 1/Vsum;
    for (label i = 0; i < nCells; ++i)
    {
        w[3*i] = w[3*i + 1] = w[3*i + 2] = V[i]*wu;
        w[3*nCells + i] = V[i]*wp;
    }
    return w;
}

void Foam::steadyAcceleration::clear()
{
    dF_.clear();
    dG_.clear();
    bestResidual_ = GREAT;
}

void Foam::steadyAcceleration::restart()
{
    clear();
    fPrev_.clear();
    gPrev_.clear();
}

void Foam::steadyAcceleration::beginStep
(
    const volVectorField& U, const volScalarField& p, const surfaceScalarField& phi, scalar gradP
)
{
    if (active()) x_ = pack(U, p, phi, gradP);
}

Foam::scalar Foam::steadyAcceleration::dot(const scalarField& a, const scalarField& b) const
{
    return gSum(w_*a*b);
}

void Foam::steadyAcceleration::endStep
(
    volVectorField& U, volScalarField& p, surfaceScalarField& phi, scalar& gradP
)
{
    if (!active()) return;

    const scalarField g(pack(U, p, phi, gradP));
    const scalarField f(g - x_);
    if (w_.size() != g.size()) w_ = weights(g);    // fixed from the first step and each restart

    if (fPrev_.size() == f.size())
    {
        if (dF_.size() == depth_)
        {
            // drop the oldest difference and its row and column of the Gram matrix
            for (label j = 1; j < dF_.size(); ++j)
            {
                dF_[j - 1].transfer(dF_[j]);
                dG_[j - 1].transfer(dG_[j]);
                for (label i = 1; i < dF_.size(); ++i) gram_(i - 1, j - 1) = gram_(i, j);
            }
            dF_.resize(depth_ - 1);
            dG_.resize(depth_ - 1);
        }
        dF_.append(scalarField(f - fPrev_));
        dG_.append(scalarField(g - gPrev_));
        const label last = dF_.size() - 1;
        for (label j = 0; j <= last; ++j)
        {
            gram_(last, j) = gram_(j, last) = dot(dF_[last], dF_[j]);
        }
    }
    fPrev_ = f;
    gPrev_ = g;

    residual_ = sqrt(dot(f, f));
    if (residual_ > restartGrowth*bestResidual_)
    {
        // the combination or the step itself diverges (an unrelaxed pressure with plugged Darcy
        // cells): restart the history with the pressure relaxed twice as much
        clear();
        w_ = weights(g);
        ++restarts_;
        pRelaxation_ = max(0.5*pRelaxation_, minPRelaxation);
        Info<< "steadyAcceleration: residual " << residual_ << " grew tenfold: restart " << restarts_
            << ", pressure relaxation " << pRelaxation_ << nl;
    }
    bestResidual_ = min(bestResidual_, residual_);

    const label m = dF_.size();
    if (m == 0) return;

    // gamma = argmin || f - dF gamma ||_W by the pseudo-inverse of the Gram matrix
    scalarRectangularMatrix M(m, m);
    scalarField b(m);
    for (label i = 0; i < m; ++i)
    {
        for (label j = 0; j < m; ++j) M(i, j) = gram_(i, j);
        b[i] = dot(dF_[i], f);
    }
    const scalarRectangularMatrix Minv(SVD(M, minCondition).VSinvUt());

    scalarField x(g);
    for (label i = 0; i < m; ++i)
    {
        scalar gamma = 0;
        for (label j = 0; j < m; ++j) gamma += Minv(i, j)*b[j];
        x -= gamma*dG_[i];
    }
    unpack(x, U, p, phi, gradP);
}
