// Reproduction and shape properties of the profile interpolator policies, over double and Jet.
#include <ceres/jet.h>
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "wheelrail/spline/akima.hpp"
#include "wheelrail/spline/cubic_spline.hpp"
#include "wheelrail/spline/interpolator.hpp"
#include "wheelrail/spline/piecewise_cubic.hpp"
#include "wheelrail/spline/shape_preserving.hpp"

using namespace wheelrail;
using Jet = ceres::Jet<double, 2>;

static_assert(ProfileInterpolator<NaturalCubicSpline>);
static_assert(ProfileInterpolator<NotAKnotCubicSpline>);
static_assert(ProfileInterpolator<AkimaSpline>);
static_assert(ProfileInterpolator<ShapePreservingSpline>);

namespace {

std::vector<double> uneven_grid(int n, double a, double b, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> jitter(0.6, 1.4);
  std::vector<double> steps(n - 1);
  double total = 0;
  for (auto& s : steps) total += (s = jitter(gen));
  std::vector<double> x{a};
  for (double s : steps) x.push_back(x.back() + (b - a) * s / total);
  x.back() = b;
  return x;
}

template <class F>
std::vector<double> sample(const std::vector<double>& x, F f) {
  std::vector<double> y;
  for (double xi : x) y.push_back(f(xi));
  return y;
}

}  // namespace

TEST_CASE_TEMPLATE("every policy passes through its data points", Spline, NaturalCubicSpline, NotAKnotCubicSpline,
                   AkimaSpline, ShapePreservingSpline) {
  const auto x = uneven_grid(17, -0.07, 0.06, 3);
  const auto y = sample(x, [](double u) { return 0.43 + 0.05 * u + 2.0 * u * u * std::sin(40 * u); });
  const Spline s(x, y);
  for (std::size_t i = 0; i < x.size(); ++i) CHECK(s.evaluate(x[i]).value == doctest::Approx(y[i]).epsilon(1e-14));
  CHECK(s.x_min() == x.front());
  CHECK(s.x_max() == x.back());
}

TEST_CASE("not-a-knot cubic spline reproduces a cubic exactly") {
  const auto cubic = [](double u) { return 1.0 - 2.0 * u + 0.5 * u * u + 3.0 * u * u * u; };
  const auto x = uneven_grid(9, -1.0, 2.0, 7);
  const NotAKnotCubicSpline s(x, sample(x, cubic));
  for (double u = -1.0; u <= 2.0; u += 0.0137) {
    const auto c = s.evaluate(u);
    CHECK(c.value == doctest::Approx(cubic(u)).epsilon(1e-12));
    CHECK(c.first == doctest::Approx(-2.0 + u + 9.0 * u * u).epsilon(1e-11));
    CHECK(c.second == doctest::Approx(1.0 + 18.0 * u).epsilon(1e-10));
  }
}

TEST_CASE("the interval lookup finds the Hermite cubic of u's interval, on clustered knots, at knots and between") {
  // Knots clustered 1000:1 (as a measured profile's flange against its tread): many grid cells
  // hold no knot, some hold dozens.
  std::vector<double> x;
  for (int i = 0; i <= 40; ++i) x.push_back(-0.03 + 0.0005 * i * i / 40.0);
  for (int i = 1; i <= 10; ++i) x.push_back(x.back() + 0.008 * i);
  std::vector<double> y, m;
  for (double xi : x) {
    y.push_back(std::sin(60.0 * xi));
    m.push_back(60.0 * std::cos(60.0 * xi));
  }
  const PiecewiseCubic curve(x, y, m);
  const auto reference = [&](double u) {  // bisection and the Hermite basis, independently
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin() + 1, x.end() - 1, u) - x.begin()) - 1;
    const double h = x[i + 1] - x[i], t = (u - x[i]) / h;
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t),
                 h11 = t * t * (t - 1);
    return h00 * y[i] + h10 * h * m[i] + h01 * y[i + 1] + h11 * h * m[i + 1];
  };
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> us(x.begin(), x.end());
  for (double xi : x) {
    us.push_back(std::nextafter(xi, -1.0));
    us.push_back(std::nextafter(xi, 1.0));
  }
  for (int k = 0; k < 20000; ++k) us.push_back(x.front() + (x.back() - x.front()) * unit(gen));
  for (double u : us) {
    if (u < x.front() || u > x.back()) continue;
    CAPTURE(u);
    CHECK(curve.evaluate(u).value == doctest::Approx(reference(u)).epsilon(1e-12).scale(1.0));
  }
}

TEST_CASE("natural cubic spline has zero curvature at both ends and is C2") {
  const auto x = uneven_grid(12, 0.0, 1.0, 11);
  const NaturalCubicSpline s(x, sample(x, [](double u) { return std::exp(u) * std::cos(3 * u); }));
  CHECK(std::abs(s.evaluate(x.front()).second) < 1e-12);
  CHECK(std::abs(s.evaluate(x.back()).second) < 1e-10);
  for (std::size_t i = 1; i + 1 < x.size(); ++i) {
    const double e = 1e-9;
    CHECK(s.evaluate(x[i] - e).second == doctest::Approx(s.evaluate(x[i] + e).second).epsilon(1e-6));
  }
}

TEST_CASE("Akima reproduces straight lines, and a line beside a kink stays straight") {
  const auto x = uneven_grid(10, -2.0, 3.0, 5);
  const AkimaSpline line(x, sample(x, [](double u) { return 0.3 - 1.7 * u; }));
  for (double u = -2.0; u <= 3.0; u += 0.01) {
    CHECK(line.evaluate(u).value == doctest::Approx(0.3 - 1.7 * u).epsilon(1e-13));
    CHECK(line.evaluate(u).first == doctest::Approx(-1.7).epsilon(1e-12));
  }
  // |u| sampled at integers: away from the kink's neighbours the pieces are exactly linear.
  std::vector<double> xi, yi;
  for (int i = -5; i <= 5; ++i) xi.push_back(i), yi.push_back(std::abs(i));
  const AkimaSpline kink(xi, yi);
  for (double u = 1.5; u <= 5.0; u += 0.1) CHECK(kink.evaluate(u).value == doctest::Approx(u).epsilon(1e-13));
}

TEST_CASE("shape-preserving spline stays monotone and inside the data range on step data") {
  std::vector<double> x, y;
  for (int i = 0; i < 20; ++i) {
    x.push_back(0.01 * i + 0.002 * (i % 3));
    y.push_back(i < 8 ? 0.0 : (i < 10 ? 0.5 * (i - 7) : 1.0));
  }
  const ShapePreservingSpline s(x, y);
  double previous = -1.0;
  for (double u = x.front(); u <= x.back(); u += 1e-5) {
    const auto c = s.evaluate(u);
    CHECK(c.value >= previous - 1e-15);
    CHECK(c.value >= -1e-15);
    CHECK(c.value <= 1.0 + 1e-15);
    CHECK(c.first >= -1e-12);
    previous = c.value;
  }
  // The cubic spline on the same data overshoots: the property is not trivially true.
  const NaturalCubicSpline cubic(x, y);
  double highest = 0.0;
  for (double u = x.front(); u <= x.back(); u += 1e-5) highest = std::max(highest, cubic.evaluate(u).value);
  CHECK(highest > 1.01);
}

TEST_CASE_TEMPLATE("derivatives agree with central differences and with Jet derivatives", Spline, NaturalCubicSpline,
                   NotAKnotCubicSpline, AkimaSpline, ShapePreservingSpline) {
  const auto x = uneven_grid(25, -0.07, 0.06, 9);
  const Spline s(x, sample(x, [](double u) { return 0.43 + 0.05 * u + 8.0 * u * u + 30 * u * u * u; }));
  for (double u = -0.069; u < 0.06; u += 0.00317) {
    const double h = 1e-6;
    const auto c = s.evaluate(u);
    CHECK(c.first == doctest::Approx((s.value(u + h) - s.value(u - h)) / (2 * h)).epsilon(1e-6));
    CHECK(c.second == doctest::Approx((s.evaluate(u + h).first - s.evaluate(u - h).first) / (2 * h)).epsilon(1e-5));
    // A Jet argument carries du = (1, 0.5): the value's derivative part is the chain rule.
    Jet ju(u, 0);
    ju.v[1] = 0.5;
    const auto cj = s.evaluate(ju);
    CHECK(cj.value.a == doctest::Approx(c.value).epsilon(1e-15));
    CHECK(cj.value.v[0] == doctest::Approx(c.first).epsilon(1e-13));
    CHECK(cj.value.v[1] == doctest::Approx(0.5 * c.first).epsilon(1e-13));
    CHECK(cj.first.v[0] == doctest::Approx(c.second).epsilon(1e-12));
  }
}

TEST_CASE_TEMPLATE("outside the data the curve continues straight and NaN gives a finite sample", Spline,
                   NaturalCubicSpline, NotAKnotCubicSpline, AkimaSpline, ShapePreservingSpline) {
  const std::vector<double> x{0, 1, 2, 3, 4}, y{0, 1, 4, 9, 16};
  const Spline s(x, y);
  const auto lo = s.evaluate(-1.0), hi = s.evaluate(5.0);
  CHECK(lo.value == doctest::Approx(s.evaluate(0.0).value - s.evaluate(0.0).first));
  CHECK(hi.value == doctest::Approx(s.evaluate(4.0).value + s.evaluate(4.0).first));
  CHECK(lo.second == 0.0);
  const auto n = s.evaluate(std::nan(""));
  CHECK(std::isfinite(n.value));
  CHECK(std::isfinite(n.first));
  CHECK(std::isfinite(s.evaluate(Jet(std::nan(""), 0)).value.v[0]));
}

TEST_CASE_TEMPLATE("construction rejects bad nodes with the index and value", Spline, NaturalCubicSpline,
                   NotAKnotCubicSpline, AkimaSpline, ShapePreservingSpline) {
  using V = std::vector<double>;
  const auto message = [](const V& x, const V& y) -> std::string {
    try {
      Spline s(x, y);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(message({0, 1, 1, 2, 3}, {0, 1, 2, 3, 4}).find("duplicate of point 1") != std::string::npos);
  CHECK(message({0, 1, 0.5, 2, 3}, {0, 1, 2, 3, 4}).find("point 2 has 0.5") != std::string::npos);
  CHECK(message({0, 1, 2, 3, 4}, {0, 1, NAN, 3, 4}).find("non-finite ordinate at point 2") != std::string::npos);
  CHECK(message({0, INFINITY, 2, 3, 4}, {0, 1, 2, 3, 4}).find("non-finite abscissa at point 1") != std::string::npos);
  CHECK(message({0}, {0}).find("needs at least") != std::string::npos);
  CHECK(message({0, 1, 2}, {0, 1}).find("3 abscissae but 2 ordinates") != std::string::npos);
}
