#pragma once

#include <QByteArray>
#include <QString>

#include <string>

namespace genu::database {

// UTF-8 std::string <-> QString, byte for byte for valid UTF-8 (checked by checkTextField first).
inline std::string toStd(const QString& text)
{
    const QByteArray utf8 = text.toUtf8();
    return std::string(utf8.constData(), static_cast<std::size_t>(utf8.size()));
}

inline QString toQt(const std::string& text)
{
    return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size()));
}

} // namespace genu::database
