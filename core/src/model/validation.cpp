#include "stewart/model/validation.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

namespace stewart {

namespace {

void checkJoints(Problems& out, const std::string& key, const Joints& joints) {
    for (int i = 0; i < kLegCount; ++i)
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(joints(k, i)))
                out.push_back({"", key + "[" + std::to_string(i) + "][" + std::to_string(k) + "]",
                               "must be a finite number, got " + formatValue(joints(k, i))});
    if (!joints.allFinite())
        return;
    for (int i = 0; i < kLegCount; ++i)
        for (int j = i + 1; j < kLegCount; ++j)
            if ((joints.col(i) - joints.col(j)).norm() < kCoincidentJointDistance)
                out.push_back({"", key,
                               "joints " + std::to_string(i + 1) + " and " + std::to_string(j + 1) +
                                   " coincide (distance " +
                                   formatValue((joints.col(i) - joints.col(j)).norm()) +
                                   " m); joints must be at least " + formatValue(kCoincidentJointDistance) +
                                   " m apart"});
}

//! Symmetric joints are checked only when the parameters they come from are valid.
void checkSymmetricJoints(Problems& out, const Design& d, bool geometry_valid) {
    if (!geometry_valid)
        return;
    Problems joints;
    auto [base, platform] = symmetricJoints(d.symmetric);
    checkJoints(joints, "geometry.base_joints", base);
    checkJoints(joints, "geometry.platform_joints", platform);
    for (auto& p : joints) { // name the parameters the user can change
        if (p.path == "geometry.base_joints")
            p.path = "geometry.base_half_angle", p.message += " (α_b = 0 puts each pair on one point)";
        else if (p.path == "geometry.platform_joints")
            p.path = "geometry.platform_half_angle", p.message += " (α_a = 0 puts each pair on one point)";
        out.push_back(std::move(p));
    }
}

//! The payload's inertia matrix I_c [kg m²] must be a real body's: symmetric, positive definite, and its
//! principal moments I_1 ≤ I_2 ≤ I_3 must satisfy I_3 ≤ I_1 + I_2 (every body's do; a point mass has no
//! inertia here). Checked only when every entry is finite (the rows report the others).
void checkInertia(Problems& out, const Matrix3& inertia) {
    if (!inertia.allFinite())
        return;
    const std::string path = "payload.inertia";
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (inertia(i, j) != inertia(j, i)) {
                out.push_back({"", path + "[" + std::to_string(j) + "][" + std::to_string(i) + "]",
                               "must equal payload.inertia[" + std::to_string(i) + "][" + std::to_string(j) +
                                   "] (" + formatValue(inertia(i, j)) +
                                   " kg·m²): the inertia matrix is symmetric, got " +
                                   formatValue(inertia(j, i))});
                return;
            }
    const Eigen::SelfAdjointEigenSolver<Matrix3> eigen(inertia, Eigen::EigenvaluesOnly);
    const Vector3 moments = eigen.eigenvalues(); // ascending
    auto list = [&] {
        return "[" + formatValue(moments[0]) + ", " + formatValue(moments[1]) + ", " +
               formatValue(moments[2]) + "] kg·m²";
    };
    if (moments[0] <= 0.0) {
        out.push_back({"", path,
                       "must be positive definite (a body has a positive moment about every axis), got "
                       "principal moments " +
                           list()});
        return;
    }
    // A relative tolerance so a thin plate (I_3 = I_1 + I_2 exactly, up to rounding) is accepted.
    if (moments[2] > (moments[0] + moments[1]) * (1.0 + 1e-12))
        out.push_back({"", path,
                       "principal moments must satisfy the triangle inequality I_3 <= I_1 + I_2 (no mass "
                       "distribution has others), got " +
                           list()});
}

} // namespace

Problems validate(const Design& d) {
    Problems out;
    // Every value of the parameter table within its range.
    bool symmetric_valid = true;
    for (const ParameterSpec& spec : designParameters()) {
        if (!appliesTo(spec, d.kind) || !isPresent(spec, d))
            continue;
        if (auto p = checkParameter(spec, spec.get(d))) {
            symmetric_valid = symmetric_valid && !spec.symmetric_only;
            out.push_back(std::move(*p));
        }
    }
    // Rules across fields.
    if (d.kind == GeometryKind::Symmetric) {
        checkSymmetricJoints(out, d, symmetric_valid);
    } else {
        checkJoints(out, "geometry.base_joints", d.base_joints);
        checkJoints(out, "geometry.platform_joints", d.platform_joints);
    }
    if (std::isfinite(d.limits.leg_length_min) && std::isfinite(d.limits.leg_length_max) &&
        d.limits.leg_length_min >= d.limits.leg_length_max)
        out.push_back({"", "limits.leg_length_max",
                       "must be greater than limits.leg_length_min (" + formatValue(d.limits.leg_length_min) +
                           "), got " + formatValue(d.limits.leg_length_max)});
    checkInertia(out, d.payload.inertia);
    return out;
}

Result<Design> makeSymmetricDesign(const SymmetricGeometry& geometry, double home_height,
                                   double weighting_length) {
    Design d;
    d.kind = GeometryKind::Symmetric;
    d.symmetric = geometry;
    d.home_height = home_height;
    d.weighting_length = weighting_length;
    Result<Design> r;
    r.problems = validate(d);
    if (r.problems.empty()) {
        d.updateJoints();
        r.value = d;
    }
    return r;
}

Result<Design> makeGeneralDesign(const Joints& base_joints, const Joints& platform_joints, double home_height,
                                 double weighting_length) {
    Design d;
    d.kind = GeometryKind::General;
    d.base_joints = base_joints;
    d.platform_joints = platform_joints;
    d.home_height = home_height;
    d.weighting_length = weighting_length;
    Result<Design> r;
    r.problems = validate(d);
    if (r.problems.empty())
        r.value = d;
    return r;
}

std::optional<Problem> setParameter(Design& design, const ParameterSpec& spec, double value) {
    if (!appliesTo(spec, design.kind))
        return Problem{"", std::string(spec.json_path),
                       "applies only to a symmetric geometry; this design is general"};
    if (auto p = checkParameter(spec, value))
        return p;
    Design candidate = design;
    spec.set(candidate, value);
    candidate.updateJoints();
    Problems problems = validate(candidate);
    if (!problems.empty())
        return problems.front();
    design = std::move(candidate);
    return std::nullopt;
}

Problems setJointCoordinate(Design& design, JointSide side, int leg, int axis, double value) {
    const std::string path =
        (side == JointSide::Base ? "geometry.base_joints[" : "geometry.platform_joints[") +
        std::to_string(leg) + "][" + std::to_string(axis) + "]";
    if (leg < 0 || leg >= kLegCount || axis < 0 || axis > 2)
        return {Problem{"", path, "no such joint coordinate"}};
    if (design.kind != GeometryKind::General)
        return {Problem{"", path,
                        "joints of a symmetric geometry follow from its parameters; make it general first"}};
    if (!std::isfinite(value))
        return {Problem{"", path, "must be a finite number, got " + formatValue(value)}};
    Design candidate = design;
    (side == JointSide::Base ? candidate.base_joints : candidate.platform_joints)(axis, leg) = value;
    Problems problems = validate(candidate);
    if (problems.empty())
        design = std::move(candidate);
    return problems;
}

} // namespace stewart
