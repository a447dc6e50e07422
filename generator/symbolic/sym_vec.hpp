// Small fixed-size vector algebra over GiNaC expressions (3-vectors, 3x3).
#pragma once

#include <ginac/ginac.h>

#include <array>

namespace mbgen::sym {

using Vec3 = std::array<GiNaC::ex, 3>;
using Mat3 = std::array<Vec3, 3>;  ///< row-major: m[row][col]

inline Vec3 zero3() { return {GiNaC::ex(0), GiNaC::ex(0), GiNaC::ex(0)}; }
inline Mat3 identity3() {
  return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
}

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator*(const GiNaC::ex& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }

inline GiNaC::ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// m * v
inline Vec3 mul(const Mat3& m, const Vec3& v) {
  return {dot(m[0], v), dot(m[1], v), dot(m[2], v)};
}

/// m^T * v
inline Vec3 mul_transposed(const Mat3& m, const Vec3& v) {
  Vec3 r;
  for (int j = 0; j < 3; ++j) r[j] = m[0][j] * v[0] + m[1][j] * v[1] + m[2][j] * v[2];
  return r;
}

inline Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
  return r;
}

inline Mat3 transpose(const Mat3& a) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[i][j] = a[j][i];
  return r;
}

}  // namespace mbgen::sym
