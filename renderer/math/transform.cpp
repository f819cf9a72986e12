#include "math/transform.h"

#include <cmath>
#include <utility>

namespace penumbra {

Mat4 Mat4::identity() {
    Mat4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
    return r;
}

Mat4 Mat4::operator*(const Mat4& b) const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;  // double accumulation keeps composed transforms tight
            for (int k = 0; k < 4; ++k) s += double(m[i][k]) * double(b.m[k][j]);
            r.m[i][j] = float(s);
        }
    return r;
}

Mat4 Mat4::transposed() const {
    Mat4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
    return r;
}

bool Mat4::inverse(Mat4& out) const {
    double a[4][8];
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            a[i][j] = m[i][j];
            a[i][j + 4] = i == j ? 1.0 : 0.0;
        }
    for (int c = 0; c < 4; ++c) {
        int pivot = c;
        for (int r = c + 1; r < 4; ++r)
            if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
        if (a[pivot][c] == 0.0 || !std::isfinite(a[pivot][c])) return false;
        if (pivot != c)
            for (int j = 0; j < 8; ++j) std::swap(a[c][j], a[pivot][j]);
        const double inv = 1.0 / a[c][c];
        for (int j = 0; j < 8; ++j) a[c][j] *= inv;
        for (int r = 0; r < 4; ++r) {
            if (r == c) continue;
            const double f = a[r][c];
            for (int j = 0; j < 8; ++j) a[r][j] -= f * a[c][j];
        }
    }
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) out.m[i][j] = float(a[i][j + 4]);
    return true;
}

Transform Transform::translate(const Vec3& d) {
    Mat4 m = Mat4::identity(), mInv = Mat4::identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][3] = d[i];
        mInv.m[i][3] = -d[i];
    }
    return {m, mInv};
}

Transform Transform::scale(const Vec3& s) {
    Mat4 m = Mat4::identity(), mInv = Mat4::identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][i] = s[i];
        mInv.m[i][i] = 1.0f / s[i];
    }
    return {m, mInv};
}

Transform Transform::rotate(float degrees, const Vec3& axis) {
    const Vec3d a = normalize(Vec3d(axis));
    const double theta = double(degrees) * M_PI / 180.0;
    const double c = std::cos(theta), s = std::sin(theta), C = 1 - c;
    Mat4 m = Mat4::identity();
    const double r[3][3] = {{a.x * a.x * C + c, a.x * a.y * C - a.z * s, a.x * a.z * C + a.y * s},
                            {a.y * a.x * C + a.z * s, a.y * a.y * C + c, a.y * a.z * C - a.x * s},
                            {a.z * a.x * C - a.y * s, a.z * a.y * C + a.x * s, a.z * a.z * C + c}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m.m[i][j] = float(r[i][j]);
    return {m, m.transposed()};  // a rotation's inverse is its transpose
}

Transform Transform::cameraFromWorld(const Vec3& position, const Vec3& lookAt, const Vec3& up) {
    const Vec3d forward = normalize(Vec3d(lookAt) - Vec3d(position));
    const Vec3d right = normalize(cross(forward, Vec3d(up)));
    const Vec3d trueUp = cross(right, forward);
    // worldFromCamera columns: right, up, -forward, position.
    Mat4 worldFromCamera = Mat4::identity();
    const Vec3d cols[3] = {right, trueUp, -forward};
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) worldFromCamera.m[i][j] = float(cols[j][i]);
    for (int i = 0; i < 3; ++i) worldFromCamera.m[i][3] = position[i];
    Mat4 cameraFromWorld;
    worldFromCamera.inverse(cameraFromWorld);
    return {cameraFromWorld, worldFromCamera};
}

Vec3 Transform::vectorTransposed(const Vec3& v) const {
    const auto& a = m_.m;
    return {a[0][0] * v.x + a[1][0] * v.y + a[2][0] * v.z, a[0][1] * v.x + a[1][1] * v.y + a[2][1] * v.z,
            a[0][2] * v.x + a[1][2] * v.y + a[2][2] * v.z};
}

Vec3 Transform::normal(const Vec3& n) const {
    const auto& a = mInv_.m;  // transpose of the inverse
    return {a[0][0] * n.x + a[1][0] * n.y + a[2][0] * n.z, a[0][1] * n.x + a[1][1] * n.y + a[2][1] * n.z,
            a[0][2] * n.x + a[1][2] * n.y + a[2][2] * n.z};
}

bool Transform::swapsHandedness() const {
    const auto& a = m_.m;
    const double det = double(a[0][0]) * (double(a[1][1]) * a[2][2] - double(a[1][2]) * a[2][1]) -
                       double(a[0][1]) * (double(a[1][0]) * a[2][2] - double(a[1][2]) * a[2][0]) +
                       double(a[0][2]) * (double(a[1][0]) * a[2][1] - double(a[1][1]) * a[2][0]);
    return det < 0;
}

}  // namespace penumbra
