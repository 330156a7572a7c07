#include "convert.h"

namespace stewart::python {

py::object toPython(const nlohmann::ordered_json& value) {
    using Type = nlohmann::ordered_json::value_t;
    switch (value.type()) {
    case Type::null:
        return py::none();
    case Type::boolean:
        return py::bool_(value.get<bool>());
    case Type::number_integer:
        return py::int_(value.get<std::int64_t>());
    case Type::number_unsigned:
        return py::int_(value.get<std::uint64_t>());
    case Type::number_float:
        return py::float_(value.get<double>());
    case Type::string:
        return py::str(value.get_ref<const std::string&>());
    case Type::array: {
        py::list list(value.size());
        for (size_t k = 0; k < value.size(); ++k)
            list[k] = toPython(value[k]);
        return list;
    }
    case Type::object: {
        py::dict dict;
        for (const auto& [key, item] : value.items())
            dict[py::str(key)] = toPython(item);
        return dict;
    }
    default: // binary, discarded: never in the core's results
        return py::none();
    }
}

void refuse(std::string path, std::string message) {
    throw ProblemsError{{Problem{
        .file = {}, .path = std::move(path), .message = std::move(message), .line = 0, .column = 0}}};
}

void registerProblemsError() {
    py::register_exception_translator([](std::exception_ptr pointer) {
        try {
            if (pointer)
                std::rethrow_exception(pointer);
        } catch (const ProblemsError& e) {
            const py::module_ errors = py::module_::import("stewart_designer._errors");
            py::list problems;
            for (const Problem& p : e.problems)
                problems.append(errors.attr("Problem")(p.path, p.message, p.file, p.line, p.column));
            const py::object error = errors.attr("DesignError")(problems);
            PyErr_SetObject(error.get_type().ptr(), error.ptr());
        } catch (const StewartError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });
}

} // namespace stewart::python
