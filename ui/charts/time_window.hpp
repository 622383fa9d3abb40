#pragma once

// The last points of one channel for a live plot, contiguous in memory so that the plot can take
// them as one span each frame. Storage is twice the capacity: a push at the end of the storage
// moves the newest capacity-1 points to the front, once per capacity pushes (amortized one copy
// per point), and no push allocates after construction.

#include <QPointF>

#include <cstddef>
#include <span>
#include <vector>

namespace genu::ui {

class TimeWindow {
public:
    explicit TimeWindow(std::size_t capacity = 1);

    void push(QPointF point) noexcept;
    void clear() noexcept;
    // Changes how many points are kept (allocates; drops what was held).
    void setCapacity(std::size_t capacity);

    std::span<const QPointF> points() const noexcept; // oldest first, at most capacity()
    std::size_t capacity() const noexcept { return capacity_; }
    std::size_t size() const noexcept { return end_ - begin_; }
    bool empty() const noexcept { return end_ == begin_; }

private:
    std::size_t capacity_ = 1;
    std::vector<QPointF> storage_;
    std::size_t begin_ = 0;
    std::size_t end_ = 0;
};

} // namespace genu::ui
