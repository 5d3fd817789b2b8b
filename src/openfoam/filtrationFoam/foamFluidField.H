/*---------------------------------------------------------------------------*\
Class
    Foam::foamFluidField

Description
    The OpenFOAM side of the coupling: implements Filtration::FluidField (coupling/core) on the
    solver's mesh and fields. Velocity and pressure are interpolated cell-point to the query
    position; momentum sources go to particleKsp / particleForce, deposits to the Darcy model's
    field. Particles are located by their last cell first, then by the mesh's cell octree.
\*---------------------------------------------------------------------------*/

#ifndef foamFluidField_H
#define foamFluidField_H

#include "fvCFD.H"
#include "interpolationCellPoint.H"
#include "fluid_field.h"

namespace Foam
{

class foamFluidField : public Filtration::FluidField
{
    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& p_;
    const scalar rho_;
    volScalarField& Ksp_;
    volVectorField& F_;
    volScalarField* deposit_;
    autoPtr<interpolationCellPoint<vector>> Uint_;
    autoPtr<interpolationCellPoint<scalar>> pint_;

    static point toPoint(const Filtration::Vec3& x) { return point(x[0], x[1], x[2]); }

public:
    foamFluidField
    (
        const volVectorField& U, const volScalarField& p, scalar rho,
        volScalarField& Ksp, volVectorField& F, volScalarField* deposit
    );

    //- Interpolate from the current fields (call once per coupling interval)
    void update();

    long locate(const Filtration::Vec3& x, long hint) const override;
    Filtration::Vec3 velocity(long cell, const Filtration::Vec3& x) const override;
    double pressure(long cell, const Filtration::Vec3& x) const override;
    double cellVolume(long cell) const override { return mesh_.V()[cell]; }
    double cellSize(long cell) const override { return Foam::cbrt(mesh_.V()[cell]); }
    Filtration::Vec3 cellCentre(long cell) const override;
    long nCells() const override { return mesh_.nCells(); }
    void localBounds(Filtration::Vec3& lo, Filtration::Vec3& hi) const override;
    double density() const override { return rho_; }
    std::vector<long> cellsInBox(const Filtration::Vec3& lo, const Filtration::Vec3& hi) const override;
    double sphereOverlapFraction(long cell, const Filtration::Vec3& c, double r) const override;
    void addMomentumSource(long cell, double Ksp, const Filtration::Vec3& F) override;
    void clearMomentumSource() override;
    void setDeposit(long cell, double value) override;
};

}

#endif
