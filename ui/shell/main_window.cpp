#include "ui/shell/main_window.hpp"

#include "ui/shell/page_header.hpp"
#include "ui/shell/theme.hpp"

#include <QAction>
#include <QEvent>
#include <QFile>
#include <QCoreApplication>
#include <QFont>
#include <QFrame>
#include <QKeyEvent>
#include <QHBoxLayout>
#include <QKeySequence>
#include <QLabel>
#include <QListWidget>
#include <QScrollArea>
#include <QShortcut>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace genu::ui {

namespace {

QIcon pageIcon(const QString& id)
{
    const QString path = QStringLiteral(":/genu/icons/%1.svg").arg(id);
    return QFile::exists(path) ? QIcon(path) : QIcon();
}

} // namespace

QString roleTitle(clinical::Role role)
{
    switch (role) {
    case clinical::Role::Administrator:
        return MainWindow::tr("Administrator");
    case clinical::Role::Therapist:
        return MainWindow::tr("Therapist");
    case clinical::Role::Researcher:
        return MainWindow::tr("Researcher");
    }
    return MainWindow::tr("Researcher");
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    initialiseResources();
    setObjectName(QStringLiteral("genuMainWindow"));
    root_ = new QStackedWidget(this);
    auto* central = new QWidget(root_);
    content_ = central;
    auto* layout = new QHBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);

    // The sidebar: the product name, the pages, who is signed in with lock and sign out.
    auto* sidebar = new QFrame(central);
    sidebar->setObjectName(QStringLiteral("genuSidebar"));
    sidebar->setFrameShape(QFrame::NoFrame);
    auto* side = new QVBoxLayout(sidebar);
    side->setContentsMargins(12, 16, 12, 12);
    side->setSpacing(8);

    auto* brandRow = new QHBoxLayout();
    brandRow->setSpacing(10);
    auto* logo = new QLabel(sidebar);
    const int logoSide = fontMetrics().height() * 3;
    logo->setPixmap(QIcon(QStringLiteral(":/genu/genu-logo.svg"))
                        .pixmap(QSize(logoSide, logoSide), devicePixelRatioF()));
    brandRow->addWidget(logo);
    auto* brandWords = new QVBoxLayout();
    brandWords->setSpacing(0);
    auto* name = new QLabel(QStringLiteral("Genu"), sidebar);
    name->setObjectName(QStringLiteral("genuBrand"));
    QFont nameFont = name->font();
    nameFont.setPointSizeF(nameFont.pointSizeF() * 1.6);
    nameFont.setWeight(QFont::DemiBold);
    name->setFont(nameFont);
    brand_ = new QuietLabel(QString(), sidebar);
    brandWords->addWidget(name);
    brandWords->addWidget(brand_);
    brandRow->addLayout(brandWords, 1);
    side->addLayout(brandRow);
    side->addSpacing(8);

    navigation_ = new QListWidget(sidebar);
    navigation_->setObjectName(QStringLiteral("genuNavigation"));
    navigation_->setFrameShape(QFrame::NoFrame);
    navigation_->setIconSize(QSize(22, 22));
    navigation_->setUniformItemSizes(true);
    navigation_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    navigation_->setMinimumWidth(fontMetrics().averageCharWidth() * 26);
    navigation_->setMaximumWidth(fontMetrics().averageCharWidth() * 34);
    navigation_->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Expanding);
    side->addWidget(navigation_, 1);

    userLabel_ = new QLabel(sidebar);
    userLabel_->setObjectName(QStringLiteral("genuSidebarUser"));
    userLabel_->setWordWrap(true);
    side->addWidget(userLabel_);

    auto* buttons = new QHBoxLayout();
    lockButton_ = new QToolButton(sidebar);
    lockButton_->setObjectName(QStringLiteral("genuLockButton"));
    lockButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    lockButton_->setIcon(pageIcon(QStringLiteral("lock")));
    lockButton_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    signOutButton_ = new QToolButton(sidebar);
    signOutButton_->setObjectName(QStringLiteral("genuSignOutButton"));
    signOutButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    signOutButton_->setIcon(pageIcon(QStringLiteral("sign-out")));
    signOutButton_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    buttons->addWidget(lockButton_);
    buttons->addWidget(signOutButton_);
    side->addLayout(buttons);
    connect(lockButton_, &QToolButton::clicked, this, &MainWindow::lockRequested);
    connect(signOutButton_, &QToolButton::clicked, this, &MainWindow::signOutRequested);

    stack_ = new QStackedWidget(central);
    stack_->setObjectName(QStringLiteral("genuPages"));
    layout->addWidget(sidebar);
    layout->addWidget(stack_, 1);
    lockHost_ = new QWidget(root_);
    lockHost_->setObjectName(QStringLiteral("genuLockScreen"));
    lockHost_->setAutoFillBackground(true);
    auto* lockLayout = new QVBoxLayout(lockHost_);
    lockLayout->setAlignment(Qt::AlignCenter);
    root_->addWidget(central);
    root_->addWidget(lockHost_);
    setCentralWidget(root_);

    connect(navigation_, &QListWidget::currentRowChanged, this, [this](int row) {
        if (row < 0 || row >= static_cast<int>(entries_.size())) {
            return;
        }
        const Entry& e = entries_[static_cast<std::size_t>(row)];
        if (!allowed(e)) {
            return;
        }
        stack_->setCurrentWidget(e.container);
        emit pageShown(e.id);
    });

    // On the application, so that the keys work in modal dialogs too (shortcuts do not).
    QCoreApplication::instance()->installEventFilter(this);
    // Ctrl+1..9 jump to the visible pages in sidebar order.
    for (int n = 1; n <= 9; ++n) {
        auto* shortcut =
            new QShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_0 + n)), this);
        connect(shortcut, &QShortcut::activated, this, [this, n] {
            const QStringList visible = visiblePageIds();
            if (n <= visible.size()) {
                showPage(visible[n - 1]);
            }
        });
    }

    userStatus_ = new QLabel(this);
    userStatus_->setObjectName(QStringLiteral("genuUserStatus"));
    backendStatus_ = new QLabel(this);
    backendStatus_->setObjectName(QStringLiteral("genuBackendStatus"));
    stopHint_ = new QLabel(this);
    stopHint_->setObjectName(QStringLiteral("genuStopHint"));
    statusBar()->addWidget(userStatus_);
    statusBar()->addWidget(backendStatus_);
    statusBar()->addPermanentWidget(stopHint_);
    statusBar()->setSizeGripEnabled(false);

    retranslate();
    applyRoleVisibility();
}

QStringList MainWindow::emergencyStopKeys()
{
    return {QKeySequence(Qt::Key_F12).toString(QKeySequence::NativeText),
        QKeySequence(Qt::CTRL | Qt::Key_Space).toString(QKeySequence::NativeText)};
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::KeyPress) {
        const auto* key = static_cast<QKeyEvent*>(event);
        const bool f12 =
            key->key() == Qt::Key_F12 && (key->modifiers() & ~Qt::KeypadModifier) == Qt::NoModifier;
        const bool ctrlSpace = key->key() == Qt::Key_Space &&
            (key->modifiers() & ~Qt::KeypadModifier) == Qt::ControlModifier;
        if (f12 || ctrlSpace) {
            if (!key->isAutoRepeat()) {
                emit emergencyStopRequested();
            }
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

void MainWindow::showLockScreen(QWidget* content)
{
    hideLockScreen();
    lockContent_ = content;
    // A dialog given as content becomes a plain child: the form sits on the lock screen itself.
    content->setParent(lockHost_, Qt::Widget);
    content->setProperty("role", QStringLiteral("card"));
    content->setAutoFillBackground(true);
    content->setBackgroundRole(QPalette::Base);
    lockHost_->layout()->addWidget(content);
    content->show();
    root_->setCurrentWidget(lockHost_);
    content->setFocus();
}

void MainWindow::hideLockScreen()
{
    if (lockContent_ != nullptr) {
        lockContent_->hide();
        lockContent_->deleteLater();
        lockContent_ = nullptr;
    }
    root_->setCurrentWidget(content_);
}

bool MainWindow::isLocked() const { return root_->currentWidget() == lockHost_; }

void MainWindow::setLockInhibited(bool inhibited) { lockInhibited_ = inhibited; }

void MainWindow::addPage(
    const QString& id, const QString& title, QWidget* page, std::vector<clinical::Role> roles)
{
    const auto existing =
        std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.id == id; });
    if (existing != entries_.end() || page == nullptr) {
        return;
    }
    page->setObjectName(
        page->objectName().isEmpty() ? id + QStringLiteral("Page") : page->objectName());
    // A page wider or taller than the window (large fonts, a long translation) scrolls instead of
    // growing the window past the screen.
    auto* scroll = new QScrollArea(stack_);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setWidgetResizable(true);
    scroll->setBackgroundRole(QPalette::Window);
    scroll->setWidget(page);
    entries_.push_back({id, title, page, scroll, std::move(roles)});
    stack_->addWidget(scroll);
    auto* item = new QListWidgetItem(pageIcon(id), title, navigation_);
    item->setData(Qt::UserRole, id);
    item->setToolTip(title);
    applyRoleVisibility();
}

bool MainWindow::showPage(const QString& id)
{
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (entries_[i].id == id) {
            if (!allowed(entries_[i])) {
                return false;
            }
            navigation_->setCurrentRow(static_cast<int>(i));
            stack_->setCurrentWidget(entries_[i].container);
            return true;
        }
    }
    return false;
}

QString MainWindow::currentPageId() const
{
    for (const Entry& e : entries_) {
        if (e.container == stack_->currentWidget()) {
            return e.id;
        }
    }
    return {};
}

QWidget* MainWindow::page(const QString& id) const
{
    const Entry* e = entry(id);
    return e ? e->page : nullptr;
}

QStringList MainWindow::pageIds() const
{
    QStringList ids;
    for (const Entry& e : entries_) {
        ids << e.id;
    }
    return ids;
}

QStringList MainWindow::visiblePageIds() const
{
    QStringList ids;
    for (const Entry& e : entries_) {
        if (allowed(e)) {
            ids << e.id;
        }
    }
    return ids;
}

bool MainWindow::isPageVisible(const QString& id) const
{
    const Entry* e = entry(id);
    return e != nullptr && allowed(*e);
}

void MainWindow::setSignedIn(const QString& userName, clinical::Role role)
{
    userName_ = userName;
    role_ = role;
    applyRoleVisibility();
    updateStatus();
}

void MainWindow::setSignedOut()
{
    userName_.clear();
    role_.reset();
    applyRoleVisibility();
    updateStatus();
}

void MainWindow::setRobotBackend(const QString& description)
{
    backend_ = description;
    updateStatus();
}

QString MainWindow::statusText() const
{
    return userStatus_->text() + QStringLiteral(" | ") + backendStatus_->text();
}

const MainWindow::Entry* MainWindow::entry(const QString& id) const
{
    const auto it =
        std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.id == id; });
    return it == entries_.end() ? nullptr : &*it;
}

bool MainWindow::allowed(const Entry& e) const
{
    if (!role_) {
        return false;
    }
    return e.roles.empty() || std::find(e.roles.begin(), e.roles.end(), *role_) != e.roles.end();
}

void MainWindow::applyRoleVisibility()
{
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        navigation_->item(static_cast<int>(i))->setHidden(!allowed(entries_[i]));
    }
    const QString current = currentPageId();
    if (current.isEmpty() || !isPageVisible(current)) {
        const QStringList visible = visiblePageIds();
        if (!visible.isEmpty()) {
            showPage(visible.front());
        } else {
            navigation_->setCurrentRow(-1);
        }
    }
    stack_->setVisible(role_.has_value());
    lockButton_->setEnabled(role_.has_value());
    signOutButton_->setEnabled(role_.has_value());
}

void MainWindow::updateStatus()
{
    if (role_) {
        userStatus_->setText(tr("Signed in: %1 (%2)").arg(userName_, roleTitle(*role_)));
        userLabel_->setText(QStringLiteral("<b>%1</b><br/>%2")
                                .arg(userName_.toHtmlEscaped(), roleTitle(*role_).toHtmlEscaped()));
    } else {
        userStatus_->setText(tr("Not signed in"));
        userLabel_->setText(tr("Not signed in"));
    }
    backendStatus_->setText(backend_.isEmpty() ? tr("Robot: none") : tr("Robot: %1").arg(backend_));
    stopHint_->setText(tr("Emergency stop: %1").arg(emergencyStopKeys().join(tr(" or "))));
}

void MainWindow::retranslate()
{
    setWindowTitle(tr("Genu - knee rehabilitation"));
    brand_->setText(tr("Knee rehabilitation"));
    lockButton_->setText(tr("&Lock"));
    lockButton_->setToolTip(tr("Lock the screen; your password opens it again"));
    signOutButton_->setText(tr("Sign &out"));
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        navigation_->item(static_cast<int>(i))->setText(entries_[i].title);
    }
    updateStatus();
}

void MainWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QMainWindow::changeEvent(event);
}

} // namespace genu::ui
