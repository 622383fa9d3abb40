#pragma once

namespace genu::clinical {

// How the first estimated parameter (Phi_1 of the reduced model, the platform's first moment of
// mass mx31 + mx32 in kg m) maps to the patient's leg mass in kg. Phi_1 is linear in a mass resting
// on the platform, with a slope set by where the leg's centre of mass sits in the platform frame;
// offset is Phi_1 of the empty platform. The session runner computes it from the robot description
// and the leg model and records it with the session, so that the live view and the review agree.
struct LegMassScale {
    double offset = 0.0; // Phi_1 of the empty platform (kg m)
    double perKg = 1.0;  // d Phi_1 / d leg mass (m)

    double kilograms(double phi1) const noexcept { return (phi1 - offset) / perKg; }
    double kilogramsSigma(double phi1Sigma) const noexcept
    {
        return phi1Sigma / (perKg < 0.0 ? -perKg : perKg);
    }
};

} // namespace genu::clinical
