#include "stewart/catalogue/ranking.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace stewart::catalogue {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string number(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.4g", x);
    return buffer;
}

//! "actuator", "sensor", "joint", "plate material": one entry of `kind`, for the summary.
std::string singular(Kind kind) {
    switch (kind) {
    case Kind::Actuators:
        return "actuator";
    case Kind::Sensors:
        return "sensor";
    case Kind::Joints:
        return "joint";
    case Kind::Materials:
        return "plate material";
    }
    return "entry";
}

//! The ratio needed / offered of a ≥ check, offered / allowed of a ≤ check, for the figure `offered`.
double ratio(const Reason& r, double offered) {
    if (r.at_least) {
        if (offered > 0.0)
            return std::max(0.0, r.requirement / offered);
        return r.requirement <= 0.0 ? 0.0 : kInfinity;
    }
    if (r.requirement > 0.0)
        return std::max(0.0, offered / r.requirement);
    return offered <= r.requirement ? 0.0 : kInfinity;
}

//! The favourable end of `r`'s figure: the larger for a ≥ check, the smaller for a ≤ check.
double favourable(const Reason& r) {
    const double best = r.best.value_or(*r.worst);
    return r.at_least ? std::max(best, *r.worst) : std::min(best, *r.worst);
}

//! "stroke 70 µm against 989.2 µm needed" (a ≥ check) or "resolution 2 µm against 824.4 nm allowed".
std::string missText(const Reason& r) {
    return r.check + " " + formatFigure(favourable(r), r.unit) + " against " +
           formatFigure(r.requirement, r.unit) + (r.at_least ? " needed" : " allowed");
}

Candidate candidateOf(const Verdict& v) {
    Candidate c;
    c.verdict = &v;
    for (size_t i = 0; i < v.reasons.size(); ++i) {
        const Reason& r = v.reasons[i];
        if (r.level == Level::NotApplicable)
            continue;
        const auto s = reasonShortfall(r);
        if (!s) {
            ++c.unknown;
            continue;
        }
        if (!c.shortfall || *s > *c.shortfall) {
            c.shortfall = s;
            c.binding = static_cast<int>(i);
        }
    }
    return c;
}

//! The group of the ranking order: the verdict's rank, and last an entry with no known figure at all.
int group(const Candidate& c) {
    return c.shortfall ? static_cast<int>(c.verdict->level) : static_cast<int>(Level::NotApplicable);
}

//! Ranking order (the header's): group, unknown count within unknown, shortfall, catalogue order.
bool better(const Candidate& a, const Candidate& b) {
    const int la = group(a), lb = group(b);
    if (la != lb)
        return la < lb;
    if (a.verdict->level == Level::Unknown && a.unknown != b.unknown)
        return a.unknown < b.unknown;
    const double sa = a.shortfall.value_or(0.0), sb = b.shortfall.value_or(0.0);
    return sa < sb;
}

std::string summaryOf(const Ranking& k) {
    const std::string one = singular(k.kind);
    if (k.candidates.empty())
        return "No " + one + " in the catalogue.";
    const Candidate& top = k.candidates.front();
    const Verdict& tv = *top.verdict;
    auto tight = [&](const Candidate& c) {
        // The smallest margin of a passing entry: its tightest requirement.
        std::optional<double> least;
        std::string check;
        for (const Reason& r : c.verdict->reasons)
            if (const auto m = reasonMargin(r); m && (!least || *m < *least)) {
                least = m;
                check = r.check;
            }
        return least ? " (tightest: " + check + ", " + number(100.0 * *least) + " % to spare)"
                     : std::string();
    };
    if (k.passing > 0)
        return std::to_string(k.passing) + " " + one + (k.passing == 1 ? " meets" : "s meet") +
               " every requirement; best: " + tv.entry->id + tight(top) + ".";
    std::string line = "No " + one + " in the catalogue meets every requirement for certain";
    if (k.possible > 0)
        return line + "; " + std::to_string(k.possible) + " may, depending on the product: best " +
               tv.entry->id + ".";
    line = "No " + one + " in the catalogue meets every requirement";
    const Candidate* closest = nullptr;
    for (const Candidate& c : k.candidates)
        if (c.verdict->level == Level::Fail && (!closest || better(c, *closest)))
            closest = &c;
    if (closest && closest->binding >= 0) {
        const Reason& b = closest->verdict->reasons[static_cast<size_t>(closest->binding)];
        line += "; closest: " + closest->verdict->entry->id + " (" + missText(b) + ", " +
                formatShortfall(*closest->shortfall) + " short)";
    }
    if (k.unknown > 0)
        line += "; " + std::to_string(k.unknown) + " cannot be judged (figures missing)";
    return line + ".";
}

std::vector<std::string> adviceOf(const Ranking& k) {
    std::vector<std::string> out;
    if (k.passing > 0 || k.candidates.empty())
        return out;
    const Candidate* closest = nullptr;
    for (const Candidate& c : k.candidates)
        if (c.verdict->level == Level::Fail && c.binding >= 0 && (!closest || better(c, *closest)))
            closest = &c;
    if (closest) {
        const Verdict& v = *closest->verdict;
        std::vector<const Reason*> missed;
        // A combined line (the piezo's force-stroke line) has no requirement of its own to relax.
        for (const Reason& r : v.reasons)
            if (const auto s = reasonShortfall(r); s && *s > 1.0 && !r.requirement_name.empty())
                missed.push_back(&r);
        std::stable_sort(missed.begin(), missed.end(), [](const Reason* a, const Reason* b) {
            return *reasonShortfall(*a) > *reasonShortfall(*b);
        });
        for (const Reason* r : missed) {
            const double s = *reasonShortfall(*r);
            const std::string name = r->requirement_name.empty() ? r->figure : r->requirement_name;
            std::string line = "To choose " + v.entry->id + ": relax " + r->check + " (" + name + ") from " +
                               formatFigure(r->requirement, r->unit) + " to " +
                               formatFigure(favourable(*r), r->unit) +
                               (std::isfinite(s) ? " (" + number(100.0 / s) + " % of it)" : std::string());
            const std::string rows = requirementRows(r->check);
            if (!rows.empty())
                line += "; it is set by " + rows;
            out.push_back(line + ".");
        }
        // Other entries that meet the binding requirement: the kinds to look at for it.
        const Reason& binding = v.reasons[static_cast<size_t>(closest->binding)];
        std::vector<const Candidate*> meeting;
        for (const Candidate& c : k.candidates) {
            if (&c == closest)
                continue;
            for (const Reason& r : c.verdict->reasons)
                if (r.check == binding.check && reasonShortfall(r) && *reasonShortfall(r) <= 1.0) {
                    meeting.push_back(&c);
                    break;
                }
        }
        if (!meeting.empty()) {
            std::string line = binding.check + " is met by ";
            for (size_t i = 0; i < meeting.size() && i < 4; ++i) {
                const Candidate& c = *meeting[i];
                line += (i ? "; " : "") + c.verdict->entry->id + " (" + c.verdict->entry->technology;
                if (c.verdict->level == Level::Fail && c.binding >= 0)
                    line += ", misses " + c.verdict->reasons[static_cast<size_t>(c.binding)].check + " " +
                            formatShortfall(*c.shortfall);
                else
                    line += ", " + std::string(enumName(c.verdict->level));
                line += ")";
            }
            if (meeting.size() > 4)
                line += " and " + std::to_string(meeting.size() - 4) + " more";
            out.push_back(line + ".");
        } else {
            out.push_back("No other " + singular(k.kind) + " in the catalogue meets " + binding.check +
                          ": a kind the catalogue lacks is needed for it.");
        }
    }
    // The closest failing entry of each other technology: how near each kind comes.
    if (closest) {
        std::vector<std::string> seen{closest->verdict->entry->technology};
        std::string line;
        for (const Candidate& c : k.candidates) {
            const std::string& technology = c.verdict->entry->technology;
            if (c.verdict->level != Level::Fail || c.binding < 0 ||
                std::find(seen.begin(), seen.end(), technology) != seen.end())
                continue;
            seen.push_back(technology);
            line += (line.empty() ? "" : "; ") + c.verdict->entry->id + " (" + technology + ": " +
                    c.verdict->reasons[static_cast<size_t>(c.binding)].check + " " +
                    formatShortfall(*c.shortfall) + ")";
        }
        if (!line.empty())
            out.push_back("Closest of the other kinds: " + line + ".");
    }
    std::string open;
    int shown = 0;
    for (const Candidate& c : k.candidates) {
        if (c.verdict->level != Level::Unknown && c.verdict->level != Level::Possible)
            continue;
        if (++shown > 6)
            break;
        const std::string lacks = c.unknown == 0   ? std::string(enumName(c.verdict->level))
                                  : c.unknown == 1 ? "1 figure missing"
                                                   : std::to_string(c.unknown) + " figures missing";
        open += (open.empty() ? "" : "; ") + c.verdict->entry->id + " (" + c.verdict->entry->technology +
                ", " + lacks + ")";
    }
    if (!open.empty())
        out.push_back("Not ruled out (look for a datasheet): " + open + ".");
    return out;
}

} // namespace

std::optional<double> reasonShortfall(const Reason& r) {
    if (r.level == Level::NotApplicable || r.level == Level::Unknown || !r.worst)
        return std::nullopt;
    return ratio(r, favourable(r));
}

std::optional<double> reasonMargin(const Reason& r) {
    if (r.level == Level::NotApplicable || !r.worst || !(r.requirement > 0.0))
        return std::nullopt;
    const double conservative = r.at_least ? std::min(r.best.value_or(*r.worst), *r.worst)
                                           : std::max(r.best.value_or(*r.worst), *r.worst);
    return r.at_least ? conservative / r.requirement - 1.0 : 1.0 - conservative / r.requirement;
}

Ranking rankCandidates(const std::vector<Verdict>& verdicts, Kind kind) {
    Ranking k;
    k.kind = kind;
    for (const Verdict& v : verdicts) {
        if (!v.entry || v.entry->kind != kind)
            continue;
        k.candidates.push_back(candidateOf(v));
        switch (v.level) {
        case Level::Pass:
            ++k.passing;
            break;
        case Level::Possible:
            ++k.possible;
            break;
        case Level::Unknown:
            ++k.unknown;
            break;
        case Level::Fail:
            ++k.failing;
            break;
        case Level::NotApplicable:
            break;
        }
    }
    std::stable_sort(k.candidates.begin(), k.candidates.end(), better);
    k.summary = summaryOf(k);
    k.advice = adviceOf(k);
    return k;
}

std::vector<Ranking> rankAllKinds(const std::vector<Verdict>& verdicts) {
    std::vector<Ranking> out;
    for (const Kind kind : enumValues<Kind>()) {
        const bool present = std::any_of(verdicts.begin(), verdicts.end(),
                                         [&](const Verdict& v) { return v.entry && v.entry->kind == kind; });
        if (present)
            out.push_back(rankCandidates(verdicts, kind));
    }
    return out;
}

std::string requirementRows(const std::string& check) {
    static const std::string travel = "requirements.linear_travel_pp, requirements.angular_travel_pp";
    if (check == "force_box" || check == "force_ball")
        return "payload.mass, payload.inertia, " + travel + " and requirements.bandwidth (F ∝ m Δ f²)";
    if (check == "stroke" || check == "joint_angle" || check == "fatigue_life" || check == "range")
        return travel;
    if (check == "force_stroke_line")
        return "the force and stroke rows: payload.mass, " + travel + ", requirements.bandwidth";
    if (check == "resolution" || check == "backlash")
        return travel + " (ε × s_req)";
    if (check == "speed")
        return travel + " and requirements.bandwidth (v ∝ Δ f)";
    if (check == "bandwidth" || check == "first_mode")
        return "requirements.bandwidth";
    if (check == "bending_frequency")
        return "requirements.bandwidth and plates.platform.thickness";
    if (check == "thermal_expansion")
        return "the chosen actuator's stroke margin";
    return {};
}

std::string levelMark(Level level) {
    switch (level) {
    case Level::Pass:
        return "✓";
    case Level::Possible:
        return "~";
    case Level::Unknown:
        return "?";
    case Level::Fail:
        return "✗";
    case Level::NotApplicable:
        break;
    }
    return "–";
}

std::string formatReasonLine(const Reason& r) {
    std::string out = levelMark(r.level) + " " + r.check + ": ";
    if (r.level == Level::NotApplicable)
        return out + "not applicable (" + r.note + ")";
    if (!r.worst)
        out += r.figure + " not given";
    else if (r.best && *r.best != *r.worst)
        out += formatFigure(std::min(*r.worst, *r.best), r.unit) + " to " +
               formatFigure(std::max(*r.worst, *r.best), r.unit) + " offered";
    else
        out += formatFigure(*r.worst, r.unit) + " offered";
    out += ", " + formatFigure(r.requirement, r.unit) + (r.at_least ? " needed" : " allowed");
    if (!r.requirement_name.empty())
        out += " (" + r.requirement_name + ")";
    else if (!r.figure.empty() && r.worst)
        out += " (" + r.figure + ")";
    const auto s = reasonShortfall(r);
    if (s && *s > 1.0)
        return out + ": " + formatShortfall(*s) + " short";
    auto percent = [](double m) { return std::string(m >= 0.0 ? "+" : "") + number(100.0 * m) + " %"; };
    const auto m = reasonMargin(r);
    if (m && r.level == Level::Possible && s && *s > 0.0)
        return out + ": depends on the product, " + percent(*m) + " to " +
               percent(r.at_least ? 1.0 / *s - 1.0 : 1.0 - *s);
    if (m)
        out += ": " + percent(*m);
    return out;
}

std::string formatShortfall(double s) {
    if (!std::isfinite(s))
        return "×∞";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "×%.4g", s);
    return buffer;
}

} // namespace stewart::catalogue
