/*---------------------------------------------------------------------------*\
Class
    Foam::streamFunction2D

Description
    Velocity of a 2D flow (one cell thick along z, empty front and back) from a stream function
    built from the face fluxes, for particle tracking that keeps tracers on their streamlines.

    psi at the mesh points of the z = z_min plane: psi(b) - psi(a) = flux through the face whose
    edge runs from a to b (u = d psi/dy, v = -d psi/dx), by a walk over the internal faces; the
    solved fluxes are divergence-free per cell, so psi is single-valued (periodic patches only
    cut the walk). In each quadrilateral cell psi is interpolated isoparametrically, so psi is
    continuous across cell edges: the normal velocity is continuous and every cell is exactly
    divergence-free, and a tracer's psi changes only by the time integration. In a cell on a
    resting wall the wall-normal shape function is quadratic (psi - psi_wall ~ d^2), which gives
    no slip (u_t ~ d, u_n ~ d^2) as the flow has it. Interception of small particles is set by
    psi a particle radius off the wall: the cell-centred reconstructions drift across streamlines
    by more than that near the front stagnation point.

    Cells that are not quadrilaterals in the plane are left to the caller (has(cell) false).
\*---------------------------------------------------------------------------*/

#ifndef streamFunction2D_H
#define streamFunction2D_H

#include "fvCFD.H"

namespace Foam
{

class streamFunction2D
{
    const fvMesh& mesh_;
    scalar z0_, depth_;
    labelList planePoint_;            // mesh point -> index on the z0 plane, -1: not on it
    List<FixedList<label, 4>> quad_;  // per cell: plane points in order, the wall edge first
    boolList onWall_;                 // per cell: edge 0-1 lies on a resting no-slip wall
    boolList valid_;
    scalarField psi_;                 // per plane point [m2/s]
    pointField planePoints_;

    void orderCells(const volVectorField& U);

public:
    //- Throws FatalError naming the mesh unless it is 2D with z the empty direction
    streamFunction2D(const volVectorField& U);

    //- psi from the current face fluxes
    void update(const surfaceScalarField& phi);

    bool has(label cell) const { return valid_[cell]; }

    //- Velocity (u, v, 0) at x in the cell
    vector velocity(label cell, const point& x) const;

    //- Stream function at x in the cell [m2/s]
    scalar psi(label cell, const point& x) const;

private:
    //- Local coordinates (xi, eta) of x in the cell and the Jacobian there
    void invert(label cell, const point& x, scalar& xi, scalar& eta, tensor& J) const;
    void shape(label cell, scalar xi, scalar eta, scalar& value, scalar& dxi, scalar& deta) const;
};

}

#endif
