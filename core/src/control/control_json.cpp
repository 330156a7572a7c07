#include "stewart/control/control_json.h"

#include "stewart/io/analysis_json.h"

namespace stewart::control {

using Json = nlohmann::ordered_json;

namespace {

//! Per-axis optional figures (bandwidths) as an array, null where absent.
Json optionalArray(const std::array<std::optional<double>, 6>& values) {
    Json a = Json::array();
    for (const auto& v : values)
        a.push_back(jsonNumber(v));
    return a;
}

} // namespace

Json modesToJson(const Pose& pose, const dynamics::LinearModel& model, const dynamics::Modes& modes,
                 const std::vector<Pole>& poles) {
    Json j;
    j["pose"] = jsonVector(pose.vector());
    j["frequencies"] = jsonVector(modes.frequencies);
    j["damping_ratios"] = jsonVector(modes.damping_ratios);
    j["mode_shapes"] = jsonMatrix(Matrix6(modes.shapes.transpose()));
    j["mass_matrix"] = jsonMatrix(model.mass_matrix);
    j["stiffness_matrix"] = jsonMatrix(model.stiffness_matrix);
    j["geometric_stiffness"] = jsonMatrix(model.geometric_stiffness);
    j["damping_matrix"] = jsonMatrix(model.damping_matrix);
    Json p = Json::array();
    for (const auto& pole : poles)
        p.push_back({{"frequency", pole.frequency}, {"damping_ratio", pole.damping_ratio}});
    j["closed_loop_poles"] = p;
    return j;
}

Json simulationSummaryToJson(const SimulationSummary& s) {
    Json j;
    j["axis"] = std::string(kPoseCoordinateNames[static_cast<size_t>(s.axis)]);
    j["rise_time"] = jsonNumber(s.rise_time);
    j["settling_time"] = jsonNumber(s.settling_time);
    j["overshoot"] = jsonNumber(s.overshoot);
    j["steady_state_error"] = jsonNumber(s.steady_state_error);
    j["settled"] = s.settled ? Json(*s.settled) : Json();
    j["rms_tracking_error"] = jsonVector(s.rms_tracking_error);
    j["rms_leg_length_error"] = s.rms_leg_length_error;
    j["peak_actuator_force"] = s.peak_actuator_force;
    j["force_max"] = s.force_max;
    j["saturated_samples"] = s.saturated_samples;
    j["peak_stroke"] = s.peak_stroke;
    return j;
}

Json simulationToJson(const SimulationResult& r) {
    Json j;
    const auto rows = [&](auto get) {
        Json a = Json::array();
        for (const auto& s : r.samples)
            a.push_back(get(s));
        return a;
    };
    using Sample = SimulationSample;
    j["time"] = rows([](const Sample& s) { return Json(s.time); });
    j["pose"] = rows([](const Sample& s) { return jsonVector(s.pose.vector()); });
    j["pose_reference"] = rows([](const Sample& s) { return jsonVector(s.pose_reference.vector()); });
    j["leg_lengths"] = rows([](const Sample& s) { return jsonVector(s.leg_lengths); });
    j["leg_length_errors"] = rows([](const Sample& s) { return jsonVector(s.leg_length_errors); });
    j["actuator_forces"] = rows([](const Sample& s) { return jsonVector(s.actuator_forces); });
    j["saturated"] = rows([](const Sample& s) { return Json(s.saturated); });
    j["summary"] = simulationSummaryToJson(r.summary);
    j["status"] = std::string(enumName(r.status));
    j["message"] = r.message;
    j["stop_time"] = r.stop_time;
    j["integration_step"] = r.integration_step;
    return j;
}

Json responseToJson(const Design& design, const FrequencyResponse& r) {
    Json j;
    j["kind"] = std::string(enumName(r.kind));
    j["frequency"] = r.frequency;
    Json mag = Json::array(), ph = Json::array(), full = Json::array();
    for (size_t p = 0; p < r.frequency.size(); ++p) {
        mag.push_back(jsonVector(r.magnitude[p]));
        ph.push_back(jsonVector(r.phase[p]));
        full.push_back(jsonMatrix(r.full_magnitude[p]));
    }
    j["magnitude"] = mag;
    j["phase"] = ph;
    j["full_magnitude"] = full;
    j["bandwidth"] = optionalArray(r.bandwidth);
    j["bandwidth_requirement"] = design.requirements.bandwidth;
    j["meets_bandwidth_requirement"] =
        r.kind == ResponseKind::Reference ? Json(r.meets_bandwidth_requirement) : Json();
    return j;
}

Json tuningToJson(const TuningResult& t) {
    Json j;
    j["target_bandwidth"] = t.target_bandwidth;
    j["kp"] = t.controller.kp;
    j["ki"] = t.controller.ki;
    j["kd"] = t.controller.kd;
    j["linear_bandwidth"] = optionalArray(t.linear_bandwidth);
    j["minimum_damping_ratio"] = t.minimum_damping_ratio;
    j["damping_margin"] = t.damping_margin;
    j["limited_by_damping"] = t.limited_by_damping;
    j["simulated_amplitude_ratio"] = jsonVector(t.simulated_amplitude_ratio);
    j["simulation_meets_target"] = t.simulation_meets_target;
    j["note"] = t.note;
    return j;
}

} // namespace stewart::control
