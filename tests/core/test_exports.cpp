//! Exports (io/platform_mesh.h, io/plate_sheet.h): the STL and OBJ parsed back are closed, consistently
//! oriented meshes part by part, a plate's volume is its n-gon prism's (and within the n-gon's exact area
//! deficit of π r² t), the leg lengths between the joint spheres' centres are the inverse kinematics'; the
//! plate sheets' hole positions parsed back from the SVG (as XML) and the DXF are the design's joints to 1e-9
//! m.

#include "stewart/io/design_file.h"
#include "stewart/io/plate_sheet.h"
#include "stewart/io/platform_mesh.h"
#include "stewart/kinematics/inverse.h"
#include "stewart/test/random_designs.h"

#include <QXmlStreamReader>
#include <QtTest/QtTest>

#include <Eigen/Geometry>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <sstream>

using namespace stewart;

namespace {

//! A part parsed back from a file: welded vertices and triangles.
struct Parsed {
    std::string name;
    std::vector<Vector3> vertices;
    std::vector<std::array<int, 3>> triangles;
};

//! Empty when every directed edge occurs once and its reverse once (closed, two triangles per edge,
//! consistently oriented); else what is wrong.
std::string closedAndOriented(const Parsed& p) {
    std::map<std::pair<int, int>, int> directed;
    for (const auto& t : p.triangles)
        for (int k = 0; k < 3; ++k)
            ++directed[{t[k], t[(k + 1) % 3]}];
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1)
            return p.name + ": edge " + std::to_string(edge.first) + "-" + std::to_string(edge.second) +
                   " is not shared by exactly two consistently oriented triangles";
    }
    return {};
}

//! Volume (divergence theorem) and volume centroid of a closed mesh.
std::pair<double, Vector3> volumeAndCentroid(const Parsed& p) {
    double volume = 0.0;
    Vector3 moment = Vector3::Zero();
    for (const auto& t : p.triangles) {
        const Vector3& a = p.vertices[t[0]];
        const Vector3& b = p.vertices[t[1]];
        const Vector3& c = p.vertices[t[2]];
        const double v = a.dot(b.cross(c)) / 6.0; // signed tetrahedron with the origin
        volume += v;
        moment += v * (a + b + c) / 4.0;
    }
    return {volume, moment / volume};
}

std::vector<Parsed> parseObj(const std::string& text, std::string& units) {
    std::vector<Parsed> parts;
    std::vector<Vector3> all;
    std::istringstream in(text);
    std::string line;
    int first = 0; // global index (0-based) of the current part's first vertex
    while (std::getline(in, line)) {
        std::istringstream l(line);
        std::string tag;
        l >> tag;
        if (tag == "#" && line.find("units: ") != std::string::npos && units.empty())
            units = line.substr(line.find("units: ") + 7, 2);
        if (tag == "g") {
            parts.push_back({});
            l >> parts.back().name;
            first = static_cast<int>(all.size());
        } else if (tag == "v") {
            Vector3 v;
            l >> v.x() >> v.y() >> v.z();
            all.push_back(v);
            parts.back().vertices.push_back(v);
        } else if (tag == "f") {
            std::array<int, 3> t{};
            l >> t[0] >> t[1] >> t[2];
            for (int& k : t)
                k -= 1 + first;
            parts.back().triangles.push_back(t);
        }
    }
    return parts;
}

//! The STL's triangles welded on exactly equal float coordinates, split into connected parts.
std::vector<Parsed> parseStl(const std::string& bytes, std::string& header) {
    header = bytes.substr(0, 80);
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    if (bytes.size() != 84 + 50 * std::size_t{count})
        return {};
    std::map<std::array<float, 3>, int> index;
    std::vector<Vector3> vertices;
    std::vector<std::array<int, 3>> triangles;
    for (std::uint32_t k = 0; k < count; ++k) {
        const char* at = bytes.data() + 84 + 50 * std::size_t{k} + 12;
        std::array<int, 3> t{};
        for (int j = 0; j < 3; ++j) {
            std::array<float, 3> v{};
            std::memcpy(v.data(), at + 12 * j, 12);
            const auto [it, inserted] = index.try_emplace(v, static_cast<int>(vertices.size()));
            if (inserted)
                vertices.emplace_back(v[0], v[1], v[2]);
            t[j] = it->second;
        }
        triangles.push_back(t);
    }
    // Connected components through shared vertices (union-find).
    std::vector<int> parent(vertices.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&parent](int i) {
        while (parent[i] != i)
            i = parent[i] = parent[parent[i]];
        return i;
    };
    for (const auto& t : triangles)
        for (int j = 1; j < 3; ++j)
            parent[find(t[j])] = find(t[0]);
    std::map<int, Parsed> by_root;
    std::map<int, int> local;
    for (const auto& t : triangles) {
        Parsed& p = by_root[find(t[0])];
        std::array<int, 3> u{};
        for (int j = 0; j < 3; ++j) {
            const auto [it, inserted] = local.try_emplace(t[j], static_cast<int>(p.vertices.size()));
            if (inserted)
                p.vertices.push_back(vertices[t[j]]);
            u[j] = it->second;
        }
        p.triangles.push_back(u);
    }
    std::vector<Parsed> parts;
    for (auto& [root, p] : by_root) {
        p.name = "component " + std::to_string(parts.size());
        parts.push_back(std::move(p));
    }
    return parts;
}

//! Volume of the regular n-gon prism of circumradius r and height t: (n/2) r² sin(2π/n) t.
double ngonPrismVolume(int n, double r, double t) {
    return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n) * t;
}

std::vector<Design> testDesigns() {
    std::mt19937_64 rng(12);
    std::vector<Design> designs{tabletopDesign(), test::randomSymmetricDesign(rng),
                                test::randomGeneralDesign(rng)};
    designs[1].limits.leg_diameter = 0.03; // the body's radius from the leg diameter
    return designs;
}

Pose tilted(const Design& d) {
    return Pose{0.004, -0.003, d.home_height + 0.005, 0.03, -0.02, 0.05};
}

} // namespace

class TestExports : public QObject {
    Q_OBJECT

private slots:
    void objPartsAreClosedAndMatchTheDesign_data() {
        QTest::addColumn<int>("design");
        QTest::addColumn<bool>("home");
        for (int d = 0; d < 3; ++d)
            for (const bool home : {true, false})
                QTest::addRow("design %d %s", d, home ? "home" : "tilted") << d << home;
    }
    void objPartsAreClosedAndMatchTheDesign() {
        QFETCH(int, design);
        QFETCH(bool, home);
        const Design d = testDesigns()[design];
        const Pose pose = home ? d.homePose() : tilted(d);
        MeshResolution res;
        res.circle_segments = 48;
        const auto mesh = platformMesh(d, pose, res);
        QVERIFY(mesh.ok());
        std::string units;
        const auto parts = parseObj(meshToObj(*mesh.value, LengthUnit::Metre, d.name), units);
        QCOMPARE(units, std::string("m "));
        QCOMPARE(parts.size(), std::size_t{26});
        std::map<std::string, std::pair<double, Vector3>> measured;
        for (const Parsed& p : parts) {
            const std::string why = closedAndOriented(p);
            QVERIFY2(why.empty(), why.c_str());
            measured[p.name] = volumeAndCentroid(p);
            QVERIFY2(measured[p.name].first > 0.0, p.name.c_str()); // outward normals
        }
        // Plates: the n-gon prism's volume, within the n-gon's area deficit of the disc's π r² t.
        const PartSizes sizes = partSizes(d);
        const struct {
            const char* name;
            double r, t;
        } plates[] = {{"base_plate", sizes.base_plate_radius, d.plates.base.thickness},
                      {"platform_plate", sizes.platform_plate_radius, d.plates.platform.thickness}};
        for (const auto& plate : plates) {
            const double v = measured.at(plate.name).first;
            const double ngon = ngonPrismVolume(48, plate.r, plate.t);
            QVERIFY2(std::abs(v - ngon) <= 1e-10 * ngon, plate.name);
            const double disc = std::numbers::pi * plate.r * plate.r * plate.t;
            QVERIFY(disc - v > 0.0 && disc - v <= disc - ngon + 1e-10 * ngon);
        }
        QVERIFY(std::abs(measured.at("base_plate").second.z() + 0.5 * d.plates.base.thickness) < 1e-12);
        // Leg lengths between the joint spheres' centres, against the inverse kinematics.
        const Vector6 lengths = legLengths(d, pose);
        LegState legs;
        inverseKinematics(d, pose, legs);
        for (int i = 1; i <= 6; ++i) {
            const Vector3 b = measured.at("base_joint_" + std::to_string(i)).second;
            const Vector3 a = measured.at("platform_joint_" + std::to_string(i)).second;
            QVERIFY2(std::abs((a - b).norm() - lengths[i - 1]) < 1e-9, qPrintable(QString("leg %1").arg(i)));
            QVERIFY((b - d.base_joints.col(i - 1)).norm() < 1e-9);
            // A body's volume: its prism's, of the body length capped at 92 % of the leg.
            const double body = std::min(sizes.body_length, 0.92 * lengths[i - 1]);
            const double v = measured.at("leg_" + std::to_string(i) + "_body").first;
            QVERIFY(std::abs(v - ngonPrismVolume(48, sizes.body_radius, body)) < 1e-9 * v);
        }
        if (d.limits.leg_diameter > 0)
            QCOMPARE(sizes.body_radius, 0.5 * d.limits.leg_diameter);
        // The top plate's bottom face holds the platform joints: its centroid is half its thickness along R
        // z_P.
        const Vector3 centre =
            Vector3(pose.x, pose.y, pose.z) + pose.rotation().col(2) * 0.5 * d.plates.platform.thickness;
        QVERIFY((measured.at("platform_plate").second - centre).norm() < 1e-12);
    }

    void checkerCatchesAFlippedTriangleAndAHole() {
        const Design d = tabletopDesign();
        std::string units;
        auto parts =
            parseObj(meshToObj(*platformMesh(d, d.homePose()).value, LengthUnit::Metre, d.name), units);
        Parsed flipped = parts.front();
        std::swap(flipped.triangles[5][1], flipped.triangles[5][2]);
        QVERIFY(!closedAndOriented(flipped).empty());
        Parsed holed = parts.front();
        holed.triangles.pop_back();
        QVERIFY(!closedAndOriented(holed).empty());
        QVERIFY(closedAndOriented(parts.front()).empty());
    }

    void stlIsClosedPartByPartInMillimetres() {
        const Design d = tabletopDesign();
        const Pose pose = tilted(d);
        const auto mesh = platformMesh(d, pose);
        QVERIFY(mesh.ok());
        std::string header;
        const auto parts = parseStl(meshToStl(*mesh.value, LengthUnit::Millimetre, d.name), header);
        QVERIFY(header.find("units: mm") != std::string::npos);
        QCOMPARE(parts.size(), std::size_t{26}); // every part its own closed component
        const double r = partSizes(d).base_plate_radius * 1e3;
        const double t = d.plates.base.thickness * 1e3;
        int plates_found = 0;
        std::vector<Vector3> centres;
        for (const Parsed& p : parts) {
            const std::string why = closedAndOriented(p);
            QVERIFY2(why.empty(), why.c_str());
            const auto [v, c] = volumeAndCentroid(p);
            QVERIFY(v > 0.0);
            if (std::abs(c.z() + 0.5 * t) < 1e-3 && c.head<2>().norm() < 1e-3) {
                ++plates_found; // the base plate, from float32 mm coordinates
                QVERIFY(std::abs(v - ngonPrismVolume(96, r, t)) < 1e-5 * v);
            }
        }
        QCOMPARE(plates_found, 1);
    }

    void nonFinitePoseIsAProblem() {
        Design d = tabletopDesign();
        Pose p = d.homePose();
        p.z = std::nan("");
        QVERIFY(!platformMesh(d, p).ok());
        QVERIFY(!platformMesh(d, p).problems.empty());
    }

    void sheetHolesFromSvgAndDxf_data() {
        QTest::addColumn<int>("design");
        QTest::addColumn<int>("side");
        for (int d = 0; d < 3; ++d)
            for (int s = 0; s < 2; ++s)
                QTest::addRow("design %d %s", d, s ? "platform" : "base") << d << s;
    }
    void sheetHolesFromSvgAndDxf() {
        QFETCH(int, design);
        QFETCH(int, side);
        Design d = testDesigns()[design];
        d.name = "A <design> & \"quotes\"";
        const PlateSide plate = side ? PlateSide::Platform : PlateSide::Base;
        const Joints& joints = side ? d.platform_joints : d.base_joints;
        const PlateSheet sheet = plateSheet(d, plate);
        const double radius = plateRadius(side ? d.plates.platform : d.plates.base, joints);

        // SVG as XML: the holes' cx, cy in mm in the plate frame; 1 user unit = 1 mm.
        QXmlStreamReader xml(QString::fromStdString(plateSheetSvg(sheet)));
        std::map<int, Eigen::Vector2d> holes;
        double outline = -1;
        bool one_to_one = false;
        while (!xml.atEnd()) {
            if (xml.readNext() != QXmlStreamReader::StartElement)
                continue;
            const auto a = xml.attributes();
            if (xml.name() == QLatin1String("svg")) {
                const QStringList box = a.value("viewBox").toString().split(' ');
                one_to_one = box.size() == 4 && a.value("width").toString() == box[2] + "mm" &&
                             a.value("height").toString() == box[3] + "mm";
            }
            if (xml.name() == QLatin1String("circle") && a.value("class") == QLatin1String("hole"))
                holes[a.value("data-joint").toInt()] = {a.value("cx").toDouble() / 1e3,
                                                        a.value("cy").toDouble() / 1e3};
            if (xml.name() == QLatin1String("circle") && a.value("class") == QLatin1String("outline"))
                outline = a.value("r").toDouble() / 1e3;
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(one_to_one);
        QCOMPARE(holes.size(), std::size_t{6});
        for (int i = 1; i <= 6; ++i)
            QVERIFY((holes.at(i) - joints.col(i - 1).head<2>()).norm() < 1e-9);
        QVERIFY(std::abs(outline - radius) < 1e-9);

        // DXF: group code / value pairs; CIRCLEs on layer HOLES in mm, the plate centre at the origin.
        std::istringstream dxf(plateSheetDxf(sheet));
        std::vector<std::pair<int, std::string>> pairs;
        std::string code, value;
        while (std::getline(dxf, code) && std::getline(dxf, value))
            pairs.emplace_back(std::stoi(code), value);
        QCOMPARE(pairs.back(), (std::pair<int, std::string>{0, "EOF"}));
        QVERIFY(std::find(pairs.begin(), pairs.end(), std::pair<int, std::string>{1, "AC1009"}) !=
                pairs.end());
        std::vector<Eigen::Vector2d> dxf_holes;
        double dxf_outline = -1;
        for (std::size_t k = 0; k < pairs.size(); ++k) {
            if (pairs[k] != std::pair<int, std::string>{0, "CIRCLE"})
                continue;
            std::string layer;
            Eigen::Vector2d c;
            double r = 0;
            for (std::size_t j = k + 1; j < pairs.size() && pairs[j].first != 0; ++j) {
                const auto& [g, v] = pairs[j];
                if (g == 8)
                    layer = v;
                if (g == 10)
                    c.x() = std::stod(v) / 1e3;
                if (g == 20)
                    c.y() = std::stod(v) / 1e3;
                if (g == 40)
                    r = std::stod(v) / 1e3;
            }
            if (layer == "HOLES")
                dxf_holes.push_back(c);
            if (layer == "OUTLINE")
                dxf_outline = r;
        }
        QCOMPARE(dxf_holes.size(), std::size_t{6});
        for (int i = 0; i < 6; ++i)
            QVERIFY((dxf_holes[i] - joints.col(i).head<2>()).norm() < 1e-9);
        QVERIFY(std::abs(dxf_outline - radius) < 1e-9);

        // The assembly table: the home leg lengths of the inverse kinematics.
        const Vector6 home = legLengths(d, d.homePose());
        for (int i = 0; i < 6; ++i)
            QCOMPARE(sheet.assembly[i].home_length, home[i]);
    }

    void writesRefuseExistingFilesAndLeaveNoTemporaries() {
        const auto dir = std::filesystem::path(QDir::tempPath().toStdString()) / "test_exports_write";
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        const auto path = dir / "platform.stl";
        const Design d = tabletopDesign();
        const std::string stl = meshToStl(*platformMesh(d, d.homePose()).value, LengthUnit::Metre, d.name);
        QVERIFY(writeFileAtomically(path, stl, false).empty());
        QVERIFY(!writeFileAtomically(path, "other", false).empty()); // refused
        std::ifstream in(path, std::ios::binary);
        const std::string back((std::istreambuf_iterator<char>(in)), {});
        QVERIFY(back == stl); // binary bytes unchanged, the refusal left the file alone
        QVERIFY(writeFileAtomically(path, "other", true).empty());
        QCOMPARE(std::distance(std::filesystem::directory_iterator(dir), {}), 1L); // no temporary left
        std::filesystem::remove_all(dir);
    }
};

QTEST_APPLESS_MAIN(TestExports)
#include "test_exports.moc"
