#pragma once
//! The optimisation problems the tests, the benchmarks and docs/optimisation.md share.

#include "stewart/model/parameters.h"
#include "stewart/model/validation.h"
#include "stewart/optimisation/optimiser.h"

#include <numbers>
#include <stdexcept>

namespace stewart::test {

//! The study's problem: maximise |det J'| at home over r_b and α_b (so α_a + α_b, α_a fixed) at the tabletop
//! design's r_a and w and home height `height` [m]. α_b is bounded to ±55° (inside the valid ±60°).
inline optimisation::OptimisationProblem studyProblem(double height) {
    optimisation::OptimisationProblem p;
    p.design = tabletopDesign();
    p.design.home_height = height;
    p.design.updateJoints();
    const double deg = std::numbers::pi / 180.0;
    for (auto&& [name, lo, hi] :
         {std::tuple{"base_radius", 0.02, 2.0}, std::tuple{"base_half_angle", -55 * deg, 55 * deg}}) {
        auto v = optimisation::makeVariable(p.design, name, lo, hi, false);
        if (!v.ok())
            throw std::runtime_error(v.problems.front().message);
        p.variables.push_back(*v.value);
    }
    p.objectives = {{optimisation::ObjectiveKind::DetWeightedJacobian, 1.0}};
    return p;
}

//! The realistic problem (docs/optimisation.md): the shipped tabletop design with a 2 kN actuator rating;
//! maximise the lowest natural frequency and the GCI over the travel box (equal weights, relative to the
//! shipped design) over r_b, r_a, α_b, α_a and h, keeping the whole travel box 5 % inside every limit, the
//! peak actuator force within the rating, the lowest mode at least 0.8 × the bandwidth and joints ≥ 10 mm
//! apart.
inline optimisation::OptimisationProblem realisticProblem() {
    optimisation::OptimisationProblem p;
    p.design = tabletopDesign();
    p.design.struts.force_max = 2000.0;
    const double deg = std::numbers::pi / 180.0;
    for (auto&& [name, lo, hi] :
         {std::tuple{"base_radius", 0.15, 0.45}, std::tuple{"platform_radius", 0.08, 0.25},
          std::tuple{"base_half_angle", 0.5 * deg, 30 * deg},
          std::tuple{"platform_half_angle", 0.5 * deg, 30 * deg}, std::tuple{"home_height", 0.15, 0.40}}) {
        auto v = optimisation::makeVariable(p.design, name, lo, hi, false);
        if (!v.ok())
            throw std::runtime_error(v.problems.front().message);
        p.variables.push_back(*v.value);
    }
    using optimisation::ConstraintKind;
    using optimisation::ObjectiveKind;
    p.objectives = {{ObjectiveKind::LowestNaturalFrequency, 1.0},
                    {ObjectiveKind::GlobalConditioningIndex, 1.0}};
    p.constraints = {{ConstraintKind::Travel, 0.05},
                     {ConstraintKind::ActuatorForce, 0.0},
                     {ConstraintKind::LowestMode, 0.8},
                     {ConstraintKind::JointSpacing, 0.01}};
    return p;
}

} // namespace stewart::test
