#include "foamFluidField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"

Foam::foamFluidField::foamFluidField
(
    const volVectorField& U, const volScalarField& p, scalar rho,
    volScalarField& Ksp, volVectorField& F, volScalarField* deposit
)
:
    mesh_(U.mesh()), U_(U), p_(p), rho_(rho), Ksp_(Ksp), F_(F), deposit_(deposit)
{
    update();
}

void Foam::foamFluidField::update()
{
    Uint_.reset(new interpolationCellPoint<vector>(U_));
    pint_.reset(new interpolationCellPoint<scalar>(p_));
}

long Foam::foamFluidField::locate(const Filtration::Vec3& x, long hint) const
{
    const point pt(toPoint(x));
    if (hint >= 0 && hint < mesh_.nCells() && mesh_.pointInCell(pt, label(hint))) return hint;
    return mesh_.findCell(pt);
}

Filtration::Vec3 Foam::foamFluidField::velocity(long cell, const Filtration::Vec3& x) const
{
    const vector u = Uint_->interpolate(toPoint(x), label(cell));
    return {u.x(), u.y(), u.z()};
}

double Foam::foamFluidField::pressure(long cell, const Filtration::Vec3& x) const
{
    return rho_*pint_->interpolate(toPoint(x), label(cell));     // kinematic -> Pa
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
