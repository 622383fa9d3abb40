#pragma once

#include <QString>

class QWidget;

namespace genu::ui {

// The top of Genu's dialogs: the logo, a title and one explaining paragraph.
QWidget* dialogHeader(const QString& title, const QString& text, QWidget* parent);

} // namespace genu::ui
