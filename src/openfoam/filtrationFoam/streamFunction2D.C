#include "streamFunction2D.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"
#include "syncTools.H"

Foam::streamFunction2D::streamFunction2D(const volVectorField& U)
:
    mesh_(U.mesh()),
    z0_(mesh_.bounds().min().z()),
    depth_(mesh_.bounds().span().z()),
    planePoint_(mesh_.nPoints(), -1),
    quad_(mesh_.nCells()),
    valid_(mesh_.nCells(), false)
{
    if (mesh_.nGeometricD() != 2 || mesh_.geometricD().z() != -1)
    {
        FatalErrorInFunction << "interpolation streamFunction needs a 2D mesh (one cell thick along z with "
            << "empty front and back); mesh " << mesh_.time().path() << " is not" << exit(FatalError);
    }
    DynamicList<point> plane;
    forAll(mesh_.points(), i)
    {
        if (mag(mesh_.points()[i].z() - z0_) < 1e-9*depth_)
        {
            planePoint_[i] = plane.size();
            plane.append(mesh_.points()[i]);
        }
    }
    planePoints_.transfer(plane);
    psi_.setSize(planePoints_.size(), 0);
    noSlipPoint_.setSize(planePoints_.size(), false);
    orderCells(U);
    findNeighbours();
}

void Foam::streamFunction2D::orderCells(const volVectorField& U)
{
    const faceList& faces = mesh_.faces();
    forAll(quad_, c)
    {
        // the cell's face in the z0 plane: its points in cyclic order
        for (const label f : mesh_.cells()[c])
        {
            bool inPlane = true;
            for (const label p : faces[f]) inPlane = inPlane && planePoint_[p] >= 0;
            if (!inPlane) continue;
            if (faces[f].size() == 4)
            {
                for (label k = 0; k < 4; ++k) quad_[c][k] = planePoint_[faces[f][k]];
                valid_[c] = true;
            }
            break;
        }
    }
    // points on resting no-slip walls: the velocity, so grad psi, is zero there
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(patch) || gMax(mag(U.boundaryField()[patch.index()])) > VSMALL) continue;
        for (const label p : patch.meshPoints())
        {
            if (planePoint_[p] >= 0) noSlipPoint_[planePoint_[p]] = true;
        }
    }
}

void Foam::streamFunction2D::findNeighbours()
{
    // plane point -> the valid cells around it
    labelListList pointCells(planePoints_.size());
    {
        List<DynamicList<label>> around(planePoints_.size());
        forAll(quad_, c)
        {
            if (valid_[c]) for (const label p : quad_[c]) around[p].append(c);
        }
        forAll(around, p) pointCells[p].transfer(around[p]);
    }
    neighbours_.setSize(planePoints_.size());
    forAll(neighbours_, p)
    {
        // two rings (24 points inside a quad mesh: a cubic fit); on an open edge of the mesh
        // (a symmetry or periodic side, a processor cut: fewer than 8 around) three, since a
        // one-sided cubic across it needs four rows; on a no-slip wall two (g = 0 is known)
        labelHashSet ring(labelList(1, p));
        auto grow = [&]()
        {
            for (const label q : labelList(ring.toc()))
            {
                for (const label c : pointCells[q]) for (const label r : quad_[c]) ring.insert(r);
            }
        };
        grow();
        const bool openEdge = ring.size() < 9 && !noSlipPoint_[p];
        grow();
        if (openEdge) grow();
        ring.erase(p);
        neighbours_[p] = ring.sortedToc();
    }
}

void Foam::streamFunction2D::update(const surfaceScalarField& phi)
{
    // psi(b) - psi(a) = flux through the edge a -> b across its right-hand normal (dy, -dx)
    const faceList& faces = mesh_.faces();
    const label nPlane = planePoints_.size();
    List<DynamicList<Tuple2<label, scalar>>> edges(nPlane);
    auto addFace = [&](const label f, const scalar flux)
    {
        labelList e;
        for (const label p : faces[f]) if (planePoint_[p] >= 0) e.append(planePoint_[p]);
        if (e.size() != 2) return;
        const vector d = planePoints_[e[1]] - planePoints_[e[0]];
        const scalar side = sign(mesh_.faceAreas()[f] & vector(d.y(), -d.x(), 0));
        edges[e[0]].append(Tuple2<label, scalar>(e[1], side*flux/depth_));
        edges[e[1]].append(Tuple2<label, scalar>(e[0], -side*flux/depth_));
    };
    for (label f = 0; f < mesh_.nInternalFaces(); ++f) addFace(f, phi[f]);
    forAll(mesh_.boundaryMesh(), patchi)
    {
        const polyPatch& patch = mesh_.boundaryMesh()[patchi];
        if (isA<emptyPolyPatch>(patch)) continue;
        forAll(patch, i) addFace(patch.start() + i, phi.boundaryField()[patchi][i]);
    }
    boolList done(nPlane, false);
    for (label root = 0; root < nPlane; ++root)
    {
        if (done[root]) continue;              // a walk per connected part (one for a mesh)
        psi_[root] = 0;
        done[root] = true;
        DynamicList<label> queue(1, root);
        for (label q = 0; q < queue.size(); ++q)
        {
            const label a = queue[q];
            for (const Tuple2<label, scalar>& e : edges[a])
            {
                if (done[e.first()]) continue;
                psi_[e.first()] = psi_[a] + e.second();
                done[e.first()] = true;
                queue.append(e.first());
            }
        }
    }
    // the jets at the points, then each cell's interpolant
    std::vector<Filtration::Jet2> jets(nPlane);
    std::vector<Filtration::Point2> at;
    std::vector<double> values;
    for (label p = 0; p < nPlane; ++p)
    {
        at.clear();
        values.clear();
        for (const label q : neighbours_[p])
        {
            at.push_back({planePoints_[q].x(), planePoints_[q].y()});
            values.push_back(psi_[q]);
        }
        Filtration::fitJet({planePoints_[p].x(), planePoints_[p].y()}, psi_[p], at, values, noSlipPoint_[p], jets[p]);
    }
    // a point on a coupled patch (a processor cut, a periodic side) gets the mean of its sides'
    // gradient and Hessian (psi itself may differ by a constant), so the interpolant stays
    // continuous across the patch: the same normal velocity on both sides
    vectorField g(mesh_.nPoints(), Zero);
    symmTensorField H(mesh_.nPoints(), Zero);
    scalarField count(mesh_.nPoints(), 0);
    forAll(planePoint_, m)
    {
        const label p = planePoint_[m];
        if (p < 0) continue;
        g[m] = vector(jets[p].gx, jets[p].gy, 0);
        H[m] = symmTensor(jets[p].hxx, jets[p].hxy, 0, jets[p].hyy, 0, 0);
        count[m] = 1;
    }
    syncTools::syncPointList(mesh_, g, plusEqOp<vector>(), vector::zero);
    syncTools::syncPointList(mesh_, H, plusEqOp<symmTensor>(), symmTensor::zero);
    syncTools::syncPointList(mesh_, count, plusEqOp<scalar>(), scalar(0));
    forAll(planePoint_, m)
    {
        const label p = planePoint_[m];
        if (p < 0 || count[m] < 1.5) continue;
        jets[p].gx = g[m].x()/count[m];
        jets[p].gy = g[m].y()/count[m];
        jets[p].hxx = H[m].xx()/count[m];
        jets[p].hxy = H[m].xy()/count[m];
        jets[p].hyy = H[m].yy()/count[m];
    }
    cellPsi_.clear();
    cellPsi_.reserve(mesh_.nCells());
    forAll(quad_, c)
    {
        std::array<Filtration::Point2, 4> P;
        std::array<Filtration::Jet2, 4> J;
        for (label k = 0; k < 4; ++k)
        {
            const label q = valid_[c] ? quad_[c][k] : 0;
            P[k] = {planePoints_[q].x(), planePoints_[q].y()};
            J[k] = jets[q];
        }
        cellPsi_.emplace_back(P, J);      // invalid cells: a placeholder never evaluated (has() false)
    }
}

Foam::scalar Foam::streamFunction2D::evaluate(const label c, const point& x, scalar& px, scalar& py) const
{
    const Filtration::HermiteQuad& q = cellPsi_[c];
    double xi, eta, gx, gy;
    q.invert({x.x(), x.y()}, xi, eta);
    const scalar value = q.evaluate(xi, eta, gx, gy);
    px = gx;
    py = gy;
    return value;
}

Foam::vector Foam::streamFunction2D::velocity(const label c, const point& x) const
{
    scalar px, py;
    evaluate(c, x, px, py);
    return vector(py, -px, 0);
}

Foam::scalar Foam::streamFunction2D::psi(const label c, const point& x) const
{
    scalar px, py;
    return evaluate(c, x, px, py);
}
