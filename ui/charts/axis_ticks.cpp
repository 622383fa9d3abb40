#include "ui/charts/axis_ticks.hpp"

#include <cmath>

namespace genu::ui {

double niceTickStep(double span, int intervals) noexcept
{
    if (!(span > 0.0) || !std::isfinite(span) || intervals < 1) {
        return 1.0;
    }
    const double raw = span / intervals;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
    return nice * magnitude;
}

std::vector<double> tickValues(double min, double max, double step)
{
    std::vector<double> ticks;
    if (!(step > 0.0) || !(max >= min) || !std::isfinite(min) || !std::isfinite(max)) {
        return ticks;
    }
    const double first = std::ceil(min / step - 1e-9);
    for (double k = first; ticks.size() < 64; k += 1.0) {
        const double value = k * step;
        if (value > max + 1e-9 * step) {
            break;
        }
        ticks.push_back(std::abs(value) < 1e-12 * step ? 0.0 : value);
    }
    return ticks;
}

} // namespace genu::ui
