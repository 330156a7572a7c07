#include "stewart/catalogue/choose.h"

#include "stewart/model/parameters.h"
#include "stewart/model/validation.h"

#include <algorithm>
#include <cmath>

namespace stewart::catalogue {

namespace {

const Entry* chosen(const Design& design, const Catalogue& catalogue, Kind kind) {
    const auto it = design.components.find(enumName(kind));
    return it == design.components.end() ? nullptr : catalogue.find(kind, it->second.id);
}

//! The strut stiffness of an actuator in series with two joints' axial stiffness [N/m].
double seriesStiffness(const Entry& actuator, const Entry* joint) {
    const double k = actuator.quantity("stiffness")->low();
    const Quantity* axial = joint ? joint->quantity("axial_stiffness") : nullptr;
    return axial ? 1.0 / (1.0 / k + 2.0 / axial->low()) : k;
}

} // namespace

Result<AppliedChoice> applyChoice(const Design& design, const Entry& entry, const Catalogue& catalogue) {
    Result<AppliedChoice> result;
    AppliedChoice out{design, {}};
    const std::string where = entry.file + ": entry \"" + entry.id + "\"";
    auto write = [&](std::string_view path, double value, const std::string& from) {
        const ParameterSpec* spec = findParameter(path);
        if (auto p = checkParameter(*spec, value)) {
            p->file = where;
            p->message += " (from " + from + ")";
            result.problems.push_back(*p);
            return;
        }
        spec->set(out.design, value);
        out.changes.push_back(std::string(path) + " = " + describeValue(*spec, out.design) + " " +
                              std::string(spec->si_unit) + " (" + from + ")");
    };
    switch (entry.kind) {
    case Kind::Actuators: {
        if (entry.quantity("stiffness")) {
            const Entry* joint = chosen(design, catalogue, Kind::Joints);
            write("struts.stiffness", seriesStiffness(entry, joint),
                  joint && joint->quantity("axial_stiffness") ? "stiffness in series with two " + joint->id
                                                              : std::string("stiffness"));
        }
        for (const char* key : {"force_continuous", "force_blocked"}) {
            if (const Quantity* q = entry.quantity(key)) {
                const double factor = entry.technology == "piezoelectric_stepper" ? 0.5 : 1.0;
                write("struts.force_max", factor * q->low(),
                      factor == 1.0 ? key : std::string(key) + " × 0.5");
                break;
            }
        }
        if (const Quantity* q = entry.quantity("bandwidth"))
            write("struts.actuator_bandwidth", q->low(), "bandwidth");
        if (const Quantity* q = entry.quantity("moving_mass"))
            write("struts.upper.mass", q->high(), "moving_mass");
        break;
    }
    case Kind::Joints: {
        if (const Quantity* q = entry.quantity("angle_max"))
            write("limits.joint_angle_max", q->low(),
                  q->min ? "angle_max" : "angle_max (its bound: the best case)");
        const Entry* actuator = chosen(design, catalogue, Kind::Actuators);
        if (actuator && actuator->quantity("stiffness") && entry.quantity("axial_stiffness"))
            write("struts.stiffness", seriesStiffness(*actuator, &entry),
                  actuator->id + " stiffness in series with two joints");
        break;
    }
    case Kind::Sensors: {
        if (entry.measures != "leg_length" && entry.measures != "displacement")
            break; // recorded only: the design models leg-length sensors
        if (const Quantity* q = entry.quantity("resolution"))
            write("sensors.leg_length.resolution", q->high(), "resolution");
        const Quantity* bw = entry.quantity("bandwidth");
        const double B =
            bw ? std::min(bw->low(), design.requirements.bandwidth) : design.requirements.bandwidth;
        if (const Quantity* q = entry.quantity("noise_rms"))
            write("sensors.leg_length.noise_rms", q->high(), "noise_rms");
        else if (const Quantity* d = entry.quantity("noise_density"))
            write("sensors.leg_length.noise_rms", d->high() * std::sqrt(B), "noise_density × √B");
        break;
    }
    case Kind::Materials:
        if (const Quantity* q = entry.quantity("density"))
            write("plates.platform.density", q->high(), "density");
        break;
    }
    out.design.components[std::string(enumName(entry.kind))] = ComponentChoice{entry.id, entry.catalogue};
    out.changes.push_back("components." + std::string(enumName(entry.kind)) + " = " + entry.id);
    for (Problem p : validate(out.design)) {
        p.file = where;
        result.problems.push_back(p);
    }
    if (result.problems.empty())
        result.value = std::move(out);
    return result;
}

} // namespace stewart::catalogue
