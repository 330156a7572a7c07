#include "stewart/optimisation/variables.h"

#include "stewart/model/validation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>

namespace stewart::optimisation {

namespace {

constexpr std::string_view kAxisNames = "xyz";

struct JointName {
    bool platform = false;
    int joint = 0; // 0..5
    int axis = 0;  // 0..2
};

//! `base_joint_I_C` / `platform_joint_I_C`, or nullopt.
std::optional<JointName> parseJointName(std::string_view name) {
    JointName j;
    if (name.starts_with("base_joint_"))
        name.remove_prefix(11);
    else if (name.starts_with("platform_joint_"))
        name.remove_prefix(15), j.platform = true;
    else
        return std::nullopt;
    if (name.size() != 3 || name[1] != '_' || name[0] < '1' || name[0] > '6')
        return std::nullopt;
    const auto axis = kAxisNames.find(name[2]);
    if (axis == std::string_view::npos)
        return std::nullopt;
    j.joint = name[0] - '1';
    j.axis = static_cast<int>(axis);
    return j;
}

std::string jointName(bool platform, int joint, int axis) {
    return std::string(platform ? "platform_joint_" : "base_joint_") + std::to_string(joint + 1) + "_" +
           kAxisNames[static_cast<size_t>(axis)];
}

Problem problem(std::string_view name, std::string message) {
    return Problem{"", std::string(name), std::move(message)};
}

bool insideValidRange(const ParameterSpec& spec, double v) {
    return !checkParameter(spec, v).has_value();
}

} // namespace

std::string_view Variable::unit() const {
    return parameter ? parameter->si_unit : std::string_view("m");
}

double Variable::get(const Design& design) const {
    if (parameter)
        return parameter->get(design);
    const Joints& joints = platform ? design.platform_joints : design.base_joints;
    return joints(axis, joint);
}

Result<Variable> makeVariable(const Design& design, std::string_view name, std::optional<double> minimum,
                              std::optional<double> maximum, bool keep_symmetry) {
    Result<Variable> r;
    Variable v;
    v.name = std::string(name);
    double lo = 0.0, hi = 0.0;
    if (const ParameterSpec* spec = findParameter(name)) {
        v.parameter = spec;
        v.name = std::string(spec->name);
        if (spec->type != ParameterType::Real) {
            r.problems.push_back(problem(name, "is not a real number and cannot be optimised"));
            return r;
        }
        if (!appliesTo(*spec, design.kind)) {
            r.problems.push_back(
                problem(name, "applies only to a symmetric geometry; this design is general"));
            return r;
        }
        const double value = spec->get(design);
        lo = std::min(spec->slider_minimum, value);
        hi = std::max(spec->slider_maximum, value);
        for (const auto& [bound, label] : {std::pair{minimum, "minimum"}, std::pair{maximum, "maximum"}})
            if (bound && std::isfinite(*bound) && !insideValidRange(*spec, *bound))
                r.problems.push_back(problem(
                    name, std::string(label) + " " + formatValue(*bound) + " " + std::string(spec->si_unit) +
                              " is outside the valid range " + describeRange(*spec)));
    } else if (const auto joint = parseJointName(name)) {
        if (design.kind != GeometryKind::General) {
            r.problems.push_back(problem(name, "joint coordinates are variables of a general design only; "
                                               "vary the symmetric parameters instead"));
            return r;
        }
        if (keep_symmetry && joint->joint >= 2) {
            r.problems.push_back(problem(name, "follows joint " + std::to_string(joint->joint - 1) +
                                                   " by the three-fold symmetry; vary joints 1 and 2"));
            return r;
        }
        v.platform = joint->platform;
        v.joint = joint->joint;
        v.axis = joint->axis;
        const Joints& joints = v.platform ? design.platform_joints : design.base_joints;
        const double half = std::max(0.05, 0.5 * joints.colwise().norm().maxCoeff());
        lo = v.get(design) - half;
        hi = v.get(design) + half;
    } else {
        r.problems.push_back(problem(name, "is not a real design parameter (docs/design-file.md) or a joint "
                                           "coordinate base_joint_I_C / platform_joint_I_C"));
        return r;
    }
    for (const auto& [bound, label] : {std::pair{minimum, "minimum"}, std::pair{maximum, "maximum"}})
        if (bound && !std::isfinite(*bound))
            r.problems.push_back(
                problem(name, std::string(label) + " must be a finite number, got " + formatValue(*bound)));
    if (!r.problems.empty())
        return r;
    v.minimum = minimum.value_or(lo);
    v.maximum = maximum.value_or(hi);
    if (!(v.minimum < v.maximum)) {
        r.problems.push_back(problem(name, "minimum " + formatValue(v.minimum) + " must be < maximum " +
                                               formatValue(v.maximum)));
        return r;
    }
    const double value = v.get(design);
    if (value < v.minimum || value > v.maximum) {
        r.problems.push_back(problem(name, "the design's value " + formatValue(value) + " " +
                                               std::string(v.unit()) + " is outside the bounds [" +
                                               formatValue(v.minimum) + ", " + formatValue(v.maximum) + "]"));
        return r;
    }
    r.value = v;
    return r;
}

std::vector<std::string> variableNames(const Design& design, bool keep_symmetry) {
    std::vector<std::string> names;
    for (const ParameterSpec& spec : designParameters())
        if (spec.type == ParameterType::Real && appliesTo(spec, design.kind))
            names.emplace_back(spec.name);
    if (design.kind == GeometryKind::General)
        for (const bool platform : {false, true})
            for (int joint = 0; joint < (keep_symmetry ? 2 : kLegCount); ++joint)
                for (int axis = 0; axis < 3; ++axis)
                    names.push_back(jointName(platform, joint, axis));
    return names;
}

std::optional<Problem> applyVariables(Design& design, const std::vector<Variable>& variables,
                                      const std::vector<double>& values, bool keep_symmetry) {
    bool plate_varied[2] = {false, false};
    for (size_t k = 0; k < variables.size(); ++k) {
        const Variable& v = variables[k];
        if (v.parameter) {
            if (auto p = checkParameter(*v.parameter, values[k]))
                return p;
            v.parameter->set(design, values[k]);
        } else {
            (v.platform ? design.platform_joints : design.base_joints)(v.axis, v.joint) = values[k];
            plate_varied[v.platform ? 1 : 0] = true;
        }
    }
    if (keep_symmetry)
        for (int plate = 0; plate < 2; ++plate) {
            if (!plate_varied[plate])
                continue;
            Joints& joints = plate == 1 ? design.platform_joints : design.base_joints;
            for (int turn = 1; turn < 3; ++turn) {
                const Eigen::Matrix3d R(
                    Eigen::AngleAxisd(turn * 2.0 * std::numbers::pi / 3.0, Vector3::UnitZ()));
                for (int j = 0; j < 2; ++j)
                    joints.col(2 * turn + j) = R * joints.col(j);
            }
        }
    design.updateJoints();
    Problems problems = validate(design);
    if (!problems.empty())
        return problems.front();
    return std::nullopt;
}

} // namespace stewart::optimisation
