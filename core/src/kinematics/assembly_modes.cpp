#include "stewart/kinematics/assembly_modes.h"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <random>

namespace stewart {

namespace {

using Complex = std::complex<double>;
using VectorC8 = Eigen::Matrix<Complex, 8, 1>;
using MatrixC8 = Eigen::Matrix<Complex, 8, 8>;
using VectorC3 = Eigen::Matrix<Complex, 3, 1>;

// ---------------------------------------------------------------------------------------------------------
// Study's kinematic image over C: quaternion algebra with the bilinear (not Hermitian) norm, so that every
// identity used for the leg quadric (N(pq) = N(p) N(q), p p̄ = N(p)) holds as a polynomial identity.
// ---------------------------------------------------------------------------------------------------------

struct Quaternion {
    Complex w, x, y, z;
};

Quaternion operator*(const Quaternion& p, const Quaternion& q) {
    return {p.w * q.w - p.x * q.x - p.y * q.y - p.z * q.z, p.w * q.x + p.x * q.w + p.y * q.z - p.z * q.y,
            p.w * q.y - p.x * q.z + p.y * q.w + p.z * q.x, p.w * q.z + p.x * q.y - p.y * q.x + p.z * q.w};
}

Quaternion conjugate(const Quaternion& q) {
    return {q.w, -q.x, -q.y, -q.z};
}

Complex dot(const Quaternion& p, const Quaternion& q) {
    return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
}

template <class A, class B> Complex bilinear(const A& u, const B& v) {
    return (u.array() * v.array()).sum();
}

Complex dot3(const VectorC3& u, const VectorC3& v) {
    return u.x() * v.x() + u.y() * v.y() + u.z() * v.z();
}

//! Parameters of one instance: joints a_i (platform, in P), b_i (base, in B) and d_i = ℓ_i², all scaled
//! by the problem's length scale [unitless].
struct Parameters {
    std::array<VectorC3, kLegCount> a, b;
    std::array<Complex, kLegCount> d;
};

Parameters interpolate(const Parameters& p, const Parameters& q, double u) {
    Parameters r;
    for (int i = 0; i < kLegCount; ++i) {
        r.a[i] = (1.0 - u) * p.a[i] + u * q.a[i];
        r.b[i] = (1.0 - u) * p.b[i] + u * q.b[i];
        r.d[i] = (1.0 - u) * p.d[i] + u * q.d[i];
    }
    return r;
}

//! f_i(x) of the header (the leg quadric times e·e).
Complex legPolynomial(const VectorC3& a, const VectorC3& b, Complex d, const VectorC8& x) {
    const Quaternion e{x[0], x[1], x[2], x[3]};
    const Quaternion g{x[4], x[5], x[6], x[7]};
    const Quaternion A{0.0, a.x(), a.y(), a.z()};
    const Quaternion eA = e * A;
    const Complex re = (eA * conjugate(g)).w;
    const Quaternion m = eA * conjugate(e);
    const Quaternion n = g * conjugate(e);
    const Complex mb = m.x * b.x() + m.y * b.y() + m.z * b.z();
    const Complex nb = n.x * b.x() + n.y * b.y() + n.z * b.z();
    const Complex c = dot3(a, a) + dot3(b, b) - d;
    return c * dot(e, e) + 4.0 * dot(g, g) + 4.0 * re - 2.0 * mb - 4.0 * nb;
}

//! The symmetric matrix Q with f_i(x) = xᵀ Q x, by polarisation.
MatrixC8 legQuadric(const VectorC3& a, const VectorC3& b, Complex d) {
    MatrixC8 Q;
    std::array<Complex, 8> diagonal;
    for (int j = 0; j < 8; ++j) {
        diagonal[j] = legPolynomial(a, b, d, VectorC8::Unit(j));
        Q(j, j) = diagonal[j];
    }
    for (int j = 0; j < 8; ++j)
        for (int k = j + 1; k < 8; ++k) {
            const Complex v = 0.5 * (legPolynomial(a, b, d, VectorC8::Unit(j) + VectorC8::Unit(k)) -
                                     diagonal[j] - diagonal[k]);
            Q(j, k) = v;
            Q(k, j) = v;
        }
    return Q;
}

//! The homotopy along one straight segment of parameters: p(s) = s p_from + (1 − s) p_to, s = 1 → 0. Each leg
//! quadric has the blocks Q = [A B; Bᵀ 4I] in (e, g): the g–g block is 4 I for every instance, B (from
//! 4 Re(e a ḡ) − 4 (g ē)·b) is linear in the parameters and so in s, and A (from the e·e and (e a ē)·b
//! terms) is quadratic in s. So A(s) = A0 + s A1 + s² A2 and B(s) = B0 + s B1, found from Q at s = 0, ½, 1.
using MatrixC4 = Eigen::Matrix<Complex, 4, 4>;
using VectorC4 = Eigen::Matrix<Complex, 4, 1>;

struct Segment {
    std::array<MatrixC4, kLegCount> a0, a1, a2, b0, b1;
    VectorC8 patch;
};

Segment makeSegment(const Parameters& from, const Parameters& to, const VectorC8& patch) {
    Segment seg;
    seg.patch = patch;
    const Parameters mid = interpolate(to, from, 0.5);
    for (int i = 0; i < kLegCount; ++i) {
        const MatrixC8 Q_to = legQuadric(to.a[i], to.b[i], to.d[i]);
        const MatrixC8 Q_mid = legQuadric(mid.a[i], mid.b[i], mid.d[i]);
        const MatrixC8 Q_from = legQuadric(from.a[i], from.b[i], from.d[i]);
        const MatrixC8 q1 = 4.0 * Q_mid - 3.0 * Q_to - Q_from;
        const MatrixC8 q2 = 2.0 * Q_to + 2.0 * Q_from - 4.0 * Q_mid; // its B block is 0 up to rounding
        seg.a0[i] = Q_to.topLeftCorner<4, 4>();
        seg.a1[i] = q1.topLeftCorner<4, 4>();
        seg.a2[i] = q2.topLeftCorner<4, 4>();
        seg.b0[i] = Q_to.topRightCorner<4, 4>();
        seg.b1[i] = q1.topRightCorner<4, 4>();
    }
    return seg;
}

//! H(x, s) (six legs, Study's quadric, the patch), ∂H/∂x and ∂H/∂s. Products with lazyProduct: coefficient
//! loops at compile-time size (Eigen's default complex product goes through its run-time GEMV kernel).
void evaluate(const Segment& seg, const VectorC8& x, double s, VectorC8& H, MatrixC8& Hx, VectorC8& Hs) {
    const VectorC4 e = x.head<4>(), g = x.tail<4>();
    for (int i = 0; i < kLegCount; ++i) {
        const VectorC4 u1 = seg.a1[i].lazyProduct(e);
        const VectorC4 u2 = seg.a2[i].lazyProduct(e);
        const VectorC4 b1g = seg.b1[i].lazyProduct(g);
        const VectorC4 Qx_e =
            seg.a0[i].lazyProduct(e) + s * u1 + (s * s) * u2 + seg.b0[i].lazyProduct(g) + s * b1g;
        const VectorC4 Qx_g =
            seg.b0[i].transpose().lazyProduct(e) + s * seg.b1[i].transpose().lazyProduct(e) + 4.0 * g;
        H[i] = bilinear(e, Qx_e) + bilinear(g, Qx_g);
        Hx.block<1, 4>(i, 0) = 2.0 * Qx_e.transpose();
        Hx.block<1, 4>(i, 4) = 2.0 * Qx_g.transpose();
        // xᵀ (Q1 + 2 s Q2) x = eᵀ (A1 + 2 s A2) e + 2 eᵀ B1 g.
        Hs[i] = bilinear(e, u1 + (2.0 * s) * u2) + 2.0 * bilinear(e, b1g);
    }
    H[6] = x[0] * x[4] + x[1] * x[5] + x[2] * x[6] + x[3] * x[7];
    Hx.row(6) << x[4], x[5], x[6], x[7], x[0], x[1], x[2], x[3];
    Hs[6] = 0.0;
    H[7] = bilinear(seg.patch, x) - 1.0;
    Hx.row(7) = seg.patch.transpose();
    Hs[7] = 0.0;
}

enum class PathEnd { Reached, AtInfinity, Failed };

//! LU with partial pivoting of an 8×8 complex matrix, pivots chosen by |z|² (no hypot) and one reciprocal
//! per pivot (no complex division per entry). Eigen's PartialPivLU spends most of its time in both.
class ComplexLu8 {
public:
    //! False when a pivot is zero or not finite.
    bool compute(const MatrixC8& A) {
        lu_ = A;
        for (int k = 0; k < 8; ++k) {
            int p = k;
            double best = std::norm(lu_(k, k));
            for (int i = k + 1; i < 8; ++i)
                if (const double v = std::norm(lu_(i, k)); v > best) {
                    best = v;
                    p = i;
                }
            if (!(best > 0.0) || !std::isfinite(best))
                return false;
            perm_[k] = p;
            if (p != k)
                lu_.row(k).swap(lu_.row(p));
            const Complex inverse = std::conj(lu_(k, k)) / best;
            for (int i = k + 1; i < 8; ++i) {
                const Complex factor = lu_(i, k) * inverse;
                lu_(i, k) = factor;
                for (int j = k + 1; j < 8; ++j)
                    lu_(i, j) -= factor * lu_(k, j);
            }
            inverse_pivot_[k] = inverse;
        }
        return true;
    }
    //! A⁻¹ b.
    VectorC8 solve(VectorC8 b) const {
        // The rows of L were swapped with the rows of U: permute b completely first.
        for (int k = 0; k < 8; ++k)
            if (perm_[k] != k)
                std::swap(b[k], b[perm_[k]]);
        for (int k = 0; k < 8; ++k)
            for (int i = k + 1; i < 8; ++i)
                b[i] -= lu_(i, k) * b[k];
        for (int k = 7; k >= 0; --k) {
            for (int j = k + 1; j < 8; ++j)
                b[k] -= lu_(k, j) * b[j];
            b[k] *= inverse_pivot_[k];
        }
        return b;
    }

private:
    MatrixC8 lu_;
    std::array<int, 8> perm_{};
    std::array<Complex, 8> inverse_pivot_{};
};

struct Tracker {
    VectorC8 H, Hs;
    MatrixC8 Hx;
    ComplexLu8 lu;

    double infinity_tolerance = 1e-8;
    //! Step-size control: the predictor error aimed at, and the largest accepted, relative to |x|.
    double target_predictor_error = 1e-4;
    double max_predictor_error = 1e-3;

    //! dx/ds = −H_x⁻¹ H_s.
    bool velocity(const Segment& seg, const VectorC8& x, double s, VectorC8& v) {
        evaluate(seg, x, s, H, Hx, Hs);
        if (!lu.compute(Hx))
            return false;
        v = -lu.solve(Hs);
        return v.allFinite();
    }

    //! Newton at fixed s; converged when the update is below `tolerance` relative to |x|.
    bool correct(const Segment& seg, VectorC8& x, double s, int iterations, double tolerance,
                 double* first_update = nullptr) {
        double previous = std::numeric_limits<double>::infinity();
        for (int k = 0; k < iterations; ++k) {
            evaluate(seg, x, s, H, Hx, Hs);
            if (!lu.compute(Hx))
                return false;
            const VectorC8 delta = lu.solve(H);
            if (!delta.allFinite())
                return false;
            x -= delta;
            const double size = delta.norm();
            if (k == 0 && first_update)
                *first_update = size / (1.0 + x.norm());
            if (size <= tolerance * (1.0 + x.norm()))
                return true;
            if (size > 0.5 * previous)
                return false;
            previous = size;
        }
        return false;
    }

    //! |e| / |x|: 0 at the exceptional set e = 0 of Study's quadric (translation at infinity).
    static double eRatio(const VectorC8& x) { return x.head<4>().norm() / x.norm(); }
    //! |e·e| / |e|²: 0 where the rotation's bilinear norm vanishes (R = e x ē / e·e at infinity); 1 at
    //! every real point, whatever the patch's complex scale.
    static double normRatio(const VectorC8& x) {
        return std::abs(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3]) / x.head<4>().squaredNorm();
    }
    //! The endpoint is no finite pose.
    bool atInfinity(const VectorC8& x, double tolerance) const {
        return eRatio(x) < tolerance || normRatio(x) < tolerance;
    }

    //! Follow x from s = 1 to s = 0.
    PathEnd track(const Segment& seg, VectorC8& x) {
        double s = 1.0;
        double h = 0.05;
        VectorC8 k1, k2, k3, k4;
        for (int step = 0; step < 4000 && s > 0.0; ++step) {
            const double hh = std::min(h, s);
            const double s_next = hh == s ? 0.0 : s - hh;
            bool ok = velocity(seg, x, s, k1) && velocity(seg, x - 0.5 * hh * k1, s - 0.5 * hh, k2) &&
                      velocity(seg, x - 0.5 * hh * k2, s - 0.5 * hh, k3) &&
                      velocity(seg, x - hh * k3, s_next, k4);
            VectorC8 y;
            double predictor_error = 1.0;
            if (ok) {
                y = x - (hh / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                ok = correct(seg, y, s_next, 3, 1e-9, &predictor_error);
                // The first Newton update measures the predictor's error, O(h⁵) for RK4.
                ok = ok && predictor_error <= max_predictor_error;
            }
            if (ok) {
                x = y;
                s = s_next;
                if (atInfinity(x, infinity_tolerance))
                    return PathEnd::AtInfinity;
                const double grow = std::clamp(
                    0.8 * std::pow(target_predictor_error / std::max(predictor_error, 1e-300), 0.2), 0.5,
                    2.0);
                h = std::min(grow * hh, 0.25);
            } else {
                h *= 0.5;
                // A path that stalls close to the exceptional set or to e·e = 0 is heading to infinity
                // (its endpoint is singular); anywhere else it failed.
                if (h < 1e-13)
                    return atInfinity(x, 1e-4) ? PathEnd::AtInfinity : PathEnd::Failed;
            }
        }
        if (s > 0.0)
            return atInfinity(x, 1e-4) ? PathEnd::AtInfinity : PathEnd::Failed;
        correct(seg, x, 0.0, 8, 1e-15);
        return PathEnd::Reached;
    }
};

Complex randomComplex(std::mt19937_64& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    const double re = n(rng);
    return {re, n(rng)};
}

VectorC3 randomVector3(std::mt19937_64& rng) {
    return VectorC3(randomComplex(rng), randomComplex(rng), randomComplex(rng));
}

Parameters randomParameters(std::mt19937_64& rng) {
    Parameters p;
    for (int i = 0; i < kLegCount; ++i) {
        p.a[i] = randomVector3(rng);
        p.b[i] = randomVector3(rng);
        p.d[i] = randomComplex(rng);
    }
    return p;
}

bool sameSolution(const VectorC8& x, const VectorC8& y, double tolerance) {
    return (x - y).norm() <= tolerance * (1.0 + x.norm());
}

//! The generic complex instance and its 40 solutions, found by monodromy from one constructed solution.
struct StartSystem {
    Parameters parameters;
    VectorC8 patch;
    std::vector<VectorC8> solutions;
};

StartSystem solveStartSystem() {
    std::mt19937_64 rng(0x5757u); // fixed seed: every run solves the same start system
    StartSystem start;
    for (int k = 0; k < 8; ++k)
        start.patch[k] = randomComplex(rng);
    start.parameters = randomParameters(rng);
    // One solution by construction: a random point of Study's quadric on the patch, lengths to fit it.
    VectorC8 x;
    for (int k = 0; k < 8; ++k)
        x[k] = randomComplex(rng);
    const Complex eg = x[0] * x[4] + x[1] * x[5] + x[2] * x[6] + x[3] * x[7];
    x.tail<4>() -= (eg / bilinear(x.head<4>(), x.head<4>())) * x.head<4>();
    x /= bilinear(start.patch, x);
    // f_i is affine in d_i with slope −e·e.
    const Complex ee = x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
    for (int i = 0; i < kLegCount; ++i) {
        Parameters& p = start.parameters;
        p.d[i] = legPolynomial(p.a[i], p.b[i], 0.0, x) / ee;
    }
    start.solutions.push_back(x);

    Tracker tracker;
    const Segment identity = makeSegment(start.parameters, start.parameters, start.patch);
    for (int loop = 0; loop < 200 && static_cast<int>(start.solutions.size()) < kGeneralAssemblyModeCount;
         ++loop) {
        const Parameters p1 = randomParameters(rng);
        const Parameters p2 = randomParameters(rng);
        const Segment legs[3] = {makeSegment(start.parameters, p1, start.patch),
                                 makeSegment(p1, p2, start.patch),
                                 makeSegment(p2, start.parameters, start.patch)};
        const std::size_t known = start.solutions.size();
        for (std::size_t k = 0; k < known; ++k) {
            VectorC8 y = start.solutions[k];
            bool ok = true;
            for (const Segment& seg : legs)
                if (tracker.track(seg, y) != PathEnd::Reached) {
                    ok = false;
                    break;
                }
            if (!ok || !tracker.correct(identity, y, 0.0, 8, 1e-14))
                continue;
            bool is_new = true;
            for (const VectorC8& z : start.solutions)
                if (sameSolution(y, z, 1e-6)) {
                    is_new = false;
                    break;
                }
            if (is_new)
                start.solutions.push_back(y);
        }
    }
    return start;
}

const StartSystem& startSystem() {
    static const StartSystem start = solveStartSystem();
    return start;
}

//! True when J' is singular at every one of a few unrelated poses: det J ≡ 0 (architecture singularity).
bool architectureSingular(const Design& design) {
    const double L = std::max(design.base_joints.colwise().norm().maxCoeff(), design.home_height);
    const Pose poses[3] = {design.homePose(),
                           Pose{0.11 * L, -0.07 * L, 0.9 * design.home_height, 0.31, -0.23, 0.47},
                           Pose{-0.05 * L, 0.13 * L, 1.2 * design.home_height, -0.17, 0.29, -0.61}};
    PoseEvaluation e;
    for (const Pose& p : poses) {
        evaluatePose(design, p, e, ConditionMetric::Frobenius);
        if (!e.singular)
            return false;
    }
    return true;
}

} // namespace

int assemblyModesStartSolutionCount() {
    return static_cast<int>(startSystem().solutions.size());
}

AssemblyModesResult assemblyModes(const Design& design, std::span<const double> lengths,
                                  const AssemblyModesOptions& options) {
    if (lengths.size() != static_cast<std::size_t>(kLegCount)) {
        AssemblyModesResult r;
        r.status = AssemblyModesStatus::WrongLengthCount;
        return r;
    }
    Vector6 l;
    for (int i = 0; i < kLegCount; ++i)
        l[i] = lengths[static_cast<std::size_t>(i)];
    return assemblyModes(design, l, options);
}

AssemblyModesResult assemblyModes(const Design& design, const Vector6& lengths,
                                  const AssemblyModesOptions& options) {
    AssemblyModesResult result;
    if (!lengths.allFinite()) {
        result.status = AssemblyModesStatus::NonFiniteInput;
        return result;
    }
    if ((lengths.array() <= 0.0).any()) {
        result.status = AssemblyModesStatus::NonPositiveLength;
        return result;
    }
    if (lengthsViolateTriangleInequality(design, lengths)) {
        result.status = AssemblyModesStatus::ImpossibleLengths;
        return result;
    }
    if (architectureSingular(design)) {
        result.status = AssemblyModesStatus::ArchitectureSingular;
        return result;
    }

    // Scale lengths to O(1) like the start system's random parameters.
    const double scale = std::max({lengths.maxCoeff(), design.base_joints.colwise().norm().maxCoeff(),
                                   design.platform_joints.colwise().norm().maxCoeff()});
    Parameters target;
    for (int i = 0; i < kLegCount; ++i) {
        target.a[i] = (design.platform_joints.col(i) / scale).cast<Complex>();
        target.b[i] = (design.base_joints.col(i) / scale).cast<Complex>();
        target.d[i] = (lengths[i] / scale) * (lengths[i] / scale);
    }
    const StartSystem& start = startSystem();
    const Segment segment = makeSegment(start.parameters, target, start.patch);
    result.path_count = static_cast<int>(start.solutions.size());

    // Track every path; when one fails or two end at the same point (a path jumped), track them all again
    // with a hundred times smaller predictor errors and keep that pass.
    std::vector<VectorC8> finite;
    auto trackAll = [&](double target_error, double max_error) {
        Tracker tracker;
        tracker.infinity_tolerance = options.infinity_tolerance * 1e-2;
        tracker.target_predictor_error = target_error;
        tracker.max_predictor_error = max_error;
        finite.clear();
        result.failed_path_count = result.at_infinity_count = result.duplicate_count = 0;
        for (const VectorC8& x0 : start.solutions) {
            VectorC8 x = x0;
            switch (tracker.track(segment, x)) {
            case PathEnd::Failed:
                ++result.failed_path_count;
                continue;
            case PathEnd::AtInfinity:
                ++result.at_infinity_count;
                continue;
            case PathEnd::Reached:
                break;
            }
            if (tracker.atInfinity(x, options.infinity_tolerance)) {
                ++result.at_infinity_count;
                continue;
            }
            bool duplicate = false;
            for (const VectorC8& y : finite)
                if (sameSolution(x, y, 1e-7)) {
                    duplicate = true;
                    break;
                }
            if (duplicate) {
                ++result.duplicate_count;
                continue;
            }
            finite.push_back(x);
        }
    };
    trackAll(1e-4, 1e-3);
    if (result.failed_path_count + result.duplicate_count > 0) {
        ++result.retracked_passes;
        trackAll(1e-6, 1e-5);
    }

    ForwardScratch scratch;
    ForwardOptions refine;
    refine.check_length_limits = false;
    refine.length_tolerance = options.length_tolerance;
    refine.max_iterations = 20;
    PoseEvaluation evaluation;
    for (const VectorC8& x : finite) {
        int k = 0;
        x.cwiseAbs().maxCoeff(&k);
        const VectorC8 u = x / x[k];
        if (u.imag().cwiseAbs().maxCoeff() > options.real_tolerance) {
            ++result.complex_count;
            continue;
        }
        const Eigen::Vector4d e = u.head<4>().real(), g = u.tail<4>().real();
        const Eigen::Quaterniond qe(e[0], e[1], e[2], e[3]), qg(g[0], g[1], g[2], g[3]);
        const Eigen::Quaterniond tg = qg * qe.conjugate();
        const Vector3 t = 2.0 * scale * tg.vec() / e.squaredNorm();
        const Matrix3 R = qe.normalized().toRotationMatrix();
        const ForwardResult fk = forwardKinematics(design, lengths, poseFromRotation(t, R), scratch, refine);
        const bool near = fk.converged() && (fk.pose.translation() - t).norm() <= 1e-6 * scale &&
                          (fk.pose.rotation() - R).norm() <= 1e-6;
        if (!near) {
            ++result.unrefined_count;
            continue;
        }
        bool duplicate = false;
        for (const AssemblyMode& m : result.solutions)
            if ((m.pose.translation() - fk.pose.translation()).norm() <= 1e-9 * scale &&
                (m.pose.rotation() - fk.pose.rotation()).norm() <= 1e-9) {
                duplicate = true;
                break;
            }
        if (duplicate) {
            ++result.duplicate_count;
            continue;
        }
        result.solutions.push_back(describeAssemblyMode(design, fk.pose, fk.residual, evaluation));
    }
    sortAssemblyModes(result.solutions, scale);
    result.status = result.failed_path_count == 0 && result.duplicate_count == 0 &&
                            result.unrefined_count == 0 && result.path_count == kGeneralAssemblyModeCount
                        ? AssemblyModesStatus::Complete
                        : AssemblyModesStatus::Incomplete;
    return result;
}

bool assemblyModeBefore(const AssemblyMode& a, const AssemblyMode& b, double length_scale) {
    if (a.det_jacobian_sign != b.det_jacobian_sign)
        return a.det_jacobian_sign > b.det_jacobian_sign;
    // Each coordinate on a grid of kAssemblyModeOrderResolution (translations times the length scale), so
    // that coordinates equal to rounding compare equal and the next key decides: a strict weak order.
    const double metres = kAssemblyModeOrderResolution * std::max(length_scale, 1e-300);
    const std::array<double, 6> steps{metres,
                                      metres,
                                      metres,
                                      kAssemblyModeOrderResolution,
                                      kAssemblyModeOrderResolution,
                                      kAssemblyModeOrderResolution};
    for (const int k : {2, 1, 0, 5, 4, 3}) { // z, y, x, rz, ry, rx
        const double step = steps[static_cast<std::size_t>(k)];
        const double ka = std::round(a.pose[k] / step), kb = std::round(b.pose[k] / step);
        if (ka != kb)
            return ka > kb;
    }
    return false;
}

void sortAssemblyModes(std::vector<AssemblyMode>& modes, double length_scale) {
    std::stable_sort(modes.begin(), modes.end(),
                     [length_scale](const AssemblyMode& a, const AssemblyMode& b) {
                         return assemblyModeBefore(a, b, length_scale);
                     });
}

AssemblyMode describeAssemblyMode(const Design& design, const Pose& pose, double residual,
                                  PoseEvaluation& evaluation) {
    AssemblyMode mode;
    mode.pose = pose;
    mode.residual = residual;
    evaluatePose(design, pose, evaluation, ConditionMetric::Both);
    mode.det_jacobian_sign = evaluation.singular ? 0 : (evaluation.det_weighted_jacobian > 0.0 ? 1 : -1);
    mode.condition_number_2 = evaluation.conditionNumber2();
    collectViolations(design, evaluation.legs, mode.violations);
    mode.reachable = mode.violations.empty();
    return mode;
}

} // namespace stewart
