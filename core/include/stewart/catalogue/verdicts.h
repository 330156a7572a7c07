#pragma once
//! Verdicts: every catalogue entry judged against the current design and its requirements
//! (docs/catalogue.md "Verdicts"). Each reason compares one figure of the entry with one figure of the
//! design, both with units, and says pass, possible ("depends on the product": only the best end of a range
//! passes), fail, unknown (the entry lacks the figure) or not applicable. An entry's verdict is its worst
//! reason.
//!
//! What the design supplies (`DesignFigures`, at the home pose): F_box and F_ball, the peak actuator force of
//! the net-force requirement through J⁻ᵀ (statics/sizing.h); s_req, the largest leg-length change over the 64
//! corners of the travel box; v_req, the peak leg speed of sinusoidal travel at the bandwidth (sizing's
//! leg_speed_peak); f_req = requirements.bandwidth; θ_req, the largest joint angle (base or platform) over
//! the travel box's corners (kinematics/inverse.h, as limits.joint_angle_max is checked), or when asked
//! (VerdictSettings::joint_angle_workspace) over the reachable workspace (workspace/joint_angle.h); a_req = ½
//! Δx_pp (2πf)² and ω_req = π f Δφ_pp, the peak acceleration and angular rate of that travel.
#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/plate.h"
#include "stewart/model/design.h"
#include "stewart/workspace/joint_angle.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace stewart::catalogue {

//! The outcome of one check, from best to worst (`not_applicable` is left out of an entry's verdict).
enum class Level { Pass, Possible, Unknown, Fail, NotApplicable };
inline constexpr EnumName<Level> kLevelNames[]{{Level::Pass, "pass"},
                                               {Level::Possible, "possible"},
                                               {Level::Unknown, "unknown"},
                                               {Level::Fail, "fail"},
                                               {Level::NotApplicable, "not_applicable"}};
constexpr std::span<const EnumName<Level>> enumNames(Level) {
    return kLevelNames;
}

//! Margins and assumptions not taken from a source; printed with every verdict that uses them.
struct VerdictSettings {
    double stroke_margin = 0.2; //!< m_s: the stroke must be (1 + m_s) s_req [unitless]
    double angle_margin = 0.1;  //!< m_θ: the joint's angle must be (1 + m_θ) θ_req [unitless]
    double resolution_fraction =
        1e-3;                      //!< ε: resolution, noise and backlash at most ε × the travel [unitless]
    double resonance_factor = 3.0; //!< k_f: resonances at least k_f × f_req (Moog's rule of three) [unitless]
    double temperature_change = 1.0;        //!< ΔT for the plates' thermal expansion [K]
    PlateEdge plate_edge = PlateEdge::Free; //!< the bending formula's edge condition
    //! θ_req over the reachable workspace of this kind about the home pose (workspace/joint_angle.h: the
    //! leg-length and interference limits, the joint-angle limit lifted) instead of over the travel box's
    //! corners; nullopt = the corners.
    std::optional<workspace::WorkspaceKind> joint_angle_workspace;
    std::uint64_t joint_angle_seed = 1; //!< seed of that search's samples
};

//! The design's side of every comparison (see the header comment).
struct DesignFigures {
    std::optional<double> force_box;   //!< F_box [N]; nullopt at a singular home pose
    std::optional<double> force_ball;  //!< F_ball [N]
    double stroke = 0.0;               //!< s_req [m]
    double speed = 0.0;                //!< v_req [m/s]
    double bandwidth = 0.0;            //!< f_req [Hz]
    double joint_angle = 0.0;          //!< θ_req [rad]
    double angular_travel = 0.0;       //!< Δφ_pp [rad]
    double acceleration = 0.0;         //!< a_req [m/s²]
    double angular_rate = 0.0;         //!< ω_req [rad/s]
    double plate_radius = 0.0;         //!< R of the top plate (plateRadius) [m]
    double plate_thickness = 0.0;      //!< t of the top plate [m]
    std::optional<double> lowest_mode; //!< lowest open-loop natural frequency with the design's struts [Hz]
    //! The set θ_req was taken over: nullopt = the travel box's 64 corners, else the reachable workspace.
    std::optional<workspace::WorkspaceKind> joint_angle_workspace;
    double joint_angle_tolerance = 0.0; //!< θ_req's convergence over the workspace (0 at the corners) [rad]
    bool joint_angle_converged = true;  //!< the workspace search converged (always at the corners)
    std::string joint_angle_note;       //!< where θ_req is reached, or why the workspace search failed
};

//! The figures of `design` at its home pose (θ_req over the set `settings` asks for).
DesignFigures designFigures(const Design& design, const VerdictSettings& settings = {});

//! "over the travel box's 64 corners" or "over the reachable full workspace (leg-length and interference
//! limits, ...; converged to 0.0027 µrad)": which set θ_req was taken over; with `where` also the joint and
//! pose where it is reached (joint_angle_note).
std::string jointAngleSetText(const DesignFigures& figures, bool where = true);

//! The lowest open-loop natural frequency of `design` at its home pose (dynamics/modes.h) [Hz], or nullopt
//! when the home pose is singular (no linear model) or the linear model has no finite modes.
std::optional<double> lowestNaturalFrequency(const Design& design);

//! One comparison.
struct Reason {
    std::string check;            //!< what is checked: `force_box`, `stroke`, `bending_frequency`, ...
    std::string figure;           //!< the entry's key it uses (`force_blocked`), or a derived figure's name
    std::optional<double> worst;  //!< the entry's figure at its conservative end [SI]; nullopt = unknown
    std::optional<double> best;   //!< at its favourable end (= worst for one figure) [SI]
    bool at_least = true;         //!< true: the figure must be ≥ the requirement; false: ≤
    std::string requirement_name; //!< `F_box`, `(1 + m_s) s_req`, ...
    double requirement = 0.0;     //!< [SI]
    std::string unit;             //!< the SI unit of both numbers
    Level level = Level::Unknown;
    std::string note;   //!< margins used, conditions, why not applicable
    std::string source; //!< the figure's source: "ref, where"
};

//! One entry's verdict.
struct Verdict {
    const Entry* entry = nullptr;
    Level level = Level::Unknown; //!< the worst reason (pass when every reason passes)
    std::vector<Reason> reasons;
    std::vector<std::string> info; //!< figures reported, not judged (needs, modes, plate mass)
};

//! The verdict of one entry. `catalogue` resolves the design's chosen entries (the thermal check uses the
//! chosen actuator's stroke margin).
Verdict judgeEntry(const Entry& entry, const Design& design, const DesignFigures& figures,
                   const Catalogue& catalogue, const VerdictSettings& settings = {});

//! The verdict of every entry of `catalogue` (of `kind` only, when given), in catalogue order: what the
//! `choose` command, the Components view and the report show.
std::vector<Verdict> componentVerdicts(const Design& design, const Catalogue& catalogue,
                                       const VerdictSettings& settings = {},
                                       std::optional<Kind> kind = std::nullopt);

//! A number with a readable unit for people: lengths in nm, µm or mm, stiffness in N/µm, ... ("14 µm").
std::string formatFigure(double si_value, const std::string& si_unit);

//! "force_blocked 900 N ≥ F_box 880 N: pass (piezodrive-sa, SA stack table, row SA050510)"; a range shows
//! both ends ("stroke 5.6–70 µm").
std::string formatReason(const Reason& reason);

} // namespace stewart::catalogue
