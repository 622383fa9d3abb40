#include "ui/shell/page_header.hpp"

#include <QApplication>
#include <QEvent>
#include <QLabel>
#include <QStyle>
#include <QVBoxLayout>

namespace genu::ui {

void addPageHeader(
    QVBoxLayout* layout, const QString& title, const QString& subtitle, QWidget* parent)
{
    auto* heading = new QLabel(title, parent);
    heading->setProperty("role", QStringLiteral("pageTitle"));
    auto* text = new QuietLabel(subtitle, parent);
    text->setWordWrap(true);
    layout->addWidget(heading);
    layout->addWidget(text);
    layout->addSpacing(heading->fontMetrics().height() / 2);
}

QuietLabel::QuietLabel(const QString& text, QWidget* parent) : QLabel(text, parent)
{
    applyColour();
}

void QuietLabel::changeEvent(QEvent* event)
{
    QLabel::changeEvent(event);
    if (event->type() == QEvent::PaletteChange && !applying_) {
        applyColour();
    }
}

void QuietLabel::applyColour()
{
    // From the application's palette, not the label's own (which this sets).
    const QPalette theme = QApplication::palette();
    const QColor text = theme.color(QPalette::WindowText);
    const QColor window = theme.color(QPalette::Window);
    constexpr float kText = 0.6f;
    const QColor quiet = QColor::fromRgbF(kText * text.redF() + (1.0f - kText) * window.redF(),
        kText * text.greenF() + (1.0f - kText) * window.greenF(),
        kText * text.blueF() + (1.0f - kText) * window.blueF());
    QPalette own = palette();
    own.setColor(QPalette::WindowText, quiet);
    applying_ = true;
    setPalette(own);
    applying_ = false;
}

void showMessage(QLabel* label, MessageKind kind, const QString& text)
{
    label->setProperty(
        "role", kind == MessageKind::Error ? QStringLiteral("fieldError") : QString());
    label->style()->unpolish(label);
    label->style()->polish(label);
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

} // namespace genu::ui
