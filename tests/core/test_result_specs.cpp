//! The unit table (support/units.h) and the result tables beside their enums: kMapMetricSpecs
//! (workspace/cell.h), kSizingFigures (statics/sizing.h), kSimulationFigures (control/simulation.h),
//! kRequirementChecks (report/requirement_checks.h). Each has exactly one row per enum value, in enum order,
//! named as the enum's names; docs/results.md lists every row exactly as the tables say.
#include "stewart/control/simulation.h"
#include "stewart/report/requirement_checks.h"
#include "stewart/statics/sizing.h"
#include "stewart/support/units.h"
#include "stewart/workspace/cell.h"

#include <QtTest>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>
#include <vector>

using namespace stewart;

class TestResultSpecs : public QObject {
    Q_OBJECT
private slots:
    void unitTableHasOneRowPerDimension();
    void siIsScaleOneAndEngineeringRoundTrips();
    void formatterPrintsTheShownUnit();
    void zeroToRoundingPrintsAsZero();
    void dimensionOfSiUnit();
    void metricSpecsMatchTheEnum();
    void sizingFiguresMatchTheEnum();
    void simulationFiguresMatchTheEnum();
    void requirementChecksMatchTheEnum();
    void reasonLimitsNameParameters();
    void docsListTheTables();
};

namespace {

//! Every row of `table` is at the index of its enum value, and its name is the enum's name; names unique.
template <class Table, class Enum, class Member, class Name>
void checkTable(const Table& table, std::span<const EnumName<Enum>> names, Member member, Name name) {
    QCOMPARE(table.size(), names.size());
    std::set<std::string_view> seen;
    for (size_t k = 0; k < table.size(); ++k) {
        QCOMPARE(static_cast<size_t>(table[k].*member), k);
        QCOMPARE(table[k].*member, names[k].value);
        QCOMPARE(std::string(table[k].*name), std::string(names[k].name));
        QVERIFY2(seen.insert(table[k].*name).second, std::string(table[k].*name).c_str());
    }
}

std::string unitOrDash(std::string_view unit) {
    return unit.empty() ? "—" : std::string(unit);
}

//! A table cell: `|` escaped as Markdown needs it.
std::string cell(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '|')
            out += '\\';
        out += c;
    }
    return out;
}

std::string number(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

//! The rows docs/results.md must have, one per row of every table.
std::vector<std::string> expectedDocRows() {
    std::vector<std::string> rows;
    for (const UnitSpec& u : kUnitSpecs)
        rows.push_back("| `" + std::string(enumName(u.dimension)) + "` | " + unitOrDash(u.si_unit) + " | " +
                       unitOrDash(u.engineering_unit) + " | " + number(u.scale) + " | " +
                       std::to_string(u.significant) + " | " + std::to_string(u.decimals) + " |");
    for (const workspace::MapMetricSpec& m : workspace::kMapMetricSpecs)
        rows.push_back("| `" + std::string(m.name) + "` | " + cell(m.label) + " | " + cell(m.symbol) + " | " +
                       unitOrDash(unitSpec(m.dimension).si_unit) + " | " +
                       unitOrDash(unitSpec(m.dimension).engineering_unit) + " | " +
                       std::string(enumName(m.sense)) + " |");
    for (const SizingFigureSpec& f : kSizingFigures)
        rows.push_back("| `" + std::string(f.name) + "` | " + cell(f.label) + " | " + cell(f.phrase) + " | " +
                       unitOrDash(unitSpec(f.dimension).si_unit) + " | " +
                       unitOrDash(unitSpec(f.dimension).engineering_unit) + " |");
    for (const control::SimulationFigureSpec& f : control::kSimulationFigures) {
        std::string shown = unitOrDash(unitSpec(f.dimension).engineering_unit);
        std::string si = unitOrDash(unitSpec(f.dimension).si_unit);
        if (f.per_axis) {
            const Dimension angular = control::axisDimension(f.dimension, 3);
            shown += " or " + unitOrDash(unitSpec(angular).engineering_unit);
            si += " or " + unitOrDash(unitSpec(angular).si_unit);
        }
        rows.push_back("| `" + std::string(f.name) + "` | " + cell(f.phrase) + " | " + si + " | " + shown +
                       " | " + std::string(enumName(f.sense)) + " |");
    }
    for (const report::RequirementCheckSpec& c : report::kRequirementChecks)
        rows.push_back("| `" + std::string(c.name) + "` | " + cell(c.label) + " | " +
                       unitOrDash(unitSpec(c.dimension).si_unit) + " | " +
                       unitOrDash(unitSpec(c.dimension).engineering_unit) + " |");
    return rows;
}

} // namespace

void TestResultSpecs::unitTableHasOneRowPerDimension() {
    QCOMPARE(kUnitSpecs.size(), kDimensions.size());
    for (size_t k = 0; k < kUnitSpecs.size(); ++k) {
        QCOMPARE(kUnitSpecs[k].dimension, kDimensions[k]);
        QCOMPARE(&unitSpec(kDimensions[k]), &kUnitSpecs[k]);
    }
}

void TestResultSpecs::siIsScaleOneAndEngineeringRoundTrips() {
    for (const UnitSpec& u : kUnitSpecs) {
        const ShownUnit si = shownUnit(u.dimension, UnitSystem::SI);
        QCOMPARE(si.scale, 1.0);
        QCOMPARE(std::string(si.symbol), std::string(u.si_unit));
        const ShownUnit eng = shownUnit(u.dimension, UnitSystem::Engineering);
        QCOMPARE(std::string(eng.symbol), std::string(u.engineering_unit));
        QVERIFY(eng.scale > 0.0 && std::isfinite(eng.scale));
        QVERIFY(u.significant > 0 && u.decimals >= 0);
        // A unit without a symbol is the SI value itself, unless it is a fraction shown in %.
        QVERIFY(!u.engineering_unit.empty() || eng.scale == 1.0);
        for (double v : {0.3622, -1.7e-5, 123456.0}) {
            const double shown = v * eng.scale;
            QVERIFY(std::abs(shown / eng.scale - v) <= 1e-15 * std::abs(v));
        }
        // Under SI a value is printed as it is stored.
        QCOMPARE(formatValue(0.25, u.dimension, UnitSystem::SI), std::string("0.25"));
        // SI decimals keep the resolution: never fewer than the engineering ones.
        QVERIFY(shownDecimals(u.dimension, UnitSystem::SI, 3) >= 3);
        QCOMPARE(shownDecimals(u.dimension, UnitSystem::Engineering, 3), 3);
    }
}

void TestResultSpecs::formatterPrintsTheShownUnit() {
    QCOMPARE(formatQuantity(0.362161, Dimension::Length, UnitSystem::Engineering), std::string("362.161 mm"));
    QCOMPARE(formatQuantity(0.362161, Dimension::Length, UnitSystem::SI), std::string("0.362161 m"));
    QCOMPARE(formatQuantity(0.02, Dimension::Angle, UnitSystem::Engineering), std::string("1.14592 deg"));
    QCOMPARE(formatQuantity(0.000824357, Dimension::SmallLength, UnitSystem::Engineering),
             std::string("824.357 µm"));
    QCOMPARE(formatQuantity(0.000824357, Dimension::SmallLength, UnitSystem::SI),
             std::string("0.000824357 m"));
    QCOMPARE(formatQuantity(986.96044, Dimension::Force, UnitSystem::Engineering, 4), std::string("987 N"));
    QCOMPARE(formatQuantity(0.05, Dimension::Fraction, UnitSystem::Engineering), std::string("5 %"));
    QCOMPARE(formatQuantity(0.5, Dimension::Dimensionless, UnitSystem::Engineering), std::string("0.5"));
    QCOMPARE(formatQuantity(std::nullopt, Dimension::Length, UnitSystem::Engineering), std::string("n/a"));
    QCOMPARE(formatQuantity(std::nan(""), Dimension::Length, UnitSystem::SI), std::string("n/a"));
    QCOMPARE(formatQuantity(INFINITY, Dimension::Force, UnitSystem::SI), std::string("n/a"));
}

// A value that is zero to rounding at the printed precision prints as 0 (fk printed "8.337284e-15 mm" for the
// x of the home pose), in both unit systems; a small value that is a figure still prints; a ratio is never
// snapped (|det J'| at a singular pose is a figure).
void TestResultSpecs::zeroToRoundingPrintsAsZero() {
    for (const UnitSystem system : {UnitSystem::Engineering, UnitSystem::SI}) {
        const std::string m = system == UnitSystem::SI ? " m" : " mm";
        const std::string rad = system == UnitSystem::SI ? " rad" : " deg";
        QCOMPARE(formatQuantity(8.337284e-18, Dimension::Length, system, 7), "0" + m);
        QCOMPARE(formatQuantity(-2.3e-17, Dimension::Length, system), "0" + m);
        QCOMPARE(formatQuantity(-0.0, Dimension::Length, system), "0" + m);
        QCOMPARE(formatQuantity(1.5e-16, Dimension::Angle, system, 7), "0" + rad);
        QCOMPARE(formatValue(5.55e-17, Dimension::TinyLength, system, 3), std::string("0"));
        // Figures, however small, are not noise: 1 nm as a length, 1 µrad, a 0.316 pm residual.
        QCOMPARE(formatQuantity(1e-9, Dimension::Length, system),
                 system == UnitSystem::SI ? std::string("1e-09 m") : std::string("1e-06 mm"));
        QVERIFY(formatQuantity(1e-6, Dimension::Angle, system) != "0" + rad);
        QVERIFY(formatValue(3.16e-13, Dimension::TinyLength, system, 3) != "0");
        QCOMPARE(formatQuantity(1.1e-15, Dimension::Dimensionless, system), std::string("1.1e-15"));
        QCOMPARE(formatQuantity(-0.0, Dimension::Dimensionless, system), std::string("0"));
    }
    // The threshold: half a unit in the GUI's last decimal, `significant` digits further down, in SI.
    QCOMPARE(zeroBelow(Dimension::Length, 7), 0.5e-10 * 1e-3);
    QCOMPARE(zeroBelow(Dimension::Fraction), 0.0);
    QCOMPARE(zeroBelow(Dimension::Dimensionless), 0.0);
}

void TestResultSpecs::dimensionOfSiUnit() {
    QCOMPARE(stewart::dimensionOfSiUnit("m"), std::optional(Dimension::Length));
    QCOMPARE(stewart::dimensionOfSiUnit("rad"), std::optional(Dimension::Angle));
    QCOMPARE(stewart::dimensionOfSiUnit("m/s"), std::optional(Dimension::Velocity));
    QCOMPARE(stewart::dimensionOfSiUnit("m^3"), std::optional(Dimension::Volume));
    QCOMPARE(stewart::dimensionOfSiUnit("m³"), std::optional(Dimension::Volume));
    QCOMPARE(stewart::dimensionOfSiUnit(""), std::optional<Dimension>());
    QCOMPARE(stewart::dimensionOfSiUnit("rad^3"), std::optional<Dimension>());
    // The first row of a shared SI unit is the dimension's usual one (mm, not µm or nm).
    for (const UnitSpec& u : kUnitSpecs)
        if (!u.si_unit.empty())
            QCOMPARE(unitSpec(*stewart::dimensionOfSiUnit(u.si_unit)).si_unit, u.si_unit);
}

void TestResultSpecs::metricSpecsMatchTheEnum() {
    using workspace::MapMetricSpec;
    checkTable(workspace::kMapMetricSpecs, enumNames(workspace::MapMetric{}), &MapMetricSpec::metric,
               &MapMetricSpec::name);
    for (const MapMetricSpec& m : workspace::kMapMetricSpecs) {
        QVERIFY(!m.label.empty() && !m.symbol.empty() && !m.description.empty());
        QCOMPARE(workspace::metricUnit(m.metric), unitSpec(m.dimension).si_unit);
    }
    // The units --json has always written.
    QCOMPARE(std::string(workspace::metricUnit(workspace::MapMetric::ActuatorForceBox)), std::string("N"));
    QCOMPARE(std::string(workspace::metricUnit(workspace::MapMetric::LegClearance)), std::string("m"));
    QCOMPARE(std::string(workspace::metricUnit(workspace::MapMetric::StrokeUsed)), std::string(""));
}

void TestResultSpecs::sizingFiguresMatchTheEnum() {
    checkTable(kSizingFigures, enumNames(SizingFigure{}), &SizingFigureSpec::figure, &SizingFigureSpec::name);
    // Each figure's value is the report's member: a report whose members are distinct finds each one.
    SizingReport r;
    r.requirement.net_force_peak = 1;
    r.requirement.net_torque_peak = 2;
    r.requirement.torque_to_force_ratio = 3;
    r.actuator_force_peak = ActuatorForcePeak{4, 5, 6, 7, 8, 9};
    r.platform_radius_for_torque = 10;
    r.leg_stroke = 11;
    r.leg_speed_peak = 12;
    for (const SizingFigureSpec& f : kSizingFigures) {
        QVERIFY(!f.label.empty() && !f.phrase.empty() && !f.group.empty() && !f.description.empty());
        QCOMPARE(sizingFigureValue(f.figure, r),
                 std::optional(static_cast<double>(static_cast<int>(f.figure) + 1)));
    }
    r.actuator_force_peak.reset();
    QCOMPARE(sizingFigureValue(SizingFigure::CombinedBox, r), std::optional<double>());
}

void TestResultSpecs::simulationFiguresMatchTheEnum() {
    using control::SimulationFigureSpec;
    checkTable(control::kSimulationFigures, enumNames(control::SimulationFigure{}),
               &SimulationFigureSpec::figure, &SimulationFigureSpec::name);
    QCOMPARE(control::axisDimension(Dimension::SmallLength, 2), Dimension::SmallLength);
    QCOMPARE(control::axisDimension(Dimension::SmallLength, 3), Dimension::SmallAngle);
    QCOMPARE(control::axisDimension(Dimension::Length, 5), Dimension::Angle);
}

void TestResultSpecs::requirementChecksMatchTheEnum() {
    using report::RequirementCheckSpec;
    checkTable(report::kRequirementChecks, enumNames(report::RequirementCheck{}),
               &RequirementCheckSpec::check, &RequirementCheckSpec::name);
    for (const RequirementCheckSpec& c : report::kRequirementChecks)
        QVERIFY(!c.label.empty() && !c.description.empty());
}

void TestResultSpecs::reasonLimitsNameParameters() {
    QCOMPARE(std::string(limitName(*workspace::reasonLimit(workspace::kLegTooShort))),
             std::string("leg_length_min"));
    QCOMPARE(std::string(limitName(*workspace::reasonLimit(workspace::kLegTooLong))),
             std::string("leg_length_max"));
    QCOMPARE(std::string(limitName(*workspace::reasonLimit(workspace::kJointAngle))),
             std::string("joint_angle_max"));
    QCOMPARE(std::string(limitName(*workspace::reasonLimit(workspace::kLegInterference))),
             std::string("leg_diameter"));
    QVERIFY(!workspace::reasonLimit(workspace::kSingular));
    QVERIFY(!workspace::reasonLimit(workspace::kInvalidDesign));
}

void TestResultSpecs::docsListTheTables() {
    // docs/results.md lists every row of every table exactly as the tables say, and no row they do not
    // have. On a mismatch the expected rows are printed, ready to paste.
    std::ifstream in(std::string(STEWART_SOURCE_DIR) + "/docs/results.md");
    QVERIFY(in.good());
    std::vector<std::string> doc_rows;
    for (std::string line; std::getline(in, line);)
        if (line.starts_with("| `"))
            doc_rows.push_back(line);
    const std::vector<std::string> expected = expectedDocRows();
    std::string text;
    for (const std::string& row : expected)
        text += row + "\n";
    if (doc_rows != expected)
        qWarning("docs/results.md must list the tables as:\n%s", text.c_str());
    QCOMPARE(doc_rows.size(), expected.size());
    QVERIFY(doc_rows == expected);
}

QTEST_APPLESS_MAIN(TestResultSpecs)
#include "test_result_specs.moc"
