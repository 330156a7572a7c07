//! The design study's closed forms (study.h) against the numerical code: |det J'| at the home pose, its
//! dependence on α_a + α_b only, the optimum and its branch rule against NLopt, the two printed
//! pseudoinverses against pinv of the rows of Jᵀ, and the study's statements about the condition number.
//! docs/design-study-notes.md records what each check found.

#include "stewart/kinematics/jacobian.h"
#include "stewart/study/closed_forms.h"
#include "stewart/study/optimum.h"
#include "stewart/test/random_designs.h"

#include <QtTest/QtTest>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <numbers>
#include <random>

using namespace stewart;
using stewart::test::uniform;

namespace {

constexpr double pi = std::numbers::pi;
const double sqrt3 = std::sqrt(3.0);

//! A symmetric design from the study's parameters, without validation (α = 0 makes joints coincide pairwise,
//! which the kinematics handle but `validate` rejects).
Design symmetricDesign(double ra, double rb, double alpha_a, double alpha_b, double z, double w) {
    Design d;
    d.kind = GeometryKind::Symmetric;
    d.symmetric.platform_radius = ra;
    d.symmetric.base_radius = rb;
    d.symmetric.platform_half_angle = alpha_a;
    d.symmetric.base_half_angle = alpha_b;
    d.home_height = z;
    d.weighting_length = w;
    d.updateJoints();
    return d;
}

PoseEvaluation evaluateHome(const Design& d) {
    PoseEvaluation e;
    evaluatePose(d, d.homePose(), e);
    return e;
}

//! J with the study's rotational columns (n_i × R a_i)ᵀ instead of the core's (R a_i × n_i)ᵀ.
Matrix6 studySignJacobian(const PoseEvaluation& e) {
    Matrix6 J = e.jacobian;
    for (int i = 0; i < 6; ++i)
        J.block<1, 3>(i, 3) =
            e.legs.unit_vectors.col(i).cross(e.legs.rotated_platform_joints.col(i)).transpose();
    return J;
}

Eigen::MatrixXd pinv(const Eigen::MatrixXd& A) {
    return A.completeOrthogonalDecomposition().pseudoInverse();
}

double maxRowAbsSum(const Eigen::MatrixXd& A) {
    return A.cwiseAbs().rowwise().sum().maxCoeff();
}

} // namespace

class TestStudy : public QObject {
    Q_OBJECT

private slots:
    void closedFormDeterminantAgreesUpToSign();
    void determinantDependsOnlyOnHalfAngleSum();
    void determinantScalesWithWeightingLength();
    void optimumAgainstNlopt_data();
    void optimumAgainstNlopt();
    void optimumValueIsTheSameAtEveryHeight();
    void optimumScalesWithPlatformRadius();
    void forcePseudoinverseAsPrinted();
    void torquePseudoinverseAsPrinted();
    void pseudoinverseEqualsInverseTransposeOnlyWhenBlocksAreOrthogonal();
    void peakRowSum();
    void conditionNumberStatements();
};

void TestStudy::closedFormDeterminantAgreesUpToSign() {
    // The study's formula is |det J'| exactly, and it is the *signed* det of the study's J' (rotational
    // columns n × R a): the core's J' (R a × n, what finite differences confirm) has det J' = −formula.
    std::mt19937_64 rng(1234);
    double worst = 0.0;
    for (int k = 0; k < 300; ++k) {
        const double ra = uniform(rng, 0.05, 1.0), rb = uniform(rng, 0.05, 1.5);
        const double aa = uniform(rng, -0.9, 0.9), ab = uniform(rng, -0.9, 0.9);
        const double z = uniform(rng, 0.05, 1.5), w = uniform(rng, 0.05, 1.0);
        const Design d = symmetricDesign(ra, rb, aa, ab, z, w);
        const PoseEvaluation e = evaluateHome(d);
        const double formula = study::detWeightedJacobian(ra, rb, aa + ab, z, w);
        Matrix6 Jw_study = studySignJacobian(e);
        Jw_study.rightCols<3>() /= w;
        const double det_study = Eigen::FullPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(Jw_study)).determinant();
        // Relative 1e-10: the LU determinant loses ~ε κ. Near α_a + α_b = ±π/3 (legs crossing) the bracket
        // 3 cos(s + π/6) − sin 3s is a difference of O(1) terms and the formula itself loses relative
        // accuracy, so the tolerance also allows 1e-13 of the formula with the bracket replaced by its
        // bound 4.
        const double l2 = ra * ra + rb * rb + z * z - 2 * ra * rb * std::sin(aa + ab + pi / 6);
        const double magnitude = 27 * std::pow(ra * rb * z, 3) * 4 / (2 * std::pow(w, 3) * std::pow(l2, 3));
        const double scale = std::abs(formula) + 1e-3 * magnitude;
        const double rel = std::abs(formula + e.det_weighted_jacobian) / scale;
        worst = std::max(worst, rel);
        QVERIFY2(rel < 1e-10,
                 qPrintable(QString("formula %1, det J' %2, study-sign det %3, ra %4 rb %5 s %6 z %7 w %8")
                                .arg(formula, 0, 'g', 17)
                                .arg(e.det_weighted_jacobian, 0, 'g', 17)
                                .arg(det_study, 0, 'g', 17)
                                .arg(ra)
                                .arg(rb)
                                .arg(aa + ab)
                                .arg(z)
                                .arg(w)));
        QVERIFY(std::abs(formula - det_study) < 1e-10 * scale);
        QVERIFY(std::abs(std::abs(formula) - std::abs(e.det_weighted_jacobian)) < 1e-10 * scale);
    }
    qInfo("closed form vs numerical det J' (300 random designs): worst relative |formula + det| = %.2g",
          worst);

    // Over the study's range α_a + α_b ∈ (−π/3, π/3) the bracket 3 cos(s + π/6) − sin 3s is positive, so the
    // formula is positive and the core's det J' negative; the bracket vanishes at s = π/3 (legs cross).
    for (double s = -pi / 3 + 0.01; s < pi / 3; s += 0.01)
        QVERIFY(study::detWeightedJacobian(1, 2, s, sqrt3, 1) > 0);
    QVERIFY(std::abs(study::detWeightedJacobian(1, 2, pi / 3, sqrt3, 1)) < 1e-15);

    // The study's optimum geometry: 27·8·3√3·(3√3/2) / (2·6³) = 27/4.
    QVERIFY(std::abs(study::detWeightedJacobian(1, 2, 0, sqrt3, 1) - 6.75) < 1e-14);
    QVERIFY(std::abs(evaluateHome(symmetricDesign(1, 2, 0, 0, sqrt3, 1)).det_weighted_jacobian + 6.75) <
            1e-12);
}

void TestStudy::determinantDependsOnlyOnHalfAngleSum() {
    std::mt19937_64 rng(77);
    for (int k = 0; k < 100; ++k) {
        const double ra = uniform(rng, 0.1, 1.0), rb = uniform(rng, 0.1, 1.5);
        const double z = uniform(rng, 0.1, 1.5), w = uniform(rng, 0.1, 1.0);
        const double s = uniform(rng, -0.9, 0.9);
        const double reference =
            evaluateHome(symmetricDesign(ra, rb, s / 2, s / 2, z, w)).det_weighted_jacobian;
        for (double lambda : {-1.0, 0.0, 0.3, 0.8, 1.0, 2.0}) {
            const Design d = symmetricDesign(ra, rb, lambda * s, (1 - lambda) * s, z, w);
            const double det = evaluateHome(d).det_weighted_jacobian;
            QVERIFY2(std::abs(det - reference) < 1e-10 * std::abs(reference),
                     qPrintable(QString("split %1: %2 vs %3").arg(lambda).arg(det).arg(reference)));
        }
        // ... and does depend on the sum (the test would pass trivially for a constant).
        const double other =
            evaluateHome(symmetricDesign(ra, rb, s / 2 + 0.05, s / 2, z, w)).det_weighted_jacobian;
        QVERIFY(std::abs(other - reference) > 1e-6 * std::abs(reference));
    }
    // The joints themselves differ between splits: it is the determinant that is invariant, not the geometry.
    const Design a = symmetricDesign(1, 2, 0.2, 0.0, 1, 1), b = symmetricDesign(1, 2, 0.0, 0.2, 1, 1);
    QVERIFY((evaluateHome(a).jacobian - evaluateHome(b).jacobian).norm() > 0.1);
}

void TestStudy::determinantScalesWithWeightingLength() {
    // det J' = w⁻³ det J, so the optimum is the same for every w (the study's point).
    const Design d1 = symmetricDesign(0.15, 0.3, 0.05, 0.025, 0.26, 1.0);
    const Design d2 = symmetricDesign(0.15, 0.3, 0.05, 0.025, 0.26, 0.15);
    const double det1 = evaluateHome(d1).det_weighted_jacobian, det2 = evaluateHome(d2).det_weighted_jacobian;
    QVERIFY(std::abs(det2 - det1 / std::pow(0.15, 3)) < 1e-12 * std::abs(det2));
    const study::DetOptimum o1 = study::maximiseDetWeightedJacobian(1.0, 1.2, 1.0),
                            o2 = study::maximiseDetWeightedJacobian(1.0, 1.2, 0.3);
    QVERIFY(std::abs(o1.base_radius - o2.base_radius) < 1e-6);
    QVERIFY(std::abs(o1.half_angle_sum - o2.half_angle_sum) < 1e-6);
    QVERIFY(std::abs(o2.det_weighted_jacobian - o1.det_weighted_jacobian / std::pow(0.3, 3)) <
            1e-9 * o2.det_weighted_jacobian);
}

void TestStudy::optimumAgainstNlopt_data() {
    QTest::addColumn<double>("z");
    for (double z : {0.8, 1.2, 1.5, std::sqrt(3.0), 2.0, 2.5, 3.5})
        QTest::newRow(qPrintable(QString("z=%1").arg(z))) << z;
}

void TestStudy::optimumAgainstNlopt() {
    // At r_a = 1: NLopt maximises the numerically computed |det J'| over r_b and α_a + α_b. The study's r_b =
    // √(1 + z²) is right. Its angle has the right magnitude, arccos[(1 + √3 z)/(2√(1 + z²))] = |arctan z −
    // π/3|, but the branch rule is reversed: the optimum is α_a + α_b = π/3 − arctan z, i.e. the + solution
    // for z < √3 and the − solution for z > √3. The stated branch gives a clearly smaller |det J'| (z = 0.8:
    // 2.31 instead of 6.75).
    QFETCH(double, z);
    const study::DetOptimum numeric = study::maximiseDetWeightedJacobian(1.0, z, 1.0);
    const study::Optimum stated = study::optimumAsStated(z);
    const study::Optimum corrected = study::optimum(z);
    const double truth = pi / 3 - std::atan(z);
    qInfo("z = %.4f: NLopt r_b = %.9f, s = %+.9f, |det J'| = %.9f (%d evaluations); stated s = %+.9f", z,
          numeric.base_radius, numeric.half_angle_sum, numeric.det_weighted_jacobian, numeric.evaluations,
          stated.half_angle_sum);

    // NLopt's tolerance on the arguments: |det J'| is flat (quadratic) at the maximum, so relative 1e-12 in
    // the objective means ~1e-6 in the arguments at worst; it converges to ~1e-8.
    constexpr double arg_tol = 1e-6;
    QVERIFY(std::abs(numeric.base_radius - std::sqrt(1 + z * z)) < arg_tol);
    QVERIFY(std::abs(numeric.half_angle_sum - truth) < arg_tol);
    QVERIFY(std::abs(stated.base_radius - std::sqrt(1 + z * z)) < 1e-15);
    QVERIFY(std::abs(std::abs(stated.half_angle_sum) - std::abs(truth)) < 1e-12);

    // The corrected optimum (study::optimum) is where NLopt is.
    QVERIFY(std::abs(corrected.base_radius - numeric.base_radius) < arg_tol);
    QVERIFY2(std::abs(corrected.half_angle_sum - numeric.half_angle_sum) < arg_tol,
             qPrintable(QString("study::optimum s = %1, NLopt s = %2")
                            .arg(corrected.half_angle_sum)
                            .arg(numeric.half_angle_sum)));

    const double det_stated =
        std::abs(evaluateHome(symmetricDesign(1, stated.base_radius, stated.half_angle_sum / 2,
                                              stated.half_angle_sum / 2, z, 1.0))
                     .det_weighted_jacobian);
    const double det_corrected =
        std::abs(evaluateHome(symmetricDesign(1, corrected.base_radius, corrected.half_angle_sum / 2,
                                              corrected.half_angle_sum / 2, z, 1.0))
                     .det_weighted_jacobian);
    QVERIFY(std::abs(det_corrected - numeric.det_weighted_jacobian) < 1e-9);
    if (std::abs(z - sqrt3) < 1e-12) {
        QCOMPARE(stated.half_angle_sum, 0.0);
        QVERIFY(std::abs(numeric.half_angle_sum) < arg_tol);
        QVERIFY(std::abs(numeric.base_radius - 2.0) < arg_tol);
    } else {
        // Same magnitude, opposite sign: the stated branch is the mirror image of the optimum.
        QVERIFY(std::abs(stated.half_angle_sum + numeric.half_angle_sum) < arg_tol);
        QVERIFY(std::abs(stated.half_angle_sum) > 0.05);
        QVERIFY2(det_stated < 0.98 * det_corrected,
                 qPrintable(
                     QString("stated branch |det J'| %1 vs optimum %2").arg(det_stated).arg(det_corrected)));
        // The rule as stated: + for z > √3, − for z < √3.
        QVERIFY((z > sqrt3) == (stated.half_angle_sum > 0));
        // The rule that holds: + for z < √3, − for z > √3.
        QVERIFY((z < sqrt3) == (numeric.half_angle_sum > 0));
    }
}

void TestStudy::optimumValueIsTheSameAtEveryHeight() {
    // Not in the study: the maximum of |det J'| is 27 r_a³ / (4 w³) whatever the height – the closed form at
    // r_b = √(1 + z²), s = π/3 − arctan z, and NLopt's numerical maximum, are 27/4 at every z (r_a = w = 1).
    for (double z : {0.3, 0.8, 1.5, std::sqrt(3.0), 2.5, 6.0}) {
        const double s = pi / 3 - std::atan(z);
        const double closed = study::detWeightedJacobian(1, std::sqrt(1 + z * z), s, z, 1);
        QVERIFY(std::abs(closed - 6.75) < 1e-12);
        const study::DetOptimum numeric = study::maximiseDetWeightedJacobian(1.0, z, 1.0);
        QVERIFY(std::abs(numeric.det_weighted_jacobian - 6.75) < 1e-9);
    }
}

void TestStudy::optimumScalesWithPlatformRadius() {
    // Table 1's scale: r_a = 0.15 m, height √3 r_a → r_b = 2 r_a = 0.30 m, α_a + α_b = 0.
    const study::DetOptimum o = study::maximiseDetWeightedJacobian(0.15, sqrt3 * 0.15, 0.15);
    QVERIFY(std::abs(o.base_radius - 0.30) < 1e-6 * 0.15);
    QVERIFY(std::abs(o.half_angle_sum) < 1e-6);
    QVERIFY(std::abs(o.det_weighted_jacobian - 6.75) < 1e-9); // 27 r_a³/(4 w³) with w = r_a
}

void TestStudy::forcePseudoinverseAsPrinted() {
    // pinv of the first three rows of Jᵀ (= [n_1 … n_6], independent of the rotational sign convention) at
    // r_a = 1, r_b = 2, z = √3, α_a = α_b = 0: the study's matrix is right, entry by entry.
    const PoseEvaluation e = evaluateHome(symmetricDesign(1, 2, 0, 0, sqrt3, 1));
    const Eigen::MatrixXd force_rows = e.jacobian.transpose().topRows<3>();
    const Eigen::MatrixXd numeric = pinv(force_rows);
    const Eigen::MatrixXd printed = study::forcePseudoinverseAsPrinted();
    const double err = (numeric - printed).cwiseAbs().maxCoeff();
    qInfo("force pseudoinverse: max |numeric - printed| = %.2g", err);
    QVERIFY(err < 1e-14);
    QVERIFY(std::abs(maxRowAbsSum(numeric) - (2 + sqrt3) / (3 * std::sqrt(2.0))) < 1e-14);
    // Row sums of |entries|: 1/√2 for legs 1 and 6, (2 + √3)/(3√2) for legs 2–5.
    const Eigen::VectorXd sums = numeric.cwiseAbs().rowwise().sum();
    QVERIFY(std::abs(sums[0] - 1 / std::sqrt(2.0)) < 1e-14 && std::abs(sums[5] - 1 / std::sqrt(2.0)) < 1e-14);
    // Row norms (the ball model): all √(5/18) ≈ 0.527.
    for (int i = 0; i < 6; ++i)
        QVERIFY(std::abs(numeric.row(i).norm() - std::sqrt(5.0 / 18.0)) < 1e-14);
}

void TestStudy::torquePseudoinverseAsPrinted() {
    // pinv of the last three rows of Jᵀ. With the core's (finite-difference-confirmed) sign every printed
    // entry has the opposite sign except (3,2) and (5,2); with the study's own sign n × R a every entry
    // agrees except (3,2) and (5,2) (1-based rows and columns). So the printed matrix is the study's
    // convention with two sign errors in its second (y) column; no sign convention reproduces it.
    for (double ra : {1.0, 0.15}) {
        const PoseEvaluation e = evaluateHome(symmetricDesign(ra, 2 * ra, 0, 0, sqrt3 * ra, 1));
        const Eigen::MatrixXd core = pinv(e.jacobian.transpose().bottomRows<3>());
        const Eigen::MatrixXd studySign = pinv(studySignJacobian(e).transpose().bottomRows<3>());
        const Eigen::MatrixXd printed = study::torquePseudoinverseAsPrinted(ra);
        const double tol = 1e-13 / ra;
        QVERIFY((core + studySign).cwiseAbs().maxCoeff() < tol); // the two conventions differ by sign only
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 3; ++j) {
                const bool misprinted = j == 1 && (i == 2 || i == 4);
                const double expected = misprinted ? -studySign(i, j) : studySign(i, j);
                QVERIFY2(std::abs(printed(i, j) - expected) < tol,
                         qPrintable(QString("r_a %1, entry (%2,%3): printed %4, pinv (study sign) %5")
                                        .arg(ra)
                                        .arg(i + 1)
                                        .arg(j + 1)
                                        .arg(printed(i, j))
                                        .arg(studySign(i, j))));
                QVERIFY(std::abs(std::abs(printed(i, j)) - std::abs(core(i, j))) < tol);
                if (std::abs(printed(i, j)) > 1e-3) // the zero entries carry no sign
                    QCOMPARE(printed(i, j) * core(i, j) > 0, misprinted);
            }
        // The misprints flip signs only, so the row sums of |entries| – and F_max – are unaffected:
        // max = (2 + √3)/(3√2) / r_a.
        QVERIFY(std::abs(maxRowAbsSum(core) - study::peakRowSum() / ra) < tol);
        QVERIFY(std::abs(maxRowAbsSum(printed) - study::peakRowSum() / ra) < tol);
        // The printed matrix is not a right inverse of the torque rows: B · printed ≠ I, while B · pinv = I.
        const Eigen::MatrixXd B = studySignJacobian(e).transpose().bottomRows<3>();
        QVERIFY((B * studySign - Eigen::MatrixXd::Identity(3, 3)).norm() < 1e-13);
        QVERIFY((B * printed - Eigen::MatrixXd::Identity(3, 3)).norm() > 0.5);
    }
}

void TestStudy::pseudoinverseEqualsInverseTransposeOnlyWhenBlocksAreOrthogonal() {
    // pinv(first three rows of Jᵀ) gives the least-norm leg forces producing F, ignoring the torque they
    // make; the forces producing F with zero torque are the first three columns of J⁻ᵀ. They agree at the
    // study's optimum because there the force rows are orthogonal to the torque rows (Σ n_i (R a_i × n_i)ᵀ
    // = 0); at a rotated pose they do not, and only J⁻ᵀ (what sizing.h uses) is right.
    const Design at_optimum = symmetricDesign(1, 2, 0, 0, sqrt3, 1);
    {
        const PoseEvaluation e = evaluateHome(at_optimum);
        const Eigen::MatrixXd Jt = e.jacobian.transpose();
        const Eigen::MatrixXd inverse = Jt.inverse();
        QVERIFY((Jt.topRows(3) * Jt.bottomRows(3).transpose()).norm() < 1e-14);
        QVERIFY((pinv(Jt.topRows(3)) - inverse.leftCols(3)).norm() < 1e-13);
        QVERIFY((pinv(Jt.bottomRows(3)) - inverse.rightCols(3)).norm() < 1e-13);
    }
    {
        Pose pose = at_optimum.homePose();
        pose.rx = 0.2;
        pose.rz = 0.3;
        pose.x = 0.1;
        PoseEvaluation e;
        evaluatePose(at_optimum, pose, e);
        const Eigen::MatrixXd Jt = e.jacobian.transpose();
        const Eigen::MatrixXd inverse = Jt.inverse();
        QVERIFY((Jt.topRows(3) * Jt.bottomRows(3).transpose()).norm() > 0.05);
        const Eigen::MatrixXd p = pinv(Jt.topRows(3));
        QVERIFY((p - inverse.leftCols(3)).norm() > 0.01);
        // pinv's forces produce the force but also a torque; J⁻ᵀ's produce the force alone.
        const Eigen::Vector3d F(0, 0, 1);
        const Vector6 u_pinv = p * F, u_inverse = inverse.leftCols(3) * F;
        QVERIFY((Jt.bottomRows(3) * u_pinv).norm() > 1e-3);
        QVERIFY((Jt.bottomRows(3) * u_inverse).norm() < 1e-13);
        QVERIFY((Jt.topRows(3) * u_inverse - F).norm() < 1e-13);
    }
}

void TestStudy::peakRowSum() {
    QVERIFY(std::abs(study::peakRowSum() - (2 + sqrt3) / (3 * std::sqrt(2.0))) < 1e-16);
    QVERIFY(std::abs(study::peakRowSum() - 0.87965281) < 1e-8);
    // = 1/√6 + 2/(3√2): the |entries| of rows 2–5.
    QVERIFY(std::abs(study::peakRowSum() - (1 / std::sqrt(6.0) + 2 / (3 * std::sqrt(2.0)))) < 1e-15);
    // The study's F_max ≈ 0.88 kN: (2 + √3)/(3√2) × 1 kN = 879.65 N.
    QCOMPARE(std::round(study::peakRowSum() * 1000.0 / 10.0) / 100.0, 0.88);
}

void TestStudy::conditionNumberStatements() {
    // The study: κ(J') = ‖J'‖_F ‖J'⁻¹‖_F ≥ 1 is "also the ratio of the maximum and minimum singular values,
    // or the square of the ratio of the maximum and minimum eigenvalues". Checked at the tabletop design's
    // home pose and at an off-centre rotated pose:
    //  - with the Frobenius norm the bound is ≥ 6 (= √n·√n), not ≥ 1, and κ_F ≠ σmax/σmin;
    //  - J' is not symmetric, its eigenvalues are complex, and (|λ|max/|λ|min)² is not σmax/σmin;
    //  - what holds: σmax/σmin = ‖J'‖_2 ‖J'⁻¹‖_2 = √(λmax/λmin) of J'ᵀJ'.
    const Design d = tabletopDesign();
    Pose off = d.homePose();
    off.x = 0.02;
    off.rx = 0.1;
    off.rz = 0.2;
    for (const Pose& pose : {d.homePose(), off}) {
        PoseEvaluation e;
        evaluatePose(d, pose, e);
        const Eigen::MatrixXd A = e.weighted_jacobian;
        const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues();
        const double kappa2 = sv[0] / sv[5];
        const double kappaF = A.norm() * A.inverse().norm();
        const Eigen::VectorXcd lambda = Eigen::EigenSolver<Eigen::MatrixXd>(A).eigenvalues();
        const double eig_ratio = lambda.cwiseAbs().maxCoeff() / lambda.cwiseAbs().minCoeff();
        const Eigen::VectorXd gram =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A.transpose() * A).eigenvalues();
        qInfo("pose (%.2f, %.2f, %.4f, %.2f, %.2f, %.2f): kappa_2 = %.6f, kappa_F = %.6f, "
              "(|lambda|max/|lambda|min)^2 "
              "= %.6f, |lambda|max/|lambda|min = %.6f, max |Im lambda| = %.3f, sqrt(gram ratio) = %.6f",
              pose.x, pose.y, pose.z, pose.rx, pose.ry, pose.rz, kappa2, kappaF, eig_ratio * eig_ratio,
              eig_ratio, lambda.imag().cwiseAbs().maxCoeff(), std::sqrt(gram[5] / gram[0]));
        QVERIFY((A - A.transpose()).norm() > 0.1);
        QVERIFY(kappaF >= 6.0);
        QVERIFY(std::abs(kappaF - kappa2) > 0.5 * kappa2);
        QVERIFY(lambda.imag().cwiseAbs().maxCoeff() > 0.1); // complex eigenvalues: no real "ratio"
        QVERIFY(std::abs(eig_ratio * eig_ratio - kappa2) > 0.01 * kappa2);
        QVERIFY(std::abs(std::sqrt(gram[5] / gram[0]) - kappa2) < 1e-12 * kappa2);
        QVERIFY(std::abs(*e.conditionNumber2() - kappa2) < 1e-10 * kappa2);
        QVERIFY(std::abs(*e.conditionNumberFrobenius() - kappaF) < 1e-10 * kappaF);
    }
}

QTEST_APPLESS_MAIN(TestStudy)
#include "test_study.moc"
