// The Help menu's reactions (see HelpActions.h).
#include "HelpActions.h"

#include "app/Version.h"
#include "tools/ToolManager.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QMenu>
#include <QMessageBox>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <QWidget>

namespace app {

HelpActions::HelpActions(const ToolManager& tools, QWidget* window, QObject* parent)
    : QObject(parent), tools_(tools), window_(window) {
    shortcuts_ = new QAction(tr("&Keyboard and Mouse"), this);
    shortcuts_->setObjectName(QStringLiteral("ShortcutsAction"));
    shortcuts_->setShortcut(QKeySequence::HelpContents);
    connect(shortcuts_, &QAction::triggered, this, [this] {
        QDialog dialog(window_);
        dialog.setObjectName(QStringLiteral("ShortcutsDialog"));
        dialog.setWindowTitle(tr("Keyboard and Mouse"));
        auto* column = new QVBoxLayout(&dialog);
        auto* text = new QTextBrowser(&dialog);
        text->setHtml(shortcutsText());
        column->addWidget(text);
        auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
        connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
        column->addWidget(buttons);
        dialog.resize(620, 640);
        dialog.exec();
    });
    about_ = new QAction(tr("&About StringSculpt"), this);
    about_->setMenuRole(QAction::AboutRole);
    connect(about_, &QAction::triggered, this, [this] {
        QMessageBox::about(window_, tr("About StringSculpt"),
                           tr("<h3>StringSculpt %1</h3><p>An editor for string sculptures: rigid "
                              "hoops joined by tightened strings, hung from hooks and tested for "
                              "stability.</p>")
                               .arg(applicationVersion()));
    });
    aboutQt_ = new QAction(tr("About &Qt"), this);
    connect(aboutQt_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void HelpActions::fillMenu(QMenu* menu) const {
    menu->addAction(shortcuts_);
    menu->addAction(about_);
    menu->addAction(aboutQt_);
}

QString HelpActions::shortcutsText() const {
    auto row = [](const QString& what, const QString& how) {
        return QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
            .arg(what.toHtmlEscaped(), how.toHtmlEscaped());
    };
    QString html = tr("<h3>Mouse in the views</h3><table cellspacing='4'>");
    html += row(tr("Drag where the tool does not use the press"),
                tr("orbit (turntable: Z stays up; trackball in Preferences)"));
    html += row(tr("Shift+drag, middle drag"), tr("pan"));
    html += row(tr("Wheel, Ctrl+Shift+drag"), tr("zoom"));
    html += row(tr("Right-click"), tr("the context menu of what is under the cursor"));
    html += row(tr("Click a view"), tr("make it the active view (presets, projection, stereo)"));
    html += QStringLiteral("</table>");
    html += tr("<h3>Tools</h3><table cellspacing='4'>");
    for (Tool* tool : tools_.tools())
        html += row(QStringLiteral("%1 (%2)").arg(
                        tool->name(), tool->shortcut().toString(QKeySequence::NativeText)),
                    tool->hint());
    html += QStringLiteral("</table>");
    html += tr("<h3>Keyboard</h3><table cellspacing='4'>");
    QStringList seen;
    for (QAction* action : window_->findChildren<QAction*>()) {
        if (action->shortcut().isEmpty() || !action->isVisible())
            continue;
        const QString key = action->shortcut().toString(QKeySequence::NativeText);
        const QString text = action->text().remove(QLatin1Char('&'));
        if (seen.contains(key + text))
            continue;
        seen << key + text;
        html += row(key, text);
    }
    html += QStringLiteral("</table>");
    return html;
}

} // namespace app
