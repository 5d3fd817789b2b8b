/*---------------------------------------------------------------------------*\
Class
    Foam::foamFluidField

Description
    The OpenFOAM side of the coupling: implements Filtration::FluidField (coupling/core) on the
    solver's mesh and fields. Velocity and pressure at a query position come from one of
      cellPoint:     OpenFOAM's interpolationCellPoint (linear on the cell's tetrahedra of the
                     cell-point values; continuous across faces);
      cellGradient:  the cell value plus its least-squares gradient times (x - C) (second order,
                     exact for linear fields, no tetrahedron search: several times cheaper);
                     between a resting no-slip wall and the centre of a cell on it, the
                     wall-normal part scaled as d^2 and the tangential part as d (the leading
                     terms of no-slip flow; interception of small particles depends on them);
      cellQuadratic: cellGradient plus the curvature term (x - C).H.(x - C)/2, H the
                     least-squares gradient of the gradient (exact for quadratic fields on a
                     uniform mesh away from walls; cells on a wall as cellGradient): the
                     auxiliary-point average of a particle a few cells across then carries
                     Faxen's d^2/24 lap u without the -h^2/24 lap u of a piecewise-linear field;
      streamFunction: 2D meshes only: the velocity of a stream function built from the face
                     fluxes (streamFunction2D.H): tracers stay on their streamlines; cells that
                     are not quadrilaterals fall back to cellGradient;
     momentum sources go to particleKsp / particleForce, deposits to the Darcy model's
    field. Particles are located by a face walk from their last cell, else by the mesh's cell octree.

    The stress divergence -grad p + mu lap u - G of the pressure force model undisturbedStress
    (coupling/core/pressure_force.h) is the solver's own discretisation: the viscous term
    nu lap U of UEqn.H, the face-consistent pressure gradient of pEqn.H (seriesPressureGradient with
    the Darcy and particle resistance the last solve used) and the flow driver's g_p, per cell.
    G = -rho g_p e is the flowDriver's mean gradient.

    2D meshes (one cell across an empty direction): a point's coordinate along it is taken at
    the mid-plane (the flow does not depend on it), so auxiliary points and particles near the
    slab faces are in the fluid; the cell size is the smallest bounding-box extent of the cell
    over the solution directions (on any mesh: the depth of a 2D slab does not decide which
    particles are larger than the cell).
\*---------------------------------------------------------------------------*/

#ifndef foamFluidField_H
#define foamFluidField_H

#include "fvCFD.H"
#include "interpolationCellPoint.H"
#include "streamFunction2D.H"
#include "flowDriver.H"
#include "fluid_field.h"
#include <unordered_map>
#include <vector>

namespace Foam
{

class darcyResistance;

class foamFluidField : public Filtration::FluidField
{
    const fvMesh& mesh_;
    const volVectorField& U_;
    const volScalarField& p_;
    const scalar rho_;
    const dimensionedScalar nu_;
    const flowDriver& driver_;
    const darcyResistance& darcy_;
    volScalarField& Ksp_;
    volVectorField& F_;
    volScalarField* deposit_;
    scalar depositSmoothing_;     // smoothing length of the deposit field [m], 0: none
    scalarField rawDeposit_;      // the deposit cells as set, before smoothing
    scalarField darcyR_;          // the Darcy resistance R [1/s] at the last update, when asked for
    vectorField loadDensity_;     // the deposits' load per deposit volume rho R U / phi, smoothed [N/m3]
    volScalarField* drag_;        // darcy particleDrag: the deposits' resistance, else null
    scalarField rawDrag_;
    //- f = raw, or with depositSmoothing l: (1 - l^2 laplacian) f = raw (volume conserving)
    void smoothInto(volScalarField& f, const scalarField& raw, bool nonNegative = true) const;
public:
    enum class interpolationType { cellPoint, cellGradient, cellQuadratic, streamFunction };
    static const Enum<interpolationType> interpolationNames;

private:
    interpolationType interpolation_;
    autoPtr<interpolationCellPoint<vector>> Uint_;
    autoPtr<interpolationCellPoint<scalar>> pint_;
    autoPtr<volTensorField> gradU_;
    autoPtr<volVectorField> gradp_;
    PtrList<volTensorField> hessU_;   // cellQuadratic: per velocity component j, grad grad u_j
    autoPtr<volVectorField> stress_;  // -grad p + nu lap U + g_p e, kinematic [m/s2]
    bool stressInputsChanged_ = true; // the resistances in stress_ (Darcy, particle) changed since it was built
    label emptyDir_;                  // 2D: the empty direction, -1: 3D
    scalar midPlane_;                 // 2D: the mesh's mid-plane along emptyDir_
    scalarField cellSize_;
    labelList wallFace_;          // per cell: its nearest resting no-slip wall face, -1: none
    boolList wallBoundaryFace_;   // per boundary face: on a wall patch
    autoPtr<streamFunction2D> psi_;
    // per deposit cell, once: the stratified samples of its bounding box that lie in the cell
    // (single precision: 6^3 samples are 2.6 kB a cell; 2D: 12^2), for sphereOverlapFraction
    mutable std::unordered_map<label, std::vector<FixedList<float, 3>>> overlapSamples_;
    const std::vector<FixedList<float, 3>>& overlapSamples(label cell) const;
    double smallSphereOverlap(label cell, const boundBox& bb, const point& x, scalar r) const;

    static constexpr int maxWalk_ = 64;     // cells walked from the hint before searching

    // A point without a usable hint starts its walk at the cell whose centre lies in the point's
    // bin of a uniform grid over this rank's mesh part (about four cells a bin); the octree only
    // where that walk fails too (an empty bin, a wall or a cut on the way). The octree's
    // inside test (with its tet search) alone made the first location of 1e5 new particles 18 %
    // of a 100-interval coupled run.
    mutable labelList seedCells_;           // per bin, one cell whose centre is in it, -1: none
    mutable boundBox seedBox_;
    mutable FixedList<label, 3> seedBins_;
    label seedCell(const point& pt) const;
    label seedBin(const point& pt) const;

    //- The face walk from cell c to pt; across translational cyclic faces when acrossCyclics,
    //  moving pt to its image
    long walkFrom(point& pt, label c, bool acrossCyclics) const;

    // The walk's face planes, packed at the first walk: per cell, one after the other
    // (cellFacesStart_), each face's unit normal outward from the cell and offset (n, n . C_f),
    // so a point's distance beyond it is n . x - d, and the face's index. The inside test reads
    // one contiguous block per cell instead of the cell's face list, C_f, S_f, |S_f| and the
    // owner per face (36 B a cell face: 220 B a hex cell).
    mutable List<FixedList<scalar, 4>> cellPlanes_;
    mutable labelList cellFacesStart_, cellFaces_;
    // Per cell whose faces all lie on coordinate planes (a blockMesh or snappyHexMesh box, split
    // faces included): its box (lo, hi) from the same plane offsets, so the inside test is six
    // compares on 48 B, with the plane test's result exactly (n = +-e_k exactly: n . x - d is
    // x_k - d). Any other cell: an empty box, and the plane test.
    mutable List<FixedList<scalar, 6>> cellBoxes_;
    bool inBox(label c, const point& pt) const
    {
        const scalar* B = cellBoxes_[c].cdata();
        return pt.x() >= B[0] && pt.y() >= B[1] && pt.z() >= B[2] && pt.x() <= B[3] && pt.y() <= B[4]
            && pt.z() <= B[5];
    }
    void packWalkPlanes() const;

    //- cellGradient's velocity at pt in cell (the wall-layer and cellQuadratic parts included)
    vector gradientVelocity(label cell, const point& pt) const;

    //- stress_, or a fatal error when update() did not compute it
    const volVectorField& computedStress() const;

    //- x as a point, on the mid-plane of a 2D mesh
    point toPoint(const Filtration::Vec3& x) const
    {
        point pt(x[0], x[1], x[2]);
        if (emptyDir_ >= 0) pt[emptyDir_] = midPlane_;
        return pt;
    }

public:
    foamFluidField
    (
        const volVectorField& U, const volScalarField& p, scalar rho, const dimensionedScalar& nu,
        const flowDriver& driver, darcyResistance& darcy, volScalarField& Ksp, volVectorField& F,
        interpolationType interpolation, scalar depositSmoothing = 0
    );

    //- -grad p + nu lap U + g_p e from the solver's discretisation [m/s2]
    tmp<volVectorField> undisturbedStress() const;
    tmp<volScalarField> nuField() const;
    tmp<volScalarField> cellSizeField() const;

    //- The smallest bounding-box extent of each cell over the mesh's solution directions
    static scalarField cellSizes(const fvMesh& mesh);

    //- Interpolate from the current fields (call once per coupling interval, on every rank),
    //  with the stress divergence when the pressure force model needs it and the Darcy
    //  resistance when the deposits' load does (depositLoad darcy); flowChanged false (a frozen
    //  flow) keeps the interpolants of the first call
    void update(bool stressDivergence, bool darcyCoefficient = false, bool flowChanged = true);

    long locate(const Filtration::Vec3& x, long hint) const override;
    long walk(const Filtration::Vec3& x, long hint) const override;
    long walkAcross(Filtration::Vec3& x, long hint) const override;
    Filtration::Vec3 velocity(long cell, const Filtration::Vec3& x) const override;
    void walkAndSample(WalkSample* points, int n, bool withStress) const override;
    double pressure(long cell, const Filtration::Vec3& x) const override;
    Filtration::Vec3 stressDivergence(long cell, const Filtration::Vec3& x) const override;
    Filtration::Vec3 meanPressureGradient() const override;
    double cellVolume(long cell) const override { return mesh_.V()[cell]; }
    double cellSize(long cell) const override { return cellSize_[cell]; }
    Filtration::Vec3 cellCentre(long cell) const override;
    long nCells() const override { return mesh_.nCells(); }
    void localBounds(Filtration::Vec3& lo, Filtration::Vec3& hi) const override;
    double density() const override { return rho_; }
    std::vector<long> cellsInBox(const Filtration::Vec3& lo, const Filtration::Vec3& hi) const override;
    double sphereOverlapFraction(long cell, const Filtration::Vec3& c, double r) const override;
    void addMomentumSource(long cell, double Ksp, const Filtration::Vec3& F) override;
    void addParticleSources(const Filtration::ParticleDrag* particles, int n, double rho) override;
    void clearMomentumSource() override;
    void clearDeposit() override;
    void setDeposit(long cell, double value) override;
    //- With depositSmoothing l: the field solves (1 - l^2 laplacian) f = raw deposits (volume
    //  conserving; a deposit resolved at the particle scale is spread over the cells around it,
    //  as cell-sized particles otherwise leave flow paths of empty cells through a dense layer)
    void finishDeposit() override;
    double deposit(long cell) const override;
    bool wantsDepositDrag() const override { return drag_ != nullptr; }
    double darcyCoefficient(long cell) const override { return darcyR_.empty() ? 0.0 : darcyR_[cell]; }
    bool providesDepositLoad() const override { return !loadDensity_.empty(); }
    Filtration::Vec3 depositLoadDensity(long cell) const override
    {
        const vector& h = loadDensity_[cell];
        return {h.x(), h.y(), h.z()};
    }
    void clearDepositDrag() override;
    void setDepositDrag(long cell, double value) override;
    void finishDepositDrag() override;
    void finishMomentumSource() override;
};

}

#endif
