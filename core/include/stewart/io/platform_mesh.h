#pragma once
//! The assembled platform as triangle meshes, for STL and OBJ export (docs/exports.md).
//!
//! The same solids the 3D view draws: two plates (discs through the outermost joint plus the rim, with their
//! thickness; the joints on the base plate's top face and the top plate's bottom face), each leg as an
//! actuator body fixed to its base joint and a rod sliding out of it to the platform joint, and each joint
//! as a sphere. Every part is its own closed (watertight) mesh with outward-facing triangles; parts overlap
//! where they touch (a rod inside its body, a leg inside its joints), as in the view. Coordinates in B [m].

#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"
#include "stewart/support/problems.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace stewart {

//! Sizes of the drawn and exported parts of a design [m] (the 3D view and the mesh use the same).
struct PartSizes {
    double joint_radius =
        0.0; //!< radius of a joint's sphere [m]: 3.2 % of the larger mean joint-circle radius
    //! radius of an actuator body [m]: half of limits.leg_diameter when given (what touches on screen
    //! touches), else 3 % of the larger mean joint-circle radius
    double body_radius = 0.0;
    double rod_radius = 0.0;            //!< radius of a rod [m]: half the body's
    double body_length = 0.0;           //!< actuator body length [m]: 55 % of the mean home leg length
    double base_plate_radius = 0.0;     //!< outline radius of the base plate [m] (plateRadius)
    double platform_plate_radius = 0.0; //!< outline radius of the top plate [m] (plateRadius)
};

//! The part sizes of `design`.
PartSizes partSizes(const Design& design);

//! Mean distance of the joints from their plate's z axis [m].
double jointCircleRadius(const Joints& joints);

//! Where a leg's body and rod lie for a leg from base joint `b` to platform joint `p` (in B [m]): the body
//! from b along the leg for min(body_length, 92 % of the leg), the rod from 80 % of the body's length to p.
struct LegSegments {
    Vector3 body_start, body_end, rod_start, rod_end;
};
LegSegments legSegments(const PartSizes& sizes, const Vector3& b, const Vector3& p);

//! One closed triangle mesh; triangles wind counter-clockwise seen from outside.
struct MeshPart {
    std::string name; //!< "base_plate", "platform_plate", "leg_1_body", "leg_1_rod", "base_joint_1", ...
    std::vector<Vector3> vertices;             //!< in B [m]
    std::vector<std::array<int, 3>> triangles; //!< indices into vertices
};

//! Tessellation: the number of facets around a circle (plates, bodies, rods, and a sphere's longitudes) and
//! of a sphere's latitude bands.
struct MeshResolution {
    int circle_segments = 96;
    int sphere_bands = 12;
};

//! The platform at `pose` as meshes: base plate, top plate, then per leg i its body and rod, then the base
//! and platform joints. A problem (naming the pose) when the pose is not finite or a leg has zero length.
Result<std::vector<MeshPart>> platformMesh(const Design& design, const Pose& pose,
                                           const MeshResolution& resolution = {});

//! The length unit a file is written in.
enum class LengthUnit { Metre, Millimetre };
inline constexpr EnumName<LengthUnit> kLengthUnitNames[]{{LengthUnit::Metre, "m"},
                                                         {LengthUnit::Millimetre, "mm"}};
constexpr std::span<const EnumName<LengthUnit>> enumNames(LengthUnit) {
    return kLengthUnitNames;
}
//! File units per metre: 1 for m, 1000 for mm.
double unitsPerMetre(LengthUnit unit);

//! Binary STL of all parts, one solid: an 80-byte header naming the program, the design, the unit and the
//! parts, then the triangles (normals from the winding) in `unit`, as little-endian float32.
std::string meshToStl(const std::vector<MeshPart>& parts, LengthUnit unit, std::string_view design_name);

//! Wavefront OBJ, one group (`g`) per part, vertices with 12 significant digits in `unit` (stated in the
//! leading comment), faces counter-clockwise from outside.
std::string meshToObj(const std::vector<MeshPart>& parts, LengthUnit unit, std::string_view design_name);

} // namespace stewart
