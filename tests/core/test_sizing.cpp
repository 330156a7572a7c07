//! Requirements and actuator sizing (sizing.h) against the study's Table 1, hand computations of the box and
//! ball wrench models, and brute-force sampling of the travel box.

#include "stewart/kinematics/jacobian.h"
#include "stewart/statics/sizing.h"
#include "stewart/study/closed_forms.h"
#include "stewart/study/table1.h"

#include <QtTest/QtTest>

#include <Eigen/LU>

#include <cmath>
#include <numbers>

using namespace stewart;

namespace {

constexpr double pi = std::numbers::pi;
const double sqrt3 = std::sqrt(3.0);
const double kNetForce = 100 * pi * pi; // ½ · 5 kg · 40 µm · (2π · 500 Hz)² [N]
const double kNetTorque = 15 * pi * pi; // ½ · 0.01 kg m² · 3 mrad · (2π · 500 Hz)² [N m]

//! The study's geometry at its optimum for z = √3, scaled by r_a (α = 0: joints coincide pairwise).
Design studyGeometry(double ra) {
    Design d;
    d.kind = GeometryKind::Symmetric;
    d.symmetric = SymmetricGeometry{2 * ra, ra, 0.0, 0.0};
    d.home_height = sqrt3 * ra;
    d.weighting_length = 0.15;
    d.updateJoints();
    return d;
}

Matrix6 jacobianAt(const Design& d, const Pose& p) {
    PoseEvaluation e;
    evaluatePose(d, p, e);
    return e.jacobian;
}

//! Largest peak-to-peak change of any leg over a set of poses [m].
double strokeOver(const Design& d, const std::vector<Pose>& poses) {
    Vector6 lo = Vector6::Constant(1e300), hi = Vector6::Constant(-1e300);
    for (const Pose& p : poses) {
        const Vector6 l = legLengths(d, p);
        lo = lo.cwiseMin(l);
        hi = hi.cwiseMax(l);
    }
    return (hi - lo).maxCoeff();
}

//! Poses on an n⁶ grid over the travel box ±Δ/2 about `centre` (n = 2: the 64 corners).
std::vector<Pose> travelBoxGrid(const Design& d, const Pose& centre, int n) {
    const double half[6] = {d.requirements.linear_travel_pp / 2,  d.requirements.linear_travel_pp / 2,
                            d.requirements.linear_travel_pp / 2,  d.requirements.angular_travel_pp / 2,
                            d.requirements.angular_travel_pp / 2, d.requirements.angular_travel_pp / 2};
    std::vector<Pose> poses;
    int total = 1;
    for (int k = 0; k < 6; ++k)
        total *= n;
    for (int index = 0; index < total; ++index) {
        Pose p = centre;
        int rest = index;
        for (int k = 0; k < 6; ++k) {
            const int step = rest % n;
            rest /= n;
            p[k] += half[k] * (-1.0 + 2.0 * step / (n - 1));
        }
        poses.push_back(p);
    }
    return poses;
}

} // namespace

class TestSizing : public QObject {
    Q_OBJECT

private slots:
    void wrenchRequirementReproducesTable1();
    void wrenchRequirementPerAxis();
    void studyPlatformReproducesTable1();
    void boxAndBallAgainstHandExample();
    void boxAndBallAtTheStudyOptimum();
    void singularPoseHasNoActuatorForce();
    void platformRadiusForTorque();
    void legStrokeAgainstBruteForce();
    void legSpeedAgainstClosedForm();
    void tabletopNumbers();
};

void TestSizing::wrenchRequirementReproducesTable1() {
    const WrenchRequirement w = wrenchRequirement(Payload{}, Requirements{});
    // Table 1: "net force (peak) 1 kN", "net torque (peak) 150 N m", ratio "0.15 m".
    QVERIFY(std::abs(w.net_force_peak - kNetForce) < 1e-12 * kNetForce);
    QVERIFY(std::abs(w.net_force_peak - 986.96044) < 1e-5);
    QCOMPARE(std::round(w.net_force_peak / 1000.0), 1.0);
    QVERIFY(std::abs(w.net_torque_peak - kNetTorque) < 1e-12 * kNetTorque);
    QVERIFY(std::abs(w.net_torque_peak - 148.044066) < 1e-6);
    QCOMPARE(std::round(w.net_torque_peak / 10.0) * 10.0, 150.0);
    // I Δφ / (m Δx) = 0.01 · 3e-3 / (5 · 40e-6) = 0.15 m exactly (the (2πf)² cancels).
    QVERIFY(std::abs(w.torque_to_force_ratio - 0.15) < 1e-15);
    QVERIFY((w.net_torque_peak_axes - Vector3::Constant(kNetTorque)).norm() < 1e-12 * kNetTorque);
}

void TestSizing::wrenchRequirementPerAxis() {
    Payload p;
    p.mass = 2.0;
    p.inertia = Vector3(0.01, 0.04, 0.02).asDiagonal();
    Requirements r;
    r.linear_travel_pp = 1e-3;
    r.angular_travel_pp = 2e-3;
    r.bandwidth = 10.0;
    const WrenchRequirement w = wrenchRequirement(p, r);
    const double omega2 = std::pow(2 * pi * 10.0, 2);
    QVERIFY(std::abs(w.net_force_peak - 0.5 * 2.0 * 1e-3 * omega2) < 1e-12);
    for (int k = 0; k < 3; ++k)
        QVERIFY(std::abs(w.net_torque_peak_axes[k] - 0.5 * p.inertia(k, k) * 2e-3 * omega2) < 1e-12);
    QVERIFY(std::abs(w.net_torque_peak - 0.5 * 0.04 * 2e-3 * omega2) < 1e-12);
    QVERIFY(std::abs(w.torque_to_force_ratio - w.net_torque_peak / w.net_force_peak) < 1e-15);
}

void TestSizing::studyPlatformReproducesTable1() {
    const study::StudyPlatform s = study::studyPlatform(Payload{}, Requirements{});
    QVERIFY(std::abs(s.platform_radius - 0.15) < 1e-15); // "r_a = 15 cm"
    QVERIFY(std::abs(s.base_radius - 0.30) < 1e-15);     // "r_b = 30 cm"
    QVERIFY(std::abs(s.home_height - 0.15 * sqrt3) < 1e-15);
    QCOMPARE(std::round(s.home_height * 100.0), 26.0); // "height 26 cm" (0.2598 m)
    // Peak actuator force: (2 + √3)/(3√2) × net force peak. Unrounded 868.2 N; the study's 0.88 kN is the
    // same factor times the net force rounded to 1 kN (879.65 N). 868.2 N would round to 0.87 kN.
    QVERIFY(std::abs(s.actuator_force_peak - study::peakRowSum() * kNetForce) < 1e-10);
    QVERIFY(std::abs(s.actuator_force_peak - 868.1830) < 1e-3);
    QCOMPARE(std::round(study::peakRowSum() * 1000.0 / 10.0) / 100.0, 0.88);
    QCOMPARE(std::round(s.actuator_force_peak / 10.0) / 100.0, 0.87);
    // Half again the payload: everything scales with the ratio I Δφ / (m Δx).
    Payload heavy;
    heavy.inertia = 0.02 * Matrix3::Identity();
    QVERIFY(std::abs(study::studyPlatform(heavy, Requirements{}).platform_radius - 0.30) < 1e-15);
}

void TestSizing::boxAndBallAgainstHandExample() {
    // Choose W = J⁻ᵀ by hand, so each model's answer is a sum or a Pythagorean norm of small integers.
    Matrix6 W;
    W << 3, -4, 0, 0, 0, 2, //  force row (3, −4, 0): box 7 F, ball 5 F; torque row (0, 0, 2)
        0, 1, 0, 1, 0, 0,   //
        0, 0, 1, 0, 0, 0,   //
        0, 0, 0, 0, 5, -12, //  torque row (0, 5, −12): box 5 N_y + 12 N_z, ball 13 N
        0, 0, 0, 0, 1, 0,   //
        1, 0, 0, 0, 0, 1;
    QVERIFY(std::abs(W.determinant()) > 0.1);
    const Matrix6 J = W.transpose().inverse();
    WrenchRequirement req;
    req.net_force_peak = 1000.0;
    req.net_torque_peak_axes = Vector3(100.0, 200.0, 300.0);
    req.net_torque_peak = 300.0;
    const auto a = actuatorForcePeak(J, req);
    QVERIFY(a.has_value());
    const double tol = 1e-9;
    QVERIFY(std::abs(a->force_box - 7 * 1000.0) < tol);
    QVERIFY(std::abs(a->force_ball - 5 * 1000.0) < tol);
    QVERIFY(std::abs(a->torque_box - (5 * 200.0 + 12 * 300.0)) < tol);    // row 4: 4600
    QVERIFY(std::abs(a->torque_ball - 13 * 300.0) < tol);                 // row 4: 3900
    QVERIFY(std::abs(a->combined_box - (7 * 1000.0 + 2 * 300.0)) < tol);  // row 1: 7600 > row 4's 4600
    QVERIFY(std::abs(a->combined_ball - (5 * 1000.0 + 2 * 300.0)) < tol); // row 1: 5600 > 3900
}

void TestSizing::boxAndBallAtTheStudyOptimum() {
    // r_a = 0.15, r_b = 0.30, h = √3 r_a, α = 0. From the printed (and numerically confirmed) pseudoinverses,
    // which equal the blocks of J⁻ᵀ here: box = (2 + √3)/(3√2) × peak (rows 2–5), ball = √(5/18) × peak
    // (every row), torque blocks scaled by 1/r_a.
    const Design d = studyGeometry(0.15);
    const WrenchRequirement req = wrenchRequirement(d.payload, d.requirements);
    const auto a = actuatorForcePeak(jacobianAt(d, d.homePose()), req);
    QVERIFY(a.has_value());
    const double box = study::peakRowSum(), ball = std::sqrt(5.0 / 18.0);
    const double tol = 1e-9;
    QVERIFY(std::abs(a->force_box - box * kNetForce) < tol);   // 868.18 N
    QVERIFY(std::abs(a->force_ball - ball * kNetForce) < tol); // 520.18 N
    QVERIFY(std::abs(a->torque_box - box / 0.15 * kNetTorque) < tol);
    QVERIFY(std::abs(a->torque_ball - ball / 0.15 * kNetTorque) < tol);
    QVERIFY(std::abs(a->torque_box - a->force_box) < tol);            // the ratio 0.15 m is r_a exactly
    QVERIFY(std::abs(a->combined_box - 2 * box * kNetForce) < tol);   // 1736.4 N
    QVERIFY(std::abs(a->combined_ball - 2 * ball * kNetForce) < tol); // 1040.4 N
    qInfo(
        "study optimum: force box %.2f N, ball %.2f N; torque box %.2f N, ball %.2f N; combined box %.2f N, "
        "ball %.2f N",
        a->force_box, a->force_ball, a->torque_box, a->torque_ball, a->combined_box, a->combined_ball);
}

void TestSizing::singularPoseHasNoActuatorForce() {
    const Design d = tabletopDesign();
    Pose p = d.homePose();
    p.rz = pi / 2; // Fichter's singularity
    const WrenchRequirement req = wrenchRequirement(d.payload, d.requirements);
    QVERIFY(!actuatorForcePeak(Matrix6::Zero(), req).has_value());
    Matrix6 rank5 = jacobianAt(d, d.homePose());
    rank5.row(5) = rank5.row(0);
    QVERIFY(!actuatorForcePeak(rank5, req).has_value());
    const SizingReport r = sizeActuators(d, p);
    QVERIFY(!r.actuator_force_peak.has_value());
    QVERIFY(!r.platform_radius_for_torque.has_value());
    QVERIFY(std::isfinite(r.leg_stroke) && std::isfinite(r.leg_speed_peak));
}

void TestSizing::platformRadiusForTorque() {
    // The study's last step: with the actuators sized for the force, r_a = 0.15 m meets the torque. Scaling
    // the design leaves n_i unchanged and scales the rotational columns, so the answer is the same 0.15 m for
    // the design at any scale.
    for (double ra : {0.15, 0.30, 0.075}) {
        const SizingReport r = sizeActuators(studyGeometry(ra), studyGeometry(ra).homePose());
        QVERIFY(r.platform_radius_for_torque.has_value());
        QVERIFY2(std::abs(*r.platform_radius_for_torque - 0.15) < 1e-12,
                 qPrintable(QString("r_a %1: %2").arg(ra).arg(*r.platform_radius_for_torque)));
    }
}

void TestSizing::legStrokeAgainstBruteForce() {
    const Design d = tabletopDesign();
    const Pose off{0.01, -0.005, d.home_height + 0.004, 0.02, -0.03, 0.05};
    for (const Pose& centre : {d.homePose(), off}) {
        const SizingReport r = sizeActuators(d, centre);
        // The definition: 64 corners of ±Δ/2 about the pose.
        const double corners = strokeOver(d, travelBoxGrid(d, centre, 2));
        QVERIFY(std::abs(r.leg_stroke - corners) < 1e-15);
        // A 5⁶ grid through the box: the extreme leg lengths are at corners up to second-order terms
        // (½ ℓ'' Δ² ≈ (r_a Δφ/2)²/ℓ ≈ 1.6e-7 m on a ~5e-4 m stroke): relative 1e-3.
        const double grid = strokeOver(d, travelBoxGrid(d, centre, 5));
        QVERIFY(grid >= corners - 1e-15);
        QVERIFY2(grid - corners <= 1e-3 * corners,
                 qPrintable(QString("grid %1 corners %2").arg(grid).arg(corners)));
        if (centre == d.homePose()) {
            // First order at home (where Euler rates are ω): stroke_i = Σ_j |J_ij| Δ_pp,j.
            const Matrix6 J = jacobianAt(d, centre);
            Vector6 delta;
            delta << Vector3::Constant(d.requirements.linear_travel_pp),
                Vector3::Constant(d.requirements.angular_travel_pp);
            const double linear = (J.cwiseAbs() * delta).maxCoeff();
            qInfo("leg stroke at home: %.6f um (corners), first order %.6f um, 5^6 grid %.6f um",
                  1e6 * corners, 1e6 * linear, 1e6 * grid);
            QVERIFY(std::abs(corners - linear) <= 1e-3 * linear);
        }
    }
}

void TestSizing::legSpeedAgainstClosedForm() {
    // Every axis moving as Δ_j/2 · s_j sin(2πf t): ℓ̇_i = Σ_j J_ij s_j π f Δ_j cos(2πf t); over the 64 sign
    // choices and all t the peak is Σ_j |J_ij| π f Δ_j.
    const Design d = tabletopDesign();
    const SizingReport r = sizeActuators(d, d.homePose());
    const Matrix6 J = jacobianAt(d, d.homePose());
    const double f = d.requirements.bandwidth;
    Vector6 v;
    v << Vector3::Constant(pi * f * d.requirements.linear_travel_pp),
        Vector3::Constant(pi * f * d.requirements.angular_travel_pp);
    double brute = 0.0;
    for (int signs = 0; signs < 64; ++signs) {
        Vector6 s;
        for (int k = 0; k < 6; ++k)
            s[k] = (signs >> k) & 1 ? 1.0 : -1.0;
        brute = std::max(brute, (J * s.cwiseProduct(v)).cwiseAbs().maxCoeff());
    }
    QVERIFY(std::abs(r.leg_speed_peak - brute) < 1e-12 * brute);
    QVERIFY(std::abs(r.leg_speed_peak - (J.cwiseAbs() * v).maxCoeff()) < 1e-12 * brute);
    qInfo("leg speed peak at home: %.6f mm/s", 1e3 * r.leg_speed_peak);
}

void TestSizing::tabletopNumbers() {
    // The shipped design (joint pairs 10 mm apart) keeps Table 1's numbers to within 2 %.
    const Design d = tabletopDesign();
    const SizingReport r = sizeActuators(d, d.homePose());
    QVERIFY(r.actuator_force_peak.has_value());
    const ActuatorForcePeak& a = *r.actuator_force_peak;
    qInfo(
        "tabletop: force box %.2f N, ball %.2f N; torque box %.2f N, ball %.2f N; combined box %.2f N, ball "
        "%.2f N; r_a for torque %.5f m; stroke %.3f um; speed %.3f mm/s",
        a.force_box, a.force_ball, a.torque_box, a.torque_ball, a.combined_box, a.combined_ball,
        *r.platform_radius_for_torque, 1e6 * r.leg_stroke, 1e3 * r.leg_speed_peak);
    // Measured: 880.60 N (+1.43 % over the α = 0 geometry's 868.18 N), still "0.88 kN"; r_a for the torque
    // 0.1476 m (−1.6 %).
    QVERIFY(std::abs(a.force_box / (study::peakRowSum() * kNetForce) - 1) < 0.02);
    QCOMPARE(std::round(a.force_box / 10.0) / 100.0, 0.88);
    QVERIFY(std::abs(*r.platform_radius_for_torque / 0.15 - 1) < 0.02);
}

QTEST_APPLESS_MAIN(TestSizing)
#include "test_sizing.moc"
