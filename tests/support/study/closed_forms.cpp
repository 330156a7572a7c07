#include "stewart/study/closed_forms.h"

#include <cmath>
#include <numbers>

namespace stewart::study {

using std::numbers::pi;

double detWeightedJacobian(double ra, double rb, double s, double z, double w) {
    const double numerator =
        27.0 * ra * ra * ra * rb * rb * rb * z * z * z * (3.0 * std::cos(s + pi / 6.0) - std::sin(3.0 * s));
    const double d = ra * ra + rb * rb + z * z - 2.0 * ra * rb * std::sin(s + pi / 6.0);
    return numerator / (2.0 * w * w * w * d * d * d);
}

Optimum optimumAsStated(double z) {
    Optimum o;
    o.base_radius = std::sqrt(1.0 + z * z);
    const double sqrt3 = std::sqrt(3.0);
    if (z == sqrt3) {
        o.half_angle_sum = 0.0;
        return o;
    }
    const double c = std::min(1.0, (1.0 + sqrt3 * z) / (2.0 * std::sqrt(1.0 + z * z)));
    o.half_angle_sum = (z > sqrt3 ? 1.0 : -1.0) * std::acos(c);
    return o;
}

Optimum optimum(double z) {
    // The maximum of the study's |det J'| (and of NLopt's numerical one): the mirror image of the stated
    // branch (tests/core/test_study.cpp, docs/design-study-notes.md).
    return Optimum{std::sqrt(1.0 + z * z), pi / 3.0 - std::atan(z)};
}

Eigen::Matrix<double, 6, 3> forcePseudoinverseAsPrinted() {
    const double a = 1.0 / std::sqrt(6.0), b = 1.0 / (3.0 * std::sqrt(2.0)), c = std::sqrt(2.0) / 3.0;
    Eigen::Matrix<double, 6, 3> m;
    m << 0, -c, b, //
        -a, -b, b, //
        a, b, b,   //
        a, -b, b,  //
        -a, b, b,  //
        0, c, b;
    return m;
}

Eigen::Matrix<double, 6, 3> torquePseudoinverseAsPrinted(double ra) {
    const double a = 1.0 / std::sqrt(6.0), b = 1.0 / (3.0 * std::sqrt(2.0)), c = std::sqrt(2.0) / 3.0;
    Eigen::Matrix<double, 6, 3> m;
    m << 0, c, b,   //
        -a, -b, -b, //
        -a, b, b,   //
        a, -b, -b,  //
        a, b, b,    //
        0, c, -b;
    return m / ra;
}

double peakRowSum() {
    return (2.0 + std::sqrt(3.0)) / (3.0 * std::sqrt(2.0));
}

} // namespace stewart::study
