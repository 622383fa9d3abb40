#pragma once

// Small forward-mode automatic-differentiation scalars for the model's templated kinematics
// (inverseKinematicsAll, bodyFrames). Exact to round-off, allocation-free, trivially copyable:
// - Dual<N>: a value and its N first partial derivatives (N = 4 gives d/dX of any pose function in
//   one evaluation, i.e. the Jacobians the regressor and the mass matrix are built from);
// - Jet: a value and its first and second derivatives along one direction t (evaluating a pose
//   function at X + t X_dot gives the velocity f' = J X_dot and the velocity-product acceleration
//   f'' = J_dot X_dot that the Coriolis/centrifugal term needs).
// Mixed arithmetic with double is overloaded so that constants cost no derivative work.

#include <array>
#include <cmath>

namespace genu::model {

template <int N> struct Dual {
    double value = 0.0;
    std::array<double, N> d{}; // partial derivatives d value / d input_k

    constexpr Dual() = default;
    constexpr Dual(double v)
        : value(v) { } // NOLINT(google-explicit-constructor): constants mix freely

    // The k-th independent variable with value v (seed of the differentiation).
    static constexpr Dual variable(double v, int k)
    {
        Dual r(v);
        r.d[static_cast<std::size_t>(k)] = 1.0;
        return r;
    }

    friend constexpr Dual operator-(const Dual& a)
    {
        Dual r(-a.value);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = -a.d[ix(k)];
        return r;
    }
    friend constexpr Dual operator+(const Dual& a, const Dual& b)
    {
        Dual r(a.value + b.value);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = a.d[ix(k)] + b.d[ix(k)];
        return r;
    }
    friend constexpr Dual operator-(const Dual& a, const Dual& b)
    {
        Dual r(a.value - b.value);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = a.d[ix(k)] - b.d[ix(k)];
        return r;
    }
    friend constexpr Dual operator*(const Dual& a, const Dual& b)
    {
        Dual r(a.value * b.value);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = a.d[ix(k)] * b.value + a.value * b.d[ix(k)];
        return r;
    }
    friend constexpr Dual operator/(const Dual& a, const Dual& b)
    {
        const double inv = 1.0 / b.value;
        Dual r(a.value * inv);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = (a.d[ix(k)] - r.value * b.d[ix(k)]) * inv;
        return r;
    }
    friend constexpr Dual operator+(const Dual& a, double b)
    {
        Dual r = a;
        r.value += b;
        return r;
    }
    friend constexpr Dual operator+(double a, const Dual& b) { return b + a; }
    friend constexpr Dual operator-(const Dual& a, double b)
    {
        Dual r = a;
        r.value -= b;
        return r;
    }
    friend constexpr Dual operator-(double a, const Dual& b) { return -b + a; }
    friend constexpr Dual operator*(const Dual& a, double b)
    {
        Dual r(a.value * b);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = a.d[ix(k)] * b;
        return r;
    }
    friend constexpr Dual operator*(double a, const Dual& b) { return b * a; }
    friend constexpr Dual operator/(const Dual& a, double b) { return a * (1.0 / b); }
    friend constexpr Dual operator/(double a, const Dual& b)
    {
        const double inv = 1.0 / b.value;
        const double v = a * inv;
        Dual r(v);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = -v * inv * b.d[ix(k)];
        return r;
    }
    Dual& operator+=(const Dual& b) { return *this = *this + b; }
    Dual& operator-=(const Dual& b) { return *this = *this - b; }
    Dual& operator*=(const Dual& b) { return *this = *this * b; }

    // f(a) from f(a.value) and f'(a.value) (chain rule).
    static constexpr Dual chain(const Dual& a, double f, double derivative)
    {
        Dual r(f);
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = derivative * a.d[ix(k)];
        return r;
    }

    friend Dual sin(const Dual& a) { return chain(a, std::sin(a.value), std::cos(a.value)); }
    friend Dual cos(const Dual& a) { return chain(a, std::cos(a.value), -std::sin(a.value)); }
    friend Dual sqrt(const Dual& a)
    {
        const double s = std::sqrt(a.value);
        return chain(a, s, 0.5 / s);
    }
    friend Dual atan2(const Dual& y, const Dual& x)
    {
        // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
        const double inv = 1.0 / (x.value * x.value + y.value * y.value);
        Dual r(std::atan2(y.value, x.value));
        for (int k = 0; k < N; ++k)
            r.d[ix(k)] = (x.value * y.d[ix(k)] - y.value * x.d[ix(k)]) * inv;
        return r;
    }

private:
    static constexpr std::size_t ix(int k) { return static_cast<std::size_t>(k); }
};

// Second-order Taylor scalar along one direction: value f, first derivative f1 = df/dt and second
// derivative f2 = d2f/dt2 (derivatives, not Taylor coefficients).
struct Jet {
    double value = 0.0;
    double d1 = 0.0;
    double d2 = 0.0;

    constexpr Jet() = default;
    constexpr Jet(double v)
        : value(v) { } // NOLINT(google-explicit-constructor): constants mix freely
    constexpr Jet(double v, double first, double second) : value(v), d1(first), d2(second) { }

    friend constexpr Jet operator-(const Jet& a) { return {-a.value, -a.d1, -a.d2}; }
    friend constexpr Jet operator+(const Jet& a, const Jet& b)
    {
        return {a.value + b.value, a.d1 + b.d1, a.d2 + b.d2};
    }
    friend constexpr Jet operator-(const Jet& a, const Jet& b)
    {
        return {a.value - b.value, a.d1 - b.d1, a.d2 - b.d2};
    }
    friend constexpr Jet operator*(const Jet& a, const Jet& b)
    {
        return {a.value * b.value, a.d1 * b.value + a.value * b.d1,
            a.d2 * b.value + 2.0 * a.d1 * b.d1 + a.value * b.d2};
    }
    friend constexpr Jet operator/(const Jet& a, const Jet& b)
    {
        // c = a / b  <=>  c b = a, differentiated twice.
        const double inv = 1.0 / b.value;
        const double c = a.value * inv;
        const double c1 = (a.d1 - c * b.d1) * inv;
        const double c2 = (a.d2 - 2.0 * c1 * b.d1 - c * b.d2) * inv;
        return {c, c1, c2};
    }
    friend constexpr Jet operator+(const Jet& a, double b) { return {a.value + b, a.d1, a.d2}; }
    friend constexpr Jet operator+(double a, const Jet& b) { return {a + b.value, b.d1, b.d2}; }
    friend constexpr Jet operator-(const Jet& a, double b) { return {a.value - b, a.d1, a.d2}; }
    friend constexpr Jet operator-(double a, const Jet& b) { return {a - b.value, -b.d1, -b.d2}; }
    friend constexpr Jet operator*(const Jet& a, double b)
    {
        return {a.value * b, a.d1 * b, a.d2 * b};
    }
    friend constexpr Jet operator*(double a, const Jet& b)
    {
        return {a * b.value, a * b.d1, a * b.d2};
    }
    friend constexpr Jet operator/(const Jet& a, double b) { return a * (1.0 / b); }
    friend constexpr Jet operator/(double a, const Jet& b) { return Jet(a) / b; }
    Jet& operator+=(const Jet& b) { return *this = *this + b; }
    Jet& operator-=(const Jet& b) { return *this = *this - b; }
    Jet& operator*=(const Jet& b) { return *this = *this * b; }

    // f(a) from f, f' and f'' at a.value: (f o a)' = f' a', (f o a)'' = f'' a'^2 + f' a''.
    static constexpr Jet chain(const Jet& a, double f, double first, double second)
    {
        return {f, first * a.d1, second * a.d1 * a.d1 + first * a.d2};
    }

    friend Jet sin(const Jet& a)
    {
        const double s = std::sin(a.value), c = std::cos(a.value);
        return chain(a, s, c, -s);
    }
    friend Jet cos(const Jet& a)
    {
        const double s = std::sin(a.value), c = std::cos(a.value);
        return chain(a, c, -s, -c);
    }
    friend Jet sqrt(const Jet& a)
    {
        // s^2 = a  =>  2 s s' = a',  2 s s'' + 2 s'^2 = a''.
        const double s = std::sqrt(a.value);
        const double s1 = a.d1 / (2.0 * s);
        return {s, s1, (a.d2 - 2.0 * s1 * s1) / (2.0 * s)};
    }
    friend Jet atan2(const Jet& y, const Jet& x)
    {
        // angle' = n / r with n = x y' - y x', r = x^2 + y^2; angle'' = (n' - angle' r') / r.
        const double r = x.value * x.value + y.value * y.value;
        const double n = x.value * y.d1 - y.value * x.d1;
        const double a1 = n / r;
        const double n1 = x.value * y.d2 - y.value * x.d2;
        const double r1 = 2.0 * (x.value * x.d1 + y.value * y.d1);
        return {std::atan2(y.value, x.value), a1, (n1 - a1 * r1) / r};
    }
};

} // namespace genu::model
