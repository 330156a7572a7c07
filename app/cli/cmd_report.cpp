// stewart-cli report: the design report (docs/report.md) as one self-contained HTML file and/or a vector PDF.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/report/content_hash.h"
#include "stewart/report/html.h"
#include "stewart/report/sections.h"

#ifdef STEWART_CLI_PDF
#include "stewart/pdf/report_pdf.h"
#endif

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace stewart::cli {
namespace {

std::string fileHash(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return "n/a (the file could not be read again)";
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return report::sha256Hex(bytes.str());
}

//! The comma-separated names of `text`, empty ones dropped.
std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> items = split(text, ',');
    std::erase(items, std::string());
    return items;
}

int run(const Invocation& in) {
    const auto html = in.args.value("html");
    const auto pdf = in.args.value("pdf");
    if (!html && !pdf) {
        in.err << "stewart-cli report: --html FILE or --pdf FILE is required\n";
        return kExitUsage;
    }
#ifndef STEWART_CLI_PDF
    if (pdf) {
        in.err << "--pdf: this stewart-cli was built without Qt (STEWART_BUILD_GUI=OFF), so it cannot write "
                  "PDF; "
                  "use --html\n";
        return kExitInvalid;
    }
#endif
    if ((html && !mayOverwrite(in.args, in.err, "html", *html)) ||
        (pdf && !mayOverwrite(in.args, in.err, "pdf", *pdf)))
        return kExitInvalid;
    OptionReader read(in.args, in.err);
    report::ReportInput input{
        .design = in.file.design, .design_path = in.design_path, .content_hash = fileHash(in.design_path)};
    read.integer("threads", 1, input.options.threads);
    if (!read.ok())
        return kExitInvalid;
    input.options.view_note =
        "stewart-cli does not render the 3D view (VTK lives in the GUI's library); File > "
        "Export report in stewart-designer includes it.";
    const auto made = report::makeReport(input, splitList(in.args.value("sections").value_or("")));
    if (!made.ok()) {
        printOptionProblems(in.err, in.design_path, made.problems, "sections");
        return kExitInvalid;
    }
    const bool force = in.args.flag("force");
    std::vector<std::string> written;
    if (html) {
        const Problems problems = writeFileAtomically(*html, report::renderHtml(*made.value), force);
        printProblems(in.err, problems, "--html: ");
        if (!problems.empty())
            return kExitInvalid;
        written.push_back(*html);
    }
#ifdef STEWART_CLI_PDF
    if (pdf) {
        const auto bytes = report::renderPdf(*made.value);
        if (!bytes.ok()) {
            printProblems(in.err, bytes.problems, "--pdf: ");
            return kExitInvalid;
        }
        const Problems problems = writeFileAtomically(*pdf, *bytes.value, force);
        printProblems(in.err, problems, "--pdf: ");
        if (!problems.empty())
            return kExitInvalid;
        written.push_back(*pdf);
    }
#endif
    if (in.args.flag("json")) {
        nlohmann::ordered_json j;
        j["files"] = written;
        auto sections = nlohmann::ordered_json::array();
        for (const auto& section : made.value->sections)
            sections.push_back(section.id);
        j["sections"] = sections;
        in.out << j.dump(2) << "\n";
    } else {
        for (const auto& path : written)
            in.out << "wrote " << path << "\n";
    }
    return kExitSuccess;
}

const std::string kDetails =
    "sections (--sections, comma-separated, in report order): " + report::sectionIdList() +
    R"( (default: all).
The design with every parameter, its file and SHA-256, the program version and the date; the plan view
(the study's Figure 1); |det J'|, κ_2, κ_F, singular values and leg lengths at home; the study's Table 1
with the actuator sizing; workspace volumes, dexterity index and GCI with their standard errors; heat maps
of 1/κ_F; modes, step and Bode plots against requirements.bandwidth; components; one pass/fail table of
every requirement with its margin. Sample counts: docs/report.md (also stated in the report).
--html: one self-contained file (inline SVG figures); --pdf: vector figures, extractable text (Qt's
offscreen platform, no X server). Files are written atomically and never over an existing file unless
--force.

output (--json): files (the files written), sections (their ids, in order).

exit status: 0 success; 2 bad usage; 3 invalid design file or argument, an existing file, a write error.
)";

} // namespace

Command reportCommand() {
    return {
        .name = "report",
        .synopsis = "DESIGN (--html FILE | --pdf FILE) [--sections LIST] [--force]",
        .summary =
            "The design report: design, plan view, figures of merit, sizing, workspace, maps, dynamics "
            "and a pass/fail table of every requirement, as HTML or PDF.",
        .details = kDetails,
        .options = {{"html", "FILE", "write the report as one self-contained HTML file"},
                    {"pdf", "FILE", "write the report as PDF (vector figures)"},
                    {"sections", "LIST", "only these sections, comma-separated (default: all)"},
                    {"force", "", "replace an existing FILE"},
                    threadsOption(),
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
