#include "core/model/dual_number.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using genu::model::Dual;
using genu::model::Jet;

// A function using every operation the kinematics use, written once for any scalar.
template <class S> S composite(const S& a, const S& b)
{
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S r = sqrt(a * a + b * b + 0.3);
    return atan2(b - 0.1, a + 2.0) * r / (1.5 + cos(a)) - sin(b) * 2.0 + 1.0 / r - (0.5 - a) / 3.0;
}

TEST(DualNumber, PartialsMatchFiniteDifferences)
{
    const double a = 0.37, b = -0.81, h = 1e-6;
    const Dual<2> f = composite(Dual<2>::variable(a, 0), Dual<2>::variable(b, 1));
    EXPECT_DOUBLE_EQ(f.value, composite(a, b));
    EXPECT_NEAR(f.d[0], (composite(a + h, b) - composite(a - h, b)) / (2 * h), 1e-9);
    EXPECT_NEAR(f.d[1], (composite(a, b + h) - composite(a, b - h)) / (2 * h), 1e-9);
}

TEST(Jet, DerivativesAlongDirectionMatchFiniteDifferences)
{
    // f(t) = composite(a + t da, b + t db): f' and f'' at t = 0.
    const double a = 0.37, b = -0.81, da = 0.6, db = -1.3, h = 1e-4;
    const Jet f = composite(Jet(a, da, 0.0), Jet(b, db, 0.0));
    auto along = [&](double t) { return composite(a + t * da, b + t * db); };
    EXPECT_DOUBLE_EQ(f.value, along(0.0));
    EXPECT_NEAR(f.d1, (along(h) - along(-h)) / (2 * h), 1e-7);
    EXPECT_NEAR(f.d2, (along(h) - 2 * along(0.0) + along(-h)) / (h * h), 1e-5);
}

TEST(Jet, SecondDerivativeFollowsCurvedInput)
{
    // Input with its own second derivative: x(t) = 0.4 + 0.2 t + 0.5 t^2 (x'' = 1).
    const double h = 1e-4;
    auto x = [](double t) { return 0.4 + 0.2 * t + 0.5 * t * t; };
    auto along = [&](double t) { return composite(x(t), 0.25 * x(t) - 0.9); };
    const Jet input(0.4, 0.2, 1.0);
    const Jet f = composite(input, 0.25 * input - 0.9);
    EXPECT_NEAR(f.d1, (along(h) - along(-h)) / (2 * h), 1e-7);
    EXPECT_NEAR(f.d2, (along(h) - 2 * along(0.0) + along(-h)) / (h * h), 1e-5);
}

} // namespace
