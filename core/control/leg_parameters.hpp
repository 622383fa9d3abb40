#pragma once

// The patient's leg as the gravity model sees it. A rigid body fixed to the platform changes
// exactly the platform's four gravitational parameters of the paper's eq. 13 (m_m, mx_m, my_m,
// mz_m: its mass and the three first moments m c of its centre of mass c in M), so the leg's
// gravity at the actuators is K_P(q) phi_leg, with K_P the four platform columns of K_G. In pose
// coordinates the mass alone carries the vertical force and the first moments only the moments
// about y and the platform normal, which is why the mass comes out unbiased once the moments the
// motion excites are estimated beside it (docs/leg-mass.md).

#include "core/control/estimator.hpp"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>

namespace genu::control {

enum class LegParameter : std::uint8_t { Mass, FirstMomentX, FirstMomentY, FirstMomentZ };
inline constexpr int kLegParameterCount = 4;

// "mass", "first_moment_x", ... as the session summary names them.
const char* legParameterName(LegParameter p) noexcept;

// Which of the four a session estimates; the mass always, the moments where the motion excites
// them.
class LegParameterSet {
public:
    LegParameterSet() noexcept = default; // the mass only
    static LegParameterSet massOnly() noexcept { return LegParameterSet(1u); }
    static LegParameterSet all() noexcept { return LegParameterSet(0xFu); }

    bool contains(LegParameter p) const noexcept { return (bits_ & bit(p)) != 0; }
    LegParameterSet with(LegParameter p) const noexcept { return LegParameterSet(bits_ | bit(p)); }
    int size() const noexcept;
    // "mass+first_moment_x" (for records and messages).
    std::string text() const;
    bool operator==(const LegParameterSet&) const = default;

private:
    explicit LegParameterSet(unsigned bits) noexcept : bits_(bits | 1u) { }
    static unsigned bit(LegParameter p) noexcept { return 1u << static_cast<unsigned>(p); }
    unsigned bits_ = 1u;
};

// A leg as a point load: its mass (kg) and centre of mass in M (m).
struct LegLoad {
    double mass = 0.0;
    Eigen::Vector3d centreOfMass = Eigen::Vector3d::Zero();

    // (m, m cx, m cy, m cz): the leg's part of the platform's gravitational parameters (kg, kg m).
    Eigen::Vector4d parameters() const noexcept
    {
        Eigen::Vector4d p;
        p << mass, mass * centreOfMass;
        return p;
    }
};

// The estimators' bounds for the estimated leg parameters (in the set's order): a mass in
// [0, massMaxKg], each first moment within massMaxKg x reachM of the platform centre.
ParameterBounds legParameterBounds(LegParameterSet estimated, double massMaxKg, double reachM);

} // namespace genu::control
