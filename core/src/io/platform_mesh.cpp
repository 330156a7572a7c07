#include "stewart/io/platform_mesh.h"

#include "stewart/kinematics/inverse.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numbers>

namespace stewart {
namespace {

// Fractions of the larger mean joint-circle radius, and of the mean home leg length (the 3D view's sizes).
constexpr double kJointRadiusFraction = 0.032;
constexpr double kBodyRadiusFraction = 0.030;
constexpr double kRodToBody = 0.5;
constexpr double kBodyFraction = 0.55;
// The body never reaches further than this fraction of its leg; the rod starts this far along the body.
constexpr double kBodyMaxOfLeg = 0.92;
constexpr double kRodStartOfBody = 0.8;

// Two unit vectors u, w perpendicular to the unit vector n.
std::pair<Vector3, Vector3> perpendicular(const Vector3& n) {
    Vector3 u = n.cross(Vector3::UnitZ());
    if (u.norm() < 1e-9)
        u = n.cross(Vector3::UnitX());
    u.normalize();
    return {u, n.cross(u)};
}

// Turn every triangle of a convex part so that its normal points away from `centre` (inside the part).
void orientOutward(MeshPart& part, const Vector3& centre) {
    for (auto& t : part.triangles) {
        const Vector3& a = part.vertices[t[0]];
        const Vector3& b = part.vertices[t[1]];
        const Vector3& c = part.vertices[t[2]];
        const Vector3 normal = (b - a).cross(c - a);
        if (normal.dot((a + b + c) / 3.0 - centre) < 0.0)
            std::swap(t[1], t[2]);
    }
}

// A closed prism over a regular n-gon of circumradius r between the centres `a` and `b`; the ring's first
// vertex lies along `u`.
MeshPart prism(std::string name, const Vector3& a, const Vector3& b, double r, const Vector3& u,
               const Vector3& w, int n) {
    MeshPart part{std::move(name), {}, {}};
    part.vertices.reserve(2 * n + 2);
    for (const Vector3* end : {&a, &b}) {
        for (int k = 0; k < n; ++k) {
            const double theta = 2.0 * std::numbers::pi * k / n;
            part.vertices.push_back(*end + r * (std::cos(theta) * u + std::sin(theta) * w));
        }
    }
    const int ca = 2 * n;
    const int cb = 2 * n + 1;
    part.vertices.push_back(a);
    part.vertices.push_back(b);
    for (int k = 0; k < n; ++k) {
        const int k1 = (k + 1) % n;
        part.triangles.push_back({k, k1, n + k1});
        part.triangles.push_back({k, n + k1, n + k});
        part.triangles.push_back({ca, k1, k});
        part.triangles.push_back({cb, n + k, n + k1});
    }
    orientOutward(part, 0.5 * (a + b));
    return part;
}

MeshPart cylinder(std::string name, const Vector3& a, const Vector3& b, double r, int n) {
    const Vector3 axis = b - a;
    const Vector3 unit = axis.norm() > 0.0 ? Vector3(axis.normalized()) : Vector3::UnitZ();
    const auto [u, w] = perpendicular(unit);
    return prism(std::move(name), a, b, r, u, w, n);
}

// A UV sphere: poles on z, `bands` latitude bands, `n` longitudes.
MeshPart sphere(std::string name, const Vector3& centre, double r, int n, int bands) {
    MeshPart part{std::move(name), {}, {}};
    part.vertices.push_back(centre + r * Vector3::UnitZ());
    for (int j = 1; j < bands; ++j) {
        const double phi = std::numbers::pi * j / bands;
        for (int k = 0; k < n; ++k) {
            const double theta = 2.0 * std::numbers::pi * k / n;
            part.vertices.push_back(centre + r * Vector3(std::sin(phi) * std::cos(theta),
                                                         std::sin(phi) * std::sin(theta), std::cos(phi)));
        }
    }
    part.vertices.push_back(centre - r * Vector3::UnitZ());
    const int south = static_cast<int>(part.vertices.size()) - 1;
    auto ring = [n](int j, int k) { return 1 + (j - 1) * n + (k % n); };
    for (int k = 0; k < n; ++k) {
        part.triangles.push_back({0, ring(1, k), ring(1, k + 1)});
        part.triangles.push_back({south, ring(bands - 1, k + 1), ring(bands - 1, k)});
        for (int j = 1; j + 1 < bands; ++j) {
            part.triangles.push_back({ring(j, k), ring(j + 1, k), ring(j + 1, k + 1)});
            part.triangles.push_back({ring(j, k), ring(j + 1, k + 1), ring(j, k + 1)});
        }
    }
    orientOutward(part, centre);
    return part;
}

std::string legName(const char* what, int i, const char* suffix = "") {
    return std::string(what) + "_" + std::to_string(i + 1) + suffix;
}

} // namespace

double jointCircleRadius(const Joints& joints) {
    double sum = 0.0;
    for (int i = 0; i < kLegCount; ++i)
        sum += joints.col(i).head<2>().norm();
    return sum / kLegCount;
}

PartSizes partSizes(const Design& design) {
    PartSizes sizes;
    const double s =
        std::max({jointCircleRadius(design.base_joints), jointCircleRadius(design.platform_joints), 1e-9});
    sizes.joint_radius = kJointRadiusFraction * s;
    const double d = design.limits.leg_diameter;
    sizes.body_radius = std::isfinite(d) && d > 0.0 ? 0.5 * d : kBodyRadiusFraction * s;
    sizes.rod_radius = kRodToBody * sizes.body_radius;
    LegState home;
    inverseKinematics(design, design.homePose(), home);
    const double mean_home = home.lengths.allFinite() ? home.lengths.mean() : design.home_height;
    sizes.body_length = kBodyFraction * mean_home;
    sizes.base_plate_radius = plateRadius(design.plates.base, design.base_joints);
    sizes.platform_plate_radius = plateRadius(design.plates.platform, design.platform_joints);
    return sizes;
}

LegSegments legSegments(const PartSizes& sizes, const Vector3& b, const Vector3& p) {
    const Vector3 l = p - b;
    const double length = l.norm();
    const Vector3 n = length > 0.0 ? Vector3(l / length) : Vector3::UnitZ();
    const double body_length = std::min(sizes.body_length, kBodyMaxOfLeg * length);
    return {b, b + body_length * n, b + kRodStartOfBody * body_length * n, p};
}

Result<std::vector<MeshPart>> platformMesh(const Design& design, const Pose& pose,
                                           const MeshResolution& resolution) {
    Result<std::vector<MeshPart>> result;
    if (!isFinite(pose)) {
        result.problems.push_back({"", "pose", "every pose coordinate must be finite"});
        return result;
    }
    const int n = std::max(3, resolution.circle_segments);
    const int bands = std::max(2, resolution.sphere_bands);
    LegState legs;
    inverseKinematics(design, pose, legs);
    for (int i = 0; i < kLegCount; ++i) {
        if (!(legs.lengths[i] > 0.0)) {
            result.problems.push_back({"", "pose",
                                       "leg " + std::to_string(i + 1) +
                                           " has zero length at this pose; no solid can be drawn for it"});
        }
    }
    if (!result.problems.empty())
        return result;

    const PartSizes sizes = partSizes(design);
    const Matrix3 r = pose.rotation();
    const Vector3 t(pose.x, pose.y, pose.z);
    std::vector<MeshPart> parts;
    parts.reserve(2 + 4 * kLegCount);
    // The base plate's top face at z = 0 of B, the top plate's bottom face at z = 0 of P.
    const double tb = design.plates.base.thickness;
    const double tp = design.plates.platform.thickness;
    parts.push_back(prism("base_plate", Vector3(0, 0, -tb), Vector3::Zero(), sizes.base_plate_radius,
                          Vector3::UnitX(), Vector3::UnitY(), n));
    parts.push_back(prism("platform_plate", t, t + r * Vector3(0, 0, tp), sizes.platform_plate_radius,
                          r.col(0), r.col(1), n));
    for (int i = 0; i < kLegCount; ++i) {
        const Vector3 b = design.base_joints.col(i);
        const Vector3 p = legs.platform_joints_in_base.col(i);
        const LegSegments s = legSegments(sizes, b, p);
        parts.push_back(cylinder(legName("leg", i, "_body"), s.body_start, s.body_end, sizes.body_radius, n));
        parts.push_back(cylinder(legName("leg", i, "_rod"), s.rod_start, s.rod_end, sizes.rod_radius, n));
    }
    for (int i = 0; i < kLegCount; ++i)
        parts.push_back(
            sphere(legName("base_joint", i), design.base_joints.col(i), sizes.joint_radius, n, bands));
    for (int i = 0; i < kLegCount; ++i)
        parts.push_back(sphere(legName("platform_joint", i), legs.platform_joints_in_base.col(i),
                               sizes.joint_radius, n, bands));
    result.value = std::move(parts);
    return result;
}

double unitsPerMetre(LengthUnit unit) {
    return unit == LengthUnit::Millimetre ? 1000.0 : 1.0;
}

std::string meshToStl(const std::vector<MeshPart>& parts, LengthUnit unit, std::string_view design_name) {
    static_assert(std::endian::native == std::endian::little, "STL is little-endian");
    static_assert(sizeof(float) == 4);
    std::size_t count = 0;
    for (const MeshPart& part : parts)
        count += part.triangles.size();
    std::string out;
    out.reserve(84 + 50 * count);
    std::string header = "stewart-designer STL; units: " + std::string(enumName(unit)) + "; " +
                         std::to_string(parts.size()) + " parts; design: " + std::string(design_name);
    header.resize(80, ' ');
    out += header;
    const auto n32 = static_cast<std::uint32_t>(count);
    out.append(reinterpret_cast<const char*>(&n32), 4);
    const double scale = unitsPerMetre(unit);
    auto put = [&out](const Vector3& v) {
        const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
        out.append(reinterpret_cast<const char*>(f), sizeof f);
    };
    for (const MeshPart& part : parts) {
        for (const auto& t : part.triangles) {
            const Vector3 a = scale * part.vertices[t[0]];
            const Vector3 b = scale * part.vertices[t[1]];
            const Vector3 c = scale * part.vertices[t[2]];
            Vector3 normal = (b - a).cross(c - a);
            normal = normal.norm() > 0.0 ? Vector3(normal.normalized()) : Vector3::Zero();
            put(normal);
            put(a);
            put(b);
            put(c);
            out.append(2, '\0');
        }
    }
    return out;
}

std::string meshToObj(const std::vector<MeshPart>& parts, LengthUnit unit, std::string_view design_name) {
    std::string out;
    out += "# stewart-designer OBJ of design: " + std::string(design_name) + "\n";
    out += "# units: " + std::string(unit == LengthUnit::Metre ? "m (metres)" : "mm (millimetres)") +
           "; frame: base B (z up); one group per part, faces counter-clockwise seen from outside\n";
    const double scale = unitsPerMetre(unit);
    char line[128];
    int base = 1;
    for (const MeshPart& part : parts) {
        out += "g " + part.name + "\n";
        for (const Vector3& v : part.vertices) {
            const int k = std::snprintf(line, sizeof line, "v %.12g %.12g %.12g\n", scale * v.x(),
                                        scale * v.y(), scale * v.z());
            out.append(line, static_cast<std::size_t>(k));
        }
        for (const auto& t : part.triangles) {
            const int k =
                std::snprintf(line, sizeof line, "f %d %d %d\n", base + t[0], base + t[1], base + t[2]);
            out.append(line, static_cast<std::size_t>(k));
        }
        base += static_cast<int>(part.vertices.size());
    }
    return out;
}

} // namespace stewart
