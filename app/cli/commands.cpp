#include "commands.h"

#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

namespace stewart::cli {

std::vector<Command>& commands() {
    static std::vector<Command> all;
    return all;
}

std::string commandHelp(const Command& c) {
    std::ostringstream s;
    s << "usage: stewart-cli " << c.name << " " << c.synopsis << "\n\n" << c.summary << "\n\noptions:\n";
    for (const auto& o : c.options) {
        std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
        s << std::left << std::setw(34) << left << " " << o.help << "\n";
    }
    s << std::left << std::setw(34) << "  --help"
      << " "
      << "show this help\n";
    if (!c.details.empty())
        s << "\n" << c.details;
    return s.str();
}

OptionSpec jsonOption() {
    return {"json", "", "print one JSON object on stdout (SI units: m, rad, N, N m, kg, s, Hz)"};
}

OptionSpec poseOption() {
    return {"pose", "x,y,z,rx,ry,rz",
            "pose of the platform frame in the base frame [m, m, m, rad, rad, rad]; z is absolute; "
            "R = Rz(rz) Ry(ry) Rx(rx) (default: home pose 0,0,h,0,0,0)"};
}

std::optional<DesignFile> loadDesign(const Arguments& args, std::ostream& err) {
    if (args.positional.empty()) {
        err << "stewart-cli: missing DESIGN (a *.stewart.json file)\n";
        return std::nullopt;
    }
    auto r = readDesignFile(args.positional.front());
    for (const auto& p : r.problems)
        err << formatProblem(p) << "\n";
    if (!r.ok())
        return std::nullopt;
    return std::move(*r.value);
}

std::optional<Pose> poseArgument(const Arguments& args, const Design& design, std::ostream& err) {
    auto text = args.value("pose");
    if (!text)
        return design.homePose();
    std::string error;
    auto values = parseNumberList(*text, error);
    if (!values) {
        err << "--pose: " << error << "; expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad]\n";
        return std::nullopt;
    }
    if (values->size() != 6) {
        err << "--pose: expected six numbers x,y,z,rx,ry,rz [m, m, m, rad, rad, rad], got " << values->size()
            << "\n";
        return std::nullopt;
    }
    return Pose{(*values)[0], (*values)[1], (*values)[2], (*values)[3], (*values)[4], (*values)[5]};
}

std::string human(std::optional<double> v, double scale, const std::string& unit, int digits) {
    if (!v || !std::isfinite(*v))
        return "n/a";
    std::ostringstream s;
    s << std::setprecision(digits) << *v * scale;
    if (!unit.empty())
        s << " " << unit;
    return s.str();
}

} // namespace stewart::cli
