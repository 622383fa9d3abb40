#include "database/json_text.hpp"

#include "database/qt_text.hpp"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace genu::database {

namespace {

void writeValue(json::JsonWriter& w, const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::Bool:
        w.value(v.toBool());
        break;
    case QJsonValue::Double:
        w.value(v.toVariant().toReal());
        break;
    case QJsonValue::String:
        w.value(toStd(v.toString()));
        break;
    case QJsonValue::Array:
        w.beginArray();
        for (const QJsonValue& item : v.toArray()) {
            writeValue(w, item);
        }
        w.endArray();
        break;
    case QJsonValue::Object: {
        const QJsonObject o = v.toObject();
        w.beginObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            w.key(toStd(it.key()));
            writeValue(w, it.value());
        }
        w.endObject();
        break;
    }
    case QJsonValue::Null:
    case QJsonValue::Undefined:
        w.null();
        break;
    }
}

QJsonDocument parse(const std::string& text)
{
    return QJsonDocument::fromJson(QByteArray(text.data(), static_cast<qsizetype>(text.size())));
}

} // namespace

void writeJsonText(json::JsonWriter& w, const std::string& text)
{
    const QJsonDocument doc = parse(text);
    if (doc.isObject()) {
        writeValue(w, doc.object());
    } else if (doc.isArray()) {
        writeValue(w, doc.array());
    } else {
        w.null();
    }
}

std::optional<double> jsonNumber(const std::string& text, const char* key)
{
    if (text.empty()) {
        return std::nullopt;
    }
    const QJsonValue v = parse(text).object().value(QString::fromUtf8(key));
    if (!v.isDouble()) {
        return std::nullopt;
    }
    return v.toVariant().toReal();
}

} // namespace genu::database
