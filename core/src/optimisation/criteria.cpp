#include "stewart/optimisation/criteria.h"

#include "stewart/dynamics/modes.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/statics/sizing.h"
#include "stewart/workspace/dexterity.h"
#include "stewart/workspace/margin.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace stewart::optimisation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

//! Half of the requirement travel on each axis [m, rad].
Vector6 halfTravel(const Design& design) {
    const double x = 0.5 * design.requirements.linear_travel_pp;
    const double a = 0.5 * design.requirements.angular_travel_pp;
    return Vector6{x, x, x, a, a, a};
}

bool needsTravel(ObjectiveKind k) {
    return k == ObjectiveKind::MinInverseConditionNumber2 ||
           k == ObjectiveKind::MeanInverseConditionNumber2 ||
           k == ObjectiveKind::MinInverseConditionNumberFrobenius ||
           k == ObjectiveKind::MeanInverseConditionNumberFrobenius;
}

//! Smallest distance between two joints of one plate [m].
double closestJoints(const Joints& joints) {
    double d = kInf;
    for (int i = 0; i < kLegCount; ++i)
        for (int j = i + 1; j < kLegCount; ++j)
            d = std::min(d, (joints.col(i) - joints.col(j)).norm());
    return d;
}

} // namespace

bool maximised(ObjectiveKind kind) {
    return kind != ObjectiveKind::ActuatorForceBox && kind != ObjectiveKind::ActuatorForceBall &&
           kind != ObjectiveKind::LegStroke;
}

std::string_view objectiveUnit(ObjectiveKind kind) {
    switch (kind) {
    case ObjectiveKind::ActuatorForceBox:
    case ObjectiveKind::ActuatorForceBall:
        return "N";
    case ObjectiveKind::LegStroke:
        return "m";
    case ObjectiveKind::LowestNaturalFrequency:
        return "Hz";
    default:
        return "";
    }
}

double defaultConstraintParameter(ConstraintKind kind) {
    switch (kind) {
    case ConstraintKind::JointSpacing:
        return 0.01;
    case ConstraintKind::LowestMode:
        return 2.0;
    default:
        return 0.0;
    }
}

std::vector<Pose> travelPoints(const Design& design) {
    const Pose home = design.homePose();
    const Vector6 h = halfTravel(design);
    std::vector<Pose> points{home};
    for (int axis = 0; axis < 6; ++axis)
        for (const double sign : {-1.0, 1.0}) {
            Pose p = home;
            p[axis] += sign * h[axis];
            points.push_back(p);
        }
    for (int corner = 0; corner < kTravelBoxCorners; ++corner)
        points.push_back(travelBoxCorner(design, home, corner));
    return points;
}

std::vector<std::string> constraintRowNames(const Design& design,
                                            const std::vector<Constraint>& constraints) {
    std::vector<std::string> names;
    for (const Constraint& c : constraints) {
        const std::string base(enumName(c.kind));
        if (c.kind == ConstraintKind::Travel) {
            names.push_back(base + ".leg_length");
            names.push_back(base + ".joint_angle");
            if (design.limits.leg_diameter > 0.0)
                names.push_back(base + ".leg_interference");
        } else {
            names.push_back(base);
        }
    }
    return names;
}

CandidateEvaluation evaluateCandidate(const Design& design, const std::vector<ObjectiveTerm>& objectives,
                                      const std::vector<Constraint>& constraints, WorkerPool* pool) {
    CandidateEvaluation e;
    auto refuse = [&](std::string why) {
        e.valid = false;
        e.problem = std::move(why);
        e.objectives.clear();
        e.rows.clear();
        return e;
    };

    PoseEvaluation home;
    evaluatePose(design, design.homePose(), home, ConditionMetric::Both);
    if (home.singular)
        return refuse("J' is singular at the home pose");

    const bool any_travel_objective =
        std::ranges::any_of(objectives, [](auto& t) { return needsTravel(t.kind); });
    const bool travel_constraint =
        std::ranges::any_of(constraints, [](auto& c) { return c.kind == ConstraintKind::Travel; });
    // Over the travel points: 1/κ (min, mean) and the limit margins (min per limit kind).
    double min_ic2 = kInf, min_icf = kInf, sum_ic2 = 0.0, sum_icf = 0.0;
    double margin_length = kInf, margin_angle = kInf, margin_clearance = kInf;
    if (any_travel_objective || travel_constraint) {
        const bool kappa2 = std::ranges::any_of(objectives, [](auto& t) {
            return t.kind == ObjectiveKind::MinInverseConditionNumber2 ||
                   t.kind == ObjectiveKind::MeanInverseConditionNumber2;
        });
        const std::vector<Pose> points = travelPoints(design);
        PoseEvaluation pe;
        std::array<double, workspace::kLimitMarginCount> m{};
        for (const Pose& p : points) {
            evaluatePose(design, p, pe, kappa2 ? ConditionMetric::Both : ConditionMetric::Frobenius);
            min_ic2 = std::min(min_ic2, pe.inverse_condition_number_2);
            min_icf = std::min(min_icf, pe.inverse_condition_number_frobenius);
            sum_ic2 += pe.inverse_condition_number_2;
            sum_icf += pe.inverse_condition_number_frobenius;
            workspace::limitMargins(design, pe.legs, m);
            for (int i = 0; i < kLegCount; ++i) {
                margin_length = std::min({margin_length, m[4 * i], m[4 * i + 1]});
                margin_angle = std::min({margin_angle, m[4 * i + 2], m[4 * i + 3]});
            }
            margin_clearance = std::min(margin_clearance, m[4 * kLegCount]);
        }
        sum_ic2 /= static_cast<double>(points.size());
        sum_icf /= static_cast<double>(points.size());
    }

    std::optional<SizingReport> sizing;
    auto sized = [&]() -> const SizingReport& {
        if (!sizing)
            sizing = sizeActuators(design, design.homePose());
        return *sizing;
    };
    std::optional<double> lowest_mode;
    auto lowestMode = [&]() -> double {
        if (!lowest_mode) {
            try {
                lowest_mode =
                    dynamics::naturalModes(dynamics::linearise(design, design.homePose())).frequencies[0];
            } catch (const StewartError&) {
                lowest_mode = std::numeric_limits<double>::quiet_NaN(); // singular: refused below
            }
        }
        return *lowest_mode;
    };
    std::optional<workspace::DexterityResult> dex;
    std::unique_ptr<WorkerPool> own_pool;
    auto dexterity = [&]() -> const workspace::DexterityResult* {
        if (!dex) {
            if (!pool)
                own_pool = std::make_unique<WorkerPool>(1), pool = own_pool.get();
            workspace::DexterityOptions o;
            o.pose = design.homePose();
            o.half_ranges = halfTravel(design);
            o.min_samples = o.max_samples = 512;
            o.replicas = 8;
            o.tolerance = 1.0;
            o.seed = 1;
            auto r = workspace::dexterity(design, o, {}, pool);
            if (!r.ok())
                return nullptr;
            dex = *r.value;
        }
        return &*dex;
    };

    for (const ObjectiveTerm& t : objectives) {
        double v = 0.0;
        switch (t.kind) {
        case ObjectiveKind::DetWeightedJacobian:
            v = std::abs(home.det_weighted_jacobian);
            break;
        case ObjectiveKind::MinInverseConditionNumber2:
            v = min_ic2;
            break;
        case ObjectiveKind::MeanInverseConditionNumber2:
            v = sum_ic2;
            break;
        case ObjectiveKind::MinInverseConditionNumberFrobenius:
            v = min_icf;
            break;
        case ObjectiveKind::MeanInverseConditionNumberFrobenius:
            v = sum_icf;
            break;
        case ObjectiveKind::DexterityIndex:
        case ObjectiveKind::GlobalConditioningIndex: {
            const auto* d = dexterity();
            if (!d)
                return refuse("the dexterity index could not be computed");
            if (t.kind == ObjectiveKind::DexterityIndex)
                v = d->dexterity_index;
            else
                v = d->global_conditioning_index.value_or(0.0); // nothing reachable: the worst GCI
            break;
        }
        case ObjectiveKind::ActuatorForceBox:
        case ObjectiveKind::ActuatorForceBall:
            if (!sized().actuator_force_peak)
                return refuse("J' is singular at the home pose (no actuator forces)");
            v = t.kind == ObjectiveKind::ActuatorForceBox ? sized().actuator_force_peak->combined_box
                                                          : sized().actuator_force_peak->combined_ball;
            break;
        case ObjectiveKind::LegStroke:
            v = sized().leg_stroke;
            break;
        case ObjectiveKind::LowestNaturalFrequency:
            v = lowestMode();
            break;
        }
        if (!std::isfinite(v))
            return refuse(std::string(enumName(t.kind)) + " is not finite");
        e.objectives.push_back(v);
    }

    for (const Constraint& c : constraints) {
        switch (c.kind) {
        case ConstraintKind::Travel:
            e.rows.push_back(
                {"travel.leg_length", margin_length - c.parameter, margin_length, c.parameter, ""});
            e.rows.push_back(
                {"travel.joint_angle", margin_angle - c.parameter, margin_angle, c.parameter, ""});
            if (design.limits.leg_diameter > 0.0)
                e.rows.push_back({"travel.leg_interference", margin_clearance - c.parameter, margin_clearance,
                                  c.parameter, ""});
            break;
        case ConstraintKind::JointSpacing: {
            const double d =
                std::min(closestJoints(design.base_joints), closestJoints(design.platform_joints));
            e.rows.push_back({"joint_spacing", d / c.parameter - 1.0, d, c.parameter, "m"});
            break;
        }
        case ConstraintKind::ActuatorForce: {
            if (!sized().actuator_force_peak)
                return refuse("J' is singular at the home pose (no actuator forces)");
            const double f = sized().actuator_force_peak->combined_box;
            const double fmax = design.struts.force_max;
            e.rows.push_back({"actuator_force", 1.0 - f / fmax, f, fmax, "N"});
            break;
        }
        case ConstraintKind::LowestMode: {
            const double f1 = lowestMode();
            const double bound = c.parameter * design.requirements.bandwidth;
            e.rows.push_back({"lowest_mode", f1 / bound - 1.0, f1, bound, "Hz"});
            break;
        }
        }
    }
    for (const ConstraintValue& row : e.rows)
        if (!std::isfinite(row.margin))
            return refuse("constraint " + row.name + " is not finite");
    e.valid = true;
    return e;
}

} // namespace stewart::optimisation
