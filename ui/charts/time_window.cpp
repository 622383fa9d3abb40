#include "ui/charts/time_window.hpp"

#include <algorithm>

namespace genu::ui {

TimeWindow::TimeWindow(std::size_t capacity) { setCapacity(capacity); }

void TimeWindow::setCapacity(std::size_t capacity)
{
    capacity_ = std::max<std::size_t>(capacity, 1);
    storage_.assign(2 * capacity_, QPointF());
    begin_ = 0;
    end_ = 0;
}

void TimeWindow::clear() noexcept
{
    begin_ = 0;
    end_ = 0;
}

void TimeWindow::push(QPointF point) noexcept
{
    if (end_ == storage_.size()) {
        const std::size_t keep = capacity_ - 1;
        std::copy(storage_.begin() + static_cast<std::ptrdiff_t>(end_ - keep),
            storage_.begin() + static_cast<std::ptrdiff_t>(end_), storage_.begin());
        begin_ = 0;
        end_ = keep;
    }
    storage_[end_++] = point;
    if (end_ - begin_ > capacity_) {
        ++begin_;
    }
}

std::span<const QPointF> TimeWindow::points() const noexcept
{
    return {storage_.data() + begin_, end_ - begin_};
}

} // namespace genu::ui
