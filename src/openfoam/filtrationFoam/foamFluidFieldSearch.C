// foamFluidField: locating points in the mesh. A seed cell from a bin grid over the local cells
// (seedCell, seedBin), then a walk across faces towards the point (walk, walkAcross: also across
// cyclic patches, the point mapped into the domain).
#include "foamFluidField.H"
#include "treeDataCell.H"
#include "indexedOctree.H"
#include "wallPolyPatch.H"
#include "cyclicPolyPatch.H"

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

void Foam::foamFluidField::packWalkPlanes() const
{
    // each cell's face planes, outward from it, one after the other: the walk's inside test reads
    // one contiguous block per cell (not each face's plane wherever the face is numbered)
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& own = mesh_.faceOwner();
    const cellList& cells = mesh_.cells();
    cellFacesStart_.setSize(mesh_.nCells() + 1);
    label k = 0;
    forAll(cells, c)
    {
        cellFacesStart_[c] = k;
        k += cells[c].size();
    }
    cellFacesStart_[mesh_.nCells()] = k;
    cellFaces_.setSize(k);
    cellPlanes_.setSize(k);
    forAll(cells, c)
    {
        label j = cellFacesStart_[c];
        for (const label f : cells[c])
        {
            const vector n((own[f] == c ? 1 : -1)*Sf[f]/mag(Sf[f]));
            cellFaces_[j] = f;
            cellPlanes_[j++] = FixedList<scalar, 4>({n.x(), n.y(), n.z(), n & Cf[f]});
        }
    }
    // a box where every outward normal is +-e_k: inside x_k <= d for +e_k, x_k >= -d for -e_k
    cellBoxes_.setSize(mesh_.nCells());
    forAll(cells, c)
    {
        FixedList<scalar, 6> box({-VGREAT, -VGREAT, -VGREAT, VGREAT, VGREAT, VGREAT});
        for (label i = cellFacesStart_[c]; i < cellFacesStart_[c + 1]; ++i)
        {
            const FixedList<scalar, 4>& P = cellPlanes_[i];
            label axis = -1;
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (mag(P[d]) == 1) axis = d;
            }
            if (axis < 0)
            {
                box = FixedList<scalar, 6>({VGREAT, VGREAT, VGREAT, -VGREAT, -VGREAT, -VGREAT});   // empty
                break;
            }
            if (P[axis] > 0) box[3 + axis] = min(box[3 + axis], P[3]);
            else box[axis] = max(box[axis], -P[3]);
        }
        cellBoxes_[c] = box;
    }
}

long Foam::foamFluidField::walkFrom(point& pt, label c, bool acrossCyclics) const
{
    // walk from cell c across the face the point lies furthest beyond (face planes: exact for
    // convex cells with planar faces); beyondWall when it leaves through a wall face, -1 through
    // another boundary face (a processor cut; a periodic side unless acrossCyclics) or when it
    // cycles. Across a translational cyclic face the point moves by the partner face's offset.
    if (cellFacesStart_.empty()) packWalkPlanes();
    const vectorField& Cf = mesh_.faceCentres();
    const labelUList& own = mesh_.faceOwner();
    const labelUList& nei = mesh_.faceNeighbour();
    const label* start = cellFacesStart_.cdata();
    const FixedList<scalar, 4>* planes = cellPlanes_.cdata();
    for (int step = 0; c >= 0 && step < maxWalk_; ++step)
    {
        if (inBox(c, pt)) return c;
        label exitAt = -1;
        scalar furthest = 0;                         // beyond no face: inside the cell
        for (label k = start[c]; k < start[c + 1]; ++k)
        {
            const scalar* P = planes[k].cdata();
            const scalar beyond = P[0]*pt.x() + P[1]*pt.y() + P[2]*pt.z() - P[3];
            if (beyond > furthest)
            {
                furthest = beyond;
                exitAt = k;
            }
        }
        if (exitAt < 0) return c;
        const label exit = cellFaces_[exitAt];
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
