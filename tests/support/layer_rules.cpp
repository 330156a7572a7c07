#include "stewart/test/layer_rules.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace stewart::test {

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool LayerGraph::has(const std::string& node) const {
    return std::find(nodes.begin(), nodes.end(), node) != nodes.end();
}

LayerGraph documentedGraph(const std::string& document, const std::string& name) {
    LayerGraph graph;
    const std::string marker = "<!-- test_layers reads this graph: " + name + " -->";
    const auto at = document.find(marker);
    if (at == std::string::npos) {
        graph.problems.push_back("docs/architecture.md has no line '" + marker + "'");
        return graph;
    }
    const auto open = document.find("```", at);
    const auto body = document.find('\n', open);
    const auto close = document.find("\n```", body);
    if (open == std::string::npos || body == std::string::npos || close == std::string::npos) {
        graph.problems.push_back("no fenced block after '" + marker + "'");
        return graph;
    }
    // "a → b, c" or "a", then optionally two or more spaces and a comment.
    const std::regex row(R"(^([a-z_]+)\s*(?:→\s*([a-z_]+(?:,\s*[a-z_]+)*))?(?:\s{2,}.*)?$)");
    std::istringstream lines(document.substr(body + 1, close - body));
    for (std::string line; std::getline(lines, line);) {
        if (line.find_first_not_of(' ') == std::string::npos)
            continue;
        std::smatch m;
        if (!std::regex_match(line, m, row)) {
            graph.problems.push_back("graph " + name + ": cannot read the line '" + line + "'");
            continue;
        }
        const std::string node = m[1];
        if (graph.has(node))
            graph.problems.push_back("graph " + name + ": " + node + " is written twice");
        graph.nodes.push_back(node);
        auto& uses = graph.uses[node];
        const std::string list = m[2];
        const std::regex word("[a-z_]+");
        for (auto it = std::sregex_iterator(list.begin(), list.end(), word); it != std::sregex_iterator();
             ++it)
            uses.push_back(it->str());
    }
    for (const auto& [node, uses] : graph.uses)
        for (const auto& used : uses)
            if (!graph.has(used))
                graph.problems.push_back("graph " + name + ": " + node + " → " + used +
                                         ", which is not a node");
    return graph;
}

std::set<std::string> allowedFrom(const LayerGraph& graph, const std::string& node) {
    std::set<std::string> seen{node};
    std::vector<std::string> todo{node};
    while (!todo.empty()) {
        const std::string n = todo.back();
        todo.pop_back();
        const auto it = graph.uses.find(n);
        if (it == graph.uses.end())
            continue;
        for (const auto& next : it->second)
            if (seen.insert(next).second)
                todo.push_back(next);
    }
    return seen;
}

namespace {

//! A cycle of `edges` ("a -> b -> a"), or empty.
std::string findCycle(const std::map<std::string, std::set<std::string>>& edges) {
    std::map<std::string, int> state; // 0 new, 1 on the stack, 2 done
    std::vector<std::string> stack;
    std::string cycle;
    std::function<bool(const std::string&)> visit = [&](const std::string& m) {
        state[m] = 1;
        stack.push_back(m);
        const auto out = edges.find(m);
        if (out != edges.end())
            for (const auto& next : out->second) {
                if (state[next] == 1) {
                    for (auto it = std::find(stack.begin(), stack.end(), next); it != stack.end(); ++it)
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

std::string graphCycle(const LayerGraph& graph) {
    std::map<std::string, std::set<std::string>> edges;
    for (const auto& [node, uses] : graph.uses)
        edges[node].insert(uses.begin(), uses.end());
    return findCycle(edges);
}

std::vector<IncludeLine> readIncludes(const fs::path& path) {
    std::vector<IncludeLine> out;
    const std::regex include_re(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
    std::istringstream text(readText(path));
    int number = 0;
    for (std::string line; std::getline(text, line);) {
        ++number;
        std::smatch m;
        if (std::regex_search(line, m, include_re))
            out.push_back({m[2], m[1] == "\"", number});
    }
    return out;
}

std::vector<std::string> openedNamespaces(const fs::path& path) {
    std::vector<std::string> lines;
    std::istringstream text(readText(path));
    for (std::string line; std::getline(text, line);)
        lines.push_back(line);
    std::vector<std::string> out;
    const std::regex open_re(R"(^\s*(?:inline\s+)?namespace\s+([A-Za-z_][A-Za-z_0-9:]*)\s*\{\s*$)");
    const std::regex declaration_re(R"(^\s*((class|struct|enum class|enum struct)\s+\w+\s*;)?\s*$)");
    for (size_t i = 0; i < lines.size(); ++i) {
        std::smatch m;
        if (!std::regex_match(lines[i], m, open_re))
            continue;
        // A block of forward declarations only ("namespace stewart { class WorkerPool; }") uses the namespace
        // without opening it.
        size_t end = i + 1;
        while (end < lines.size() && std::regex_match(lines[end], declaration_re))
            ++end;
        const bool forward_only = end < lines.size() && end > i + 1 && lines[end].starts_with("}");
        if (!forward_only)
            out.push_back(m[1]);
    }
    return out;
}

std::vector<std::string> includeViolations(const std::vector<ScannedFile>& files, const LayerGraph& graph) {
    std::vector<std::string> out;
    std::map<std::string, std::set<std::string>> allowed;
    for (const auto& f : files) {
        if (!allowed.count(f.unit))
            allowed[f.unit] = allowedFrom(graph, f.unit);
        for (const auto& use : f.uses) {
            if (use.unit.empty())
                continue;
            const std::string where = f.path + ":" + std::to_string(use.line) + ": includes " + use.text;
            if (!graph.has(use.unit))
                out.push_back(where + " (" + use.unit + " is not a node of the graph)");
            else if (!allowed[f.unit].count(use.unit))
                out.push_back(where + " (" + f.unit + " may not use " + use.unit + ")");
        }
    }
    return out;
}

std::vector<std::string> unusedArrows(const std::vector<ScannedFile>& files, const LayerGraph& graph) {
    std::set<std::pair<std::string, std::string>> used;
    for (const auto& f : files)
        for (const auto& use : f.uses)
            used.insert({f.unit, use.unit});
    std::vector<std::string> out;
    for (const auto& [node, uses] : graph.uses)
        for (const auto& to : uses)
            if (!used.count({node, to}))
                out.push_back(node + " → " + to);
    return out;
}

std::string moduleCycle(const std::vector<ScannedFile>& files) {
    std::map<std::string, std::set<std::string>> edges;
    for (const auto& f : files)
        for (const auto& use : f.uses)
            if (!use.module.empty() && use.module != f.module)
                edges[f.module].insert(use.module);
    return findCycle(edges);
}

std::vector<fs::path> filesUnder(const fs::path& root, const std::set<std::string>& extensions) {
    std::vector<fs::path> out;
    if (!fs::is_directory(root))
        return out;
    for (const auto& entry : fs::recursive_directory_iterator(root))
        if (entry.is_regular_file() && extensions.count(entry.path().extension().string()))
            out.push_back(entry.path());
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace stewart::test
