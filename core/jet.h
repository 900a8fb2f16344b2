// Second-order forward-mode automatic differentiation along one parameter.
//
// A Jet<T> carries f(t), f'(t) and f''(t). Running the irradiance kernel on
// Jets whose receiver point is p + t d gives the exact first and second
// directional derivatives of E along the line, with the same code path as
// the value (issue "foundation": exact derivatives, no finite differences).
// Branches in the kernel (horizon clipping, one-sidedness) compare values
// only, so the derivative is that of the branch taken: exact wherever E is
// twice differentiable.
#pragma once

#include <cmath>

namespace isolux {

template <class T>
struct Jet {
  T v{}, d{}, dd{};  // value, first and second derivative

  constexpr Jet() = default;
  constexpr Jet(T value) : v(value) {}  // NOLINT: constants promote implicitly
  constexpr Jet(T value, T first, T second) : v(value), d(first), dd(second) {}
  static constexpr Jet variable(T value) { return Jet(value, T(1), T(0)); }

  constexpr Jet operator-() const { return {-v, -d, -dd}; }
  constexpr Jet& operator+=(const Jet& o) {
    v += o.v;
    d += o.d;
    dd += o.dd;
    return *this;
  }
  constexpr Jet& operator-=(const Jet& o) {
    v -= o.v;
    d -= o.d;
    dd -= o.dd;
    return *this;
  }
  constexpr Jet& operator*=(const Jet& o) {
    // (fg)'' = f''g + 2f'g' + fg''
    const T nv = v * o.v;
    const T nd = d * o.v + v * o.d;
    const T ndd = dd * o.v + T(2) * d * o.d + v * o.dd;
    v = nv;
    d = nd;
    dd = ndd;
    return *this;
  }
  constexpr Jet& operator/=(const Jet& o) {
    // q = f/g: q' = (f' - q g')/g, q'' = (f'' - 2 q' g' - q g'')/g
    const T q = v / o.v;
    const T qd = (d - q * o.d) / o.v;
    const T qdd = (dd - T(2) * qd * o.d - q * o.dd) / o.v;
    v = q;
    d = qd;
    dd = qdd;
    return *this;
  }
};

template <class T>
constexpr Jet<T> operator+(Jet<T> a, const Jet<T>& b) {
  return a += b;
}
template <class T>
constexpr Jet<T> operator-(Jet<T> a, const Jet<T>& b) {
  return a -= b;
}
template <class T>
constexpr Jet<T> operator*(Jet<T> a, const Jet<T>& b) {
  return a *= b;
}
template <class T>
constexpr Jet<T> operator/(Jet<T> a, const Jet<T>& b) {
  return a /= b;
}
template <class T>
constexpr Jet<T> operator*(Jet<T> a, const T& s) {
  return {a.v * s, a.d * s, a.dd * s};
}
template <class T>
constexpr Jet<T> operator*(const T& s, Jet<T> a) {
  return {a.v * s, a.d * s, a.dd * s};
}
template <class T>
constexpr Jet<T> operator+(Jet<T> a, const T& s) {
  return {a.v + s, a.d, a.dd};
}
template <class T>
constexpr Jet<T> operator-(Jet<T> a, const T& s) {
  return {a.v - s, a.d, a.dd};
}
template <class T>
constexpr Jet<T> operator-(const T& s, Jet<T> a) {
  return {s - a.v, -a.d, -a.dd};
}

template <class T>
constexpr bool operator<(const Jet<T>& a, const Jet<T>& b) {
  return a.v < b.v;
}
template <class T>
constexpr bool operator>(const Jet<T>& a, const Jet<T>& b) {
  return a.v > b.v;
}
template <class T>
constexpr bool operator<=(const Jet<T>& a, const Jet<T>& b) {
  return a.v <= b.v;
}
template <class T>
constexpr bool operator>=(const Jet<T>& a, const Jet<T>& b) {
  return a.v >= b.v;
}

// Chain rule for a unary function with value f, derivative f1, second f2.
template <class T>
constexpr Jet<T> chain(const Jet<T>& x, T f, T f1, T f2) {
  return {f, f1 * x.d, f2 * x.d * x.d + f1 * x.dd};
}

template <class T>
Jet<T> sqrt(const Jet<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  const T f1 = T(0.5) / s;
  return chain(x, s, f1, -f1 / (T(2) * x.v));
}

template <class T>
Jet<T> abs(const Jet<T>& x) {
  return x.v < T(0) ? -x : x;
}

template <class T>
Jet<T> atan(const Jet<T>& x) {
  using std::atan;
  const T den = T(1) + x.v * x.v;
  const T f1 = T(1) / den;
  return chain(x, atan(x.v), f1, -T(2) * x.v * f1 * f1);
}

// atan2(y, x) = angle of (x, y); derivative through the angle's differential
// dθ = (x dy - y dx)/(x²+y²), valid wherever (x, y) != 0.
template <class T>
Jet<T> atan2(const Jet<T>& y, const Jet<T>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  const T num1 = x.v * y.d - y.v * x.d;
  const T d1 = num1 / r2;
  // d/dt (num1 / r2): num1' = x y'' - y x'' (the x'y' terms cancel).
  const T num1d = x.v * y.dd - y.v * x.dd;
  const T r2d = T(2) * (x.v * x.d + y.v * y.d);
  const T d2 = (num1d - d1 * r2d) / r2;
  return {atan2(y.v, x.v), d1, d2};
}

template <class T>
Jet<T> log(const Jet<T>& x) {
  using std::log;
  const T f1 = T(1) / x.v;
  return chain(x, log(x.v), f1, -f1 * f1);
}

template <class T>
Jet<T> log1p(const Jet<T>& x) {
  using std::log1p;
  const T f1 = T(1) / (T(1) + x.v);
  return chain(x, log1p(x.v), f1, -f1 * f1);
}

template <class T>
Jet<T> acos(const Jet<T>& x) {
  using std::acos;
  using std::sqrt;
  const T s = T(1) - x.v * x.v;
  const T f1 = -T(1) / sqrt(s);
  return chain(x, acos(x.v), f1, f1 * x.v / s);
}

template <class T>
Jet<T> cos(const Jet<T>& x) {
  using std::cos;
  using std::sin;
  const T c = cos(x.v);
  return chain(x, c, -sin(x.v), -c);
}

template <class T>
Jet<T> sin(const Jet<T>& x) {
  using std::cos;
  using std::sin;
  const T s = sin(x.v);
  return chain(x, s, cos(x.v), -s);
}

// The scalar part of any number the kernel works on.
template <class T>
T valueOf(const T& x) {
  return x;
}
template <class T>
auto valueOf(const Jet<T>& x) {
  return valueOf(x.v);
}

}  // namespace isolux
