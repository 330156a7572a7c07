// The design section: where the report came from, and every parameter of the parameter table.
#include "stewart/model/parameters.h"
#include "stewart/report/format.h"
#include "stewart/report/sections.h"
#include "stewart/support/version.h"

#include <chrono>
#include <ctime>

namespace stewart::report {
namespace {

std::string utcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &utc);
    return buffer;
}

Cell parameterValue(const ParameterSpec& spec, const Design& design) {
    if (!isPresent(spec, design))
        return textCell("absent (ideal)");
    if (spec.type != ParameterType::Real)
        return textCell(describeValue(spec, design));
    return numberCell(spec.get(design), spec.display_scale, std::string(spec.display_unit), 8);
}

} // namespace

Section designSection(const ReportInput& input) {
    const Design& design = input.design;
    Section section;
    Table source{.header = {"", ""}, .caption = "Source of this report"};
    source.rows.push_back({textCell("design"), textCell(design.name)});
    source.rows.push_back({textCell("design file"), textCell(input.design_path)});
    source.rows.push_back({textCell("SHA-256 of the file"), textCell(input.content_hash)});
    source.rows.push_back({textCell("geometry kind"), textCell(std::string(enumName(design.kind)))});
    source.rows.push_back({textCell("program"), textCell(std::string("Stewart Designer ") + kVersion)});
    source.rows.push_back(
        {textCell("date"), textCell(input.options.date.empty() ? utcNow() : input.options.date)});
    section.blocks.push_back(std::move(source));

    Table parameters{.header = {"group", "parameter", "name", "value", "unit"},
                     .caption = "Every parameter of the design (the parameter table; display units)"};
    for (const ParameterSpec& spec : designParameters()) {
        if (!appliesTo(spec, design.kind))
            continue;
        Cell value = parameterValue(spec, design);
        value.unit.clear(); // the unit has its own column
        parameters.rows.push_back({textCell(std::string(spec.group)), textCell(std::string(spec.label)),
                                   textCell(std::string(spec.name)), value,
                                   textCell(std::string(spec.display_unit))});
    }
    section.blocks.push_back(std::move(parameters));

    Table joints{.header = {"joint", "b_i x", "b_i y", "b_i z", "a_i x", "a_i y", "a_i z"},
                 .caption = "Joints: b_i in the base frame B, a_i in the platform frame P [mm]"};
    for (int i = 0; i < 6; ++i)
        joints.rows.push_back({textCell(std::to_string(i + 1)), numberCell(design.base_joints(0, i), 1e3, ""),
                               numberCell(design.base_joints(1, i), 1e3, ""),
                               numberCell(design.base_joints(2, i), 1e3, ""),
                               numberCell(design.platform_joints(0, i), 1e3, ""),
                               numberCell(design.platform_joints(1, i), 1e3, ""),
                               numberCell(design.platform_joints(2, i), 1e3, "")});
    section.blocks.push_back(std::move(joints));
    return section;
}

} // namespace stewart::report
