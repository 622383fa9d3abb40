#pragma once

#include <QLabel>
#include <QString>

class QVBoxLayout;
class QWidget;

namespace genu::ui {

// The title and the one-line explanation at the top of a page, the same on every page of the shell.
void addPageHeader(
    QVBoxLayout* layout, const QString& title, const QString& subtitle, QWidget* parent);

// A label in a quieter colour, between the text and the window colour of the current theme (page
// subtitles, hints under fields); it follows a change of theme.
class QuietLabel : public QLabel {
    Q_OBJECT
public:
    explicit QuietLabel(const QString& text = {}, QWidget* parent = nullptr);

protected:
    void changeEvent(QEvent* event) override;

private:
    void applyColour();
    bool applying_ = false;
};

// A message line under a form: an error (bright text) or a confirmation (normal text).
enum class MessageKind { Information, Error };
void showMessage(QLabel* label, MessageKind kind, const QString& text);

} // namespace genu::ui
