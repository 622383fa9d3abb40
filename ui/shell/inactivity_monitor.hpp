#pragma once

// The session auto-lock of clinical.md: an event filter on the application restarts a timer on
// every keyboard, mouse, wheel or touch input in any window; when the timer runs out, idle() is
// emitted (the composition root locks the screen).

#include <QObject>
#include <QTimer>

#include <chrono>

namespace genu::ui {

class InactivityMonitor : public QObject {
    Q_OBJECT
public:
    explicit InactivityMonitor(QObject* parent = nullptr);
    ~InactivityMonitor() override;

    // Zero turns the monitor off.
    void setTimeout(std::chrono::milliseconds timeout);
    // Starts counting from now (after a sign-in or an unlock); stop() while nobody is signed in.
    void restart();
    void stop();
    bool counting() const { return timer_.isActive(); }

signals:
    void idle();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QTimer timer_;
    std::chrono::milliseconds timeout_{0};
    bool running_ = false;
};

} // namespace genu::ui
