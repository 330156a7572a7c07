// stewart_designer.choose: the catalogue verdicts on a design (docs/catalogue.md), as `stewart-cli choose`.
#include "bindings.h"

#include "stewart/catalogue/catalogue_json.h"
#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/verdicts.h"

namespace stewart::python {
namespace {

using namespace stewart::catalogue;

py::object choose(PyDesign& self, const std::string& catalogue_list, const py::object& kind_argument,
                  const py::object& choose_argument, const py::object& joint_angle_workspace) {
    const Design& start = validDesign(self);
    std::optional<Kind> kind;
    if (!kind_argument.is_none())
        kind = choiceArgument<Kind>("kind", kind_argument.cast<std::string>());
    VerdictSettings settings;
    if (!joint_angle_workspace.is_none())
        settings.joint_angle_workspace = choiceArgument<workspace::WorkspaceKind>(
            "joint_angle_workspace", joint_angle_workspace.cast<std::string>());
    std::optional<std::string> chosen;
    if (!choose_argument.is_none())
        chosen = choose_argument.cast<std::string>();
    nlohmann::ordered_json json;
    PyDesign result{.file = self.file, .validated = false};
    {
        const py::gil_scoped_release release;
        const Catalogue catalogue = loadCatalogues(catalogueFolderList(catalogue_list));
        std::vector<std::string> changes;
        if (chosen) {
            const Entry* entry = nullptr;
            for (const Entry& e : catalogue.entries)
                if (e.id == *chosen && (!kind || e.kind == *kind))
                    entry = entry ? entry : &e;
            if (!entry)
                refuse("choose", "'" + *chosen + "': no loaded catalogue entry has this id" +
                                     (kind ? " among the " + std::string(enumName(*kind)) : std::string()));
            auto applied = applyChoice(start, *entry, catalogue);
            if (!applied.ok())
                throw ProblemsError{std::move(applied.problems)};
            result.file.design = applied.value->design;
            changes = applied.value->changes;
        }
        const DesignFigures figures = designFigures(result.file.design, settings);
        std::vector<Verdict> verdicts;
        for (const Entry& e : catalogue.entries)
            if (!kind || e.kind == *kind)
                verdicts.push_back(judgeEntry(e, result.file.design, figures, catalogue, settings));
        json = chooseToJson(result.file.design, figures, chosen, changes, verdicts, catalogue.errors);
    }
    py::dict out = toPython(json);
    out["chosen_design"] = py::cast(std::move(result)); // "design" is the JSON's name key
    return out;
}

} // namespace

void bindChoose(py::module_& m) {
    m.def("_choose", &choose, py::arg("design"), py::arg("catalogue"), py::arg("kind"), py::arg("choose"),
          py::arg("joint_angle_workspace"));
}

} // namespace stewart::python
