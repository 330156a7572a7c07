#pragma once
//! The variables of a geometry optimisation: real rows of the parameter table (parameters.h) by name, and,
//! for a general design, the coordinates of its joints, each with bounds [SI].
//!
//! Joint coordinate names: `base_joint_I_C` and `platform_joint_I_C`, I = 1..6 (the study's numbering),
//! C = x, y or z [m] (b_i in B, a_i in P). With `keep_symmetry`, a plate whose joints are varied keeps the
//! three-fold symmetry of the study's layout: joints 3, 4 are joints 1, 2 turned by 120° about z, joints 5, 6
//! by 240° (γ_{i+2} = γ_i + 2π/3 on both plates), so only joints 1 and 2 may be named.

#include "stewart/model/parameters.h"
#include "stewart/support/problems.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stewart::optimisation {

//! One variable and its bounds.
struct Variable {
    std::string name;                         //!< the parameter's name or a joint coordinate's name
    const ParameterSpec* parameter = nullptr; //!< the parameter table row; nullptr for a joint coordinate
    bool platform = false;                    //!< joint coordinate: a platform joint a_i (else base b_i)
    int joint = 0;                            //!< joint coordinate: 0..5 (joint I = joint + 1)
    int axis = 0;                             //!< joint coordinate: 0, 1, 2 = x, y, z
    double minimum = 0.0;                     //!< lower bound [SI unit of the variable]
    double maximum = 0.0;                     //!< upper bound [SI unit of the variable]

    //! SI unit: the row's, or `m` for a joint coordinate.
    [[nodiscard]] std::string_view unit() const;
    //! The variable's value in `design` [SI].
    [[nodiscard]] double get(const Design& design) const;
};

//! A variable from its name and optional bounds [SI]. Without bounds: a parameter row's slider range
//! (widened to hold the design's value), a joint coordinate ± max(0.05 m, half the plate's largest joint
//! radius) about its value. Problems name the variable and the value: an unknown name, a row that is not a
//! real number or does not apply to the design's geometry, a joint coordinate of a symmetric design or (with
//! keep_symmetry) of joints 3..6, a bound that is not finite or outside the row's valid range, minimum ≥
//! maximum, or the design's value outside the bounds.
Result<Variable> makeVariable(const Design& design, std::string_view name, std::optional<double> minimum,
                              std::optional<double> maximum, bool keep_symmetry);

//! Every name `makeVariable` accepts for `design`: the real rows that apply, then (general designs) the
//! joint coordinates.
std::vector<std::string> variableNames(const Design& design, bool keep_symmetry);

//! Set `variables` to `values` [SI] in `design` (joints updated; with keep_symmetry the varied plates made
//! three-fold symmetric from joints 1 and 2). Returns the first problem of the resulting design (a value out
//! of its row's range, the cross-field rules of validate) and then leaves `design` partly changed.
std::optional<Problem> applyVariables(Design& design, const std::vector<Variable>& variables,
                                      const std::vector<double>& values, bool keep_symmetry);

} // namespace stewart::optimisation
