// stewart-cli choose: every catalogue entry with its verdict on the design (docs/catalogue.md), and writing
// a chosen entry into the design.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/catalogue/catalogue_json.h"
#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/ranking.h"
#include "stewart/catalogue/verdicts.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <ostream>

namespace stewart::cli {
namespace {

using namespace stewart::catalogue;
using Json = nlohmann::ordered_json;

//! "  [×14.13 short: stroke]" or "  [+2.2 % to spare: force_box]" after an entry's line.
std::string shortfallText(const Candidate& c) {
    if (!c.shortfall || c.binding < 0)
        return {};
    const Reason& b = c.verdict->reasons[static_cast<size_t>(c.binding)];
    if (*c.shortfall > 1.0)
        return "  [" + formatShortfall(*c.shortfall) + " short: " + b.check + "]";
    return {};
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
        const Json j =
            chooseToJson(file.design, figures, choose ? std::optional<std::string>(*choose) : std::nullopt,
                         changes, verdicts, catalogue.errors);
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
