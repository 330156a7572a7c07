//! The parameter table (parameters.h): well-formed rows, valid defaults that match the Design defaults,
//! get/set round trips, refusal of out-of-range values with the design left unchanged, and agreement with the
//! design file's keys.

#include "stewart/io/design_file.h"
#include "stewart/model/parameters.h"

#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

using namespace stewart;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

//! Every parameter, the joints and the other fields are identical (bitwise for doubles).
bool sameDesign(const Design& a, const Design& b) {
    for (const ParameterSpec& spec : designParameters()) {
        const double x = spec.get(a), y = spec.get(b);
        if (!(x == y || (std::isnan(x) && std::isnan(y))) || isPresent(spec, a) != isPresent(spec, b))
            return false;
    }
    return a.name == b.name && a.kind == b.kind && a.base_joints == b.base_joints &&
           a.platform_joints == b.platform_joints && a.payload.inertia == b.payload.inertia;
}

//! The node at a table path: keys separated by dots, a component of an array as `key[k]` (of a matrix
//! `key[i][j]`).
const nlohmann::ordered_json* lookup(const nlohmann::ordered_json& root, std::string_view path) {
    const nlohmann::ordered_json* node = &root;
    size_t start = 0;
    while (true) {
        const size_t dot = path.find('.', start);
        std::string key(
            path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
        std::vector<int> indices; // `key[k]`, `key[i][j]`
        if (const auto open = key.find('['); open != std::string::npos) {
            for (size_t at = open; at < key.size() && key[at] == '['; at = key.find(']', at) + 1)
                indices.push_back(std::stoi(key.substr(at + 1)));
            key.resize(open);
        }
        if (!node->is_object() || !node->contains(key))
            return nullptr;
        node = &(*node)[key];
        for (const int index : indices) {
            if (!node->is_array() || static_cast<int>(node->size()) <= index)
                return nullptr;
            node = &(*node)[static_cast<size_t>(index)];
        }
        if (dot == std::string_view::npos)
            return node;
        start = dot + 1;
    }
}

Design generalDesign() {
    Design d = tabletopDesign();
    d.kind = GeometryKind::General;
    d.base_joints(2, 0) = 0.01; // non-planar, so it is no longer the symmetric layout
    return d;
}

} // namespace

class TestParameters : public QObject {
    Q_OBJECT

private slots:
    void tableIsWellFormed();
    void defaultsAreValidAndMatchTheDesignDefaults();
    void getSetRoundTrip();
    void setParameterAcceptsValidValuesAndUpdatesJoints();
    void setParameterRefusesOutOfRangeAndLeavesDesignUnchanged();
    void setParameterRefusesInvalidCombinations();
    void symmetricOnlyParametersRefusedForGeneralDesigns();
    void jsonPathsAreTheDesignFileKeys();
    void docsKeyTableIsTheTable();
    void validationUsesTheTableRanges();
    void typedAndOptionalRowsInTheFile();
};

void TestParameters::tableIsWellFormed() {
    const auto table = designParameters();
    QVERIFY(table.size() >= 13);
    std::set<std::string_view> names, paths;
    for (const ParameterSpec& spec : table) {
        const QString row = QString::fromUtf8(spec.name.data(), static_cast<int>(spec.name.size()));
        QVERIFY2(names.insert(spec.name).second, qPrintable("duplicate name " + row));
        QVERIFY2(paths.insert(spec.json_path).second, qPrintable("duplicate path " + row));
        // A real or integer value has a unit; a boolean or a choice has none.
        const bool unitless = spec.type == ParameterType::Boolean || spec.type == ParameterType::Choice;
        QVERIFY2(!spec.label.empty() && spec.si_unit.empty() == unitless &&
                     spec.display_unit.empty() == unitless && !spec.tooltip.empty(),
                 qPrintable(row));
        QVERIFY2(!spec.optional || (spec.present && spec.clear),
                 qPrintable(row + ": optional without present/clear"));
        if (spec.type == ParameterType::Choice)
            QVERIFY2(!spec.choices.empty() && spec.minimum == 0.0 &&
                         spec.maximum == static_cast<double>(spec.choices.size() - 1),
                     qPrintable(row + ": a choice's range is its indices"));
        if (spec.type != ParameterType::Real)
            QVERIFY2(spec.step == 1.0 && spec.default_value == std::floor(spec.default_value),
                     qPrintable(row + ": whole-number rows step by 1"));
        QVERIFY2(spec.get && spec.set, qPrintable(row));
        QVERIFY2(spec.display_scale > 0, qPrintable(row));
        QVERIFY2(spec.step > 0 && spec.step <= spec.slider_maximum - spec.slider_minimum, qPrintable(row));
        QVERIFY2(spec.slider_minimum < spec.slider_maximum, qPrintable(row));
        QVERIFY2(!checkParameter(spec, spec.slider_minimum) && !checkParameter(spec, spec.slider_maximum),
                 qPrintable(row + ": slider range outside the valid range"));
        QVERIFY2(!checkParameter(spec, spec.default_value), qPrintable(row + ": default out of range"));
        QVERIFY2(spec.display_decimals >= 0, qPrintable(row));
        QCOMPARE(findParameter(spec.name), &spec);
        QCOMPARE(findParameter(spec.json_path), &spec);
        // Units: SI stored, engineering shown, with the matching scale.
        const std::string unit(spec.si_unit), shown(spec.display_unit);
        if (unit == "m" && shown == "mm")
            QCOMPARE(spec.display_scale, 1e3);
        else if (unit == "m" && shown == "µm")
            QCOMPARE(spec.display_scale, 1e6);
        else if (unit == "rad" && shown == "deg")
            QVERIFY(std::abs(spec.display_scale - 180 / std::numbers::pi) < 1e-12);
        else if (unit == "rad" && shown == "mrad")
            QCOMPARE(spec.display_scale, 1e3);
        else
            QVERIFY2(unit == shown && spec.display_scale == 1.0, qPrintable(row + ": unexpected unit pair"));
    }
    QCOMPARE(findParameter("no_such_parameter"), nullptr);
    for (const char* required : {"base_radius", "platform_radius", "base_half_angle", "platform_half_angle",
                                 "home_height", "weighting_length"})
        QVERIFY2(findParameter(required), required);
}

void TestParameters::defaultsAreValidAndMatchTheDesignDefaults() {
    // A design built from the table's defaults is valid, and is the Design default (the tabletop design).
    Design d;
    for (const ParameterSpec& spec : designParameters())
        spec.set(d, spec.default_value);
    d.updateJoints();
    QVERIFY(validate(d).empty());
    const Design defaults;
    for (const ParameterSpec& spec : designParameters())
        QVERIFY2(spec.get(defaults) == spec.default_value,
                 qPrintable(QString("%1: Design default %2, table default %3")
                                .arg(QString::fromUtf8(spec.name.data(), static_cast<int>(spec.name.size())))
                                .arg(spec.get(defaults), 0, 'g', 17)
                                .arg(spec.default_value, 0, 'g', 17)));
    const Design tabletop = tabletopDesign();
    for (const ParameterSpec& spec : designParameters())
        QVERIFY2(spec.get(tabletop) == spec.default_value, spec.name.data());
}

void TestParameters::getSetRoundTrip() {
    for (const ParameterSpec& spec : designParameters()) {
        for (double t : {0.0, 0.137, 0.5, 1.0}) {
            double v = spec.slider_minimum + t * (spec.slider_maximum - spec.slider_minimum);
            if (spec.type != ParameterType::Real)
                v = std::round(v); // whole-number rows hold whole numbers
            Design d = tabletopDesign();
            spec.set(d, v);
            QCOMPARE(spec.get(d), v);
            // Only this row changed.
            for (const ParameterSpec& other : designParameters())
                if (&other != &spec)
                    QVERIFY2(other.get(d) == other.get(tabletopDesign()),
                             qPrintable(
                                 QString("setting %1 changed %2").arg(spec.name.data(), other.name.data())));
        }
    }
}

void TestParameters::setParameterAcceptsValidValuesAndUpdatesJoints() {
    for (const ParameterSpec& spec : designParameters()) {
        Design d = tabletopDesign();
        const double v = spec.get(d) + spec.step; // one step up from a valid design stays valid
        const auto problem = setParameter(d, spec, v);
        QVERIFY2(!problem,
                 qPrintable(QString("%1 = %2 refused: %3")
                                .arg(spec.name.data())
                                .arg(v)
                                .arg(problem ? QString::fromStdString(problem->message) : QString())));
        QCOMPARE(spec.get(d), v);
        QVERIFY(validate(d).empty());
        // Derived joints follow.
        const auto [b, a] = symmetricJoints(d.symmetric);
        QVERIFY(d.base_joints == b && d.platform_joints == a);
    }
    Design d = tabletopDesign();
    QVERIFY(!setParameter(d, *findParameter("base_radius"), 0.42));
    QVERIFY(std::abs(d.base_joints.col(3).norm() - 0.42) < 1e-15);
    QVERIFY(!setParameter(d, *findParameter("geometry.platform_half_angle"), 0.2));
    QVERIFY(std::abs((d.platform_joints.col(0) - d.platform_joints.col(5)).norm() -
                     2 * 0.15 * std::sin(0.2)) < 1e-15);
}

void TestParameters::setParameterRefusesOutOfRangeAndLeavesDesignUnchanged() {
    for (const ParameterSpec& spec : designParameters()) {
        std::vector<double> bad{kNaN, kInf, -kInf};
        const double below =
            spec.minimum_exclusive ? spec.minimum : spec.minimum - std::max(1.0, std::abs(spec.minimum));
        bad.push_back(below);
        bad.push_back(spec.minimum - 1e-9 * std::max(1.0, std::abs(spec.minimum)));
        if (std::isfinite(spec.maximum))
            bad.push_back(spec.maximum * (1 + 1e-9) + 1e-12);
        for (double v : bad) {
            Design d = tabletopDesign();
            const Design before = d;
            const auto problem = setParameter(d, spec, v);
            QVERIFY2(problem.has_value(),
                     qPrintable(QString("%1 = %2 accepted").arg(spec.name.data()).arg(v)));
            QCOMPARE(problem->path, std::string(spec.json_path));
            QVERIFY(!problem->message.empty());
            QVERIFY2(sameDesign(d, before),
                     qPrintable(QString("%1 = %2 changed the design").arg(spec.name.data()).arg(v)));
            QVERIFY(checkParameter(spec, v).has_value());
        }
        // Exactly at an exclusive minimum is refused, at an inclusive one accepted by checkParameter.
        QCOMPARE(checkParameter(spec, spec.minimum).has_value(), spec.minimum_exclusive);
    }
    // Messages name the value and the bound.
    const auto p = checkParameter(*findParameter("base_radius"), -0.3);
    QVERIFY(p && p->message.find("-0.3") != std::string::npos && p->message.find('0') != std::string::npos);
}

void TestParameters::setParameterRefusesInvalidCombinations() {
    // Each value in range on its own, but the design would be invalid: refused, design unchanged.
    Design d = tabletopDesign();
    const Design before = d;
    auto p = setParameter(d, *findParameter("leg_length_min"), d.limits.leg_length_max + 0.01);
    QVERIFY(p.has_value());
    QVERIFY(sameDesign(d, before));
    p = setParameter(d, *findParameter("base_half_angle"), 0.0); // base joints coincide pairwise
    QVERIFY(p.has_value());
    QCOMPARE(p->path, std::string("geometry.base_half_angle"));
    QVERIFY(sameDesign(d, before));
}

void TestParameters::symmetricOnlyParametersRefusedForGeneralDesigns() {
    int symmetric_only = 0;
    for (const ParameterSpec& spec : designParameters()) {
        Design d = generalDesign();
        const Design before = d;
        const auto p = setParameter(d, spec, spec.get(d) + spec.step);
        if (spec.symmetric_only) {
            ++symmetric_only;
            QVERIFY(p.has_value());
            QCOMPARE(p->path, std::string(spec.json_path));
            QVERIFY(sameDesign(d, before));
        } else {
            QVERIFY2(!p.has_value(), spec.name.data());
            QVERIFY(d.base_joints == before.base_joints); // general joints are not recomputed
        }
    }
    QCOMPARE(symmetric_only, 4); // r_a, r_b, α_a, α_b
}

void TestParameters::jsonPathsAreTheDesignFileKeys() {
    // One table drives the design file: every row's json_path holds its value in a written file, and a file
    // with a changed value reads back into that row.
    Design d = tabletopDesign();
    for (const ParameterSpec& spec : designParameters())
        spec.set(d, spec.slider_minimum + 0.3 * (spec.slider_maximum - spec.slider_minimum));
    // Keep the combination valid (limits in order, half-angles distinct from 0).
    d.limits.leg_length_min = 0.1;
    d.limits.leg_length_max = 0.9;
    d.updateJoints();
    const Problems problems = validate(d);
    QVERIFY2(problems.empty(), problems.empty() ? "" : formatProblem(problems.front()).c_str());
    const nlohmann::ordered_json json = designToJson(DesignFile{d, nlohmann::ordered_json::object()});
    for (const ParameterSpec& spec : designParameters()) {
        const auto* node = lookup(json, spec.json_path);
        QVERIFY2(node, spec.json_path.data());
        switch (spec.type) {
        case ParameterType::Real:
            QVERIFY2(node->is_number(), spec.json_path.data());
            QCOMPARE(node->get<double>(), spec.get(d));
            break;
        case ParameterType::Integer:
            QVERIFY2(node->is_number_integer(), spec.json_path.data());
            QCOMPARE(node->get<double>(), spec.get(d));
            break;
        case ParameterType::Boolean:
            QVERIFY2(node->is_boolean(), spec.json_path.data());
            QCOMPARE(node->get<bool>() ? 1.0 : 0.0, spec.get(d));
            break;
        case ParameterType::Choice:
            QVERIFY2(node->is_string(), spec.json_path.data());
            QCOMPARE(node->get<std::string>(), std::string(choiceName(spec, spec.get(d))));
            break;
        }
    }
    const auto back = parseDesign(json.dump(), "<test>");
    QVERIFY(back.ok());
    QVERIFY(sameDesign(back.value->design, d));
}

namespace {

//! The row docs/design-file.md must have for a table row: key, unit, required, default, valid.
std::string keyTableRow(const ParameterSpec& spec) {
    const std::string required = !spec.required ? "no" : spec.symmetric_only ? "symmetric" : "yes";
    // The default as the file spells it; an optional row's default is its absence.
    std::string default_value = spec.required   ? "—"
                                : spec.optional ? "absent"
                                                : formatValue(spec.default_value);
    if (!spec.required && spec.type == ParameterType::Choice)
        default_value = "`\"" + std::string(choiceName(spec, spec.default_value)) + "\"`";
    if (!spec.required && spec.type == ParameterType::Boolean)
        default_value = spec.default_value != 0.0 ? "`true`" : "`false`";
    const std::string unit = spec.si_unit.empty() ? "—" : std::string(spec.si_unit);
    std::string valid = describeRange(spec);
    if (!spec.note.empty())
        valid += "; " + std::string(spec.note);
    return "| `" + std::string(spec.json_path) + "` | " + unit + " | " + required + " | " + default_value +
           " | " + valid + " |";
}

} // namespace

void TestParameters::docsKeyTableIsTheTable() {
    // docs/design-file.md's key table lists every row of the parameter table exactly as the table says
    // (unit, required, default, range), and no parameter the table does not have. On a mismatch the expected
    // rows are printed, ready to paste.
    std::ifstream in(std::string(STEWART_SOURCE_DIR) + "/docs/design-file.md");
    QVERIFY(in.good());
    std::vector<std::string> doc_rows;
    for (std::string line; std::getline(in, line);)
        if (line.starts_with("| `"))
            doc_rows.push_back(line);
    std::string expected;
    bool all_present = true;
    for (const ParameterSpec& spec : designParameters()) {
        const std::string row = keyTableRow(spec);
        expected += row + "\n";
        all_present = all_present && std::find(doc_rows.begin(), doc_rows.end(), row) != doc_rows.end();
    }
    if (!all_present)
        qWarning("docs/design-file.md must list the parameter table as:\n%s", expected.c_str());
    QVERIFY(all_present);
    // Every other documented key is one the reader handles outside the table.
    const std::set<std::string> outside{
        "format", "version", "name", "geometry.kind", "geometry.base_joints", "geometry.platform_joints"};
    for (const std::string& row : doc_rows) {
        const std::string key = row.substr(3, row.find('`', 3) - 3);
        QVERIFY2(findParameter(key) != nullptr || outside.count(key), key.c_str());
    }
}

void TestParameters::validationUsesTheTableRanges() {
    // validate() reports a value just outside any row's range with the table's message, so the ranges live
    // in the table only.
    for (const ParameterSpec& spec : designParameters()) {
        if (spec.type == ParameterType::Boolean)
            continue; // a bool field cannot hold an out-of-range value (checkParameter's refusal: above)
        Design d = tabletopDesign();
        const double outside = spec.minimum_exclusive ? spec.minimum : spec.minimum - 1.0;
        spec.set(d, outside);
        const Problems problems = validate(d);
        const auto expected = checkParameter(spec, outside);
        QVERIFY2(expected.has_value(), spec.name.data());
        bool found = false;
        for (const Problem& p : problems)
            found = found || (p.path == expected->path && p.message == expected->message);
        QVERIFY2(found,
                 qPrintable(QString::fromStdString(std::string(spec.name) + ": " + expected->message)));
    }
}

void TestParameters::typedAndOptionalRowsInTheFile() {
    // Integers, booleans and choices are written as JSON integers, booleans and names; an optional row is
    // absent from the file until set, absent again once cleared, and validation ignores it while absent.
    Design d = tabletopDesign();
    const ParameterSpec& bandwidth = *findParameter("struts.actuator_bandwidth");
    QVERIFY(bandwidth.optional && !isPresent(bandwidth, d));
    auto json = designToJson(DesignFile{d, {}});
    QVERIFY(!lookup(json, "struts.actuator_bandwidth"));
    QCOMPARE(lookup(json, "control.kind")->get<std::string>(), std::string("pid"));
    QVERIFY(lookup(json, "control.gravity_feedforward")->is_boolean());
    QVERIFY(lookup(json, "control.delay_samples")->is_number_integer());
    QVERIFY(!setParameter(d, bandwidth, 2000.0));
    QVERIFY(isPresent(bandwidth, d));
    QVERIFY(!setParameter(d, *findParameter("control.kind"), 1.0));
    QVERIFY(!setParameter(d, *findParameter("control.gravity_feedforward"), 1.0));
    QVERIFY(!setParameter(d, *findParameter("control.delay_samples"), 3.0));
    json = designToJson(DesignFile{d, json});
    QCOMPARE(lookup(json, "struts.actuator_bandwidth")->get<double>(), 2000.0);
    QCOMPARE(lookup(json, "control.kind")->get<std::string>(), std::string("none"));
    QCOMPARE(lookup(json, "control.gravity_feedforward")->get<bool>(), true);
    QCOMPARE(lookup(json, "control.delay_samples")->get<int>(), 3);
    auto back = parseDesign(json.dump(), "<test>");
    QVERIFY(back.ok());
    QVERIFY(sameDesign(back.value->design, d));
    bandwidth.clear(d);
    json = designToJson(DesignFile{d, json}); // the key kept from the document goes too
    QVERIFY(!lookup(json, "struts.actuator_bandwidth"));
    back = parseDesign(json.dump(), "<test>");
    QVERIFY(back.ok() && !isPresent(bandwidth, back.value->design));
    // An absent optional value is not validated; a present one is.
    d.struts.actuator_bandwidth.reset();
    QVERIFY(validate(d).empty());
    d.struts.actuator_bandwidth = -5.0;
    QCOMPARE(validate(d).size(), size_t(1));
    // Wrong spellings name the key, what was expected and what was found.
    json["control"]["kind"] = "lqr";
    json["control"]["gravity_feedforward"] = 1;
    json["control"]["delay_samples"] = 1.5;
    const auto bad = parseDesign(json.dump(), "f.json");
    QVERIFY(!bad.ok());
    std::string all;
    for (const Problem& p : bad.problems)
        all += formatProblem(p) + "\n";
    QVERIFY2(all.find("control.kind: expected \"pid\" or \"none\", got a string (\"lqr\")") !=
                 std::string::npos,
             all.c_str());
    QVERIFY2(all.find("control.gravity_feedforward: expected true or false, got a number") !=
                 std::string::npos,
             all.c_str());
    QVERIFY2(all.find("control.delay_samples: expected an integer, got a number (1.5)") != std::string::npos,
             all.c_str());
    QCOMPARE(bad.problems.size(), size_t(3));
    QCOMPARE(describeValue(*findParameter("control.kind"), tabletopDesign()), std::string("pid"));
    QCOMPARE(describeValue(bandwidth, tabletopDesign()), std::string("absent"));
}

QTEST_APPLESS_MAIN(TestParameters)
#include "test_parameters.moc"
