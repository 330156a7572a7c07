#pragma once
//! The pieces of the module `stewart_designer._core` (module.cpp puts them together).

#include "convert.h"

#include "stewart/io/design_file.h"

#include <pybind11/pybind11.h>

namespace stewart::python {

//! stewart_designer.Design: the design file as read (unknown keys kept) and whether it is known valid.
struct PyDesign {
    DesignFile file;
    bool validated = true; //!< false after a parameter was set, until validDesign checks it again
};

//! The design, validated (once after each change); raises DesignError with every problem.
const Design& validDesign(PyDesign& self);

//! (x, y, z, rx, ry, rz) [m, rad].
py::tuple poseToTuple(const Pose& pose);
//! A pose from None (the design's home pose) or six numbers [m, rad]; DesignError naming `option`
//! otherwise.
Pose poseArgument(const Design& design, const py::object& value, const std::string& option = "pose");

void bindDesign(py::module_& m);
void bindAnalyses(py::module_& m);
void bindMap(py::module_& m);
void bindOptimise(py::module_& m);
void bindChoose(py::module_& m);

} // namespace stewart::python
