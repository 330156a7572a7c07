#pragma once
//! The units a catalogue figure may be written in and their factors to SI (docs/catalogue.md "Units the
//! reader accepts"). Spelled exactly; `µ` as U+00B5 or U+03BC, `·` as U+00B7 or `*`, `√Hz` as `sqrt(Hz)`.
#include <optional>
#include <string>
#include <string_view>

namespace stewart::catalogue {

//! What a figure measures; fixes the SI unit it is stored in.
enum class Dimension {
    Length,                   //!< m
    Angle,                    //!< rad
    Force,                    //!< N
    Torque,                   //!< N·m
    Stiffness,                //!< N/m
    AngularStiffness,         //!< N·m/rad
    Frequency,                //!< Hz
    Speed,                    //!< m/s
    AngularRate,              //!< rad/s
    Acceleration,             //!< m/s²
    Mass,                     //!< kg
    Density,                  //!< kg/m³
    Pressure,                 //!< Pa
    ThermalExpansion,         //!< 1/K
    Strain,                   //!< 1
    Voltage,                  //!< V
    Capacitance,              //!< F
    Flow,                     //!< m³/s
    LengthNoiseDensity,       //!< m/√Hz
    AngleNoiseDensity,        //!< rad/√Hz
    RateNoiseDensity,         //!< rad/s/√Hz
    AccelerationNoiseDensity, //!< m/s²/√Hz
    Sensitivity,              //!< V/(m/s²)
    Dimensionless,            //!< 1
};

//! A unit: its dimension and the factor that turns a value in it into SI.
struct Unit {
    Dimension dimension;
    double to_si;
};

//! The unit spelled `name`, or nullopt when it is not accepted.
std::optional<Unit> findUnit(std::string_view name);

//! The SI unit of a dimension ("m", "N/m", "1", ...).
std::string_view siUnit(Dimension dimension);

//! A dimension for people ("a length", "a stiffness").
std::string_view dimensionName(Dimension dimension);

//! The accepted units of a dimension for messages: "m, mm, µm, nm, pm, in".
std::string unitList(Dimension dimension);

} // namespace stewart::catalogue
