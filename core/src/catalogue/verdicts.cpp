#include "stewart/catalogue/verdicts.h"

#include "stewart/dynamics/modes.h"
#include "stewart/dynamics/moving_body.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/statics/sizing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace stewart::catalogue {

namespace {

constexpr double kPi = std::numbers::pi;

std::string number(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", x);
    return buffer;
}

//! The source of `q` (or the entry's) as "ref, where".
std::string sourceText(const Entry& e, const Quantity* q) {
    const std::vector<SourceRef> refs =
        q && !q->sources.empty() ? q->sources : std::vector<SourceRef>{e.source};
    std::string out;
    for (const SourceRef& r : refs) {
        if (!out.empty())
            out += "; ";
        out += r.ref + (r.where.empty() ? "" : ", " + r.where);
    }
    return out;
}

//! Level of a check of [worst, best] against `requirement`.
Level levelOf(const Reason& r) {
    if (!r.worst)
        return Level::Unknown;
    auto ok = [&](double x) { return r.at_least ? x >= r.requirement : x <= r.requirement; };
    if (ok(*r.worst))
        return Level::Pass;
    if (r.best && ok(*r.best))
        return Level::Possible;
    return Level::Fail;
}

Reason derived(const std::string& name, const std::string& figure, std::optional<double> worst,
               std::optional<double> best, bool at_least, const std::string& requirement_name,
               double requirement, const std::string& unit, const std::string& note = {}) {
    Reason r;
    r.check = name;
    r.figure = figure;
    r.worst = worst;
    r.best = best;
    r.at_least = at_least;
    r.requirement_name = requirement_name;
    r.requirement = requirement;
    r.unit = unit;
    r.note = note;
    r.level = levelOf(r);
    return r;
}

//! A check of quantity `key` of `e` (its low end is the worst for ≥, its high end for ≤), scaled by `scale`.
Reason check(const Entry& e, const std::string& name, const std::string& key, bool at_least,
             const std::string& requirement_name, double requirement, const std::string& unit,
             double scale = 1.0) {
    const Quantity* q = e.quantity(key);
    std::optional<double> worst, best;
    if (q) {
        worst = scale * (at_least ? q->low() : q->high());
        best = scale * (at_least ? q->high() : q->low());
    }
    Reason r = derived(name, key, worst, best, at_least, requirement_name, requirement, unit);
    if (q)
        r.source = sourceText(e, q);
    return r;
}

Reason notApplicable(const std::string& name, const std::string& why) {
    Reason r;
    r.check = name;
    r.level = Level::NotApplicable;
    r.note = why;
    return r;
}

//! The force figure an actuator is sized by, its key and the factor applied (docs/catalogue.md rule 1).
struct ForceFigure {
    std::string key;
    double factor = 1.0;
    std::string note;
};

std::optional<ForceFigure> forceFigure(const Entry& e) {
    if (e.technology == "piezoelectric_stepper") {
        for (const char* key : {"force_continuous", "force_blocked"})
            if (e.quantity(key))
                return ForceFigure{key, 0.5, "at most 50 % of the stall force (piezomotor-holding)"};
        return std::nullopt;
    }
    for (const char* key : {"force_continuous", "force_blocked"})
        if (e.quantity(key))
            return ForceFigure{key, 1.0, ""};
    return std::nullopt;
}

void actuatorReasons(const Entry& e, const DesignFigures& f, const VerdictSettings& s, Verdict& v) {
    const auto force = forceFigure(e);
    const bool fluid = e.technology == "hydraulic" || e.technology == "pneumatic";
    for (const auto& [name, req] : {std::pair{std::string("force_box"), f.force_box},
                                    std::pair{std::string("force_ball"), f.force_ball}}) {
        const std::string label = name == "force_box" ? "F_box" : "F_ball";
        if (!req) {
            v.reasons.push_back(notApplicable(name, "singular home pose: no actuator force exists"));
            continue;
        }
        if (force) {
            Reason r = check(e, name, force->key, true, label, *req, "N", force->factor);
            r.note = force->note;
            if (r.level != Level::Pass && e.technology == "inductive" && e.quantity("force_peak")) {
                const Reason peak = check(e, name, "force_peak", true, label, *req, "N");
                if (peak.level == Level::Pass || peak.level == Level::Possible) {
                    r = peak;
                    r.level = Level::Possible;
                    r.note = "short duty only: the peak (10 s) force covers it, the continuous one does not";
                }
            }
            v.reasons.push_back(r);
        } else {
            Reason r = derived(name, "force", std::nullopt, std::nullopt, true, label, *req, "N");
            if (fluid) {
                if (const Quantity* p = e.quantity("supply_pressure")) {
                    double area = *req / p->low();
                    std::string note =
                        "no force figure (it depends on the bore): piston area A = F / p_supply = " +
                        formatFigure(area * 1e6, "mm²");
                    if (const Quantity* friction = e.quantity("friction_fraction")) {
                        area /= 1.0 - friction->high();
                        note += ", " + formatFigure(area * 1e6, "mm²") + " with " +
                                number(100 * friction->high()) + " % friction";
                    }
                    r.note = note;
                }
            }
            v.reasons.push_back(r);
        }
    }
    // Stroke: no load spring in the design (k_load = 0), so s_eff = s_0.
    const double stroke_req = (1.0 + s.stroke_margin) * f.stroke;
    Reason stroke = check(e, "stroke", "stroke", true, "(1 + m_s) s_req", stroke_req, "m");
    stroke.note = "m_s = " + number(s.stroke_margin) + "; no load spring: s_eff = s_0";
    v.reasons.push_back(stroke);
    if (e.technology == "piezoelectric" && force && f.force_box && e.quantity("stroke")) {
        // The stack's force falls linearly from F_b at zero displacement to 0 at the free stroke.
        const Quantity& fb = *e.quantity(force->key);
        const Quantity& s0 = *e.quantity("stroke");
        const double worst = *f.force_box / fb.low() + f.stroke / s0.low();
        const double best = *f.force_box / fb.high() + f.stroke / s0.high();
        v.reasons.push_back(derived("force_stroke_line", "F_box/F_b + s_req/s_eff", worst, best, false, "",
                                    1.0, "1", "the piezo's force-displacement line (piezotechnics-spring)"));
    }
    const std::string resolution_key =
        e.quantity("resolution") || !e.quantity("step_size") ? "resolution" : "step_size";
    Reason resolution =
        check(e, "resolution", resolution_key, false, "ε s_req", s.resolution_fraction * f.stroke, "m");
    resolution.note = "ε = " + number(s.resolution_fraction);
    v.reasons.push_back(resolution);
    if (e.quantity("bandwidth")) {
        v.reasons.push_back(check(e, "bandwidth", "bandwidth", true, "f_req", f.bandwidth, "Hz"));
    } else {
        Reason r = check(e, "bandwidth", "first_resonance", true, "k_f f_req",
                         s.resonance_factor * f.bandwidth, "Hz");
        r.note = "k_f = " + number(s.resonance_factor) +
                 " (moog-selection); the free actuator's resonance is an upper bound, see the lowest mode";
        v.reasons.push_back(r);
    }
    if (e.quantity("speed_max") || (e.technology != "piezoelectric" && e.technology != "inductive"))
        v.reasons.push_back(check(e, "speed", "speed_max", true, "v_req", f.speed, "m/s"));
    else
        v.reasons.push_back(notApplicable("speed", "direct drive: bounded by the bandwidth check"));
    for (const std::string& need : e.needs)
        v.info.push_back("needs " + need);
}

void jointReasons(const Entry& e, const Design& design, const DesignFigures& f, const VerdictSettings& s,
                  Verdict& v) {
    const bool life_only = !e.quantity("angle_max") && e.quantity("angle_max_infinite_life");
    Reason angle = check(e, "joint_angle", life_only ? "angle_max_infinite_life" : "angle_max", true,
                         "(1 + m_θ) θ_req", (1.0 + s.angle_margin) * f.joint_angle, "rad");
    angle.note = "m_θ = " + number(s.angle_margin) + "; θ_req " + jointAngleSetText(f, false);
    v.reasons.push_back(angle);
    if (e.technology == "flexure" && e.quantity("angle_max_infinite_life") && e.quantity("angle_max")) {
        Reason life =
            check(e, "fatigue_life", "angle_max_infinite_life", true, "θ_req", f.joint_angle, "rad");
        if (life.level == Level::Fail) {
            life.level = Level::Possible;
            life.note = "finite fatigue life";
        }
        v.reasons.push_back(life);
    }
    if (const Quantity* axial = e.quantity("axial_stiffness")) {
        // A strut is the actuator and its two joints in series: 1/k_leg = 1/k_A + 2/k_ax.
        Design with = design;
        const double k = design.struts.stiffness;
        with.struts.stiffness = 1.0 / (1.0 / k + 2.0 / axial->low());
        const auto f1 = lowestNaturalFrequency(with);
        Reason r = derived("first_mode", "f_1(k_leg)", f1, f1, true, "k_f f_req",
                           s.resonance_factor * f.bandwidth, "Hz",
                           "k_leg = " + formatFigure(with.struts.stiffness, "N/m") + " (struts.stiffness " +
                               formatFigure(k, "N/m") + " in series with two joints); f_1(k_A) = " +
                               (f.lowest_mode ? formatFigure(*f.lowest_mode, "Hz") : std::string("—")));
        r.source = sourceText(e, axial);
        v.reasons.push_back(r);
    }
    if (e.quantity("backlash"))
        v.reasons.push_back(
            check(e, "backlash", "backlash", false, "ε s_req", s.resolution_fraction * f.stroke, "m"));
    if (const Quantity* bending = e.quantity("angular_stiffness_bending"))
        v.info.push_back("bending stiffness " + formatFigure(bending->low(), "N·m/rad") +
                         " (reported, not modelled)");
}

void sensorReasons(const Entry& e, const DesignFigures& f, const VerdictSettings& s, Verdict& v) {
    std::string unit = "m";
    double range_req = f.stroke;
    std::string range_name = "s_req";
    double noise_ref = f.stroke;
    if (e.measures == "angle") {
        unit = "rad";
        range_req = noise_ref = f.angular_travel;
        range_name = "Δφ_pp";
    } else if (e.measures == "acceleration") {
        unit = "m/s²";
        range_req = noise_ref = f.acceleration;
        range_name = "a_req";
    } else if (e.measures == "angular_rate") {
        unit = "rad/s";
        range_req = noise_ref = f.angular_rate;
        range_name = "ω_req";
    }
    v.reasons.push_back(check(e, "range", "range", true, range_name, range_req, unit));
    // σ: noise_rms, or noise_density √B with B = min(bandwidth, f_req); effective resolution max(resolution,
    // σ).
    const Quantity* bw = e.quantity("bandwidth");
    const double B = bw ? std::min(bw->low(), f.bandwidth) : f.bandwidth;
    std::optional<double> worst, best;
    std::string used;
    auto take = [&](double lo, double hi, const std::string& what) {
        worst = worst ? std::max(*worst, hi) : hi;
        best = best ? std::max(*best, lo) : lo;
        used += (used.empty() ? "" : ", ") + what;
    };
    const Quantity* resolution = e.quantity("resolution");
    if (resolution && e.measures != "acceleration" && e.measures != "angular_rate")
        take(resolution->low(), resolution->high(), "resolution");
    if (const Quantity* rms = e.quantity("noise_rms"))
        take(rms->low(), rms->high(), "noise_rms");
    else if (const Quantity* density = e.quantity("noise_density"))
        take(density->low() * std::sqrt(B), density->high() * std::sqrt(B),
             "noise_density × √B, B = " + formatFigure(B, "Hz"));
    Reason noise = derived("resolution", used.empty() ? "resolution or noise" : "max(" + used + ")", worst,
                           best, false, "ε " + range_name, s.resolution_fraction * noise_ref, unit,
                           "ε = " + number(s.resolution_fraction));
    noise.source = sourceText(e, resolution ? resolution : e.quantity("noise_density"));
    v.reasons.push_back(noise);
    v.reasons.push_back(check(e, "bandwidth", "bandwidth", true, "f_req", f.bandwidth, "Hz"));
    for (const std::string& need : e.needs)
        v.info.push_back("needs " + need);
}

//! The stroke margin s_eff − s_req of the design's chosen actuator [m], or nullopt.
std::optional<double> chosenStrokeMargin(const Design& design, const DesignFigures& f,
                                         const Catalogue& catalogue) {
    const auto chosen = design.components.find("actuators");
    if (chosen == design.components.end())
        return std::nullopt;
    const Entry* actuator = catalogue.find(Kind::Actuators, chosen->second.id);
    if (!actuator || !actuator->quantity("stroke"))
        return std::nullopt;
    return actuator->quantity("stroke")->low() - f.stroke;
}

//! "; pose error at home J⁻¹(α_ℓ ΔT ℓ − δℓ): ..." for plates of expansion α [1/K] over ΔT [K], with the legs
//! held at their lengths (α_ℓ = 0) and with legs of the same material (α_ℓ = α); "" at a singular home.
std::string thermalPoseText(const Design& design, double alpha, double temperature_change) {
    const Pose home = design.homePose();
    const auto held = thermalPoseError(design, home, alpha, alpha, 0.0, temperature_change);
    const auto all = thermalPoseError(design, home, alpha, alpha, alpha, temperature_change);
    if (!held || !all)
        return "; no pose error: the home pose is singular";
    // Below 1e-9 of the strain α ΔT a figure is round-off (a symmetric design at home does not rotate).
    const double noise = 1e-9 * std::abs(alpha * temperature_change);
    auto shown = [&](double x) { return x < noise ? 0.0 : x; };
    auto text = [&](const ThermalPoseError& e) {
        return "δt " + formatFigure(shown(e.translation), "m") + ", δφ " +
               formatFigure(shown(e.rotation), "rad");
    };
    return "; pose error at home J⁻¹(α_ℓ ΔT ℓ − δℓ): " + text(*held) +
           " with the legs held at their lengths, " + text(*all) + " with legs of this material too";
}

void materialReasons(const Entry& e, const Design& design, const DesignFigures& f, const Catalogue& catalogue,
                     const VerdictSettings& s, Verdict& v) {
    const double R = f.plate_radius, t = f.plate_thickness;
    if (const Quantity* rho = e.quantity("density")) {
        const auto disc = dynamics::discBody(R, t, rho->high());
        v.info.push_back("top plate (R " + formatFigure(R, "m") + ", t " + formatFigure(t, "m") + "): mass " +
                         number(disc.mass) + " kg, I_xx = I_yy " + number(disc.inertia(0, 0)) +
                         " kg·m², I_zz " + number(disc.inertia(2, 2)) +
                         " kg·m² (joins the moving body when chosen)");
    }
    if (!e.isotropic) {
        v.reasons.push_back(
            notApplicable("bending_frequency", "anisotropic: the isotropic plate formula does not apply"));
        v.reasons.push_back(notApplicable("thermal_expansion", "anisotropic"));
        return;
    }
    const Quantity* E = e.quantity("youngs_modulus");
    const Quantity* rho = e.quantity("density");
    const Quantity* nu = e.quantity("poissons_ratio");
    std::optional<double> worst, best;
    std::string note = "edge " + std::string(enumName(s.plate_edge)) +
                       " (Harris, Shock and Vibration Handbook, via "
                       "Engineers Edge), k_f = " +
                       number(s.resonance_factor);
    if (E && rho) {
        const double nu_lo = nu ? nu->low() : 0.0, nu_hi = nu ? nu->high() : 0.0;
        if (!nu)
            note += "; ν not given: 0 used (the lowest frequency for ν ≥ 0)";
        worst = plateBendingFrequency(R, t, E->low(), rho->high(), std::min(std::abs(nu_lo), std::abs(nu_hi)),
                                      s.plate_edge);
        best = plateBendingFrequency(R, t, E->high(), rho->low(), std::max(std::abs(nu_lo), std::abs(nu_hi)),
                                     s.plate_edge);
    }
    Reason bending = derived("bending_frequency", "f_1 of the top plate", worst, best, true, "k_f f_req",
                             s.resonance_factor * f.bandwidth, "Hz", note);
    bending.source = sourceText(e, E);
    v.reasons.push_back(bending);
    if (const Quantity* cte = e.quantity("cte")) {
        const double alpha = std::max(std::abs(cte->low()), std::abs(cte->high()));
        const double alpha_lo = std::min(std::abs(cte->low()), std::abs(cte->high()));
        const double err =
            thermalLegLengthError(design, design.homePose(), alpha, alpha, s.temperature_change);
        const double err_lo =
            thermalLegLengthError(design, design.homePose(), alpha_lo, alpha_lo, s.temperature_change);
        const auto margin = chosenStrokeMargin(design, f, catalogue);
        Reason r = derived(
            "thermal_expansion", "max |δℓ_i| over ΔT", err, err_lo, false, "s_eff − s_req",
            margin.value_or(0.0), "m",
            "ΔT = " + number(s.temperature_change) + " K, both plates of this material" +
                (margin ? std::string() : std::string("; no actuator chosen: no stroke margin to compare")) +
                thermalPoseText(design, alpha, s.temperature_change));
        if (!margin)
            r.level = Level::Unknown;
        r.source = sourceText(e, cte);
        v.reasons.push_back(r);
    } else {
        v.reasons.push_back(derived("thermal_expansion", "cte", std::nullopt, std::nullopt, false,
                                    "s_eff − s_req", 0.0, "m"));
    }
}

} // namespace

std::optional<double> lowestNaturalFrequency(const Design& design) {
    dynamics::Modes modes;
    try {
        modes = dynamics::naturalModes(dynamics::linearise(design, design.homePose()));
    } catch (const StewartError&) {
        return std::nullopt; // a singular home pose has no linear model
    }
    const double f = modes.frequencies.minCoeff();
    if (!std::isfinite(f))
        return std::nullopt;
    return f;
}

DesignFigures designFigures(const Design& design, const VerdictSettings& settings) {
    DesignFigures f;
    const Pose home = design.homePose();
    const SizingReport sizing = sizeActuators(design, home);
    if (sizing.actuator_force_peak) {
        f.force_box = sizing.actuator_force_peak->force_box;
        f.force_ball = sizing.actuator_force_peak->force_ball;
    }
    f.stroke = sizing.leg_stroke;
    f.speed = sizing.leg_speed_peak;
    const Requirements& q = design.requirements;
    f.bandwidth = q.bandwidth;
    f.angular_travel = q.angular_travel_pp;
    const double w = 2.0 * kPi * q.bandwidth;
    f.acceleration = 0.5 * q.linear_travel_pp * w * w;
    f.angular_rate = kPi * q.bandwidth * q.angular_travel_pp;
    f.joint_angle = travelBoxMargins(design, home).joint_angle_max;
    if (settings.joint_angle_workspace) {
        workspace::JointAngleOptions options;
        options.kind = *settings.joint_angle_workspace;
        options.pose = home;
        options.seed = settings.joint_angle_seed;
        const auto found = workspace::largestJointAngle(design, options);
        if (found.ok()) {
            const workspace::JointAngleMaximum& m = *found.value;
            f.joint_angle = m.angle;
            f.joint_angle_workspace = m.kind;
            f.joint_angle_tolerance = m.tolerance;
            f.joint_angle_converged = m.converged;
            f.joint_angle_note = std::string(m.platform ? "platform" : "base") + " joint " +
                                 std::to_string(m.leg) + " at pose (" + number(m.pose[0]) + ", " +
                                 number(m.pose[1]) + ", " + number(m.pose[2]) + ") m, (" + number(m.pose[3]) +
                                 ", " + number(m.pose[4]) + ", " + number(m.pose[5]) + ") rad; " +
                                 std::to_string(m.starts_agreeing) + " of " + std::to_string(m.starts) +
                                 " local searches agree";
        } else {
            f.joint_angle_note =
                "the reachable workspace could not be searched: " +
                (found.problems.empty() ? std::string("no reason given") : formatProblem(found.problems[0]));
        }
    }
    f.plate_radius = plateRadius(design.plates.platform, design.platform_joints);
    f.plate_thickness = design.plates.platform.thickness;
    f.lowest_mode = lowestNaturalFrequency(design);
    return f;
}

Verdict judgeEntry(const Entry& entry, const Design& design, const DesignFigures& figures,
                   const Catalogue& catalogue, const VerdictSettings& settings) {
    Verdict v;
    v.entry = &entry;
    switch (entry.kind) {
    case Kind::Actuators:
        actuatorReasons(entry, figures, settings, v);
        if (const Quantity* k = entry.quantity("stiffness")) {
            Design with = design;
            with.struts.stiffness = k->low();
            if (const auto f1 = lowestNaturalFrequency(with))
                v.info.push_back("lowest natural frequency with struts.stiffness " +
                                 formatFigure(k->low(), "N/m") + ": " + formatFigure(*f1, "Hz") +
                                 " (k_f f_req " +
                                 formatFigure(settings.resonance_factor * figures.bandwidth, "Hz") + ")");
        }
        break;
    case Kind::Sensors:
        sensorReasons(entry, figures, settings, v);
        break;
    case Kind::Joints:
        jointReasons(entry, design, figures, settings, v);
        break;
    case Kind::Materials:
        materialReasons(entry, design, figures, catalogue, settings, v);
        break;
    }
    // The worst applicable reason; an entry none of whose checks applies (a laminate plate) is
    // not_applicable.
    Level worst = Level::NotApplicable;
    for (const Reason& r : v.reasons)
        if (r.level != Level::NotApplicable &&
            (worst == Level::NotApplicable || static_cast<int>(r.level) > static_cast<int>(worst)))
            worst = r.level;
    v.level = worst;
    return v;
}

std::vector<Verdict> componentVerdicts(const Design& design, const Catalogue& catalogue,
                                       const VerdictSettings& settings, std::optional<Kind> kind) {
    const DesignFigures figures = designFigures(design, settings);
    std::vector<Verdict> out;
    for (const Entry& e : catalogue.entries)
        if (!kind || e.kind == *kind)
            out.push_back(judgeEntry(e, design, figures, catalogue, settings));
    return out;
}

std::string jointAngleSetText(const DesignFigures& f, bool where) {
    const std::string note = where && !f.joint_angle_note.empty() ? "; " + f.joint_angle_note : "";
    if (!f.joint_angle_workspace)
        return "over the travel box's 64 corners" + (note.empty() ? "" : " (" + note.substr(2) + ")");
    return "over the reachable " + std::string(enumName(*f.joint_angle_workspace)) +
           " workspace (leg-length and interference limits, the joint-angle limit lifted; " +
           (f.joint_angle_converged ? "converged to " : "not converged: last change ") +
           formatFigure(f.joint_angle_tolerance, "rad") + note + ")";
}

std::string formatFigure(double x, const std::string& unit) {
    struct Scale {
        const char* si;
        double factor;
        const char* shown;
        double below; // use this scale when |x| < below [SI]
    };
    static const Scale kScales[] = {
        {"m", 1e9, "nm", 1e-6},     {"m", 1e6, "µm", 1e-3},
        {"m", 1e3, "mm", 1.0},      {"N/m", 1e-6, "N/µm", 1e300},
        {"rad", 1e6, "µrad", 1e-3}, {"rad", 180 / kPi, "deg", 1e300},
        {"Hz", 1.0, "Hz", 1e4},     {"Hz", 1e-3, "kHz", 1e300},
        {"m/s", 1e3, "mm/s", 1.0},  {"rad/s", 180 / kPi, "deg/s", 1e300},
    };
    for (const Scale& s : kScales)
        if (unit == s.si && std::abs(x) < s.below)
            return number(x * s.factor) + " " + s.shown;
    return unit == "1" || unit.empty() ? number(x) : number(x) + " " + unit;
}

std::string formatReason(const Reason& r) {
    std::string out = r.check + ": ";
    if (r.level == Level::NotApplicable)
        return out + "not applicable (" + r.note + ")";
    out += r.figure + " ";
    if (!r.worst)
        out += "not given";
    else if (r.best && *r.best != *r.worst)
        out += formatFigure(std::min(*r.worst, *r.best), r.unit) + " to " +
               formatFigure(std::max(*r.worst, *r.best), r.unit);
    else
        out += formatFigure(*r.worst, r.unit);
    out += std::string(r.at_least ? " ≥ " : " ≤ ") +
           (r.requirement_name.empty() ? std::string() : r.requirement_name + " ") +
           formatFigure(r.requirement, r.unit);
    out += ": " + std::string(enumName(r.level));
    if (!r.note.empty())
        out += "; " + r.note;
    if (!r.source.empty())
        out += " (" + r.source + ")";
    return out;
}

} // namespace stewart::catalogue
