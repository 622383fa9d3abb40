#pragma once

// The clinician application's window (clinical.md): a navigation sidebar on the left, the pages in
// a stack on the right, a status bar with who is signed in and which robot backend runs. Pages are
// registered by the composition root (app/gui/application.cpp) with the roles that may see them;
// the window shows only those of the signed-in role.
//
// Emergency stop: the session page owns the E-stop button. The window adds the keyboard path that
// works on every page, in every dialog (modal ones too) and on the lock screen: F12, and
// Ctrl+Space as a second key that a flat hand finds. Both emit emergencyStopRequested(), which
// the session page connects to its emergency stop. The keys are caught by an event filter on the
// application, before any widget or modal dialog can take them.
//
// Lock: after inactivity (or the Lock button) the composition root puts a lock screen over the
// sidebar and the pages, so that no patient data stays on an unattended screen. A page can inhibit
// the automatic lock while it must stay visible (the session page during a live session).

#include "core/clinical/role.hpp"

#include <QIcon>
#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QLabel;
class QListWidget;
class QStackedWidget;
class QToolButton;

namespace genu::ui {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);

    // Adds PAGE (the window takes ownership) under ID with TITLE in the sidebar; ROLES may see it
    // (empty: every role). The icon is ":/genu/icons/<id>.svg" when the resources have one.
    void addPage(
        const QString& id, const QString& title, QWidget* page, std::vector<clinical::Role> roles);
    // Shows the page ID when the signed-in role may see it; returns whether it is shown.
    bool showPage(const QString& id);

    QString currentPageId() const;
    QWidget* page(const QString& id) const;
    QStringList pageIds() const;        // every registered page, in sidebar order
    QStringList visiblePageIds() const; // those the signed-in role may see
    bool isPageVisible(const QString& id) const;

    // Who is signed in: the sidebar shows that role's pages, the status bar the name and role.
    // The first visible page is shown when the current one is not visible to the role.
    void setSignedIn(const QString& userName, clinical::Role role);
    void setSignedOut();
    std::optional<clinical::Role> signedInRole() const noexcept { return role_; }
    // The robot backend the sessions run on, for the status bar ("digital twin", "DAQ: <file>").
    void setRobotBackend(const QString& description);
    QString statusText() const;

    // The keys of the emergency stop, for the documentation and the session page's tooltip.
    static QStringList emergencyStopKeys();

    // Shows CONTENT (a sign-in or unlock form; the window takes ownership) instead of the sidebar
    // and the pages; hideLockScreen() deletes it and shows the pages again.
    void showLockScreen(QWidget* content);
    void hideLockScreen();
    bool isLocked() const;
    bool lockInhibited() const noexcept { return lockInhibited_; }

public slots:
    // The session page: true while a live session runs (the automatic lock waits until it ends).
    void setLockInhibited(bool inhibited);

signals:
    void emergencyStopRequested();
    void pageShown(const QString& id);
    void signOutRequested();
    void lockRequested();

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Entry {
        QString id;
        QString title;
        QWidget* page = nullptr;
        QWidget* container = nullptr; // what the stack shows: the page in a scroll area
        std::vector<clinical::Role> roles;
    };

    const Entry* entry(const QString& id) const;
    bool allowed(const Entry& entry) const;
    void applyRoleVisibility();
    void updateStatus();
    void retranslate();

    std::vector<Entry> entries_;
    QStackedWidget* root_ = nullptr;
    QWidget* content_ = nullptr;
    QWidget* lockHost_ = nullptr;
    QWidget* lockContent_ = nullptr;
    bool lockInhibited_ = false;
    std::optional<clinical::Role> role_;
    QString userName_;
    QString backend_;
    QListWidget* navigation_ = nullptr;
    QStackedWidget* stack_ = nullptr;
    QLabel* brand_ = nullptr;
    QLabel* userLabel_ = nullptr;
    QToolButton* lockButton_ = nullptr;
    QToolButton* signOutButton_ = nullptr;
    QLabel* userStatus_ = nullptr;
    QLabel* backendStatus_ = nullptr;
    QLabel* stopHint_ = nullptr;
};

// The translated name of a role, for labels and lists.
QString roleTitle(clinical::Role role);

} // namespace genu::ui
