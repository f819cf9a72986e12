// Transform: an affine or projective map as a 4×4 matrix m acting on column vectors,
// p' = m · (p, 1). Named destination-from-source: worldFromObject(pObject) is a world point.
// The inverse is kept alongside so normals transform without a per-call inversion.
#pragma once

#include <array>

#include "math/vec3.h"

namespace penumbra {

struct Mat4 {
    std::array<std::array<float, 4>, 4> m{};  // m[row][column]

    static Mat4 identity();
    Mat4 operator*(const Mat4& b) const;
    Mat4 transposed() const;
    // General 4×4 inverse (Gauss–Jordan with partial pivoting, in double).
    // Returns false and leaves `out` untouched when the matrix is singular.
    bool inverse(Mat4& out) const;
};

class Transform {
  public:
    Transform() : m_(Mat4::identity()), mInv_(Mat4::identity()) {}
    Transform(const Mat4& m, const Mat4& mInv) : m_(m), mInv_(mInv) {}

    static Transform translate(const Vec3& delta);
    static Transform scale(const Vec3& s);
    // Rotation by `degrees` about `axis` (need not be unit), right-handed.
    static Transform rotate(float degrees, const Vec3& axis);
    // Camera space: x right, y up, looking along -z (the OpenGL / Houdini convention).
    static Transform cameraFromWorld(const Vec3& position, const Vec3& lookAt, const Vec3& up);

    Transform operator*(const Transform& b) const { return {m_ * b.m_, b.mInv_ * mInv_}; }
    Transform inverse() const { return {mInv_, m_}; }
    const Mat4& matrix() const { return m_; }
    const Mat4& inverseMatrix() const { return mInv_; }

    // point and vector are inline: a camera ray and a hit's depth (and a mesh hit's object-space
    // point) take one each, where a call cost half as much again as the arithmetic.
    Vec3 point(const Vec3& p) const {  // homogeneous divide applied when w != 1
        const auto& a = m_.m;
        const float x = a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + a[0][3];
        const float y = a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + a[1][3];
        const float z = a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + a[2][3];
        const float w = a[3][0] * p.x + a[3][1] * p.y + a[3][2] * p.z + a[3][3];
        return w == 1.0f ? Vec3(x, y, z) : Vec3(x, y, z) / w;
    }
    Vec3 vector(const Vec3& v) const {
        const auto& a = m_.m;
        return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z, a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
                a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
    }
    Vec3 normal(const Vec3& n) const;  // by the inverse transpose; not normalised
    // By the transpose of the linear part: a gradient of f in the destination space becomes the
    // gradient of f∘(this map) in the source space (the chain rule).
    Vec3 vectorTransposed(const Vec3& v) const;
    // True when the linear part flips orientation (negative determinant).
    bool swapsHandedness() const;

  private:
    Mat4 m_, mInv_;
};

}  // namespace penumbra
