#pragma once
//! The parameter table: one row per scalar value a user can set in a design. It is the one source of truth
//! for
//! - validation (`validate` in validation.h checks every row's range, then the cross-field rules;
//! `setParameter`),
//! - the design file (which keys exist, which are required, their defaults; io/design_file.h),
//! - the GUI (one slider and spin box per row, grouped by `group`, in display units),
//! - the command line (`map` axes are row names),
//! - docs/design-file.md (its key table is checked against this one by tests/core/test_parameters).
//! A new parameter is one row here (plus its field in Design). A vector value is one row per component, with
//! the component's index in the JSON path (`payload.center_of_mass[0]`); a symmetric matrix one row per entry
//! of its diagonal and upper triangle (`payload.inertia[0][1]`; set writes both [i][j] and [j][i]), which the
//! file spells as the diagonal alone (a vector) when the rest is 0, else as the whole matrix.
//!
//! Every row's value is a double through `get`/`set`; `type` says which doubles are meaningful and how the
//! design file spells them: a real number, an integer, a boolean (0 or 1, JSON true/false) or a choice (the
//! index into `choices`, JSON the name). An `optional` row may be absent, which means "ideal" (its `note`
//! says what that is): `present` tells, `clear` makes it absent, `set` makes it present; `get` of an absent
//! row returns `default_value`. Validation skips absent rows and the writer leaves their keys out.

#include "stewart/model/design.h"

#include <limits>
#include <optional>
#include <span>
#include <string_view>

namespace stewart {

//! What kind of value a parameter row holds (see the header comment).
enum class ParameterType { Real, Integer, Boolean, Choice };

struct ParameterSpec {
    std::string_view name;          //!< identifier used on the command line (`base_radius`)
    std::string_view json_path;     //!< where it lives in the design file (`geometry.base_radius`, `a.b[0]`)
    std::string_view group;         //!< GUI group and docs section (`Geometry`, `Limits`, `Payload`, ...)
    std::string_view label;         //!< short human label (`Base radius r_b`)
    std::string_view si_unit;       //!< SI unit of the stored value (`m`, `rad`, `kg`, ...; "" unitless)
    std::string_view display_unit;  //!< engineering unit shown to people (`mm`, `deg`, ...)
    double display_scale = 1.0;     //!< display value = SI value × display_scale
    double minimum = 0.0;           //!< smallest valid value [SI]
    bool minimum_exclusive = false; //!< true: the value must be strictly greater than `minimum`
    double maximum = std::numeric_limits<double>::infinity(); //!< largest valid value [SI]
    bool maximum_exclusive = false; //!< true: the value must be strictly less than `maximum`
    double slider_minimum = 0.0;    //!< slider range, within the valid range [SI]
    double slider_maximum = 0.0;    //!< [SI]
    double step = 0.0;              //!< slider and spin-box step [SI]
    int display_decimals = 2;       //!< decimals shown in display units
    double default_value = 0.0;     //!< value in a new design and when the file omits the key [SI]
    bool required = false;       //!< a design file must give it (when the row applies to its geometry kind)
    bool symmetric_only = false; //!< only meaningful for a symmetric geometry
    std::string_view tooltip;    //!< one sentence for people, naming the study's symbol
    std::string_view note = {};  //!< more on what is valid, for docs/design-file.md ("" when none)
    double (*get)(const Design&) = nullptr;
    void (*set)(Design&, double) = nullptr;
    ParameterType type = ParameterType::Real;       //!< Integer/Boolean/Choice values are whole numbers
    std::span<const std::string_view> choices = {}; //!< Choice: the names, by index (file and CLI spelling)
    bool optional = false;                    //!< may be absent (= ideal); then present and clear are set
    bool (*present)(const Design&) = nullptr; //!< optional rows: true when the design has a value
    void (*clear)(Design&) = nullptr;         //!< optional rows: make the value absent
};

//! True when the row has a value in `design` (always, for a row that is not optional).
bool isPresent(const ParameterSpec& spec, const Design& design);

//! The name of choice `value` of a Choice row, or "" when out of range.
std::string_view choiceName(const ParameterSpec& spec, double value);

//! The index of the choice named `name` of a Choice row, or nullopt.
std::optional<double> choiceValue(const ParameterSpec& spec, std::string_view name);

//! The row's value for people and messages: a number, `true`/`false`, a choice's name, or `absent`.
std::string describeValue(const ParameterSpec& spec, const Design& design);

//! All design parameters, in display order.
std::span<const ParameterSpec> designParameters();

//! The row named `name` (or with json_path `name`), or nullptr.
const ParameterSpec* findParameter(std::string_view name);

//! True when the row applies to a design of geometry `kind` (symmetric-only rows do not apply to general).
bool appliesTo(const ParameterSpec& spec, GeometryKind kind);

//! A problem if `value` is outside the row's valid range or not finite, else nullopt. The message names the
//! bound with its unit and the value: "must be > 0 m, got -0.3".
std::optional<Problem> checkParameter(const ParameterSpec& spec, double value);

//! The row's valid range for people: "> 0", ">= 0", "(-1.047197551, 1.047197551)", "(0, 3.141592654]".
std::string describeRange(const ParameterSpec& spec);

} // namespace stewart
