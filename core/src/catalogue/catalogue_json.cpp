#include "stewart/catalogue/catalogue_json.h"

#include "stewart/catalogue/ranking.h"

#include <cmath>

namespace stewart::catalogue {

using Json = nlohmann::ordered_json;

namespace {

Json optionalJson(const std::optional<double>& x) {
    return x ? Json(*x) : Json(nullptr);
}

Json verdictJson(const Verdict& v) {
    Json j;
    j["kind"] = std::string(enumName(v.entry->kind));
    j["id"] = v.entry->id;
    j["name"] = v.entry->name;
    j["technology"] = v.entry->technology;
    j["level"] = v.entry->level;
    j["catalogue"] = v.entry->catalogue;
    j["verdict"] = std::string(enumName(v.level));
    Json reasons = Json::array();
    for (const Reason& r : v.reasons) {
        Json x;
        x["check"] = r.check;
        x["figure"] = r.figure;
        x["worst"] = optionalJson(r.worst);
        x["best"] = optionalJson(r.best);
        x["relation"] = r.at_least ? ">=" : "<=";
        x["requirement_name"] = r.requirement_name;
        x["requirement"] = r.requirement;
        x["unit"] = r.unit;
        x["verdict"] = std::string(enumName(r.level));
        x["note"] = r.note;
        x["source"] = r.source;
        x["text"] = formatReason(r);
        const auto shortfall = reasonShortfall(r);
        x["shortfall"] = shortfall && std::isfinite(*shortfall) ? Json(*shortfall) : Json(nullptr);
        x["margin"] = optionalJson(reasonMargin(r));
        reasons.push_back(x);
    }
    j["reasons"] = reasons;
    j["info"] = v.info;
    return j;
}

Json rankingJson(const Ranking& k) {
    Json j;
    j["kind"] = std::string(enumName(k.kind));
    j["summary"] = k.summary;
    j["advice"] = k.advice;
    j["passing"] = k.passing;
    j["possible"] = k.possible;
    j["unknown"] = k.unknown;
    j["failing"] = k.failing;
    Json candidates = Json::array();
    for (const Candidate& c : k.candidates) {
        Json x;
        x["id"] = c.verdict->entry->id;
        x["verdict"] = std::string(enumName(c.verdict->level));
        x["shortfall"] = c.shortfall && std::isfinite(*c.shortfall) ? Json(*c.shortfall) : Json(nullptr);
        x["binding"] =
            c.binding >= 0 ? Json(c.verdict->reasons[static_cast<size_t>(c.binding)].check) : Json(nullptr);
        x["unknown"] = c.unknown;
        candidates.push_back(x);
    }
    j["candidates"] = candidates;
    return j;
}

Json figuresJson(const DesignFigures& f) {
    Json j;
    j["force_box"] = optionalJson(f.force_box);
    j["force_ball"] = optionalJson(f.force_ball);
    j["stroke"] = f.stroke;
    j["speed"] = f.speed;
    j["bandwidth"] = f.bandwidth;
    j["joint_angle"] = f.joint_angle;
    j["joint_angle_set"] =
        f.joint_angle_workspace ? std::string(enumName(*f.joint_angle_workspace)) : std::string("travel_box");
    j["joint_angle_tolerance"] = f.joint_angle_tolerance;
    j["joint_angle_converged"] = f.joint_angle_converged;
    j["joint_angle_note"] = f.joint_angle_note;
    j["acceleration"] = f.acceleration;
    j["angular_rate"] = f.angular_rate;
    j["plate_radius"] = f.plate_radius;
    j["plate_thickness"] = f.plate_thickness;
    j["lowest_mode"] = optionalJson(f.lowest_mode);
    return j;
}

} // namespace

Json chooseToJson(const Design& design, const DesignFigures& figures,
                  const std::optional<std::string>& chosen, const std::vector<std::string>& changes,
                  const std::vector<Verdict>& verdicts, const Problems& catalogue_errors) {
    Json j;
    j["design"] = design.name;
    j["figures"] = figuresJson(figures);
    j["chosen"] = chosen ? Json(*chosen) : Json(nullptr);
    j["changes"] = changes;
    Json entries = Json::array();
    for (const Verdict& v : verdicts)
        entries.push_back(verdictJson(v));
    j["entries"] = entries;
    Json ranked = Json::array();
    for (const Ranking& k : rankAllKinds(verdicts))
        ranked.push_back(rankingJson(k));
    j["rankings"] = ranked;
    Json errors = Json::array();
    for (const Problem& p : catalogue_errors)
        errors.push_back(formatProblem(p));
    j["catalogue_errors"] = errors;
    return j;
}

} // namespace stewart::catalogue
