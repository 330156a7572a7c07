#include "output.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace stewart::cli {

std::string human(std::optional<double> v, Dimension dimension, UnitSystem units, int digits) {
    return formatQuantity(v, dimension, units, digits);
}

std::string plain(std::optional<double> v, int digits) {
    return formatQuantity(v, Dimension::Dimensionless, UnitSystem::SI, digits);
}

std::string humanSi(std::optional<double> v, std::string_view si_unit, UnitSystem units, int digits) {
    if (const auto dimension = dimensionOfSiUnit(si_unit))
        return formatQuantity(v, *dimension, units, digits);
    std::string text = plain(v, digits);
    if (text != "n/a" && !si_unit.empty())
        text.append(" ").append(si_unit);
    return text;
}

double Stopwatch::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string milliseconds(double seconds) {
    return formatQuantity(seconds, Dimension::Duration, UnitSystem::Engineering, 4);
}

void printProblems(std::ostream& err, const Problems& problems, std::string_view prefix) {
    for (const auto& p : problems)
        err << prefix << formatProblem(p) << "\n";
}

void printOptionProblems(std::ostream& err, std::string_view design_path, const Problems& problems,
                         std::string_view default_option) {
    for (const auto& p : problems) {
        // An option's field in the core is the option's name in snake case (max_samples: --max-samples);
        // a design file's path (geometry.base_radius) is kept.
        std::string option(p.path.empty() ? default_option : std::string_view(p.path));
        if (option.find_first_of(".[") == std::string::npos)
            std::replace(option.begin(), option.end(), '_', '-');
        err << design_path << ": --" << option << ": " << p.message << "\n";
    }
}

} // namespace stewart::cli
