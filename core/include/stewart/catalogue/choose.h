#pragma once
//! Choosing a catalogue entry: its figures written into the design's rows and the choice recorded in
//! `Design::components` (docs/catalogue.md "Writing the choice"). For a class with ranges, the conservative
//! end of each figure is written.
//!   actuators: struts.stiffness = stiffness (low end; in series with two of the chosen joint's
//!              axial_stiffness when one is chosen), struts.force_max = the force figure the verdict uses
//!              (low end; a piezo stepper's at 50 %), struts.actuator_bandwidth = bandwidth (low end),
//!              struts.upper.mass = moving_mass (high end). struts.damping is kept (no source gives it).
//!   joints:    limits.joint_angle_max = angle_max (low end); struts.stiffness in series as above when an
//!              actuator is chosen.
//!   sensors:   (length sensors only) sensors.leg_length.resolution = resolution (high end),
//!              sensors.leg_length.noise_rms = noise_rms or noise_density √B, B = min(bandwidth, f_req).
//!   materials: plates.platform.density = density (high end), so the plate joins the moving body.
//! A figure the entry does not give leaves its row as it was; every written value is checked against its
//! parameter row.
#include "stewart/catalogue/catalogue.h"
#include "stewart/model/design.h"

#include <string>
#include <vector>

namespace stewart::catalogue {

//! A design with an entry chosen, and what changed.
struct AppliedChoice {
    Design design;
    std::vector<std::string> changes; //!< "struts.stiffness = 1.08e+08 N/m (stiffness)", one per row written
};

//! `design` with `entry` chosen. `catalogue` resolves the other chosen entries (series stiffness). Problems:
//! a written value outside its row's range (named by row and entry), or a design that no longer validates.
Result<AppliedChoice> applyChoice(const Design& design, const Entry& entry, const Catalogue& catalogue);

} // namespace stewart::catalogue
