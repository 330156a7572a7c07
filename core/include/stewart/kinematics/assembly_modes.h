#pragma once
//! Every assembly mode: all poses of a design with six given leg lengths, real and complex, by a
//! coefficient-parameter homotopy in Study's kinematic image. Tracking one mode: forward.h. Method, checks
//! and measurements: docs/forward-kinematics.md.
//!
//! Unknowns: Study parameters x = (e, g) ∈ P⁷, e = (e0, e1, e2, e3) and g = (g0, g1, g2, g3) quaternions
//! with R = the rotation of e (x ↦ e x ē / (e·e)) and t = 2 vec(g ē) / (e·e) [m] (so g = ½ (0, t) e).
//! Multiplied by e·e, the leg equation |R a_i + t − b_i|² = ℓ_i² becomes a quadric in x (Husty 1996):
//!     f_i = (|a_i|² + |b_i|² − ℓ_i²) e·e + 4 g·g + 4 Re(e a_i ḡ) − 2 (e a_i ē)·b_i − 4 (g ē)·b_i = 0,
//! with Study's quadric e·g = 0 and a random complex linear patch c·x = 1: eight equations in C⁸.
//! Every real pose is a real point of this system up to the patch's complex scale; the exceptional set
//! e = 0 (poses at infinity) is where paths of special designs end.
//!
//! Method. The general 6-6 problem has 40 solutions over C (Raghavan 1993; Ronga & Vust 1995; Lazard 1993;
//! Mourrain 1993), all of which can be real (Dietmaier 1998). One generic complex instance (joints, lengths)
//! is solved once per process by monodromy (Duff et al. 2019): loops in parameter space permute the
//! solutions, and loops are run until all 40 are known. Each call then tracks those 40 solutions along the
//! straight line of parameters p(s) = s p_start + (1 − s) p_target, s = 1 → 0 (Morgan & Sommese 1989: the
//! segment from a random complex start misses the discriminant with probability one, which is the gamma
//! trick for parameter homotopies), with an RK4 predictor, a Newton corrector and adaptive step size. The
//! endpoints are deduplicated, classified (real, complex, at infinity: |e| → 0), and the real ones refined by
//! the tracking Newton on the real equations (forward.h). Completeness over C is certain with probability one
//! as long as no path fails; failed paths and duplicate endpoints (a path that jumped) make every path be
//! tracked again with 100 times smaller predictor errors, and if they remain, the status Incomplete.
//!
//! References: M. Raghavan, "The Stewart platform of general geometry has 40 configurations", ASME J. Mech.
//! Des. 115 (1993) 277–282. M. L. Husty, "An algorithm for solving the direct kinematics of general
//! Stewart–Gough platforms", Mech. Mach. Theory 31 (1996) 365–380. P. Dietmaier, "The Stewart–Gough platform
//! of general geometry can have 40 real postures", Advances in Robot Kinematics, Kluwer 1998, 7–16.
//! A. P. Morgan, A. J. Sommese, "Coefficient-parameter polynomial continuation", Appl. Math. Comput. 29
//! (1989) 123–160. T. Duff et al., "Solving polynomial systems via homotopy continuation and monodromy",
//! IMA J. Numer. Anal. 39 (2019) 1421–1446. D. J. Bates et al., Numerically Solving Polynomial Systems with
//! Bertini, SIAM 2013 (the Stewart–Gough example in Study coordinates).

#include "stewart/kinematics/forward.h"
#include "stewart/kinematics/jacobian.h"
#include "stewart/kinematics/limits.h"

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace stewart {

//! Number of solutions over C of the general 6-6 forward kinematics, and of paths tracked.
inline constexpr int kGeneralAssemblyModeCount = 40;

//! What `assemblyModes` says about the whole set. Names as for the CLI's `status`.
enum class AssemblyModesStatus {
    Complete,             //!< every path ended at a distinct solution or at infinity
    Incomplete,           //!< some paths failed or ended on another path's solution: modes may be missing
    ArchitectureSingular, //!< det J ≡ 0 for this design: the poses form curves, not isolated modes
    ImpossibleLengths,    //!< the triangle inequality through the plates fails: no pose exists
    WrongLengthCount,     //!< not six lengths
    NonFiniteInput,       //!< a length is NaN or infinite
    NonPositiveLength,    //!< a length ≤ 0 m
};
inline constexpr EnumName<AssemblyModesStatus> kAssemblyModesStatusNames[]{
    {AssemblyModesStatus::Complete, "complete"},
    {AssemblyModesStatus::Incomplete, "incomplete"},
    {AssemblyModesStatus::ArchitectureSingular, "architecture_singular"},
    {AssemblyModesStatus::ImpossibleLengths, "impossible_lengths"},
    {AssemblyModesStatus::WrongLengthCount, "wrong_length_count"},
    {AssemblyModesStatus::NonFiniteInput, "non_finite_input"},
    {AssemblyModesStatus::NonPositiveLength, "non_positive_length"},
};
constexpr std::span<const EnumName<AssemblyModesStatus>> enumNames(AssemblyModesStatus) {
    return kAssemblyModesStatusNames;
}

//! One real pose with the given leg lengths (the CLI's `solutions[]`).
struct AssemblyMode {
    Pose pose;                 //!< [m, rad]
    double residual = 0.0;     //!< max_i |ℓ_i(pose) − ℓ_i| [m]
    int det_jacobian_sign = 0; //!< sign of det J (−1, 0 at a singular pose, +1): the side of the singularity
    std::optional<double> condition_number_2; //!< κ_2 of J' [unitless]; nullopt at a singular pose
    bool reachable = false;                   //!< no limit violated
    std::vector<Violation> violations;        //!< the violated limits (limits.h `collectViolations`)
};

//! Settings of `assemblyModes`.
struct AssemblyModesOptions {
    //! Real endpoint: after scaling by its largest coordinate, max |Im x_k| below this [unitless].
    double real_tolerance = 1e-6;
    //! Endpoint at infinity: |e| / |x| below this [unitless].
    double infinity_tolerance = 1e-6;
    //! Largest residual of a reported pose, as ForwardOptions::length_tolerance [m].
    double length_tolerance = 1e-12;
};

//! Every assembly mode for `lengths` (leg 1..6) [m].
struct AssemblyModesResult {
    AssemblyModesStatus status = AssemblyModesStatus::Incomplete;
    std::vector<AssemblyMode> solutions; //!< the real poses, distinct, in assemblyModeBefore's order
    int complex_count = 0;               //!< distinct non-real solutions (conjugate pairs count twice)
    int at_infinity_count = 0;           //!< paths ending at infinity (|e| → 0): fewer finite solutions
    int failed_path_count = 0;           //!< paths that did not reach s = 0
    int duplicate_count = 0;             //!< paths ending on a solution another path reached
    //! Real endpoints the real Newton refinement rejected (counted neither real nor complex).
    int unrefined_count = 0;
    int path_count = 0; //!< paths tracked (40; 0 when not solved)
    //! 1 when the first pass had failed or duplicate paths and all were tracked again with 100 times smaller
    //! predictor errors (the counts above are the second pass's).
    int retracked_passes = 0;
    //! How they were found (the CLI's `method`).
    std::string_view method = "study_parameter_homotopy";

    //! solutions + complex + at infinity + failed + duplicate + unrefined = paths.
    [[nodiscard]] int accountedPaths() const {
        return static_cast<int>(solutions.size()) + complex_count + at_infinity_count + failed_path_count +
               duplicate_count + unrefined_count;
    }
};

//! Every pose of `design` whose leg lengths are `lengths` [m]. Lengths outside the design's limits are
//! solved (the poses are then reported with their violations). Bad input gives a status, never an
//! exception. The first call in a process also solves the generic start system (0.1–0.6 s);
//! thread-safe.
AssemblyModesResult assemblyModes(const Design& design, std::span<const double> lengths,
                                  const AssemblyModesOptions& options = {});
AssemblyModesResult assemblyModes(const Design& design, const Vector6& lengths,
                                  const AssemblyModesOptions& options = {});

//! `pose` of `design` described as an assembly mode: the sign of det J, κ_2 and the violated limits, with
//! the given residual [m]. `evaluation` is scratch memory.
AssemblyMode describeAssemblyMode(const Design& design, const Pose& pose, double residual,
                                  PoseEvaluation& evaluation);

//! The resolution of the assembly-mode order: translations are compared to this times the length scale,
//! angles to this [rad] [unitless].
inline constexpr double kAssemblyModeOrderResolution = 1e-9;

//! The one order of assembly modes, numbered 1, 2, ... by the CLI's `fk --all` and the GUI's table
//! (docs/forward-kinematics.md): det J > 0 first, then < 0, then singular; within a sign by z descending,
//! then y, x, rz, ry, rx descending. Each coordinate is compared on a grid of kAssemblyModeOrderResolution
//! (times `length_scale` [m] for x, y, z), so coordinates equal to rounding (the mirror images of a
//! symmetric design have the same z to the last bit or two) compare equal and the next coordinate decides,
//! whatever the order the solver found them in and whatever the last bits of the lengths. A strict weak
//! order.
bool assemblyModeBefore(const AssemblyMode& a, const AssemblyMode& b, double length_scale);
//! Sort `modes` by assemblyModeBefore with `length_scale` [m] (assemblyModes uses the largest of the leg
//! lengths and joint radii).
void sortAssemblyModes(std::vector<AssemblyMode>& modes, double length_scale);

//! The start system's solution count (40 when the monodromy solve found all; solves it on first use).
int assemblyModesStartSolutionCount();

} // namespace stewart
