#pragma once
// Small value types shared by the whole library: 3-vectors and unit quaternions.
// Quaternions are stored and written w, x, y, z everywhere (Hamilton product; a vector
// x is rotated body to world as q x q*). glTF's x, y, z, w order appears only in the glTF writer.

#include <cmath>

namespace scriptmotion {

/// A vector in 3-D, in the spec's own length units.
struct Vec3 {
    double x = 0, y = 0, z = 0;

    constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
    constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3 operator*(double k) const { return {x * k, y * k, z * k}; }
    constexpr Vec3 operator/(double k) const { return {x / k, y / k, z / k}; }
    constexpr Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
    constexpr Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
    constexpr bool operator==(const Vec3&) const = default;
};

constexpr Vec3 operator*(double k, const Vec3& v) { return v * k; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& v) { return std::sqrt(dot(v, v)); }

/// v / |v| for any finite v: v is first scaled by a power of two (exactly) to its largest
/// component, so that |v|^2 neither overflows nor underflows; where it would not, the bits
/// are those of v / |v|. The zero vector gives NaN.
inline Vec3 direction(const Vec3& v) {
    const int e = std::ilogb(std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z))));
    const Vec3 scaled{std::scalbn(v.x, -e), std::scalbn(v.y, -e), std::scalbn(v.z, -e)};
    return scaled / norm(scaled);
}

/// A quaternion w + x i + y j + z k; orientations are unit quaternions.
struct Quat {
    double w = 1, x = 0, y = 0, z = 0;

    constexpr Vec3 vec() const { return {x, y, z}; }
    constexpr Quat operator-() const { return {-w, -x, -y, -z}; }
    constexpr Quat operator*(double k) const { return {w * k, x * k, y * k, z * k}; }
    constexpr Quat operator+(const Quat& o) const { return {w + o.w, x + o.x, y + o.y, z + o.z}; }
    constexpr bool operator==(const Quat&) const = default;
};

/// Hamilton product a b.
constexpr Quat operator*(const Quat& a, const Quat& b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }
constexpr double dot(const Quat& a, const Quat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Quat& q) { return std::sqrt(dot(q, q)); }

/// v rotated by the unit quaternion q: q v q*.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) {
    const Quat r = q * Quat{0, v.x, v.y, v.z} * conjugate(q);
    return r.vec();
}

}  // namespace scriptmotion
