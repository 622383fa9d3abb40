#include "ui/shell/inactivity_monitor.hpp"

#include <QCoreApplication>
#include <QEvent>

namespace genu::ui {

InactivityMonitor::InactivityMonitor(QObject* parent) : QObject(parent)
{
    timer_.setSingleShot(true);
    connect(&timer_, &QTimer::timeout, this, [this] {
        running_ = false;
        emit idle();
    });
    QCoreApplication::instance()->installEventFilter(this);
}

InactivityMonitor::~InactivityMonitor()
{
    if (QCoreApplication::instance() != nullptr) {
        QCoreApplication::instance()->removeEventFilter(this);
    }
}

void InactivityMonitor::setTimeout(std::chrono::milliseconds timeout)
{
    timeout_ = timeout;
    if (running_) {
        restart();
    }
}

void InactivityMonitor::restart()
{
    if (timeout_.count() <= 0) {
        stop();
        return;
    }
    running_ = true;
    timer_.start(timeout_);
}

void InactivityMonitor::stop()
{
    running_ = false;
    timer_.stop();
}

bool InactivityMonitor::eventFilter(QObject* watched, QEvent* event)
{
    if (running_) {
        switch (event->type()) {
        case QEvent::KeyPress:
        case QEvent::MouseButtonPress:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::TouchBegin:
        case QEvent::TouchUpdate:
            timer_.start(timeout_);
            break;
        default:
            break;
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace genu::ui
