#pragma once
//! Manufacturing sheets of the plates, SVG and DXF at 1:1 in millimetres (docs/exports.md).
//!
//! A sheet shows one plate seen from its joint face: the outline, every joint hole at its joint centre
//! (numbered as the study's b_i or a_i), the datum (the plate centre, the plate's x axis), a coordinate table
//! of the holes, and the assembly table (home leg lengths and the angles between each leg and the plate
//! normals at the home pose). The hole positions are written with 1 nm resolution.

#include "stewart/model/design.h"
#include "stewart/support/enum_names.h"

#include <array>
#include <string>

namespace stewart {

//! Which plate a sheet is of.
enum class PlateSide { Base, Platform };
inline constexpr EnumName<PlateSide> kPlateSideNames[]{{PlateSide::Base, "base"},
                                                       {PlateSide::Platform, "platform"}};
constexpr std::span<const EnumName<PlateSide>> enumNames(PlateSide) {
    return kPlateSideNames;
}

//! One joint hole, in the plate's frame (B for the base, P for the top plate) [m].
struct SheetHole {
    int joint = 1;    //!< i = 1..6
    Vector3 position; //!< b_i or a_i [m]; z is the joint centre's height above the joint face
};

//! One leg at the home pose.
struct AssemblyRow {
    int leg = 1;                       //!< i = 1..6
    double home_length = 0.0;          //!< ℓ_i at the home pose [m]
    double base_joint_angle = 0.0;     //!< angle between the leg and the base normal [rad]
    double platform_joint_angle = 0.0; //!< angle between the leg and the top plate's normal [rad]
};

//! What a sheet shows.
struct PlateSheet {
    PlateSide side = PlateSide::Base;
    std::string design_name;
    double radius = 0.0;    //!< outline radius [m] (plateRadius)
    double thickness = 0.0; //!< plate thickness [m]
    double mark_radius =
        0.0; //!< radius of a hole's mark [m]: the joint sphere's, at most 40 % of the closest holes' distance
    std::array<SheetHole, 6> holes;
    std::array<AssemblyRow, 6> assembly;
};

//! The sheet of one plate of `design`.
PlateSheet plateSheet(const Design& design, PlateSide side);

//! "Base plate of NAME" or "Top plate of NAME": the first line of the tables and the title of the SVG and
//! PDF.
std::string plateSheetTitle(const PlateSheet& sheet);

//! SVG, width and height in mm, one user unit = 1 mm. The holes are `<circle class="hole" data-joint="i">`
//! whose cx, cy are the joint's x, y in the plate frame [mm] (inside a group whose transform puts the plate
//! centre on the page and y up); the outline is `<circle class="outline">`.
std::string plateSheetSvg(const PlateSheet& sheet);

//! DXF R12 (AC1009) ASCII in mm, the plate centre at the drawing's origin and its x axis along X: layer
//! OUTLINE (the outline circle), HOLES (a CIRCLE per hole centred on its joint), DATUM (the axes), TEXT (the
//! tables and labels).
std::string plateSheetDxf(const PlateSheet& sheet);

} // namespace stewart
