// stewart-cli choose: every catalogue entry with its verdict on the design (docs/catalogue.md), and writing
// a chosen entry into the design.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/ranking.h"
#include "stewart/catalogue/verdicts.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <ostream>

namespace stewart::cli {
namespace {

using namespace stewart::catalogue;
using Json = nlohmann::ordered_json;

Json optionalJson(const std::optional<double>& x) {
    return x ? Json(*x) : Json(nullptr);
}

Json verdictJson(const Verdict& v) {
    Json j;
    j["kind"] = std::string(enumName(v.entry->kind));
    j["id"] = v.entry->id;
    j["name"] = v.entry->name;
    j["technology"] = v.entry->technology;
    j["level"] = v.entry->level;
    j["catalogue"] = v.entry->catalogue;
    j["verdict"] = std::string(enumName(v.level));
    Json reasons = Json::array();
    for (const Reason& r : v.reasons) {
        Json x;
        x["check"] = r.check;
        x["figure"] = r.figure;
        x["worst"] = optionalJson(r.worst);
        x["best"] = optionalJson(r.best);
        x["relation"] = r.at_least ? ">=" : "<=";
        x["requirement_name"] = r.requirement_name;
        x["requirement"] = r.requirement;
        x["unit"] = r.unit;
        x["verdict"] = std::string(enumName(r.level));
        x["note"] = r.note;
        x["source"] = r.source;
        x["text"] = formatReason(r);
        const auto shortfall = reasonShortfall(r);
        x["shortfall"] = shortfall && std::isfinite(*shortfall) ? Json(*shortfall) : Json(nullptr);
        x["margin"] = optionalJson(reasonMargin(r));
        reasons.push_back(x);
    }
    j["reasons"] = reasons;
    j["info"] = v.info;
    return j;
}

Json rankingJson(const Ranking& k) {
    Json j;
    j["kind"] = std::string(enumName(k.kind));
    j["summary"] = k.summary;
    j["advice"] = k.advice;
    j["passing"] = k.passing;
    j["possible"] = k.possible;
    j["unknown"] = k.unknown;
    j["failing"] = k.failing;
    Json candidates = Json::array();
    for (const Candidate& c : k.candidates) {
        Json x;
        x["id"] = c.verdict->entry->id;
        x["verdict"] = std::string(enumName(c.verdict->level));
        x["shortfall"] = c.shortfall && std::isfinite(*c.shortfall) ? Json(*c.shortfall) : Json(nullptr);
        x["binding"] =
            c.binding >= 0 ? Json(c.verdict->reasons[static_cast<size_t>(c.binding)].check) : Json(nullptr);
        x["unknown"] = c.unknown;
        candidates.push_back(x);
    }
    j["candidates"] = candidates;
    return j;
}

//! "  [×14.13 short: stroke]" or "  [+2.2 % to spare: force_box]" after an entry's line.
std::string shortfallText(const Candidate& c) {
    if (!c.shortfall || c.binding < 0)
        return {};
    const Reason& b = c.verdict->reasons[static_cast<size_t>(c.binding)];
    if (*c.shortfall > 1.0)
        return "  [" + formatShortfall(*c.shortfall) + " short: " + b.check + "]";
    return {};
}

Json figuresJson(const DesignFigures& f) {
    Json j;
    j["force_box"] = optionalJson(f.force_box);
    j["force_ball"] = optionalJson(f.force_ball);
    j["stroke"] = f.stroke;
    j["speed"] = f.speed;
    j["bandwidth"] = f.bandwidth;
    j["joint_angle"] = f.joint_angle;
    j["joint_angle_set"] =
        f.joint_angle_workspace ? std::string(enumName(*f.joint_angle_workspace)) : std::string("travel_box");
    j["joint_angle_tolerance"] = f.joint_angle_tolerance;
    j["joint_angle_converged"] = f.joint_angle_converged;
    j["joint_angle_note"] = f.joint_angle_note;
    j["acceleration"] = f.acceleration;
    j["angular_rate"] = f.angular_rate;
    j["plate_radius"] = f.plate_radius;
    j["plate_thickness"] = f.plate_thickness;
    j["lowest_mode"] = optionalJson(f.lowest_mode);
    return j;
}

int run(const Invocation& in) {
    const UnitSystem units = in.units;
    OptionReader read(in.args, in.err);
    std::optional<Kind> kind;
    if (in.args.value("kind")) {
        Kind k{};
        if (!read.choice("kind", k))
            return kExitInvalid;
        kind = k;
    }
    VerdictSettings settings;
    if (in.args.value("joint-angle-workspace")) {
        workspace::WorkspaceKind k{};
        if (!read.choice("joint-angle-workspace", k))
            return kExitInvalid;
        settings.joint_angle_workspace = k;
    }
    const auto write = in.args.value("write");
    const auto choose = in.args.value("choose");
    if (write && !choose) {
        in.err << "--write: needs --choose ID (the entry to write into the design)\n";
        return kExitUsage;
    }
    Stopwatch clock;
    const Catalogue catalogue = loadCatalogues(catalogueFolderList(in.args.value("catalogue").value_or("")));
    printProblems(in.err, catalogue.errors, "catalogue: ");
    printProblems(in.err, catalogue.warnings, "catalogue: warning: ");

    DesignFile file = in.file;
    std::vector<std::string> changes;
    if (choose) {
        const Entry* entry = nullptr;
        for (const Entry& e : catalogue.entries)
            if (e.id == *choose && (!kind || e.kind == *kind))
                entry = entry ? entry : &e;
        if (!entry) {
            in.err << "--choose: '" << *choose << "': no loaded catalogue entry has this id"
                   << (kind ? " among the " + std::string(enumName(*kind)) : std::string()) << "\n";
            return kExitInvalid;
        }
        const auto applied = applyChoice(file.design, *entry, catalogue);
        if (!applied.ok()) {
            printProblems(in.err, applied.problems, "--choose: ");
            return kExitInvalid;
        }
        file.design = applied.value->design;
        changes = applied.value->changes;
        if (write) {
            const Problems problems = writeDesignFile(*write, file, in.args.flag("force"));
            printProblems(in.err, problems, "--write: ");
            if (!problems.empty())
                return kExitInvalid;
        }
    }
    const DesignFigures figures = designFigures(file.design, settings);
    std::vector<Verdict> verdicts;
    for (const Entry& e : catalogue.entries)
        if (!kind || e.kind == *kind)
            verdicts.push_back(judgeEntry(e, file.design, figures, catalogue, settings));
    const std::vector<Ranking> rankings = rankAllKinds(verdicts);
    const double seconds = clock.seconds();

    if (in.args.flag("json")) {
        Json j;
        j["design"] = file.design.name;
        j["figures"] = figuresJson(figures);
        j["chosen"] = choose ? Json(*choose) : Json(nullptr);
        j["changes"] = changes;
        Json entries = Json::array();
        for (const Verdict& v : verdicts)
            entries.push_back(verdictJson(v));
        j["entries"] = entries;
        Json ranked = Json::array();
        for (const Ranking& k : rankings)
            ranked.push_back(rankingJson(k));
        j["rankings"] = ranked;
        Json errors = Json::array();
        for (const Problem& p : catalogue.errors)
            errors.push_back(formatProblem(p));
        j["catalogue_errors"] = errors;
        in.out << j.dump(2) << "\n";
    } else {
        in.out << "design: " << file.design.name << "\n";
        in.out << "requirements at home: F_box " << human(figures.force_box, stewart::Dimension::Force, units)
               << ", F_ball " << human(figures.force_ball, stewart::Dimension::Force, units) << ", s_req "
               << human(figures.stroke, stewart::Dimension::SmallLength, units) << ", v_req "
               << human(figures.speed, stewart::Dimension::Velocity, units) << ", f_req "
               << human(figures.bandwidth, stewart::Dimension::Frequency, units) << ", θ_req "
               << human(figures.joint_angle, stewart::Dimension::Angle, units) << ", lowest mode "
               << human(figures.lowest_mode, stewart::Dimension::Frequency, units) << "\n";
        in.out << "θ_req " << jointAngleSetText(figures) << "\n";
        for (const std::string& c : changes)
            in.out << "chosen: " << c << "\n";
        for (const Ranking& k : rankings) {
            in.out << "\n" << enumName(k.kind) << "\n";
            in.out << "  summary: " << k.summary << "\n";
            for (const std::string& a : k.advice)
                in.out << "  advice: " << a << "\n";
            in.out << "  ranked, best first:\n";
            for (const Candidate& c : k.candidates) {
                const Verdict& v = *c.verdict;
                in.out << "  " << enumName(v.level) << "  " << v.entry->id << " — " << v.entry->name
                       << shortfallText(c) << "\n";
                for (const Reason& r : v.reasons)
                    in.out << "      " << formatReason(r) << "\n";
                for (const std::string& i : v.info)
                    in.out << "      " << i << "\n";
            }
        }
        in.out << "\n" << verdicts.size() << " entries judged in " << milliseconds(seconds) << "\n";
    }
    if (kind ? catalogue.ofKind(*kind).empty() : catalogue.entries.empty())
        return kExitInvalid;
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(Loads the shipped catalogue (share/stewart-designer/catalogue, or the source tree's resources/catalogue),
then $XDG_DATA_HOME/stewart-designer/catalogue (default ~/.local/share/...), then --catalogue DIR (several
folders separated by ':'). Bad catalogue data is reported on stderr (file, entry, field); the rest loads.
Each entry gets pass, possible (only the favourable end of a range passes), unknown (a figure is missing),
fail or not_applicable per check, and its worst as its verdict (docs/catalogue.md "Verdicts").
Each kind is ranked (docs/catalogue.md "Ranking and advice"): a one-line summary, advice (what to relax and by
how much for the closest failing entry, which entries meet its binding requirement, which are not ruled out),
then the entries best first: by verdict (pass, possible, unknown, fail; an entry without any known figure
last), then by shortfall, the largest ratio needed/offered (≥ checks) or offered/allowed (≤ checks) over the
known checks at the entry's favourable end (≤ 1 meets it; ×14.13 misses by that factor).
--choose ID writes the entry's figures into the design (struts, limits.joint_angle_max, sensors,
plates.platform.density) and records it under "components"; the verdicts are then of the new design.
θ_req, the joints' angle requirement, is the largest joint angle over the travel box's 64 corners, or with
--joint-angle-workspace KIND over the reachable workspace of KIND (position, orientation or full) about the
home pose under the leg-length and interference limits (the joint-angle limit lifted): sampled, then
refined by local constrained maximisation (NLopt COBYLA); its convergence is printed with it.

output (--json keys, SI): design, figures {force_box, force_ball [N], stroke [m], speed [m/s], bandwidth [Hz],
joint_angle [rad], joint_angle_set (travel_box, position, orientation or full), joint_angle_tolerance
[rad], joint_angle_converged, joint_angle_note, acceleration [m/s²], angular_rate [rad/s], plate_radius, plate_thickness [m], lowest_mode
[Hz]}, chosen, changes, entries [{kind, id, name, technology, level, catalogue, verdict, reasons [{check,
figure, worst, best, relation, requirement_name, requirement, unit, verdict, note, source, text, shortfall,
margin}], info}] in catalogue order, rankings [{kind, summary, advice [lines], passing, possible, unknown,
failing (entry counts), candidates [{id, verdict, shortfall, binding (the check that sets the shortfall),
unknown (checks without a figure)}] best first}], catalogue_errors. shortfall [unitless] is null when unknown
or infinite (nothing offered); margin [unitless] is at the conservative end (0.02 = 2 % to spare).

exit status: 0 success; 2 bad usage; 3 invalid design file or argument, an entry that cannot be chosen, or no
entry of the requested kind loaded.
)";

} // namespace

Command chooseCommand() {
    return {
        .name = "choose",
        .synopsis = "DESIGN [--kind actuators|sensors|joints|materials] [--catalogue DIR] [--choose ID] "
                    "[--write NEW.stewart.json] [--joint-angle-workspace KIND] [--json]",
        .summary =
            "Catalogue entries (actuators, sensors, joints, plate materials) judged against the design's "
            "requirements; choose one into the design.",
        .details = kDetails,
        .options = {{"kind", "KIND", "only this catalogue: actuators, sensors, joints or materials"},
                    {"catalogue", "DIR", "more catalogue files (folders separated by ':')"},
                    {"choose", "ID", "write this entry's figures into the design and judge the result"},
                    {"write", "FILE", "with --choose: write the new design to FILE"},
                    {"force", "", "with --write: overwrite FILE"},
                    {"joint-angle-workspace", "KIND",
                     "θ_req over the reachable workspace: position, orientation or full (default: the "
                     "travel box's corners)"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
