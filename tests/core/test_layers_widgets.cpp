// The libraries, the GUI's parts and the programs (docs/architecture.md): every #include of core/, pdf/,
// widgets/ and app/ is checked against the libraries' graph (the CLI uses the core and pdf, never the
// widgets), every #include of widgets/ against the graph of the GUI's parts, each part's public headers sit
// in its own folder of widgets/include/stewart/widgets/, and every arrow of both graphs is one the code
// needs. The graphs are read from the document, as test_layers reads the core's.
#include "stewart/test/layer_rules.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace stewart::test;

namespace {

const fs::path kSource = fs::weakly_canonical(STEWART_SOURCE_DIR);
const fs::path kWidgets = kSource / "widgets";
const fs::path kPublic = kWidgets / "include/stewart/widgets";

std::string document() {
    return readText(kSource / "docs/architecture.md");
}

bool isUnder(const fs::path& path, const fs::path& root) {
    const auto rel = fs::relative(path, root);
    return !rel.empty() && *rel.begin() != "..";
}

//! The part of a widgets file: widgets/<part>/... or widgets/include/stewart/widgets/<part>/...; "" when it
//! is in neither (widgets/CMakeLists.txt, a flat public header).
std::string partOf(const fs::path& path) {
    const fs::path rel = fs::relative(path, isUnder(path, kPublic) ? kPublic : kWidgets);
    return rel.has_parent_path() ? rel.begin()->string() : std::string();
}

std::string moduleOf(const fs::path& rel) {
    fs::path module = rel;
    module.replace_extension();
    return module.generic_string();
}

//! Every source and header of widgets/ with its includes resolved to parts: "stewart/widgets/<p>/x.h" is
//! part p's public header, a quoted include found beside the file a private header of the part it lies in.
//! Includes of the core, pdf, Qt and VTK are not the parts' business (the libraries' graph checks them).
std::vector<ScannedFile> scanWidgets() {
    std::vector<ScannedFile> files;
    for (const fs::path& path : filesUnder(kWidgets, {".h", ".cpp"})) {
        ScannedFile f;
        f.path = fs::relative(path, kSource).generic_string();
        f.unit = partOf(path);
        if (f.unit.empty())
            f.unit = "(no part: " + f.path + ")";
        f.module = moduleOf(fs::relative(path, isUnder(path, kPublic) ? kPublic : kWidgets));
        for (const IncludeLine& inc : readIncludes(path)) {
            const std::string& t = inc.target;
            if (t.starts_with("stewart/widgets/")) {
                const fs::path rel = t.substr(16);
                const std::string part = rel.has_parent_path() ? rel.begin()->string() : "(a flat header)";
                f.uses.push_back({part, moduleOf(rel), t, inc.line});
            } else if (inc.quoted && !t.starts_with("stewart/")) {
                const fs::path beside = fs::weakly_canonical(path.parent_path() / t);
                if (!fs::exists(beside) || !isUnder(beside, kWidgets))
                    continue; // generated (moc) or outside widgets/: not a part's header
                const std::string part = partOf(beside);
                f.uses.push_back({part == f.unit ? part : "(a private header of " + part + ")",
                                  moduleOf(fs::relative(beside, kWidgets)), t, inc.line});
            }
        }
        files.push_back(std::move(f));
    }
    return files;
}

struct Library {
    std::string name;
    fs::path root;
};

const std::vector<Library>& libraries() {
    static const std::vector<Library> all = {{"core", kSource / "core"},   {"pdf", kSource / "pdf"},
                                             {"widgets", kWidgets},        {"cli", kSource / "app/cli"},
                                             {"gui", kSource / "app/gui"}, {"python", kSource / "python"}};
    return all;
}

std::string libraryOf(const fs::path& path) {
    for (const auto& l : libraries())
        if (isUnder(path, l.root))
            return l.name;
    return {};
}

//! Every source and header of core/, pdf/, widgets/, app/cli/ and app/gui/ with its includes resolved to
//! libraries: "stewart/widgets/..." widgets, "stewart/pdf/..." pdf, "stewart/<layer>/..." core; a quoted
//! include found beside the file belongs to the library it lies in, and is private to it.
std::vector<ScannedFile> scanLibraries() {
    const LayerGraph core = documentedGraph(document(), "core");
    std::vector<ScannedFile> files;
    for (const auto& lib : libraries()) {
        for (const fs::path& path : filesUnder(lib.root, {".h", ".cpp", ".in"})) {
            ScannedFile f{fs::relative(path, kSource).generic_string(), lib.name, "", {}};
            for (const IncludeLine& inc : readIncludes(path)) {
                const std::string& t = inc.target;
                std::string unit;
                if (t.starts_with("stewart/")) {
                    const std::string first = t.substr(8, t.find('/', 8) - 8);
                    unit = first == "widgets" || first == "pdf" ? first
                           : core.has(first)                    ? "core"
                                                                : "(stewart/" + first + "/, no library)";
                } else if (inc.quoted) {
                    const fs::path beside = fs::weakly_canonical(path.parent_path() / t);
                    if (!fs::exists(beside))
                        continue; // generated (moc, version.h)
                    const std::string owner = libraryOf(beside);
                    unit = owner == lib.name ? owner : "(a private header of " + owner + ")";
                }
                if (!unit.empty())
                    f.uses.push_back({unit, "", t, inc.line});
            }
            files.push_back(std::move(f));
        }
    }
    return files;
}

void expectNone(const std::vector<std::string>& problems, const char* what) {
    for (const auto& p : problems)
        qWarning("%s: %s", what, p.c_str());
    QVERIFY2(problems.empty(), what);
}

} // namespace

class TestLayersWidgets : public QObject {
    Q_OBJECT
private slots:
    void documentGivesTheGraphs();
    void partsAreTheFolders();
    void publicHeadersAreInTheirPart();
    void partsFollowTheGraph();
    void librariesFollowTheGraph();
    void namespacesFollowTheScheme();
    void checkerCatchesAViolation();
};

void TestLayersWidgets::documentGivesTheGraphs() {
    for (const char* name : {"libraries", "widgets"}) {
        const LayerGraph graph = documentedGraph(document(), name);
        expectNone(graph.problems, name);
        QVERIFY2(graph.nodes.size() >= 5, name);
        const std::string cycle = graphCycle(graph);
        QVERIFY2(cycle.empty(), (std::string(name) + ": the documented graph has a cycle: " + cycle).c_str());
    }
    std::vector<std::string> names;
    for (const auto& l : libraries())
        names.push_back(l.name);
    auto documented = documentedGraph(document(), "libraries").nodes;
    std::sort(names.begin(), names.end());
    std::sort(documented.begin(), documented.end());
    QCOMPARE(documented, names);
}

void TestLayersWidgets::partsAreTheFolders() {
    // The parts are the folders of widgets/ (each with its CMakeLists.txt) and the ones
    // widgets/CMakeLists.txt adds, no more, no fewer.
    const LayerGraph graph = documentedGraph(document(), "widgets");
    for (const auto& entry : fs::directory_iterator(kWidgets))
        if (entry.is_directory() && entry.path().filename() != "include")
            QVERIFY2(
                graph.has(entry.path().filename().string()),
                ("widgets/" + entry.path().filename().string() + " is not a part of docs/architecture.md")
                    .c_str());
    for (const auto& part : graph.nodes)
        QVERIFY2(fs::exists(kWidgets / part / "CMakeLists.txt"),
                 ("no widgets/" + part + "/CMakeLists.txt").c_str());
    std::smatch m;
    const std::string cmake = readText(kWidgets / "CMakeLists.txt");
    QVERIFY2(std::regex_search(cmake, m, std::regex(R"(foreach\(part ([a-z_ ]+)\))")),
             "widgets/CMakeLists.txt adds its parts with foreach(part ...)");
    std::vector<std::string> added;
    const std::string list = m[1];
    const std::regex word("[a-z_]+");
    for (auto it = std::sregex_iterator(list.begin(), list.end(), word); it != std::sregex_iterator(); ++it)
        added.push_back(it->str());
    auto nodes = graph.nodes;
    std::sort(added.begin(), added.end());
    std::sort(nodes.begin(), nodes.end());
    QCOMPARE(added, nodes);
}

void TestLayersWidgets::publicHeadersAreInTheirPart() {
    // widgets/include/stewart/widgets/ holds one folder per part of the documented graph and nothing else
    // (no header outside a part's folder); each header is listed by its part's CMakeLists.txt.
    const LayerGraph graph = documentedGraph(document(), "widgets");
    for (const auto& entry : fs::directory_iterator(kPublic)) {
        const std::string name = entry.path().filename().string();
        QVERIFY2(entry.is_directory(),
                 ("widgets/include/stewart/widgets/" + name + " is not in a part's folder").c_str());
        QVERIFY2(graph.has(name), ("widgets/include/stewart/widgets/" + name + "/ is not a part").c_str());
    }
    for (const fs::path& header : filesUnder(kPublic, {".h"})) {
        const std::string part = partOf(header);
        const std::string listed = "stewart/widgets/" + fs::relative(header, kPublic).generic_string();
        QVERIFY2(readText(kWidgets / part / "CMakeLists.txt").find(listed) != std::string::npos,
                 (listed + " is not listed by widgets/" + part + "/CMakeLists.txt").c_str());
    }
}

void TestLayersWidgets::partsFollowTheGraph() {
    const LayerGraph graph = documentedGraph(document(), "widgets");
    const auto files = scanWidgets();
    QVERIFY(files.size() > 50);
    expectNone(includeViolations(files, graph), "includes against the parts' graph");
    expectNone(unusedArrows(files, graph), "arrows of the parts' graph no include needs");
    // No cycle between headers. (A source and its header are not one module here, as they are in the core: a
    // part's private header may include the part's public header that its source implements, as the
    // document's undo commands do.)
    std::vector<ScannedFile> headers;
    std::copy_if(files.begin(), files.end(), std::back_inserter(headers),
                 [](const ScannedFile& f) { return f.path.ends_with(".h"); });
    const std::string cycle = moduleCycle(headers);
    QVERIFY2(cycle.empty(), ("include cycle: " + cycle).c_str());
}

void TestLayersWidgets::librariesFollowTheGraph() {
    const LayerGraph graph = documentedGraph(document(), "libraries");
    const auto files = scanLibraries();
    QVERIFY(files.size() > 200);
    expectNone(includeViolations(files, graph), "includes against the libraries' graph");
    expectNone(unusedArrows(files, graph), "arrows of the libraries' graph no include needs");
}

void TestLayersWidgets::namespacesFollowTheScheme() {
    // docs/architecture.md, "Namespaces": pdf/ in stewart::report, widgets/ in stewart::widgets (or inside
    // it), app/cli/ in stewart::cli, each with its ::detail; every header opens its namespace. (A block of
    // forward declarations does not count as opening a namespace.)
    struct Rule {
        fs::path root;
        std::string expected;
    };
    std::vector<std::string> problems;
    for (const Rule& rule : {Rule{kSource / "pdf", "stewart::report"}, Rule{kWidgets, "stewart::widgets"},
                             Rule{kSource / "app/cli", "stewart::cli"}}) {
        for (const fs::path& path : filesUnder(rule.root, {".h", ".cpp"})) {
            const std::string shown = fs::relative(path, kSource).generic_string();
            const auto opened = openedNamespaces(path);
            if (opened.empty() && path.extension() == ".h")
                problems.push_back(shown + ": opens no namespace (expected " + rule.expected + ")");
            for (const auto& n : opened)
                if (n != rule.expected && !n.starts_with(rule.expected + "::"))
                    problems.push_back(shown + ": opens " + n + " (expected " + rule.expected + ")");
        }
    }
    expectNone(problems, "namespaces");
}

void TestLayersWidgets::checkerCatchesAViolation() {
    // A made-up part that includes a part above it, a CLI source that includes the widgets, a private header
    // of another part: each is found; and the real tree is scanned (the CLI includes pdf, the window the heat
    // map).
    const LayerGraph parts = documentedGraph(document(), "widgets");
    ScannedFile panels{"widgets/panels/x.cpp",
                       "panels",
                       "panels/x",
                       {{"heatmap", "heatmap/panel", "stewart/widgets/heatmap/panel.h", 3}}};
    QCOMPARE(includeViolations({panels}, parts).size(), size_t(1));
    ScannedFile heatmap{
        "widgets/heatmap/x.cpp",
        "heatmap",
        "heatmap/x",
        {{"dynamics", "dynamics/dynamics_panel", "stewart/widgets/dynamics/dynamics_panel.h", 3}}};
    QCOMPARE(includeViolations({heatmap}, parts).size(), size_t(1));
    ScannedFile private_use{
        "widgets/window/x.cpp",
        "window",
        "window/x",
        {{"(a private header of render)", "render/scene_view", "../render/scene_view.h", 4}}};
    QCOMPARE(includeViolations({private_use}, parts).size(), size_t(1));
    const LayerGraph libs = documentedGraph(document(), "libraries");
    ScannedFile cli{"app/cli/x.cpp", "cli", "", {{"widgets", "", "stewart/widgets/panels/format.h", 2}}};
    QCOMPARE(includeViolations({cli}, libs).size(), size_t(1));
    ScannedFile pdf{"pdf/x.cpp", "pdf", "", {{"widgets", "", "stewart/widgets/panels/format.h", 2}}};
    QCOMPARE(includeViolations({pdf}, libs).size(), size_t(1));
    bool cli_pdf = false;
    for (const auto& f : scanLibraries())
        for (const auto& use : f.uses)
            cli_pdf = cli_pdf || (f.unit == "cli" && use.unit == "pdf");
    QVERIFY(cli_pdf);
    bool window_heatmap = false;
    for (const auto& f : scanWidgets())
        for (const auto& use : f.uses)
            window_heatmap = window_heatmap || (f.unit == "window" && use.unit == "heatmap");
    QVERIFY(window_heatmap);
}

QTEST_APPLESS_MAIN(TestLayersWidgets)
#include "test_layers_widgets.moc"
