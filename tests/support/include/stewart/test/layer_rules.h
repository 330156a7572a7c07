#pragma once
//! What the layer tests (tests/core/test_layers, tests/core/test_layers_widgets) share: the dependency graphs
//! written in docs/architecture.md, the #include lines of a source file, and the checks of a set of files
//! against a graph. A graph's nodes are "units" (core layers, GUI parts, libraries); a file belongs to one
//! unit and, within it, to one module (a header and its source are one module).

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace stewart::test {

//! The whole file as bytes; empty when it cannot be read.
std::string readText(const std::filesystem::path& path);

//! A graph of docs/architecture.md: the fenced block after the line
//! "<!-- test_layers reads this graph: NAME -->", one node a line, "a → b, c" (a uses b and c) or "a"
//! (uses nothing); text after two spaces past the last name is a comment.
struct LayerGraph {
    std::vector<std::string> nodes;                       //!< in the document's order
    std::map<std::string, std::vector<std::string>> uses; //!< the arrows as written
    std::vector<std::string> problems; //!< a missing block, an arrow to no node, a repeated node
    bool has(const std::string& node) const;
};
LayerGraph documentedGraph(const std::string& document, const std::string& name);

//! The nodes `node` may use: itself and every node reachable along the arrows.
std::set<std::string> allowedFrom(const LayerGraph& graph, const std::string& node);
//! A cycle of the graph's arrows ("a -> b -> a"), or empty.
std::string graphCycle(const LayerGraph& graph);

//! One #include line of a file.
struct IncludeLine {
    std::string target;  //!< as written between the quotes or brackets
    bool quoted = false; //!< "..." rather than <...>
    int line = 0;
};
std::vector<IncludeLine> readIncludes(const std::filesystem::path& path);

//! The named namespaces a file opens ("namespace stewart::report {"), in order; a block of forward
//! declarations only ("namespace stewart {", "class WorkerPool;", "}") is not an opening.
std::vector<std::string> openedNamespaces(const std::filesystem::path& path);

//! An include resolved to the unit and module it reaches.
struct Use {
    std::string unit;   //!< the graph node of the included file; "" when outside every graph (std, Qt, ...)
    std::string module; //!< "kinematics/jacobian"; "" when not tracked
    std::string text;   //!< the include as written, for messages
    int line = 0;
};

//! A file of a unit with its resolved includes.
struct ScannedFile {
    std::string path;   //!< relative to the source tree
    std::string unit;   //!< the graph node the file belongs to
    std::string module; //!< "kinematics/jacobian"
    std::vector<Use> uses;
};

//! Every include of `files` against `graph`, as "path:line: includes X (unit a may not use unit b)". An
//! include of a unit the graph does not name is a violation too.
std::vector<std::string> includeViolations(const std::vector<ScannedFile>& files, const LayerGraph& graph);
//! The arrows "a → b" of `graph` that no include of a file of `a` into `b` needs.
std::vector<std::string> unusedArrows(const std::vector<ScannedFile>& files, const LayerGraph& graph);
//! A cycle between modules ("a -> b -> a"), or empty.
std::string moduleCycle(const std::vector<ScannedFile>& files);

//! The regular files under `root` (recursively) whose extension is one of `extensions`, sorted.
std::vector<std::filesystem::path> filesUnder(const std::filesystem::path& root,
                                              const std::set<std::string>& extensions);

} // namespace stewart::test
