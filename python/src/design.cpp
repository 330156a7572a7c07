// stewart_designer.Design: a design file (the core's DesignFile) with its parameters by the table's names.
#include "bindings.h"

#include "stewart/io/design_file.h"
#include "stewart/io/unknown_keys.h"
#include "stewart/model/parameters.h"
#include "stewart/model/validation.h"

#include <cmath>

namespace stewart::python {
namespace {

//! The parameter table's names, for "did you mean".
const std::vector<std::string>& parameterNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const ParameterSpec& spec : designParameters())
            n.emplace_back(spec.name);
        return n;
    }();
    return names;
}

const ParameterSpec& parameterOrRefuse(const std::string& name) {
    if (const ParameterSpec* spec = findParameter(name))
        return *spec;
    std::string message = "unknown parameter";
    if (const std::string nearest = nearestName(name, parameterNames()); !nearest.empty())
        message += "; did you mean \"" + nearest + "\"?";
    else
        message += " (Design.parameter_names() lists them)";
    refuse(name, message);
}

py::object parameterValue(const ParameterSpec& spec, const Design& design) {
    if (!isPresent(spec, design))
        return py::none();
    const double value = spec.get(design);
    switch (spec.type) {
    case ParameterType::Boolean:
        return py::bool_(value != 0.0);
    case ParameterType::Integer:
        return py::int_(static_cast<long long>(value));
    case ParameterType::Choice:
        return py::str(std::string(choiceName(spec, value)));
    case ParameterType::Real:
        break;
    }
    return py::float_(value);
}

void setParameterValue(PyDesign& self, const std::string& name, const py::object& value) {
    const ParameterSpec& spec = parameterOrRefuse(name);
    const std::string path(spec.json_path);
    if (value.is_none()) {
        if (!spec.optional)
            refuse(path, "is required (not optional): None is no value");
        spec.clear(self.file.design);
        self.validated = false;
        return;
    }
    double number = 0.0;
    if (py::isinstance<py::str>(value)) {
        const std::string text = value.cast<std::string>();
        std::optional<double> choice;
        if (spec.type == ParameterType::Choice)
            choice = choiceValue(spec, text);
        if (!choice) {
            std::string expected;
            for (std::string_view c : spec.choices)
                expected += (expected.empty() ? "" : ", ") + std::string(c);
            refuse(path, "\"" + text + "\" is no value of this parameter; expected " +
                             (expected.empty() ? std::string("a number") : "one of " + expected));
        }
        number = *choice;
    } else if (py::isinstance<py::bool_>(value)) {
        number = value.cast<bool>() ? 1.0 : 0.0;
    } else {
        try {
            number = value.cast<double>();
        } catch (const py::cast_error&) {
            refuse(path, "expected a number [" + std::string(spec.si_unit) + "], got a " +
                             std::string(py::str(value.get_type().attr("__name__"))));
        }
    }
    if (auto problem = setParameter(self.file.design, spec, number))
        throw ProblemsError{{*problem}};
    self.validated = false;
}

PyDesign fromResult(Result<DesignFile> result) {
    if (!result.ok())
        throw ProblemsError{std::move(result.problems)};
    return PyDesign{.file = std::move(*result.value), .validated = true};
}

//! One line of the table for the class docstring: "base_radius [m], > 0: tooltip".
std::string parameterLine(const ParameterSpec& spec) {
    std::string line = "    " + std::string(spec.name);
    if (!spec.si_unit.empty())
        line += " [" + std::string(spec.si_unit) + "]";
    if (spec.type == ParameterType::Choice) {
        line += ", one of";
        for (std::string_view c : spec.choices)
            line += " " + std::string(c);
    } else if (spec.type == ParameterType::Boolean) {
        line += ", True or False";
    } else {
        line += ", " + describeRange(spec);
    }
    if (spec.optional)
        line += ", optional (None = ideal)";
    return line + ": " + std::string(spec.tooltip) + "\n";
}

std::string designDoc() {
    std::string doc =
        "A Stewart platform design: a *.stewart.json design file (docs/design-file.md) read and validated by "
        "the "
        "core.\n\nDesign.load(path), Design.from_json(text), design.save(path); design[name] reads and "
        "design[name] = value sets a row of the parameter table by its name (as `stewart-cli map` and "
        "docs/design-file.md spell it) or its JSON path, in SI units. A bad name or value raises DesignError "
        "naming the field, the value and the reason. Keys of the file this version does not know are kept "
        "and "
        "written back by save.\n\nParameters (name [SI unit], valid range: meaning):\n";
    for (const ParameterSpec& spec : designParameters())
        doc += parameterLine(spec);
    return doc;
}

} // namespace

const Design& validDesign(PyDesign& self) {
    if (!self.validated) {
        Problems problems = validate(self.file.design);
        if (!problems.empty())
            throw ProblemsError{std::move(problems)};
        self.validated = true;
    }
    return self.file.design;
}

void bindDesign(py::module_& m) {
    py::class_<PyDesign>(m, "Design", py::dynamic_attr())
        .def(py::init([] { return PyDesign{}; }), "A new design with every parameter at its default.")
        .def_static(
            "load", [](const std::string& path) { return fromResult(readDesignFile(path)); }, py::arg("path"),
            "Read and validate a design file. Raises DesignError with every problem (file, line and column "
            "for "
            "syntax errors, the JSON path otherwise).")
        .def_static(
            "from_json",
            [](const std::string& text, const std::string& source) {
                return fromResult(parseDesign(text, source));
            },
            py::arg("text"), py::arg("source") = "<string>",
            "Parse design-file text; `source` names it in problems.")
        .def(
            "save",
            [](PyDesign& self, const std::string& path, bool overwrite) {
                validDesign(self);
                Problems problems = writeDesignFile(path, self.file, overwrite);
                if (!problems.empty())
                    throw ProblemsError{std::move(problems)};
            },
            py::arg("path"), py::arg("overwrite") = true,
            "Write the design file atomically (unknown keys kept). overwrite=False refuses an existing file.")
        .def(
            "to_json", [](const PyDesign& self) { return serializeDesign(self.file); },
            "The design file's text, as save writes it.")
        .def(
            "copy", [](const PyDesign& self) { return self; }, "An independent copy.")
        .def("__copy__", [](const PyDesign& self) { return self; })
        .def("__deepcopy__", [](const PyDesign& self, const py::object&) { return self; })
        .def(
            "__getitem__",
            [](const PyDesign& self, const std::string& name) {
                return parameterValue(parameterOrRefuse(name), self.file.design);
            },
            py::arg("name"),
            "The parameter `name` in its SI unit (float; int, bool or str for integer, boolean and choice "
            "rows; None for an absent optional row). help(Design) lists the names, units and ranges.")
        .def("__setitem__", &setParameterValue, py::arg("name"), py::arg("value"),
             "Set the parameter `name` [SI unit] (derived joints follow); raises DesignError naming the "
             "value and the valid range, leaving the design unchanged.")
        .def("__contains__",
             [](const PyDesign& self, const std::string& name) {
                 const ParameterSpec* spec = findParameter(name);
                 return spec != nullptr && appliesTo(*spec, self.file.design.kind);
             })
        .def(
            "keys",
            [](const PyDesign& self) {
                py::list names;
                for (const ParameterSpec& spec : designParameters())
                    if (appliesTo(spec, self.file.design.kind))
                        names.append(std::string(spec.name));
                return names;
            },
            "The names of the parameters that apply to this design's geometry kind, in table order.")
        .def(
            "validate",
            [](PyDesign& self) {
                self.validated = false;
                validDesign(self);
            },
            "Check every row's range and the cross-field rules; raises DesignError with every problem.")
        .def_property(
            "name", [](const PyDesign& self) { return self.file.design.name; },
            [](PyDesign& self, const std::string& name) { self.file.design.name = name; },
            "The design's name.")
        .def_property_readonly(
            "kind", [](const PyDesign& self) { return std::string(enumName(self.file.design.kind)); },
            "Geometry kind: symmetric or general.")
        .def_property_readonly(
            "home_pose", [](const PyDesign& self) { return poseToTuple(self.file.design.homePose()); },
            "The home pose (x, y, z [m], rx, ry, rz [rad]).")
        .def("__repr__",
             [](const PyDesign& self) {
                 const Design& d = self.file.design;
                 return "<Design '" + d.name + "' " + std::string(enumName(d.kind)) +
                        ", home_height=" + std::to_string(d.home_height) + " m>";
             })
        .def(py::pickle([](const PyDesign& self) { return serializeDesign(self.file); },
                        [](const std::string& text) { return fromResult(parseDesign(text, "<pickle>")); }))
        .doc() = designDoc();

    m.def(
        "parameter_table",
        [] {
            py::list rows;
            for (const ParameterSpec& spec : designParameters()) {
                py::dict row;
                row["name"] = std::string(spec.name);
                row["json_path"] = std::string(spec.json_path);
                row["group"] = std::string(spec.group);
                row["label"] = std::string(spec.label);
                row["unit"] = std::string(spec.si_unit);
                row["minimum"] = spec.minimum;
                row["maximum"] = spec.maximum;
                row["range"] = describeRange(spec);
                row["default"] = spec.default_value;
                row["type"] = spec.type == ParameterType::Real      ? "real"
                              : spec.type == ParameterType::Integer ? "integer"
                              : spec.type == ParameterType::Boolean ? "boolean"
                                                                    : "choice";
                py::list choices;
                for (std::string_view c : spec.choices)
                    choices.append(std::string(c));
                row["choices"] = choices;
                row["optional"] = spec.optional;
                row["symmetric_only"] = spec.symmetric_only;
                row["description"] = std::string(spec.tooltip);
                rows.append(row);
            }
            return rows;
        },
        "The parameter table: one dict per row (name, json_path, group, label, unit [SI], minimum, maximum, "
        "range, default, type, choices, optional, symmetric_only, description).");
}

} // namespace stewart::python
