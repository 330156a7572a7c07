// The core's layers (docs/architecture.md): every #include of every core header and source is checked against
// the layer order written in docs/architecture.md, the module graph has no cycle, and the core includes no
// Qt, VTK or widgets header. The order is read from the document, so the document and the code cannot drift
// apart.
#include <QtTest/QtTest>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = STEWART_SOURCE_DIR;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

//! The layer order from docs/architecture.md: the line "Layer order: `a` → `b` → ...".
std::vector<std::string> documentedOrder() {
    const std::string doc = readText(kSource / "docs/architecture.md");
    std::smatch line;
    if (!std::regex_search(doc, line, std::regex("Layer order: ([^\n]*)")))
        return {};
    std::vector<std::string> order;
    const std::string text = line[1];
    const std::regex name("`([a-z_]+)`");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), name); it != std::sregex_iterator(); ++it)
        order.push_back((*it)[1]);
    return order;
}

struct Include {
    std::string target; //!< "kinematics/jacobian.h" (public) or the private header's path under core/src
    int line = 0;
};

struct CoreFile {
    fs::path path; //!< relative to the source tree
    std::string layer;
    std::string module; //!< "kinematics/jacobian": a header and its source are one module
    std::vector<Include> includes;
    std::vector<std::string> foreign; //!< includes of Qt, VTK or widgets headers
};

//! Every .h and .cpp under core/include/stewart and core/src with its includes.
std::vector<CoreFile> scanCore() {
    std::vector<CoreFile> files;
    const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    for (const fs::path& root : {kSource / "core/include/stewart", kSource / "core/src"}) {
        for (const auto& entry : fs::recursive_directory_iterator(root)) {
            const auto ext = entry.path().extension();
            if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp" && ext != ".in"))
                continue;
            CoreFile f;
            f.path = fs::relative(entry.path(), kSource);
            const fs::path rel = fs::relative(entry.path(), root);
            f.layer = rel.has_parent_path() ? rel.begin()->string() : std::string();
            fs::path stem = rel;
            stem.replace_extension();
            if (stem.extension() == ".h") // version.h.in
                stem.replace_extension();
            f.module = stem.generic_string();
            std::istringstream text(readText(entry.path()));
            std::string line;
            int number = 0;
            while (std::getline(text, line)) {
                ++number;
                std::smatch m;
                if (!std::regex_search(line, m, include_re))
                    continue;
                const std::string target = m[2];
                if (target.starts_with("stewart/widgets/") || target.starts_with("Q") ||
                    target.starts_with("vtk") || target.starts_with("qt"))
                    f.foreign.push_back(target + " (line " + std::to_string(number) + ")");
                else if (target.starts_with("stewart/"))
                    f.includes.push_back({target.substr(8), number});
                else if (m[1] == "\"") // a private header beside the source
                    f.includes.push_back({(rel.parent_path() / target).generic_string(), number});
            }
            files.push_back(std::move(f));
        }
    }
    return files;
}

std::string layerOf(const std::string& include_target) {
    const auto slash = include_target.find('/');
    return slash == std::string::npos ? std::string() : include_target.substr(0, slash);
}

std::string moduleOf(const std::string& include_target) {
    fs::path p(include_target);
    p.replace_extension();
    return p.generic_string();
}

} // namespace

class TestLayers : public QObject {
    Q_OBJECT
private slots:
    void documentNamesTheBuiltLayers();
    void everyFileIsInALayer();
    void includesFollowTheLayerOrder();
    void modulesHaveNoCycle();
    void coreIncludesNoQtVtkOrWidgets();
    void checkerCatchesAViolation();
};

void TestLayers::documentNamesTheBuiltLayers() {
    const auto order = documentedOrder();
    QVERIFY2(order.size() >= 7, "docs/architecture.md must have a line 'Layer order: `support` → ...'");
    // The layers CMake builds (core/CMakeLists.txt, STEWART_CORE_LAYERS, comma-separated here) are the
    // documented ones, all of them, in order.
    std::vector<std::string> built;
    std::stringstream list(STEWART_CORE_LAYERS);
    for (std::string layer; std::getline(list, layer, ',');)
        built.push_back(layer);
    QCOMPARE(built.size(), order.size());
    for (size_t i = 0; i < built.size(); ++i)
        QCOMPARE(QString::fromStdString(built[i]), QString::fromStdString(order[i]));
    // Folders may exist only for documented layers.
    for (const auto& entry : fs::directory_iterator(kSource / "core/include/stewart"))
        if (entry.is_directory())
            QVERIFY2(std::find(order.begin(), order.end(), entry.path().filename().string()) != order.end(),
                     ("undocumented layer folder " + entry.path().string()).c_str());
}

void TestLayers::everyFileIsInALayer() {
    const auto order = documentedOrder();
    const auto files = scanCore();
    QVERIFY(files.size() > 40);
    for (const auto& f : files)
        QVERIFY2(std::find(order.begin(), order.end(), f.layer) != order.end(),
                 (f.path.string() + " is not inside a layer folder").c_str());
}

namespace {

//! Every include against the layer order, as "file:line: includes X (layer a above layer b)".
std::vector<std::string> layerViolations(const std::vector<CoreFile>& files,
                                         const std::vector<std::string>& order) {
    std::vector<std::string> out;
    auto rank = [&](const std::string& layer) {
        return static_cast<int>(std::find(order.begin(), order.end(), layer) - order.begin());
    };
    for (const auto& f : files)
        for (const auto& inc : f.includes) {
            const std::string target_layer = layerOf(inc.target);
            if (rank(target_layer) > rank(f.layer) || rank(target_layer) >= static_cast<int>(order.size()))
                out.push_back(f.path.string() + ":" + std::to_string(inc.line) + ": includes " + inc.target +
                              " (layer " + target_layer + " is not below or at " + f.layer + ")");
        }
    return out;
}

//! A cycle in the module graph ("a -> b -> a"), or empty.
std::string findCycle(const std::vector<CoreFile>& files) {
    std::map<std::string, std::set<std::string>> edges;
    for (const auto& f : files)
        for (const auto& inc : f.includes)
            if (moduleOf(inc.target) != f.module)
                edges[f.module].insert(moduleOf(inc.target));
    std::map<std::string, int> state; // 0 new, 1 on the stack, 2 done
    std::vector<std::string> stack;
    std::string cycle;
    std::function<bool(const std::string&)> visit = [&](const std::string& m) {
        state[m] = 1;
        stack.push_back(m);
        for (const auto& next : edges[m]) {
            if (state[next] == 1) {
                auto it = std::find(stack.begin(), stack.end(), next);
                for (; it != stack.end(); ++it)
                    cycle += *it + " -> ";
                cycle += next;
                return true;
            }
            if (state[next] == 0 && visit(next))
                return true;
        }
        stack.pop_back();
        state[m] = 2;
        return false;
    };
    for (const auto& [m, _] : edges)
        if (state[m] == 0 && visit(m))
            return cycle;
    return {};
}

} // namespace

void TestLayers::includesFollowTheLayerOrder() {
    const auto violations = layerViolations(scanCore(), documentedOrder());
    for (const auto& v : violations)
        qWarning("%s", v.c_str());
    QCOMPARE(violations.size(), size_t(0));
}

void TestLayers::modulesHaveNoCycle() {
    const std::string cycle = findCycle(scanCore());
    QVERIFY2(cycle.empty(), ("include cycle: " + cycle).c_str());
}

void TestLayers::coreIncludesNoQtVtkOrWidgets() {
    for (const auto& f : scanCore())
        for (const auto& what : f.foreign)
            QFAIL((f.path.string() + " includes " + what + "; the core is Qt- and VTK-free").c_str());
}

void TestLayers::checkerCatchesAViolation() {
    // The checks above are only as good as the scanner: a made-up upward include and a made-up cycle are
    // found.
    const auto order = documentedOrder();
    CoreFile low{
        "core/src/kinematics/inverse.cpp", "kinematics", "kinematics/inverse", {{"workspace/cell.h", 7}}, {}};
    QCOMPARE(layerViolations({low}, order).size(), size_t(1));
    CoreFile a{"a", "model", "model/a", {{"model/b.h", 1}}, {}};
    CoreFile b{"b", "model", "model/b", {{"model/a.h", 1}}, {}};
    QCOMPARE(QString::fromStdString(findCycle({a, b})), QString("model/a -> model/b -> model/a"));
    // And the real tree is scanned: jacobian.h includes limits.h.
    bool seen = false;
    for (const auto& f : scanCore())
        for (const auto& inc : f.includes)
            seen = seen || (f.module == "kinematics/jacobian" && inc.target == "kinematics/limits.h");
    QVERIFY(seen);
}

QTEST_APPLESS_MAIN(TestLayers)
#include "test_layers.moc"
