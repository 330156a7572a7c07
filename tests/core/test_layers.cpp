// The core's layers (docs/architecture.md): every #include of every core header and source is checked against
// the layer graph written in docs/architecture.md, every arrow of the graph is one the code needs, the module
// graph has no cycle, and the core includes no Qt, VTK, pdf or widgets header. The graph is read from the
// document, so the document and the code cannot drift apart.
#include "stewart/test/layer_rules.h"

#include <QtTest/QtTest>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace stewart::test;

namespace {

const fs::path kSource = STEWART_SOURCE_DIR;

LayerGraph coreGraph() {
    return documentedGraph(readText(kSource / "docs/architecture.md"), "core");
}

struct CoreScan {
    std::vector<ScannedFile> files;
    std::vector<std::string> foreign; //!< includes of Qt, VTK, pdf or widgets headers, as "path:line: X"
};

//! Every .h, .cpp and .h.in under core/include/stewart and core/src with its includes: "stewart/L/x.h" is
//! layer L, module L/x; a quoted include without "stewart/" is a private header beside the source.
CoreScan scanCore(const std::vector<std::string>& layers) {
    CoreScan scan;
    for (const fs::path& root : {kSource / "core/include/stewart", kSource / "core/src"}) {
        for (const fs::path& path : filesUnder(root, {".h", ".cpp", ".in"})) {
            ScannedFile f;
            f.path = fs::relative(path, kSource).generic_string();
            const fs::path rel = fs::relative(path, root);
            f.unit = rel.has_parent_path() ? rel.begin()->string() : std::string();
            fs::path stem = rel;
            stem.replace_extension();
            if (stem.extension() == ".h") // version.h.in
                stem.replace_extension();
            f.module = stem.generic_string();
            for (const IncludeLine& inc : readIncludes(path)) {
                const std::string& t = inc.target;
                const std::string where = f.path + ":" + std::to_string(inc.line) + ": " + t;
                if (t.starts_with("stewart/")) {
                    const std::string rest = t.substr(8);
                    const std::string layer = rest.substr(0, rest.find('/'));
                    if (std::find(layers.begin(), layers.end(), layer) == layers.end() ||
                        rest.find('/') == std::string::npos) {
                        scan.foreign.push_back(where);
                        continue;
                    }
                    fs::path module = rest;
                    module.replace_extension();
                    f.uses.push_back({layer, module.generic_string(), t, inc.line});
                } else if (t.starts_with("Q") || t.starts_with("vtk") || t.starts_with("qt")) {
                    scan.foreign.push_back(where);
                } else if (inc.quoted) {
                    fs::path module = rel.parent_path() / t;
                    module.replace_extension();
                    f.uses.push_back({f.unit, module.generic_string(), t, inc.line});
                }
            }
            scan.files.push_back(std::move(f));
        }
    }
    return scan;
}

//! The layers docs/architecture.md puts in `namespace stewart` (the line "Vocabulary layers (in `namespace
//! stewart`): `support`, ..."); every other layer L is in stewart::L.
std::vector<std::string> vocabularyLayers() {
    const std::string doc = readText(kSource / "docs/architecture.md");
    std::smatch line;
    if (!std::regex_search(doc, line, std::regex("Vocabulary layers \\(in `namespace stewart`\\): ([^\n]*)")))
        return {};
    std::vector<std::string> out;
    const std::string text = line[1];
    const std::regex name("`([a-z_]+)`");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), name); it != std::sregex_iterator(); ++it)
        out.push_back((*it)[1]);
    return out;
}

//! Files whose named namespaces are not `expected` or `expected`::detail, or headers that open none, as
//! "path: opens X (expected Y)".
std::vector<std::string> namespaceViolations(const std::vector<fs::path>& files,
                                             const std::string& expected) {
    std::vector<std::string> out;
    for (const fs::path& path : files) {
        const std::string shown = fs::relative(path, kSource).generic_string();
        const auto opened = openedNamespaces(path);
        if (opened.empty() && path.extension() == ".h")
            out.push_back(shown + ": opens no namespace (expected " + expected + ")");
        for (const auto& n : opened)
            if (n != expected && n != expected + "::detail")
                out.push_back(shown + ": opens " + n + " (expected " + expected + ")");
    }
    return out;
}

std::vector<std::string> builtLayers() {
    std::vector<std::string> built;
    std::stringstream list(STEWART_CORE_LAYERS);
    for (std::string layer; std::getline(list, layer, ',');)
        built.push_back(layer);
    return built;
}

} // namespace

class TestLayers : public QObject {
    Q_OBJECT
private slots:
    void documentGivesTheGraph();
    void graphNamesTheBuiltLayers();
    void everyFileIsInALayer();
    void includesFollowTheGraph();
    void everyArrowIsNeeded();
    void modulesHaveNoCycle();
    void coreIncludesNoQtVtkPdfOrWidgets();
    void publicHeadersAreInstalled();
    void namespacesFollowTheScheme();
    void checkerCatchesAViolation();
};

void TestLayers::documentGivesTheGraph() {
    const LayerGraph graph = coreGraph();
    for (const auto& p : graph.problems)
        qWarning("%s", p.c_str());
    QVERIFY(graph.problems.empty());
    QVERIFY2(graph.nodes.size() >= 8, "docs/architecture.md must give the core's layer graph");
    const std::string cycle = graphCycle(graph);
    QVERIFY2(cycle.empty(), ("the documented graph has a cycle: " + cycle).c_str());
}

void TestLayers::graphNamesTheBuiltLayers() {
    // The layers CMake builds (core/CMakeLists.txt, STEWART_CORE_LAYERS) are the graph's, each after the
    // layers it uses.
    const LayerGraph graph = coreGraph();
    const auto built = builtLayers();
    std::vector<std::string> a = built, b = graph.nodes;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    QCOMPARE(a, b);
    for (size_t i = 0; i < built.size(); ++i)
        for (const auto& used : graph.uses.at(built[i]))
            QVERIFY2(
                std::find(built.begin(), built.begin() + static_cast<long>(i), used) !=
                    built.begin() + static_cast<long>(i),
                ("STEWART_CORE_LAYERS lists " + built[i] + " before " + used + ", which it uses").c_str());
    // Folders exist for the graph's layers and only for them.
    for (const fs::path& root : {kSource / "core/include/stewart", kSource / "core/src"}) {
        for (const auto& entry : fs::directory_iterator(root))
            if (entry.is_directory())
                QVERIFY2(graph.has(entry.path().filename().string()),
                         ("undocumented layer folder " + entry.path().string()).c_str());
        for (const auto& layer : graph.nodes)
            QVERIFY2(fs::is_directory(root / layer), ("no folder " + (root / layer).string()).c_str());
    }
}

void TestLayers::everyFileIsInALayer() {
    const LayerGraph graph = coreGraph();
    const auto files = scanCore(graph.nodes).files;
    QVERIFY(files.size() > 40);
    for (const auto& f : files)
        QVERIFY2(graph.has(f.unit), (f.path + " is not inside a layer folder").c_str());
}

void TestLayers::includesFollowTheGraph() {
    const LayerGraph graph = coreGraph();
    const auto violations = includeViolations(scanCore(graph.nodes).files, graph);
    for (const auto& v : violations)
        qWarning("%s", v.c_str());
    QCOMPARE(violations.size(), size_t(0));
}

void TestLayers::everyArrowIsNeeded() {
    const LayerGraph graph = coreGraph();
    const auto unused = unusedArrows(scanCore(graph.nodes).files, graph);
    for (const auto& a : unused)
        qWarning("docs/architecture.md: no include needs the arrow %s", a.c_str());
    QCOMPARE(unused.size(), size_t(0));
}

void TestLayers::modulesHaveNoCycle() {
    const std::string cycle = moduleCycle(scanCore(coreGraph().nodes).files);
    QVERIFY2(cycle.empty(), ("include cycle: " + cycle).c_str());
}

void TestLayers::coreIncludesNoQtVtkPdfOrWidgets() {
    for (const auto& what : scanCore(coreGraph().nodes).foreign)
        QFAIL((what + ": the core includes only itself (no Qt, VTK, pdf or widgets)").c_str());
}

void TestLayers::publicHeadersAreInstalled() {
    // Each public header is in its layer's FILE_SET HEADERS (core/src/<layer>/CMakeLists.txt), which
    // `cmake --install` copies: a header missing there breaks find_package(StewartCore) users that include
    // it.
    for (const auto& layer : coreGraph().nodes) {
        const std::string cmake = readText(kSource / "core/src" / layer / "CMakeLists.txt");
        for (const fs::path& header : filesUnder(kSource / "core/include/stewart" / layer, {".h"})) {
            const std::string listed =
                "${PROJECT_SOURCE_DIR}/" + fs::relative(header, kSource).generic_string();
            QVERIFY2(cmake.find(listed + "\n") != std::string::npos ||
                         cmake.find(listed + ")") != std::string::npos,
                     (listed + " is not in core/src/" + layer + "/CMakeLists.txt's file set").c_str());
        }
    }
}

void TestLayers::namespacesFollowTheScheme() {
    // docs/architecture.md, "Namespaces": the vocabulary layers in stewart, every other layer L in
    // stewart::L, the study's closed forms (tests/support/study) in stewart::study; ::detail inside each.
    const auto vocabulary = vocabularyLayers();
    QVERIFY2(vocabulary.size() >= 3, "docs/architecture.md must name the vocabulary layers");
    const LayerGraph graph = coreGraph();
    std::vector<std::string> problems;
    for (const auto& layer : vocabulary)
        QVERIFY2(graph.has(layer), (layer + " is a vocabulary layer but not a layer").c_str());
    for (const auto& layer : graph.nodes) {
        const bool plain = std::find(vocabulary.begin(), vocabulary.end(), layer) != vocabulary.end();
        for (const fs::path& root :
             {kSource / "core/include/stewart" / layer, kSource / "core/src" / layer}) {
            const auto found = namespaceViolations(filesUnder(root, {".h", ".cpp"}),
                                                   plain ? "stewart" : "stewart::" + layer);
            problems.insert(problems.end(), found.begin(), found.end());
        }
    }
    const auto study =
        namespaceViolations(filesUnder(kSource / "tests/support/study", {".h", ".cpp"}), "stewart::study");
    QVERIFY(filesUnder(kSource / "tests/support/study", {".h"}).size() >= 3);
    problems.insert(problems.end(), study.begin(), study.end());
    for (const auto& p : problems)
        qWarning("%s", p.c_str());
    QCOMPARE(problems.size(), size_t(0));
}

void TestLayers::checkerCatchesAViolation() {
    // The checks above are only as good as the reader and the scanner: a made-up graph is read, a made-up
    // upward include, unused arrow and cycle are found, and the real tree is scanned.
    const LayerGraph made_up = documentedGraph("<!-- test_layers reads this graph: t -->\n```text\n"
                                               "c  → b, a   a comment\nb → a\na\n```\n",
                                               "t");
    QVERIFY(made_up.problems.empty());
    QCOMPARE(made_up.nodes, (std::vector<std::string>{"c", "b", "a"}));
    QCOMPARE(made_up.uses.at("c"), (std::vector<std::string>{"b", "a"}));
    QCOMPARE(allowedFrom(made_up, "b"), (std::set<std::string>{"a", "b"}));
    QVERIFY(!documentedGraph("<!-- test_layers reads this graph: t -->\n```\na → z\n```\n", "t")
                 .problems.empty());

    const LayerGraph graph = coreGraph();
    ScannedFile low{"core/src/kinematics/inverse.cpp",
                    "kinematics",
                    "kinematics/inverse",
                    {{"workspace", "workspace/cell", "stewart/workspace/cell.h", 7}}};
    QCOMPARE(includeViolations({low}, graph).size(), size_t(1));
    ScannedFile dynamics_io{"core/src/dynamics/modes.cpp",
                            "dynamics",
                            "dynamics/modes",
                            {{"io", "io/design_file", "stewart/io/design_file.h", 3}}};
    QCOMPARE(includeViolations({dynamics_io}, graph).size(), size_t(1));
    QCOMPARE(unusedArrows({ScannedFile{"x", "b", "b/x", {{"a", "a/y", "a/y.h", 1}}}}, made_up),
             (std::vector<std::string>{"c → b", "c → a"}));
    ScannedFile a{"a", "model", "model/a", {{"model", "model/b", "model/b.h", 1}}};
    ScannedFile b{"b", "model", "model/b", {{"model", "model/a", "model/a.h", 1}}};
    QCOMPARE(QString::fromStdString(moduleCycle({a, b})), QString("model/a -> model/b -> model/a"));
    // A header in the wrong namespace is found; a forward declaration of another namespace's class is not an
    // opening (widgets/.../analysis_panel.h forward-declares stewart::WorkerPool).
    QCOMPARE(namespaceViolations({kSource / "core/include/stewart/workspace/map.h"}, "stewart").size(),
             size_t(1));
    QCOMPARE(
        namespaceViolations({kSource / "core/include/stewart/workspace/map.h"}, "stewart::workspace").size(),
        size_t(0));
    bool seen = false;
    for (const auto& f : scanCore(graph.nodes).files)
        for (const auto& use : f.uses)
            seen = seen || (f.module == "kinematics/jacobian" && use.module == "kinematics/limits");
    QVERIFY(seen);
}

QTEST_APPLESS_MAIN(TestLayers)
#include "test_layers.moc"
