#pragma once

// When an estimate of the leg's mass is a measurement (docs/leg-mass.md): the session weighs the
// leg in its weighing phase; what it reports is that estimate with its 95 % band, theta +- 1.96
// sigma, and only if the band is at most the larger of bandLimitKg and bandLimitShare of the mass.
// A band wider than that, or no band at all, is "not measured": never a number that only the prior
// or an estimator that never solved gave.

#include <optional>

namespace genu::clinical {

struct LegMassMeasurementRule {
    double coverage = 1.96; // half-width of the band in standard deviations (95 %)
    double bandLimitKg = 0.5;
    double bandLimitShare = 0.15;

    // The band's half-width (kg) for a standard deviation.
    double band(double sigmaKg) const noexcept { return coverage * sigmaKg; }
    // The widest band a measurement of this mass may have (kg).
    double bandLimit(double massKg) const noexcept
    {
        const double share = bandLimitShare * (massKg < 0.0 ? -massKg : massKg);
        return share > bandLimitKg ? share : bandLimitKg;
    }
    bool measured(double massKg, double sigmaKg) const noexcept
    {
        return sigmaKg > 0.0 && band(sigmaKg) <= bandLimit(massKg);
    }
};

} // namespace genu::clinical
