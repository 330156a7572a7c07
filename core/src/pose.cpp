#include "stewart/pose.h"

#include <Eigen/Geometry>

#include <cmath>

namespace stewart {

Matrix3 Pose::rotation() const {
    // R = Rz(rz) Ry(ry) Rx(rx), written out to avoid three matrix products on the hot path.
    const double cx = std::cos(rx), sx = std::sin(rx);
    const double cy = std::cos(ry), sy = std::sin(ry);
    const double cz = std::cos(rz), sz = std::sin(rz);
    Matrix3 R;
    R << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx, //
        sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,  //
        -sy, cy * sx, cy * cx;
    return R;
}

Vector6 Pose::vector() const {
    Vector6 q;
    q << x, y, z, rx, ry, rz;
    return q;
}

Pose Pose::fromVector(const Vector6& q) {
    return Pose{q[0], q[1], q[2], q[3], q[4], q[5]};
}

double Pose::operator[](int k) const {
    switch (k) {
    case 0:
        return x;
    case 1:
        return y;
    case 2:
        return z;
    case 3:
        return rx;
    case 4:
        return ry;
    case 5:
        return rz;
    default:
        throw StewartError("pose coordinate index out of range");
    }
}

double& Pose::operator[](int k) {
    switch (k) {
    case 0:
        return x;
    case 1:
        return y;
    case 2:
        return z;
    case 3:
        return rx;
    case 4:
        return ry;
    case 5:
        return rz;
    default:
        throw StewartError("pose coordinate index out of range");
    }
}

int poseCoordinateIndex(std::string_view name) {
    for (int k = 0; k < 6; ++k)
        if (kPoseCoordinateNames[k] == name)
            return k;
    return -1;
}

bool isFinite(const Pose& pose) {
    return pose.vector().allFinite();
}

} // namespace stewart
