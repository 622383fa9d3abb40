#pragma once

// Axis ticks people read: steps of 1, 2 or 5 times a power of ten, at multiples of the step.

#include <vector>

namespace genu::ui {

// The step near span / intervals (1 for an empty or non-finite span).
double niceTickStep(double span, int intervals) noexcept;

// The multiples of step within [min, max] (at most 64 of them).
std::vector<double> tickValues(double min, double max, double step);

} // namespace genu::ui
