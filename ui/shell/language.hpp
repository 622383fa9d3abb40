#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace genu::ui {

// The languages of the user interface (Qt Linguist files in resources/translations/, compiled in).
QStringList availableLanguages(); // "en", "es"
QString languageTitle(const QString& code);

// Installs the translation of LANGUAGE ("en" or "es") for Genu and for Qt's own dialogs, replacing
// the one installed before; returns false (and leaves English) when none is available.
bool installLanguage(QCoreApplication& application, const QString& language);

} // namespace genu::ui
