#include "ui/shell/about_page.hpp"

#include "ui/shell/page_header.hpp"
#include "ui/shell/theme.hpp"

#include <QApplication>
#include <QClipboard>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace genu::ui {

AboutPage::AboutPage(AboutFacts facts, QWidget* parent) : QWidget(parent), facts_(std::move(facts))
{
    initialiseResources();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(28, 24, 28, 20);

    auto* top = new QHBoxLayout();
    auto* logo = new QLabel(this);
    const int side = fontMetrics().height() * 5;
    logo->setPixmap(QIcon(QStringLiteral(":/genu/genu-logo.svg"))
                        .pixmap(QSize(side, side), devicePixelRatioF()));
    top->addWidget(logo, 0, Qt::AlignTop);
    auto* words = new QVBoxLayout();
    addPageHeader(words, tr("Genu %1").arg(facts_.genuVersion),
        tr("Knee rehabilitation and laxity assessment with the UPV 3UPS+RPU parallel robot: "
           "model-based control "
           "with an online estimate of the patient's leg mass, without a force sensor."),
        this);
    top->addLayout(words, 1);
    layout->addLayout(top);

    auto* columns = new QHBoxLayout();
    columns->setSpacing(20);
    auto* components = new QGroupBox(tr("Components"), this);
    auto* componentForm = new QFormLayout(components);
    for (const auto& [name, version] : facts_.components) {
        auto* value = new QLabel(version, components);
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        componentForm->addRow(name + QLatin1Char(':'), value);
    }
    columns->addWidget(components, 1);

    auto* system = new QGroupBox(tr("This workstation"), this);
    auto* systemForm = new QFormLayout(system);
    auto* kernel = new QLabel(facts_.kernelRelease, system);
    kernel->setTextInteractionFlags(Qt::TextSelectableByMouse);
    systemForm->addRow(tr("Kernel:"), kernel);
    auto* preemption = new QLabel(system);
    preemption->setWordWrap(true);
    preemption->setText(facts_.realtimeKernel
            ? tr("%1: real-time kernel, fit for clinical sessions on the robot.")
                  .arg(facts_.kernelPreemption)
            : tr("%1: not a real-time kernel. Fine for the digital twin, training and development; "
                 "the "
                 "clinical workstation runs PREEMPT_RT.")
                  .arg(facts_.kernelPreemption));
    systemForm->addRow(tr("Preemption:"), preemption);
    auto* backend = new QLabel(facts_.robotBackend, system);
    backend->setWordWrap(true);
    systemForm->addRow(tr("Robot:"), backend);
    auto* database = new QLabel(facts_.database, system);
    database->setWordWrap(true);
    database->setTextInteractionFlags(Qt::TextSelectableByMouse);
    systemForm->addRow(tr("Clinic database:"), database);
    columns->addWidget(system, 1);
    layout->addLayout(columns);

    auto* notice = new QuietLabel(
        tr("Universitat Politècnica de València. The robot's hardware emergency stop is wired "
           "outside "
           "the software; the software emergency stop (F12 or Ctrl+Space) brings the robot to a "
           "controlled stop and holds it."),
        this);
    notice->setWordWrap(true);
    layout->addWidget(notice);

    auto* buttons = new QHBoxLayout();
    buttons->addStretch(1);
    auto* copy = new QPushButton(tr("&Copy details"), this);
    buttons->addWidget(copy);
    layout->addLayout(buttons);
    layout->addStretch(1);
    connect(
        copy, &QPushButton::clicked, this, [this] { QApplication::clipboard()->setText(text()); });
}

QString AboutPage::text() const
{
    QStringList lines;
    lines << QStringLiteral("Genu %1").arg(facts_.genuVersion);
    for (const auto& [name, version] : facts_.components) {
        lines << QStringLiteral("%1: %2").arg(name, version);
    }
    lines << QStringLiteral("Kernel: %1 (%2)").arg(facts_.kernelRelease, facts_.kernelPreemption);
    lines << QStringLiteral("Robot: %1").arg(facts_.robotBackend);
    lines << QStringLiteral("Database: %1").arg(facts_.database);
    return lines.join(QLatin1Char('\n'));
}

} // namespace genu::ui
