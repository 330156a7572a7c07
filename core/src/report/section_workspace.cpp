// Workspace volumes (position, orientation) and the dexterity index and GCI, with their standard errors.
#include "stewart/report/format.h"
#include "stewart/report/sections.h"
#include "stewart/workspace/dexterity.h"
#include "stewart/workspace/reachable.h"

#include <numbers>

namespace stewart::report {
namespace {

std::string problemText(const Problems& problems) {
    std::string text;
    for (const auto& p : problems)
        text += (text.empty() ? "" : "; ") + (p.path.empty() ? "" : p.path + ": ") + p.message;
    return text;
}

} // namespace

Section workspaceSection(const ReportInput& input) {
    const Design& design = input.design;
    const ReportOptions& o = input.options;
    Section section;
    Table volumes{.header = {"workspace", "volume", "standard error", "samples (reachable)", "converged"},
                  .caption =
                      "Reachable workspace at home: positions at the home orientation, orientations at the "
                      "home position (randomised QMC, 16 replicas, seed 1, target relative error " +
                      formatNumber(o.workspace_tolerance * 100, 3) + " %)"};
    std::string why;
    for (const auto kind : {workspace::WorkspaceKind::Position, workspace::WorkspaceKind::Orientation}) {
        workspace::WorkspaceOptions w{.kind = kind,
                                      .pose = design.homePose(),
                                      .tolerance = o.workspace_tolerance,
                                      .min_samples = o.workspace_min_samples,
                                      .threads = o.threads};
        const auto result = workspace::reachableWorkspace(design, w);
        const bool position = kind == workspace::WorkspaceKind::Position;
        // Volumes of positions in the unit table's cm³; of orientations in rad³ (no row: not a figure of
        // any other face).
        const auto volumeCell = [position](double volume, int digits) {
            return position ? numberCell(volume, Dimension::Volume, digits)
                            : numberCell(volume, 1.0, "rad³", digits);
        };
        if (!result.ok()) {
            volumes.rows.push_back({textCell(std::string(workspace::workspaceKindName(kind))),
                                    textCell("n/a"), textCell("n/a"), textCell("n/a"), textCell("no")});
            why = problemText(result.problems);
            continue;
        }
        const auto& v = *result.value;
        volumes.rows.push_back(
            {textCell(std::string(workspace::workspaceKindName(kind))), volumeCell(v.volume, 6),
             volumeCell(v.volume_error, 3),
             textCell(std::to_string(v.samples) + " (" + std::to_string(v.reachable_samples) + ")"),
             textCell(v.converged ? "yes" : "no")});
    }
    section.blocks.push_back(std::move(volumes));
    if (!why.empty())
        section.blocks.push_back(Paragraph{"The workspace volumes cannot be computed: " + why + "."});

    const auto& q = design.requirements;
    workspace::DexterityOptions d{.pose = design.homePose(),
                                  .gci_domain = workspace::GciDomain::ReachableWorkspace,
                                  .tolerance = o.dexterity_tolerance,
                                  .min_samples = o.dexterity_min_samples,
                                  .threads = o.threads};
    d.half_ranges << q.linear_travel_pp / 2, q.linear_travel_pp / 2, q.linear_travel_pp / 2,
        q.angular_travel_pp / 2, q.angular_travel_pp / 2, q.angular_travel_pp / 2;
    const auto dex = workspace::dexterity(design, d);
    Table index{.header = {"index", "value", "standard error"},
                .caption = "κ = κ_F of J'. V* = home ± half the travel of Table 1 (±" +
                           quantity(q.linear_travel_pp / 2, Dimension::SmallLength) + ", ±" +
                           formatNumber(q.angular_travel_pp / 2 * 1e3) +
                           " mrad); the GCI is the mean 1/κ over the whole 6D reachable workspace"};
    if (dex.ok()) {
        const auto& r = *dex.value;
        index.rows.push_back({textCell("dexterity index 1/mean κ over V*"),
                              numberCell(r.dexterity_index, Dimension::Dimensionless),
                              numberCell(r.dexterity_index_error, Dimension::Dimensionless, 3)});
        index.rows.push_back(
            {textCell("global conditioning index mean 1/κ"),
             numberCell(r.global_conditioning_index, Dimension::Dimensionless),
             numberCell(r.global_conditioning_index ? std::optional(r.global_conditioning_index_error)
                                                    : std::nullopt,
                        Dimension::Dimensionless, 3)});
        index.rows.push_back({textCell("reachable fraction of V*"),
                              numberCell(r.reachable_fraction, Dimension::Dimensionless), textCell("")});
        index.rows.push_back({textCell("samples of V* / of the workspace box"),
                              textCell(std::to_string(r.samples) + " / " + std::to_string(r.gci_samples)),
                              textCell("")});
        section.blocks.push_back(std::move(index));
        if (r.singular_samples > 0)
            section.blocks.push_back(Paragraph{"V* holds singular poses: the dexterity index is 0 there."});
    } else {
        section.blocks.push_back(
            Paragraph{"The dexterity index and GCI cannot be computed: " + problemText(dex.problems) + "."});
    }
    return section;
}

} // namespace stewart::report
