//! Design files (design_io.h): round trips, unknown keys kept, every problem of bad input reported with its
//! position or JSON path, and atomic writes that never damage the file being replaced.
//! Test files: tests/data/designs/ (valid) and tests/data/designs/bad/ (one problem class each).

#include "stewart/io/design_file.h"
#include "stewart/io/unknown_keys.h"
#include "stewart/io/workspace_json.h"
#include "stewart/model/parameters.h"
#include "stewart/test/random_designs.h"

#include <Eigen/Geometry>
#include <QtTest/QtTest>

#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace stewart;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

fs::path dataDir() {
    return fs::path(STEWART_SOURCE_DIR) / "tests" / "data" / "designs";
}

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

QString describe(const Problems& problems) {
    QStringList lines;
    for (const Problem& p : problems)
        lines << QString::fromStdString(formatProblem(p));
    return lines.join("\n");
}

const Problem* problemAt(const Problems& problems, const std::string& path) {
    for (const Problem& p : problems)
        if (p.path == path)
            return &p;
    return nullptr;
}

//! Every parameter, the joints, the inertia, the name and the kind are identical (bitwise).
bool sameDesign(const Design& a, const Design& b) {
    for (const ParameterSpec& spec : designParameters())
        if (!(spec.symmetric_only && a.kind == GeometryKind::General) && spec.get(a) != spec.get(b))
            return false;
    return a.name == b.name && a.kind == b.kind && a.base_joints == b.base_joints &&
           a.platform_joints == b.platform_joints && a.payload.inertia == b.payload.inertia;
}

//! 1-based line and column of the first occurrence of `token` in `text`.
std::pair<int, int> positionOf(const std::string& text, const std::string& token) {
    const size_t at = text.find(token);
    int line = 1, column = 1;
    for (size_t i = 0; i < at; ++i)
        text[i] == '\n' ? (++line, column = 1) : ++column;
    return {line, column};
}

//! A random general design (random_designs.h) with a name, an inertia and limits of its own.
Design randomDesignFile(std::mt19937_64& rng) {
    Design d = test::randomGeneralDesign(rng);
    d.name = "random general ✓ µ"; // UTF-8 survives
    // Principal moments that a body can have (I_3 >= max(I_1, I_2) and I_3 < I_1 + I_2), about random axes in
    // half the designs (a full matrix in the file), about P's axes in the others (the file's 3-vector).
    const double a = test::uniform(rng, 0.01, 0.31), b = test::uniform(rng, 0.01, 0.31);
    const Vector3 moments(a, b, test::uniform(rng, std::max(a, b), 0.99 * (a + b)));
    d.payload.inertia = moments.asDiagonal();
    if (test::uniform(rng, 0.0, 1.0) < 0.5) {
        const Matrix3 q =
            Eigen::Quaterniond(Eigen::Vector4d::NullaryExpr([&] { return test::uniform(rng, -1, 1); }))
                .normalized()
                .toRotationMatrix();
        d.payload.inertia = q * moments.asDiagonal() * q.transpose();
        d.payload.inertia.triangularView<Eigen::StrictlyLower>() =
            d.payload.inertia.transpose().triangularView<Eigen::StrictlyLower>();
    }
    d.limits.leg_length_min = test::uniform(rng, 0.0, 0.3);
    d.limits.leg_length_max = test::uniform(rng, 1.0, 1.3);
    return d;
}

} // namespace

class TestDesignIo : public QObject {
    Q_OBJECT

private slots:
    void init();
    void readsValidFiles();
    void roundTripIsIdentical();
    void unknownKeysSurviveRoundTrip();
    void unknownKeysAreWarnedAbout();
    void missingOptionalKeysTakeDefaults();
    void shippedTabletopFileIsTheTabletopDesign();
    void badInputIsReported_data();
    void badInputIsReported();
    void severalProblemsAreAllListed();
    void unreadableFiles();
    void filesBeyondTheSizeLimitAreRefusedUnread();
    void nestingBeyondTheLimitIsRefused();
    void overwriteFalseRefusesExistingFile();
    void writeIntoDirectoryPathFails();
    void failedWriteLeavesOldFileIntact();
    void readOnlyDirectoryLeavesOldFileIntact();
    void streamingWriteIsTheTextAndStopsOnFailure();
    void writeKeepsPermissionsAndLeavesNoTemporaryFiles();
    void invalidDesignIsNotWritten();
    void inertiaIsADiagonalOrAFullMatrix();
    void mapWritersReadBackExactly();
    void mapWritersStream();

private:
    std::unique_ptr<QTemporaryDir> dir_;
    fs::path tmp(const std::string& name) const { return fs::path(dir_->path().toStdString()) / name; }
};

void TestDesignIo::init() {
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
}

void TestDesignIo::unknownKeysAreWarnedAbout() {
    // The test file's extensions: x_ keys are deliberate (no warning), "actuator" is a section this version
    // does not know (one warning, not one per nested key).
    const auto extras = readDesignFile(dataDir() / "symmetric-extras.stewart.json");
    QVERIFY(extras.ok());
    const Problems warnings = unknownKeyWarnings(*extras.value, "extras");
    QCOMPARE(warnings.size(), std::size_t{1});
    QCOMPARE(warnings[0].path, std::string("actuator"));
    QCOMPARE(warnings[0].file, std::string("extras"));
    // Every key the writer writes is known: a written design draws no warning.
    std::mt19937_64 rng(9);
    for (int k = 0; k < 5; ++k) {
        DesignFile file;
        file.design =
            k % 2 == 0 ? stewart::test::randomSymmetricDesign(rng) : stewart::test::randomGeneralDesign(rng);
        const auto reread = parseDesign(serializeDesign(file), "written");
        QVERIFY(reread.ok());
        QVERIFY(unknownKeyWarnings(*reread.value, "written").empty());
    }
    // Typos: the nearest known key is named.
    const struct {
        const char* section;
        const char* key;
        const char* nearest;
    } typos[] = {{"payload", "mas", "payload.mass"},
                 {"geometry", "base_raduis", "geometry.base_radius"},
                 {"limits", "leg_length_mx", "limits.leg_length_max"}};
    for (const auto& t : typos) {
        DesignFile file;
        file.design = tabletopDesign();
        Json doc = designToJson(file);
        doc[t.section][t.key] = 1.0;
        const auto r = parseDesign(doc.dump(), "typo");
        QVERIFY(r.ok());
        const Problems w = unknownKeyWarnings(*r.value, "typo");
        QCOMPARE(w.size(), std::size_t{1});
        QCOMPARE(w[0].path, std::string(t.section) + "." + t.key);
        QVERIFY2(w[0].message.find(std::string("did you mean \"") + t.nearest + "\"") != std::string::npos,
                 w[0].message.c_str());
    }
    // Far from every known key: no suggestion.
    DesignFile file;
    Json doc = designToJson(file);
    doc["completely_unrelated_section"] = 1;
    const Problems w = unknownKeyWarnings(*parseDesign(doc.dump(), "far").value, "far");
    QCOMPARE(w.size(), std::size_t{1});
    QVERIFY(w[0].message.find("did you mean") == std::string::npos);
}

void TestDesignIo::readsValidFiles() {
    const auto r = readDesignFile(dataDir() / "symmetric-extras.stewart.json");
    QVERIFY2(r.ok(), qPrintable(describe(r.problems)));
    const Design& d = r.value->design;
    QCOMPARE(d.kind, GeometryKind::Symmetric);
    QCOMPARE(d.name, std::string("Symmetric test design with keys from the future"));
    QCOMPARE(d.symmetric.base_radius, 0.31);
    QCOMPARE(d.symmetric.platform_radius, 0.16);
    QCOMPARE(d.symmetric.base_half_angle, 0.02);
    QCOMPARE(d.symmetric.platform_half_angle, 0.04);
    QCOMPARE(d.home_height, 0.27);
    QCOMPARE(d.weighting_length, 0.14);
    QCOMPARE(d.limits.leg_length_min, 0.3);
    QCOMPARE(d.limits.leg_length_max, 0.42);
    QCOMPARE(d.limits.joint_angle_max, 0.8);
    QCOMPARE(d.payload.mass, 4.5);
    QVERIFY(d.payload.inertia == Matrix3(Vector3(0.011, 0.012, 0.013).asDiagonal()));
    QCOMPARE(d.requirements.linear_travel_pp, 5e-5);
    QCOMPARE(d.requirements.angular_travel_pp, 2e-3);
    QCOMPARE(d.requirements.bandwidth, 400.0);
    const auto [b, a] = symmetricJoints(d.symmetric); // derived joints filled in
    QVERIFY(d.base_joints == b && d.platform_joints == a);

    const auto g = readDesignFile(dataDir() / "general.stewart.json");
    QVERIFY2(g.ok(), qPrintable(describe(g.problems)));
    QCOMPARE(g.value->design.kind, GeometryKind::General);
    QVERIFY(g.value->design.base_joints.col(3) == Vector3(-0.29, 0.03, 0.03));
    QVERIFY(g.value->design.platform_joints.col(4) == Vector3(-0.03, -0.15, -0.02));
    QCOMPARE(g.value->design.home_height, 0.35);

    // A UTF-8 byte-order mark is accepted.
    const auto bom = parseDesign("\xEF\xBB\xBF" + readText(dataDir() / "general.stewart.json"), "<bom>");
    QVERIFY(bom.ok());
}

void TestDesignIo::roundTripIsIdentical() {
    std::vector<DesignFile> files;
    files.push_back(DesignFile{tabletopDesign(), Json::object()});
    std::mt19937_64 rng(2718);
    for (int k = 0; k < 20; ++k)
        files.push_back(DesignFile{randomDesignFile(rng), Json::object()});
    for (const char* name :
         {"symmetric-extras.stewart.json", "general.stewart.json", "full-inertia.stewart.json"})
        files.push_back(*readDesignFile(dataDir() / name).value);
    // Doubles that need all 17 digits.
    Design awkward = tabletopDesign();
    awkward.home_height = 0.1 + 0.2;
    awkward.symmetric.base_radius = std::nextafter(0.3, 1.0);
    awkward.weighting_length = 1.0 / 3.0;
    awkward.updateJoints();
    files.push_back(DesignFile{awkward, Json::object()});

    int index = 0;
    for (const DesignFile& file : files) {
        const fs::path path = tmp("round-trip-" + std::to_string(index++) + ".stewart.json");
        const Problems written = writeDesignFile(path, file);
        QVERIFY2(written.empty(), qPrintable(describe(written)));
        const std::string text = readText(path);
        QCOMPARE(text, serializeDesign(file));
        QVERIFY(!text.empty() && text.back() == '\n');
        const auto back = readDesignFile(path);
        QVERIFY2(back.ok(), qPrintable(describe(back.problems)));
        QVERIFY2(sameDesign(back.value->design, file.design), path.c_str());
        // Second generation: byte-identical text.
        QCOMPARE(serializeDesign(*back.value), text);
    }
}

void TestDesignIo::unknownKeysSurviveRoundTrip() {
    const fs::path source = dataDir() / "symmetric-extras.stewart.json";
    const Json original = Json::parse(readText(source));
    auto r = readDesignFile(source);
    QVERIFY(r.ok());
    // Change a known value; the unknown keys must still be written back unchanged.
    r.value->design.symmetric.base_radius = 0.33;
    r.value->design.updateJoints();
    const fs::path path = tmp("extras.stewart.json");
    QVERIFY(writeDesignFile(path, *r.value).empty());
    const Json written = Json::parse(readText(path));
    QCOMPARE(written["x_top_level_note"], original["x_top_level_note"]);
    QCOMPARE(written["geometry"]["x_joint_type"], original["geometry"]["x_joint_type"]);
    QCOMPARE(written["limits"]["x_vendor_limit"], original["limits"]["x_vendor_limit"]);
    QVERIFY(written["payload"].contains("x_material") && written["payload"]["x_material"].is_null());
    QCOMPARE(written["actuator"], original["actuator"]);
    QCOMPARE(written["geometry"]["base_radius"].get<double>(), 0.33);
    // Everything else is exactly as it was: every value of the original, known or not, is in the written
    // file unchanged (known keys the original lacked, such as defaults, may be added).
    Json expected = original;
    expected["geometry"]["base_radius"] = 0.33;
    const Json flat_expected = expected.flatten(), flat_written = written.flatten();
    for (auto it = flat_expected.begin(); it != flat_expected.end(); ++it) {
        QVERIFY2(flat_written.contains(it.key()), it.key().c_str());
        QVERIFY2(flat_written[it.key()] == it.value(), it.key().c_str());
    }
    // Top-level key order kept (people diff these files); added keys come after.
    std::vector<std::string> keys_written, keys_original;
    for (auto it = written.begin(); it != written.end(); ++it)
        keys_written.push_back(it.key());
    for (auto it = original.begin(); it != original.end(); ++it)
        keys_original.push_back(it.key());
    keys_written.resize(std::min(keys_written.size(), keys_original.size()));
    QVERIFY(keys_written == keys_original);
}

void TestDesignIo::missingOptionalKeysTakeDefaults() {
    const auto r = readDesignFile(dataDir() / "general.stewart.json"); // no limits, payload, requirements
    QVERIFY(r.ok());
    const Design& d = r.value->design;
    const Design defaults;
    QCOMPARE(d.limits.leg_length_min, defaults.limits.leg_length_min);
    QCOMPARE(d.limits.leg_length_max, defaults.limits.leg_length_max);
    QCOMPARE(d.limits.joint_angle_max, defaults.limits.joint_angle_max);
    QCOMPARE(d.payload.mass, defaults.payload.mass);
    QVERIFY(d.payload.inertia == defaults.payload.inertia);
    QCOMPARE(d.requirements.bandwidth, defaults.requirements.bandwidth);
    QCOMPARE(d.name, std::string("General non-planar test design"));
}

void TestDesignIo::shippedTabletopFileIsTheTabletopDesign() {
    const fs::path shipped =
        fs::path(STEWART_SOURCE_DIR) / "resources" / "designs" / "tabletop-sos.stewart.json";
    const auto r = readDesignFile(shipped);
    QVERIFY2(r.ok(), qPrintable(describe(r.problems)));
    const Design expected = tabletopDesign();
    for (const ParameterSpec& spec : designParameters())
        QVERIFY2(spec.get(r.value->design) == spec.get(expected),
                 qPrintable(QString("%1: file %2, tabletopDesign() %3")
                                .arg(spec.name.data())
                                .arg(spec.get(r.value->design), 0, 'g', 17)
                                .arg(spec.get(expected), 0, 'g', 17)));
    QVERIFY(r.value->design.base_joints == expected.base_joints);
    QCOMPARE(r.value->design.name, expected.name);
}

void TestDesignIo::badInputIsReported_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("path");     // expected JSON path, or empty for a position
    QTest::addColumn<QString>("token");    // for positions: the text the position must point at ("" = EOF)
    QTest::addColumn<QString>("fragment"); // a piece of the message
    QTest::newRow("truncated") << "truncated"
                               << ""
                               << ""
                               << "invalid JSON";
    QTest::newRow("NaN literal") << "nan"
                                 << ""
                                 << "NaN"
                                 << "invalid JSON";
    QTest::newRow("1e999") << "huge-number"
                           << ""
                           << "1e999"
                           << "invalid JSON";
    QTest::newRow("wrong type") << "wrong-type"
                                << "geometry.base_radius"
                                << ""
                                << "expected a number";
    QTest::newRow("wrong type, nested") << "wrong-type-nested"
                                        << "payload.inertia[1]"
                                        << ""
                                        << "expected a number";
    QTest::newRow("missing joint") << "missing-joint"
                                   << "geometry.platform_joints"
                                   << ""
                                   << "6";
    QTest::newRow("negative radius") << "negative-radius"
                                     << "geometry.base_radius"
                                     << ""
                                     << "-0.31";
    QTest::newRow("coincident general joints") << "coincident-joints"
                                               << "geometry.base_joints"
                                               << ""
                                               << "coincide";
    QTest::newRow("coincident symmetric joints") << "coincident-symmetric"
                                                 << "geometry.base_half_angle"
                                                 << ""
                                                 << "coincide";
    QTest::newRow("missing height") << "missing-height"
                                    << "geometry.home_height"
                                    << ""
                                    << "missing";
    QTest::newRow("version 2") << "version-2"
                               << "version"
                               << ""
                               << "2";
}

void TestDesignIo::badInputIsReported() {
    QFETCH(QString, file);
    QFETCH(QString, path);
    QFETCH(QString, token);
    QFETCH(QString, fragment);
    const fs::path source = dataDir() / "bad" / (file.toStdString() + ".stewart.json");
    const std::string text = readText(source);
    QVERIFY(!text.empty());
    const auto r = readDesignFile(source);
    QVERIFY2(!r.ok(), "bad input accepted");
    QVERIFY(!r.problems.empty());
    const QString all = describe(r.problems);
    for (const Problem& p : r.problems) {
        QCOMPARE(p.file, source.string()); // every problem names the file
        QVERIFY(!p.message.empty());
        QVERIFY(QString::fromStdString(formatProblem(p)).startsWith(QString::fromStdString(source.string())));
    }
    if (path.isEmpty()) {
        // A syntax problem: line and column of where parsing stopped.
        QCOMPARE(static_cast<int>(r.problems.size()), 1);
        const Problem& p = r.problems.front();
        QVERIFY2(p.line > 0 && p.column > 0, qPrintable(all));
        if (token.isEmpty()) { // end of input: the last line
            const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
            QVERIFY2(p.line == lines || p.line == lines - 1, qPrintable(all));
        } else {
            const auto [line, column] = positionOf(text, token.toStdString());
            QVERIFY2(p.line == line, qPrintable(QString("%1 (expected line %2)").arg(all).arg(line)));
            QVERIFY2(std::abs(p.column - column) <= static_cast<int>(token.size()), qPrintable(all));
        }
        QVERIFY(QString::fromStdString(formatProblem(p)).contains(QString("line %1").arg(p.line)));
    } else {
        const Problem* p = problemAt(r.problems, path.toStdString());
        QVERIFY2(p, qPrintable(QString("no problem at %1 in:\n%2").arg(path, all)));
        QVERIFY2(QString::fromStdString(p->message).contains(fragment), qPrintable(all));
        QVERIFY(QString::fromStdString(formatProblem(*p)).contains(path));
    }
    QVERIFY2(all.contains(fragment), qPrintable(all));
}

void TestDesignIo::severalProblemsAreAllListed() {
    // Five independent problems in one file: all five reported, each at its path.
    {
        const auto r = readDesignFile(dataDir() / "bad" / "several-problems.stewart.json");
        QVERIFY(!r.ok());
        for (const char* path : {"geometry.base_radius", "weighting_length", "payload.inertia",
                                 "payload.mass", "requirements.bandwidth"})
            QVERIFY2(problemAt(r.problems, path),
                     qPrintable(QString("%1 missing in:\n%2").arg(path, describe(r.problems))));
    }
    // A range problem and a cross-field problem (limits in the wrong order) together.
    {
        const auto r = readDesignFile(dataDir() / "bad" / "limits-order-and-mass.stewart.json");
        QVERIFY(!r.ok());
        QVERIFY2(problemAt(r.problems, "payload.mass"), qPrintable(describe(r.problems)));
        QVERIFY2(problemAt(r.problems, "limits.leg_length_max") ||
                     problemAt(r.problems, "limits.leg_length_min"),
                 qPrintable("limits order not reported alongside the mass:\n" + describe(r.problems)));
    }
}

void TestDesignIo::unreadableFiles() {
    const auto missing = readDesignFile(tmp("nope.stewart.json"));
    QVERIFY(!missing.ok());
    QCOMPARE(static_cast<int>(missing.problems.size()), 1);
    QCOMPARE(missing.problems.front().file, tmp("nope.stewart.json").string());
    const auto directory = readDesignFile(dir_->path().toStdString());
    QVERIFY(!directory.ok());
    QCOMPARE(static_cast<int>(directory.problems.size()), 1);
    const auto not_object = parseDesign("[1, 2, 3]", "<array>");
    QVERIFY(!not_object.ok() && !not_object.problems.empty());
    const auto empty = parseDesign("", "<empty>");
    QVERIFY(!empty.ok());
    QVERIFY(empty.problems.front().line >= 1);
}

void TestDesignIo::filesBeyondTheSizeLimitAreRefusedUnread() {
    // The study's design padded with trailing spaces (still valid JSON) to exactly the limit is read; one
    // byte more is refused with the limit named, from the file, from text, and from a sparse 300 GB file that
    // could never be read whole (the refusal comes from its size alone).
    const std::string design =
        readText(fs::path(STEWART_SOURCE_DIR) / "resources/designs/tabletop-sos.stewart.json");
    std::string padded = design;
    padded.resize(static_cast<std::size_t>(kMaxDesignFileBytes), ' ');
    writeText(tmp("at-limit.stewart.json"), padded);
    const auto at_limit = readDesignFile(tmp("at-limit.stewart.json"));
    QVERIFY2(at_limit.ok(), at_limit.problems.empty() ? "" : at_limit.problems.front().message.c_str());
    QVERIFY(parseDesign(padded, "<at limit>").ok());

    padded.push_back(' ');
    const std::string limit = std::to_string(kMaxDesignFileBytes);
    auto refusedForSize = [&](const Result<DesignFile>& r, const std::string& file) {
        QVERIFY(!r.ok());
        QCOMPARE(static_cast<int>(r.problems.size()), 1);
        QCOMPARE(r.problems.front().file, file);
        QVERIFY2(r.problems.front().message.find("at most " + limit + " bytes") != std::string::npos,
                 r.problems.front().message.c_str());
    };
    writeText(tmp("over-limit.stewart.json"), padded);
    refusedForSize(readDesignFile(tmp("over-limit.stewart.json")), tmp("over-limit.stewart.json").string());
    QVERIFY(readDesignFile(tmp("over-limit.stewart.json"))
                .problems.front()
                .message.find(std::to_string(padded.size()) + " bytes") != std::string::npos);
    refusedForSize(parseDesign(padded, "<over limit>"), "<over limit>");

    const fs::path huge = tmp("huge.stewart.json");
    writeText(huge, design);
    fs::resize_file(huge, std::uintmax_t{300} << 30);
    refusedForSize(readDesignFile(huge), huge.string());
}

void TestDesignIo::nestingBeyondTheLimitIsRefused() {
    // An unknown key nested so that the deepest bracket is at exactly kMaxDesignNesting levels (the top-level
    // object is the first) is read and kept; one level more is refused with its position. Brackets inside a
    // string do not count. 50 000 levels overflowed the stack before (tests/fuzz/regressions).
    std::string design =
        readText(fs::path(STEWART_SOURCE_DIR) / "resources/designs/tabletop-sos.stewart.json");
    while (!design.empty() && design.back() != '}')
        design.pop_back();
    design.pop_back();
    auto nested = [&](int levels) {
        return design +
               ", \"deep\": \"[[[[{{{{\", \"x\": " + std::string(static_cast<size_t>(levels - 1), '[') +
               std::string(static_cast<size_t>(levels - 1), ']') + "}\n";
    };
    const auto at_limit = parseDesign(nested(kMaxDesignNesting), "<at limit>");
    QVERIFY2(at_limit.ok(), at_limit.problems.empty() ? "" : at_limit.problems.front().message.c_str());
    QCOMPARE(at_limit.value->document["x"].size(), size_t{1});
    const auto over = parseDesign(nested(kMaxDesignNesting + 1), "<over limit>");
    QVERIFY(!over.ok());
    QCOMPARE(static_cast<int>(over.problems.size()), 1);
    QVERIFY2(over.problems.front().message.find("deeper than " + std::to_string(kMaxDesignNesting)) !=
                 std::string::npos,
             over.problems.front().message.c_str());
    QVERIFY(over.problems.front().line >= 1 && over.problems.front().column > 1);
    const auto deep =
        readDesignFile(fs::path(STEWART_SOURCE_DIR) /
                       "tests/fuzz/regressions/fuzz_design_file/stack-overflow-nesting-50000.stewart.json");
    QVERIFY(!deep.ok());
}

void TestDesignIo::overwriteFalseRefusesExistingFile() {
    const fs::path path = tmp("existing.stewart.json");
    writeText(path, "old content\n");
    const DesignFile file{tabletopDesign(), Json::object()};
    const Problems p = writeDesignFile(path, file, /*overwrite=*/false);
    QVERIFY(!p.empty());
    QCOMPARE(p.front().file, path.string());
    QCOMPARE(readText(path), std::string("old content\n"));
    QVERIFY(!writeFileAtomically(path, "new", false).empty());
    QCOMPARE(readText(path), std::string("old content\n"));
    // A new path is fine with overwrite = false, and overwrite = true replaces.
    QVERIFY(writeDesignFile(tmp("new.stewart.json"), file, false).empty());
    QCOMPARE(readText(tmp("new.stewart.json")), serializeDesign(file));
    QVERIFY(writeDesignFile(path, file, true).empty());
    QCOMPARE(readText(path), serializeDesign(file));
}

void TestDesignIo::writeIntoDirectoryPathFails() {
    const fs::path path = tmp("a-directory.stewart.json");
    fs::create_directory(path);
    writeText(path / "inside.txt", "keep me");
    const Problems p = writeDesignFile(path, DesignFile{tabletopDesign(), Json::object()});
    QVERIFY(!p.empty());
    QVERIFY(fs::is_directory(path));
    QCOMPARE(readText(path / "inside.txt"), std::string("keep me"));
    // Parent folder missing.
    QVERIFY(!writeFileAtomically(tmp("no/such/folder/x.json"), "x").empty());
    QVERIFY(!fs::exists(tmp("no")));
}

void TestDesignIo::failedWriteLeavesOldFileIntact() {
    // Make the write itself fail half-way, as a full disk would: RLIMIT_FSIZE caps the size of any file this
    // process writes (works for root too, unlike a read-only folder). SIGXFSZ is ignored so write() returns
    // EFBIG instead of killing the test.
    const fs::path path = tmp("precious.stewart.json");
    const std::string old_text = "{\"old\": true}\n";
    writeText(path, old_text);
    const std::string big(1 << 16, 'x');

    struct rlimit saved {};
    QVERIFY(getrlimit(RLIMIT_FSIZE, &saved) == 0);
    auto* previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 1024;
    QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
    const Problems p = writeFileAtomically(path, big, true);
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);

    QVERIFY2(!p.empty(), "a write that could not complete reported success");
    QCOMPARE(p.front().file, path.string());
    QCOMPARE(readText(path), old_text);
    // No temporary file left behind.
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir_->path().toStdString())) {
        Q_UNUSED(entry);
        ++entries;
    }
    QCOMPARE(entries, 1);
}

void TestDesignIo::streamingWriteIsTheTextAndStopsOnFailure() {
    // Pieces handed to the streaming writer make the same file as the whole text.
    std::string whole;
    for (int i = 0; i < 5000; ++i)
        whole += "row " + std::to_string(i) + ",0.25,\n";
    const fs::path streamed = tmp("streamed.csv");
    const Problems ok = writeFileAtomically(streamed, [&](const TextSink& sink) {
        for (size_t at = 0; at < whole.size(); at += 777)
            QVERIFY(sink(std::string_view(whole).substr(at, 777)));
    });
    QVERIFY(ok.empty());
    QCOMPARE(readText(streamed), whole);

    // A write that fails half-way (RLIMIT_FSIZE, as in failedWriteLeavesOldFileIntact): the sink says so, the
    // producer stops, the old file is intact and no temporary file is left.
    const std::string old_text = "old\n";
    writeText(streamed, old_text);
    struct rlimit saved {};
    QVERIFY(getrlimit(RLIMIT_FSIZE, &saved) == 0);
    auto* previous = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit small = saved;
    small.rlim_cur = 4096;
    QVERIFY(setrlimit(RLIMIT_FSIZE, &small) == 0);
    bool failed = false, refused_after_failure = false;
    const Problems p = writeFileAtomically(streamed, [&](const TextSink& sink) {
        for (size_t at = 0; at < whole.size(); at += 777) {
            if (!sink(std::string_view(whole).substr(at, 777))) {
                failed = true;
                refused_after_failure = !sink("more");
                break;
            }
        }
    });
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    QVERIFY(failed);
    QVERIFY(refused_after_failure);
    QVERIFY(!p.empty());
    QVERIFY2(p.front().message.find("cannot write") != std::string::npos, p.front().message.c_str());
    QCOMPARE(readText(streamed), old_text);
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir_->path().toStdString()))
        entries += entry.path().filename().string().find(".tmp-") != std::string::npos ? 1 : 0;
    QCOMPARE(entries, 0);
}

void TestDesignIo::readOnlyDirectoryLeavesOldFileIntact() {
    if (::geteuid() == 0)
        QSKIP("running as root: a read-only folder does not stop root (failedWriteLeavesOldFileIntact covers "
              "it)");
    const fs::path folder = tmp("ro");
    fs::create_directory(folder);
    const fs::path path = folder / "design.stewart.json";
    writeText(path, "old\n");
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
    const Problems p = writeDesignFile(path, DesignFile{tabletopDesign(), Json::object()});
    fs::permissions(folder, fs::perms::owner_all);
    QVERIFY(!p.empty());
    QCOMPARE(readText(path), std::string("old\n"));
}

void TestDesignIo::writeKeepsPermissionsAndLeavesNoTemporaryFiles() {
    const fs::path path = tmp("private.stewart.json");
    writeText(path, "old\n");
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
    QVERIFY(writeDesignFile(path, DesignFile{tabletopDesign(), Json::object()}).empty());
    QCOMPARE(fs::status(path).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
    int entries = 0;
    for (const auto& entry : fs::directory_iterator(dir_->path().toStdString())) {
        Q_UNUSED(entry);
        ++entries;
    }
    QCOMPARE(entries, 1);
}

void TestDesignIo::invalidDesignIsNotWritten() {
    Design d = tabletopDesign();
    d.symmetric.base_radius = -1;
    const fs::path path = tmp("invalid.stewart.json");
    const Problems p = writeDesignFile(path, DesignFile{d, Json::object()});
    QVERIFY(!p.empty());
    QVERIFY(problemAt(p, "geometry.base_radius"));
    QVERIFY(!fs::exists(path));
}

void TestDesignIo::inertiaIsADiagonalOrAFullMatrix() {
    // `payload.inertia` is [I_xx, I_yy, I_zz] (a diagonal matrix) or the whole 3×3 matrix; the writer uses
    // the vector exactly when the matrix is diagonal, and both forms read back to the same Design.
    const auto full = readDesignFile(dataDir() / "full-inertia.stewart.json");
    QVERIFY2(full.ok(), qPrintable(describe(full.problems)));
    Matrix3 expected;
    expected << 0.02, -0.001, 0.0005, -0.001, 0.03, 0.002, 0.0005, 0.002, 0.025;
    QVERIFY(full.value->design.payload.inertia == expected);
    QCOMPARE(findParameter("payload_inertia_yz")->get(full.value->design), 0.002);
    const Json written = designToJson(*full.value);
    QCOMPARE(written["payload"]["inertia"], Json::parse("[[0.02, -0.001, 0.0005], [-0.001, 0.03, 0.002], "
                                                        "[0.0005, 0.002, 0.025]]"));
    // The products set to 0 through the table: the file's vector form again.
    DesignFile diagonal = *full.value;
    for (const char* row : {"payload_inertia_xy", "payload_inertia_xz", "payload_inertia_yz"})
        QVERIFY(!setParameter(diagonal.design, *findParameter(row), 0.0));
    QVERIFY(diagonal.design.payload.inertia == Matrix3(Vector3(0.02, 0.03, 0.025).asDiagonal()));
    const Json vector = designToJson(diagonal);
    QCOMPARE(vector["payload"]["inertia"], Json::parse("[0.02, 0.03, 0.025]"));
    const auto back = parseDesign(vector.dump(), "<vector>");
    QVERIFY2(back.ok(), qPrintable(describe(back.problems)));
    QVERIFY(back.value->design.payload.inertia == diagonal.design.payload.inertia);
    // A whole matrix that happens to be diagonal reads as the vector does.
    Json whole = vector;
    whole["payload"]["inertia"] = Json::parse("[[0.02, 0, 0], [0, 0.03, 0], [0, 0, 0.025]]");
    const auto same = parseDesign(whole.dump(), "<whole>");
    QVERIFY(same.ok() && same.value->design.payload.inertia == diagonal.design.payload.inertia);

    // Refused, naming the field and the value.
    struct Bad {
        const char* file;
        const char* path;
        const char* fragment;
    };
    for (const Bad& bad :
         {Bad{"inertia-not-symmetric", "payload.inertia[1][0]", "must equal payload.inertia[0][1] (-0.001)"},
          Bad{"inertia-not-positive-definite", "payload.inertia", "-0.002"},
          Bad{"inertia-triangle", "payload.inertia", "triangle inequality"},
          Bad{"inertia-shape", "payload.inertia", "an array of 2"}}) {
        const auto r = readDesignFile(dataDir() / "bad" / (std::string(bad.file) + ".stewart.json"));
        QVERIFY2(!r.ok(), bad.file);
        const Problem* p = problemAt(r.problems, bad.path);
        QVERIFY2(p && p->message.find(bad.fragment) != std::string::npos,
                 qPrintable(QString("%1: %2").arg(bad.file, describe(r.problems))));
    }
    const auto r = readDesignFile(dataDir() / "bad" / "inertia-not-symmetric.stewart.json");
    QVERIFY2(describe(r.problems).contains("got 0.001"), qPrintable(describe(r.problems)));
    // A matrix computed in a script is symmetric only to rounding: one ulp apart is accepted and read from
    // the upper triangle; a relative 1e-9 apart is refused, with the difference.
    const double xy = -0.007355408201;
    Json rounded = vector;
    rounded["payload"]["inertia"] =
        Json::array({Json::array({0.02, xy, 0.0}), Json::array({std::nextafter(xy, 0.0), 0.03, 0.0}),
                     Json::array({0.0, 0.0, 0.025})});
    const auto near = parseDesign(rounded.dump(), "<rounded>");
    QVERIFY2(near.ok(), qPrintable(describe(near.problems)));
    QCOMPARE(near.value->design.payload.inertia(0, 1), xy);
    QCOMPARE(near.value->design.payload.inertia(1, 0), xy);
    rounded["payload"]["inertia"][1][0] = xy * (1 + 1e-9);
    const auto far = parseDesign(rounded.dump(), "<far>");
    QVERIFY(!far.ok());
    const Problem* apart = problemAt(far.problems, "payload.inertia[1][0]");
    QVERIFY2(apart && apart->message.find("differs by") != std::string::npos,
             qPrintable(describe(far.problems)));
    const auto t = readDesignFile(dataDir() / "bad" / "inertia-triangle.stewart.json");
    QVERIFY2(describe(t.problems).contains("0.05"), qPrintable(describe(t.problems)));
}

namespace {

//! A 64 × 48 x–rz map of the study's design reaching past its workspace (NaN cells with reasons).
std::unique_ptr<workspace::MapResult> computedMap() {
    using namespace stewart::workspace;
    MapSpec spec{tabletopDesign(), *makeMapAxis("x", -0.3, 0.3, 64).value,
                 *makeMapAxis("rz", -0.9, 0.9, 48).value, MapMetric::InverseConditionNumber2, std::nullopt};
    auto result = std::make_unique<MapResult>(spec);
    MapOptions options;
    options.coarsest_stride = 1;
    computeMap(*result, options);
    return result;
}

//! The number written in `text`, exactly as std::from_chars reads it.
double parsed(std::string_view text) {
    double v = std::nan("");
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    return ec == std::errc() && ptr == text.data() + text.size() ? v : std::nan("");
}

} // namespace

void TestDesignIo::mapWritersReadBackExactly() {
    // Every number of the CSV and of the JSON reads back to the very double (bit for bit); a value that does
    // not exist is empty (CSV) or null (JSON); reasons and their counts agree with the map.
    using namespace stewart::workspace;
    const auto owned = computedMap();
    const MapResult& map = *owned;
    const std::string csv = mapToCsv(map);
    std::istringstream lines(csv);
    std::string line;
    std::getline(lines, line);
    QCOMPARE(line, std::string("x,rz,inverse_condition_number_2,reason"));
    long cells = 0, empty = 0;
    for (int row = 0; row < map.rows(); ++row)
        for (int column = 0; column < map.columns(); ++column, ++cells) {
            QVERIFY(std::getline(lines, line));
            std::vector<std::string> f;
            std::stringstream fields(line);
            for (std::string field; std::getline(fields, field, ',');)
                f.push_back(field);
            if (line.back() == ',')
                f.emplace_back();
            QCOMPARE(f.size(), size_t(4));
            QCOMPARE(parsed(f[0]), map.spec().x.value(column));
            QCOMPARE(parsed(f[1]), map.spec().y.value(row));
            const double v = map.value(column, row);
            if (std::isnan(v)) {
                QVERIFY(f[2].empty());
                ++empty;
            } else {
                QVERIFY(parsed(f[2]) == v);
            }
            QCOMPARE(f[3], std::string(reasonName(primaryReason(map.reasons(column, row)))));
        }
    QVERIFY(!std::getline(lines, line));
    QVERIFY(empty < cells);

    const auto j = mapToJson(map);
    QCOMPARE(j["metric"].get<std::string>(), std::string("inverse_condition_number_2"));
    QCOMPARE(j["x"]["count"].get<int>(), 64);
    QCOMPARE(j["y"]["name"].get<std::string>(), std::string("rz"));
    QVERIFY(j["pose"].is_null());
    long reachable = 0, counted = 0;
    for (int row = 0; row < map.rows(); ++row) {
        QCOMPARE(j["y"]["values"][row].get<double>(), map.spec().y.value(row));
        for (int column = 0; column < map.columns(); ++column) {
            const double v = map.value(column, row);
            const auto& jv = j["values"][row][column];
            QVERIFY(std::isnan(v) ? jv.is_null() : jv.get<double>() == v);
            const Reason reason = primaryReason(map.reasons(column, row));
            const auto& jr = j["reasons"][row][column];
            QVERIFY(reason == kReachable ? jr.is_null() : jr.get<std::string>() == reasonName(reason));
            reachable += reason == kReachable ? 1 : 0;
        }
    }
    for (int column = 0; column < map.columns(); ++column)
        QCOMPARE(j["x"]["values"][column].get<double>(), map.spec().x.value(column));
    for (const auto& [name, n] : j["reason_counts"].items())
        counted += n.get<long>();
    QVERIFY(reachable > 0 && reachable < cells); // both kinds of cell are in the test
    QCOMPARE(j["reachable_cells"].get<long>(), reachable);
    QCOMPARE(counted + reachable, cells);
    QVERIFY(j["complete"].get<bool>());
}

void TestDesignIo::mapWritersStream() {
    // The writers hand their text in pieces (none larger than about 64 KiB plus a row), the pieces are the
    // whole text, and a sink that refuses gets nothing more.
    using namespace stewart::workspace;
    const auto owned = computedMap();
    const MapResult& map = *owned;
    for (int json = 0; json < 2; ++json) {
        auto write = [&](const TextSink& sink) { json ? writeMapJson(map, sink) : writeMapCsv(map, sink); };
        std::string whole;
        size_t pieces = 0, largest = 0;
        write([&](std::string_view piece) {
            whole += piece;
            ++pieces;
            largest = std::max(largest, piece.size());
            return true;
        });
        QVERIFY(pieces > 1);
        QVERIFY(largest < (size_t{1} << 16) + 4096);
        if (json)
            QVERIFY(nlohmann::ordered_json::parse(whole) == mapToJson(map));
        else
            QCOMPARE(whole, mapToCsv(map));
        int after_refusal = 0;
        bool refused = false;
        write([&](std::string_view) {
            after_refusal += refused ? 1 : 0;
            refused = true;
            return false;
        });
        QVERIFY(refused);
        QCOMPARE(after_refusal, 0);
    }
}

QTEST_APPLESS_MAIN(TestDesignIo)
#include "test_design_io.moc"
