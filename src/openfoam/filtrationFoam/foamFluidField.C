#include "foamFluidField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "leastSquaresGrad.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"
#include "darcyResistance.H"
#include "seriesPressureGradient.H"
#include "sphere_box_overlap.h"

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
    stress_.reset(stressDivergence ? new volVectorField("couplingStress", undisturbedStress()) : nullptr);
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

long Foam::foamFluidField::locate(const Filtration::Vec3& x, long hint) const
{
    // the walk from the hint, else from the point's seed cell, else the cell octree (a walk that
    // left through a boundary face or cycled in a non-convex cell)
    const long c = walk(x, hint);
    if (c >= 0) return c;
    point pt(toPoint(x));
    const label seed = seedCell(pt);
    const long s = seed >= 0 ? walkFrom(pt, seed, false) : -1;
    return s >= 0 ? s : mesh_.cellTree().findInside(toPoint(x));
}

Foam::label Foam::foamFluidField::seedCell(const point& pt) const
{
    if (mesh_.nCells() == 0) return -1;
    if (seedCells_.empty())
    {
        seedBox_ = boundBox(mesh_.points(), false);           // this rank's part
        const vector span = seedBox_.span();
        scalar volume = 1;
        label dims = 0;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (label(d) == emptyDir_ || span[d] <= 0) continue;
            volume *= span[d];
            ++dims;
        }
        // bins of equal sides, about four cells each
        const scalar side = dims > 0 ? Foam::pow(volume*4/mesh_.nCells(), 1.0/dims) : 1;
        label bins = 1;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            const bool along = label(d) != emptyDir_ && span[d] > 0;
            seedBins_[d] = along ? max(label(1), label(span[d]/side + 0.5)) : 1;
            bins *= seedBins_[d];
        }
        seedCells_.setSize(bins, -1);
        forAll(mesh_.C(), c)
        {
            const label b = seedBin(mesh_.C()[c]);
            if (seedCells_[b] < 0) seedCells_[b] = c;
        }
        // bins without a centre (cells longer than a bin along some direction, holes in the
        // mesh) take a neighbour's: a sweep each way along each direction fills them all
        label stride = 1;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            const label n = seedBins_[d];
            forAll(seedCells_, b)
            {
                const label i = (b/stride) % n;
                if (i > 0 && seedCells_[b] < 0) seedCells_[b] = seedCells_[b - stride];
            }
            for (label b = seedCells_.size() - 1; b >= 0; --b)
            {
                const label i = (b/stride) % n;
                if (i < n - 1 && seedCells_[b] < 0) seedCells_[b] = seedCells_[b + stride];
            }
            stride *= n;
        }
    }
    return seedCells_[seedBin(pt)];
}

Foam::label Foam::foamFluidField::seedBin(const point& pt) const
{
    label index = 0;                                 // clamped: points outside the box use its edge bins
    for (direction d = vector::nComponents; d-- > 0;)
    {
        const scalar span = seedBox_.span()[d];
        const label i = span > 0
            ? min(seedBins_[d] - 1, max(label(0), label((pt[d] - seedBox_.min()[d])/span*seedBins_[d])))
            : 0;
        index = index*seedBins_[d] + i;
    }
    return index;
}

long Foam::foamFluidField::walk(const Filtration::Vec3& x, long hint) const
{
    point pt(toPoint(x));
    return walkFrom(pt, (hint >= 0 && hint < mesh_.nCells()) ? label(hint) : -1, false);
}

long Foam::foamFluidField::walkAcross(Filtration::Vec3& x, long hint) const
{
    point pt(toPoint(x));
    const long c = walkFrom(pt, (hint >= 0 && hint < mesh_.nCells()) ? label(hint) : -1, true);
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (label(d) != emptyDir_) x[d] = pt[d];
    }
    return c;
}

long Foam::foamFluidField::walkFrom(point& pt, label c, bool acrossCyclics) const
{
    // walk from cell c across the face the point lies furthest beyond (face planes: exact for
    // convex cells with planar faces); beyondWall when it leaves through a wall face, -1 through
    // another boundary face (a processor cut; a periodic side unless acrossCyclics) or when it
    // cycles. Across a translational cyclic face the point moves by the partner face's offset.
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    for (int step = 0; c >= 0 && step < maxWalk_; ++step)
    {
        label exit = -1;
        scalar furthest = 0;
        for (const label f : mesh_.cells()[c])
        {
            const scalar side = ((pt - Cf[f]) & Sf[f])*(own[f] == c ? 1 : -1);
            if (side <= 0) continue;                // inside this face's plane: no root needed
            const scalar beyond = side/mag(Sf[f]);
            if (beyond > furthest)
            {
                furthest = beyond;
                exit = f;
            }
        }
        if (exit < 0) return c;
        if (mesh_.isInternalFace(exit))
        {
            c = own[exit] == c ? nei[exit] : own[exit];
            continue;
        }
        if (wallBoundaryFace_[exit - mesh_.nInternalFaces()]) return beyondWall;
        const polyPatch& patch = mesh_.boundaryMesh()[mesh_.boundaryMesh().whichPatch(exit)];
        if (!acrossCyclics || !isA<cyclicPolyPatch>(patch)) return -1;
        const cyclicPolyPatch& cyclic = refCast<const cyclicPolyPatch>(patch);
        if (!cyclic.parallel()) return -1;           // rotational: not carried
        const cyclicPolyPatch& partner = cyclic.neighbPatch();
        const label i = exit - cyclic.start();
        pt += Cf[partner.start() + i] - Cf[exit];
        c = partner.faceCells()[i];
    }
    return -1;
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
    return {u.x(), u.y(), u.z()};
}

double Foam::foamFluidField::pressure(long cell, const Filtration::Vec3& x) const
{
    const point pt(toPoint(x));
    const scalar pk = interpolation_ == interpolationType::cellPoint ? pint_->interpolate(pt, label(cell))
        : p_[cell] + ((pt - mesh_.C()[cell]) & gradp_()[cell]);
    return rho_*pk;                                                // kinematic -> Pa
}

Filtration::Vec3 Foam::foamFluidField::stressDivergence(long cell, const Filtration::Vec3&) const
{
    if (!stress_.valid())
    {
        FatalErrorInFunction << "stress divergence asked for but not computed (update(true))" << abort(FatalError);
    }
    const vector f(rho_*stress_()[label(cell)]);                 // kinematic -> Pa/m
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

const std::vector<Foam::FixedList<float, 3>>& Foam::foamFluidField::overlapSamples(label cell) const
{
    // n^3 points of the cell's bounding box that lie in the cell; 2D: n^2 on the mid-plane (the
    // depth is integrated exactly, sphereOverlapFraction)
    auto found = overlapSamples_.find(cell);
    if (found != overlapSamples_.end()) return found->second;
    const boundBox bb(mesh_.points(), mesh_.cellPoints()[cell], false);
    const int n = emptyDir_ >= 0 ? 12 : 6;
    std::vector<FixedList<float, 3>> samples;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < (emptyDir_ >= 0 ? 1 : n); ++k)
            {
                vector w((i + 0.5)/n, (j + 0.5)/n, (k + 0.5)/n);
                if (emptyDir_ >= 0)                 // (i, j) over the two solution directions
                {
                    const direction a = emptyDir_ == 0 ? 1 : 0, b = emptyDir_ == 2 ? 1 : 2;
                    w = vector::zero;
                    w[a] = (i + 0.5)/n;
                    w[b] = (j + 0.5)/n;
                    w[emptyDir_] = 0.5;
                }
                const point s(bb.min() + cmptMultiply(bb.span(), w));
                if (mesh_.pointInCell(s, cell)) samples.push_back({float(s.x()), float(s.y()), float(s.z())});
            }
    return overlapSamples_.emplace(cell, std::move(samples)).first->second;
}

double Foam::foamFluidField::sphereOverlapFraction(long cell, const Filtration::Vec3& c, double r) const
{
    // the fraction of the cell's in-cell samples inside the sphere; a cell whose bounding box lies
    // wholly inside (outside) the sphere is 1 (0) without sampling. The centre keeps its depth
    // coordinate (not folded): a periodic image beyond the slab adds only its part inside.
    const boundBox bb(mesh_.points(), mesh_.cellPoints()[cell], false);
    const point x(c[0], c[1], c[2]);
    scalar near = 0, far = 0;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar lo = bb.min()[d] - x[d], hi = bb.max()[d] - x[d];
        near += lo > 0 ? lo*lo : hi < 0 ? hi*hi : 0;
        far += max(lo*lo, hi*hi);
    }
    if (near >= r*r) return 0.0;
    if (far <= r*r) return 1.0;
    const scalar Vc = mesh_.V()[cell];
    if (mag(bb.volume() - Vc) < 1e-9*Vc)      // the cell is its bounding box: exact (a 2D slab's too)
    {
        const Filtration::Vec3 lo{bb.min().x(), bb.min().y(), bb.min().z()}, hi{bb.max().x(), bb.max().y(), bb.max().z()};
        return min(1.0, Filtration::sphereBoxVolume(lo, hi, c, r)/Vc);
    }
    if (emptyDir_ < 0 && 2*r < cmptMin(bb.span())) return smallSphereOverlap(cell, bb, x, r);
    const auto& samples = overlapSamples(cell);
    if (samples.empty()) return 0.0;
    scalar inside = 0;
    for (const auto& s : samples)
    {
        vector e(s[0] - x[0], s[1] - x[1], s[2] - x[2]);
        if (emptyDir_ < 0)
        {
            inside += magSqr(e) < r*r;
            continue;
        }
        // 2D: the sphere's chord through the sample's line across the depth, clipped to the slab
        e[emptyDir_] = 0;
        const scalar h2 = r*r - magSqr(e);
        if (h2 <= 0) continue;
        const scalar h = Foam::sqrt(h2), z = x[emptyDir_];
        const scalar zlo = bb.min()[emptyDir_], zhi = bb.max()[emptyDir_];
        inside += max(scalar(0), min(z + h, zhi) - max(z - h, zlo))/(zhi - zlo);
    }
    return inside/samples.size();
}

double Foam::foamFluidField::smallSphereOverlap(label cell, const boundBox& bb, const point& x, scalar r) const
{
    // a sphere smaller than its (not box-shaped) cell: exact when it lies inside the convex cell,
    // else n^3 samples of its intersection with the cell's bounding box (the cell's own 6^3
    // samples lose such spheres: d = h/2 kept 0.96 of their volume; the sphere-aligned grid is
    // biased by the rim's quantisation, +0.8 % of a whole sphere at n = 12)
    const scalar Vs = 4.0/3.0*constant::mathematical::pi*pow3(r), Vc = mesh_.V()[cell];
    bool inside = true;
    for (const label f : mesh_.cells()[cell])
    {
        const vector n = (mesh_.faceOwner()[f] == cell ? 1 : -1)*mesh_.faceAreas()[f]/mag(mesh_.faceAreas()[f]);
        if (((mesh_.faceCentres()[f] - x) & n) < r) { inside = false; break; }
    }
    if (inside) return Vs/Vc;
    const boundBox box(max(bb.min(), x - vector::uniform(r)), min(bb.max(), x + vector::uniform(r)));
    const int n = 12;
    label count = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                const point s(box.min() + cmptMultiply(box.span(), vector((i + 0.5)/n, (j + 0.5)/n, (k + 0.5)/n)));
                count += magSqr(s - x) < r*r && mesh_.pointInCell(s, cell);
            }
    return min(1.0, scalar(count)/(n*n*n)*box.volume()/Vc);
}

void Foam::foamFluidField::addMomentumSource(long cell, double Ksp, const Filtration::Vec3& F)
{
    Ksp_[cell] += Ksp;
    F_[cell] += vector(F[0], F[1], F[2]);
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
