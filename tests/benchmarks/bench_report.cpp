// The design report's time (target ≤ 3 s headless for the whole report of the shipped design).
// Not run by ctest:
//   QT_QPA_PLATFORM=offscreen build/release/tests/benchmarks/stewart-report-benchmarks
// - Report/Model: every section of the shipped design (reading and hashing the file included);
// - Report/Html, Report/Pdf: the model and one format; Report/HtmlAndPdf: the model once and both formats,
//   what `stewart-cli report DESIGN --html F --pdf F` computes (file writes excluded).
// Sample counts are the report's defaults (ReportOptions, docs/report.md).
#include "stewart/io/design_file.h"
#include "stewart/pdf/report_pdf.h"
#include "stewart/report/content_hash.h"
#include "stewart/report/html.h"
#include "stewart/report/sections.h"

#include <benchmark/benchmark.h>

#include <QGuiApplication>

#include <fstream>
#include <sstream>

namespace {

using namespace stewart;

constexpr const char* kDesign = STEWART_SOURCE_DIR "/resources/designs/tabletop-sos.stewart.json";

report::Report shippedReport() {
    std::ifstream in(kDesign, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const auto file = parseDesign(bytes.str(), kDesign);
    report::ReportInput input{
        .design = file.value->design, .design_path = kDesign, .content_hash = report::sha256Hex(bytes.str())};
    return *report::makeReport(input).value;
}

void Report_Model(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(shippedReport());
}

void Report_Html(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(report::renderHtml(shippedReport()));
}

void Report_Pdf(benchmark::State& state) {
    for (auto _ : state)
        benchmark::DoNotOptimize(report::renderPdf(shippedReport()));
}

void Report_HtmlAndPdf(benchmark::State& state) {
    size_t bytes = 0;
    for (auto _ : state) {
        const auto model = shippedReport();
        const std::string html = report::renderHtml(model);
        const auto pdf = report::renderPdf(model);
        bytes = html.size() + pdf.value->size();
        benchmark::DoNotOptimize(bytes);
    }
    state.counters["bytes"] = static_cast<double>(bytes);
}

BENCHMARK(Report_Model)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Report_Html)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Report_Pdf)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Report_HtmlAndPdf)->Unit(benchmark::kMillisecond)->UseRealTime();

} // namespace

int main(int argc, char** argv) {
    // The PDF needs Qt Gui; the offscreen platform needs no X server.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    int qt_argc = 1;
    QGuiApplication app(qt_argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
