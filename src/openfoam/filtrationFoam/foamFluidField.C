#include "foamFluidField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "leastSquaresGrad.H"
#include "wallPolyPatch.H"
#include "darcyResistance.H"
#include "seriesPressureGradient.H"

const Foam::Enum<Foam::foamFluidField::interpolationType> Foam::foamFluidField::interpolationNames
({
    { interpolationType::cellPoint, "cellPoint" },
    { interpolationType::cellGradient, "cellGradient" },
    { interpolationType::cellQuadratic, "cellQuadratic" },
    { interpolationType::streamFunction, "streamFunction" },
});

Foam::foamFluidField::foamFluidField
(
    const volVectorField& U, const volScalarField& p, scalar rho, const dimensionedScalar& nu,
    const flowDriver& driver, darcyResistance& darcy, volScalarField& Ksp, volVectorField& F,
    interpolationType interpolation, scalar depositSmoothing
)
:
    mesh_(U.mesh()), U_(U), p_(p), rho_(rho), nu_(nu), driver_(driver), darcy_(darcy), Ksp_(Ksp), F_(F),
    deposit_(darcy.active() ? &darcy.field() : nullptr),
    depositSmoothing_(depositSmoothing), rawDeposit_(mesh_.nCells(), 0),
    drag_(darcy.dragField()), rawDrag_(drag_ ? mesh_.nCells() : 0, 0),
    interpolation_(interpolation), emptyDir_(-1), midPlane_(0), cellSize_(cellSizes(mesh_)),
    wallFace_(mesh_.nCells(), -1),
    wallBoundaryFace_(mesh_.nFaces() - mesh_.nInternalFaces(), false)
{
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(patch)) continue;
        forAll(patch, i) wallBoundaryFace_[patch.start() + i - mesh_.nInternalFaces()] = true;
    }
    if (mesh_.nSolutionD() == 2)
    {
        const boundBox bb(mesh_.bounds());
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (mesh_.solutionD()[d] == -1)
            {
                emptyDir_ = d;
                midPlane_ = 0.5*(bb.min()[d] + bb.max()[d]);
            }
        }
    }
    // cells on a resting no-slip wall: their nearest such wall face
    const vectorField& Cf = mesh_.faceCentres();
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(patch) || gMax(mag(U_.boundaryField()[patch.index()])) > VSMALL) continue;
        forAll(patch, i)
        {
            const label f = patch.start() + i, c = patch.faceCells()[i], old = wallFace_[c];
            const point& C = mesh_.C()[c];
            if (old < 0 || magSqr(Cf[f] - C) < magSqr(Cf[old] - C)) wallFace_[c] = f;
        }
    }
    if (interpolation_ == interpolationType::streamFunction) psi_.reset(new streamFunction2D(U_));
    // built on first use, collectively (tetBasePtIs syncs across processor patches): build them
    // here on every rank, or the first rank to search a point alone would wait for the others
    (void)mesh_.tetBasePtIs();
    (void)mesh_.cellTree();
    update(false);
}

void Foam::foamFluidField::update(bool stressDivergence, bool darcyCoefficient, bool flowChanged)
{
    // collective (processor patches): every rank calls it with the same flag
    // the stress divergence depends on U, p, the driver's gradient and the resistances alone: a
    // frozen flow without feedback or new deposits keeps it (in singleFibre it was 16 % of the run)
    if (!stressDivergence) stress_.clear();
    else if (!stress_.valid() || flowChanged || stressInputsChanged_)
        stress_.reset(new volVectorField("couplingStress", undisturbedStress()));
    stressInputsChanged_ = false;
    if (darcyCoefficient && darcy_.active())
    {
        darcyR_ = darcy_.R(dimensionedScalar("rho", dimDensity, rho_), nuField())().primitiveField();
        // the deposits' load per deposit volume, h = rho R U / phi, smoothed like the deposit
        // field so that sum_i V_ic (K h)_c over the deposits is the Darcy force (K self-adjoint)
        loadDensity_.setSize(mesh_.nCells());
        forAll(loadDensity_, c)
        {
            const scalar phi = deposit(c);
            loadDensity_[c] = phi > 0 ? rho_*darcyR_[c]*U_[c]/phi : vector::zero;
        }
        if (depositSmoothing_ > 0)
        {
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                volScalarField hk
                (
                    IOobject("depositLoad", mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
                    mesh_, dimensionedScalar(dimless, Zero), deposit_->boundaryField().types()
                );
                smoothInto(hk, loadDensity_.component(k)(), false);
                loadDensity_.replace(k, hk.primitiveField());
            }
        }
    }
    // the interpolants depend on U, p and phi alone: a frozen flow keeps the first ones
    if (!flowChanged && (Uint_.valid() || gradU_.valid())) return;
    if (interpolation_ == interpolationType::cellPoint)
    {
        Uint_.reset(new interpolationCellPoint<vector>(U_));
        pint_.reset(new interpolationCellPoint<scalar>(p_));
        return;
    }
    // least squares: exact for a linear field on any mesh, boundary values included
    gradU_.reset(new volTensorField(fv::leastSquaresGrad<vector>(mesh_).calcGrad(U_, "gradU")));
    gradp_.reset(new volVectorField(fv::leastSquaresGrad<scalar>(mesh_).calcGrad(p_, "gradp")));
    if (psi_) psi_->update(mesh_.lookupObject<surfaceScalarField>("phi"));
    if (interpolation_ == interpolationType::cellQuadratic)
    {
        // grad(U)_ij = d_i u_j: column j is grad u_j, whose gradient is u_j's Hessian
        hessU_.setSize(vector::nComponents);
        for (direction j = 0; j < vector::nComponents; ++j)
        {
            volVectorField gj
            (
                IOobject("gradU" + Foam::name(j), mesh_.time().timeName(), mesh_),
                mesh_, dimensionedVector(gradU_().dimensions(), Zero), extrapolatedCalculatedFvPatchVectorField::typeName
            );
            for (direction i = 0; i < vector::nComponents; ++i)
            {
                gj.primitiveFieldRef().replace(i, gradU_().primitiveField().component(3*i + j));
            }
            gj.correctBoundaryConditions();
            hessU_.set(j, new volTensorField(fv::leastSquaresGrad<vector>(mesh_).calcGrad(gj, gj.name())));
        }
    }
}

Foam::tmp<Foam::volVectorField> Foam::foamFluidField::undisturbedStress() const
{
    // the solver's momentum terms (UEqn.H, pEqn.H) but inertia, Darcy and particle resistance
    const volScalarField resistance(darcy_.R(dimensionedScalar("rho", dimDensity, rho_), nuField()) + Ksp_);
    const volScalarField A(resistance + nu_/sqr(cellSizeField()));
    return fvc::laplacian(nu_, U_) - seriesPressureGradient(p_, resistance, A) + driver_.force();
}

Foam::tmp<Foam::volScalarField> Foam::foamFluidField::nuField() const
{
    return tmp<volScalarField>::New
    (
        IOobject("couplingNu", mesh_.time().timeName(), mesh_), mesh_, nu_
    );
}

Foam::tmp<Foam::volScalarField> Foam::foamFluidField::cellSizeField() const
{
    tmp<volScalarField> h
    (
        tmp<volScalarField>::New
        (
            IOobject("couplingCellSize", mesh_.time().timeName(), mesh_), mesh_,
            dimensionedScalar(dimLength, Zero), extrapolatedCalculatedFvPatchScalarField::typeName
        )
    );
    h.ref().primitiveFieldRef() = cellSize_;
    h.ref().correctBoundaryConditions();
    return h;
}

Foam::scalarField Foam::foamFluidField::cellSizes(const fvMesh& mesh)
{
    scalarField h(mesh.nCells(), GREAT);
    forAll(h, c)
    {
        const boundBox bb(mesh.points(), mesh.cellPoints()[c], false);
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (mesh.solutionD()[d] == 1) h[c] = min(h[c], bb.span()[d]);
        }
    }
    return h;
}

Filtration::Vec3 Foam::foamFluidField::velocity(long cell, const Filtration::Vec3& x) const
{
    const point pt(toPoint(x));
    if (interpolation_ == interpolationType::cellPoint)
    {
        const vector u = Uint_->interpolate(pt, label(cell));
        return {u.x(), u.y(), u.z()};
    }
    if (psi_ && psi_->has(cell))
    {
        const vector u = psi_->velocity(cell, pt);
        return {u.x(), u.y(), u.z()};
    }
    const vector u = gradientVelocity(label(cell), pt);
    return {u.x(), u.y(), u.z()};
}

void Foam::foamFluidField::walkAndSample(WalkSample* points, int n, bool withStress) const
{
    // the cellGradient path of walk, cellSize, velocity and stressDivergence, one call for all
    if (interpolation_ == interpolationType::cellPoint || psi_)
    {
        FluidField::walkAndSample(points, n, withStress);
        return;
    }
    const volVectorField* stress = withStress ? &computedStress() : nullptr;
    const label nCells = mesh_.nCells();
    if (cellFacesStart_.empty()) packWalkPlanes();
    // most points stay in their box cell, away from walls, with a linear reconstruction: that
    // test and gradientVelocity's first line inline here (the same arithmetic)
    const vectorField& C = mesh_.C();
    const tensorField& G = gradU_().primitiveField();
    const bool linear = hessU_.empty();
    for (int j = 0; j < n; ++j)
    {
        WalkSample& s = points[j];
        point pt(toPoint(s.x));
        const label hint = (s.cell >= 0 && s.cell < nCells) ? label(s.cell) : -1;
        const long c = hint >= 0 && inBox(hint, pt) ? hint : walkFrom(pt, hint, false);
        s.cell = c;
        if (c < 0) continue;
        s.size = cellSize_[c];
        const vector u = linear && wallFace_[c] < 0 ? U_[c] + ((pt - C[c]) & G[c]) : gradientVelocity(label(c), pt);
        s.u = {u.x(), u.y(), u.z()};
        if (withStress)
        {
            const vector f(rho_*(*stress)[label(c)]);
            s.f = {f.x(), f.y(), f.z()};
        }
    }
}

Foam::vector Foam::foamFluidField::gradientVelocity(label cell, const point& pt) const
{
    const point& C = mesh_.C()[cell];
    vector u = U_[cell] + ((pt - C) & gradU_()[cell]);
    const label f = wallFace_[cell];
    if (f < 0 && hessU_.size())
    {
        const vector dx(pt - C);
        for (direction j = 0; j < vector::nComponents; ++j) u[j] += 0.5*(dx & hessU_[j][cell] & dx);
    }
    if (f >= 0)
    {
        // between a resting no-slip wall and the cell centre: no slip and continuity give
        // u_t ~ d and u_n ~ d^2 in the wall distance d; scale the reconstruction at the centre's
        // distance d_C along the same normal accordingly (continuous at d = d_C)
        const vector n = -mesh_.faceAreas()[f]/mag(mesh_.faceAreas()[f]);     // into the fluid
        const point& Cf = mesh_.faceCentres()[f];
        const scalar dC = (C - Cf) & n, d = (pt - Cf) & n;
        if (dC > 0 && d < dC)
        {
            const scalar s = max(d, scalar(0))/dC;
            const vector uC = U_[cell] + ((pt + (dC - d)*n - C) & gradU_()[cell]);
            const scalar un = uC & n;
            u = (uC - un*n)*s + un*s*s*n;
        }
    }
    return u;
}

double Foam::foamFluidField::pressure(long cell, const Filtration::Vec3& x) const
{
    const point pt(toPoint(x));
    const scalar pk = interpolation_ == interpolationType::cellPoint ? pint_->interpolate(pt, label(cell))
        : p_[cell] + ((pt - mesh_.C()[cell]) & gradp_()[cell]);
    return rho_*pk;                                                // kinematic -> Pa
}

const Foam::volVectorField& Foam::foamFluidField::computedStress() const
{
    if (!stress_.valid())
    {
        FatalErrorInFunction << "stress divergence asked for but not computed (update(true))" << abort(FatalError);
    }
    return stress_();
}

Filtration::Vec3 Foam::foamFluidField::stressDivergence(long cell, const Filtration::Vec3&) const
{
    const vector f(rho_*computedStress()[label(cell)]);          // kinematic -> Pa/m
    return {f.x(), f.y(), f.z()};
}

Filtration::Vec3 Foam::foamFluidField::meanPressureGradient() const
{
    const vector G(-rho_*driver_.gradP()*driver_.direction());
    return {G.x(), G.y(), G.z()};
}

void Foam::foamFluidField::localBounds(Filtration::Vec3& lo, Filtration::Vec3& hi) const
{
    boundBox bb(mesh_.points(), false);            // this processor's part only
    if (emptyDir_ >= 0)                             // 2D: every point is taken on the mid-plane
    {
        bb.min()[emptyDir_] = -GREAT;
        bb.max()[emptyDir_] = GREAT;
    }
    lo = {bb.min().x(), bb.min().y(), bb.min().z()};
    hi = {bb.max().x(), bb.max().y(), bb.max().z()};
}

Filtration::Vec3 Foam::foamFluidField::cellCentre(long cell) const
{
    const point& c = mesh_.C()[cell];
    return {c.x(), c.y(), c.z()};
}

std::vector<long> Foam::foamFluidField::cellsInBox
(
    const Filtration::Vec3& lo, const Filtration::Vec3& hi
) const
{
    const labelList found(mesh_.cellTree().findBox(treeBoundBox(toPoint(lo), toPoint(hi))));
    return std::vector<long>(found.begin(), found.end());
}

void Foam::foamFluidField::addMomentumSource(long cell, double Ksp, const Filtration::Vec3& F)
{
    Ksp_[cell] += Ksp;
    F_[cell] += vector(F[0], F[1], F[2]);
}

void Foam::foamFluidField::addParticleSources(const Filtration::ParticleDrag* particles, int n, double rho)
{
    const scalarField& V = mesh_.V();
    for (int j = 0; j < n; ++j)
    {
        const Filtration::ParticleDrag& p = particles[j];
        if (p.cell < 0) continue;
        double Ksp;
        Filtration::Vec3 F;
        Filtration::particleSource(p, rho*V[p.cell], Ksp, F);
        Ksp_[p.cell] += Ksp;
        F_[p.cell] += vector(F[0], F[1], F[2]);
    }
}

void Foam::foamFluidField::clearMomentumSource()
{
    Ksp_ = dimensionedScalar(Ksp_.dimensions(), Zero);
    F_ = dimensionedVector(F_.dimensions(), Zero);
}

void Foam::foamFluidField::finishMomentumSource()
{
    // processor patches hold the neighbour cells' sources (collective)
    Ksp_.correctBoundaryConditions();
    F_.correctBoundaryConditions();
    stressInputsChanged_ = true;
}

void Foam::foamFluidField::clearDeposit()
{
    rawDeposit_ = 0;
}

void Foam::foamFluidField::setDeposit(long cell, double value)
{
    rawDeposit_[cell] = value;
}

void Foam::foamFluidField::finishDeposit()
{
    if (deposit_) smoothInto(*deposit_, rawDeposit_);
    stressInputsChanged_ = true;
}

double Foam::foamFluidField::deposit(long cell) const
{
    return deposit_ ? min((*deposit_)[cell], darcy_.maxSolidFraction() > 0 ? darcy_.maxSolidFraction() : 1.0) : 0.0;
}

void Foam::foamFluidField::clearDepositDrag()
{
    rawDrag_ = 0;
}

void Foam::foamFluidField::setDepositDrag(long cell, double value)
{
    rawDrag_[cell] = value;
}

void Foam::foamFluidField::finishDepositDrag()
{
    if (drag_) smoothInto(*drag_, rawDrag_);
    stressInputsChanged_ = true;
}

void Foam::foamFluidField::smoothInto(volScalarField& f, const scalarField& rawValues, bool nonNegative) const
{
    if (depositSmoothing_ <= 0)
    {
        f.primitiveFieldRef() = rawValues;
        f.correctBoundaryConditions();
        return;
    }
    volScalarField::Internal raw
    (
        IOobject("raw" + f.name(), mesh_.time().timeName(), mesh_), mesh_, dimensionedScalar(f.dimensions(), Zero)
    );
    raw.field() = rawValues;
    fvScalarMatrix smoothing
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), f)
      - fvm::laplacian(dimensionedScalar("l2", dimArea, sqr(depositSmoothing_)), f)
     ==
        raw
    );
    smoothing.solve();
    if (nonNegative) f.primitiveFieldRef() = max(f.primitiveField(), scalar(0));
    f.correctBoundaryConditions();
}
