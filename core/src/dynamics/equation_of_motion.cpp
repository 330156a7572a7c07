#include "stewart/dynamics/equation_of_motion.h"
#include "stewart/dynamics/moving_body.h"

#include "stewart/kinematics/forward.h"
#include "stewart/kinematics/inverse.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <cmath>

namespace stewart::dynamics {

namespace {

Matrix3 skew(const Vector3& a) {
    Matrix3 s;
    s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    return s;
}

bool hasStrutInertia(const Struts& s) {
    return s.lower.mass > 0 || s.lower.inertia > 0 || s.upper.mass > 0 || s.upper.inertia > 0;
}

} // namespace

Pose BodyPose::pose() const {
    return poseFromRotation(translation, rotation); // kinematics/forward.h: R = Rz Ry Rx
}

BodyPose perturbed(const BodyPose& x, const Vector6& delta) {
    const Vector3 dtheta = delta.tail<3>();
    const double angle = dtheta.norm();
    const Matrix3 E =
        angle > 0 ? Eigen::AngleAxisd(angle, dtheta / angle).toRotationMatrix() : Matrix3::Identity();
    return {E * x.rotation, x.translation + delta.head<3>()};
}

void evaluateEquationOfMotion(const Design& design, const BodyPose& x, const Vector6& v,
                              EquationOfMotion& out) {
    legVectors(design, x.rotation, x.translation, out.legs);
    jacobian(out.legs, out.jacobian);
    out.leg_speeds.noalias() = out.jacobian * v;

    const RigidBody p = movingBody(design); // the payload, and the top plate when its density is set
    const Vector3& g = design.environment.gravity;
    const double m = p.mass;
    const Vector3 c = x.rotation * p.center_of_mass;
    const Matrix3 Ic = x.rotation * p.inertia * x.rotation.transpose();
    const Matrix3 IO = Ic + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
    const Matrix3 C = skew(c);
    const Vector3 w = v.tail<3>();

    out.mass_matrix.topLeftCorner<3, 3>() = m * Matrix3::Identity();
    out.mass_matrix.topRightCorner<3, 3>() = -m * C;
    out.mass_matrix.bottomLeftCorner<3, 3>() = m * C;
    out.mass_matrix.bottomRightCorner<3, 3>() = IO;
    out.bias.head<3>() = m * w.cross(w.cross(c));
    out.bias.tail<3>() = w.cross(IO * w);
    out.gravity.head<3>() = -m * g;
    out.gravity.tail<3>() = -m * c.cross(g);

    const Struts& s = design.struts;
    if (!hasStrutInertia(s))
        return;
    const double mu_num =
        s.lower.mass * s.lower.center_of_mass * s.lower.center_of_mass + s.lower.inertia + s.upper.inertia;
    for (int i = 0; i < kLegCount; ++i) {
        const double l = out.legs.lengths[i];
        const Vector3 n = out.legs.unit_vectors.col(i);
        const Vector3 r = out.legs.rotated_platform_joints.col(i);
        const Vector3 pdot = v.head<3>() + w.cross(r);
        const double ldot = n.dot(pdot);
        const Vector3 perp = pdot - ldot * n;
        const double a = 1.0 - s.upper.center_of_mass / l;
        const double mu = s.upper.mass * a * a + mu_num / (l * l);
        const double dmu =
            2.0 * s.upper.mass * a * s.upper.center_of_mass / (l * l) - 2.0 * mu_num / (l * l * l);
        const Matrix3 Mi = mu * Matrix3::Identity() + (s.upper.mass - mu) * n * n.transpose();
        // Inertia force at p_i: M_i p̈ + h_i, p̈ = G v̇ + ω×(ω×r), G = [I, −[r]×].
        const Vector3 h = dmu * ldot * perp + ((s.upper.mass - mu) / l - 0.5 * dmu) * perp.squaredNorm() * n +
                          Mi * w.cross(w.cross(r));
        const Matrix3 R = skew(r);
        // Gᵀ M_i G with G = [I, −R]: [[M, −M R], [R M, −R M R]] (Rᵀ = −R).
        const Matrix3 MR = Mi * R;
        out.mass_matrix.topLeftCorner<3, 3>() += Mi;
        out.mass_matrix.topRightCorner<3, 3>() -= MR;
        out.mass_matrix.bottomLeftCorner<3, 3>() += R * Mi;
        out.mass_matrix.bottomRightCorner<3, 3>() -= R * MR;
        out.bias.head<3>() += h;
        out.bias.tail<3>() += r.cross(h);
        const Vector3 weight = s.upper.mass * g + (s.lower.mass * s.lower.center_of_mass -
                                                   s.upper.mass * s.upper.center_of_mass) /
                                                      l * (g - n.dot(g) * n);
        out.gravity.head<3>() -= weight;
        out.gravity.tail<3>() -= r.cross(weight);
    }
}

Vector6 homeLegLengths(const Design& design) {
    return legLengths(design, design.homePose());
}

Vector6 legForces(const Struts& struts, const Vector6& actuator_forces, const Vector6& lengths,
                  const Vector6& home_lengths, const Vector6& leg_speeds) {
    return actuator_forces - struts.stiffness * (lengths - home_lengths) - struts.damping * leg_speeds;
}

Vector6 acceleration(const EquationOfMotion& eom, const Vector6& leg_forces, const Vector6& external_wrench) {
    const Vector6 rhs = eom.jacobian.transpose() * leg_forces + external_wrench - eom.bias - eom.gravity;
    return eom.mass_matrix.llt().solve(rhs);
}

double kineticEnergy(const EquationOfMotion& eom, const Vector6& v) {
    return 0.5 * v.dot(eom.mass_matrix * v);
}

double potentialEnergy(const Design& design, const BodyPose& x, const EquationOfMotion& eom,
                       const Vector6& home_lengths) {
    const Struts& s = design.struts;
    const Vector3& g = design.environment.gravity;
    double e = 0.5 * s.stiffness * (eom.legs.lengths - home_lengths).squaredNorm();
    const RigidBody body = movingBody(design);
    e -= body.mass * g.dot(x.translation + x.rotation * body.center_of_mass);
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 n = eom.legs.unit_vectors.col(i);
        const Vector3 b = eom.legs.platform_joints_in_base.col(i) - eom.legs.vectors.col(i);
        const Vector3 pi = eom.legs.platform_joints_in_base.col(i);
        e -= s.lower.mass * g.dot(b + s.lower.center_of_mass * n) +
             s.upper.mass * g.dot(pi - s.upper.center_of_mass * n);
    }
    return e;
}

} // namespace stewart::dynamics
