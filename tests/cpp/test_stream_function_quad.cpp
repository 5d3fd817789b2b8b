// Stream-function interpolation on quadrilaterals (coupling/core/stream_function_quad.h) against
// exact fields:
// - a quadratic psi on a distorted quad is reproduced to round-off (the scheme's exactness);
// - the least-squares jet of a quadratic psi from irregular neighbours is exact;
// - psi is continuous across the edge two cells share (their normal velocity agrees);
// - on a no-slip wall psi - psi_wall ~ d^2 (u_t ~ d, u_n ~ d^2);
// - a cubic psi is reproduced to round-off from its exact jets, and fitted exactly from two rings;
// - on refined annular O-grids around a cylinder, psi of the creeping flow past it, with jets
//   fitted from vertex values only, converges at fourth order (ratio 16 per halving, measured),
//   also relative to psi in the wall cells, where psi ~ d^2.
#include <gtest/gtest.h>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>
#include "stream_function_quad.h"

using Filtration::HermiteQuad;
using Filtration::Jet2;
using Filtration::Point2;

namespace {

double quadratic(double x, double y) { return 0.3 + 1.1 * x - 0.7 * y + 0.9 * x * x - 1.3 * x * y + 0.4 * y * y; }

Jet2 quadraticJet(const Point2 &p)
{
  Jet2 j;
  j.psi = quadratic(p.x, p.y);
  j.gx = 1.1 + 1.8 * p.x - 1.3 * p.y;
  j.gy = -0.7 - 1.3 * p.x + 0.8 * p.y;
  j.hxx = 1.8;
  j.hxy = -1.3;
  j.hyy = 0.8;
  return j;
}

}  // namespace

TEST(StreamFunctionQuad, ReproducesAQuadraticOnADistortedCell)
{
  const std::array<Point2, 4> P = {{{0.0, 0.0}, {1.2, 0.1}, {1.0, 0.9}, {-0.2, 1.1}}};
  const HermiteQuad q(P, {quadraticJet(P[0]), quadraticJet(P[1]), quadraticJet(P[2]), quadraticJet(P[3])});
  double worst = 0, worstGrad = 0;
  for (double x = 0.1; x < 0.9; x += 0.1) {
    for (double y = 0.1; y < 0.9; y += 0.1) {
      double xi, eta, px, py;
      ASSERT_TRUE(q.invert({x, y}, xi, eta));
      const double v = q.evaluate(xi, eta, px, py);
      worst = std::fmax(worst, std::fabs(v - quadratic(x, y)));
      worstGrad = std::fmax(worstGrad, std::hypot(px - (1.1 + 1.8 * x - 1.3 * y), py - (-0.7 - 1.3 * x + 0.8 * y)));
    }
  }
  std::printf("  quadratic psi on a distorted quad: max error %.2e (value), %.2e (gradient)\n", worst, worstGrad);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worstGrad, 1e-11);
}

TEST(StreamFunctionQuad, InvertsParallelogramsAndStronglyDistortedCells)
{
  // the closed-form inverse's two branches: a parallelogram (linear in xi) and a quad whose edges
  // differ by a factor 3 (quadratic), each over its whole cell, edges included
  const std::array<std::array<Point2, 4>, 2> cells = {
      {{{{0.0, 0.0}, {1.0, 0.3}, {1.4, 1.3}, {0.4, 1.0}}}, {{{0.0, 0.0}, {3.0, 0.0}, {2.0, 1.0}, {1.0, 1.0}}}}};
  for (const auto &P : cells) {
    const HermiteQuad q(P, {quadraticJet(P[0]), quadraticJet(P[1]), quadraticJet(P[2]), quadraticJet(P[3])});
    double worst = 0;
    for (double s = 0.0; s <= 1.0 + 1e-12; s += 0.125)
      for (double t = 0.0; t <= 1.0 + 1e-12; t += 0.125) {
        const double x = (1 - s) * (1 - t) * P[0].x + s * (1 - t) * P[1].x + s * t * P[2].x + (1 - s) * t * P[3].x;
        const double y = (1 - s) * (1 - t) * P[0].y + s * (1 - t) * P[1].y + s * t * P[2].y + (1 - s) * t * P[3].y;
        double xi, eta;
        ASSERT_TRUE(q.invert({x, y}, xi, eta));
        worst = std::fmax(worst, std::fabs(xi - s) + std::fabs(eta - t));
      }
    std::printf("  inverse of the bilinear map: max error %.2e in (xi, eta)\n", worst);
    EXPECT_LT(worst, 1e-13);
  }
}

TEST(StreamFunctionQuad, LeastSquaresJetOfAQuadraticIsExact)
{
  const Point2 x0 = {0.2, -0.1};
  const std::vector<Point2> at = {{0.5, -0.05},  {0.45, 0.3},   {0.1, 0.25},  {-0.2, 0.2},
                                  {-0.15, -0.1}, {-0.1, -0.45}, {0.25, -0.4}, {0.6, -0.35}};
  std::vector<double> psi;
  for (const Point2 &p : at) psi.push_back(quadratic(p.x, p.y));
  Jet2 jet;
  ASSERT_TRUE(Filtration::fitJet(x0, quadratic(x0.x, x0.y), at, psi, false, jet));
  const Jet2 ref = quadraticJet(x0);
  std::printf("  jet: g (%.12f, %.12f) against (%.12f, %.12f); H (%.10f %.10f %.10f)\n", jet.gx, jet.gy, ref.gx, ref.gy,
              jet.hxx, jet.hxy, jet.hyy);
  EXPECT_NEAR(jet.gx, ref.gx, 1e-12);
  EXPECT_NEAR(jet.gy, ref.gy, 1e-12);
  EXPECT_NEAR(jet.hxx, ref.hxx, 1e-11);
  EXPECT_NEAR(jet.hxy, ref.hxy, 1e-11);
  EXPECT_NEAR(jet.hyy, ref.hyy, 1e-11);
  // two neighbours cannot fix a quadratic: the linear fit is taken
  ASSERT_TRUE(Filtration::fitJet({0.0, 0.0}, 0.0, {{1.0, 0.0}, {0.0, 1.0}}, {1.0, 1.0}, false, jet));
  EXPECT_NEAR(jet.gx, 1.0, 1e-12);
  EXPECT_NEAR(jet.gy, 1.0, 1e-12);
  EXPECT_EQ(jet.hxx, 0.0);
}

namespace {

double cubic(double x, double y)
{ return quadratic(x, y) + 0.5 * x * x * x - 0.8 * x * x * y + 0.3 * x * y * y - 0.6 * y * y * y; }

Jet2 cubicJet(const Point2 &p)
{
  Jet2 j = quadraticJet(p);
  const double x = p.x, y = p.y;
  j.psi = cubic(x, y);
  j.gx += 1.5 * x * x - 1.6 * x * y + 0.3 * y * y;
  j.gy += -0.8 * x * x + 0.6 * x * y - 1.8 * y * y;
  j.hxx += 3.0 * x - 1.6 * y;
  j.hxy += -1.6 * x + 0.6 * y;
  j.hyy += 0.6 * x - 3.6 * y;
  return j;
}

}  // namespace

TEST(StreamFunctionQuad, ReproducesACubic)
{
  // exact jets: a cubic is bicubic in (xi, eta) under the bilinear map
  const std::array<Point2, 4> P = {{{0.0, 0.0}, {1.2, 0.1}, {1.0, 0.9}, {-0.2, 1.1}}};
  const HermiteQuad q(P, {cubicJet(P[0]), cubicJet(P[1]), cubicJet(P[2]), cubicJet(P[3])});
  double worst = 0;
  for (double x = 0.1; x < 0.9; x += 0.1) {
    for (double y = 0.1; y < 0.9; y += 0.1) {
      double xi, eta, px, py;
      ASSERT_TRUE(q.invert({x, y}, xi, eta));
      worst = std::fmax(worst, std::fabs(q.evaluate(xi, eta, px, py) - cubic(x, y)));
    }
  }
  // fitted from the 24 points of two rings of a distorted grid: exact too
  std::vector<Point2> at;
  std::vector<double> psi;
  for (int i = -2; i <= 2; ++i) {
    for (int j = -2; j <= 2; ++j) {
      if (i || j) {
        at.push_back({0.1 * i + 0.02 * j * j, 0.13 * j - 0.01 * i * j});
        psi.push_back(cubic(at.back().x, at.back().y));
      }
    }
  }
  Jet2 jet;
  ASSERT_TRUE(Filtration::fitJet({0.0, 0.0}, cubic(0, 0), at, psi, false, jet));
  const Jet2 ref = cubicJet({0.0, 0.0});
  std::printf("  cubic psi: interpolant error %.2e; fitted g (%.12f, %.12f) against (%.12f, %.12f)\n", worst, jet.gx,
              jet.gy, ref.gx, ref.gy);
  EXPECT_LT(worst, 1e-12);
  EXPECT_NEAR(jet.gx, ref.gx, 1e-10);
  EXPECT_NEAR(jet.gy, ref.gy, 1e-10);
  EXPECT_NEAR(jet.hxx, ref.hxx, 1e-8);
  EXPECT_NEAR(jet.hxy, ref.hxy, 1e-8);
  EXPECT_NEAR(jet.hyy, ref.hyy, 1e-8);
}

TEST(StreamFunctionQuad, ContinuousAcrossASharedEdge)
{
  // two cells sharing the edge (1, 0)-(1.1, 1); jets of a non-polynomial psi, perturbed per corner
  auto psi = [](const Point2 &p) { return std::sin(1.3 * p.x) * std::exp(0.4 * p.y); };
  auto jet = [&](const Point2 &p, double k) {
    Jet2 j;
    j.psi = psi(p);
    j.gx = 1.3 * std::cos(1.3 * p.x) * std::exp(0.4 * p.y) + 0.01 * k;
    j.gy = 0.4 * psi(p) - 0.02 * k;
    j.hxx = k;
    j.hxy = -0.5 * k;
    j.hyy = 0.3 + k;
    return j;
  };
  const Point2 a = {0.0, 0.0}, b = {1.0, 0.0}, c = {1.1, 1.0}, d = {-0.1, 1.2}, e = {2.0, 0.2}, f = {2.1, 0.9};
  const HermiteQuad left({{a, b, c, d}}, {jet(a, 0.1), jet(b, 0.2), jet(c, 0.3), jet(d, 0.4)});
  const HermiteQuad right({{b, e, f, c}}, {jet(b, 0.2), jet(e, 0.7), jet(f, 0.1), jet(c, 0.3)});
  double worst = 0;
  for (double t = 0.05; t < 1; t += 0.1) {
    double px, py;
    // the edge b-c is xi = 1 in the left cell and xi = 0 in the right one
    const double l = left.evaluate(1.0, t, px, py), r = right.evaluate(0.0, t, px, py);
    worst = std::fmax(worst, std::fabs(l - r));
  }
  std::printf("  psi jump across the shared edge: %.2e\n", worst);
  EXPECT_LT(worst, 1e-14);
}

TEST(StreamFunctionQuad, NoSlipOnAWall)
{
  // wall along y = 0 (edge 0-1), psi = y^2 (shear flow u = 2y); the wall corners have g = 0
  const std::array<Point2, 4> P = {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.5}, {0.0, 0.5}}};
  std::array<Jet2, 4> j;
  for (int k = 0; k < 4; ++k) {
    j[k].psi = P[k].y * P[k].y;
    j[k].gy = 2 * P[k].y;
    j[k].hyy = 2;
  }
  const HermiteQuad q(P, j);
  for (double y : {1e-3, 1e-2}) {
    double xi, eta, px, py;
    ASSERT_TRUE(q.invert({0.4, y}, xi, eta));
    const double v = q.evaluate(xi, eta, px, py);
    std::printf("  wall distance %.0e: psi %.3e (exact %.3e), u %.3e, v %.1e\n", y, v, y * y, py, -px);
    EXPECT_NEAR(v, y * y, 1e-14);
    EXPECT_NEAR(py, 2 * y, 1e-13);
    EXPECT_NEAR(px, 0.0, 1e-14);
  }
}

namespace {

// psi = f(r) sin theta, f = r ln r - r/2 + 1/(2r): creeping flow past a cylinder of radius 1
// (Lamb's form of the Stokes solution), f(1) = f'(1) = 0: no slip on the cylinder
double cylinderPsi(double x, double y)
{
  const double r = std::hypot(x, y), s = y / r;
  return (r * std::log(r) - 0.5 * r + 0.5 / r) * s;
}

// max |psi - exact| over sample points of an O-grid on 1 < r < 3, quarter 0 < theta < pi/2, with
// n cells along the arc and radially, jets fitted from the vertex values of two rings (as
// streamFunction2D does), no slip at r = 1; wallRelative: max |psi/exact - 1| in the wall cells
// at 22.5-90 degrees (psi = 0 on the symmetry line theta = 0)
double oGridError(int n, double &wallRelative)
{
  wallRelative = 0;
  auto node = [&](int i, int j) {  // i radial, j angular
    const double r = 1.0 + 2.0 * (std::pow(1.5, double(i) / n) - 1.0) / 0.5, t = 0.5 * M_PI * j / n;
    return Point2{r * std::cos(t), r * std::sin(t)};
  };
  std::vector<Jet2> jets((n + 1) * (n + 1));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      std::vector<Point2> at;
      std::vector<double> psi;
      // two rings; three on the grid's open edges (one-sided: a cubic across them needs four
      // rows), two on the wall (no slip fixes the gradient)
      const int reach = (i == n || j == 0 || j == n) ? 3 : 2;
      for (int di = -reach; di <= reach; ++di) {
        for (int dj = -reach; dj <= reach; ++dj) {
          if ((di || dj) && i + di >= 0 && i + di <= n && j + dj >= 0 && j + dj <= n) {
            at.push_back(node(i + di, j + dj));
            psi.push_back(cylinderPsi(at.back().x, at.back().y));
          }
        }
      }
      const Point2 p = node(i, j);
      Filtration::fitJet(p, cylinderPsi(p.x, p.y), at, psi, i == 0, jets[i * (n + 1) + j]);
    }
  }
  double worst = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const int k[4] = {i * (n + 1) + j, (i + 1) * (n + 1) + j, (i + 1) * (n + 1) + j + 1, i * (n + 1) + j + 1};
      const HermiteQuad q({{node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)}},
                          {jets[k[0]], jets[k[1]], jets[k[2]], jets[k[3]]});
      for (double xi : {0.25, 0.5, 0.75}) {
        for (double eta : {0.25, 0.5, 0.75}) {
          double px, py;
          const double v = q.evaluate(xi, eta, px, py);
          // the point the reference coordinates map to (bilinear in the corners)
          const Point2 c[4] = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
          const double x =
              (1 - xi) * (1 - eta) * c[0].x + xi * (1 - eta) * c[1].x + xi * eta * c[2].x + (1 - xi) * eta * c[3].x;
          const double y =
              (1 - xi) * (1 - eta) * c[0].y + xi * (1 - eta) * c[1].y + xi * eta * c[2].y + (1 - xi) * eta * c[3].y;
          worst = std::fmax(worst, std::fabs(v - cylinderPsi(x, y)));
          if (i == 0 && 4 * j >= n) wallRelative = std::fmax(wallRelative, std::fabs(v / cylinderPsi(x, y) - 1));
        }
      }
    }
  }
  return worst;
}

}  // namespace

TEST(StreamFunctionQuad, FourthOrderOnRefinedOGrids)
{
  const auto t0 = std::chrono::steady_clock::now();
  double w8, w16, w32;
  const double e8 = oGridError(8, w8), e16 = oGridError(16, w16), e32 = oGridError(32, w32);
  const double order1 = std::log2(e8 / e16), order2 = std::log2(e16 / e32);
  std::printf("  O-grid psi error: n 8 %.3e, 16 %.3e, 32 %.3e; order %.2f, %.2f (expected 4); in the wall cells "
              "relative %.2e, %.2e, %.2e; %.3f s\n",
              e8, e16, e32, order1, order2, w8, w16, w32,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  // fourth order: cubics are exact, so the leading error is the quartic term; 3.6-4.4 allows the
  // pre-asymptotic drift of the measured order between successive pairs
  EXPECT_GT(order2, 3.6);
  EXPECT_LT(order2, 4.4);
  // relative to psi ~ d^2 in the wall cells: second order at least (the wall cells' psi is O(h^2))
  EXPECT_GT(std::log2(w16 / w32), 1.8);
}
