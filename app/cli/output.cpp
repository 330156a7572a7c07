#include "output.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace stewart::cli {

namespace {

UnitSystem g_unit_system = UnitSystem::Engineering;

//! A unit shown to people, its SI unit and the engineering unit used for its dimension.
struct UnitRow {
    std::string_view shown;       //!< as the commands ask for it
    std::string_view si;          //!< its SI unit
    std::string_view engineering; //!< the engineering unit of the dimension
    double engineering_scale;     //!< engineering value per SI value
};

constexpr double kDegPerRad = 57.295779513082320876798;

// clang-format off
constexpr UnitRow kUnits[]{
    {"m", "m", "mm", 1e3},       {"mm", "m", "mm", 1e3},       {"µm", "m", "µm", 1e6},
    {"rad", "rad", "deg", kDegPerRad}, {"mrad", "rad", "deg", kDegPerRad}, {"deg", "rad", "deg", kDegPerRad},
    {"m/s", "m/s", "mm/s", 1e3}, {"mm/s", "m/s", "mm/s", 1e3},
    {"m^3", "m³", "cm³", 1e6},   {"m³", "m³", "cm³", 1e6},     {"cm³", "m³", "cm³", 1e6},
};
// clang-format on

const UnitRow* findUnit(std::string_view unit) {
    for (const UnitRow& row : kUnits)
        if (row.shown == unit)
            return &row;
    return nullptr;
}

std::string number(double value, int digits, std::string_view unit) {
    std::ostringstream s;
    s << std::setprecision(digits) << value;
    if (!unit.empty())
        s << " " << unit;
    return s.str();
}

} // namespace

void setUnitSystem(UnitSystem system) {
    g_unit_system = system;
}

UnitSystem unitSystem() {
    return g_unit_system;
}

std::string human(std::optional<double> v, double scale, const std::string& unit, int digits) {
    if (!v || !std::isfinite(*v))
        return "n/a";
    if (const UnitRow* row = findUnit(unit)) {
        if (g_unit_system == UnitSystem::SI)
            return number(*v, digits, row->si);
        if (row->engineering != unit) // one unit per dimension: every angle in deg
            return number(*v * row->engineering_scale, digits, row->engineering);
    }
    return number(*v * scale, digits, unit);
}

std::string humanSi(std::optional<double> v, std::string_view si_unit, int digits) {
    if (!v || !std::isfinite(*v))
        return "n/a";
    if (const UnitRow* row = findUnit(si_unit))
        return g_unit_system == UnitSystem::SI
                   ? number(*v, digits, row->si)
                   : number(*v * row->engineering_scale, digits, row->engineering);
    return number(*v, digits, si_unit);
}

double Stopwatch::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

std::string milliseconds(double seconds) {
    return number(seconds * 1e3, 4, "ms");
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
