// stewart-cli export: the assembled platform as STL or OBJ, and the plates' manufacturing sheets as SVG, DXF
// or PDF (docs/exports.md). PDF draws the sheet's SVG through Qt Gui on the offscreen platform
// (pdf/svg_pdf.h, the code File > Export uses); a build without Qt has no --pdf.
#include "command.h"
#include "options.h"
#include "output.h"

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/io/platform_mesh.h"

#ifdef STEWART_CLI_PDF
#include "stewart/pdf/svg_pdf.h"
#endif

#include <ostream>

namespace stewart::cli {
namespace {

struct Output {
    const char* option; // "stl"
    std::string path;
    std::string text;
};

int run(const Invocation& in) {
    const Design& design = in.file.design;
    OptionReader read(in.args, in.err);
    const std::optional<Pose> pose = read.pose(design);
    LengthUnit unit = LengthUnit::Millimetre;
    read.choice("length-unit", unit);
    MeshResolution resolution;
    read.integer("segments",
                 IntegerRange{.minimum = 3, .maximum = 1024, .expected = "an integer from 3 to 1024"},
                 resolution.circle_segments);
    std::optional<PlateSide> side;
    if (in.args.value("sheet")) {
        PlateSide s{};
        if (read.choice("sheet", s))
            side = s;
    }
    if (!pose || !read.ok())
        return kExitInvalid;
    const auto stl = in.args.value("stl");
    const auto obj = in.args.value("obj");
    const auto svg = in.args.value("svg");
    const auto dxf = in.args.value("dxf");
    const auto pdf = in.args.value("pdf");
    const bool sheet_file = svg || dxf || pdf;
    if (!stl && !obj && !sheet_file) {
        in.err
            << "export: nothing to write; give --stl, --obj, or --sheet base|platform with --svg, --dxf or "
               "--pdf\n";
        return kExitUsage;
    }
    if (sheet_file && !side) {
        in.err << (svg   ? "--svg"
                   : dxf ? "--dxf"
                         : "--pdf")
               << ": which plate? add --sheet base or --sheet platform\n";
        return kExitUsage;
    }
    if (side && !sheet_file) {
        in.err << "--sheet: give --svg FILE, --dxf FILE or --pdf FILE for the sheet\n";
        return kExitUsage;
    }
#ifndef STEWART_CLI_PDF
    if (pdf) {
        in.err << "--pdf: this stewart-cli was built without Qt (STEWART_BUILD_GUI=OFF), so it cannot write "
                  "PDF; write --svg and print it at 100 %\n";
        return kExitUsage;
    }
#endif
    const bool force = in.args.flag("force");
    bool refused = false;
    for (const auto& [name, path] :
         {std::pair{"stl", stl}, {"obj", obj}, {"svg", svg}, {"dxf", dxf}, {"pdf", pdf}})
        if (path && !mayOverwrite(in.args, in.err, name, *path))
            refused = true;
    if (refused)
        return kExitInvalid;

    std::vector<Output> outputs;
    if (stl || obj) {
        const auto mesh = platformMesh(design, *pose, resolution);
        if (!mesh.ok()) {
            printProblems(in.err, mesh.problems, "--pose: ");
            return kExitInvalid;
        }
        if (stl)
            outputs.push_back({"stl", *stl, meshToStl(*mesh.value, unit, design.name)});
        if (obj)
            outputs.push_back({"obj", *obj, meshToObj(*mesh.value, unit, design.name)});
    }
    if (side) {
        const PlateSheet sheet = plateSheet(design, *side);
        if (svg)
            outputs.push_back({"svg", *svg, plateSheetSvg(sheet)});
        if (dxf)
            outputs.push_back({"dxf", *dxf, plateSheetDxf(sheet)});
#ifdef STEWART_CLI_PDF
        if (pdf) {
            auto bytes = report::plateSheetPdf(sheet);
            if (!bytes.ok()) {
                printProblems(in.err, bytes.problems, "--pdf: ");
                return kExitInvalid;
            }
            outputs.push_back({"pdf", *pdf, std::move(*bytes.value)});
        }
#endif
    }
    nlohmann::ordered_json files = nlohmann::ordered_json::array();
    for (const Output& o : outputs) {
        const Problems problems = writeFileAtomically(o.path, o.text, force);
        printProblems(in.err, problems, "--" + std::string(o.option) + ": ");
        if (!problems.empty())
            return kExitInvalid;
        if (!in.args.flag("json"))
            in.out << "wrote " << o.path << " (" << o.text.size() << " bytes)\n";
        files.push_back({{"option", o.option}, {"path", o.path}, {"bytes", o.text.size()}});
    }
    if (in.args.flag("json"))
        in.out << nlohmann::ordered_json{{"length_unit", enumName(unit)}, {"files", files}}.dump(2) << "\n";
    return kExitSuccess;
}

constexpr const char* kDetails =
    R"(--stl: binary STL, one solid of all parts; the 80-byte header names the unit. --obj: Wavefront OBJ, one
group per part (base_plate, platform_plate, leg_i_body, leg_i_rod, base_joint_i, platform_joint_i), the
unit in its first comment. Both show the platform at --pose (default: home) with the plates' thickness, each
leg as actuator body and rod and the joints as spheres, each part a closed mesh, in B's frame.
--sheet base|platform with --svg, --dxf and/or --pdf: the plate's manufacturing sheet at 1:1 in mm (outline,
joint holes and their coordinate table, datum = plate centre and x axis, assembly table of the home leg
lengths and joint angles); DXF is R12 ASCII with the plate centre at the origin; PDF is the SVG on one page of
its size (print at 100 %), the same as the GUI's File > Export writes.
Files are written atomically and never over an existing file unless --force. The exit status: 0 written, 2 nothing
to write or no --sheet for --svg/--dxf/--pdf, 3 when a file exists or a leg has zero length at --pose.
--json: {length_unit, files: [{option, path, bytes}]}; otherwise a line per file written.)";

} // namespace

Command exportCommand() {
    return {
        .name = "export",
        .synopsis =
            "DESIGN [--stl FILE] [--obj FILE] [--sheet base|platform (--svg FILE | --dxf FILE | --pdf FILE)] "
            "[--pose x,y,z,rx,ry,rz] [--length-unit m|mm] [--segments N] [--force] [--json]",
        .summary = "The assembled platform as STL/OBJ, a plate's manufacturing sheet as SVG/DXF/PDF.",
        .details = kDetails,
        .options = {{"stl", "FILE", "write the platform's mesh as binary STL"},
                    {"obj", "FILE", "write the platform's mesh as OBJ (a group per part)"},
                    {"sheet", "base|platform", "the plate whose manufacturing sheet --svg/--dxf/--pdf write"},
                    {"svg", "FILE", "write the plate sheet as SVG (1:1, mm)"},
                    {"dxf", "FILE", "write the plate sheet as DXF R12 (mm)"},
                    {"pdf", "FILE", "write the plate sheet as PDF (one page, 1:1)"},
                    poseOption(),
                    {"length-unit", "m|mm", "length unit of --stl and --obj (default mm)"},
                    {"segments", "N", "facets around each circle of the mesh (default 96)"},
                    {"force", "", "replace existing files"},
                    jsonOption()},
        .run = run,
    };
}

} // namespace stewart::cli
