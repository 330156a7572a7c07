// stewart_designer._core: the core's API for Python (docs/python.md). The package stewart_designer wraps it
// in result objects with NumPy arrays; everything computed here is the core's, nothing is reimplemented.
#include "bindings.h"

#include "stewart/support/version.h"

PYBIND11_MODULE(_core, m) {
    namespace sp = stewart::python;
    m.doc() = "The Stewart Designer core (C++), bound with pybind11; use the package stewart_designer.";
    sp::registerProblemsError();
    sp::bindDesign(m);
    sp::bindAnalyses(m);
    sp::bindMap(m);
    sp::bindOptimise(m);
    sp::bindChoose(m);
    m.attr("__version__") = std::string(stewart::kVersion);
}
