#include "stewart/dynamics/moving_body.h"

#include <numbers>

namespace stewart::dynamics {

RigidBody discBody(double radius, double thickness, double density) {
    RigidBody body;
    body.mass = density * std::numbers::pi * radius * radius * thickness;
    body.center_of_mass = Vector3(0.0, 0.0, 0.5 * thickness);
    const double across = body.mass * (3.0 * radius * radius + thickness * thickness) / 12.0;
    body.inertia = Vector3(across, across, 0.5 * body.mass * radius * radius).asDiagonal();
    return body;
}

RigidBody combine(const RigidBody& a, const RigidBody& b) {
    RigidBody c;
    c.mass = a.mass + b.mass;
    if (c.mass <= 0.0)
        return c;
    c.center_of_mass = (a.mass * a.center_of_mass + b.mass * b.center_of_mass) / c.mass;
    auto moved = [&](const RigidBody& body) {
        const Vector3 d = body.center_of_mass - c.center_of_mass;
        return Matrix3(body.inertia +
                       body.mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
    };
    c.inertia = moved(a) + moved(b);
    return c;
}

RigidBody payloadBody(const Payload& payload) {
    return {payload.mass, payload.center_of_mass, payload.inertia};
}

std::optional<RigidBody> platformPlateBody(const Design& design) {
    const Plate& plate = design.plates.platform;
    if (!plate.density)
        return std::nullopt;
    return discBody(plateRadius(plate, design.platform_joints), plate.thickness, *plate.density);
}

RigidBody movingBody(const Design& design) {
    const RigidBody payload = payloadBody(design.payload);
    const auto plate = platformPlateBody(design);
    return plate ? combine(payload, *plate) : payload;
}

} // namespace stewart::dynamics
