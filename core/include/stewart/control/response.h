#pragma once
//! The linearised closed loop (docs/dynamics.md): plant M δ̈ + D δ̇ + K δ = Jᵀ f + w (dynamics/modes.h), one
//! PID per leg (control/pid.h), actuator lag when set.
//! - Closed-loop poles: eigenvalues of the state matrix (δ, v, integrators, derivative filters, actuator lag;
//!   a digital controller as its analog prototype with a first-order Padé delay of (delay + ½) samples, the
//!   zero-order hold's half sample included).
//! - Frequency responses, with Z(ω) = K + jω D − ω² M + Jᵀ C_y(ω) J:
//!   reference → pose  Z⁻¹ Jᵀ C_r J;  base motion → platform motion  Z⁻¹ Jᵀ (k + jω c + C_y) J_b
//!   (J_b: rows [n_iᵀ, (b_i × n_i)ᵀ], the legs' shortening rate per base twist);  wrench → pose  Z⁻¹.
//!   The digital controller enters through its exact frequency response (controllerResponse, pid.h).
//! - −3 dB bandwidth per axis: the first frequency at which |T_kk| falls below 1/√2 of its value at the
//! lowest
//!   frequency (interpolated in log frequency); nullopt when it does not within the range.

#include "stewart/dynamics/modes.h"

#include <complex>
#include <vector>

namespace stewart::control {

struct Pole {
    std::complex<double> value; //!< λ [rad/s]
    double frequency = 0;       //!< |λ|/2π [Hz]
    double damping_ratio = 0;   //!< −Re λ/|λ| (negative: unstable) [unitless]
};

//! The closed loop's poles at the linear model's pose, one per complex pair (Im λ ≥ 0), by frequency.
std::vector<Pole> closedLoopPoles(const Design& design, const dynamics::LinearModel& model);

//! A problem naming the gains when a closed-loop pole has Re λ > 0.
std::optional<Problem> checkClosedLoopStable(const Design& design, const dynamics::LinearModel& model);

enum class ResponseKind { Reference, Transmissibility, Compliance };
inline constexpr EnumName<ResponseKind> kResponseKindNames[]{
    {ResponseKind::Reference, "reference"},
    {ResponseKind::Transmissibility, "transmissibility"},
    {ResponseKind::Compliance, "compliance"}};
constexpr std::span<const EnumName<ResponseKind>> enumNames(ResponseKind) {
    return kResponseKindNames;
}

struct FrequencyResponse {
    ResponseKind kind = ResponseKind::Reference;
    std::vector<double> frequency; //!< [Hz], log-spaced
    std::vector<Vector6>
        magnitude; //!< |T_kk| per axis (reference, transmissibility: unitless; compliance m/N, rad/(N m))
    std::vector<Vector6> phase;                       //!< arg T_kk [rad]
    std::vector<Matrix6> full_magnitude;              //!< |T| (all 36 entries)
    std::array<std::optional<double>, 6> bandwidth{}; //!< −3 dB per axis [Hz] (reference kind)
    bool meets_bandwidth_requirement = false;         //!< every axis's bandwidth ≥ requirements.bandwidth
};

//! A band of frequencies [Hz].
struct FrequencyRange {
    double from = 0; //!< lowest frequency [Hz]
    double to = 0;   //!< highest frequency [Hz]
};

//! The frequencies of a response unless asked otherwise (the GUI's Bode plot, the report's Bode plots,
//! `stewart-cli response`): 1 Hz to 10 kHz.
inline constexpr FrequencyRange kDefaultResponseRange{.from = 1.0, .to = 1e4};

//! `points` frequencies from `from` to `to` [Hz] (log-spaced).
FrequencyResponse frequencyResponse(const Design& design, const dynamics::LinearModel& model,
                                    ResponseKind kind, double from, double to, int points);

//! The reference response T(ω) = Z⁻¹ Jᵀ C_r J at one frequency [Hz] (used by tuning and the benchmarks).
Eigen::Matrix<std::complex<double>, 6, 6>
referenceResponse(const Design& design, const dynamics::LinearModel& model, double frequency);

} // namespace stewart::control
