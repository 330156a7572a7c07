// Every requirement in one pass/fail table, with its margin (positive: met with room to spare).
#include "stewart/control/closed_loop.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/report/format.h"
#include "stewart/report/requirement_checks.h"
#include "stewart/report/sections.h"
#include "stewart/statics/sizing.h"
#include "stewart/workspace/margin.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stewart::report {
namespace {

//! The label of `check` as its row's first cell.
Cell checkCell(RequirementCheck check) {
    return textCell(std::string(requirementCheckSpec(check).label));
}

//! The smallest normalised limit margin over the 64 corners of the travel box about home [unitless].
double travelBoxMargin(const Design& design) {
    double margin = std::numeric_limits<double>::infinity();
    forEachTravelBoxCorner(design, design.homePose(), [&](const Pose&, const LegState& legs) {
        margin = std::min(margin, workspace::limitMargin(design, legs));
    });
    return margin;
}

} // namespace

Section requirementsSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    Table t{.header = {"requirement", "value", "bound", "margin", "verdict"},
            .caption = "Every requirement at home; margin = how far inside the bound (negative: violated)"};
    PoseEvaluation e;
    evaluatePose(design, design.homePose(), e, ConditionMetric::Both);
    const double home_margin = workspace::limitMargin(design, e.legs);
    t.rows.push_back({checkCell(RequirementCheck::HomeInsideLimits),
                      numberCell(home_margin, Dimension::Dimensionless), textCell("≥ 0"),
                      numberCell(home_margin, Dimension::Dimensionless, 4), verdictCell(home_margin >= 0)});
    const double inverse_kappa = e.inverse_condition_number_frobenius;
    t.rows.push_back({checkCell(RequirementCheck::HomeNotSingular),
                      numberCell(inverse_kappa, Dimension::Dimensionless),
                      textCell("> " + formatNumber(kSingularReciprocalCondition)),
                      numberCell(inverse_kappa - kSingularReciprocalCondition, Dimension::Dimensionless, 4),
                      verdictCell(!e.singular)});
    const double box_margin = travelBoxMargin(design);
    t.rows.push_back({checkCell(RequirementCheck::TravelBoxReachable),
                      numberCell(box_margin, Dimension::Dimensionless), textCell("≥ 0"),
                      numberCell(box_margin, Dimension::Dimensionless, 4), verdictCell(box_margin >= 0)});
    const SizingReport sizing = sizeActuators(design, design.homePose());
    const double force_max = design.struts.force_max;
    if (sizing.actuator_force_peak) {
        const double need = sizing.actuator_force_peak->combined_box;
        t.rows.push_back({checkCell(RequirementCheck::ActuatorForceWithinMax),
                          numberCell(need, Dimension::Force), numberCell(force_max, Dimension::Force),
                          numberCell(force_max - need, Dimension::Force), verdictCell(need <= force_max)});
    } else {
        t.rows.push_back({checkCell(RequirementCheck::ActuatorForceWithinMax),
                          textCell("n/a (singular home pose)"), numberCell(force_max, Dimension::Force),
                          textCell("n/a"), verdictCell(false)});
    }
    const control::ClosedLoop loop = control::closedLoopAtHome(design, input.options.response_points);
    const double f = design.requirements.bandwidth;
    if (!loop.poles.empty()) {
        double damping = std::numeric_limits<double>::infinity();
        for (const auto& p : loop.poles)
            damping = std::min(damping, p.damping_ratio);
        t.rows.push_back({checkCell(RequirementCheck::ClosedLoopStable),
                          numberCell(damping, Dimension::Dimensionless, 4), textCell("> 0"),
                          numberCell(damping, Dimension::Dimensionless, 4), verdictCell(damping > 0)});
    }
    if (loop.response) {
        const auto smallest = control::smallestBandwidth(*loop.response);
        const bool pass = loop.response->meets_bandwidth_requirement;
        t.rows.push_back({checkCell(RequirementCheck::BandwidthMet),
                          smallest ? numberCell(*smallest, Dimension::Frequency, 5)
                                   : textCell("> " + formatNumber(control::kDefaultResponseRange.to) + " Hz"),
                          numberCell(f, Dimension::Frequency),
                          smallest ? numberCell(*smallest - f, Dimension::Frequency, 5) : textCell("n/a"),
                          verdictCell(pass)});
    } else {
        t.rows.push_back({checkCell(RequirementCheck::BandwidthMet), textCell("n/a"),
                          numberCell(f, Dimension::Frequency), textCell("n/a"),
                          verdictCell(false, "not shown")});
        section.blocks.push_back(std::move(t));
        section.blocks.push_back(Paragraph{"The bandwidth cannot be checked: " + loop.why + "."});
        return section;
    }
    section.blocks.push_back(std::move(t));
    return section;
}

} // namespace stewart::report
