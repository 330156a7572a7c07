#pragma once
//! Validation of a design: every row of the parameter table within its range (parameters.h), then the rules
//! that involve several fields (coincident joints, non-finite general joints, leg-length limits in order).
//! Problems name the design-file JSON path and the offending value.

#include "stewart/model/parameters.h"

namespace stewart {

//! Every problem with the design (non-finite or out-of-range values, non-positive radii, coincident
//! joints, limits in the wrong order); empty when it is valid. Paths are design-file JSON paths.
Problems validate(const Design& design);

//! A symmetric design with the other fields at their defaults (Table 1 payload and requirements).
Result<Design> makeSymmetricDesign(const SymmetricGeometry& geometry, double home_height,
                                   double weighting_length);
//! A general design from six base joints (in B) and six platform joints (in P) [m].
Result<Design> makeGeneralDesign(const Joints& base_joints, const Joints& platform_joints, double home_height,
                                 double weighting_length);

//! Set parameter `spec` of `design` to `value` [SI], updating derived joints. Returns the problem and leaves
//! the design unchanged when the value is invalid (out of range, or a symmetric-only parameter of a general
//! design).
std::optional<Problem> setParameter(Design& design, const ParameterSpec& spec, double value);

//! Which plate a joint is on: the base (b_i, in B) or the platform (a_i, in P).
enum class JointSide { Base, Platform };

//! Set coordinate `axis` (0 x, 1 y, 2 z) of joint `leg` (0..5, the study's joint leg + 1) on `side` of a
//! general design to `value` [m; in B for the base, in P for the platform]. Returns every problem (the path
//! `geometry.base_joints[leg][axis]` or `geometry.platform_joints[leg][axis]` and the value: no such
//! coordinate, a symmetric design, a non-finite value, or the design `validate` refuses, such as coincident
//! joints) and leaves the design unchanged; empty when it was set.
Problems setJointCoordinate(Design& design, JointSide side, int leg, int axis, double value);

} // namespace stewart
