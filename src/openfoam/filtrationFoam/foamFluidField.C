#include "foamFluidField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "leastSquaresGrad.H"

const Foam::Enum<Foam::foamFluidField::interpolationType> Foam::foamFluidField::interpolationNames
({
    { interpolationType::cellPoint, "cellPoint" },
    { interpolationType::cellGradient, "cellGradient" },
});

Foam::foamFluidField::foamFluidField
(
    const volVectorField& U, const volScalarField& p, scalar rho,
    volScalarField& Ksp, volVectorField& F, volScalarField* deposit,
    interpolationType interpolation
)
:
    mesh_(U.mesh()), U_(U), p_(p), rho_(rho), Ksp_(Ksp), F_(F), deposit_(deposit),
    interpolation_(interpolation), cellSize_(Foam::cbrt(mesh_.V().field()))
{
    update();
}

void Foam::foamFluidField::update()
{
    if (interpolation_ == interpolationType::cellPoint)
    {
        Uint_.reset(new interpolationCellPoint<vector>(U_));
        pint_.reset(new interpolationCellPoint<scalar>(p_));
        return;
    }
    // least squares: exact for a linear field on any mesh, boundary values included
    gradU_.reset(new volTensorField(fv::leastSquaresGrad<vector>(mesh_).calcGrad(U_, "gradU")));
    gradp_.reset(new volVectorField(fv::leastSquaresGrad<scalar>(mesh_).calcGrad(p_, "gradp")));
}

long Foam::foamFluidField::locate(const Filtration::Vec3& x, long hint) const
{
    // walk from the hint cell across the face the point lies furthest beyond (face planes:
    // exact for convex cells with planar faces); leaving through a boundary face or a
    // non-convex cell that makes the walk cycle falls back to the cell octree
    const point pt(toPoint(x));
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    label c = (hint >= 0 && hint < mesh_.nCells()) ? label(hint) : -1;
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
        c = mesh_.isInternalFace(exit) ? (own[exit] == c ? nei[exit] : own[exit]) : -1;
    }
    return mesh_.findCell(pt);
}

Filtration::Vec3 Foam::foamFluidField::velocity(long cell, const Filtration::Vec3& x) const
{
    const point pt(toPoint(x));
    const vector u = interpolation_ == interpolationType::cellPoint ? Uint_->interpolate(pt, label(cell))
        : U_[cell] + ((pt - mesh_.C()[cell]) & gradU_()[cell]);
    return {u.x(), u.y(), u.z()};
}

double Foam::foamFluidField::pressure(long cell, const Filtration::Vec3& x) const
{
    const point pt(toPoint(x));
    const scalar pk = interpolation_ == interpolationType::cellPoint ? pint_->interpolate(pt, label(cell))
        : p_[cell] + ((pt - mesh_.C()[cell]) & gradp_()[cell]);
    return rho_*pk;                                                // kinematic -> Pa
}

void Foam::foamFluidField::localBounds(Filtration::Vec3& lo, Filtration::Vec3& hi) const
{
    const boundBox bb(mesh_.points(), false);      // this processor's part only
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

double Foam::foamFluidField::sphereOverlapFraction(long cell, const Filtration::Vec3& c, double r) const
{
    // stratified samples of the cell's bounding box that lie in the cell
    const boundBox bb(mesh_.points(), mesh_.cellPoints()[cell], false);
    const int n = 6;
    label inCell = 0, inBoth = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                const point s
                (
                    bb.min() + cmptMultiply(bb.span(), vector((i + 0.5)/n, (j + 0.5)/n, (k + 0.5)/n))
                );
                if (!mesh_.pointInCell(s, label(cell))) continue;
                ++inCell;
                if (magSqr(s - toPoint(c)) < r*r) ++inBoth;
            }
    return inCell ? scalar(inBoth)/inCell : 0.0;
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

void Foam::foamFluidField::setDeposit(long cell, double value)
{
    if (deposit_) (*deposit_)[cell] = value;
}
