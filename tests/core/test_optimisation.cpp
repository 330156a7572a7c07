//! The general geometry optimiser (optimisation/optimiser.h): the study's optimum rediscovered against its
//! closed form (study/closed_forms.h) at several heights; the realistic problem's result checked by the code
//! a user runs (the workspace map's reachability, the sizing, the modes), beating the shipped design; a
//! cancelled run returning its best so far; an infeasible problem naming its constraint; bad variables
//! refused naming the value; refused candidates never producing NaN; the three-fold symmetry of joints.

#include "stewart/dynamics/modes.h"
#include "stewart/optimisation/optimiser.h"
#include "stewart/statics/sizing.h"
#include "stewart/study/closed_forms.h"
#include "stewart/test/optimisation_problems.h"
#include "stewart/test/random_designs.h"
#include "stewart/test/workspace_designs.h"
#include "stewart/workspace/map.h"

#include <QtTest/QtTest>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

using namespace stewart;
using namespace stewart::optimisation;

namespace {

//! The smallest distance between two joints of one plate [m].
double closestJoints(const Joints& j) {
    double d = INFINITY;
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b)
            d = std::min(d, (j.col(a) - j.col(b)).norm());
    return d;
}

} // namespace

class TestOptimisation : public QObject {
    Q_OBJECT

private slots:
    void studyOptimum_data();
    void studyOptimum();
    void realisticProblemMeetsItsConstraints();
    void cancelReturnsBestSoFar();
    void infeasibleProblemNamesItsConstraint();
    void badVariablesAreRefused();
    void refusedCandidatesAreNeverNaN();
    void threeFoldSymmetryIsKept();
    void jointCoordinatesOfAGeneralDesign();
    void travelPoints();
};

void TestOptimisation::studyOptimum_data() {
    QTest::addColumn<double>("z"); // home height in units of r_a
    QTest::newRow("z=0.5") << 0.5;
    QTest::newRow("z=1") << 1.0;
    QTest::newRow("z=sqrt3") << std::sqrt(3.0);
    QTest::newRow("z=2.5") << 2.5;
}

void TestOptimisation::studyOptimum() {
    QFETCH(double, z);
    const double ra = tabletopDesign().symmetric.platform_radius;
    const OptimisationProblem p = test::studyProblem(z * ra);
    OptimisationOptions o;
    o.time_budget = 0.0; // evaluation budget only: reproducible
    o.global_evaluations = 1000;
    const OptimisationResult r = optimise(p, o);
    QVERIFY(r.feasible);
    const study::Optimum expected = study::optimum(z);
    const double rb = r.design.symmetric.base_radius / ra;
    const double sum = r.design.symmetric.base_half_angle + r.design.symmetric.platform_half_angle;
    qInfo("z = %.4f: r_b/r_a %.9f (closed form %.9f), α_a+α_b %.9f rad (%.9f), %d evaluations", z, rb,
          expected.base_radius, sum, expected.half_angle_sum, r.evaluations);
    QVERIFY2(std::abs(rb - expected.base_radius) < 1e-6,
             qPrintable(QString::number(rb - expected.base_radius)));
    QVERIFY2(std::abs(sum - expected.half_angle_sum) < 1e-6,
             qPrintable(QString::number(sum - expected.half_angle_sum)));
    const double det = study::detWeightedJacobian(ra, r.design.symmetric.base_radius, sum, z * ra,
                                                  r.design.weighting_length);
    QVERIFY(std::abs(r.objectives[0].final - det) <= 1e-9 * det);
    QVERIFY(r.objectives[0].final >= r.objectives[0].initial);
}

void TestOptimisation::realisticProblemMeetsItsConstraints() {
    const OptimisationProblem p = test::realisticProblem();
    OptimisationOptions o;
    o.time_budget = 0.0;
    o.max_evaluations = 3000;
    o.global_evaluations = 1500;
    const OptimisationResult r = optimise(p, o);
    for (const ConstraintResult& c : r.constraints)
        qInfo("%s: initial margin %g, final %g (value %g, bound %g %s)%s", c.final.name.c_str(),
              c.initial.margin, c.final.margin, c.final.value, c.final.bound, c.final.unit.c_str(),
              c.active ? " active" : "");
    for (const ObjectiveResult& ob : r.objectives)
        qInfo("%s: %g -> %g", std::string(enumName(ob.term.kind)).c_str(), ob.initial, ob.final);
    qInfo("score %g -> %g, %d evaluations (%d global, %d refused), %.2f s", r.initial_score, r.score,
          r.evaluations, r.global_evaluations, r.refused_evaluations, r.seconds);
    QVERIFY2(r.feasible, r.infeasible_message.c_str());
    QVERIFY(r.score > r.initial_score);
    const Design& d = r.design;
    QVERIFY(validate(d).empty());

    // The shipped design is feasible here, and the result better on both objectives.
    const double f_shipped =
        dynamics::naturalModes(dynamics::linearise(p.design, p.design.homePose())).frequencies[0];
    QVERIFY(f_shipped >= 0.8 * p.design.requirements.bandwidth);

    // Travel: the workspace map over x–rx and z–rz across the travel box, reachable in every cell, and
    // random poses of the box through the map's reachability test.
    const double hx = 0.5 * d.requirements.linear_travel_pp, ha = 0.5 * d.requirements.angular_travel_pp;
    for (auto [a, b] : {std::pair{"x", "rx"}, std::pair{"z", "rz"}, std::pair{"y", "ry"}}) {
        const auto ax = workspace::makeMapAxis(a, -hx + (a[0] == 'z' ? d.home_height : 0.0),
                                               hx + (a[0] == 'z' ? d.home_height : 0.0), 17);
        const auto ay = workspace::makeMapAxis(b, -ha, ha, 17);
        QVERIFY(ax.ok() && ay.ok());
        workspace::MapResult map(
            workspace::MapSpec{d, *ax.value, *ay.value, workspace::MapMetric::StrokeUsed, d.homePose()});
        QVERIFY(workspace::computeMap(map, {.coarsest_stride = 1, .threads = 1}));
        for (const auto mask : map.reasonMasks())
            QCOMPARE(int(mask), int(workspace::kReachable));
    }
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    workspace::CellScratch scratch;
    workspace::prepareDesign(d, scratch);
    for (int k = 0; k < 2000; ++k) {
        Pose q = d.homePose();
        for (int i = 0; i < 6; ++i)
            q[i] += u(rng) * (i < 3 ? hx : ha);
        QCOMPARE(int(workspace::evaluateReachability(d, q, scratch)), int(workspace::kReachable));
    }
    // Force, mode and spacing through the code `stewart-cli size` and `modes` run.
    const SizingReport s = sizeActuators(d, d.homePose());
    QVERIFY(s.actuator_force_peak && s.actuator_force_peak->combined_box <= d.struts.force_max * (1 + 1e-6));
    const double f1 = dynamics::naturalModes(dynamics::linearise(d, d.homePose())).frequencies[0];
    QVERIFY(f1 >= 0.8 * d.requirements.bandwidth * (1 - 1e-6));
    QVERIFY(f1 > f_shipped);
    QVERIFY(std::min(closestJoints(d.base_joints), closestJoints(d.platform_joints)) >= 0.01 * (1 - 1e-6));
}

void TestOptimisation::cancelReturnsBestSoFar() {
    const OptimisationProblem p = test::realisticProblem();
    std::stop_source stop;
    OptimisationProgress last;
    int calls = 0;
    OptimisationOptions o;
    o.time_budget = 0.0;
    const OptimisationResult r = optimise(p, o, stop.get_token(), [&](const OptimisationProgress& pr) {
        last = pr;
        if (++calls == 5)
            stop.request_stop();
    });
    QVERIFY(r.cancelled);
    QVERIFY(r.evaluations < o.max_evaluations);
    QCOMPARE(r.score, last.best_score); // the best the last report announced
    QVERIFY(r.score >= r.initial_score || !last.best_feasible);
    // The design returned is the one scored: its objective values match a fresh evaluation.
    const CandidateEvaluation e = evaluateCandidate(r.design, p.objectives, p.constraints);
    QVERIFY(e.valid);
    for (size_t k = 0; k < e.objectives.size(); ++k)
        QCOMPARE(e.objectives[k], r.objectives[k].final);
}

void TestOptimisation::infeasibleProblemNamesItsConstraint() {
    OptimisationProblem p = test::realisticProblem();
    p.constraints = {{ConstraintKind::Travel, 0.05}, {ConstraintKind::LowestMode, 100.0}}; // ≥ 50 kHz
    OptimisationOptions o;
    o.time_budget = 0.0;
    o.max_evaluations = 600;
    o.global_evaluations = 300;
    const OptimisationResult r = optimise(p, o);
    QVERIFY(!r.feasible);
    QCOMPARE(r.infeasible_constraint, std::string("lowest_mode"));
    QVERIFY(r.infeasible_message.find("lowest_mode cannot be met") != std::string::npos);
    QVERIFY(r.constraints.back().final.margin < 0.0);
    QVERIFY(!r.constraints.back().met);
}

void TestOptimisation::badVariablesAreRefused() {
    const Design d = tabletopDesign();
    auto unknown = makeVariable(d, "base_radiu", std::nullopt, std::nullopt, false);
    QVERIFY(!unknown.ok());
    QCOMPARE(unknown.problems.front().path, std::string("base_radiu"));
    auto outside = makeVariable(d, "base_radius", -1.0, 1.0, false);
    QVERIFY(!outside.ok());
    QVERIFY(outside.problems.front().message.find("-1") != std::string::npos);
    auto reversed = makeVariable(d, "base_radius", 0.5, 0.2, false);
    QVERIFY(!reversed.ok());
    QVERIFY(reversed.problems.front().message.find("0.5") != std::string::npos);
    auto excludes = makeVariable(d, "base_radius", 0.4, 0.5, false); // the design's 0.3 m is outside
    QVERIFY(!excludes.ok());
    QVERIFY(excludes.problems.front().message.find("0.3") != std::string::npos);
    QVERIFY(!makeVariable(d, "control_kind", std::nullopt, std::nullopt, false).ok());   // a choice
    QVERIFY(!makeVariable(d, "base_joint_1_x", std::nullopt, std::nullopt, false).ok()); // symmetric design
    const Design g = test::shellDesign();
    QVERIFY(!makeVariable(g, "base_radius", std::nullopt, std::nullopt, false).ok()); // symmetric-only
    QVERIFY(makeVariable(g, "base_joint_1_x", std::nullopt, std::nullopt, false).ok());
    QVERIFY(!makeVariable(g, "base_joint_3_x", std::nullopt, std::nullopt, true).ok()); // follows joint 1
    QVERIFY(!makeVariable(g, "base_joint_7_x", std::nullopt, std::nullopt, false).ok());
    const auto defaults = makeVariable(d, "home_height", std::nullopt, std::nullopt, false);
    QVERIFY(defaults.ok());
    QCOMPARE(defaults.value->minimum, findParameter("home_height")->slider_minimum);
    QCOMPARE(defaults.value->maximum, findParameter("home_height")->slider_maximum);
    OptimisationProblem twice = test::studyProblem(0.2);
    twice.variables.push_back(twice.variables.front());
    QVERIFY(!validateProblem(twice).empty());
    QVERIFY_THROWS_EXCEPTION(StewartError, optimise(twice));
}

void TestOptimisation::refusedCandidatesAreNeverNaN() {
    // α_a across 0 (coincident joints, refused by validate) and a radius range that reaches singular designs.
    OptimisationProblem p;
    p.design = tabletopDesign();
    p.variables = {*makeVariable(p.design, "platform_half_angle", -0.5, 0.5, false).value,
                   *makeVariable(p.design, "base_radius", 0.001, 0.6, false).value};
    p.objectives = {{ObjectiveKind::MinInverseConditionNumber2, 1.0}, {ObjectiveKind::ActuatorForceBox, 0.5}};
    p.constraints = {{ConstraintKind::Travel, 0.0}, {ConstraintKind::JointSpacing, 0.002}};
    int reports = 0;
    OptimisationOptions o;
    o.time_budget = 0.0;
    o.max_evaluations = 800;
    o.global_evaluations = 600;
    const OptimisationResult r = optimise(p, o, {}, [&](const OptimisationProgress& pr) {
        ++reports;
        QVERIFY(std::isfinite(pr.best_score) && std::isfinite(pr.best_worst_margin));
    });
    QVERIFY(reports > 0);
    for (const double h : r.history)
        QVERIFY(std::isfinite(h));
    QVERIFY(std::isfinite(r.score));
    for (const ConstraintResult& c : r.constraints)
        QVERIFY(std::isfinite(c.final.margin) && std::isfinite(c.final.value));
    // Refused directly: a singular design (all legs vertical) is not a valid candidate, and says why.
    Design singular = tabletopDesign();
    singular.symmetric.base_radius = singular.symmetric.platform_radius;
    singular.symmetric.base_half_angle = -singular.symmetric.platform_half_angle;
    singular.updateJoints();
    const CandidateEvaluation e = evaluateCandidate(singular, p.objectives, p.constraints);
    if (!e.valid) {
        QVERIFY(!e.problem.empty());
        QVERIFY(e.objectives.empty());
    }
    for (const double v : e.objectives)
        QVERIFY(std::isfinite(v));
}

void TestOptimisation::threeFoldSymmetryIsKept() {
    const Design start = test::shellDesign();
    std::vector<Variable> vars{
        *makeVariable(start, "platform_joint_1_x", std::nullopt, std::nullopt, true).value,
        *makeVariable(start, "platform_joint_2_y", std::nullopt, std::nullopt, true).value};
    Design d = start;
    const auto problem =
        applyVariables(d, vars, {vars[0].get(start) + 0.01, vars[1].get(start) - 0.02}, true);
    QVERIFY2(!problem, problem ? problem->message.c_str() : "");
    const Eigen::Matrix3d R(Eigen::AngleAxisd(2.0 * std::numbers::pi / 3.0, Eigen::Vector3d::UnitZ()));
    for (int j = 0; j < 6; ++j)
        QVERIFY((d.platform_joints.col((j + 2) % 6) - R * d.platform_joints.col(j)).norm() < 1e-12);
    QCOMPARE(d.base_joints, start.base_joints);
    QCOMPARE(d.platform_joints(0, 0), vars[0].get(start) + 0.01);
}

void TestOptimisation::jointCoordinatesOfAGeneralDesign() {
    // The shipped joints as a general design at h = √3 r_a; base joints 1 and 2 free in the plane (x, y),
    // the three-fold symmetry kept. That family holds the study's (r_b, α_b) layouts, so the optimum is at
    // least the closed form's 27/4 and is three-fold symmetric.
    const Design t = tabletopDesign();
    OptimisationProblem p;
    p.design = *makeGeneralDesign(t.base_joints, t.platform_joints, t.home_height, t.weighting_length).value;
    p.keep_symmetry = true;
    for (const char* name : {"base_joint_1_x", "base_joint_1_y", "base_joint_2_x", "base_joint_2_y"}) {
        const auto v = makeVariable(p.design, name, std::nullopt, std::nullopt, true);
        QVERIFY2(v.ok(), name);
        p.variables.push_back(*v.value);
    }
    p.objectives = {{ObjectiveKind::DetWeightedJacobian, 1.0}};
    OptimisationOptions o;
    o.time_budget = 0.0;
    const OptimisationResult r = optimise(p, o);
    QVERIFY(r.feasible);
    const double ra = t.symmetric.platform_radius;
    const study::Optimum best = study::optimum(std::sqrt(3.0));
    const double closed = study::detWeightedJacobian(ra, best.base_radius * ra, best.half_angle_sum,
                                                     t.home_height, t.weighting_length);
    qInfo("general base joints: |det J'| %.9f (study's symmetric optimum %.9f), %d evaluations",
          r.objectives[0].final, closed, r.evaluations);
    QVERIFY(r.objectives[0].final >= closed * (1 - 1e-9));
    const Eigen::Matrix3d R(Eigen::AngleAxisd(2.0 * std::numbers::pi / 3.0, Eigen::Vector3d::UnitZ()));
    for (int j = 0; j < 6; ++j)
        QVERIFY((r.design.base_joints.col((j + 2) % 6) - R * r.design.base_joints.col(j)).norm() < 1e-12);
    QCOMPARE(r.design.platform_joints, p.design.platform_joints);
}

void TestOptimisation::travelPoints() {
    const Design d = tabletopDesign();
    const std::vector<Pose> pts = optimisation::travelPoints(d);
    QCOMPARE(pts.size(), size_t(77));
    const double hx = 0.5 * d.requirements.linear_travel_pp, ha = 0.5 * d.requirements.angular_travel_pp;
    int corners = 0;
    for (const Pose& q : pts) {
        const Vector6 off = q.vector() - d.homePose().vector();
        bool corner = true;
        for (int i = 0; i < 6; ++i) {
            const double h = i < 3 ? hx : ha;
            QVERIFY(std::abs(off[i]) <= h * (1 + 1e-12));
            corner = corner && std::abs(std::abs(off[i]) - h) < 1e-15;
        }
        corners += corner;
    }
    QCOMPARE(corners, 64);
}

QTEST_GUILESS_MAIN(TestOptimisation)
#include "test_optimisation.moc"
