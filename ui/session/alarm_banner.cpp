#include "ui/session/alarm_banner.hpp"

#include <QHBoxLayout>
#include <QPainter>
#include <QPixmap>
#include <QLabel>
#include <QPushButton>

#include <algorithm>

namespace genu::ui {

QColor alarmColour(AlarmPriority priority)
{
    switch (priority) {
    case AlarmPriority::High:
        return QColor::fromRgb(0xd0, 0x10, 0x10);
    case AlarmPriority::Medium:
        return QColor::fromRgb(0xff, 0xd4, 0x00);
    case AlarmPriority::Low:
        return QColor::fromRgb(0x00, 0xc8, 0xe0);
    case AlarmPriority::None:
        break;
    }
    return {};
}

QIcon alarmIcon(AlarmPriority priority, int size)
{
    const QColor colour = alarmColour(priority);
    if (!colour.isValid()) {
        return {};
    }
    QPixmap square(size, size);
    square.fill(Qt::transparent);
    QPainter painter(&square);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(colour);
    painter.setPen(Qt::NoPen);
    painter.drawEllipse(QRectF(1.0, 1.0, size - 2.0, size - 2.0));
    return QIcon(square);
}

int alarmFlashPeriodMs(AlarmPriority priority)
{
    switch (priority) {
    case AlarmPriority::High:
        return 500;
    case AlarmPriority::Medium:
        return 1600;
    case AlarmPriority::Low:
    case AlarmPriority::None:
        break;
    }
    return 0;
}

AlarmBanner::AlarmBanner(QWidget* parent) : QWidget(parent)
{
    setAutoFillBackground(true);
    text_ = new QLabel(this);
    text_->setWordWrap(true);
    QFont bold = text_->font();
    bold.setBold(true);
    text_->setFont(bold);
    acknowledge_ = new QPushButton(tr("&Acknowledge"), this);
    acknowledge_->setToolTip(tr("Acknowledge the alarm shown; it is logged with the session"));
    auto* layout = new QHBoxLayout(this);
    layout->addWidget(text_, 1);
    layout->addWidget(acknowledge_);
    connect(acknowledge_, &QPushButton::clicked, this, &AlarmBanner::acknowledgeShown);
    phase_.start();
    refresh();
}

void AlarmBanner::add(const LiveEvent& event)
{
    if (event.priority == AlarmPriority::None) {
        return;
    }
    if (event.needsAcknowledgement) {
        pending_.push_back(event);
    } else {
        information_ = event;
    }
    phase_.restart(); // a new alarm starts lit
    refresh();
}

void AlarmBanner::clear()
{
    pending_.clear();
    information_.reset();
    refresh();
}

std::optional<LiveEvent> AlarmBanner::shown() const
{
    // Highest priority first; among equals the oldest, which has waited longest.
    const auto highest = std::max_element(
        pending_.begin(), pending_.end(), [](const LiveEvent& a, const LiveEvent& b) {
            return a.priority < b.priority || (a.priority == b.priority && a.sequence > b.sequence);
        });
    if (highest != pending_.end() &&
        (!information_ || highest->priority >= information_->priority)) {
        return *highest;
    }
    return information_;
}

void AlarmBanner::acknowledgeShown()
{
    const std::optional<LiveEvent> event = shown();
    if (!event || !event->needsAcknowledgement) {
        return;
    }
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                       [&](const LiveEvent& e) { return e.sequence == event->sequence; }),
        pending_.end());
    emit acknowledged(*event);
    refresh();
}

void AlarmBanner::refresh()
{
    const std::optional<LiveEvent> event = shown();
    setVisible(event.has_value());
    if (!event) {
        return;
    }
    QString text =
        tr("%1  (t = %2 s)").arg(QString::fromStdString(event->text)).arg(event->t, 0, 'f', 1);
    if (pending_.size() > 1) {
        text += tr("  +%n more", nullptr, static_cast<int>(pending_.size() - 1));
    }
    text_->setText(text);
    acknowledge_->setVisible(event->needsAcknowledgement);
    animate();
}

void AlarmBanner::animate()
{
    const std::optional<LiveEvent> event = shown();
    if (!event) {
        return;
    }
    const int period = alarmFlashPeriodMs(event->priority);
    const bool lit = period == 0 || (phase_.elapsed() % period) < period / 2;
    if (lit != lit_ || painted_ != event->priority) {
        painted_ = event->priority;
        paintLit(lit);
    }
}

void AlarmBanner::paintLit(bool lit)
{
    lit_ = lit;
    const std::optional<LiveEvent> event = shown();
    QPalette colours = palette();
    const QColor colour = event ? alarmColour(event->priority) : QColor();
    if (lit && colour.isValid()) {
        colours.setColor(QPalette::Window, colour);
        colours.setColor(
            QPalette::WindowText, event->priority == AlarmPriority::High ? Qt::white : Qt::black);
    } else {
        colours.setColor(QPalette::Window,
            parentWidget() ? parentWidget()->palette().color(QPalette::Window)
                           : palette().color(QPalette::Window));
        colours.setColor(QPalette::WindowText,
            colour.isValid() ? colour.darker(event->priority == AlarmPriority::Medium ? 150 : 100)
                             : palette().color(QPalette::WindowText));
    }
    setPalette(colours);
}

} // namespace genu::ui
