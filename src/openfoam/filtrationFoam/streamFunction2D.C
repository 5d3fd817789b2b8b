#include "streamFunction2D.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"

Foam::streamFunction2D::streamFunction2D(const volVectorField& U)
:
    mesh_(U.mesh()),
    z0_(mesh_.bounds().min().z()),
    depth_(mesh_.bounds().span().z()),
    planePoint_(mesh_.nPoints(), -1),
    quad_(mesh_.nCells()),
    onWall_(mesh_.nCells(), false),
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
    orderCells(U);
}

void Foam::streamFunction2D::orderCells(const volVectorField& U)
{
    // resting no-slip wall faces
    boolList wallFace(mesh_.nFaces(), false);
    for (const polyPatch& patch : mesh_.boundaryMesh())
    {
        if (isA<wallPolyPatch>(patch) && gMax(mag(U.boundaryField()[patch.index()])) <= VSMALL)
        {
            forAll(patch, i) wallFace[patch.start() + i] = true;
        }
    }
    const faceList& faces = mesh_.faces();
    forAll(quad_, c)
    {
        const labelList& cellFaces = mesh_.cells()[c];
        // the cell's face in the z0 plane: its points in cyclic order
        labelList ring;
        for (const label f : cellFaces)
        {
            bool inPlane = true;
            for (const label p : faces[f]) inPlane = inPlane && planePoint_[p] >= 0;
            if (inPlane)
            {
                ring = faces[f];
                break;
            }
        }
        if (ring.size() != 4) continue;
        label first = 0;
        for (const label f : cellFaces)
        {
            if (!wallFace[f]) continue;
            labelList edge;
            for (const label p : faces[f]) if (planePoint_[p] >= 0) edge.append(p);
            for (label k = 0; k < 4 && edge.size() == 2; ++k)
            {
                const label a = ring[k], b = ring[(k + 1)%4];
                if ((a == edge[0] && b == edge[1]) || (a == edge[1] && b == edge[0]))
                {
                    first = k;
                    onWall_[c] = true;
                }
            }
        }
        for (label k = 0; k < 4; ++k) quad_[c][k] = planePoint_[ring[(first + k)%4]];
        valid_[c] = true;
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
}

void Foam::streamFunction2D::invert(const label c, const point& x, scalar& xi, scalar& eta, tensor& J) const
{
    const FixedList<label, 4>& q = quad_[c];
    const point &P0 = planePoints_[q[0]], &P1 = planePoints_[q[1]], &P2 = planePoints_[q[2]],
        &P3 = planePoints_[q[3]];
    xi = eta = 0.5;
    for (int it = 0; it < 30; ++it)
    {
        const vector dxi = (1 - eta)*(P1 - P0) + eta*(P2 - P3);
        const vector deta = (1 - xi)*(P3 - P0) + xi*(P2 - P1);
        const point at = (1 - xi)*(1 - eta)*P0 + xi*(1 - eta)*P1 + xi*eta*P2 + (1 - xi)*eta*P3;
        const scalar det = dxi.x()*deta.y() - deta.x()*dxi.y();
        J = tensor(dxi.x(), deta.x(), 0, dxi.y(), deta.y(), 0, 0, 0, 1);
        const vector r = x - at;
        const scalar dXi = (r.x()*deta.y() - deta.x()*r.y())/det;
        const scalar dEta = (dxi.x()*r.y() - r.x()*dxi.y())/det;
        xi += dXi;
        eta += dEta;
        if (mag(dXi) + mag(dEta) < 1e-13) break;
    }
}

void Foam::streamFunction2D::shape
(
    const label c, const scalar xi, const scalar eta, scalar& value, scalar& dxi, scalar& deta
) const
{
    // psi = a(xi) (1 - g(eta)) + b(xi) g(eta) between the edges 0-1 (a) and 3-2 (b);
    // g = eta, or eta^2 when edge 0-1 is a wall (psi - psi_wall ~ d^2: no slip)
    const FixedList<label, 4>& q = quad_[c];
    const scalar a = (1 - xi)*psi_[q[0]] + xi*psi_[q[1]], b = (1 - xi)*psi_[q[3]] + xi*psi_[q[2]];
    const scalar g = onWall_[c] ? eta*eta : eta, dg = onWall_[c] ? 2*eta : 1;
    value = a*(1 - g) + b*g;
    dxi = (psi_[q[1]] - psi_[q[0]])*(1 - g) + (psi_[q[2]] - psi_[q[3]])*g;
    deta = (b - a)*dg;
}

Foam::vector Foam::streamFunction2D::velocity(const label c, const point& x) const
{
    scalar xi, eta, value, dxi, deta;
    tensor J;
    invert(c, x, xi, eta, J);
    shape(c, xi, eta, value, dxi, deta);
    // (dpsi/dxi, dpsi/deta) = J^T grad psi
    const scalar det = J.xx()*J.yy() - J.xy()*J.yx();
    const scalar px = (J.yy()*dxi - J.yx()*deta)/det, py = (-J.xy()*dxi + J.xx()*deta)/det;
    return vector(py, -px, 0);
}

Foam::scalar Foam::streamFunction2D::psi(const label c, const point& x) const
{
    scalar xi, eta, value, dxi, deta;
    tensor J;
    invert(c, x, xi, eta, J);
    shape(c, xi, eta, value, dxi, deta);
    return value;
}
