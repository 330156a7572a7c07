//! The equation of motion and the modes (stewart/dynamics): M, C and G checked against energy (conservation
//! over many periods, vᵀ C v = ½ vᵀ Ṁ v with Ṁ by finite differences, G = ∂V/∂δ), the closed form of the
//! symmetric design's vertical mode, and free motion at the linearised frequencies.

#include "stewart/dynamics/modes.h"
#include "stewart/io/design_file.h"
#include "stewart/test/random_designs.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <QtTest/QtTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace stewart;
using namespace stewart::dynamics;

namespace {

//! The tabletop design at a rotated, off-centre pose with an offset centre of mass, a full inertia matrix
//! (products of inertia about P's axes, read through the design file's 3×3 form) and both strut bodies.
Design heavyStrutDesign() {
    Design d = tabletopDesign();
    d.payload.mass = 4.0;
    d.payload.center_of_mass = Vector3(0.012, -0.02, 0.03);
    d.struts.lower = {.mass = 0.3, .center_of_mass = 0.08, .inertia = 2e-3};
    d.struts.upper = {.mass = 0.2, .center_of_mass = 0.05, .inertia = 1e-3};
    d.struts.damping = 0.0;
    nlohmann::ordered_json file = designToJson(DesignFile{d, {}});
    file["payload"]["inertia"] = {{0.03, 0.004, -0.003}, {0.004, 0.04, 0.005}, {-0.003, 0.005, 0.035}};
    const auto read = parseDesign(file.dump(), "<heavy strut design>");
    if (!read.ok())
        qFatal("%s", formatProblem(read.problems.front()).c_str());
    return read.value->design;
}

const Pose kRotatedPose{0.01, -0.008, 0.265, 0.03, -0.02, 0.05};

//! Classical RK4 on (t, R, v) with ṫ = v_t, Ṙ = [ω]× R (R as nine numbers, re-orthonormalised after each
//! step) and actuator forces held at `f` (the holding forces keep the start pose static).
struct FreeMotion {
    const Design& design;
    Vector6 f = Vector6::Zero();
    Vector6 home = homeLegLengths(design);
    EquationOfMotion eom;

    static Matrix3 skew(const Vector3& a) {
        Matrix3 s;
        s << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        return s;
    }
    Vector6 accel(const BodyPose& x, const Vector6& v) {
        evaluateEquationOfMotion(design, x, v, eom);
        const Vector6 u = legForces(design.struts, f, eom.legs.lengths, home, eom.leg_speeds);
        return acceleration(eom, u, Vector6::Zero());
    }
    void step(BodyPose& x, Vector6& v, double h) {
        auto at = [&](const Vector3& dt, const Matrix3& dR) {
            return BodyPose{x.rotation + dR, x.translation + dt};
        };
        const Vector6 a1 = accel(x, v);
        const Vector3 t1 = v.head<3>();
        const Matrix3 R1 = skew(v.tail<3>()) * x.rotation;
        const Vector6 v2 = v + 0.5 * h * a1;
        const BodyPose x2 = at(0.5 * h * t1, 0.5 * h * R1);
        const Vector6 a2 = accel(x2, v2);
        const Vector3 t2 = v2.head<3>();
        const Matrix3 R2 = skew(v2.tail<3>()) * x2.rotation;
        const Vector6 v3 = v + 0.5 * h * a2;
        const BodyPose x3 = at(0.5 * h * t2, 0.5 * h * R2);
        const Vector6 a3 = accel(x3, v3);
        const Vector3 t3 = v3.head<3>();
        const Matrix3 R3 = skew(v3.tail<3>()) * x3.rotation;
        const Vector6 v4 = v + h * a3;
        const BodyPose x4 = at(h * t3, h * R3);
        const Vector6 a4 = accel(x4, v4);
        const Vector3 t4 = v4.head<3>();
        const Matrix3 R4 = skew(v4.tail<3>()) * x4.rotation;
        x = at(h / 6 * (t1 + 2 * t2 + 2 * t3 + t4), h / 6 * (R1 + 2 * R2 + 2 * R3 + R4));
        const Eigen::JacobiSVD<Matrix3> svd(x.rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
        x.rotation = svd.matrixU() * svd.matrixV().transpose();
        v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    }
    double energy(const BodyPose& x, const Vector6& v) {
        evaluateEquationOfMotion(design, x, v, eom);
        return kineticEnergy(eom, v) + potentialEnergy(design, x, eom, home);
    }
};

} // namespace

class TestDynamics : public QObject {
    Q_OBJECT

private slots:
    void massMatrixIsSymmetricPositiveDefinite();
    void coriolisMatchesTheDerivativeOfTheMassMatrix();
    void gravityIsTheGradientOfThePotential();
    void strutBodiesAddTheirKineticEnergy();
    void energyIsConservedInFreeMotion();
    void verticalModeMatchesItsClosedForm();
    void freeMotionOscillatesAtTheLinearisedFrequency();
    void stiffnessIsTheStrutStiffnessWithoutPreload();
    void massMatrixMatchesTheRigidBodyFormula();
    void cubicConfigurationStiffnessMatchesStewartSimscape();
    void modesUseTheFullInertiaMatrix();
    void naturalFrequenciesMatchStewartSimscape();
};

void TestDynamics::massMatrixIsSymmetricPositiveDefinite() {
    std::mt19937_64 rng(11);
    for (int trial = 0; trial < 20; ++trial) {
        Design d = heavyStrutDesign();
        const Pose q = test::randomPose(rng, d);
        EquationOfMotion eom;
        evaluateEquationOfMotion(d, BodyPose::fromPose(q), Vector6::Zero(), eom);
        QVERIFY((eom.mass_matrix - eom.mass_matrix.transpose()).norm() <= 1e-14 * eom.mass_matrix.norm());
        QVERIFY(eom.mass_matrix.llt().info() == Eigen::Success);
    }
}

void TestDynamics::coriolisMatchesTheDerivativeOfTheMassMatrix() {
    // dT/dt = vᵀ M v̇ + ½ vᵀ Ṁ v and the power of the inertia forces is vᵀ(M v̇ + C v), so vᵀ C v = ½ vᵀ Ṁ v
    // for every v (Ṁ − 2C skew-symmetric along v). Ṁ by central differences of M along the motion.
    std::mt19937_64 rng(5);
    std::normal_distribution<double> normal;
    const Design d = heavyStrutDesign();
    for (int trial = 0; trial < 20; ++trial) {
        const BodyPose x = BodyPose::fromPose(test::randomPose(rng, d));
        Vector6 v;
        for (int k = 0; k < 6; ++k)
            v[k] = normal(rng) * (k < 3 ? 0.05 : 0.5);
        EquationOfMotion eom, plus, minus;
        evaluateEquationOfMotion(d, x, v, eom);
        const double h = 1e-6;
        evaluateEquationOfMotion(d, perturbed(x, h * v), v, plus);
        evaluateEquationOfMotion(d, perturbed(x, -h * v), v, minus);
        const Matrix6 Mdot = (plus.mass_matrix - minus.mass_matrix) / (2 * h);
        const double lhs = v.dot(eom.bias), rhs = 0.5 * v.dot(Mdot * v);
        QVERIFY2(std::abs(lhs - rhs) <= 1e-7 * std::max(1.0, std::abs(rhs)),
                 qPrintable(QString("vᵀCv = %1, ½vᵀṀv = %2").arg(lhs, 0, 'g', 12).arg(rhs, 0, 'g', 12)));
    }
}

void TestDynamics::gravityIsTheGradientOfThePotential() {
    // G = ∂V_gravity/∂δ, strut bodies included (springs off so V is gravity only).
    Design d = heavyStrutDesign();
    d.struts.stiffness = 1e-30;
    d.environment.gravity = Vector3(1.5, -2.0, -9.81);
    const BodyPose x = BodyPose::fromPose(kRotatedPose);
    const Vector6 home = homeLegLengths(d);
    EquationOfMotion eom;
    evaluateEquationOfMotion(d, x, Vector6::Zero(), eom);
    const Vector6 G = eom.gravity;
    for (int k = 0; k < 6; ++k) {
        Vector6 delta = Vector6::Zero();
        delta[k] = 1e-6;
        EquationOfMotion e;
        const BodyPose xp = perturbed(x, delta), xm = perturbed(x, -delta);
        evaluateEquationOfMotion(d, xp, Vector6::Zero(), e);
        const double vp = potentialEnergy(d, xp, e, home);
        evaluateEquationOfMotion(d, xm, Vector6::Zero(), e);
        const double vm = potentialEnergy(d, xm, e, home);
        QVERIFY2(std::abs((vp - vm) / 2e-6 - G[k]) <= 1e-7 * G.norm(),
                 qPrintable(QString("G[%1] = %2, dV = %3").arg(k).arg(G[k]).arg((vp - vm) / 2e-6)));
    }
}

void TestDynamics::strutBodiesAddTheirKineticEnergy() {
    // Each strut body's kinetic energy from its own velocity (the lower body rotating about b_i, the upper
    // sliding with the platform joint) equals the strut part of ½ vᵀ M v.
    const Design d = heavyStrutDesign();
    Design bare = d;
    bare.struts.lower = {};
    bare.struts.upper = {};
    const BodyPose x = BodyPose::fromPose(kRotatedPose);
    const Vector6 v = (Vector6() << 0.03, -0.02, 0.05, 0.4, -0.3, 0.6).finished();
    EquationOfMotion with, without;
    evaluateEquationOfMotion(d, x, v, with);
    evaluateEquationOfMotion(bare, x, v, without);
    double expected = 0.0;
    const Struts& s = d.struts;
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 n = with.legs.unit_vectors.col(i);
        const double l = with.legs.lengths[i];
        const Vector3 pdot = v.head<3>() + v.tail<3>().cross(with.legs.rotated_platform_joints.col(i));
        const Vector3 omega = n.cross(pdot) / l; // the strut's angular velocity (no spin about n)
        const Vector3 v_lower = s.lower.center_of_mass * omega.cross(n);
        const Vector3 v_upper = pdot - s.upper.center_of_mass * omega.cross(n);
        expected += 0.5 * s.lower.mass * v_lower.squaredNorm() + 0.5 * s.upper.mass * v_upper.squaredNorm() +
                    0.5 * (s.lower.inertia + s.upper.inertia) * omega.squaredNorm();
    }
    const double got = kineticEnergy(with, v) - kineticEnergy(without, v);
    QVERIFY2(std::abs(got - expected) <= 1e-13 * expected, qPrintable(QString::number(got - expected)));
}

void TestDynamics::energyIsConservedInFreeMotion() {
    // No control, no damping, no gravity: kinetic + strut energy is constant over 30 periods of the lowest
    // mode, from a displaced rotated off-centre pose (offset centre of mass, unequal inertia, strut bodies).
    Design d = heavyStrutDesign();
    d.environment.gravity = Vector3::Zero();
    d.struts.stiffness = 2e6;
    FreeMotion motion{d, Vector6::Zero(), homeLegLengths(d), {}};
    const Modes modes = naturalModes(linearise(d, kRotatedPose));
    const double period_min = 1.0 / modes.frequencies[5], period_max = 1.0 / modes.frequencies[0];
    BodyPose x = BodyPose::fromPose(kRotatedPose);
    Vector6 v = (Vector6() << 1e-3, -2e-3, 1.5e-3, 0.02, 0.01, -0.03).finished();
    const double e0 = motion.energy(x, v);
    const double h = period_min / 200;
    double worst = 0.0;
    for (double t = 0; t < 30 * period_max; t += h) {
        motion.step(x, v, h);
        worst = std::max(worst, std::abs(motion.energy(x, v) - e0));
    }
    qInfo("energy %.6g J, largest drift %.3g J (%.3g relative) over 30 periods", e0, worst, worst / e0);
    QVERIFY(worst <= 1e-6 * e0);
}

void TestDynamics::verticalModeMatchesItsClosedForm() {
    // Symmetric design at home, centre of mass at P's origin, massless struts, no gravity: vertical
    // translation is a mode by symmetry, K_zz = 6 k (h/ℓ)² (n_z = h/ℓ for every leg) and M_zz = m, so
    // f_z = √(6 k h² / (m ℓ²)) / 2π.
    Design d = tabletopDesign();
    d.environment.gravity = Vector3::Zero();
    const LinearModel model = linearise(d, d.homePose());
    const double l = model.leg_lengths[0], h = d.home_height;
    const double expected =
        std::sqrt(6 * d.struts.stiffness * h * h / (d.payload.mass * l * l)) / (2 * std::numbers::pi);
    const Modes modes = naturalModes(model);
    int found = -1;
    for (int k = 0; k < 6; ++k)
        if (std::abs(modes.shapes(2, k)) > 0.999 && modes.shapes.col(k).norm() < 1.001)
            found = k;
    QVERIFY(found >= 0);
    qInfo("vertical mode %.6f Hz, closed form %.6f Hz", modes.frequencies[found], expected);
    QVERIFY(std::abs(modes.frequencies[found] - expected) <= 1e-9 * expected);
}

void TestDynamics::freeMotionOscillatesAtTheLinearisedFrequency() {
    // A small displacement along each of two modes (lowest and highest) of the heavy-strut design oscillates
    // at that mode's frequency: the period from zero crossings of the modal coordinate matches to 1e-4.
    Design d = heavyStrutDesign();
    d.environment.gravity = Vector3::Zero();
    const LinearModel model = linearise(d, kRotatedPose);
    const Modes modes = naturalModes(model);
    for (int k : {0, 5}) {
        FreeMotion motion{d, Vector6::Zero(), homeLegLengths(d), {}};
        motion.f = model.holding_forces;
        const BodyPose x0 = BodyPose::fromPose(kRotatedPose);
        BodyPose x = perturbed(x0, 1e-7 * modes.shapes.col(k));
        Vector6 v = Vector6::Zero();
        const double T = 1.0 / modes.frequencies[k], h = T / 400;
        // Modal coordinate: projection of the displacement on the mode through M.
        const Vector6 w = model.mass_matrix * modes.shapes.col(k);
        auto coordinate = [&](const BodyPose& p) {
            const Eigen::AngleAxisd rot(p.rotation * x0.rotation.transpose());
            Vector6 delta;
            delta << p.translation - x0.translation, rot.angle() * rot.axis();
            return w.dot(delta);
        };
        std::vector<double> crossings;
        double prev = coordinate(x), t = 0;
        while (crossings.size() < 21) {
            motion.step(x, v, h);
            t += h;
            const double now = coordinate(x);
            if ((prev > 0) != (now > 0))
                crossings.push_back(t - h * now / (now - prev));
            prev = now;
        }
        const double period =
            2 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
        qInfo("mode %d: %.6f Hz linearised, %.6f Hz from zero crossings", k + 1, modes.frequencies[k],
              1 / period);
        QVERIFY(std::abs(period * modes.frequencies[k] - 1) <= 1e-4);
    }
}

void TestDynamics::stiffnessIsTheStrutStiffnessWithoutPreload() {
    // Without gravity the home pose needs no preload: K = Jᵀ diag(k) J exactly (K_g vanishes), and with
    // gravity K_g is the load's geometric stiffness, small against the struts' but not zero.
    Design d = tabletopDesign();
    d.environment.gravity = Vector3::Zero();
    LinearModel m = linearise(d, d.homePose());
    QVERIFY(m.holding_forces.norm() < 1e-9);
    QVERIFY(m.geometric_stiffness.norm() <= 1e-6 * m.strut_stiffness.norm());
    d = tabletopDesign();
    m = linearise(d, d.homePose());
    QVERIFY(m.holding_forces.norm() > 1.0);
    QVERIFY(m.geometric_stiffness.norm() > 1e-9 * m.strut_stiffness.norm());
    QVERIFY(m.geometric_stiffness.norm() < 1e-3 * m.strut_stiffness.norm());
    // The holding forces hold: Jᵀ u − G = 0.
    EquationOfMotion eom;
    evaluateEquationOfMotion(d, BodyPose::fromPose(d.homePose()), Vector6::Zero(), eom);
    const Vector6 u =
        legForces(d.struts, m.holding_forces, eom.legs.lengths, homeLegLengths(d), Vector6::Zero());
    QVERIFY((eom.jacobian.transpose() * u - eom.gravity).norm() < 1e-9);
}

void TestDynamics::massMatrixMatchesTheRigidBodyFormula() {
    // Without strut bodies, ½ vᵀ M v is the rigid body's ½ m |v_c|² + ½ ωᵀ R I_c Rᵀ ω with v_c = ṫ + ω × c.
    Design d = heavyStrutDesign();
    d.struts.lower = {};
    d.struts.upper = {};
    const BodyPose x = BodyPose::fromPose(kRotatedPose);
    const Vector6 v = (Vector6() << 0.03, -0.02, 0.05, 0.4, -0.3, 0.6).finished();
    EquationOfMotion eom;
    evaluateEquationOfMotion(d, x, v, eom);
    const Vector3 c = x.rotation * d.payload.center_of_mass;
    const Vector3 vc = v.head<3>() + v.tail<3>().cross(c);
    QVERIFY(d.payload.inertia(0, 1) == 0.004 && d.payload.inertia(2, 1) == 0.005); // the file's matrix
    const Matrix3 I = x.rotation * d.payload.inertia * x.rotation.transpose();
    const double expected = 0.5 * d.payload.mass * vc.squaredNorm() + 0.5 * v.tail<3>().dot(I * v.tail<3>());
    QVERIFY(std::abs(kineticEnergy(eom, v) - expected) <= 1e-14 * expected);
    QVERIFY(std::abs(x.pose().rx - kRotatedPose.rx) < 1e-15 &&
            std::abs(x.pose().rz - kRotatedPose.rz) < 1e-15);
}

namespace {

//! The cubic configuration of tdehaeze/stewart-simscape (src/generateCubicConfiguration.m, Geng 1994): struts
//! along the edges of a cube of side Hc√3 standing on a vertex, joints where the edges cross the planes at
//! FHa above the base and MHb below the top (here both 0), total height H, cube centre at FOc; P's origin at
//! `p_height` (the frame {B} where that tool computes J). Rebuilt here from the description, in our frames.
Design cubicDesign(double H, double Hc, double FOc, double p_height) {
    const Vector3 sx = Vector3(2, -1, -1).normalized(), sy = Vector3(0, 1, -1).normalized(),
                  sz = Vector3(1, 1, 1).normalized();
    Matrix3 R;
    R << sx, sy, sz;
    const double L = Hc * std::sqrt(3.0);
    Eigen::Matrix<double, 3, 6> vertices;
    vertices << 0, L, L, L, 0, 0, //
        0, 0, 0, L, L, L,         //
        L, L, 0, 0, 0, L;
    Eigen::Matrix<double, 3, 6> C = R.transpose() * vertices;
    C.row(2).array() -= 1.5 * Hc;
    const int bottom[6] = {0, 2, 2, 4, 4, 0}, top[6] = {1, 1, 3, 3, 5, 5};
    Design d;
    d.kind = GeometryKind::General;
    for (int i = 0; i < 6; ++i) {
        const Vector3 f = C.col(bottom[i]), m = C.col(top[i]);
        const Vector3 s = (m - f).normalized();
        const Vector3 base = f + Vector3(0, 0, FOc) + (0.0 - (FOc - Hc / 2)) / s.z() * s;
        const Vector3 topj = f + Vector3(0, 0, FOc - H) + (H - 0.0 - (FOc - Hc / 2)) / s.z() * s;
        d.base_joints.col(i) = base;
        d.platform_joints.col(i) = topj + Vector3(0, 0, H - p_height); // from {M} at H to P at p_height
    }
    d.home_height = p_height;
    d.struts.stiffness = 1.0;
    d.struts.damping = 0.0;
    d.environment.gravity.setZero();
    return d;
}

//! v to `digits` significant digits, as MATLAB's %.2g prints it (0 stays 0).
double significant(double v, int digits) {
    if (v == 0)
        return 0;
    const double scale = std::pow(10.0, digits - 1 - std::floor(std::log10(std::abs(v))));
    return std::round(v * scale) / scale;
}

} // namespace

void TestDynamics::cubicConfigurationStiffnessMatchesStewartSimscape() {
    // Published: tdehaeze/stewart-simscape, org/cubic-configuration.org, "Stiffness Matrix for the Cubic
    // configuration", tables tab:cubic_conf_centered_J_center and tab:cubic_conf_centered_J_not_center
    // (k = 1 N/m per strut, printed with %.2g). H = 100 mm, Hc = 100 mm, cube centre at 50 mm:
    //  - J at the cube centre (50 mm): K = diag(2, 2, 2, 0.015, 0.015, 0.06);
    //  - J at 120 mm: the same translations, K(x, ry) = −0.14, K(y, rx) = 0.14, K(rx, rx) = K(ry, ry) =
    //  0.025.
    // Entries they print as ~1e-16 are round-off: ours must be below 1e-12.
    struct Case {
        double p_height;
        Matrix6 published;
    };
    Matrix6 centred = Matrix6::Zero(), above = Matrix6::Zero();
    centred.diagonal() << 2, 2, 2, 0.015, 0.015, 0.06;
    above.diagonal() << 2, 2, 2, 0.025, 0.025, 0.06;
    above(0, 4) = above(4, 0) = -0.14;
    above(1, 3) = above(3, 1) = 0.14;
    for (const Case& c : {Case{0.05, centred}, Case{0.12, above}}) {
        const Design d = cubicDesign(0.1, 0.1, 0.05, c.p_height);
        const dynamics::LinearModel m = linearise(d, d.homePose());
        for (int r = 0; r < 6; ++r)
            for (int k = 0; k < 6; ++k) {
                const double ours = m.stiffness_matrix(r, k), theirs = c.published(r, k);
                if (theirs == 0)
                    QVERIFY2(std::abs(ours) < 1e-9,
                             qPrintable(QString("K(%1,%2) = %3").arg(r).arg(k).arg(ours)));
                else
                    QVERIFY2(significant(ours, 2) == theirs,
                             qPrintable(
                                 QString("K(%1,%2) = %3, published %4").arg(r).arg(k).arg(ours).arg(theirs)));
            }
        qInfo("J at %.0f mm: K_xx %.6g, K_rxrx %.6g, K_rzrz %.6g, K_x,ry %.6g", c.p_height * 1e3,
              m.stiffness_matrix(0, 0), m.stiffness_matrix(3, 3), m.stiffness_matrix(5, 5),
              m.stiffness_matrix(0, 4));
    }
}

void TestDynamics::modesUseTheFullInertiaMatrix() {
    // The symmetric design is invariant under a turn of 120° about z, so a payload whose inertia matrix is
    // turned by it, Q I Qᵀ, has the same natural frequencies; the products of inertia matter: dropping them
    // changes the frequencies.
    Design d = tabletopDesign();
    d.environment.gravity = Vector3::Zero();
    Matrix3 inertia;
    inertia << 0.03, 0.006, -0.004, 0.006, 0.02, 0.005, -0.004, 0.005, 0.035;
    d.payload.inertia = inertia;
    QVERIFY(validate(d).empty());
    const Matrix3 q = Eigen::AngleAxisd(2 * std::numbers::pi / 3, Vector3::UnitZ()).toRotationMatrix();
    Design turned = d;
    turned.payload.inertia = q * inertia * q.transpose();
    turned.payload.inertia.triangularView<Eigen::StrictlyLower>() =
        turned.payload.inertia.transpose().triangularView<Eigen::StrictlyLower>();
    Design principal = d;
    principal.payload.inertia = Matrix3(inertia.diagonal().asDiagonal());
    const Vector6 f = naturalModes(linearise(d, d.homePose())).frequencies;
    const Vector6 f_turned = naturalModes(linearise(turned, turned.homePose())).frequencies;
    const Vector6 f_principal = naturalModes(linearise(principal, principal.homePose())).frequencies;
    qInfo("frequencies %.6f %.6f %.6f %.6f %.6f %.6f Hz; turned: largest difference %.3g Hz; products "
          "dropped: %.3g Hz",
          f[0], f[1], f[2], f[3], f[4], f[5], (f - f_turned).cwiseAbs().maxCoeff(),
          (f - f_principal).cwiseAbs().maxCoeff());
    QVERIFY((f - f_turned).cwiseAbs().maxCoeff() <= 1e-9 * f.maxCoeff());
    QVERIFY((f - f_principal).cwiseAbs().maxCoeff() > 1.0);
}

void TestDynamics::naturalFrequenciesMatchStewartSimscape() {
    // Published: tdehaeze/stewart-simscape (commit 32330b92), org/identification.org, "Modal Analysis of the
    // Stewart Platform", the table after "[V,D] = eig(Gt.A)" (also docs/identification.html): the Simscape
    // model linearised at rest, resonance frequencies 780.6, 780.6, 903.9, 1061.4, 1061.4, 1269.6 Hz (%.1f).
    // Their design is the defaults of their src/ functions, called as that section does:
    //  - generateGeneralConfiguration: base joints at radius 115 mm, angles -10, 10, 110, 130, 230, 250°,
    //    15 mm above {F}; platform joints at radius 90 mm, angles -50, 50, 70, 170, 190, -70°, 15 mm below
    //    {M}; initializeFramesPositions: {M} 90 mm above {F} (our B = {F}, P = {M}, home height 90 mm);
    //  - initializeStrutDynamics: k = 20e6 N/m, c = 20 N·s/m per strut;
    //  - initializeJointDynamics 'universal_p' / 'spherical_p': perfect joints (no joint stiffness);
    //  - initializeCylindricalPlatforms: mobile plate 1 kg, radius 100 mm, height 10 mm, I =
    //  diag(m(3r²+h²)/12,
    //    m(3r²+h²)/12, m r²/2); its centre of mass half its height below {M} (the plate hangs under {M}; the
    //    model's geometry is in the .slx, not printed: this is the one reading that is not in their text);
    //  - initializeCylindricalStruts: two cylinders per strut, 0.1 kg, 50 mm long, radius 5 mm, each centred
    //    25 mm from its joint along the strut, inertia m(3r² + h²)/12 perpendicular to it.
    // No payload, gravity on. They publish no table for massless struts; ours is printed for comparison.
    constexpr double deg = std::numbers::pi / 180;
    const std::array<double, 6> base_angles{-10, 10, 110, 130, 230, 250},
        platform_angles{-50, 50, 70, 170, 190, -70};
    Joints base, platform;
    for (int i = 0; i < 6; ++i) {
        base.col(i) =
            Vector3(0.115 * std::cos(base_angles[i] * deg), 0.115 * std::sin(base_angles[i] * deg), 0.015);
        platform.col(i) = Vector3(0.09 * std::cos(platform_angles[i] * deg),
                                  0.09 * std::sin(platform_angles[i] * deg), -0.015);
    }
    Result<Design> made = makeGeneralDesign(base, platform, 0.09, 0.1);
    QVERIFY(made.ok());
    Design d = *made.value;
    d.limits.leg_length_min = 0.01;
    d.limits.leg_length_max = 1.0;
    d.payload.mass = 1.0;
    const double plate_tilt = 1.0 / 12 * (3 * 0.1 * 0.1 + 0.01 * 0.01);
    d.payload.inertia = Vector3(plate_tilt, plate_tilt, 0.5 * 0.1 * 0.1).asDiagonal();
    d.payload.center_of_mass = Vector3(0, 0, -0.005);
    d.struts.stiffness = 20e6;
    d.struts.damping = 20.0;
    const Vector6 massless = naturalModes(linearise(d, d.homePose())).frequencies;
    const double strut_inertia = 1.0 / 12 * 0.1 * (3 * 0.005 * 0.005 + 0.05 * 0.05);
    d.struts.lower = {.mass = 0.1, .center_of_mass = 0.025, .inertia = strut_inertia};
    d.struts.upper = {.mass = 0.1, .center_of_mass = 0.025, .inertia = strut_inertia};
    QVERIFY(validate(d).empty());
    const Vector6 f = naturalModes(linearise(d, d.homePose())).frequencies;
    qInfo("with strut inertia %.3f %.3f %.3f %.3f %.3f %.3f Hz; massless struts %.3f %.3f %.3f %.3f %.3f "
          "%.3f Hz",
          f[0], f[1], f[2], f[3], f[4], f[5], massless[0], massless[1], massless[2], massless[3], massless[4],
          massless[5]);
    const Vector6 published = (Vector6() << 780.6, 780.6, 903.9, 1061.4, 1061.4, 1269.6).finished();
    for (int k = 0; k < 6; ++k) // their %.1f: within 0.1 Hz (rounding of theirs plus ours' last digit)
        QVERIFY2(
            std::abs(f[k] - published[k]) <= 0.1 + 1e-9,
            qPrintable(QString("mode %1: %2 Hz, published %3 Hz").arg(k + 1).arg(f[k]).arg(published[k])));
    // The strut bodies matter: without them every mode is well above the published ones.
    for (int k = 0; k < 6; ++k)
        QVERIFY(massless[k] > published[k] + 100.0);
}

QTEST_APPLESS_MAIN(TestDynamics)
#include "test_dynamics.moc"
