// The autosave's cost on the GUI thread (docs/reliability.md, "Never lose work"): the time Autosave::saveNow
// blocks the GUI thread — the snapshot taken (the Design copied, the file's kept document shared, the pose
// offset, the path, the name, the time) and the job handed to the worker; the recovery text (the design file
// as Save writes it) is made and written on the worker and not counted. For the shipped design, the shipped
// general 6-6 design, and general designs whose files keep 1 MiB and 3.5 MiB of keys the program does not
// know (a design file may hold up to 4 MiB; every key is kept and autosaved). Not run by ctest:
//   build/release/tests/benchmarks/stewart-gui-benchmarks --benchmark_filter=Autosave
// Manual time = the GUI thread's time in saveNow per autosave; recovery_kB = the size of the recovery file.

#include "stewart/widgets/document/autosave.h"
#include "stewart/widgets/document/design_document.h"

#include <benchmark/benchmark.h>

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <fstream>
#include <string>

namespace {

using namespace stewart;
using namespace stewart::widgets;

//! `design` (a path under resources/designs) with `extra_bytes` of unknown keys added ("notes": strings of
//! 100 characters), written into `dir`; its path.
QString designWithExtras(const QString& dir, const char* design, long extra_bytes) {
    std::ifstream in(std::string(STEWART_SOURCE_DIR "/resources/designs/") + design);
    nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
    nlohmann::ordered_json notes = nlohmann::ordered_json::array();
    for (long bytes = 0; bytes < extra_bytes; bytes += 106)
        notes.push_back(std::string(100, static_cast<char>('a' + notes.size() % 26)));
    if (extra_bytes > 0)
        j["notes"] = notes;
    const QString path = dir + QStringLiteral("/design.stewart.json");
    std::ofstream(path.toStdString()) << j.dump(2) << "\n";
    return path;
}

void autosaveCost(benchmark::State& state, const char* design, long extra_bytes) {
    QTemporaryDir dir;
    DesignDocument document;
    const Problems problems = document.open(designWithExtras(dir.path(), design, extra_bytes));
    if (!problems.empty()) {
        state.SkipWithError("the design does not open");
        return;
    }
    Autosave autosave(&document, dir.path() + QStringLiteral("/recovery"));
    autosave.setDelayMs(60 * 60 * 1000); // only saveNow writes
    QSignalSpy written(&autosave, &Autosave::written);
    long k = 0;
    for (auto _ : state) {
        document.setName(QStringLiteral("autosave benchmark %1").arg(++k)); // modified: there is work to save
        QElapsedTimer clock;
        clock.start();
        autosave.saveNow();
        state.SetIterationTime(static_cast<double>(clock.nsecsElapsed()) * 1e-9);
        if (!written.wait(60000)) {
            state.SkipWithError("the autosave was not written");
            return;
        }
    }
    state.counters["recovery_kB"] = static_cast<double>(QFileInfo(autosave.recoveryPath()).size()) / 1e3;
}

void AutosaveShippedDesign(benchmark::State& state) {
    autosaveCost(state, "tabletop-sos.stewart.json", 0);
}
void AutosaveGeneralDesign(benchmark::State& state) {
    autosaveCost(state, "general-6-6.stewart.json", 0);
}
void AutosaveGeneralDesign1MiB(benchmark::State& state) {
    autosaveCost(state, "general-6-6.stewart.json", 1L << 20);
}
void AutosaveGeneralDesign3_5MiB(benchmark::State& state) {
    autosaveCost(state, "general-6-6.stewart.json", 7L << 19);
}
BENCHMARK(AutosaveShippedDesign)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(AutosaveGeneralDesign)->UseManualTime()->Unit(benchmark::kMicrosecond);
BENCHMARK(AutosaveGeneralDesign1MiB)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(AutosaveGeneralDesign3_5MiB)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
