#include "stewart/report/sections.h"

#include <algorithm>
#include <array>

namespace stewart::report {
namespace {

// The report's sections in order; a new analysis is one row (and its section_*.cpp).
constexpr std::array<SectionSpec, 9> kSections{{
    {"design", "Design", designSection},
    {"plan", "Plan view and 3D view", planSection},
    {"merit", "Figures of merit at home", meritSection},
    {"sizing", "Requirements and sizing", sizingSection},
    {"workspace", "Workspace, dexterity and GCI", workspaceSection},
    {"maps", "Heat maps", mapsSection},
    {"dynamics", "Dynamics", dynamicsSection},
    {"components", "Components", componentsSection},
    {"requirements", "Requirements: pass/fail", requirementsSection},
}};

} // namespace

std::span<const SectionSpec> reportSections() {
    return kSections;
}

std::string sectionIdList() {
    std::string list;
    for (const auto& spec : kSections)
        list += (list.empty() ? "" : ",") + std::string(spec.id);
    return list;
}

Result<Report> makeReport(const ReportInput& input, const std::vector<std::string>& ids) {
    Problems problems;
    for (const auto& id : ids)
        if (std::none_of(kSections.begin(), kSections.end(),
                         [&](const SectionSpec& s) { return s.id == id; }))
            problems.push_back(
                Problem{"", "sections", "unknown section '" + id + "'; valid: " + sectionIdList()});
    if (!problems.empty())
        return Result<Report>{std::nullopt, std::move(problems)};
    Report report{.title = "Design report: " + input.design.name};
    for (const auto& spec : kSections)
        if (ids.empty() || std::find(ids.begin(), ids.end(), spec.id) != ids.end()) {
            Section section = spec.make(input);
            section.id = spec.id;
            section.title = spec.title;
            report.sections.push_back(std::move(section));
        }
    return Result<Report>{std::move(report), {}};
}

} // namespace stewart::report
