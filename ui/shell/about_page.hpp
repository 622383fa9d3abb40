#pragma once

// About Genu: the version of Genu and of every component it runs on (Qt, Eigen, spdlog, SQLite,
// libsodium, comedilib), the kernel and whether it is PREEMPT_RT (architecture.md: the clinical
// workstation runs PREEMPT_RT and the software says which kernel it runs on), the robot backend
// and the clinic database. The app collects the facts; the page shows them.

#include <QString>
#include <QWidget>

#include <utility>
#include <vector>

namespace genu::ui {

struct AboutFacts {
    QString genuVersion;
    std::vector<std::pair<QString, QString>> components; // name, version
    QString kernelRelease;
    QString kernelPreemption; // "PREEMPT_RT", "PREEMPT_DYNAMIC", ...
    bool realtimeKernel = false;
    QString robotBackend;
    QString database;
};

class AboutPage : public QWidget {
    Q_OBJECT
public:
    explicit AboutPage(AboutFacts facts, QWidget* parent = nullptr);
    // Everything the page shows, as plain text (for a support request, and the copy button).
    QString text() const;

private:
    AboutFacts facts_;
};

} // namespace genu::ui
