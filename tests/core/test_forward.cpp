//! Forward kinematics against real oracles: IK→FK round trips from the home pose on random symmetric and
//! general designs (the truth is the pose the lengths were made from), every assembly mode of random general
//! designs built from a known pose, Dietmaier's 40-real-posture platform, the mirror symmetry of planar
//! designs, a 3-3 (coincident joints) platform, an architecture-singular design, mode continuation through
//! a fold of the symmetric design at its rz = 90° singularity, bad input, and a heap-allocation counter
//! around the tracking FK.

#include "stewart/kinematics/assembly_modes.h"
#include "stewart/kinematics/forward.h"
#include "stewart/model/validation.h"
#include "stewart/test/allocation_counter.h"
#include "stewart/test/random_designs.h"

#include <QtCore/QElapsedTimer>
#include <QtTest/QtTest>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <cstdlib>
#include <map>
#include <numbers>
#include <random>

using namespace stewart;

namespace {

constexpr double pi = std::numbers::pi;

using test::uniform;

//! Limits scaled to each random design: strokes of ±25 % about the home lengths, joints up to 1 rad (57°).
//! The round trips keep only poses that satisfy them.
void widenLimits(Design& d) {
    const Vector6 home = legLengths(d, d.homePose());
    d.limits.leg_length_min = 0.75 * home.minCoeff();
    d.limits.leg_length_max = 1.25 * home.maxCoeff();
    d.limits.joint_angle_max = 1.0;
}

//! The shared random designs (tests/support) with limits scaled to them (widenLimits).
Design randomSymmetricDesign(std::mt19937_64& rng) {
    Design d = test::randomSymmetricDesign(rng);
    widenLimits(d);
    return d;
}

//! Six joints scattered in 3-D on each plate (non-planar), limits scaled to the design.
Design randomGeneralDesign(std::mt19937_64& rng) {
    Design d = test::randomGeneralDesign(rng);
    widenLimits(d);
    return d;
}

//! Off-centre, rotated about all three axes (the ranges of test_jacobian.cpp).
Pose randomPose(std::mt19937_64& rng, const Design& d) {
    Pose p = d.homePose();
    p.x = uniform(rng, -0.06, 0.06);
    p.y = uniform(rng, -0.06, 0.06);
    p.z += uniform(rng, -0.05, 0.05);
    p.rx = uniform(rng, -0.35, 0.35);
    p.ry = uniform(rng, -0.35, 0.35);
    p.rz = uniform(rng, -0.6, 0.6);
    return p;
}

//! Distance between two poses: |Δt| / 1 m + rotation angle between them [unitless]. The angle from the chord
//! |R_p − R_q|_F = 2√2 sin(θ/2), accurate for small angles (acos of the trace is not: ~1e-8 at θ = 0).
double poseDistance(const Pose& p, const Pose& q) {
    const double chord = (p.rotation() - q.rotation()).norm();
    return (p.translation() - q.translation()).norm() +
           2.0 * std::asin(std::min(1.0, chord / (2.0 * std::sqrt(2.0))));
}

//! True when the straight pose path from home to `pose` (in x, y, z, rx, ry, rz) keeps the sign of det J
//! and κ_2 below 1e3 at 32 points: the pose belongs to the home pose's assembly mode. A pose across a
//! singularity has the same leg lengths as some pose of home's mode only by accident, so "the right pose"
//! from a home guess is defined only for poses of home's mode.
bool sameModeAsHome(const Design& d, const Pose& pose) {
    PoseEvaluation e;
    evaluatePose(d, d.homePose(), e);
    const bool positive = e.det_weighted_jacobian > 0;
    for (int k = 1; k <= 32; ++k) {
        const double u = k / 32.0;
        evaluatePose(d, Pose::fromVector((1 - u) * d.homePose().vector() + u * pose.vector()), e);
        if ((e.det_weighted_jacobian > 0) != positive || !(e.inverse_condition_number_2 > 1e-3))
            return false;
    }
    return true;
}

//! Index of the solution nearest `pose` and its distance.
std::pair<int, double> nearest(const std::vector<AssemblyMode>& modes, const Pose& pose) {
    int best = -1;
    double distance = std::numeric_limits<double>::infinity();
    for (int k = 0; k < static_cast<int>(modes.size()); ++k)
        if (const double dk = poseDistance(modes[k].pose, pose); dk < distance) {
            distance = dk;
            best = k;
        }
    return {best, distance};
}

//! The reflection of a pose in the base plane z = 0: (M t, M R M), M = diag(1, 1, −1). For planar base and
//! platform joints (z = 0 in B and P) it has the same leg lengths: M (R a + t − b) = M R M a + M t − b.
Pose mirrored(const Pose& p) {
    const Eigen::DiagonalMatrix<double, 3> M(1.0, 1.0, -1.0);
    const Matrix3 R = M * p.rotation() * M;
    return poseFromRotation(M * p.translation(), R);
}

//! Checks every property a reported solution set must have; returns an empty string or the first failure.
QString checkSolutionSet(const Design& d, const Vector6& lengths, const AssemblyModesResult& r) {
    if (r.accountedPaths() != r.path_count)
        return QString("paths %1 but accounted %2").arg(r.path_count).arg(r.accountedPaths());
    if (static_cast<int>(r.solutions.size()) > kGeneralAssemblyModeCount)
        return QString("%1 real solutions").arg(r.solutions.size());
    if (r.complex_count % 2 != 0)
        return QString("odd complex count %1 for real data").arg(r.complex_count);
    for (std::size_t k = 0; k < r.solutions.size(); ++k) {
        const AssemblyMode& m = r.solutions[k];
        // An independent IK of the reported pose, not the solver's own residual.
        const double residual = (legLengths(d, m.pose) - lengths).cwiseAbs().maxCoeff();
        if (!(residual < 1e-9) || !(m.residual < 1e-9))
            return QString("solution %1: residual %2 m").arg(k).arg(residual);
        PoseEvaluation e;
        evaluatePose(d, m.pose, e);
        if (m.det_jacobian_sign != (e.det_weighted_jacobian > 0 ? 1 : -1))
            return QString("solution %1: det J sign").arg(k);
        if (m.reachable != (e.violation_count == 0) ||
            static_cast<int>(m.violations.size()) < e.violation_count)
            return QString("solution %1: reachability").arg(k);
        for (std::size_t j = 0; j < k; ++j)
            if (poseDistance(r.solutions[j].pose, m.pose) < 1e-6)
                return QString("solutions %1 and %2 coincide").arg(j).arg(k);
    }
    return {};
}

//! Dietmaier (1998), "The Stewart–Gough platform of general geometry can have 40 real postures", Advances in
//! Robot Kinematics: Analysis and Control, Kluwer, pp. 7–16: base joints b_i, platform joints a_i and leg
//! lengths as published (6 digits), and one of its 40 postures (R, t). Data as transcribed in the test
//! scripts of E. Martyushev's fkSGP (github.com/martyushev/fkSGP, "sgpType 100").
struct Dietmaier {
    Design design;
    Vector6 lengths;
    Matrix3 R;
    Vector3 t;
};

Dietmaier dietmaierPlatform() {
    Dietmaier c;
    c.design.kind = GeometryKind::General;
    c.design.base_joints << 0, 1.107915, 0.549094, 0.735077, 0.514188, 0.590473, //
        0, 0, 0.756063, -0.223935, -0.526063, 0.094733,                          //
        0, 0, 0, 0.525991, -0.368418, -0.205018;
    c.design.platform_joints << 0, 0.542805, 0.956919, 0.665885, 0.478359, -0.137087, //
        0, 0, -0.528915, -0.353482, 1.158742, -0.235121,                              //
        0, 0, 0, 1.402538, 0.107672, 0.353913;
    c.design.home_height = 1.0;
    c.design.weighting_length = 1.0;
    c.design.limits.leg_length_min = 0.1;
    c.design.limits.leg_length_max = 2.0;
    c.design.limits.joint_angle_max = pi;
    c.lengths << 1, 0.645275, 1.086284, 1.503439, 1.281933, 0.771071;
    c.R << -0.040450357031281, -0.932229494397471, 0.359599691867884, //
        0.983337493748685, 0.026695523074364, 0.179818582009314,      //
        -0.177231887661606, 0.360881585597300, 0.915616371179918;
    c.t << 0.955868038233880, -0.046995628998516, -0.290013283037649;
    return c;
}

} // namespace

class TestForward : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void convergedPoseHasTheLengths();
    void roundTripsFromHome();
    void trackingDoesNotAllocate();
    void badInput();
    void impossibleLengths();
    void allModesContainTheKnownPose();
    void dietmaierFortyRealPostures();
    void planarDesignsGiveMirrorPairs();
    void assemblyModeOrderIsOneKey();
    void threeThreePlatform();
    void architectureSingularDesign();
    void continuationFollowsOneMode();
    void continuationReportsSingularity();
};

void TestForward::initTestCase() {
    // The first use solves the start system by monodromy; every later call reuses it.
    QElapsedTimer timer;
    timer.start();
    const int count = assemblyModesStartSolutionCount();
    qInfo("start system: %d solutions by monodromy in %lld ms (once per process)", count, timer.elapsed());
    QCOMPARE(count, kGeneralAssemblyModeCount);
}

void TestForward::convergedPoseHasTheLengths() {
    const Design d = tabletopDesign();
    ForwardScratch scratch;
    Pose truth = d.homePose();
    truth.x = 0.01;
    truth.ry = 0.02;
    truth.rz = -0.05;
    const Vector6 l = legLengths(d, truth);
    const ForwardResult r = forwardKinematics(d, l, d.homePose(), scratch);
    QCOMPARE(r.status, ForwardStatus::Converged);
    QVERIFY(r.residual <= r.tolerance);
    QCOMPARE(r.tolerance, 1e-12); // lengths below 1 m: the absolute tolerance
    QVERIFY((legLengths(d, r.pose) - l).cwiseAbs().maxCoeff() <= 1e-12);
    QVERIFY(poseDistance(r.pose, truth) < 1e-10);
    QVERIFY(r.iterations <= 6);
    // From the solution itself: zero iterations.
    const ForwardResult again = forwardKinematics(d, l, r.pose, scratch);
    QCOMPARE(again.status, ForwardStatus::Converged);
    QCOMPARE(again.iterations, 0);
    // The span overload and the enum names the CLI prints.
    const std::array<double, 6> a{l[0], l[1], l[2], l[3], l[4], l[5]};
    QCOMPARE(forwardKinematics(d, std::span<const double>(a), d.homePose(), scratch).pose, r.pose);
    QCOMPARE(enumName(ForwardStatus::Converged), std::string_view("converged"));
    QCOMPARE(enumName(AssemblyModesStatus::ArchitectureSingular), std::string_view("architecture_singular"));
}

void TestForward::roundTripsFromHome() {
    // STEWART_FORWARD_ROUND_TRIPS (50 000; fewer in a sanitizer build, where 50 000 would exceed QtTest's
    // five-minute limit — the release run keeps the full count) random reachable poses of home's assembly
    // mode (sameModeAsHome) of 50 random symmetric and general designs, guess = home. "Right" means the pose
    // the lengths were made from (within 1e-7: |δq| ≲ κ · 1e-12). Every converged pose must have the input
    // lengths (an independent IK), and one farther from the truth must be another assembly mode: the
    // all-modes solver must list both it and the truth, as two different solutions.
    constexpr long kRoundTrips = STEWART_FORWARD_ROUND_TRIPS;
    static_assert(kRoundTrips % 1000 == 0, "whole designs of 1000 poses each");
    std::mt19937_64 rng(20261214);
    // Designs usable as platforms: κ_2 of J' at home at most 10 (the random generator also makes designs
    // nearly singular at home; from such a home the straight path to a pose a few degrees away passes close
    // to singularities, and which mode Newton reaches is not well defined).
    auto conditionAtHome = [](const Design& d) {
        PoseEvaluation e;
        evaluatePose(d, d.homePose(), e);
        return 1.0 / e.inverse_condition_number_2;
    };
    std::vector<Design> designs;
    long ill_conditioned_designs = 0;
    while (designs.size() < 60) {
        const Design d = designs.size() % 2 ? randomGeneralDesign(rng) : randomSymmetricDesign(rng);
        if (conditionAtHome(d) <= 10.0)
            designs.push_back(d);
        else
            ++ill_conditioned_designs;
    }
    ForwardScratch scratch;
    LegState legs;
    long total = 0, right = 0, other_mode = 0, unreachable_skipped = 0, other_mode_skipped = 0;
    std::map<ForwardStatus, long> failures;
    double worst_right = 0.0, worst_residual_ratio = 0.0;
    long iterations = 0;
    struct OtherMode {
        const Design* design;
        Vector6 lengths;
        Pose truth, found;
    };
    std::vector<OtherMode> other_modes;
    long designs_used = 0, designs_without_poses = 0;
    for (const Design& d : designs) {
        if (total == kRoundTrips)
            break;
        // A design whose limits leave almost none of the random poses is replaced by the next one.
        long attempts = 0;
        std::vector<std::pair<Pose, Vector6>> samples;
        while (samples.size() < 1000 && ++attempts < 200000) {
            const Pose truth = randomPose(rng, d);
            inverseKinematics(d, truth, legs);
            if (countViolations(d, legs) != 0) {
                ++unreachable_skipped;
                continue;
            }
            if (!sameModeAsHome(d, truth)) {
                ++other_mode_skipped;
                continue;
            }
            samples.emplace_back(truth, legs.lengths);
        }
        if (samples.size() < 1000) {
            ++designs_without_poses;
            continue;
        }
        ++designs_used;
        for (const auto& [truth, lengths] : samples) {
            legs.lengths = lengths;
            ++total;
            const ForwardResult r = forwardKinematics(d, legs.lengths, d.homePose(), scratch);
            iterations += r.iterations;
            if (!r.converged()) {
                ++failures[r.status];
                continue;
            }
            const double residual = (legLengths(d, r.pose) - legs.lengths).cwiseAbs().maxCoeff();
            QVERIFY2(
                residual <= r.tolerance,
                qPrintable(QString("converged with residual %1 m > %2 m").arg(residual).arg(r.tolerance)));
            worst_residual_ratio = std::max(worst_residual_ratio, residual / r.tolerance);
            const double distance = poseDistance(r.pose, truth);
            if (distance <= 1e-7) {
                ++right;
                worst_right = std::max(worst_right, distance);
            } else {
                ++other_mode;
                other_modes.push_back({&d, legs.lengths, truth, r.pose});
            }
        }
    }
    const double rate = static_cast<double>(right) / static_cast<double>(total);
    qInfo(
        "tracking FK from home: %ld of %ld round trips at the right pose (%.3f %%), %ld at another assembly "
        "mode; mean %.2f iterations; worst |q - q_true| %.2g; worst residual / tolerance %.2g; %ld designs "
        "(%ld ill-conditioned at home and %ld with too few reachable poses replaced); samples skipped: %ld "
        "unreachable, %ld not in home's assembly mode",
        right, total, 100.0 * rate, other_mode, static_cast<double>(iterations) / static_cast<double>(total),
        worst_right, worst_residual_ratio, designs_used, ill_conditioned_designs, designs_without_poses,
        unreachable_skipped, other_mode_skipped);
    for (const auto& [status, count] : failures)
        qInfo("  failure %s: %ld", std::string(enumName(status)).c_str(), count);
    QCOMPARE(total, kRoundTrips);
    QVERIFY2(rate >= 0.999, qPrintable(QString("success rate %1").arg(rate)));
    double closest_other = std::numeric_limits<double>::infinity();
    for (const OtherMode& m : other_modes) {
        const AssemblyModesResult all = assemblyModes(*m.design, m.lengths);
        QCOMPARE(all.status, AssemblyModesStatus::Complete);
        const auto [i_truth, d_truth] = nearest(all.solutions, m.truth);
        const auto [i_found, d_found] = nearest(all.solutions, m.found);
        QVERIFY2(d_truth < 1e-7 && d_found < 1e-7 && i_truth != i_found,
                 qPrintable(QString("converged %1 from the truth, not another assembly mode")
                                .arg(poseDistance(m.truth, m.found))));
        closest_other = std::min(closest_other, poseDistance(m.truth, m.found));
    }
    if (other_modes.empty())
        qInfo("  no round trip ended at another assembly mode");
    else
        qInfo("  all %zu other assembly modes confirmed by the all-modes solver; the closest %.3g from its "
              "truth",
              other_modes.size(), closest_other);
}

void TestForward::trackingDoesNotAllocate() {
    if (!test::kCountingAllocations)
        QSKIP("allocation counting is off under sanitizers");
    const Design d = tabletopDesign();
    std::mt19937_64 rng(5);
    std::vector<Vector6> lengths;
    for (int k = 0; k < 50; ++k)
        lengths.push_back(legLengths(d, randomPose(rng, d)));
    lengths.push_back(Vector6::Constant(-1.0));
    ForwardScratch scratch;
    double sink = 0.0;
    test::startCountingAllocations();
    for (const Vector6& l : lengths) {
        const ForwardResult r = forwardKinematics(d, l, d.homePose(), scratch);
        sink += r.pose.x + r.iterations;
    }
    const test::Allocations counted = test::stopCountingAllocations();
    QVERIFY(std::isfinite(sink));
    QVERIFY2(counted.news == 0, qPrintable(QString("%1 operator new calls").arg(counted.news)));
    if (test::kCountingMalloc)
        QVERIFY2(counted.mallocs == 0, qPrintable(QString("%1 malloc calls").arg(counted.mallocs)));
}

void TestForward::badInput() {
    const Design d = tabletopDesign();
    const Vector6 good = legLengths(d, d.homePose());
    ForwardScratch scratch;
    auto status = [&](const Vector6& l) { return forwardKinematics(d, l, d.homePose(), scratch).status; };
    Vector6 l = good;
    l[2] = -0.35;
    QCOMPARE(status(l), ForwardStatus::NonPositiveLength);
    l[2] = 0.0;
    QCOMPARE(status(l), ForwardStatus::NonPositiveLength);
    l[2] = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(status(l), ForwardStatus::NonFiniteInput);
    l[2] = std::numeric_limits<double>::infinity();
    QCOMPARE(status(l), ForwardStatus::NonFiniteInput);
    Pose bad_guess = d.homePose();
    bad_guess.ry = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(forwardKinematics(d, good, bad_guess, scratch).status, ForwardStatus::NonFiniteInput);
    const std::array<double, 5> five{0.35, 0.35, 0.35, 0.35, 0.35};
    QCOMPARE(forwardKinematics(d, std::span<const double>(five), d.homePose(), scratch).status,
             ForwardStatus::WrongLengthCount);
    QCOMPARE(assemblyModes(d, std::span<const double>(five)).status, AssemblyModesStatus::WrongLengthCount);
    const std::array<double, 7> seven{0.35, 0.35, 0.35, 0.35, 0.35, 0.35, 0.35};
    QCOMPARE(forwardKinematics(d, std::span<const double>(seven), d.homePose(), scratch).status,
             ForwardStatus::WrongLengthCount);
    // Outside the design's leg-length limits [0.32, 0.40] m: refused unless asked.
    l = good;
    l[0] = 0.45;
    QCOMPARE(status(l), ForwardStatus::LengthsOutsideLimits);
    ForwardOptions no_limits;
    no_limits.check_length_limits = false;
    const ForwardResult r = forwardKinematics(d, l, d.homePose(), scratch, no_limits);
    QCOMPARE(r.status, ForwardStatus::Converged);
    QVERIFY((legLengths(d, r.pose) - l).cwiseAbs().maxCoeff() <= r.tolerance);
    // The all-modes solver reports bad input the same way.
    l = good;
    l[4] = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(assemblyModes(d, l).status, AssemblyModesStatus::NonFiniteInput);
    l[4] = -1.0;
    QCOMPARE(assemblyModes(d, l).status, AssemblyModesStatus::NonPositiveLength);
    QVERIFY(assemblyModes(d, l).solutions.empty());
}

void TestForward::impossibleLengths() {
    Design d = tabletopDesign();
    d.limits.leg_length_min = 0.001;
    d.limits.leg_length_max = 10.0;
    ForwardScratch scratch;
    // Leg 1 is 1 m longer than leg 2: no pose, since |ℓ_1 − ℓ_2| ≤ |a_1 − a_2| + |b_1 − b_2| ≈ 0.02 m.
    Vector6 l = legLengths(d, d.homePose());
    l[0] += 1.0;
    QCOMPARE(forwardKinematics(d, l, d.homePose(), scratch).status, ForwardStatus::ImpossibleLengths);
    QCOMPARE(assemblyModes(d, l).status, AssemblyModesStatus::ImpossibleLengths);
    // All legs 1 cm: the triangle test passes, but every platform joint would have to lie within 1 cm of
    // its base joint, 0.15 m closer to the centre. Newton must fail (never converge), and the all-modes
    // solver must find no real pose.
    l = Vector6::Constant(0.01);
    QVERIFY(!lengthsViolateTriangleInequality(d, l));
    const ForwardResult r = forwardKinematics(d, l, d.homePose(), scratch);
    QVERIFY2(!r.converged(), "converged for impossible lengths");
    QVERIFY(r.residual > 1e-3);
    const AssemblyModesResult all = assemblyModes(d, l);
    QCOMPARE(all.status, AssemblyModesStatus::Complete);
    QVERIFY(all.solutions.empty());
    QCOMPARE(all.accountedPaths(), all.path_count);
    qInfo("impossible lengths (all 1 cm, tabletop): tracking %s after %d iterations, residual %.3g m; all "
          "modes: "
          "0 real, %d complex, %d at infinity",
          std::string(enumName(r.status)).c_str(), r.iterations, r.residual, all.complex_count,
          all.at_infinity_count);
}

// The one order of assembly modes (assemblyModeBefore): the GUI's table and `fk --all` number the modes by
// it. The study's symmetric design at lengths with mirror-image modes (the same z to rounding): the order
// must not depend on the last bits of the lengths (the GUI's come from the inverse kinematics of its pose,
// the CLI's as typed) nor on the order the solver found the modes in.
void TestForward::assemblyModeOrderIsOneKey() {
    const Design d = tabletopDesign();
    const double scale =
        std::max({legLengths(d, d.homePose()).maxCoeff(), d.base_joints.colwise().norm().maxCoeff(),
                  d.platform_joints.colwise().norm().maxCoeff()});
    int mirrorPairs = 0;
    for (const Vector6& typed : {Vector6(Vector6::Constant(0.36216)),
                                 (Vector6() << 0.37, 0.36, 0.36, 0.37, 0.35, 0.35).finished()}) {
        const AssemblyModesResult r = assemblyModes(d, typed);
        QCOMPARE(r.status, AssemblyModesStatus::Complete);
        QVERIFY(r.solutions.size() >= 2);
        for (std::size_t k = 1; k < r.solutions.size(); ++k) {
            const AssemblyMode& a = r.solutions[k - 1];
            const AssemblyMode& b = r.solutions[k];
            QVERIFY2(!assemblyModeBefore(b, a, scale),
                     qPrintable(QString("modes %1 and %2").arg(k).arg(k + 1)));
            QVERIFY(a.det_jacobian_sign >= b.det_jacobian_sign);
            if (a.det_jacobian_sign == b.det_jacobian_sign && std::abs(a.pose.z - b.pose.z) < 1e-12) {
                ++mirrorPairs; // equal z: the larger y first
                QVERIFY2(a.pose.y > b.pose.y, qPrintable(QString("modes %1 and %2: y %3 then %4")
                                                             .arg(k)
                                                             .arg(k + 1)
                                                             .arg(a.pose.y)
                                                             .arg(b.pose.y)));
            }
        }
        // The same lengths through the inverse kinematics of each mode (last bits differ): the same order.
        for (const AssemblyMode& m : r.solutions) {
            const Vector6 again = legLengths(d, m.pose);
            const AssemblyModesResult s = assemblyModes(d, again);
            QCOMPARE(s.solutions.size(), r.solutions.size());
            for (std::size_t k = 0; k < r.solutions.size(); ++k)
                QVERIFY2(poseDistance(s.solutions[k].pose, r.solutions[k].pose) < 1e-8,
                         qPrintable(QString("mode %1 moved to another number").arg(k + 1)));
        }
        // Any order in: the same order out.
        std::vector<AssemblyMode> shuffled = r.solutions;
        std::mt19937_64 rng(22);
        for (int trial = 0; trial < 20; ++trial) {
            std::shuffle(shuffled.begin(), shuffled.end(), rng);
            sortAssemblyModes(shuffled, scale);
            for (std::size_t k = 0; k < r.solutions.size(); ++k)
                QCOMPARE(shuffled[k].pose, r.solutions[k].pose);
        }
    }
    QVERIFY2(mirrorPairs >= 2, "the lengths were chosen to have mirror-image modes");
    qInfo("assembly-mode order: %d mirror pairs (equal z) ordered by y", mirrorPairs);
}

void TestForward::allModesContainTheKnownPose() {
    QCOMPARE(assemblyModesStartSolutionCount(), kGeneralAssemblyModeCount);
    std::mt19937_64 rng(1998);
    int total_real = 0;
    for (int k = 0; k < 8; ++k) {
        const Design d = randomGeneralDesign(rng);
        const Pose truth = randomPose(rng, d);
        const Vector6 l = legLengths(d, truth);
        const AssemblyModesResult r = assemblyModes(d, l);
        QCOMPARE(r.status, AssemblyModesStatus::Complete);
        QCOMPARE(r.path_count, kGeneralAssemblyModeCount);
        const QString problem = checkSolutionSet(d, l, r);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const auto [index, distance] = nearest(r.solutions, truth);
        QVERIFY2(distance < 1e-8, qPrintable(QString("design %1: known pose %2 away k2 %3")
                                                 .arg(k)
                                                 .arg(distance)
                                                 .arg(r.solutions[index].condition_number_2.value_or(-1))));
        // A general design has no solution at infinity and all 40 finite.
        QCOMPARE(r.at_infinity_count, 0);
        QCOMPARE(static_cast<int>(r.solutions.size()) + r.complex_count, kGeneralAssemblyModeCount);
        total_real += static_cast<int>(r.solutions.size());
        qInfo("general design %d: %zu real, %d complex; the known pose is solution %d (det J sign %+d, κ_2 "
              "%.3g)",
              k, r.solutions.size(), r.complex_count, index + 1, r.solutions[index].det_jacobian_sign,
              r.solutions[index].condition_number_2.value_or(-1.0));
    }
    QVERIFY(total_real >= 8 * 2);
}

void TestForward::dietmaierFortyRealPostures() {
    const Dietmaier c = dietmaierPlatform();
    // The published posture has the published lengths to the data's 6 digits.
    LegState legs;
    legVectors(c.design, c.R, c.t, legs);
    QVERIFY((legs.lengths - c.lengths).cwiseAbs().maxCoeff() < 1e-6);

    const AssemblyModesResult r = assemblyModes(c.design, c.lengths);
    QCOMPARE(r.status, AssemblyModesStatus::Complete);
    const QString problem = checkSolutionSet(c.design, c.lengths, r);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QCOMPARE(static_cast<int>(r.solutions.size()), 40);
    QCOMPARE(r.complex_count, 0);
    const auto [index, distance] = nearest(r.solutions, poseFromRotation(c.t, c.R));
    QVERIFY2(distance < 1e-5, qPrintable(QString("published posture %1 from the nearest").arg(distance)));
    int positive = 0;
    double kappa_max = 0.0;
    for (const AssemblyMode& m : r.solutions) {
        positive += m.det_jacobian_sign > 0;
        kappa_max = std::max(kappa_max, m.condition_number_2.value_or(0.0));
    }
    qInfo(
        "Dietmaier 1998: %zu real postures (%d with det J > 0), 0 complex; published posture is solution %d "
        "(%.2g away); largest κ_2 %.3g",
        r.solutions.size(), positive, index + 1, distance, kappa_max);
}

void TestForward::planarDesignsGiveMirrorPairs() {
    // The study's tabletop design (planar plates) at home and at a rotated, off-centre pose; and random
    // symmetric designs. Every real pose has its mirror in the base plane among the solutions.
    std::mt19937_64 rng(31);
    std::vector<std::pair<Design, Pose>> cases;
    Design tabletop = tabletopDesign();
    cases.emplace_back(tabletop, tabletop.homePose());
    cases.emplace_back(tabletop, Pose{0.01, -0.02, 0.27, 0.03, -0.02, 0.1});
    for (int k = 0; k < 3; ++k) {
        const Design d = randomSymmetricDesign(rng);
        cases.emplace_back(d, randomPose(rng, d));
    }
    for (const auto& [d, truth] : cases) {
        const Vector6 l = legLengths(d, truth);
        const AssemblyModesResult r = assemblyModes(d, l);
        QCOMPARE(r.status, AssemblyModesStatus::Complete);
        const QString problem = checkSolutionSet(d, l, r);
        QVERIFY2(problem.isEmpty(), qPrintable(problem));
        const auto [ni, nd] = nearest(r.solutions, truth);
        QVERIFY2(nd < 1e-8, qPrintable(QString("nearest %1 real %2 complex %3 inf %4 dup %5 unref %6")
                                           .arg(nd)
                                           .arg(r.solutions.size())
                                           .arg(r.complex_count)
                                           .arg(r.at_infinity_count)
                                           .arg(r.duplicate_count)
                                           .arg(r.unrefined_count)));
        QVERIFY(r.solutions.size() % 2 == 0);
        for (const AssemblyMode& m : r.solutions)
            QVERIFY2(nearest(r.solutions, mirrored(m.pose)).second < 1e-8, "a real pose without its mirror");
        qInfo("symmetric design (r_a %.3f m, r_b %.3f m): %zu real, %d complex, %d at infinity",
              d.symmetric.platform_radius, d.symmetric.base_radius, r.solutions.size(), r.complex_count,
              r.at_infinity_count);
    }
}

void TestForward::threeThreePlatform() {
    // Coincident joints: the 3-3 (octahedral) platform, legs 1,2 sharing a base joint and legs 2,3 a
    // platform joint (cyclically). Its forward kinematics has 16 solutions over C, in mirror pairs (Griffis &
    // Duffy 1989; Nanua, Waldron & Murthy 1990). Design::validate rejects coincident joints, so the design is
    // built by hand.
    Design d;
    d.kind = GeometryKind::General;
    const double rb = 0.3, ra = 0.15;
    for (int i = 0; i < 6; ++i) {
        const double gb =
            2 * pi / 3 * (i / 2) + 0.1 * (i / 2); // base joints shared by legs (1,2), (3,4), (5,6)
        const double ga =
            2 * pi / 3 * ((i + 1) % 6 / 2) + pi / 3 + 0.2; // platform joints by (2,3), (4,5), (6,1)
        d.base_joints.col(i) << rb * std::cos(gb), rb * std::sin(gb), 0.0;
        d.platform_joints.col(i) << ra * std::cos(ga), 1.1 * ra * std::sin(ga), 0.0;
    }
    d.home_height = 0.25;
    d.weighting_length = 0.15;
    d.limits.leg_length_min = 0.01;
    d.limits.leg_length_max = 2.0;
    d.limits.joint_angle_max = pi;
    const Pose truth{0.02, -0.01, 0.26, 0.1, -0.05, 0.2};
    const Vector6 l = legLengths(d, truth);
    const AssemblyModesResult r = assemblyModes(d, l);
    qInfo("3-3 platform: status %s, %zu real, %d complex, %d at infinity, %d failed, %d duplicate",
          std::string(enumName(r.status)).c_str(), r.solutions.size(), r.complex_count, r.at_infinity_count,
          r.failed_path_count, r.duplicate_count);
    QCOMPARE(r.accountedPaths(), r.path_count);
    const QString problem = checkSolutionSet(d, l, r);
    QVERIFY2(problem.isEmpty(), qPrintable(problem));
    QVERIFY(nearest(r.solutions, truth).second < 1e-8);
    QVERIFY(static_cast<int>(r.solutions.size()) + r.complex_count <= 16);
    for (const AssemblyMode& m : r.solutions) {
        QVERIFY2(nearest(r.solutions, mirrored(m.pose)).second < 1e-8,
                 qPrintable(QString::number(nearest(r.solutions, mirrored(m.pose)).second)));
    }
}

void TestForward::architectureSingularDesign() {
    // Planar base and platform joints on one circle each, the platform a scaled copy of the base: related
    // by an affinity with the points on a conic, an architecture singularity (Karger 2003): det J ≡ 0 and
    // the poses for given lengths form curves.
    Design d;
    d.kind = GeometryKind::General;
    const double angles[6] = {0.1, 0.9, 2.2, 2.9, 4.3, 5.1};
    for (int i = 0; i < 6; ++i) {
        d.base_joints.col(i) << 0.3 * std::cos(angles[i]), 0.3 * std::sin(angles[i]), 0.0;
        d.platform_joints.col(i) = 0.5 * d.base_joints.col(i);
    }
    d.home_height = 0.25;
    d.weighting_length = 0.15;
    PoseEvaluation e;
    std::mt19937_64 rng(8);
    for (int k = 0; k < 20; ++k) {
        evaluatePose(d, randomPose(rng, d), e);
        QVERIFY2(e.singular, "the design is not architecture-singular");
    }
    const AssemblyModesResult r = assemblyModes(d, legLengths(d, d.homePose()));
    QCOMPARE(r.status, AssemblyModesStatus::ArchitectureSingular);
    QVERIFY(r.solutions.empty());
}

void TestForward::continuationFollowsOneMode() {
    // Along IK lengths of a smooth pose path away from singularities, the continuation stays on the mode
    // the path was made from: every accepted point has the lengths and the path's pose at its s.
    std::mt19937_64 rng(77);
    for (int k = 0; k < 6; ++k) {
        const Design d = k % 2 ? randomGeneralDesign(rng) : randomSymmetricDesign(rng);
        const Pose a = d.homePose(), b = randomPose(rng, d);
        auto poseAt = [&](double u) { return Pose::fromVector((1 - u) * a.vector() + u * b.vector()); };
        std::vector<Vector6> waypoints;
        for (int j = 0; j <= 10; ++j)
            waypoints.push_back(legLengths(d, poseAt(j / 10.0)));
        const ContinuationResult r = followAssemblyMode(d, waypoints, a);
        QCOMPARE(r.status, ContinuationStatus::Completed);
        QCOMPARE(r.s_stop, 10.0);
        for (const ContinuationPoint& p : r.points) {
            QCOMPARE(p.det_jacobian_sign, r.points.front().det_jacobian_sign);
            // The lengths are linear in s between waypoints, the pose path only approximately: compare the
            // poses at the waypoints, where both are exact.
            if (std::abs(p.s - std::round(p.s)) < 1e-12)
                QVERIFY2(poseDistance(p.pose, poseAt(p.s / 10.0)) < 1e-8,
                         qPrintable(QString("s %1 d %2")
                                        .arg(p.s, 0, 'g', 17)
                                        .arg(poseDistance(p.pose, poseAt(p.s / 10.0)))));
        }
        QVERIFY(poseDistance(r.points.back().pose, b) < 1e-8);
    }
}

void TestForward::continuationReportsSingularity() {
    // A straight path of lengths through a fold of the forward kinematics. The tabletop design at rz = 90°
    // is singular (test_jacobian's singular pose q*): J v = 0 and uᵀ J = 0 (singular vectors of σ_min). Near
    // ℓ* = ℓ(q*), ℓ(q* ⊕ εv) ≈ ℓ* + ½ ε² h with h_i = vᵀ ∇²ℓ_i v, so two real modes exist near q* where
    // uᵀ(ℓ − ℓ*) has the sign of uᵀh and none on the other side. A path crossing from one side to the other
    // must stop at the fold with a report, never jump to another mode.
    const Design d = tabletopDesign();
    Pose singular = d.homePose();
    singular.rz = pi / 2;
    PoseEvaluation e;
    evaluatePose(d, singular, e);
    QVERIFY(e.singular_values[5] < 1e-10 * e.singular_values[0] || e.singular);
    Eigen::JacobiSVD<Matrix6> svd(e.jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Vector6 u = svd.matrixU().col(5), v = svd.matrixV().col(5);
    auto poseAlong = [&](double eps) {
        const Matrix3 R =
            Eigen::AngleAxisd(eps * v.tail<3>().norm(), v.tail<3>().normalized()).toRotationMatrix() *
            singular.rotation();
        return poseFromRotation(singular.translation() + eps * v.head<3>(), R);
    };
    auto lengthsAlong = [&](double eps) { return legLengths(d, poseAlong(eps)); };
    const Vector6 l_star = legLengths(d, singular);
    const double eps = 1e-3;
    const Vector6 h = (lengthsAlong(eps) + lengthsAlong(-eps) - 2.0 * l_star) / (eps * eps);
    QVERIFY(std::abs(u.dot(h)) > 1e-3);
    // Start on one of the two modes, q0 = q* ⊕ ε v (ε = 0.02), at ℓ0 = ℓ(q0) ≈ ℓ* + ½ ε² h; the path runs
    // straight through ℓ* (s = ½) to 2ℓ* − ℓ0 ≈ ℓ* − ½ ε² h, where no mode near q* is left. Along it the
    // mode is q* ⊕ ε √(1 − 2s) v to leading order: it reaches q* at s = ½ and ends there.
    const Pose start = poseAlong(0.02);
    const Vector6 l0 = legLengths(d, start);
    const std::vector<Vector6> waypoints{l0, 2.0 * l_star - l0};

    ContinuationOptions options;
    const ContinuationResult approach = followAssemblyMode(d, waypoints, start, options);
    QCOMPARE(approach.status, ContinuationStatus::ApproachedSingularity);
    QVERIFY(approach.s_stop < 0.5);
    QVERIFY(approach.s_stop > 0.45);
    QVERIFY(1.0 / approach.points.back().inverse_condition_number_2 > options.condition_number_2_limit);
    for (const ContinuationPoint& p : approach.points)
        QCOMPARE(p.det_jacobian_sign, approach.points.front().det_jacobian_sign);
    // From where it stopped (κ_2 above the limit) the way back leads away from the fold: it is followed,
    // on the same mode, back to the start pose.
    const std::vector<Vector6> back{legLengths(d, approach.points.back().pose), l0};
    const ContinuationResult away = followAssemblyMode(d, back, approach.points.back().pose, options);
    QCOMPARE(away.status, ContinuationStatus::Completed);
    QVERIFY(poseDistance(away.points.back().pose, start) < 1e-8);
    // Further towards the fold from there, it stops again after at most one step.
    const std::vector<Vector6> onward{back[0], waypoints[1]};
    const ContinuationResult again = followAssemblyMode(d, onward, approach.points.back().pose, options);
    QCOMPARE(again.status, ContinuationStatus::ApproachedSingularity);
    QVERIFY(again.points.size() <= 2);

    // Without the κ limit the steps shrink onto the fold and stop there.
    options.condition_number_2_limit = std::numeric_limits<double>::infinity();
    const ContinuationResult cross = followAssemblyMode(d, waypoints, start, options);
    QVERIFY2(cross.status != ContinuationStatus::Completed, "followed a mode past the fold");
    QVERIFY(std::abs(cross.s_stop - 0.5) < 1e-3);
    for (const ContinuationPoint& p : cross.points)
        QCOMPARE(p.det_jacobian_sign, cross.points.front().det_jacobian_sign);
    qInfo(
        "continuation through a fold at s = 0.5 (tabletop, rz = 90 deg): stopped at s = %.6f with kappa_2 = "
        "%.3g (limit %.0g), %zu points, %d rejected steps; without the limit: %s at s = %.8f (kappa_2 %.3g)",
        approach.s_stop, 1.0 / approach.points.back().inverse_condition_number_2,
        ContinuationOptions{}.condition_number_2_limit, approach.points.size(), approach.rejected_steps,
        std::string(enumName(cross.status)).c_str(), cross.s_stop,
        1.0 / cross.points.back().inverse_condition_number_2);
}

QTEST_APPLESS_MAIN(TestForward)
#include "test_forward.moc"
