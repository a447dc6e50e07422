// A scalar that counts the arithmetic done with it, for the "Operations:" line of an emitted
// function: zero g_ops, make one call with Counted inputs, compare g_ops with the documented
// counts. A sign is not an operation (the emitter does not count it either).
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace mbgen::test {

struct Ops {
  long add = 0, mul = 0, div = 0, trig = 0;
};
inline Ops g_ops;

struct Counted {
  double v = 0.0;
  Counted() = default;
  explicit Counted(double x) : v(x) {}
};
inline Counted operator+(Counted a, Counted b) { return ++g_ops.add, Counted(a.v + b.v); }
inline Counted operator-(Counted a, Counted b) { return ++g_ops.add, Counted(a.v - b.v); }
inline Counted operator*(Counted a, Counted b) { return ++g_ops.mul, Counted(a.v * b.v); }
inline Counted operator/(Counted a, Counted b) { return ++g_ops.div, Counted(a.v / b.v); }
inline Counted operator-(Counted a) { return Counted(-a.v); }
inline Counted& operator+=(Counted& a, Counted b) { return a = a + b; }
inline Counted& operator-=(Counted& a, Counted b) { return a = a - b; }
inline Counted& operator*=(Counted& a, Counted b) { return a = a * b; }
inline bool operator>(Counted a, Counted b) { return a.v > b.v; }
inline Counted sin(Counted a) { return ++g_ops.trig, Counted(std::sin(a.v)); }
inline Counted cos(Counted a) { return ++g_ops.trig, Counted(std::cos(a.v)); }

}  // namespace mbgen::test

template <>
struct Eigen::NumTraits<mbgen::test::Counted> : Eigen::GenericNumTraits<double> {
  using Real = mbgen::test::Counted;
  using NonInteger = mbgen::test::Counted;
  using Nested = mbgen::test::Counted;
  using Literal = mbgen::test::Counted;
  enum { RequireInitialization = 1 };
};
