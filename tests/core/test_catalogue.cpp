//! The component catalogues (catalogue/*.h, docs/catalogue.md): every shipped entry loads; each kind of bad
//! entry gives its message while the rest loads; verdicts at each boundary (just enough, just too little);
//! the plate's mass and inertia against the disc's closed form and the halves of a disc; the bending formula
//! against its source's numbers and Irvine's form; the thermal leg-length error against finite differences
//! of the inverse kinematics; choosing an entry writes the design and round-trips through the design file.

#include "stewart/catalogue/catalogue.h"
#include "stewart/catalogue/choose.h"
#include "stewart/catalogue/plate.h"
#include "stewart/catalogue/verdicts.h"
#include "stewart/dynamics/equation_of_motion.h"
#include "stewart/dynamics/moving_body.h"
#include "stewart/io/design_file.h"
#include "stewart/io/unknown_keys.h"
#include "stewart/kinematics/forward.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/statics/sizing.h"
#include "stewart/test/random_designs.h"

#include <QtTest/QtTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>

using namespace stewart;
using namespace stewart::catalogue;

namespace {

const std::filesystem::path kShipped = std::filesystem::path(STEWART_SOURCE_DIR) / "resources" / "catalogue";

std::string num(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
}

//! A catalogue file of `kind` with one source "s" and the given entries (JSON object texts).
std::string fileText(const std::string& kind, const std::vector<std::string>& entries) {
    std::string text =
        R"({"format": "stewart-designer/catalogue", "version": 1, "kind": ")" + kind +
        R"(", "sources": {"s": {"document": "d", "publisher": "p", "url": "u"}}, "entries": [)";
    for (size_t i = 0; i < entries.size(); ++i)
        text += (i ? "," : "") + entries[i];
    return text + "]}";
}

//! An entry with id, name, technology and a source, plus `extra` members (", ..." text).
std::string entryText(const std::string& id, const std::string& technology, const std::string& extra) {
    return R"({"id": ")" + id + R"(", "name": "n", "technology": ")" + technology +
           R"(", "level": "example", "source": {"ref": "s", "where": "w"})" + extra + "}";
}

std::string q(double value, const std::string& unit) {
    return R"({"value": )" + num(value) + R"(, "unit": ")" + unit + R"("})";
}

std::string range(double lo, double hi, const std::string& unit) {
    return R"({"min": )" + num(lo) + R"(, "max": )" + num(hi) + R"(, "unit": ")" + unit + R"("})";
}

Catalogue load(const std::string& kind, const std::vector<std::string>& entries) {
    Catalogue c;
    addCatalogueText(c, fileText(kind, entries), kind + ".json", "test");
    return c;
}

const Reason* reason(const Verdict& v, const std::string& check) {
    for (const Reason& r : v.reasons)
        if (r.check == check)
            return &r;
    return nullptr;
}

Level levelOf(const std::string& kind, const std::string& technology, const std::string& extra,
              const std::string& check, const Design& design = tabletopDesign()) {
    const Catalogue c = load(kind, {entryText("x", technology, extra)});
    if (c.entries.size() != 1)
        return Level::NotApplicable;
    const Verdict v = judgeEntry(c.entries[0], design, designFigures(design), c);
    const Reason* r = reason(v, check);
    return r ? r->level : Level::NotApplicable;
}

} // namespace

class TestCatalogue : public QObject {
    Q_OBJECT
private slots:
    void shippedEntriesLoad();
    void unitsConvertToSi();
    void badEntries_data();
    void badEntries();
    void badFileIsSkippedWhole();
    void laterFolderReplacesEntry();
    void actuatorBoundaries();
    void jointBoundaries();
    void jointAngleOverTheWorkspace();
    void sensorBoundaries();
    void designFiguresAreTheSizing();
    void discMassAndInertia();
    void plateJoinsTheMovingBody();
    void bendingFrequency();
    void bendingBoundary();
    void thermalErrorIsFirstOrderKinematics();
    void thermalPoseErrorAgainstForwardKinematics();
    void shippedVerdictsAreFinite();
    void choosingWritesTheDesign();
    void componentsRoundTrip();
};

void TestCatalogue::shippedEntriesLoad() {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    for (const Problem& p : c.errors)
        qWarning("%s", formatProblem(p).c_str());
    QVERIFY(c.errors.empty());
    // The oracle: the number of entries in each file's array, read with a plain JSON parser.
    for (const Kind kind : enumValues<Kind>()) {
        std::ifstream in(kShipped / (std::string(enumName(kind)) + ".json"));
        const auto json = nlohmann::json::parse(in);
        QCOMPARE(c.ofKind(kind).size(), json["entries"].size());
        QVERIFY(!c.ofKind(kind).empty());
        for (const Entry* e : c.ofKind(kind)) {
            QCOMPARE(e->catalogue, std::string("shipped"));
            QVERIFY(!e->source.ref.empty());
            QVERIFY2(c.sources.contains(e->source.ref), e->id.c_str());
        }
    }
    QCOMPARE(c.ofKind(Kind::Actuators).size(), size_t{12});
    QCOMPARE(c.ofKind(Kind::Materials).size(), size_t{8});
    // The folder the programs find is the source tree's in a build tree.
    QVERIFY(!shippedCatalogueFolder().empty());
}

void TestCatalogue::unitsConvertToSi() {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    const Entry* sa = c.find(Kind::Actuators, "piezodrive-sa050510");
    QVERIFY(sa);
    QCOMPARE(sa->quantity("stroke")->low(), 14e-6);
    QCOMPARE(sa->quantity("stiffness")->low(), 108e6);
    QCOMPARE(sa->quantity("first_resonance")->low(), 150e3);
    QCOMPARE(sa->quantity("mass")->low(), 2e-3);
    const Entry* nxc = c.find(Kind::Sensors, "queensgate-nxc-long");
    QVERIFY(nxc);
    QCOMPARE(nxc->quantity("noise_density")->low(), 75e-12);
    const Entry* ujoint = c.find(Kind::Joints, "universal-joint");
    QVERIFY(ujoint);
    QVERIFY(std::abs(ujoint->quantity("angle_max")->low() - 37.5 * std::numbers::pi / 180) < 1e-15);
    const Entry* al = c.find(Kind::Materials, "aluminium-6061-t6");
    QVERIFY(al);
    QCOMPARE(al->quantity("density")->low(), 2700.0);
    QCOMPARE(al->quantity("youngs_modulus")->low(), 68e9); // a range: 68 GPa (secondary) to 68.9 GPa (AA)
    QCOMPARE(al->quantity("youngs_modulus")->high(), 68.9e9);
    QVERIFY(std::abs(al->quantity("cte")->high() - 23.6e-6) < 1e-18);
    QVERIFY(std::abs(al->quantity("cte")->low() - 23.2e-6) < 1e-18);
    QVERIFY(findUnit("μm") && findUnit("µm") && findUnit("um"));
    QVERIFY(!findUnit("furlong"));
    QCOMPARE(findUnit("g")->to_si, 1e-3);
}

void TestCatalogue::badEntries_data() {
    QTest::addColumn<QString>("kind");
    QTest::addColumn<QString>("entry");
    QTest::addColumn<QString>("message");
    const auto add = [](const char* name, const char* kind, const std::string& entry, const char* message) {
        QTest::newRow(name) << kind << QString::fromStdString(entry) << message;
    };
    add("missing field", "actuators",
        R"({"id": "bad", "technology": "piezoelectric", "level": "class", "source": {"ref": "s"}})",
        R"(actuators.json: entry "bad": name: required)");
    add("missing id", "actuators", R"({"name": "x", "technology": "piezoelectric", "level": "class"})",
        "actuators.json: entry 2 (no id): id: required");
    add("negative stiffness", "actuators",
        entryText("bad", "piezoelectric", R"(, "stiffness": )" + q(-108, "N/µm")),
        R"(actuators.json: entry "bad": stiffness: must be > 0 N/m, got -108000000 N/m)");
    add("unit-less string", "actuators", entryText("bad", "inductive", R"(, "stroke": "40 µm")"),
        R"(entry "bad": stroke: expected {"value"|"min"|"max", "unit"}, got a string ("40 µm"): a figure needs a unit)");
    add("bare number", "actuators", entryText("bad", "inductive", R"(, "force_peak": 144.6)"),
        R"(force_peak: expected {"value"|"min"|"max", "unit"}, got a number (144.6): a figure needs a unit)");
    add("no unit", "actuators", entryText("bad", "inductive", R"(, "stroke": {"value": 4})"),
        "stroke: unit: required (a figure needs a unit)");
    add("unknown unit", "actuators", entryText("bad", "inductive", R"(, "stroke": )" + q(1, "furlong")),
        R"(stroke: unit "furlong" is not accepted (expected a length: m, mm, µm, nm, pm, in))");
    add("wrong dimension", "actuators", entryText("bad", "inductive", R"(, "stroke": )" + q(1, "N")),
        R"(stroke: unit "N" has the wrong dimension (expected a length, got a force))");
    add("min above max", "materials",
        entryText("bad", "granite", R"(, "isotropic": true, "cte": )" + range(9, 4.7, "µm/(m·K)")),
        "cte: min 9 is greater than max 4.7");
    add("unknown source", "joints",
        R"({"id": "bad", "name": "n", "technology": "flexure", "level": "class", "source": {"ref": "riverhawk"}})",
        R"(joints.json: entry "bad": source: ref "riverhawk" is not in "sources")");
    add("bad measures", "sensors", entryText("bad", "capacitive", R"(, "measures": "gap")"),
        R"(measures: expected one of leg_length, displacement, angle, acceleration, angular_rate, got "gap")");
    add("poisson out of range", "materials",
        entryText("bad", "steel", R"(, "isotropic": true, "poissons_ratio": )" + q(0.7, "1")),
        "poissons_ratio: must lie in (-1, 0.5], got 0.7");
}

void TestCatalogue::badEntries() {
    QFETCH(QString, kind);
    QFETCH(QString, entry);
    QFETCH(QString, message);
    const std::string k = kind.toStdString();
    // A good entry of the same kind before the bad one, which must still load.
    std::string good_extra = k == "materials" ? R"(, "isotropic": true)"
                             : k == "sensors" ? R"(, "measures": "leg_length")"
                                              : "";
    const std::string technology = k == "actuators" ? "piezoelectric"
                                   : k == "sensors" ? "capacitive"
                                   : k == "joints"  ? "flexure"
                                                    : "steel";
    const Catalogue c = load(k, {entryText("good", technology, good_extra), entry.toStdString()});
    QCOMPARE(c.entries.size(), size_t{1});
    QCOMPARE(c.entries[0].id, std::string("good"));
    QCOMPARE(c.errors.size(), size_t{1});
    const QString got = QString::fromStdString(formatProblem(c.errors[0]));
    QVERIFY2(got.contains(message), qPrintable(got));
}

void TestCatalogue::badFileIsSkippedWhole() {
    Catalogue c;
    addCatalogueText(c, R"({"format": "stewart-designer/catalogue", "version": 1, "kind": "actuators", )",
                     "broken.json", "test");
    addCatalogueText(c, R"({"format": "stewart-designer/design", "version": 1})", "design.json", "test");
    addCatalogueText(c, fileText("wheels", {}), "wheels.json", "test");
    addCatalogueText(c, fileText("joints", {entryText("ok", "flexure", "")}), "joints.json", "test");
    QCOMPARE(c.errors.size(), size_t{3});
    QVERIFY(formatProblem(c.errors[0]).starts_with("broken.json:line 1, column "));
    QVERIFY(formatProblem(c.errors[0]).find(": invalid JSON: ") != std::string::npos);
    QCOMPARE(
        formatProblem(c.errors[1]),
        std::string(
            R"(design.json: format: expected "stewart-designer/catalogue", got a string ("stewart-designer/design"))"));
    QVERIFY(formatProblem(c.errors[2]).starts_with("wheels.json: kind: expected"));
    QCOMPARE(c.entries.size(), size_t{1});
    // An unknown key or technology is a warning: the entry loads.
    const Catalogue w = load("joints", {entryText("w", "magnetic", R"(, "colour": "red")")});
    QCOMPARE(w.entries.size(), size_t{1});
    QCOMPARE(w.warnings.size(), size_t{2});
}

void TestCatalogue::laterFolderReplacesEntry() {
    Catalogue c;
    addCatalogueText(c, fileText("joints", {entryText("j", "flexure", R"(, "angle_max": )" + q(10, "deg"))}),
                     "a.json", "shipped");
    addCatalogueText(c,
                     fileText("joints", {entryText("j", "flexure", R"(, "angle_max": )" + q(20, "deg")),
                                         entryText("j", "flexure", "")}),
                     "b.json", "user");
    QCOMPARE(c.entries.size(), size_t{1});
    QCOMPARE(c.entries[0].catalogue, std::string("user"));
    QVERIFY(std::abs(c.entries[0].quantity("angle_max")->low() - 20 * std::numbers::pi / 180) < 1e-15);
    QCOMPARE(c.errors.size(), size_t{1});   // the same id twice in one file
    QCOMPARE(c.warnings.size(), size_t{1}); // replaced
}

void TestCatalogue::actuatorBoundaries() {
    const Design d = tabletopDesign();
    const DesignFigures f = designFigures(d);
    QVERIFY(f.force_box && *f.force_box > 800 && *f.force_box < 1000); // the study's 0.88 kN
    const double up = 1 + 1e-9, down = 1 - 1e-9;
    const auto force = [&](double x) {
        return levelOf("actuators", "voice-coil-like", R"(, "force_continuous": )" + q(x, "N"), "force_box");
    };
    QCOMPARE(force(*f.force_box * up), Level::Pass);
    QCOMPARE(force(*f.force_box * down), Level::Fail);
    QCOMPARE(levelOf("actuators", "x",
                     R"(, "force_continuous": )" + range(*f.force_box * 0.9, *f.force_box * 1.1, "N"),
                     "force_box"),
             Level::Possible);
    QCOMPARE(
        levelOf("actuators", "x", R"(, "force_continuous": )" + q(*f.force_ball * up, "N"), "force_ball"),
        Level::Pass);
    QCOMPARE(
        levelOf("actuators", "x", R"(, "force_continuous": )" + q(*f.force_ball * down, "N"), "force_ball"),
        Level::Fail);
    // Inductive: only the peak force covers it -> possible (short duty).
    QCOMPARE(levelOf("actuators", "inductive",
                     R"(, "force_continuous": )" + q(*f.force_box * down, "N") + R"(, "force_peak": )" +
                         q(*f.force_box * up, "N"),
                     "force_box"),
             Level::Possible);
    // Piezo stepper: half the stall force.
    QCOMPARE(levelOf("actuators", "piezoelectric_stepper",
                     R"(, "force_blocked": )" + q(2 * *f.force_box * up, "N"), "force_box"),
             Level::Pass);
    QCOMPARE(levelOf("actuators", "piezoelectric_stepper",
                     R"(, "force_blocked": )" + q(1.9 * *f.force_box, "N"), "force_box"),
             Level::Fail);
    const double s = 1.2 * f.stroke;
    QCOMPARE(levelOf("actuators", "x", R"(, "stroke": )" + q(s * up, "m"), "stroke"), Level::Pass);
    QCOMPARE(levelOf("actuators", "x", R"(, "stroke": )" + q(s * down, "m"), "stroke"), Level::Fail);
    QCOMPARE(levelOf("actuators", "x", "", "stroke"), Level::Unknown);
    const double eps = 1e-3 * f.stroke;
    QCOMPARE(levelOf("actuators", "x", R"(, "resolution": )" + q(eps * down, "m"), "resolution"),
             Level::Pass);
    QCOMPARE(levelOf("actuators", "x", R"(, "resolution": )" + q(eps * up, "m"), "resolution"), Level::Fail);
    QCOMPARE(levelOf("actuators", "x", R"(, "step_size": )" + q(eps * up, "m"), "resolution"), Level::Fail);
    QCOMPARE(levelOf("actuators", "x", R"(, "bandwidth": )" + q(500 * up, "Hz"), "bandwidth"), Level::Pass);
    QCOMPARE(levelOf("actuators", "x", R"(, "bandwidth": )" + q(500 * down, "Hz"), "bandwidth"), Level::Fail);
    QCOMPARE(levelOf("actuators", "x", R"(, "first_resonance": )" + q(1500 * up, "Hz"), "bandwidth"),
             Level::Pass);
    QCOMPARE(levelOf("actuators", "x", R"(, "first_resonance": )" + q(1500 * down, "Hz"), "bandwidth"),
             Level::Fail);
    QCOMPARE(levelOf("actuators", "x", R"(, "speed_max": )" + q(f.speed * up, "m/s"), "speed"), Level::Pass);
    QCOMPARE(levelOf("actuators", "x", R"(, "speed_max": )" + q(f.speed * down, "m/s"), "speed"),
             Level::Fail);
    // The piezo's force-stroke line: F/F_b + s/s0 ≤ 1.
    const double fb = 2 * *f.force_box, s0 = 2 * f.stroke; // exactly on the line
    QCOMPARE(levelOf("actuators", "piezoelectric",
                     R"(, "force_blocked": )" + q(fb * up, "N") + R"(, "stroke": )" + q(s0 * up, "m"),
                     "force_stroke_line"),
             Level::Pass);
    QCOMPARE(levelOf("actuators", "piezoelectric",
                     R"(, "force_blocked": )" + q(fb * down, "N") + R"(, "stroke": )" + q(s0 * down, "m"),
                     "force_stroke_line"),
             Level::Fail);
}

void TestCatalogue::jointBoundaries() {
    const Design d = tabletopDesign();
    const DesignFigures f = designFigures(d);
    // θ_req by brute force: the joint angles over a 5^6 grid of the travel box never exceed the corners'.
    double brute = 0;
    LegState legs;
    const auto& r = d.requirements;
    for (int n = 0; n < 15625; ++n) {
        Pose p = d.homePose();
        int m = n;
        for (int k = 0; k < 6; ++k, m /= 5)
            p[k] += (m % 5 - 2) / 4.0 * (k < 3 ? r.linear_travel_pp : r.angular_travel_pp);
        inverseKinematics(d, p, legs);
        brute = std::max({brute, legs.base_joint_angles.maxCoeff(), legs.platform_joint_angles.maxCoeff()});
    }
    QVERIFY(std::abs(brute - f.joint_angle) < 1e-12);
    const double need = 1.1 * f.joint_angle;
    QCOMPARE(levelOf("joints", "universal_joint", R"(, "angle_max": )" + q(need * (1 + 1e-9), "rad"),
                     "joint_angle"),
             Level::Pass);
    QCOMPARE(levelOf("joints", "universal_joint", R"(, "angle_max": )" + q(need * (1 - 1e-9), "rad"),
                     "joint_angle"),
             Level::Fail);
    // Series stiffness: the reported first mode is that of 1/k = 1/k_A + 2/k_ax.
    const Catalogue c =
        load("joints", {entryText("j", "flexure", R"(, "axial_stiffness": )" + q(2.6e7, "N/m"))});
    const Verdict v = judgeEntry(c.entries[0], d, f, c);
    const Reason* mode = reason(v, "first_mode");
    QVERIFY(mode && mode->worst);
    Design series = d;
    series.struts.stiffness = 1.0 / (1.0 / d.struts.stiffness + 2.0 / 2.6e7);
    QCOMPARE(*mode->worst, *lowestNaturalFrequency(series));
    QVERIFY(*mode->worst < *f.lowest_mode);
}

void TestCatalogue::jointAngleOverTheWorkspace() {
    // Asked for, θ_req is workspace/joint_angle.h's maximum over the reachable workspace, and the joint's
    // reason says which set it was taken over.
    const Design d = tabletopDesign();
    const DesignFigures corners = designFigures(d);
    QVERIFY(!corners.joint_angle_workspace);
    for (auto kind : {workspace::WorkspaceKind::Position, workspace::WorkspaceKind::Full}) {
        VerdictSettings s;
        s.joint_angle_workspace = kind;
        const DesignFigures f = designFigures(d, s);
        workspace::JointAngleOptions o;
        o.kind = kind;
        o.pose = d.homePose();
        const auto m = workspace::largestJointAngle(d, o);
        QVERIFY(m.ok());
        QCOMPARE(f.joint_angle, m.value->angle);
        QCOMPARE(f.joint_angle_tolerance, m.value->tolerance);
        QCOMPARE(f.joint_angle_workspace, std::optional(kind));
        QVERIFY(f.joint_angle > corners.joint_angle); // the workspace holds the travel box and more
        const Catalogue c =
            load("joints",
                 {entryText("j", "universal_joint", R"(, "angle_max": )" + q(1.1 * f.joint_angle, "rad"))});
        const Verdict v = judgeEntry(c.entries[0], d, f, c, s);
        const Reason* r = reason(v, "joint_angle");
        QVERIFY(r);
        QCOMPARE(r->requirement, 1.1 * f.joint_angle);
        const std::string set = "over the reachable " + std::string(enumName(kind)) + " workspace";
        QVERIFY2(r->note.find(set) != std::string::npos, r->note.c_str());
        QVERIFY2(r->note.find("converged to") != std::string::npos, r->note.c_str());
        // componentVerdicts takes the settings' set too.
        const auto all = componentVerdicts(d, c, s);
        QCOMPARE(reason(all[0], "joint_angle")->requirement, r->requirement);
    }
    const Catalogue c =
        load("joints", {entryText("j", "universal_joint", R"(, "angle_max": )" + q(1.0, "rad"))});
    const Verdict v = judgeEntry(c.entries[0], d, corners, c);
    QVERIFY(reason(v, "joint_angle")->note.find("over the travel box's 64 corners") != std::string::npos);
}

void TestCatalogue::sensorBoundaries() {
    const Design d = tabletopDesign();
    const DesignFigures f = designFigures(d);
    const double eps = 1e-3 * f.stroke;
    // Noise density over B = min(bandwidth, f_req) = 500 Hz: σ = ρ √500.
    const double rho = eps / std::sqrt(500.0);
    const std::string bw = R"(, "measures": "displacement", "bandwidth": )" + q(5000, "Hz");
    QCOMPARE(levelOf("sensors", "capacitive", bw + R"(, "noise_density": )" + q(rho * (1 - 1e-9), "m/√Hz"),
                     "resolution"),
             Level::Pass);
    QCOMPARE(levelOf("sensors", "capacitive", bw + R"(, "noise_density": )" + q(rho * (1 + 1e-9), "m/√Hz"),
                     "resolution"),
             Level::Fail);
    // The sensor's own bandwidth below f_req narrows B: 250 Hz halves σ².
    const std::string narrow = R"(, "measures": "displacement", "bandwidth": )" + q(250, "Hz");
    QCOMPARE(levelOf("sensors", "capacitive",
                     narrow + R"(, "noise_density": )" + q(eps / std::sqrt(250.0) * (1 - 1e-9), "m/√Hz"),
                     "resolution"),
             Level::Pass);
    QCOMPARE(levelOf("sensors", "capacitive", narrow, "bandwidth"), Level::Fail);
    QCOMPARE(levelOf("sensors", "capacitive",
                     R"(, "measures": "displacement", "range": )" + q(f.stroke * (1 - 1e-9), "m"), "range"),
             Level::Fail);
    // Accelerometer: range against ½ Δx_pp (2πf)² = 197.4 m/s² for the study.
    QVERIFY(std::abs(f.acceleration - 0.5 * 40e-6 * std::pow(2 * std::numbers::pi * 500, 2)) < 1e-9);
    QCOMPARE(levelOf("sensors", "accelerometer",
                     R"(, "measures": "acceleration", "range": )" + q(f.acceleration * (1 + 1e-9), "m/s²"),
                     "range"),
             Level::Pass);
    QCOMPARE(levelOf("sensors", "accelerometer", R"(, "measures": "acceleration", "range": )" + q(4, "gn"),
                     "range"),
             Level::Fail);
}

void TestCatalogue::designFiguresAreTheSizing() {
    const Design d = tabletopDesign();
    const DesignFigures f = designFigures(d);
    const SizingReport s = sizeActuators(d, d.homePose());
    QCOMPARE(*f.force_box, s.actuator_force_peak->force_box);
    QCOMPARE(*f.force_ball, s.actuator_force_peak->force_ball);
    QCOMPARE(f.stroke, s.leg_stroke);
    QCOMPARE(f.speed, s.leg_speed_peak);
    QCOMPARE(f.plate_radius, plateRadius(d.plates.platform, d.platform_joints));
}

void TestCatalogue::discMassAndInertia() {
    // docs/catalogue.md: aluminium 6061-T6, R = 0.15 m, t = 0.01 m.
    const dynamics::RigidBody disc = dynamics::discBody(0.15, 0.01, 2700);
    QVERIFY(std::abs(disc.mass - 1.9085) < 5e-5);
    QVERIFY(std::abs(disc.inertia(2, 2) - 0.021471) < 5e-7);
    QVERIFY(std::abs(disc.inertia(0, 0) - 0.010751) < 5e-7);
    QCOMPARE(disc.inertia(1, 1), disc.inertia(0, 0));
    QCOMPARE(disc.center_of_mass.z(), 0.005);
    // Two discs of half the thickness stacked are the disc: checks combine's parallel-axis theorem.
    dynamics::RigidBody lower = dynamics::discBody(0.15, 0.005, 2700);
    dynamics::RigidBody upper = lower;
    upper.center_of_mass.z() += 0.005;
    const dynamics::RigidBody both = dynamics::combine(lower, upper);
    QVERIFY(std::abs(both.mass - disc.mass) < 1e-14);
    QVERIFY((both.center_of_mass - disc.center_of_mass).norm() < 1e-15);
    QVERIFY((both.inertia - disc.inertia).norm() < 1e-15);
    // Off-axis: a point mass moved by d gains m(|d|² I − d dᵀ).
    dynamics::RigidBody point{1.0, Vector3(0.1, 0.2, 0.0), Matrix3::Zero()};
    dynamics::RigidBody origin{1.0, Vector3(-0.1, -0.2, 0.0), Matrix3::Zero()};
    const auto pair = dynamics::combine(point, origin);
    QVERIFY(std::abs(pair.inertia(0, 1) - (-2 * 0.1 * 0.2)) < 1e-15);
    QVERIFY(std::abs(pair.inertia(2, 2) - 2 * 0.05) < 1e-15);
}

void TestCatalogue::plateJoinsTheMovingBody() {
    Design d = tabletopDesign();
    dynamics::EquationOfMotion without, with;
    const auto x = dynamics::BodyPose::fromPose(d.homePose());
    dynamics::evaluateEquationOfMotion(d, x, Vector6::Zero(), without);
    // No density: the moving body is exactly the payload.
    const dynamics::RigidBody body = dynamics::movingBody(d);
    QCOMPARE(body.mass, d.payload.mass);
    QVERIFY(body.inertia == d.payload.inertia);
    QCOMPARE(without.mass_matrix(0, 0), d.payload.mass);
    d.plates.platform.density = 2700;
    dynamics::evaluateEquationOfMotion(d, x, Vector6::Zero(), with);
    const double R = plateRadius(d.plates.platform, d.platform_joints), t = d.plates.platform.thickness;
    const double plate = 2700 * std::numbers::pi * R * R * t;
    QVERIFY(std::abs(with.mass_matrix(0, 0) - (5.0 + plate)) < 1e-12);
    QVERIFY(std::abs(with.gravity(2) - (5.0 + plate) * 9.81) < 1e-9);
    QVERIFY(*lowestNaturalFrequency(d) < *lowestNaturalFrequency(tabletopDesign()));
}

void TestCatalogue::bendingFrequency() {
    // docs/catalogue.md's test value: aluminium 6061-T6 (E 68.9 GPa, ρ 2700, ν 0.33), R 0.15 m, t 10 mm.
    const auto f = [](PlateEdge edge) { return plateBendingFrequency(0.15, 0.01, 68.9e9, 2700, 0.33, edge); };
    QVERIFY(std::abs(f(PlateEdge::Free) - 576.3) < 0.05);
    QVERIFY(std::abs(f(PlateEdge::Clamped) - 1120.5) < 0.05);
    QVERIFY(std::abs(f(PlateEdge::SimplySupported) - 558.3) < 0.05);
    // Irvine's form f = λ²/(2π R²) √(D/(ρ t)), D = E t³/(12 (1 − ν²)), λ² = B √12 / 4.
    const double D = 68.9e9 * 1e-6 / (12 * (1 - 0.33 * 0.33));
    const double lambda2 = 6.09 * std::sqrt(12.0) / 4;
    const double irvine = lambda2 / (2 * std::numbers::pi * 0.15 * 0.15) * std::sqrt(D / (2700 * 0.01));
    QVERIFY(std::abs(f(PlateEdge::Free) - irvine) < 1e-9 * irvine);
    // f_1 ∝ t / R²: double the thickness, double the frequency; double the radius, a quarter.
    QVERIFY(std::abs(plateBendingFrequency(0.15, 0.02, 68.9e9, 2700, 0.33, PlateEdge::Free) -
                     2 * f(PlateEdge::Free)) < 1e-9);
    QVERIFY(std::abs(plateBendingFrequency(0.3, 0.01, 68.9e9, 2700, 0.33, PlateEdge::Free) -
                     f(PlateEdge::Free) / 4) < 1e-9);
}

void TestCatalogue::bendingBoundary() {
    Design d = tabletopDesign();
    const DesignFigures f = designFigures(d);
    // The E at which the free plate's f_1 is exactly k_f f_req (f ∝ √E).
    const double f_at_1 =
        plateBendingFrequency(f.plate_radius, f.plate_thickness, 1.0, 2700, 0.3, PlateEdge::Free);
    const double E = std::pow(3 * 500 / f_at_1, 2);
    auto material = [&](double e) {
        return R"(, "isotropic": true, "density": )" + q(2700, "kg/m³") + R"(, "poissons_ratio": )" +
               q(0.3, "1") + R"(, "youngs_modulus": )" + q(e, "Pa");
    };
    QCOMPARE(levelOf("materials", "steel", material(E * (1 + 1e-6)), "bending_frequency"), Level::Pass);
    QCOMPARE(levelOf("materials", "steel", material(E * (1 - 1e-6)), "bending_frequency"), Level::Fail);
    QCOMPARE(levelOf("materials", "carbon_fibre_composite", R"(, "isotropic": false)", "bending_frequency"),
             Level::NotApplicable);
}

void TestCatalogue::thermalErrorIsFirstOrderKinematics() {
    const Design d = tabletopDesign();
    const double alpha = 23.6e-6, dT = 1.0;
    const double first = thermalLegLengthError(d, d.homePose(), alpha, alpha, dT);
    // Finite oracle: scale both plates' joints by (1 + α ΔT) and take the leg-length change.
    Design hot = d;
    hot.kind = GeometryKind::General;
    hot.base_joints *= 1 + alpha * dT;
    hot.platform_joints *= 1 + alpha * dT;
    const Vector6 change = legLengths(hot, hot.homePose()) - legLengths(d, d.homePose());
    QVERIFY2(std::abs(change.cwiseAbs().maxCoeff() - first) < 1e-4 * first,
             qPrintable(QString("%1 vs %2").arg(change.cwiseAbs().maxCoeff()).arg(first)));
    QVERIFY(first > 0 && first < alpha * 0.3 * dT); // below the base joints' own motion α r_b ΔT
}

namespace {

//! The pose of `design` with its plates' joints scaled by (1 + α_p ΔT), (1 + α_b ΔT) and the legs at
//! (1 + α_ℓ ΔT) times their lengths at `pose`: the forward kinematics from `pose` [m, rad].
Pose expandedPose(const Design& design, const Pose& pose, double ap, double ab, double al, double dT) {
    Design hot = design;
    hot.kind = GeometryKind::General;
    hot.base_joints *= 1 + ab * dT;
    hot.platform_joints *= 1 + ap * dT;
    ForwardOptions o;
    o.check_length_limits = false;
    o.length_tolerance = 1e-15;
    const Vector6 lengths = legLengths(design, pose) * (1 + al * dT);
    ForwardScratch scratch;
    const ForwardResult r = forwardKinematics(hot, lengths, pose, scratch, o);
    if (!(r.residual < 1e-14))
        qFatal("forward kinematics: residual %g", r.residual);
    return r.pose;
}

//! [δt; δφ] from `from` to `to` (δφ the rotation vector of R_to R_fromᵀ, to second order) [m, rad].
Vector6 poseChange(const Pose& from, const Pose& to) {
    const Matrix3 q = to.rotation() * from.rotation().transpose();
    Vector6 d;
    for (int k = 0; k < 3; ++k)
        d[k] = to[k] - from[k];
    d[3] = 0.5 * (q(2, 1) - q(1, 2));
    d[4] = 0.5 * (q(0, 2) - q(2, 0));
    d[5] = 0.5 * (q(1, 0) - q(0, 1));
    return d;
}

} // namespace

void TestCatalogue::thermalPoseErrorAgainstForwardKinematics() {
    // δx = J⁻¹ (α_ℓ ΔT ℓ − δℓ) against the forward kinematics of the expanded geometry (a central difference
    // in ΔT, whose error is third order), on the shipped design at home and a random general design at a
    // random rotated off-centre pose; and one α everywhere scales the platform about B's origin.
    std::mt19937_64 rng(1312);
    const Design general = test::randomGeneralDesign(rng);
    const std::pair<Design, Pose> cases[] = {{tabletopDesign(), tabletopDesign().homePose()},
                                             {general, test::randomPose(rng, general)}};
    for (const auto& [d, pose] : cases) {
        const double ap = 23.6e-6, ab = 1.2e-6, al = 11e-6, dT = 1.0;
        const auto e = thermalPoseError(d, pose, ap, ab, al, dT);
        QVERIFY(e);
        QCOMPARE(e->leg_errors, thermalLegLengthErrors(d, pose, ap, ab, dT));
        QCOMPARE(e->leg_errors.cwiseAbs().maxCoeff(), thermalLegLengthError(d, pose, ap, ab, dT));
        const Vector6 fd = 0.5 * (poseChange(pose, expandedPose(d, pose, ap, ab, al, dT)) -
                                  poseChange(pose, expandedPose(d, pose, ap, ab, al, -dT)));
        qInfo("thermal pose error: |δt| %.6g m, |δφ| %.6g rad, |fd − δx| / |δx| = %.3g", e->translation,
              e->rotation, (fd - e->delta).norm() / e->delta.norm());
        QVERIFY2((fd - e->delta).norm() < 1e-6 * e->delta.norm(),
                 qPrintable(
                     QString("|fd − δx| = %1, |δx| = %2").arg((fd - e->delta).norm()).arg(e->delta.norm())));
        QCOMPARE(e->translation, e->delta.head<3>().norm());
        QCOMPARE(e->rotation, e->delta.tail<3>().norm());
        QVERIFY(e->translation > 0.0 && e->rotation >= 0.0);
        // Uniform expansion: δt = α ΔT t, δφ = 0.
        const auto u = thermalPoseError(d, pose, ap, ap, ap, dT);
        QVERIFY(u);
        for (int k = 0; k < 3; ++k)
            QVERIFY2(std::abs(u->delta[k] - ap * dT * pose[k]) < 1e-12 * ap * dT,
                     qPrintable(QString::number(u->delta[k] - ap * dT * pose[k])));
        QVERIFY(u->rotation < 1e-15);
    }
    // The material's thermal reason shows the pose error at home.
    const Design d = tabletopDesign();
    const Catalogue c = load(
        "materials", {entryText("al", "aluminium", R"(, "isotropic": true, "cte": )" + q(23.6e-6, "1/K"))});
    QCOMPARE(c.entries.size(), size_t(1));
    const Verdict v = judgeEntry(c.entries[0], d, designFigures(d), c);
    const Reason* r = reason(v, "thermal_expansion");
    QVERIFY(r);
    const auto held = *thermalPoseError(d, d.homePose(), 23.6e-6, 23.6e-6, 0.0, 1.0);
    QVERIFY(held.rotation < 1e-18); // by symmetry; shown as 0
    const std::string expected = "δt " + formatFigure(held.translation, "m") + ", δφ " +
                                 formatFigure(0.0, "rad") + " with the legs held at their lengths";
    QVERIFY2(r->note.find("pose error at home") != std::string::npos, r->note.c_str());
    QVERIFY2(r->note.find(expected) != std::string::npos, r->note.c_str());
    QVERIFY2(formatReason(*r).find(expected) != std::string::npos, formatReason(*r).c_str());
}

void TestCatalogue::shippedVerdictsAreFinite() {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    const auto verdicts = componentVerdicts(tabletopDesign(), c);
    QCOMPARE(verdicts.size(), c.entries.size());
    for (const Verdict& v : verdicts) {
        QVERIFY(!v.reasons.empty());
        for (const Reason& r : v.reasons) {
            const std::string text = formatReason(r);
            static const std::regex non_finite(R"(\b(nan|inf|-nan|-inf)\b)");
            QVERIFY2(!std::regex_search(text, non_finite), text.c_str());
            if (r.worst)
                QVERIFY2(std::isfinite(*r.worst) && std::isfinite(r.requirement) && !r.unit.empty(),
                         text.c_str());
        }
    }
    // A laminate: no isotropic-plate check applies, so the entry is not_applicable, not pass.
    for (const Verdict& v : verdicts)
        if (v.entry->id == "cfrp-unidirectional")
            QCOMPARE(v.level, Level::NotApplicable);
    // The study's 500 Hz rules out the DC–100 Hz accelerometer (docs/catalogue.md).
    for (const Verdict& v : verdicts)
        if (v.entry->id == "geosig-ac73")
            QCOMPARE(reason(v, "bandwidth")->level, Level::Fail);
}

void TestCatalogue::choosingWritesTheDesign() {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    const Design d = tabletopDesign();
    const auto chosen = applyChoice(d, *c.find(Kind::Actuators, "piezodrive-sa050510"), c);
    QVERIFY(chosen.ok());
    QCOMPARE(chosen.value->design.struts.stiffness, 108e6);
    QCOMPARE(chosen.value->design.struts.force_max, 900.0);
    QCOMPARE(chosen.value->design.struts.damping, d.struts.damping);
    QCOMPARE(chosen.value->design.components.at("actuators").id, std::string("piezodrive-sa050510"));
    // Then a flexure with axial stiffness: the struts become the series spring.
    const auto joint = applyChoice(chosen.value->design, *c.find(Kind::Joints, "cflex-i40ama5"), c);
    QVERIFY(joint.ok());
    QVERIFY(std::abs(joint.value->design.struts.stiffness - 1 / (1 / 108e6 + 2 / 29.2e6)) < 1e-3);
    // A material: the density, so the plate joins the dynamics.
    const auto plate = applyChoice(d, *c.find(Kind::Materials, "aluminium-6061-t6"), c);
    QVERIFY(plate.ok());
    QCOMPARE(*plate.value->design.plates.platform.density, 2700.0);
    // A length sensor: resolution and noise.
    const auto sensor = applyChoice(d, *c.find(Kind::Sensors, "queensgate-nxc-long"), c);
    QVERIFY(sensor.ok());
    QVERIFY(std::abs(*sensor.value->design.sensors.leg_length.noise_rms - 75e-12 * std::sqrt(500.0)) < 1e-20);
    // A joint angle outside the parameter row's range is a problem naming the row and the entry.
    const Catalogue wide =
        load("joints", {entryText("wide", "ball_joint", R"(, "angle_max": )" + q(200, "deg"))});
    const auto refused = applyChoice(d, wide.entries[0], wide);
    QVERIFY(!refused.ok());
    QVERIFY(formatProblem(refused.problems[0]).find("limits.joint_angle_max") != std::string::npos);
}

void TestCatalogue::componentsRoundTrip() {
    Catalogue c;
    addCatalogueFolder(c, kShipped, "shipped", true);
    DesignFile file;
    file.design = applyChoice(tabletopDesign(), *c.find(Kind::Materials, "invar-36"), c).value->design;
    file.design = applyChoice(file.design, *c.find(Kind::Actuators, "piezo-stack-150v"), c).value->design;
    const auto read = parseDesign(serializeDesign(file), "t.stewart.json");
    QVERIFY(read.ok());
    QCOMPARE(read.value->design.components.size(), size_t{2});
    QCOMPARE(read.value->design.components.at("materials").id, std::string("invar-36"));
    QCOMPARE(read.value->design.components.at("actuators").catalogue, std::string("shipped"));
    QCOMPARE(*read.value->design.plates.platform.density, 8110.0);
    QVERIFY(unknownKeyWarnings(*read.value, "t").empty());
    // A typo inside components is warned about, with the nearest key.
    auto doc = designToJson(file);
    doc["components"]["actuators"]["idd"] = "x";
    DesignFile typo{file.design, doc};
    const Problems warnings = unknownKeyWarnings(typo, "t");
    QCOMPARE(warnings.size(), size_t{1});
    QCOMPARE(warnings[0].path, std::string("components.actuators.idd"));
    // A bad record is a problem naming its path.
    doc["components"]["joints"] = 3;
    const auto bad = parseDesign(doc.dump(), "t");
    QVERIFY(!bad.ok());
    QCOMPARE(bad.problems[0].path, std::string("components.joints.id"));
}

QTEST_APPLESS_MAIN(TestCatalogue)
#include "test_catalogue.moc"
