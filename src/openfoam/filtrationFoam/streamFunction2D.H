/*---------------------------------------------------------------------------*\
Class
    Foam::streamFunction2D

Description
    Velocity of a 2D flow (one cell thick along z, empty front and back) from a stream function
    built from the face fluxes, for particle tracking that keeps tracers on their streamlines.

    psi at the mesh points of the z = z_min plane: psi(b) - psi(a) = flux through the face whose
    edge runs from a to b (u = d psi/dy, v = -d psi/dx), by a walk over the internal faces; the
    solved fluxes are divergence-free per cell, so psi is single-valued (periodic patches only
    cut the walk). In each quadrilateral cell psi is the bicubic Hermite interpolant of
    coupling/core/stream_function_quad.h (docs/coupling.md, "Fluid velocity at the particles"):
    corner jets fitted to the psi of the neighbouring points (zero gradient on a resting wall: no
    slip), continuous across cell edges, so the normal velocity is continuous, every cell is
    exactly divergence-free and a tracer's psi changes only by the time integration; third order
    where the old bilinear shapes were second. Interception of small particles is set by psi a
    particle radius off the wall, where the bilinear shapes overestimated psi by 5 % (alpha 0.05,
    R 0.1, resolution 16): psi ~ d^2 there is convex across the cells.

    Neighbours of a point: two rings of cells around it (a cubic fit); three on the mesh's open
    edges (one-sided).

    Cells that are not quadrilaterals in the plane are left to the caller (has(cell) false).
\*---------------------------------------------------------------------------*/

#ifndef streamFunction2D_H
#define streamFunction2D_H

#include "fvCFD.H"
#include "stream_function_quad.h"
#include <vector>

namespace Foam
{

class streamFunction2D
{
    const fvMesh& mesh_;
    scalar z0_, depth_;
    labelList planePoint_;            // mesh point -> index on the z0 plane, -1: not on it
    List<FixedList<label, 4>> quad_;  // per cell: its plane points in cyclic order
    boolList valid_;
    boolList noSlipPoint_;            // per plane point: on a resting no-slip wall
    labelListList neighbours_;        // per plane point: the plane points its jet is fitted to
    scalarField psi_;                 // per plane point [m2/s]
    pointField planePoints_;
    std::vector<Filtration::HermiteQuad> cellPsi_;   // per cell (valid ones), from update()

    void orderCells(const volVectorField& U);
    void findNeighbours();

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
    //- psi and its gradient at x in the cell
    scalar evaluate(label cell, const point& x, scalar& px, scalar& py) const;
};

}

#endif
