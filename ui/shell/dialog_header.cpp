#include "ui/shell/dialog_header.hpp"

#include "ui/shell/page_header.hpp"
#include "ui/shell/theme.hpp"

#include <QHBoxLayout>
#include <QIcon>
#include <QLabel>
#include <QVBoxLayout>

namespace genu::ui {

QWidget* dialogHeader(const QString& title, const QString& text, QWidget* parent)
{
    initialiseResources();
    auto* header = new QWidget(parent);
    auto* row = new QHBoxLayout(header);
    row->setContentsMargins(0, 0, 0, 8);
    row->setSpacing(16);
    auto* logo = new QLabel(header);
    const int side = header->fontMetrics().height() * 4;
    logo->setPixmap(QIcon(QStringLiteral(":/genu/genu-logo.svg"))
                        .pixmap(QSize(side, side), logo->devicePixelRatioF()));
    row->addWidget(logo, 0, Qt::AlignTop);
    auto* words = new QVBoxLayout();
    auto* heading = new QLabel(title, header);
    heading->setProperty("role", QStringLiteral("pageTitle"));
    auto* paragraph = new QuietLabel(text, header);
    paragraph->setWordWrap(true);
    words->addWidget(heading);
    words->addWidget(paragraph);
    words->addStretch(1);
    row->addLayout(words, 1);
    return header;
}

} // namespace genu::ui
