/* A 2D stream function on a quadrilateral mesh, interpolated to third order and continuous across
   cell edges (docs/coupling.md, "Fluid velocity at the particles").

   psi is known at the mesh vertices (from the face fluxes). At each vertex a jet (value,
   gradient, Hessian) is fitted by weighted least squares to the psi of the surrounding vertices
   (fitJet: a cubic, exact for cubics). On a resting no-slip wall the gradient is the flow's,
   zero, and only the higher terms are fitted.

   In a cell the bilinear map x(xi, eta) of its corners P0..P3 (in cyclic order, reference
   corners (0,0), (1,0), (1,1), (0,1)) carries a bicubic Hermite interpolant whose corner data are
   psi, d psi/d xi = grad psi . (dx/d xi), d psi/d eta and the twist d2 psi/(d xi d eta)
   = (dx/dxi)^T H (dx/deta) + grad psi . (P0 - P1 + P2 - P3). On an edge the interpolant depends
   only on that edge's two corners (their values and gradients along the edge vector, the same
   in both cells that share it; the twist basis vanishes on every edge), so psi is continuous:
   the normal velocity is continuous across edges and every cell is exactly divergence-free. A
   cubic psi is bicubic in (xi, eta) and reproduced exactly from exact jets; with fitted jets
   (gradient third, Hessian second order) the error is fourth order.
   On a wall the zero gradient gives psi - psi_wall ~ d^2: no slip, u_n ~ d^2.
*/
#ifndef FILTRATION_STREAM_FUNCTION_QUAD_H
#define FILTRATION_STREAM_FUNCTION_QUAD_H

#include <array>
#include <cmath>
#include <vector>

namespace Filtration {

struct Point2
{ double x, y; };

//- psi, its gradient and its Hessian at a vertex
struct Jet2
{ double psi = 0, gx = 0, gy = 0, hxx = 0, hxy = 0, hyy = 0; };

namespace detail {

//- Solves the n x n system A z = b in place (partial pivoting); false when singular to rcond
inline bool solveDense(std::vector<double> &A, std::vector<double> &b, int n)
{
  double scale = 0;
  for (double a : A) scale = std::fmax(scale, std::fabs(a));
  for (int k = 0; k < n; ++k) {
    int p = k;
    for (int i = k + 1; i < n; ++i)
      if (std::fabs(A[i * n + k]) > std::fabs(A[p * n + k])) p = i;
    if (!(std::fabs(A[p * n + k]) > 1e-10 * scale)) return false;
    if (p != k) {
      for (int j = 0; j < n; ++j) std::swap(A[k * n + j], A[p * n + j]);
      std::swap(b[k], b[p]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double f = A[i * n + k] / A[k * n + k];
      for (int j = k; j < n; ++j) A[i * n + j] -= f * A[k * n + j];
      b[i] -= f * b[k];
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    for (int j = k + 1; j < n; ++j) b[k] -= A[k * n + j] * b[j];
    b[k] /= A[k * n + k];
  }
  return true;
}

}  // namespace detail

/* The jet at x0 (psi0 there) from the psi of nearby vertices: the least-squares polynomial
   psi_j - psi0 = g . d + d^T H d / 2 + (cubic terms), d = x_j - x0, weighted by (L/|d|)^2 (L the
   mean distance; scaled so the system is O(1)). Cubic when there are at least 12 neighbours
   (two rings of a quad mesh): the gradient is then third-order and the Hessian second-order
   accurate, which matters on a wall, where psi ~ d^2 and a quadratic fit's O(h^2) gradient error
   is O(h) of the gradient itself. Else quadratic, else linear (too few or collinear neighbours);
   false when even that fails (the jet is then psi0 alone). noSlip: g = 0 (a resting wall). */
inline bool fitJet(const Point2 &x0, double psi0, const std::vector<Point2> &at, const std::vector<double> &psi,
                   bool noSlip, Jet2 &jet)
{
  jet = Jet2{};
  jet.psi = psi0;
  const std::size_t m = at.size();
  if (m == 0) return false;
  double L = 0;
  for (const Point2 &p : at) L += std::hypot(p.x - x0.x, p.y - x0.y);
  L /= double(m);
  if (!(L > 0)) return false;
  for (int degree = m >= 12 ? 3 : 2; degree >= 1; --degree) {
    // unknowns (scaled by powers of L): gx, gy (unless noSlip); hxx, hxy, hyy; the four cubic ones
    const int nG = noSlip ? 0 : 2, n = nG + (degree >= 2 ? 3 : 0) + (degree >= 3 ? 4 : 0);
    if (n == 0 || m < std::size_t(n)) continue;
    std::vector<double> A(n * n, 0.0), b(n, 0.0), row(n);
    for (std::size_t j = 0; j < m; ++j) {
      const double dx = (at[j].x - x0.x) / L, dy = (at[j].y - x0.y) / L, w = 1.0 / (dx * dx + dy * dy);
      int k = 0;
      if (!noSlip) {
        row[k++] = dx;
        row[k++] = dy;
      }
      if (degree >= 2) {
        row[k++] = 0.5 * dx * dx;
        row[k++] = dx * dy;
        row[k++] = 0.5 * dy * dy;
      }
      if (degree >= 3) {
        row[k++] = dx * dx * dx;
        row[k++] = dx * dx * dy;
        row[k++] = dx * dy * dy;
        row[k++] = dy * dy * dy;
      }
      for (int r = 0; r < n; ++r) {
        b[r] += w * row[r] * (psi[j] - psi0);
        for (int c = 0; c < n; ++c) A[r * n + c] += w * row[r] * row[c];
      }
    }
    if (!detail::solveDense(A, b, n)) continue;
    int k = 0;
    if (!noSlip) {
      jet.gx = b[k++] / L;
      jet.gy = b[k++] / L;
    }
    if (degree >= 2) {
      jet.hxx = b[k++] / (L * L);
      jet.hxy = b[k++] / (L * L);
      jet.hyy = b[k++] / (L * L);
    }
    return true;
  }
  return false;
}

class HermiteQuad
{
public:
  //- corners in cyclic order (either sense)
  HermiteQuad(const std::array<Point2, 4> &P, const std::array<Jet2, 4> &jet) : P_(P)
  {
    // edge vectors: d x/d xi at corners 0,1 (edge 0-1) and 3,2 (edge 3-2); d x/d eta at 0,3 and 1,2
    const Point2 exi[4] = {diff(P[1], P[0]), diff(P[1], P[0]), diff(P[2], P[3]), diff(P[2], P[3])};
    const Point2 eeta[4] = {diff(P[3], P[0]), diff(P[2], P[1]), diff(P[2], P[1]), diff(P[3], P[0])};
    const Point2 twist = {P[0].x - P[1].x + P[2].x - P[3].x, P[0].y - P[1].y + P[2].y - P[3].y};
    for (int k = 0; k < 4; ++k) {
      const Jet2 &j = jet[k];
      v_[k] = j.psi;
      dxi_[k] = j.gx * exi[k].x + j.gy * exi[k].y;
      deta_[k] = j.gx * eeta[k].x + j.gy * eeta[k].y;
      const Point2 He = {j.hxx * eeta[k].x + j.hxy * eeta[k].y, j.hxy * eeta[k].x + j.hyy * eeta[k].y};
      dxieta_[k] = exi[k].x * He.x + exi[k].y * He.y + j.gx * twist.x + j.gy * twist.y;
    }
  }

  //- Reference coordinates of x: the bilinear map's closed-form inverse; Newton from the centre
  //  where that is not finite (a degenerate cell); false if it did not converge
  bool invert(const Point2 &x, double &xi, double &eta) const
  {
    if (closedFormInverse(x, xi, eta)) return true;
    xi = eta = 0.5;
    for (int it = 0; it < 30; ++it) {
      double J[2][2];
      const Point2 at = map(xi, eta, J);
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      const double rx = x.x - at.x, ry = x.y - at.y;
      const double dXi = (rx * J[1][1] - J[0][1] * ry) / det, dEta = (J[0][0] * ry - rx * J[1][0]) / det;
      xi += dXi;
      eta += dEta;
      if (std::fabs(dXi) + std::fabs(dEta) < 1e-13) return true;
    }
    return false;
  }

  //- psi and its gradient (d/dx, d/dy) at reference coordinates (xi, eta)
  double evaluate(double xi, double eta, double &px, double &py) const
  {
    // corner k at (ci, cj): value basis A_c, slope basis B_c (c = 0 or 1)
    static const int ci[4] = {0, 1, 1, 0}, cj[4] = {0, 0, 1, 1};
    double A[2][2], B[2][2], Ae[2][2], Be[2][2];  // [c][0: value, 1: derivative]
    basis(xi, A, B);
    basis(eta, Ae, Be);
    double value = 0, dxi = 0, deta = 0;
    for (int k = 0; k < 4; ++k) {
      const double *a = A[ci[k]];
      const double *b = B[ci[k]];
      const double *ae = Ae[cj[k]];
      const double *be = Be[cj[k]];
      value += v_[k] * a[0] * ae[0] + dxi_[k] * b[0] * ae[0] + deta_[k] * a[0] * be[0] + dxieta_[k] * b[0] * be[0];
      dxi += v_[k] * a[1] * ae[0] + dxi_[k] * b[1] * ae[0] + deta_[k] * a[1] * be[0] + dxieta_[k] * b[1] * be[0];
      deta += v_[k] * a[0] * ae[1] + dxi_[k] * b[0] * ae[1] + deta_[k] * a[0] * be[1] + dxieta_[k] * b[0] * be[1];
    }
    // (d psi/d xi, d psi/d eta) = J^T grad psi
    double J[2][2];
    map(xi, eta, J);
    const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    px = (J[1][1] * dxi - J[1][0] * deta) / det;
    py = (-J[0][1] * dxi + J[0][0] * deta) / det;
    return value;
  }

private:
  std::array<Point2, 4> P_;

  static double cross(const Point2 &u, const Point2 &v) { return u.x * v.y - u.y * v.x; }

  /* x - P0 = e = a xi + b eta + c xi eta (a = P1 - P0, b = P3 - P0, c = P0 - P1 + P2 - P3).
     Crossing with b + c xi removes eta: (a x c) xi^2 + (a x b - e x c) xi - e x b = 0; the root
     nearest the cell (the quadratic's other root lies beyond an edge's line), the stable form of
     the two; then eta along b + c xi. False when not finite (a degenerate cell). */
  bool closedFormInverse(const Point2 &x, double &xi, double &eta) const
  {
    const Point2 a = diff(P_[1], P_[0]), b = diff(P_[3], P_[0]), e = diff(x, P_[0]);
    const Point2 c = {P_[0].x - P_[1].x + P_[2].x - P_[3].x, P_[0].y - P_[1].y + P_[2].y - P_[3].y};
    const double k2 = cross(a, c), k1 = cross(a, b) - cross(e, c), k0 = -cross(e, b);
    if (std::fabs(k2) <= 1e-12 * std::fabs(k1))
      xi = -k0 / k1;  // a parallelogram's edges: linear
    else {
      const double disc = k1 * k1 - 4 * k2 * k0;
      if (!(disc >= 0)) return false;
      const double q = -0.5 * (k1 + std::copysign(std::sqrt(disc), k1));
      const double r1 = q / k2, r2 = k0 / q;
      xi = std::fabs(r2 - 0.5) < std::fabs(r1 - 0.5) ? r2 : r1;
    }
    const Point2 d = {b.x + c.x * xi, b.y + c.y * xi};
    const double dd = d.x * d.x + d.y * d.y;
    eta = ((e.x - a.x * xi) * d.x + (e.y - a.y * xi) * d.y) / dd;
    return std::isfinite(xi) && std::isfinite(eta);
  }

  double v_[4], dxi_[4], deta_[4], dxieta_[4];

  static Point2 diff(const Point2 &a, const Point2 &b) { return {a.x - b.x, a.y - b.y}; }

  //- x(xi, eta) and J = dx/d(xi, eta) (rows x, y; columns xi, eta)
  Point2 map(double xi, double eta, double J[2][2]) const
  {
    const Point2 &P0 = P_[0], &P1 = P_[1], &P2 = P_[2], &P3 = P_[3];
    J[0][0] = (1 - eta) * (P1.x - P0.x) + eta * (P2.x - P3.x);
    J[1][0] = (1 - eta) * (P1.y - P0.y) + eta * (P2.y - P3.y);
    J[0][1] = (1 - xi) * (P3.x - P0.x) + xi * (P2.x - P1.x);
    J[1][1] = (1 - xi) * (P3.y - P0.y) + xi * (P2.y - P1.y);
    return {(1 - xi) * (1 - eta) * P0.x + xi * (1 - eta) * P1.x + xi * eta * P2.x + (1 - xi) * eta * P3.x,
            (1 - xi) * (1 - eta) * P0.y + xi * (1 - eta) * P1.y + xi * eta * P2.y + (1 - xi) * eta * P3.y};
  }

  //- cubic Hermite bases on [0, 1]: A[c] value 1 at corner c, B[c] slope 1 there; [.][1] d/dt
  static void basis(double t, double A[2][2], double B[2][2])
  {
    const double t2 = t * t, t3 = t2 * t;
    A[0][0] = 1 - 3 * t2 + 2 * t3;
    A[0][1] = -6 * t + 6 * t2;
    A[1][0] = 3 * t2 - 2 * t3;
    A[1][1] = 6 * t - 6 * t2;
    B[0][0] = t - 2 * t2 + t3;
    B[0][1] = 1 - 4 * t + 3 * t2;
    B[1][0] = t3 - t2;
    B[1][1] = 3 * t2 - 2 * t;
  }
};

}  // namespace Filtration

#endif
