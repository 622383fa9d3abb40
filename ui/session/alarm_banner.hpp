#pragma once

// The alarm indicator of the live view (clinical.md; IEC 60601-1-8 visual alarm signals): the
// highest-priority alarm that is not acknowledged, in the standard's colours: high red flashing at
// about 2 Hz, medium yellow flashing at about 0.6 Hz, low cyan and steady. The therapist
// acknowledges it (the LiveSession is told, the log shows who acknowledged what and when); the
// next unacknowledged alarm then shows. An alarm that needs no acknowledgement shows until the
// next one replaces it.

#include "ui/services/live_session.hpp"

#include <QColor>
#include <QElapsedTimer>
#include <QIcon>
#include <QWidget>

#include <cstdint>
#include <optional>
#include <vector>

class QLabel;
class QPushButton;

namespace genu::ui {

QColor alarmColour(AlarmPriority priority);
// A filled circle of the priority's colour, size pixels across; none for AlarmPriority::None.
QIcon alarmIcon(AlarmPriority priority, int size);
// Flashing period in ms (0 = steady): high 500 (2 Hz), medium 1600 (0.625 Hz), low steady.
int alarmFlashPeriodMs(AlarmPriority priority);

class AlarmBanner : public QWidget {
    Q_OBJECT
public:
    explicit AlarmBanner(QWidget* parent = nullptr);

    void add(const LiveEvent& event);
    void clear();
    // Called once per frame: the flashing phase.
    void animate();

    std::optional<LiveEvent> shown() const;
    std::size_t unacknowledged() const noexcept { return pending_.size(); }
    bool lit() const noexcept { return lit_; }
    QPushButton* acknowledgeButton() const noexcept { return acknowledge_; }

signals:
    // The therapist acknowledged this alarm (the page tells the LiveSession and logs it).
    void acknowledged(const genu::ui::LiveEvent& event);

private:
    void acknowledgeShown();
    void refresh();
    void paintLit(bool lit);

    QLabel* text_ = nullptr;
    QPushButton* acknowledge_ = nullptr;
    std::vector<LiveEvent> pending_;       // needing acknowledgement, not yet acknowledged
    std::optional<LiveEvent> information_; // the last alarm that needs none
    QElapsedTimer phase_;
    bool lit_ = false;
    AlarmPriority painted_ = AlarmPriority::None; // the colour the banner has now
};

} // namespace genu::ui
