#pragma once
//! The sections of the design report (docs/report.md). A section is one function from the design, the file
//! it came from and the options to a Section (document.h); the table `reportSections` lists them in order,
//! and a new analysis adds one row. A section whose data cannot be computed (a singular home pose, no
//! controller) says why in a sentence instead of failing.
#include "stewart/model/design.h"
#include "stewart/report/document.h"
#include "stewart/support/problems.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::report {

//! Sample counts and inputs of one report; the defaults keep the shipped design's report under a second.
struct ReportOptions {
    std::string date{};                //!< shown as the report's date (ISO 8601); empty = now (UTC)
    int workspace_min_samples = 16384; //!< first round of the workspace volumes (all replicas)
    double workspace_tolerance = 0.02; //!< target relative standard error of the volumes [unitless]
    int dexterity_min_samples = 1024;  //!< first round of DI and GCI
    double dexterity_tolerance = 0.01; //!< target relative standard error of DI and GCI [unitless]
    int map_resolution = 41;           //!< cells along each axis of a heat map
    int response_points = 120;         //!< frequencies of the Bode plots
    //! Simulated step response [s]; 0 = six time constants of the slowest closed-loop pole, within 5 ms to
    //! 0.5 s.
    double step_duration = 0.0;
    double step_amplitude = 1e-6; //!< step on z [m]
    int threads = 0;              //!< workers (0 = all cores)
    Image view_image{};           //!< the 3D view; empty png = not rendered
    std::string view_note{};      //!< why there is no 3D view image (when png is empty)
};

struct ReportInput {
    Design design{};
    std::string design_path{};  //!< the file as given
    std::string content_hash{}; //!< SHA-256 of the file's bytes (content_hash.h)
    ReportOptions options{};
};

struct SectionSpec {
    std::string_view id{};    //!< `design`, `plan`, ... (--sections)
    std::string_view title{}; //!< "Design"
    Section (*make)(const ReportInput& input) = nullptr;
};

//! Every section, in report order.
std::span<const SectionSpec> reportSections();

//! The ids of reportSections, comma-separated, for help and messages.
std::string sectionIdList();

//! The report of `input` with the sections `ids` (empty: all), in report order. Problems: an unknown id
//! (naming it and the valid ones).
Result<Report> makeReport(const ReportInput& input, const std::vector<std::string>& ids = {});

// The section functions (one file each in core/src/report).
Section designSection(const ReportInput& input);       // section_design.cpp
Section planSection(const ReportInput& input);         // section_plan.cpp
Section meritSection(const ReportInput& input);        // section_merit.cpp
Section sizingSection(const ReportInput& input);       // section_sizing.cpp
Section workspaceSection(const ReportInput& input);    // section_workspace.cpp
Section mapsSection(const ReportInput& input);         // section_maps.cpp
Section dynamicsSection(const ReportInput& input);     // section_dynamics.cpp
Section componentsSection(const ReportInput& input);   // section_components.cpp
Section requirementsSection(const ReportInput& input); // section_requirements.cpp

} // namespace stewart::report
