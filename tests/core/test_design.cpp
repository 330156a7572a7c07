//! The design model: the study's γ formulas and Figure 1 layout, validation, the constructors and the shipped
//! tabletop design.

#include "stewart/kinematics/jacobian.h"
#include "stewart/model/design.h"
#include "stewart/model/validation.h"
#include "stewart/study/closed_forms.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

using namespace stewart;

namespace {

constexpr double pi = std::numbers::pi;

//! Angle difference wrapped to (−π, π].
double wrap(double a) {
    return std::remainder(a, 2 * pi);
}

bool hasProblemAt(const Problems& problems, const std::string& path) {
    for (const Problem& p : problems)
        if (p.path == path)
            return true;
    return false;
}

QString describe(const Problems& problems) {
    QStringList lines;
    for (const Problem& p : problems)
        lines << QString::fromStdString(formatProblem(p));
    return lines.join("; ");
}

Design validSymmetric() {
    auto r = makeSymmetricDesign(SymmetricGeometry{0.3, 0.15, 0.1, 0.05}, 0.25, 0.15);
    if (!r.ok())
        qFatal("%s", qPrintable(describe(r.problems)));
    return *r.value;
}

//! Smallest distance between segments [p0, p1] and [q0, q1]: dense in the first parameter, exact (clamped
//! projection) in the second; 1e5 samples resolve it to ~1e-6 of the segment length.
double segmentDistance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1) {
    const Vector3 dq = q1 - q0;
    double best = 1e300;
    for (int k = 0; k <= 100000; ++k) {
        const Vector3 p = p0 + (p1 - p0) * (k / 100000.0);
        const double t = std::clamp((p - q0).dot(dq) / dq.squaredNorm(), 0.0, 1.0);
        best = std::min(best, (p - (q0 + t * dq)).norm());
    }
    return best;
}

} // namespace

class TestDesign : public QObject {
    Q_OBJECT

private slots:
    void jointAnglesFollowTheStudy_data();
    void jointAnglesFollowTheStudy();
    void symmetricJointsOnTheirCircles();
    void pairsStraddleTheTriangleVertices();
    void updateJointsIsANoOpForGeneralDesigns();
    void validDesignsHaveNoProblems();
    void validateReportsEveryProblem_data();
    void validateReportsEveryProblem();
    void validateReportsSeveralProblemsAtOnce();
    void constructorsRefuseInvalidInput();
    void tabletopDesign();
    void zeroHalfAngleSumMakesPairedLegsIntersect();
    void homePose();
    void setJointCoordinateChecksAndSets();
};

void TestDesign::jointAnglesFollowTheStudy_data() {
    // γ_i^a = ⌊i/2⌋ 2π/3 − (−1)^i α_a and γ_i^b = ⌈i/2⌉ 2π/3 + (−1)^i α_b − π/3, written out by hand for
    // i = 1..6: platform pairs (6,1) at 0°, (2,3) at 120°, (4,5) at 240°; base pairs (1,2) at 60°,
    // (3,4) at 180°, (5,6) at 300°.
    QTest::addColumn<int>("i");
    QTest::addColumn<double>("platform"); // γ_i^a for α_a = 0.1
    QTest::addColumn<double>("base");     // γ_i^b for α_b = 0.2
    const double aa = 0.1, ab = 0.2;
    QTest::newRow("1") << 1 << aa << pi / 3 - ab;
    QTest::newRow("2") << 2 << 2 * pi / 3 - aa << pi / 3 + ab;
    QTest::newRow("3") << 3 << 2 * pi / 3 + aa << pi - ab;
    QTest::newRow("4") << 4 << 4 * pi / 3 - aa << pi + ab;
    QTest::newRow("5") << 5 << 4 * pi / 3 + aa << 5 * pi / 3 - ab;
    QTest::newRow("6") << 6 << 2 * pi - aa << 5 * pi / 3 + ab;
}

void TestDesign::jointAnglesFollowTheStudy() {
    QFETCH(int, i);
    QFETCH(double, platform);
    QFETCH(double, base);
    QVERIFY(std::abs(platformJointAngle(i, 0.1) - platform) < 1e-15);
    QVERIFY(std::abs(baseJointAngle(i, 0.2) - base) < 1e-15);
    const auto [b, a] = symmetricJoints(SymmetricGeometry{2.0, 1.0, 0.2, 0.1});
    QVERIFY((a.col(i - 1) - Vector3(std::cos(platform), std::sin(platform), 0)).norm() < 1e-15);
    QVERIFY((b.col(i - 1) - 2.0 * Vector3(std::cos(base), std::sin(base), 0)).norm() < 1e-15);
}

void TestDesign::symmetricJointsOnTheirCircles() {
    const SymmetricGeometry g{0.42, 0.17, 0.3, -0.2};
    const auto [b, a] = symmetricJoints(g);
    for (int i = 0; i < 6; ++i) {
        QVERIFY(std::abs(a.col(i).norm() - 0.17) < 1e-15);
        QVERIFY(std::abs(b.col(i).norm() - 0.42) < 1e-15);
        QCOMPARE(a(2, i), 0.0);
        QCOMPARE(b(2, i), 0.0);
    }
    // Centroids at the origin (both plates are symmetric about their centre).
    QVERIFY(a.rowwise().sum().norm() < 1e-15);
    QVERIFY(b.rowwise().sum().norm() < 1e-15);
}

void TestDesign::pairsStraddleTheTriangleVertices() {
    // Each joint, the origin and its triangle vertex form the angle α; the two joints of a pair are 2 r sin α
    // apart. Platform vertices at 0°, 120°, 240°, base vertices rotated 60° from them (Figure 1).
    const double ra = 0.15, rb = 0.3, aa = 0.07, ab = 0.04;
    const auto [b, a] = symmetricJoints(SymmetricGeometry{rb, ra, ab, aa});
    const int platform_pairs[3][2] = {{5, 0}, {1, 2}, {3, 4}}; // 0-based: (6,1), (2,3), (4,5)
    const int base_pairs[3][2] = {{0, 1}, {2, 3}, {4, 5}};     // (1,2), (3,4), (5,6)
    for (int k = 0; k < 3; ++k) {
        const double platform_vertex = k * 2 * pi / 3, base_vertex = pi / 3 + k * 2 * pi / 3;
        for (int side = 0; side < 2; ++side) {
            const int ia = platform_pairs[k][side], ib = base_pairs[k][side];
            const double ga = std::atan2(a(1, ia), a(0, ia)), gb = std::atan2(b(1, ib), b(0, ib));
            QVERIFY(std::abs(std::abs(wrap(ga - platform_vertex)) - aa) < 1e-14);
            QVERIFY(std::abs(std::abs(wrap(gb - base_vertex)) - ab) < 1e-14);
        }
        QVERIFY(std::abs((a.col(platform_pairs[k][0]) - a.col(platform_pairs[k][1])).norm() -
                         2 * ra * std::sin(aa)) < 1e-15);
        QVERIFY(std::abs((b.col(base_pairs[k][0]) - b.col(base_pairs[k][1])).norm() - 2 * rb * std::sin(ab)) <
                1e-15);
    }
    // α = 0: the pairs coincide, which validation rejects (the study: "two joints cannot exactly coincide").
    const auto [b0, a0] = symmetricJoints(SymmetricGeometry{rb, ra, 0, 0});
    QVERIFY((a0.col(5) - a0.col(0)).norm() < 1e-15 && (a0.col(1) - a0.col(2)).norm() < 1e-15);
    QVERIFY((b0.col(0) - b0.col(1)).norm() < 1e-15 && (b0.col(4) - b0.col(5)).norm() < 1e-15);
    Design d;
    d.symmetric = SymmetricGeometry{rb, ra, 0.05, 0}; // α_b = 0.05, α_a = 0
    QVERIFY(hasProblemAt(validate(d), "geometry.platform_half_angle"));
    QVERIFY(!hasProblemAt(validate(d), "geometry.base_half_angle"));
    d.symmetric = SymmetricGeometry{rb, ra, 0, 0.05}; // α_b = 0, α_a = 0.05
    QVERIFY(hasProblemAt(validate(d), "geometry.base_half_angle"));
    QVERIFY(!hasProblemAt(validate(d), "geometry.platform_half_angle"));
}

void TestDesign::updateJointsIsANoOpForGeneralDesigns() {
    Design d = validSymmetric();
    const auto [b, a] = symmetricJoints(d.symmetric);
    QVERIFY((d.base_joints - b).norm() == 0.0 && (d.platform_joints - a).norm() == 0.0);
    d.symmetric.base_radius = 0.5;
    d.updateJoints();
    QVERIFY(std::abs(d.base_joints.col(0).norm() - 0.5) < 1e-15);

    Design g = d;
    g.kind = GeometryKind::General;
    g.base_joints.col(2) << 1, 2, 3;
    g.symmetric.base_radius = 0.9;
    g.updateJoints();
    QVERIFY((g.base_joints.col(2) - Vector3(1, 2, 3)).norm() == 0.0);
}

void TestDesign::validDesignsHaveNoProblems() {
    // design.h: "the defaults are the study's tabletop design".
    Design defaults;
    QVERIFY2(validate(defaults).empty(), qPrintable(describe(validate(defaults))));
    defaults.updateJoints();
    const Design tabletop = stewart::tabletopDesign();
    QCOMPARE(defaults.symmetric.base_radius, tabletop.symmetric.base_radius);
    QCOMPARE(defaults.symmetric.platform_radius, tabletop.symmetric.platform_radius);
    QCOMPARE(defaults.symmetric.base_half_angle, tabletop.symmetric.base_half_angle);
    QCOMPARE(defaults.symmetric.platform_half_angle, tabletop.symmetric.platform_half_angle);
    QCOMPARE(defaults.home_height, tabletop.home_height);
    QCOMPARE(defaults.weighting_length, tabletop.weighting_length);
    QVERIFY((defaults.base_joints - tabletop.base_joints).norm() == 0.0);
    QVERIFY((defaults.platform_joints - tabletop.platform_joints).norm() == 0.0);
    QVERIFY2(validate(stewart::tabletopDesign()).empty(),
             qPrintable(describe(validate(stewart::tabletopDesign()))));
    QVERIFY(validate(validSymmetric()).empty());
    Joints b, a;
    for (int i = 0; i < 6; ++i) {
        b.col(i) << std::cos(i), std::sin(i), 0.01 * i;
        a.col(i) << 0.5 * std::cos(i + 0.3), 0.5 * std::sin(i + 0.3), -0.02 * i;
    }
    auto general = makeGeneralDesign(b, a, 0.5, 0.2);
    QVERIFY2(general.ok(), qPrintable(describe(general.problems)));
    QVERIFY(general.value->kind == GeometryKind::General);
    QVERIFY((general.value->base_joints - b).norm() == 0.0);
    QVERIFY((general.value->platform_joints - a).norm() == 0.0);
}

void TestDesign::validateReportsEveryProblem_data() {
    QTest::addColumn<int>("which");
    QTest::addColumn<QString>("path");
    const char* paths[] = {"geometry.base_radius",
                           "geometry.platform_radius",
                           "geometry.base_radius",
                           "geometry.platform_half_angle",
                           "geometry.base_half_angle",
                           "geometry.home_height",
                           "weighting_length",
                           "limits.leg_length_max",
                           "limits.leg_length_min",
                           "limits.joint_angle_max",
                           "payload.mass",
                           "payload.inertia[1][1]",
                           "requirements.bandwidth",
                           "geometry.base_joints",
                           "geometry.platform_joints",
                           "geometry.base_joints[3][1]",
                           "requirements.linear_travel_pp",
                           "payload.inertia[1][0]",
                           "payload.inertia",
                           "payload.inertia"};
    const char* names[] = {"negative base radius",
                           "zero platform radius",
                           "NaN base radius",
                           "infinite half-angle",
                           "half-angle beyond 60°",
                           "negative height",
                           "zero weighting",
                           "limits in wrong order",
                           "negative min length",
                           "joint angle beyond π",
                           "zero mass",
                           "negative inertia",
                           "zero bandwidth",
                           "coincident base joints",
                           "coincident platform joints",
                           "NaN general joint",
                           "negative travel",
                           "non-symmetric inertia",
                           "inertia not positive definite",
                           "principal moments break the triangle inequality"};
    for (int k = 0; k < 20; ++k)
        QTest::newRow(names[k]) << k << QString(paths[k]);
}

void TestDesign::validateReportsEveryProblem() {
    QFETCH(int, which);
    QFETCH(QString, path);
    Design d = validSymmetric();
    Design g = d;
    g.kind = GeometryKind::General;
    const double nan = std::numeric_limits<double>::quiet_NaN(),
                 inf = std::numeric_limits<double>::infinity();
    bool general = false;
    switch (which) {
    case 0:
        d.symmetric.base_radius = -0.3;
        break;
    case 1:
        d.symmetric.platform_radius = 0.0;
        break;
    case 2:
        d.symmetric.base_radius = nan;
        break;
    case 3:
        d.symmetric.platform_half_angle = inf;
        break;
    case 4:
        d.symmetric.base_half_angle = 1.1;
        break;
    case 5:
        d.home_height = -0.1;
        break;
    case 6:
        d.weighting_length = 0.0;
        break;
    case 7:
        d.limits.leg_length_min = 0.5, d.limits.leg_length_max = 0.4;
        break;
    case 8:
        d.limits.leg_length_min = -0.1;
        break;
    case 9:
        d.limits.joint_angle_max = 3.5;
        break;
    case 10:
        d.payload.mass = 0.0;
        break;
    case 11:
        d.payload.inertia(1, 1) = -0.01;
        break;
    case 12:
        d.requirements.bandwidth = 0.0;
        break;
    case 13:
        general = true, g.base_joints.col(4) = g.base_joints.col(1);
        break;
    case 14:
        general = true, g.platform_joints.col(5) = g.platform_joints.col(0) + Vector3::Constant(1e-12);
        break;
    case 15:
        general = true, g.base_joints(1, 3) = nan;
        break;
    case 16:
        d.requirements.linear_travel_pp = -1e-6;
        break;
    case 17: // every entry in range, but I_yx is not I_xy
        d.payload.inertia(1, 0) = 0.002;
        break;
    case 18: // entries in range, eigenvalues 0.01 ± 0.012: one negative
        d.payload.inertia(0, 1) = d.payload.inertia(1, 0) = 0.012;
        break;
    case 19: // positive definite but I_3 = 0.05 > I_1 + I_2 = 0.02: no body has these moments
        d.payload.inertia(2, 2) = 0.05;
        break;
    default:
        QFAIL("no such case");
    }
    const Problems problems = validate(general ? g : d);
    QVERIFY2(!problems.empty(), "no problem reported");
    QVERIFY2(hasProblemAt(problems, path.toStdString()), qPrintable(describe(problems)));
    for (const Problem& p : problems)
        QVERIFY(!p.message.empty());
    if (which == 0)
        QVERIFY2(problems.front().message.find("-0.3") != std::string::npos, "the message names the value");
    if (which == 17)
        QVERIFY2(problems.front().message.find("0.002") != std::string::npos, "the message names the value");
    if (which == 18 || which == 19)
        QVERIFY2(problems.back().message.find(which == 18 ? "-0.002" : "0.05") != std::string::npos,
                 "the message names the principal moments");
    if (which == 13)
        QVERIFY2(problems.front().message.find('2') != std::string::npos &&
                     problems.front().message.find('5') != std::string::npos,
                 "the message names the joints (1-based)");
}

void TestDesign::validateReportsSeveralProblemsAtOnce() {
    Design d = validSymmetric();
    d.symmetric.base_radius = -1;
    d.weighting_length = std::numeric_limits<double>::quiet_NaN();
    d.limits.leg_length_min = 0.5;
    d.limits.leg_length_max = 0.4;
    d.payload.mass = -5;
    const Problems problems = validate(d);
    for (const char* path :
         {"geometry.base_radius", "weighting_length", "limits.leg_length_max", "payload.mass"})
        QVERIFY2(hasProblemAt(problems, path),
                 qPrintable(QString("%1 missing in: %2").arg(path, describe(problems))));
}

void TestDesign::constructorsRefuseInvalidInput() {
    auto bad = makeSymmetricDesign(SymmetricGeometry{0.3, -0.15, 0.1, 0.1}, 0.25, 0.15);
    QVERIFY(!bad.ok());
    QVERIFY(hasProblemAt(bad.problems, "geometry.platform_radius"));
    Joints b = Joints::Random(), a = Joints::Random();
    b.col(0) = b.col(3);
    auto badGeneral = makeGeneralDesign(b, a, 0.3, 0.1);
    QVERIFY(!badGeneral.ok());
    QVERIFY(hasProblemAt(badGeneral.problems, "geometry.base_joints"));
    auto badHeight = makeGeneralDesign(Joints::Random(), Joints::Random(), 0.0, 0.1);
    QVERIFY(!badHeight.ok() && hasProblemAt(badHeight.problems, "geometry.home_height"));
}

void TestDesign::tabletopDesign() {
    // Table 1: r_a = 15 cm, r_b = 30 cm, height 26 cm (√3 r_a = 0.2598 m), w = 0.15 m, 5 kg, 0.01 kg m²,
    // 40 µm, 3 mrad, 500 Hz.
    const Design d = stewart::tabletopDesign();
    QCOMPARE(d.kind, GeometryKind::Symmetric);
    QCOMPARE(d.symmetric.platform_radius, 0.15);
    QCOMPARE(d.symmetric.base_radius, 0.30);
    QVERIFY(std::abs(d.home_height - std::sqrt(3.0) * 0.15) < 1e-16);
    QCOMPARE(std::round(d.home_height * 100), 26.0);
    QCOMPARE(d.weighting_length, 0.15);
    QCOMPARE(d.payload.mass, 5.0);
    QVERIFY((d.payload.inertia - 0.01 * Matrix3::Identity()).norm() == 0.0);
    QCOMPARE(d.requirements.linear_travel_pp, 40e-6);
    QCOMPARE(d.requirements.angular_travel_pp, 3e-3);
    QCOMPARE(d.requirements.bandwidth, 500.0);
    QCOMPARE(d.symmetric.platform_half_angle, kTabletopPlatformHalfAngle);
    QCOMPARE(d.symmetric.base_half_angle, kTabletopBaseHalfAngle);
    const auto [b, a] = symmetricJoints(d.symmetric);
    QVERIFY((d.base_joints - b).norm() == 0.0 && (d.platform_joints - a).norm() == 0.0);

    // The half-angles: joints of a pair 10 mm apart on both plates (room for the joint bodies), positive on
    // both plates (α_a + α_b = 0 with non-coincident joints would make the legs of a pair intersect).
    QVERIFY(kTabletopPlatformHalfAngle > 0 && kTabletopBaseHalfAngle > 0);
    QVERIFY(std::abs((a.col(0) - a.col(5)).norm() - 0.010) < 1e-12);
    QVERIFY(std::abs((b.col(0) - b.col(1)).norm() - 0.010) < 1e-12);
    // Cost: |det J'| 0.51 % below the study's optimum 27 r_a³/(4 w³) = 6.75 (w = r_a).
    PoseEvaluation e;
    evaluatePose(d, d.homePose(), e);
    const double ratio = std::abs(e.det_weighted_jacobian) / 6.75;
    qInfo("tabletop: |det J'| = %.6f = %.4f %% of the optimum, kappa_2 = %.6f, kappa_F = %.6f, legs %.4f mm",
          std::abs(e.det_weighted_jacobian), 100 * ratio, *e.conditionNumber2(),
          *e.conditionNumberFrobenius(), 1e3 * e.legs.lengths[0]);
    QVERIFY(std::abs(ratio - (1 - 0.0051)) < 0.0001);
    QVERIFY(
        std::abs(std::abs(e.det_weighted_jacobian) -
                 study::detWeightedJacobian(0.15, 0.30, kTabletopPlatformHalfAngle + kTabletopBaseHalfAngle,
                                            d.home_height, 0.15)) < 1e-12);
    // The home pose is reachable within the design's own limits.
    QVERIFY(e.reachable());
}

void TestDesign::zeroHalfAngleSumMakesPairedLegsIntersect() {
    // Why the tabletop design does not sit exactly at the study's optimum α_a + α_b = 0 (h = √3 r_a): with
    // the joints of a pair apart, α_a = −α_b ≠ 0 makes each leg cross the symmetry plane of its pair, where
    // it meets its mirror image. With both half-angles positive, legs stay inside their 60° wedge and apart.
    auto pairDistances = [](double aa, double ab) {
        Design d;
        d.symmetric = SymmetricGeometry{0.30, 0.15, ab, aa};
        d.home_height = std::sqrt(3.0) * 0.15;
        d.updateJoints();
        const Vector3 t(0, 0, d.home_height);
        auto leg = [&](int i) {
            return std::pair{d.base_joints.col(i).eval(), (d.platform_joints.col(i) + t).eval()};
        };
        const auto [b1, a1] = leg(0);
        const auto [b2, a2] = leg(1);
        const auto [b6, a6] = leg(5);
        return std::pair{segmentDistance(b1, a1, b2, a2), segmentDistance(b1, a1, b6, a6)};
    };
    const double delta = 0.05;
    const auto [d12_a, d16_a] = pairDistances(delta, -delta); // base pair crossed: legs 1 and 2 meet
    QVERIFY2(d12_a < 1e-5, qPrintable(QString("legs 1-2: %1 m").arg(d12_a)));
    const auto [d12_b, d16_b] = pairDistances(-delta, delta); // platform pair crossed: legs 1 and 6 meet
    QVERIFY2(d16_b < 1e-5, qPrintable(QString("legs 1-6: %1 m").arg(d16_b)));
    const auto [d12_c, d16_c] = pairDistances(kTabletopPlatformHalfAngle, kTabletopBaseHalfAngle);
    qInfo("tabletop: closest approach of legs 1-2 %.2f mm, legs 1-6 %.2f mm", 1e3 * d12_c, 1e3 * d16_c);
    QVERIFY(d12_c > 1e-3 && d16_c > 1e-3);
    Q_UNUSED(d16_a);
    Q_UNUSED(d12_b);
}

void TestDesign::homePose() {
    Design d = validSymmetric();
    d.home_height = 0.321;
    QCOMPARE(d.homePose(), (Pose{0, 0, 0.321, 0, 0, 0}));
}

void TestDesign::setJointCoordinateChecksAndSets() {
    Design symmetric = stewart::tabletopDesign();
    const Design before = symmetric;
    Problems p = setJointCoordinate(symmetric, JointSide::Base, 0, 0, 0.1);
    QVERIFY(hasProblemAt(p, "geometry.base_joints[0][0]"));
    QCOMPARE(symmetric.base_joints, before.base_joints);

    Design general = stewart::tabletopDesign();
    general.kind = GeometryKind::General;
    QVERIFY(setJointCoordinate(general, JointSide::Platform, 2, 1, 0.0123).empty());
    QCOMPARE(general.platform_joints(1, 2), 0.0123);
    const Design valid = general;
    p = setJointCoordinate(general, JointSide::Base, 6, 0, 0.0);
    QVERIFY(hasProblemAt(p, "geometry.base_joints[6][0]"));
    p = setJointCoordinate(general, JointSide::Base, 1, 3, 0.0);
    QVERIFY(hasProblemAt(p, "geometry.base_joints[1][3]"));
    p = setJointCoordinate(general, JointSide::Platform, 4, 2, std::numeric_limits<double>::infinity());
    QCOMPARE(p.size(), std::size_t(1));
    QCOMPARE(p.front().path, std::string("geometry.platform_joints[4][2]"));
    QVERIFY2(p.front().message.find("finite") != std::string::npos &&
                 p.front().message.find("inf") != std::string::npos,
             p.front().message.c_str());
    // Base joint 2 moved onto joint 1 (all base joints are at z = 0): x is taken, then y makes the two
    // coincide, which validate refuses and the design keeps its y.
    QCOMPARE(general.base_joints(2, 1), general.base_joints(2, 0));
    QVERIFY(setJointCoordinate(general, JointSide::Base, 1, 0, general.base_joints(0, 0)).empty());
    p = setJointCoordinate(general, JointSide::Base, 1, 1, general.base_joints(1, 0));
    QVERIFY(!p.empty());
    QVERIFY(hasProblemAt(p, "geometry.base_joints"));
    QVERIFY((general.base_joints.col(1) - general.base_joints.col(0)).norm() > 0.0);
    QCOMPARE(general.platform_joints, valid.platform_joints);
}

QTEST_APPLESS_MAIN(TestDesign)
#include "test_design.moc"
